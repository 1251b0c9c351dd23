# The fuzz targets as a library (the tests replay the corpus through it), and with
# -DANYGEO_FUZZ=ON under clang the libFuzzer executables (scripts/fuzz builds and runs them).
add_library(anygeo_fuzz_targets STATIC targets.cpp rule_generator.cpp)
target_link_libraries(anygeo_fuzz_targets PUBLIC anygeo_api)

if(ANYGEO_FUZZ)
  foreach(target parse_compile compile_run)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE anygeo_fuzz_targets)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

# GCC 12 warns falsely about std::string concatenation here (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(rule_generator.cpp PROPERTIES COMPILE_OPTIONS -Wno-restrict)
endif()
