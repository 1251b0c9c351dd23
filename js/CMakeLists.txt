# The npm package's native half: the library and js/native.cpp as one ES module and its .wasm
# (anygeo-native.mjs, anygeo-native.wasm), which scripts/build-wasm copies into js/dist/.
#
# Built for no environment in particular (web, worker): index.js hands it the .wasm's bytes
# itself, read from beside it by node's fs or the page's fetch, so the module loads the same in
# node, a page, a worker and a file with the bytes inlined. (Emscripten 3.1.6's node support in an
# ES module calls require(), which ES modules lack.) The in-memory file system holds the files a
# compile reads and a write writes.
add_executable(anygeo_js native.cpp)
target_link_libraries(anygeo_js PRIVATE anygeo_api)
set_target_properties(anygeo_js PROPERTIES OUTPUT_NAME anygeo-native SUFFIX ".mjs")
target_link_options(anygeo_js PRIVATE --bind -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createAnygeoNative
                    -sENVIRONMENT=web,worker -sUSE_ES6_IMPORT_META=0 -sEXPORTED_RUNTIME_METHODS=FS
                    -sINCOMING_MODULE_JS_API=wasmBinary,print,printErr)
