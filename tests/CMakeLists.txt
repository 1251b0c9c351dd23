find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(anygeo_tests
  seed_transcription.cpp
  support.cpp
  grammar_test.cpp
  counts_test.cpp
  exactness_test.cpp
  bytecode_test.cpp
  any_polygon_test.cpp
  diagnostics_test.cpp
  runtime_test.cpp
  choices_runtime_test.cpp
  chance_counts_test.cpp
  lane_split_test.cpp
  writers_test.cpp
  cli_test.cpp
  configurator_test.cpp
  analysis_test.cpp
  language_server_test.cpp
  formatter_test.cpp
  check_test.cpp
  catalog_test.cpp
  facade_test.cpp
  hand_kernel_test.cpp
  scheduler_test.cpp
  exporters_test.cpp
  golden_outputs_test.cpp
  fuzz_replay_test.cpp
  layers_test.cpp
  api_test.cpp
  mesh_reader_test.cpp
  machine_output_test.cpp
  sweep_test.cpp
  part_test.cpp
  materials_test.cpp
  zip_archive_test.cpp
  solids_test.cpp
  cut_sheet_test.cpp
  fabrication_settings_test.cpp
  source_test.cpp
  studio_server_test.cpp
)
target_link_libraries(anygeo_tests PRIVATE anygeo_cli anygeo_studio anygeo_lsp anygeo_hand_kernel anygeo_fuzz_targets GTest::gtest_main
                      nlohmann_json::nlohmann_json)
target_compile_definitions(anygeo_tests PRIVATE
  ANYGEO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ANYGEO_RUN="$<TARGET_FILE:anygeo-run>"
  ANYGEO_MERGE="$<TARGET_FILE:anygeo-merge>"
  ANYGEO_FMT="$<TARGET_FILE:anygeo-fmt>")
add_dependencies(anygeo_tests anygeo-run anygeo-merge anygeo-fmt)
gtest_discover_tests(anygeo_tests DISCOVERY_TIMEOUT 60)

