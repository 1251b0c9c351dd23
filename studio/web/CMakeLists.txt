# The page, bundled by esbuild (from scripts/setup's npm install) into index.html, app.js and
# app.css in this folder of the build, which the server embeds: the binary needs no source tree.
# The editor's highlighting comes from editors/language.mjs, the grammars the editors read too.
file(GLOB_RECURSE page_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*" "${CMAKE_CURRENT_SOURCE_DIR}/index.html"
     "${PROJECT_SOURCE_DIR}/editors/*.mjs")
set(ANYGEO_STUDIO_PAGE_FILES "${CMAKE_CURRENT_BINARY_DIR}/index.html" "${CMAKE_CURRENT_BINARY_DIR}/app.js"
    "${CMAKE_CURRENT_BINARY_DIR}/app.css" PARENT_SCOPE)
set(esbuild "${CMAKE_CURRENT_SOURCE_DIR}/node_modules/.bin/esbuild")
if(NOT EXISTS "${esbuild}")
  message(FATAL_ERROR "esbuild is missing: run scripts/setup (it runs npm ci in studio/web)")
endif()
add_custom_command(
  OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/index.html" "${CMAKE_CURRENT_BINARY_DIR}/app.js" "${CMAKE_CURRENT_BINARY_DIR}/app.css"
  COMMAND "${esbuild}" "${CMAKE_CURRENT_SOURCE_DIR}/src/main.js" --bundle --minify --format=esm --target=es2020
          --log-level=warning "--outfile=${CMAKE_CURRENT_BINARY_DIR}/app.js"
  COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_CURRENT_SOURCE_DIR}/index.html" "${CMAKE_CURRENT_BINARY_DIR}/index.html"
  DEPENDS ${page_sources}
  WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
  COMMENT "Bundling the studio's page"
  VERBATIM)
add_custom_target(anygeo_studio_page DEPENDS "${CMAKE_CURRENT_BINARY_DIR}/app.js")
