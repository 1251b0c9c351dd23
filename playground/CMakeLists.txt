# The playground's worker module: the studio's answers (live runs, exports, the workspace) without
# its server, in WebAssembly, as a classic script (a worker made from a Blob, which is what a page
# opened from file:// may start) defining createAnygeoPlayground. worker.js hands it the .wasm
# itself, compiled once by the page: built for a worker, it fetches nothing.
set(studio_answers live_answer mesh_encoding run_request workspace export_writer)
list(TRANSFORM studio_answers PREPEND "${PROJECT_SOURCE_DIR}/studio/")
list(TRANSFORM studio_answers APPEND ".cpp")
add_executable(anygeo_playground native.cpp ${studio_answers})
target_link_libraries(anygeo_playground PRIVATE anygeo_api)
set_target_properties(anygeo_playground PROPERTIES OUTPUT_NAME anygeo-playground SUFFIX ".js")
target_link_options(anygeo_playground PRIVATE --bind -sMODULARIZE=1 -sEXPORT_NAME=createAnygeoPlayground
                    -sENVIRONMENT=worker -sEXPORTED_RUNTIME_METHODS=FS
                    -sINCOMING_MODULE_JS_API=instantiateWasm,print,printErr)
