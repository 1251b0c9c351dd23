# anygeo-lsp: the Language Server Protocol over stdio, an adapter over the public API's analysis.
# Everything but main() is a library, so that the tests drive the server in-process.
file(GLOB lsp_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
list(REMOVE_ITEM lsp_sources "${CMAKE_CURRENT_SOURCE_DIR}/main.cpp")
add_library(anygeo_lsp STATIC ${lsp_sources})
target_link_libraries(anygeo_lsp PUBLIC anygeo_api nlohmann_json::nlohmann_json)
add_executable(anygeo-lsp main.cpp)
target_link_libraries(anygeo-lsp PRIVATE anygeo_lsp)
