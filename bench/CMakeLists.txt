# The runtime plugins the benchmarks bring (a hand-written expander, hand-written guards, a sink
# that only counts, the bytecode VM on its own): they implement or hand out the runtime's own
# interfaces, so they alone see inside.
add_library(anygeo_hand_kernel STATIC plugins/hand_kernel.cpp plugins/hand_guards.cpp plugins/bytecode_vm.cpp)
target_link_libraries(anygeo_hand_kernel PUBLIC anygeo_api)

add_executable(bench_sub43 bench_sub43.cpp)
target_link_libraries(bench_sub43 PRIVATE anygeo_hand_kernel)
target_compile_definitions(bench_sub43 PRIVATE ANYGEO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_writers bench_writers.cpp)
target_link_libraries(bench_writers PRIVATE anygeo_api)
target_compile_definitions(bench_writers PRIVATE ANYGEO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_studio bench_studio.cpp)
target_link_libraries(bench_studio PRIVATE anygeo_studio)
target_compile_definitions(bench_studio PRIVATE ANYGEO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ANYGEO_RUN="$<TARGET_FILE:anygeo-run>")
add_dependencies(bench_studio anygeo-run)

add_executable(bench_choices bench_choices.cpp)
target_link_libraries(bench_choices PRIVATE anygeo_hand_kernel)
target_compile_definitions(bench_choices PRIVATE ANYGEO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_expand bench_expand.cpp)
target_link_libraries(bench_expand PRIVATE anygeo_hand_kernel)
target_compile_definitions(bench_expand PRIVATE ANYGEO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_lsp bench_lsp.cpp)
target_link_libraries(bench_lsp PRIVATE anygeo_lsp)
target_compile_definitions(bench_lsp PRIVATE ANYGEO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
