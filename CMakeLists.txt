cmake_minimum_required(VERSION 3.20)
project(anygeo VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# The seed's float32 results are part of the meaning: no contraction into FMA, no fast-math.
# -fno-math-errno only lets sqrtf become one vector instruction; it changes no result.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off -fno-fast-math -fno-math-errno)
set(ANYGEO_ARCH "native" CACHE STRING "value for -march (empty for the compiler's default)")
if(ANYGEO_ARCH)
  add_compile_options(-march=${ANYGEO_ARCH})
endif()

option(ANYGEO_FUZZ "build the libFuzzer targets (clang only; every file gets -fsanitize=fuzzer-no-link)" OFF)
# Sanitizers catch more per execution; without them the targets run about ten times as many.
set(ANYGEO_FUZZ_SANITIZERS "address,undefined" CACHE STRING "sanitizers of the fuzz build (empty: none, for speed)")
if(ANYGEO_FUZZ)
  if(ANYGEO_FUZZ_SANITIZERS)
    add_compile_options(-fsanitize=fuzzer-no-link,${ANYGEO_FUZZ_SANITIZERS} -fno-omit-frame-pointer)
    add_link_options(-fsanitize=${ANYGEO_FUZZ_SANITIZERS})
  else()
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
endif()

# What a build leaves out where the platform lacks it (WebAssembly: scripts/build-wasm). Without
# threads the runtime's pipeline runs its stages in the same order on the calling thread, with the
# same output; without the system writers there is no PNG (Cairo) or DXF (dxflib), and
# asking for a .png or .dxf is an error that says so (docs/decisions.md).
option(ANYGEO_THREADS "run on several threads, with oneTBB" ON)
option(ANYGEO_SYSTEM_WRITERS "the writers that link system libraries: PNG (Cairo), DXF (dxflib)" ON)
add_compile_definitions(ANYGEO_THREADS=$<BOOL:${ANYGEO_THREADS}> ANYGEO_SYSTEM_WRITERS=$<BOOL:${ANYGEO_SYSTEM_WRITERS}>)

if(EMSCRIPTEN)
  # Debian's header-only libraries through a folder of their own links: their packages' include
  # folder, /usr/include, would put glibc's headers before Emscripten's.
  set(debian_headers "${CMAKE_BINARY_DIR}/debian-headers")
  file(MAKE_DIRECTORY "${debian_headers}")
  foreach(dir fmt tao nlohmann glm fast_float CLI tiny_gltf.h)
    if(NOT EXISTS "${debian_headers}/${dir}")
      file(CREATE_LINK "/usr/include/${dir}" "${debian_headers}/${dir}" SYMBOLIC)
    endif()
  endforeach()
  add_library(anygeo_debian_headers INTERFACE)
  target_include_directories(anygeo_debian_headers SYSTEM INTERFACE "${debian_headers}")
  target_compile_definitions(anygeo_debian_headers INTERFACE FMT_HEADER_ONLY)
  foreach(name fmt::fmt taocpp::pegtl nlohmann_json::nlohmann_json glm::glm CLI11::CLI11)
    add_library(${name} ALIAS anygeo_debian_headers)
  endforeach()
  set(FAST_FLOAT_INCLUDE "${debian_headers}")
  # Exceptions carry the library's errors; memory grows with the run, as a native process's does.
  add_compile_options(-fwasm-exceptions -msimd128)
  add_link_options(-fwasm-exceptions -sALLOW_MEMORY_GROWTH=1)
else()
  find_package(pegtl REQUIRED)
  find_package(fmt REQUIRED)
  find_package(nlohmann_json REQUIRED)
  find_package(glm REQUIRED)
  find_package(CLI11 REQUIRED)
  find_path(FAST_FLOAT_INCLUDE fast_float/fast_float.h REQUIRED)
endif()
if(ANYGEO_THREADS)
  find_package(Threads REQUIRED)
  find_package(TBB REQUIRED)
endif()

# The Python module links the project's static libraries into a shared object: every object is
# position-independent. Without semantic interposition the compiler still inlines across a file's
# functions as it does in an executable, so the runtime loses nothing to it.
option(ANYGEO_PYTHON "build the Python module (needs pybind11-dev, python3-dev, python3-numpy)" ON)
if(ANYGEO_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the interpreter the Python module is built for")
  find_package(Python 3 COMPONENTS Interpreter Development.Module NumPy REQUIRED)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG REQUIRED)
endif()

# One library per folder, linked along the layers' arrows, so that a layer can use only what is
# below it (tests/layers_test.cpp also holds every file's includes to them):
#   grammar + compiler -> program <- runtime <- io <- api <- cli, bench, fuzz
# program is what the compiler hands the runtime: bytecode, opcodes, limits, faces, expectations.
function(anygeo_layer name folder)
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp")
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARGN})
endfunction()

