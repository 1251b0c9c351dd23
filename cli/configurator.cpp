#include "cli/configurator.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
#include <stdexcept>

#include "api/anygeo.hpp"
#include "api/documents.hpp"
#include "cli/report.hpp"

namespace anygeo::cli {
namespace {

namespace fs = std::filesystem;

// The page's slot for its design, as configurator/design_page.js fills it in a browser.
constexpr std::string_view kDesignSlot = R"(<script type="application/json" id="anygeo-design">null</script>)";

// A mesh the design carries goes into the page whole, as text: past this it is no design to mail.
constexpr std::uintmax_t kMaxCarriedMeshBytes = std::uintmax_t(16) << 20;

// What the page takes for a file's name (playground/share.js checks every link's and page's so).
const std::regex kCarriedName(R"((?!.*\.\.)\w[\w./ -]*\.(rules|facade|obj|ply))");

std::string configurator_page_path() {
  if (const char* named = std::getenv("ANYGEO_CONFIGURATOR"); named && *named) return named;
  return ANYGEO_CONFIGURATOR_PAGE;
}

// Every file the compilation read, by its absolute path: the design's own files.
using ReadFiles = std::map<fs::path, std::string>;

fs::path absolute_path(const std::string& path) { return fs::absolute(path).lexically_normal(); }

std::string carried_mesh(const std::string& path) {
  if (fs::file_size(path) > kMaxCarriedMeshBytes)
    throw std::runtime_error(
        fmt::format("{}: larger than {} MiB, too large for a configurator to carry", path, kMaxCarriedMeshBytes >> 20));
  std::string bytes = read_rule_text(path);
  for (const unsigned char c : bytes)
    if (c == 0 || c > 0x7f)
      throw std::runtime_error(path +
                               ": not a text mesh; a configurator carries its files as text: save it as an OBJ or "
                               "an ASCII PLY");
  return bytes;
}

// The design's files, their names relative to the folder that holds them all.
Json carried_files(const ReadFiles& files, const fs::path& main, std::string& main_name) {
  fs::path root = main.parent_path();
  for (const auto& [path, text] : files) {
    while (!root.empty() && std::mismatch(root.begin(), root.end(), path.begin(), path.end()).first != root.end())
      root = root.parent_path();
  }
  Json carried = Json::object();
  for (const auto& [path, text] : files) {
    const std::string name = path.lexically_relative(root).generic_string();
    if (!std::regex_match(name, kCarriedName))
      throw std::runtime_error(
          fmt::format("{}: a configurator names its files with letters, digits, '_', '-', '.', ' ' and '/' alone",
                      name));
    if (path == main)
      main_name = name;
    else
      carried[name] = text;
  }
  return carried;
}

// The design as a link carries it (playground/share.js): the file's text and the files it read,
// the generation, the seed, the parameters set with -D and the view's angles.
Json design_of(const Options& o, const std::string& text, const ReadFiles& files) {
  std::string main_name;
  Json carried = carried_files(files, absolute_path(o.rule_file), main_name);
  Json defines = Json::object();
  for (const ParamOverride& d : o.defines) defines[d.name] = double(d.value);
  return Json{{"path", main_name},
              {"text", text},
              {"generation", o.generations},
              {"seed", std::to_string(o.seed)},
              {"defines", std::move(defines)},
              {"files", std::move(carried)},
              {"view",
               {{"azimuth", double(std::fmod(o.view.azimuth, 360.0f))}, {"elevation", double(o.view.elevation)}}}};
}

// The page with `design` in its slot; JSON's "<" as \u003c, so that no text in it ends the element.
std::string filled_page(const std::string& page, const std::string& page_path, const Json& design) {
  const std::size_t at = page.find(kDesignSlot);
  if (at == std::string::npos || page.find(kDesignSlot, at + 1) != std::string::npos)
    throw std::runtime_error(page_path + ": not a configurator page (scripts/site builds one)");
  std::string json;
  for (const char c : json_text(design)) json += c == '<' ? std::string("\\u003c") : std::string(1, c);
  return page.substr(0, at) + R"(<script type="application/json" id="anygeo-design">)" + json + "</script>" +
         page.substr(at + kDesignSlot.size());
}

}  // namespace

int write_configurator(const Options& o) {
  const std::string page_path = configurator_page_path();
  std::error_code missing;
  if (!fs::is_regular_file(page_path, missing)) {
    fmt::print(stderr,
               "anygeo-run: --html needs the configurator page that scripts/site builds, and {} is not there: "
               "run scripts/site, or name the page with ANYGEO_CONFIGURATOR\n",
               page_path);
    return 1;
  }
  if (is_facade_file(o.rule_file) && o.generations) {
    fmt::print(stderr, "anygeo-run: a facade sets each panel's generation itself: -g is for rule files\n");
    return 2;
  }
  ReadFiles files;
  const std::string text = read_rule_text(o.rule_file);
  files[absolute_path(o.rule_file)] = text;
  const SourceReader read = [&](const std::string& path) { return files[absolute_path(path)] = read_rule_text(path); };
  bool compiled = false;
  if (is_facade_file(o.rule_file)) {
    const MeshReader meshes = [&](const std::string& path) {
      files[absolute_path(path)] = carried_mesh(path);
      return read_mesh(path);
    };
    compiled =
        reported(compile_facade_text(o.rule_file, text, o.defines, read, meshes), o.rule_file, o.diagnostics_json);
  } else {
    compiled = reported(compile_text(o.rule_file, text, o.defines, read), o.rule_file, o.diagnostics_json);
  }
  if (!compiled) return 1;
  const std::string page = filled_page(read_rule_text(page_path), page_path, design_of(o, text, files));
  write_file(o.html, page);
  fmt::print("wrote {}: {}{}, a configurator of {:.2f} MB that opens offline\n", o.html, o.rule_file,
             is_facade_file(o.rule_file) ? "" : fmt::format(", generation {}", o.generations), page.size() / 1e6);
  return 0;
}

}  // namespace anygeo::cli
