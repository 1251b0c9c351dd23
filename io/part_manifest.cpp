#include "io/part_manifest.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/json.hpp"
#include "program/bit_cast.hpp"
#include "runtime/stats.hpp"

namespace anygeo {
namespace {

using json = Json;

// Manifests of another layout are refused rather than misread.
constexpr int kManifestVersion = 1;

json fold_json(const ExtremeFold& fold) {
  return json::array({static_cast<int>(fold.kind), bit_cast<std::uint32_t>(fold.value)});
}

ExtremeFold fold_of(const json& j) {
  const int kind = j.at(0).get<int>();
  if (kind < 0 || kind > 2) throw std::out_of_range("a fold's kind");
  return {static_cast<ExtremeFold::Kind>(kind), bit_cast<float>(j.at(1).get<std::uint32_t>())};
}

// Keys in the order manifests have always had them, alphabetical.
json manifest_stats(const GenerationStats& s) {
  const StatsFolds& f = s.folds;
  return {{"all_nodes", s.all_nodes},
          {"faces_by_size", s.faces_by_size},
          {"folds",
           json::array({fold_json(f.min_area), fold_json(f.max_area), fold_json(f.min_perimeter),
                        fold_json(f.max_perimeter), fold_json(f.min_jaggedness), fold_json(f.max_jaggedness)})},
          {"non_finite_by_maker", s.non_finite_by_rule},  // the key manifests have always had
          {"seconds", s.seconds}};
}

// Everything but the extremes, which append_stats reads from the folds.
GenerationStats stats_of(const json& j) {
  GenerationStats s;
  s.faces_by_size = j.at("faces_by_size").get<decltype(s.faces_by_size)>();
  for (int size = 0; size <= kMaxFaceSize; ++size) {
    s.faces += s.faces_by_size[size];
    s.corners += s.faces_by_size[size] * static_cast<std::uint64_t>(size);
  }
  s.all_nodes = j.at("all_nodes").get<std::uint64_t>();
  s.seconds = j.at("seconds").get<double>();
  s.non_finite_by_rule = j.at("non_finite_by_maker").get<decltype(s.non_finite_by_rule)>();
  for (std::uint64_t n : s.non_finite_by_rule) s.non_finite += n;
  const json& f = j.at("folds");
  s.folds = {fold_of(f.at(0)), fold_of(f.at(2)), fold_of(f.at(4)),
             fold_of(f.at(1)), fold_of(f.at(3)), fold_of(f.at(5))};
  return s;
}

// Floats and doubles as their bits, absent optionals as null.
json float_bits(float v) { return bit_cast<std::uint32_t>(v); }
float float_of(const json& j) { return bit_cast<float>(j.get<std::uint32_t>()); }
json optional_bits(const std::optional<float>& v) { return v ? float_bits(*v) : json(nullptr); }
std::optional<float> optional_of(const json& j) { return j.is_null() ? std::nullopt : std::optional(float_of(j)); }
json triple_bits(const std::array<float, 3>& v) {
  return json::array({float_bits(v[0]), float_bits(v[1]), float_bits(v[2])});
}
std::array<float, 3> triple_of(const json& j) { return {float_of(j.at(0)), float_of(j.at(1)), float_of(j.at(2))}; }

json solid_json(const PartManifest& m) {
  const SolidSettings& s = *m.solid;
  const SolidReport& r = m.solid_report;
  json volumes = json::array();
  for (const double v : m.unit_volumes) volumes.push_back(bit_cast<std::uint64_t>(v));
  return {{"report",
           {{"degenerate", r.degenerate},
            {"frames_whole", r.frames_whole},
            {"high", triple_bits(r.high)},
            {"low", triple_bits(r.low)},
            {"narrow", r.narrow},
            {"shells", r.shells},
            {"triangles", r.triangles}}},
          {"settings", solid_settings_json(s)},
          {"unit_volumes", volumes}};
}

void read_solid(const json& j, PartManifest& m) {
  const json& settings = j.at("settings");
  SolidSettings s;
  s.thickness = float_of(settings.at("thickness"));
  s.base = optional_of(settings.at("base"));
  s.frame = optional_of(settings.at("frame"));
  s.scale = float_of(settings.at("scale"));
  const std::optional<Units> units = units_named(settings.at("units").get<std::string>());
  if (!units) throw std::out_of_range("the solids' units");
  s.units = *units;
  s.min_feature_mm = bit_cast<double>(settings.at("min_feature_mm").get<std::uint64_t>());
  s.ascii_stl = settings.at("ascii_stl").get<bool>();
  m.solid = s;
  const json& r = j.at("report");
  m.solid_report.shells = r.at("shells").get<std::uint64_t>();
  m.solid_report.triangles = r.at("triangles").get<std::uint64_t>();
  m.solid_report.degenerate = r.at("degenerate").get<std::uint64_t>();
  m.solid_report.frames_whole = r.at("frames_whole").get<std::uint64_t>();
  m.solid_report.narrow = r.at("narrow").get<std::uint64_t>();
  m.solid_report.low = triple_of(r.at("low"));
  m.solid_report.high = triple_of(r.at("high"));
  for (const json& v : j.at("unit_volumes")) m.unit_volumes.push_back(bit_cast<double>(v.get<std::uint64_t>()));
  m.solid_report.volume = 0;
  for (const double v : m.unit_volumes) m.solid_report.volume += v;
}

std::string read_text(const std::string& path, const std::string& missing) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(missing);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

Json solid_settings_json(const SolidSettings& s) {
  return {{"ascii_stl", s.ascii_stl},        {"base", optional_bits(s.base)},
          {"frame", optional_bits(s.frame)}, {"min_feature_mm", bit_cast<std::uint64_t>(s.min_feature_mm)},
          {"scale", float_bits(s.scale)},    {"thickness", float_bits(s.thickness)},
          {"units", units_name(s.units)}};
}

Json manifest_json(const PartManifest& m) {
  json stats = json::array();
  for (const GenerationStats& s : m.stats) stats.push_back(manifest_stats(s));
  // Alphabetical, as manifests have always been written.
  json j = {{"anygeo_part", kManifestVersion},
            {"comment", m.comment},
            {"count", m.count},
            {"faces", m.faces},
            {"file", m.file},
            {"first_handle", m.first_handle},
            {"format", m.format},
            {"generation", m.generation},
            {"identity", m.identity},
            {"index", m.index},
            {"lines", m.lines}};
  if (!m.materials.empty()) j["materials"] = m.materials;  // manifests without materials are as they were
  j.update(json{{"measured", m.measured},
                {"outlines", m.outlines},
                {"rule_names", m.rule_names},
                {"run", m.run},
                {"seconds", m.seconds},
                {"stats", stats},
                {"units", {m.first_unit, m.end_unit, m.units}},
                {"vertices", m.vertices},
                {"weld", weld_name(m.weld)}});
  if (m.solid) j["solid"] = solid_json(m);  // manifests without solids are as they were
  return j;
}

std::string manifest_text(const PartManifest& m) { return json_text(manifest_json(m)); }

namespace {

std::runtime_error not_a_manifest(const std::string& name, const char* why) {
  return std::runtime_error(fmt::format("{}: not a part manifest of anygeo-run --part ({})", name, why));
}

}  // namespace

PartManifest parse_manifest(const std::string& text, const std::string& name) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw not_a_manifest(name, e.what());
  }
  return manifest_of(j, name);
}

