// The build's step that turns the page's bundle into a C++ file of byte arrays (page_assets.hpp):
//   embed_page OUT.cpp FILE...
// Written as a tool rather than a CMake script: a megabyte of JavaScript is a second's work here.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: embed_page OUT.cpp FILE...\n");
    return 2;
  }
  std::string out =
      "// Generated from the page's bundle by studio/embed_page.cpp at build time.\n"
      "#include \"studio/page_assets.hpp\"\n\nnamespace anygeo::studio {\nnamespace {\n";
  std::string table;
  for (int i = 2; i < argc; ++i) {
    std::ifstream in(argv[i], std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "embed_page: cannot read %s\n", argv[i]);
      return 1;
    }
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    out += "const unsigned char asset_" + std::to_string(i) + "[] = {";
    for (std::size_t b = 0; b < bytes.size(); ++b) {
      if (b % 32 == 0) out += "\n";
      out += std::to_string(static_cast<unsigned char>(bytes[b])) + ",";
    }
    out += "0};\n";  // an empty file still makes an array
    table += "      {\"" + std::filesystem::path(argv[i]).filename().string() +
             "\", {reinterpret_cast<const char*>(asset_" + std::to_string(i) + "), " + std::to_string(bytes.size()) +
             "}},\n";
  }
  out +=
      "}  // namespace\n\nconst std::vector<PageAsset>& page_assets() {\n  static const std::vector<PageAsset> "
      "assets{\n" +
      table + "  };\n  return assets;\n}\n\n}  // namespace anygeo::studio\n";
  // Written only when it changed, so that an unchanged page does not recompile.
  std::ifstream old(argv[1], std::ios::binary);
  const std::string before((std::istreambuf_iterator<char>(old)), std::istreambuf_iterator<char>());
  if (before == out) return 0;
  std::ofstream file(argv[1], std::ios::binary | std::ios::trunc);
  file << out;
  return file ? 0 : 1;
}
