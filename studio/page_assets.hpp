// The page (studio/web, bundled by esbuild) as bytes in the binary, so that the studio needs no
// source tree or build folder to run: studio/embed_page.cpp generates the table at build time.
#pragma once

#include <string_view>
#include <vector>

namespace anygeo::studio {

struct PageAsset {
  std::string_view name;  // "index.html", "app.js", "app.css"
  std::string_view bytes;
};

// Defined in the generated file.
const std::vector<PageAsset>& page_assets();

// The asset a GET of `path` asks for ("/" is index.html), or none.
const PageAsset* page_asset(std::string_view path);
// By the name's extension.
const char* content_type_of(std::string_view name);

}  // namespace anygeo::studio