PartManifest manifest_of(const Json& value, const std::string& name) {
  try {
    if (value.at("anygeo_part").get<int>() != kManifestVersion)
      throw std::runtime_error(fmt::format("{}: a part manifest of another version of anygeo", name));
    PartManifest m;
    m.index = value.at("index").get<int>();
    m.count = value.at("count").get<int>();
    const json& units = value.at("units");
    m.first_unit = units.at(0).get<std::uint64_t>();
    m.end_unit = units.at(1).get<std::uint64_t>();
    m.units = units.at(2).get<std::uint64_t>();
    m.identity = value.at("identity").get<std::string>();
    m.file = value.at("file").get<std::string>();
    m.run = value.at("run").get<std::string>();
    m.generation = value.at("generation").get<int>();
    m.rule_names = value.at("rule_names").get<std::vector<std::string>>();
    if (value.contains("materials")) m.materials = value.at("materials").get<std::vector<std::string>>();
    m.format = value.at("format").get<std::string>();
    m.comment = value.at("comment").get<std::string>();
    const std::optional<Weld> weld = weld_named(value.at("weld").get<std::string>());
    if (!weld) throw std::runtime_error(fmt::format("{}: a part manifest of an unknown weld", name));
    m.weld = *weld;
    m.outlines = value.at("outlines").get<bool>();
    m.vertices = value.at("vertices").get<std::uint64_t>();
    m.faces = value.at("faces").get<std::uint64_t>();
    m.lines = value.at("lines").get<std::uint64_t>();
    m.first_handle = value.at("first_handle").get<std::uint64_t>();
    if (value.contains("solid")) read_solid(value.at("solid"), m);
    m.measured = value.at("measured").get<bool>();
    m.seconds = value.at("seconds").get<double>();
    std::vector<GenerationStats> raw;
    for (const json& s : value.at("stats")) raw.push_back(stats_of(s));
    m.stats.resize(raw.size());
    append_stats(m.stats, raw);
    return m;
  } catch (const json::exception& e) {
    throw not_a_manifest(name, e.what());
  } catch (const std::out_of_range& e) {
    throw not_a_manifest(name, e.what());
  }
}

PartManifest read_manifest(const std::string& part) {
  if (part.size() > 5 && part.compare(part.size() - 5, 5, ".json") == 0) {
    const std::string text = read_text(part, part + ": cannot read it");
    json doc;
    try {
      doc = json::parse(text);
    } catch (const json::exception&) {
      throw std::runtime_error(part + ": not a JSON document");
    }
    if (!doc.is_object() || !doc.contains("part"))
      throw std::runtime_error(part + ": not the --stats --format json document of a run with --part K/N");
    return manifest_of(doc["part"], part);
  }
  return parse_manifest(read_text(part + ".part",
                                  part + ".part: no such manifest: " + part +
                                      " is not the file of a run with --part K/N, or its manifest was left behind"),
                        part + ".part");
}

void write_manifest(const std::string& file, const PartManifest& manifest) {
  AtomicFile out(file + ".part");
  out.write(manifest_text(manifest) + "\n");
  out.commit();
}

}  // namespace anygeo
