# The Blender add-on, ready to install: build/blender/anygeo_blender/ (its files and a copy of the
# Python package, which it loads from beside itself) and the same folder as anygeo_blender.zip.
file(GLOB addon_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/anygeo_blender/*.py")
file(GLOB package_sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/python/anygeo/*")
set(addon_dir "${CMAKE_CURRENT_BINARY_DIR}/anygeo_blender")
set(addon_zip "${CMAKE_CURRENT_BINARY_DIR}/anygeo_blender.zip")
set(package_dir "$<TARGET_FILE_DIR:anygeo_python>")
add_custom_command(OUTPUT "${addon_zip}"
  COMMAND "${CMAKE_COMMAND}" -E rm -rf "${addon_dir}" "${addon_zip}"
  COMMAND "${CMAKE_COMMAND}" -E make_directory "${addon_dir}"
  COMMAND "${CMAKE_COMMAND}" -E copy ${addon_sources} "${addon_dir}"
  COMMAND "${CMAKE_COMMAND}" -E copy_directory "${package_dir}" "${addon_dir}/anygeo"
  # Bytecode caches left by a run from the build folder are not part of the add-on.
  COMMAND "${CMAKE_COMMAND}" -E rm -rf "${addon_dir}/anygeo/__pycache__"
  COMMAND "${CMAKE_COMMAND}" -E tar cf "${addon_zip}" --format=zip anygeo_blender
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
  DEPENDS ${addon_sources} ${package_sources} anygeo_python
  COMMENT "Assembling the Blender add-on")
add_custom_target(anygeo_blender ALL DEPENDS "${addon_zip}")

if(NOT ANYGEO_BUILD_TESTS)
  return()
endif()
find_program(BLENDER blender)
if(NOT BLENDER)
  message(STATUS "blender not found: the Blender add-on's tests are skipped (scripts/setup installs it)")
  return()
endif()
# Each check in a Blender of its own, installing the zip into a user scripts folder of its own.
# The names are the test script's functions, in CamelCase.
foreach(check SubdividesTheWholeMonkeyAsAnygeoRunStartDoes
              SubdividesAMovedTurnedAndScaledObjectInWorldCoordinates
              SubdividesTheFacesSelectedInEditModeWithThePanelsParameterAndFrame
              AddsTheRuleFilesOwnStartShapeFromAddMesh
              AddsSolidsOfThePanelsThicknessAndFrameAsAnygeoRunWritesTheirStl
              AddsAFacadesPanelsAsAnygeoRunWritesThem
              HasAPropertyPerParameterWithItsRangeWhoseChangesRunAsDefines
              DrawsItsChancesFromThePanelsSeedAsAnygeoRunDoes
              ReportsARuleFilesErrorWithTheClisTextAndARunPastTheFaceLimit)
  set(scratch "${CMAKE_CURRENT_BINARY_DIR}/tests/${check}")
  add_test(NAME "BlenderAddon.${check}"
           COMMAND "${BLENDER}" -b --factory-startup --python-exit-code 1
                   --python "${PROJECT_SOURCE_DIR}/tests/blender/addon_test.py"
                   -- "${check}" "${PROJECT_SOURCE_DIR}" "$<TARGET_FILE:anygeo-run>" "${addon_zip}" "${scratch}")
  # The pattern also catches a Blender that could not run the script, which still exits 0.
  set_tests_properties("BlenderAddon.${check}" PROPERTIES
                       ENVIRONMENT "BLENDER_USER_SCRIPTS=${scratch}/scripts"
                       PASS_REGULAR_EXPRESSION "${check}: passed")
endforeach()
