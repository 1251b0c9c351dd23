# anygeo-studio: the page (web/, bundled at build time) embedded into a server on the library's API.
add_subdirectory(web)

# Debian's cpp-httplib is a compiled library, its header built with the defines its .pc file gives.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

add_executable(anygeo_embed_page embed_page.cpp)
set(page_cpp "${CMAKE_CURRENT_BINARY_DIR}/page_assets_data.cpp")
add_custom_command(
  OUTPUT "${page_cpp}"
  COMMAND anygeo_embed_page "${page_cpp}" ${ANYGEO_STUDIO_PAGE_FILES}
  DEPENDS anygeo_embed_page ${ANYGEO_STUDIO_PAGE_FILES}
  COMMENT "Embedding the studio's page"
  VERBATIM)

# Everything but main(), so that the tests and the benchmark start the server in-process.
file(GLOB studio_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/routes/*.cpp")
list(REMOVE_ITEM studio_sources "${CMAKE_CURRENT_SOURCE_DIR}/main.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cpp")
add_library(anygeo_studio STATIC ${studio_sources} "${page_cpp}")
add_dependencies(anygeo_studio anygeo_studio_page)
target_link_libraries(anygeo_studio PUBLIC anygeo_cli nlohmann_json::nlohmann_json PkgConfig::HTTPLIB Threads::Threads)

add_executable(anygeo-studio main.cpp)
target_link_libraries(anygeo-studio PRIVATE anygeo_studio CLI11::CLI11)
