// The documents, built as values; docs/schema/anygeo-output.schema.json is their contract.
#include "api/documents.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <sys/resource.h>

#include <cmath>
#include <cstdlib>

#include "api/anygeo.hpp"
#include "program/bytecode.hpp"

namespace anygeo {
namespace {

// The shortest text that reads back to the same float32 (fmt's), held as the double it spells:
// the JSON writer's shortest double is then that text. JSON has no infinity or NaN: null.
Json float32(float v) {
  if (!std::isfinite(v)) return nullptr;
  return std::strtod(fmt::format("{}", v).c_str(), nullptr);
}

Json faces_by_size(const std::array<std::uint64_t, kMaxFaceSize + 1>& counts) {
  Json by_size = Json::object();
  for (int size = 0; size <= kMaxFaceSize; ++size)
    if (counts[size]) by_size[std::to_string(size)] = counts[size];
  return by_size;
}

Json location(const SourceLocation& at) { return {{"file", at.file}, {"line", at.line}, {"column", at.column}}; }

Json diagnostic(const DiagnosticRecord& d) {
  Json j = {{"severity", d.severity == Severity::error     ? "error"
                         : d.severity == Severity::warning ? "warning"
                                                           : "note"}};
  j.update(location(d.at));
  j["end_column"] = d.end_column ? Json(*d.end_column) : Json(nullptr);
  j["message"] = d.message;
  j["notes"] = Json::array();
  for (const DiagnosticRecord& note : d.notes) j["notes"].push_back(diagnostic(note));
  j["imported_from"] = Json::array();
  for (const SourceLocation& at : d.imported_from) j["imported_from"].push_back(location(at));
  j["fixes"] = Json::array();
  for (const FixRecord& f : d.fixes) {
    Json fix = {{"title", f.title}};
    fix.update(location(f.at));
    fix["end_column"] = f.end_column;
    fix["replacement"] = f.replacement;
    j["fixes"].push_back(std::move(fix));
  }
  return j;
}

Json diagnostics(const std::vector<DiagnosticRecord>& records) {
  Json list = Json::array();
  for (const DiagnosticRecord& d : records) list.push_back(diagnostic(d));
  return list;
}

Json range(float min, float max) { return {{"min", float32(min)}, {"max", float32(max)}}; }

}  // namespace

// WebAssembly has no resident set: its linear memory only grows, so its size is the peak.
long peak_memory_mb() {
#ifdef __EMSCRIPTEN__
  return static_cast<long>(__builtin_wasm_memory_size(0) * 65536 / (1024 * 1024));
#else
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024;
#endif
}

Json stats_document(const std::string& file, const std::vector<GenerationStats>& stats, const RunSummary& summary) {
  Json generations = Json::array();
  for (std::size_t g = 0; g < stats.size(); ++g) {
    const GenerationStats& s = stats[g];
    generations.push_back({{"g", g},
                           {"faces", s.faces},
                           {"faces_by_size", faces_by_size(s.faces_by_size)},
                           {"corners", s.corners},
                           {"all_nodes", s.all_nodes},
                           {"area", range(s.min_area, s.max_area)},
                           {"perimeter", range(s.min_perimeter, s.max_perimeter)},
                           {"jaggedness", range(s.min_jaggedness, s.max_jaggedness)},
                           {"cpu_ms", s.seconds * 1e3},
                           {"non_finite", s.non_finite}});
  }
  const GenerationStats& last = stats.back();
  Json document = {{"document", "stats"},
                   {"file", file},
                   {"generations", std::move(generations)},
                   {"summary",
                    {{"generation", summary.generation},
                     {"faces", last.faces},
                     {"faces_by_size", faces_by_size(last.faces_by_size)},
                     {"corners", last.corners},
                     {"nodes", last.all_nodes},
                     {"seconds", summary.seconds},
                     {"peak_memory_mb", summary.peak_memory_mb},
                     {"output", summary.output ? Json(*summary.output) : Json(nullptr)},
                     {"wrote", summary.wrote ? Json(*summary.wrote) : Json(nullptr)}}}};
  if (summary.part) document["part"] = *summary.part;
  return document;
}

Json sweep_document(const std::string& file, const std::vector<SweepRecord>& variants) {
  Json records = Json::array();
  for (const SweepRecord& v : variants) {
    Json parameters = Json::object();
    for (const ParamOverride& p : v.parameters) parameters[p.name] = float32(p.value);
    Json record = {{"parameters", std::move(parameters)}};
    record.update(stats_document(file, v.stats, v.summary));
    records.push_back(std::move(record));
  }
  return {{"document", "sweep"}, {"file", file}, {"variants", std::move(records)}};
}

Json symbols_json(const Analysis& analysis) {
  const auto place = [](const SymbolPlace& p) {
    return Json{{"file", p.file}, {"line", p.line}, {"column", p.column}, {"end_column", p.end_column}};
  };
  Json symbols = Json::array();
  for (const SymbolRecord& s : analysis.symbols) {
    Json uses = Json::array();
    for (const SymbolPlace& u : s.uses) uses.push_back(place(u));
    symbols.push_back({{"name", s.name},
                       {"kind", symbol_kind_name(s.kind)},
                       {"definition", place(s.definition)},
                       {"uses", uses},
                       {"detail", s.detail}});
  }
  return symbols;
}

Json symbols_document(const std::string& file, const Analysis& analysis) {
  return Json{{"file", file},
              {"diagnostics", diagnostics_document(file, analysis.compiled.diagnostics, analysis.compiled.errors)},
              {"symbols", symbols_json(analysis)}};
}

Json language_words_document() {
  const auto kind_name = [](WordKind kind) {
    switch (kind) {
      case WordKind::keyword: return "keyword";
      case WordKind::construction: return "construction";
      case WordKind::function: return "function";
      case WordKind::face_value: return "face_value";
    }
    return "";
  };
  Json words = Json::array();
  for (const LanguageWord& w : language_words())
    words.push_back({{"name", w.name}, {"kind", kind_name(w.kind)}, {"written", w.written}, {"meaning", w.meaning}});
  return words;
}

Json check_document(const std::string& file, const CheckReport& report) {
  Json results = Json::array();
  for (const ExpectationResult& r : report.results)
    results.push_back(
        {{"label", r.label}, {"expected", r.expected}, {"passed", r.passed()}, {"failures", diagnostics(r.failures)}});
  return {{"document", "check"},
          {"file", file},
          {"passed", report.passed()},
          {"failed", report.failed()},
          {"results", std::move(results)}};
}

Json diagnostics_document(const std::string& file, const std::vector<DiagnosticRecord>& records, std::size_t errors) {
  std::size_t warnings = 0;
  for (const DiagnosticRecord& d : records) warnings += d.severity == Severity::warning;
  return {{"document", "diagnostics"},
          {"file", file},
          {"errors", errors},
          {"warnings", warnings},
          {"diagnostics", diagnostics(records)}};
}

Json parameters_document(const Program& program) {
  Json out = Json::array();
  for (const Parameter& p : program.subdivision().params)
    out.push_back({{"name", p.name},
                   {"value", p.value},
                   {"default", p.default_value},
                   {"min", p.min},
                   {"max", p.max},
                   {"range_declared", p.range_declared},
                   {"line", p.pos.line}});
  return out;
}

std::string document_text(const Json& document, bool one_line) { return json_text(document, one_line ? -1 : 2) + "\n"; }

// Written by hand, not through the JSON library, whose integers end at 64 bits.
std::string counts_document_text(const std::string& file, const std::vector<PredictedCounts>& counts) {
  const auto by_size = [](const auto& of_size, auto number) {
    std::vector<std::string> items;
    for (int size = 0; size <= kMaxFaceSize; ++size)
      if (of_size[size] > 0) items.push_back(fmt::format("\"{}\": {}", size, number(of_size[size])));
    return fmt::format("{{{}}}", fmt::join(items, ", "));
  };
  const auto count = [](Count n) { return to_string(n); };
  const auto mean = [](double n) { return fmt::format("{}", n); };
  std::vector<std::string> generations;
  std::string overflow = "null";
  for (std::size_t g = 0; g < counts.size(); ++g) {
    const PredictedCounts& c = counts[g];
    if (c.overflow) {
      overflow = std::to_string(g);
      break;
    }
    // Where exact, the mean is the counts, in full as integers.
    std::string expected = "null";
    if (c.exact)
      expected = fmt::format("{{\"faces\": {}, \"faces_by_size\": {}, \"corners\": {}}}", count(c.faces),
                             by_size(c.by_size, count), count(c.corners));
    else if (c.expected)
      expected = fmt::format("{{\"faces\": {}, \"faces_by_size\": {}, \"corners\": {}}}", mean(c.expected->faces),
                             by_size(c.expected->by_size, mean), mean(c.expected->corners));
    generations.push_back(fmt::format(
        "    {{\"g\": {}, \"exact\": {}, \"faces\": {}, \"faces_by_size\": {}, \"corners\": {}, \"expected\": {}}}", g,
        c.exact, count(c.faces), by_size(c.by_size, count), count(c.corners), expected));
  }
  return fmt::format(
      "{{\n  \"document\": \"counts\",\n  \"file\": {},\n  \"generations\": [\n{}\n  ],\n  \"overflow\": {}\n}}\n",
      json_text(Json(file)), fmt::join(generations, ",\n"), overflow);
}

}  // namespace anygeo
