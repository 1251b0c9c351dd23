# The Python module `anygeo`: the package's Python files and the native extension `_native`,
# assembled in build/python/anygeo/ so that PYTHONPATH=build/python imports it as it is built.
# Built for Debian's /usr/bin/python3, the interpreter Debian's numpy and Blender use (the
# `python3` first on PATH may be another one, without them).
set(ANYGEO_PYTHON_DIR "${CMAKE_CURRENT_BINARY_DIR}/anygeo")
file(GLOB native_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
pybind11_add_module(anygeo_python MODULE ${native_sources})
target_link_libraries(anygeo_python PRIVATE anygeo_api)
target_include_directories(anygeo_python PRIVATE ${Python_NumPy_INCLUDE_DIRS})
set_target_properties(anygeo_python PROPERTIES OUTPUT_NAME _native LIBRARY_OUTPUT_DIRECTORY "${ANYGEO_PYTHON_DIR}")

file(GLOB package_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/anygeo/*")
foreach(file ${package_files})
  get_filename_component(name "${file}" NAME)
  configure_file("${file}" "${ANYGEO_PYTHON_DIR}/${name}" COPYONLY)
endforeach()
