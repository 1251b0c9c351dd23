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

find_package(PkgConfig REQUIRED)
find_package(pegtl REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(TBB REQUIRED)

add_library(anygeo_core STATIC
  compiler/source.cpp
  compiler/diagnostics.cpp
  compiler/parser.cpp
  compiler/facade_parser.cpp
  compiler/constant_folding.cpp
  compiler/checker.cpp
  compiler/lowering.cpp
  compiler/disassembler.cpp
  compiler/expectations.cpp
  compiler/linker.cpp
  compiler/compiler.cpp
  compiler/facade.cpp
  runtime/batch.cpp
  runtime/vm.cpp
  runtime/stage_runner.cpp
  runtime/scheduler.cpp
  runtime/face_measures.cpp
  runtime/stats.cpp
  runtime/placement.cpp
  runtime/placing_sink.cpp
  runtime/face_counts.cpp
  io/atomic_file.cpp
  io/mesh_sink.cpp
  io/obj_sink.cpp
  io/ply_sink.cpp
  io/scene.cpp
  io/mesh_reader.cpp
  io/colors.cpp
  io/projection.cpp
  io/picture.cpp
  io/svg_writer.cpp
  io/gltf_writer.cpp
  io/dxf_sink.cpp
)
target_include_directories(anygeo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_library(DXFLIB dxflib REQUIRED)
target_link_libraries(anygeo_core PUBLIC taocpp::pegtl fmt::fmt TBB::tbb PkgConfig::CAIRO ${DXFLIB})

add_executable(anygeo-run cli/main.cpp cli/options.cpp cli/progress.cpp cli/formats.cpp cli/check.cpp cli/output.cpp
  cli/facade_run.cpp)
target_link_libraries(anygeo-run PRIVATE anygeo_core CLI11::CLI11)

# The benchmarks' hand-written kernel and the fuzz targets are also exercised by the tests,
# so bench/ and fuzz/ come first.
add_subdirectory(bench)
add_subdirectory(fuzz)
option(ANYGEO_BUILD_TESTS "build the test suite" ON)
if(ANYGEO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