# Output files against system calls that fail: an executable of its own, since it defines the C
# library's write, fsync, rename and the rest for the whole process (atomic_file_faults_test.cpp).
add_executable(anygeo_fault_tests atomic_file_faults_test.cpp support.cpp)
target_link_libraries(anygeo_fault_tests PRIVATE anygeo_api GTest::gtest_main ${CMAKE_DL_LIBS})
target_compile_definitions(anygeo_fault_tests PRIVATE ANYGEO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(anygeo_fault_tests DISCOVERY_TIMEOUT 60)

# Every rule file carries its own expectations: each is a test of its own, run by anygeo-run.
file(GLOB_RECURSE rule_files CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/rules/*.rules" "${PROJECT_SOURCE_DIR}/examples/*.rules")
foreach(rule_file ${rule_files})
  file(RELATIVE_PATH name "${PROJECT_SOURCE_DIR}" "${rule_file}")
  add_test(NAME "RuleFile.${name}.PassesItsOwnChecks" COMMAND anygeo-run "${name}" --check -j 1
           WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
endforeach()

# The catalog and the examples stay in the one layout (docs/language.md#layout).
add_test(NAME "Format.TheCatalogAndTheExamplesAreInTheOneLayout" COMMAND anygeo-fmt --check rules examples
         WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")

# The README's example of the library in a program of one's own.
add_test(NAME "Example.GrowWritesGenerationFourOfSubdivisionFortyThree"
         COMMAND grow rules/q12_t9_p2_o10.rules 4 "${CMAKE_CURRENT_BINARY_DIR}/grow_g4.obj"
         WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties("Example.GrowWritesGenerationFourOfSubdivisionFortyThree" PROPERTIES
                     PASS_REGULAR_EXPRESSION "1028 faces, 504 of them triangles; wrote .*grow_g4.obj: 1028 faces")

# The Python module against the command line, a ctest per test class so that they run side by side.
if(TARGET anygeo_python)
  foreach(suite Meshes Facades Figures Diagnostics Interruption Package)
    add_test(NAME python.${suite}
             COMMAND ${Python_EXECUTABLE} -m unittest -v test_module.${suite}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python.${suite} PROPERTIES ENVIRONMENT
                         "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ANYGEO_RUN=$<TARGET_FILE:anygeo-run>;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
  # The example a notebook would hold: a sweep of w1 plotted with matplotlib.
  add_test(NAME python.example_sweep_weights
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/sweep_weights.py
                   ${CMAKE_CURRENT_BINARY_DIR}/sweep_weights.png)
  set_tests_properties(python.example_sweep_weights PROPERTIES ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
                       PASS_REGULAR_EXPRESSION "w1 = 0.80: 5752 faces.*total 1.0000.*wrote")
endif()

# A run split in four under GNU Parallel and merged: the single run's files and statistics.
add_test(NAME "SplitRun.FourPartsUnderGnuParallelMergeIntoTheSingleRunsFilesAndStatistics"
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/split_run_under_parallel.sh" $<TARGET_FILE:anygeo-run>
                 $<TARGET_FILE:anygeo-merge> "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/split_run")
set_tests_properties("SplitRun.FourPartsUnderGnuParallelMergeIntoTheSingleRunsFilesAndStatistics" PROPERTIES
                     SKIP_RETURN_CODE 77)

# The studio's executable, as people start it: on a port another one holds, one clear error; a
# path that is no workspace; --open; Ctrl-C.
add_test(NAME "Studio.ABusyPortIsOneClearErrorAndANonZeroExit"
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/studio_busy_port.sh" $<TARGET_FILE:anygeo-studio>
                 "${PROJECT_SOURCE_DIR}/rules" "${CMAKE_CURRENT_BINARY_DIR}/studio_busy_port")
add_test(NAME "Studio.APathThatIsNoWorkspaceIsOneErrorOpenHandsTheUrlToTheBrowserAndCtrlCEndsIt"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/studio_command_line.sh" $<TARGET_FILE:anygeo-studio>
                 "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/studio_command_line")

# The highlighting of rule files and facades, in editors (editors/) and in the studio's page, on
# every file of the catalog: node's test runner with the page's npm packages (scripts/setup).
find_program(NODE_EXECUTABLE node)
if(NODE_EXECUTABLE AND EXISTS "${PROJECT_SOURCE_DIR}/studio/web/node_modules/vscode-textmate")
  foreach(suite grammar codemirror)
    add_test(NAME editors.${suite} COMMAND "${NODE_EXECUTABLE}" --test "${CMAKE_CURRENT_SOURCE_DIR}/editors/${suite}.test.mjs"
             WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
    set_tests_properties(editors.${suite} PROPERTIES LABELS "client")
  endforeach()
else()
  message(STATUS "The editors' tests need node and studio/web's npm packages (scripts/setup installs them): not registered")
endif()
if(NODE_EXECUTABLE AND EXISTS "${PROJECT_SOURCE_DIR}/editors/vscode/node_modules/@vscode/vsce")
  add_test(NAME editors.vscode_package COMMAND "${NODE_EXECUTABLE}" --test "${CMAKE_CURRENT_SOURCE_DIR}/editors/vscode_package.test.mjs")
  set_tests_properties(editors.vscode_package PROPERTIES LABELS "client")
endif()

# The language server as editors drive it: Neovim's built-in client, headless (Debian's neovim,
# scripts/setup), and the JSON-RPC client of VS Code's extensions from node (studio/web's packages).
# Labelled `client`, as the editors' own tests: real clients of code the sanitizers already see
# driven in-process (LanguageServer.*), so scripts/test-sanitizers runs them once, in the release
# build, not again.
find_program(NVIM_EXECUTABLE nvim)
if(NVIM_EXECUTABLE)
  add_test(NAME "LanguageServer.NeovimShowsTheCommandLinesDiagnosticsHoversGoesToTheDefinitionAndRenames"
           COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/lsp/neovim_test.py" $<TARGET_FILE:anygeo-run>
                   $<TARGET_FILE:anygeo-lsp>)
  set_tests_properties("LanguageServer.NeovimShowsTheCommandLinesDiagnosticsHoversGoesToTheDefinitionAndRenames"
                       PROPERTIES LABELS "client")
else()
  message(STATUS "Neovim (scripts/setup installs it) is not here: its language server test is not registered")
endif()
# Solids as fabricators' tools read them: PrusaSlicer, admesh, assimp and the Manifold library
# (scripts/setup installs them). Labelled `client`: run once, in the release build.
find_program(PRUSA_SLICER_EXECUTABLE prusa-slicer)
find_program(ADMESH_EXECUTABLE admesh)
if(PRUSA_SLICER_EXECUTABLE AND ADMESH_EXECUTABLE AND NODE_EXECUTABLE AND
   EXISTS "${PROJECT_SOURCE_DIR}/tools/node_modules/manifold-3d")
  add_test(NAME "Fabrication.SlicersManifoldAdmeshAndAssimpTakeTheSolidsAndFramesWithoutRepair"
           COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/fabrication/slicers_test.py" $<TARGET_FILE:anygeo-run>)
  set_tests_properties("Fabrication.SlicersManifoldAdmeshAndAssimpTakeTheSolidsAndFramesWithoutRepair"
                       PROPERTIES LABELS "client" TIMEOUT 900)
else()
  message(STATUS "PrusaSlicer, admesh or manifold-3d (scripts/setup installs them) is not here: the fabrication test is not registered")
endif()
# Cut sheets as ezdxf reads the DXF and Chromium draws the SVG. Labelled `client`, as above.
if(NODE_EXECUTABLE AND EXISTS "${PROJECT_SOURCE_DIR}/studio/web/node_modules/playwright-core")
  add_test(NAME "Fabrication.EzdxfAndChromiumReadTheCutSheetsClosedPathsEachLineCutOnce"
           COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/fabrication/cut_sheet_test.py" $<TARGET_FILE:anygeo-run>)
  set_tests_properties("Fabrication.EzdxfAndChromiumReadTheCutSheetsClosedPathsEachLineCutOnce"
                       PROPERTIES LABELS "client;browser" TIMEOUT 300)
endif()
if(NODE_EXECUTABLE AND EXISTS "${PROJECT_SOURCE_DIR}/studio/web/node_modules/vscode-languageserver-protocol")
  add_test(NAME lsp.session COMMAND "${NODE_EXECUTABLE}" --test "${CMAKE_CURRENT_SOURCE_DIR}/lsp/session.test.mjs")
  set_tests_properties(lsp.session PROPERTIES LABELS "client" ENVIRONMENT "ANYGEO_LSP=$<TARGET_FILE:anygeo-lsp>")
endif()

# The studio's page in a real browser: Debian's chromium, headless, driven by playwright-core from
# node's test runner, against the anygeo-studio binary serving a temporary copy of a few rule files.
# One ctest per file, so that they run side by side; the README's screenshot goes to the build here.
find_program(CHROMIUM_EXECUTABLE chromium)
if(TARGET anygeo-studio AND NODE_EXECUTABLE AND CHROMIUM_EXECUTABLE
   AND EXISTS "${PROJECT_SOURCE_DIR}/studio/web/node_modules/playwright-core")
  foreach(suite view files workspace export security chance names)
    add_test(NAME studio.${suite} COMMAND "${NODE_EXECUTABLE}" --test "${CMAKE_CURRENT_SOURCE_DIR}/studio/${suite}.test.mjs"
             WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
    set_tests_properties(studio.${suite} PROPERTIES LABELS "studio;browser" TIMEOUT 240 ENVIRONMENT
      "ANYGEO_STUDIO=$<TARGET_FILE:anygeo-studio>;ANYGEO_RUN=$<TARGET_FILE:anygeo-run>;ANYGEO_CHROMIUM=${CHROMIUM_EXECUTABLE};ANYGEO_STUDIO_SCREENSHOT=${CMAKE_CURRENT_BINARY_DIR}/studio.png;ANYGEO_STUDIO_PICTURES=${CMAKE_CURRENT_BINARY_DIR}")
  endforeach()
  # Eight authors for a minute against the binary (bench/studio_load.mjs), no browser: under the
  # sanitizers too, where the server's threads meet.
  string(FIND "${CMAKE_CXX_FLAGS}" "-fsanitize=address" sanitized_at)
  add_test(NAME studio.load COMMAND "${NODE_EXECUTABLE}" --test "${CMAKE_CURRENT_SOURCE_DIR}/studio/load.test.mjs"
           WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties(studio.load PROPERTIES LABELS "studio" TIMEOUT 240 ENVIRONMENT
    "ANYGEO_STUDIO=$<TARGET_FILE:anygeo-studio>;ANYGEO_RUN=$<TARGET_FILE:anygeo-run>;ANYGEO_SANITIZED=$<IF:$<EQUAL:${sanitized_at},-1>,0,1>")
else()
  message(STATUS "The studio's browser tests need anygeo-studio, node, chromium and studio/web's npm packages (scripts/setup): not registered")
endif()

# Every shell example of the README and docs/ runs, and prints what its page shows, so that the
# manual cannot drift from the program (scripts/doctest says how a page marks its examples).
add_test(NAME "Docs.EveryExampleInTheReadmeAndTheManualRuns"
         COMMAND "${PROJECT_SOURCE_DIR}/scripts/doctest" $<TARGET_FILE:anygeo-run> $<TARGET_FILE:anygeo-merge>
         WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties("Docs.EveryExampleInTheReadmeAndTheManualRuns" PROPERTIES TIMEOUT 300)

# The public headers stand alone: copied where nothing else of the project is, they compile with
# the standard library and nlohmann's JSON only (tests/layers_test.cpp checks that those are
# all they include).
foreach(header anygeo.hpp documents.hpp)
  configure_file("${PROJECT_SOURCE_DIR}/api/${header}" "${CMAKE_CURRENT_BINARY_DIR}/standalone/api/${header}" COPYONLY)
endforeach()
add_test(NAME "Api.ThePublicHeadersCompileWithNothingOfTheProjectBesideThem"
         COMMAND "${CMAKE_CXX_COMPILER}" -std=c++20 -fsyntax-only -Wall -Wextra -Werror -pedantic
                 -iquote "${CMAKE_CURRENT_BINARY_DIR}/standalone" "${CMAKE_CURRENT_SOURCE_DIR}/standalone/public_headers.cpp")

# The WebAssembly build (scripts/build-wasm) against this one, byte for byte, run as node runs it;
# once, in the release build (scripts/test-sanitizers turns it off: the sanitizers add nothing).
option(ANYGEO_WASM_TESTS "compare the WebAssembly build's outputs with this build's (scripts/build-wasm first)" ON)
set(ANYGEO_WASM_BUILD "${PROJECT_SOURCE_DIR}/build-wasm" CACHE PATH "where scripts/build-wasm built")
if(ANYGEO_WASM_TESTS)
  add_test(NAME Wasm.TheWebAssemblyCommandLineWritesTheNativeBytesAndRefusesWhatItHasNoLibraryFor
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/wasm_same_bytes.sh" "$<TARGET_FILE:anygeo-run>"
                   "${ANYGEO_WASM_BUILD}/anygeo-run.js" "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/wasm_same_bytes")
  # The npm package (js/, its module copied into js/dist by scripts/build-wasm), packed, installed
  # into an empty project and used there as a user would.
  # The static playground (scripts/site, into build-site/) in chromium, served and from file://.
  if(NODE_EXECUTABLE AND CHROMIUM_EXECUTABLE)
    add_test(NAME playground.chromium COMMAND "${NODE_EXECUTABLE}" --test "${CMAKE_CURRENT_SOURCE_DIR}/playground/playground.test.mjs"
             WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
    set_tests_properties(playground.chromium PROPERTIES LABELS "browser" TIMEOUT 240 ENVIRONMENT
      "ANYGEO_SITE=${PROJECT_SOURCE_DIR}/build-site;ANYGEO_RUN=$<TARGET_FILE:anygeo-run>;ANYGEO_CHROMIUM=${CHROMIUM_EXECUTABLE}")
  endif()
  # The one-file configurator (anygeo-run --html over scripts/site's page), opened from disk offline.
  if(NODE_EXECUTABLE AND CHROMIUM_EXECUTABLE)
    add_test(NAME configurator.chromium COMMAND "${NODE_EXECUTABLE}" --test "${CMAKE_CURRENT_SOURCE_DIR}/configurator/configurator.test.mjs"
             WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
    set_tests_properties(configurator.chromium PROPERTIES LABELS "browser" TIMEOUT 240 ENVIRONMENT
      "ANYGEO_SITE=${PROJECT_SOURCE_DIR}/build-site;ANYGEO_RUN=$<TARGET_FILE:anygeo-run>;ANYGEO_CHROMIUM=${CHROMIUM_EXECUTABLE}")
  endif()
  # Its core checks in Firefox ESR, through WebDriver BiDi (puppeteer-core).
  find_program(FIREFOX_EXECUTABLE firefox-esr)
  if(NODE_EXECUTABLE AND FIREFOX_EXECUTABLE AND EXISTS "${PROJECT_SOURCE_DIR}/studio/web/node_modules/puppeteer-core")
    add_test(NAME playground.firefox COMMAND "${NODE_EXECUTABLE}" --test "${CMAKE_CURRENT_SOURCE_DIR}/playground/firefox.test.mjs"
             WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
    set_tests_properties(playground.firefox PROPERTIES LABELS "browser" TIMEOUT 240 ENVIRONMENT
      "ANYGEO_SITE=${PROJECT_SOURCE_DIR}/build-site;ANYGEO_RUN=$<TARGET_FILE:anygeo-run>;ANYGEO_FIREFOX=${FIREFOX_EXECUTABLE}")
  endif()
  # And in WebKit: WebKitGTK's MiniBrowser through WebKitWebDriver (selenium-webdriver), in a
  # virtual display, which WebKitGTK needs even under automation.
  find_program(WEBKIT_DRIVER_EXECUTABLE WebKitWebDriver)
  find_program(XVFB_RUN_EXECUTABLE xvfb-run)
  find_file(MINIBROWSER_EXECUTABLE MiniBrowser PATHS /usr/lib/x86_64-linux-gnu/webkit2gtk-4.1 NO_DEFAULT_PATH)
  if(NODE_EXECUTABLE AND WEBKIT_DRIVER_EXECUTABLE AND XVFB_RUN_EXECUTABLE AND MINIBROWSER_EXECUTABLE
     AND EXISTS "${PROJECT_SOURCE_DIR}/studio/web/node_modules/selenium-webdriver")
    add_test(NAME playground.webkit
             COMMAND "${XVFB_RUN_EXECUTABLE}" -a "${NODE_EXECUTABLE}" --test "${CMAKE_CURRENT_SOURCE_DIR}/playground/webkit.test.mjs"
             WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
    set_tests_properties(playground.webkit PROPERTIES LABELS "browser" TIMEOUT 240 ENVIRONMENT
      "ANYGEO_SITE=${PROJECT_SOURCE_DIR}/build-site;ANYGEO_RUN=$<TARGET_FILE:anygeo-run>;ANYGEO_WEBKIT_DRIVER=${WEBKIT_DRIVER_EXECUTABLE};ANYGEO_MINIBROWSER=${MINIBROWSER_EXECUTABLE}")
  endif()
  add_test(NAME Npm.ThePackedPackageInstalledIntoAnEmptyProjectWritesTheCommandLinesBytesAndTypeChecks
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/npm/installed_package.sh" "$<TARGET_FILE:anygeo-run>"
                   "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/npm_package")
endif()

# Outputs that cannot be written, each one clear error (tests/bad_targets.sh says which).
add_test(NAME "Files.EachTargetThatCannotBeWrittenIsOneErrorNamingItAndLeavesTheOldFileWhole"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/bad_targets.sh" "$<TARGET_FILE:anygeo-run>" "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_CURRENT_BINARY_DIR}/bad_targets")

# Writes that survive a kill and a power cut (tests/durable_writes.sh says what it checks).
add_test(NAME "Files.AKilledRunLeavesTheOldFileAndTheNextWriteRemovesItsTemporaryAndEveryWriteIsSynced"
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/durable_writes.sh" "$<TARGET_FILE:anygeo-run>" "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_CURRENT_BINARY_DIR}/durable_writes")