anygeo_layer(anygeo_program program fmt::fmt)
target_include_directories(anygeo_program PUBLIC ${FAST_FLOAT_INCLUDE})
anygeo_layer(anygeo_compiler compiler anygeo_program taocpp::pegtl)
anygeo_layer(anygeo_runtime runtime anygeo_program $<$<BOOL:${ANYGEO_THREADS}>:TBB::tbb>)
anygeo_layer(anygeo_io io anygeo_runtime nlohmann_json::nlohmann_json glm::glm)
if(ANYGEO_SYSTEM_WRITERS)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
  find_library(DXFLIB dxflib REQUIRED)
  target_link_libraries(anygeo_io PUBLIC PkgConfig::CAIRO ${DXFLIB})
else()
  get_target_property(io_sources anygeo_io SOURCES)
  # What Cairo and dxflib write.
  set(io_sources_of_system_writers picture.cpp dxf_sink.cpp dxf_document.cpp cut_sheet_dxf.cpp)
  list(TRANSFORM io_sources_of_system_writers PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/io/")
  list(REMOVE_ITEM io_sources ${io_sources_of_system_writers})
  set_target_properties(anygeo_io PROPERTIES SOURCES "${io_sources}")
endif()
anygeo_layer(anygeo_api api anygeo_compiler anygeo_io)

# The command line's own code is a library too, so that the tests reach its reporting.
file(GLOB cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
list(REMOVE_ITEM cli_sources "${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/cli/merge_main.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/cli/fmt_main.cpp")
add_library(anygeo_cli STATIC ${cli_sources})
target_link_libraries(anygeo_cli PUBLIC anygeo_api CLI11::CLI11 PRIVATE nlohmann_json::nlohmann_json)
# --html's page, where scripts/site writes it (ANYGEO_CONFIGURATOR names another at run time).
target_compile_definitions(anygeo_cli PRIVATE ANYGEO_CONFIGURATOR_PAGE="${PROJECT_SOURCE_DIR}/build-site/configurator.html")
add_executable(anygeo-run cli/main.cpp)
target_link_libraries(anygeo-run PRIVATE anygeo_cli)
# A second executable, not a mode of anygeo-run: it takes no rule file and none of a run's options
# (docs/decisions.md).
add_executable(anygeo-merge cli/merge_main.cpp)
target_link_libraries(anygeo-merge PRIVATE anygeo_cli CLI11::CLI11)
# The formatter, a third: it runs nothing (docs/language.md#layout); an editor's tool, native only.
if(NOT EMSCRIPTEN)
  add_executable(anygeo-fmt cli/fmt_main.cpp)
  target_link_libraries(anygeo-fmt PRIVATE anygeo_api CLI11::CLI11)
endif()
if(EMSCRIPTEN)
  # The command line for node, on the host's files (NODERAWFS): what the tests compare with the
  # native one, byte for byte. Compiled as it loads: node 20's fetch takes no file path, which the
  # asynchronous load would hand it. The rest (the studio, Python, the tests) is native only.
  set(node_command_line -sENVIRONMENT=node -sNODERAWFS=1 -sEXIT_RUNTIME=1 -sWASM_ASYNC_COMPILATION=0)
  target_link_options(anygeo-run PRIVATE ${node_command_line})
  target_link_options(anygeo-merge PRIVATE ${node_command_line})
  # The npm package's module, and the playground's worker module.
  add_subdirectory(js)
  add_subdirectory(playground)
  return()
endif()
# The live view: a local web server for the page in studio/web (docs/studio.md).
add_subdirectory(studio)
# The language server, for editors (docs/editors.md).
add_subdirectory(lsp)

# The benchmarks' hand-written kernel and the fuzz targets are also exercised by the tests,
# so bench/ and fuzz/ come first.
add_subdirectory(bench)
add_subdirectory(examples/api)
add_subdirectory(fuzz)
if(ANYGEO_PYTHON)
  add_subdirectory(python)
endif()
option(ANYGEO_BUILD_TESTS "build the test suite" ON)
if(ANYGEO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The Blender add-on packs the Python module; it comes last so that its tests join the suite.
if(TARGET anygeo_python)
  add_subdirectory(blender)
endif()
