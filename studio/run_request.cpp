#include "studio/run_request.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstring>

namespace anygeo::studio {

namespace {

// What solids and cut sheets share: the frame, the units and the scale; `what` names the object.
template <typename Settings>
void read_shape(const Json& j, const char* what, Settings& s) {
  if (j.contains("frame") && !j.at("frame").is_null()) s.frame = j.at("frame").get<float>();
  const std::string units = j.value("units", std::string("mm"));
  if (const auto named = units_named(units)) {
    s.units = *named;
  } else {
    throw Refusal(400, fmt::format("{}: units '{}': expected mm, cm or m", what, units));
  }
  s.scale = j.value("scale", 1.0f);
}

SolidSettings solid_settings_of(const Json& j) {
  SolidSettings s;
  s.thickness = j.value("thickness", 0.0f);
  if (j.contains("base") && !j.at("base").is_null()) s.base = j.at("base").get<float>();
  read_shape(j, "solid", s);
  if (const std::string problem = solid_settings_problem(s); !problem.empty()) throw Refusal(400, "solid: " + problem);
  return s;
}

CutSheetSettings cut_sheet_settings_of(const Json& j) {
  CutSheetSettings s;
  read_shape(j, "cut_sheet", s);
  s.width_mm = j.value("width", s.width_mm);
  s.height_mm = j.value("height", s.height_mm);
  if (const std::string problem = cut_sheet_settings_problem(s); !problem.empty())
    throw Refusal(400, "cut_sheet: " + problem);
  return s;
}

}  // namespace

RunRequest parse_run_request(const std::string& body, const Workspace& workspace) {
  RunRequest r;
  try {
    const Json j = Json::parse(body);
    r.path = j.at("path").get<std::string>();
    r.text = j.at("text").get<std::string>();
    r.generation = j.value("generation", 0);
    if (j.contains("defines"))
      for (const auto& [name, value] : j.at("defines").items()) r.defines.push_back({name, value.get<float>()});
    r.channel = j.value("channel", std::string());
    r.sequence = j.value("sequence", std::uint64_t(0));
    r.seed = j.value("seed", std::uint64_t(0));
    if (j.contains("max_faces") && !j.at("max_faces").is_null()) r.max_faces = j.at("max_faces").get<std::uint64_t>();
    r.format = j.value("format", std::string());
    if (j.contains("color_by") && !j.at("color_by").is_null()) r.color_by = j.at("color_by").get<std::string>();
    if (j.contains("solid") && !j.at("solid").is_null()) r.solid = solid_settings_of(j.at("solid"));
    if (j.contains("cut_sheet") && !j.at("cut_sheet").is_null()) r.cut_sheet = cut_sheet_settings_of(j.at("cut_sheet"));
  } catch (const Json::exception& e) {
    throw Refusal(400, fmt::format("the request is not a run: {}", e.what()));
  }
  if (r.generation < 0) throw Refusal(400, fmt::format("generation {}: expected 0 or more", r.generation));
  workspace.resolve(r.path, Access::rules);
  return r;
}

Compilation<Program> compile_program(const RunRequest& request, const Workspace& workspace) {
  return compile_text(request.path, request.text, request.defines, workspace.reader());
}

Analysis analyze_program(const RunRequest& request, const Workspace& workspace) {
  return analyze(request.path, request.text, request.defines, workspace.reader());
}

Compilation<Facade> compile_facade(const RunRequest& request, const Workspace& workspace) {
  return compile_facade_text(request.path, request.text, request.defines, workspace.reader(), workspace.mesh_reader());
}

namespace {

// As a shell reads it: a path of plain characters as it is, any other in single quotes.
std::string quoted(const std::string& word) {
  const bool plain = !word.empty() && std::all_of(word.begin(), word.end(), [](unsigned char c) {
    return std::isalnum(c) || std::strchr("_-./+=,:@%", c);
  });
  if (plain) return word;
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string equivalent_command(const RunRequest& request, const std::string& extra) {
  std::string command = "anygeo-run " + quoted(request.path);
  if (!is_facade_file(request.path)) command += fmt::format(" -g {}", request.generation);
  for (const ParamOverride& d : request.defines) command += fmt::format(" -D {}={}", d.name, d.value);
  if (request.seed != 0) command += fmt::format(" --seed {}", request.seed);
  if (!extra.empty()) command += " " + extra;
  return command;
}

}  // namespace anygeo::studio
