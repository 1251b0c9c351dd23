// anygeo's machine-readable documents as values: what `--format json` and `--diagnostics json`
// print, what the studio answers and what Python's dicts are made of, built here once and for
// all of them. docs/schema/anygeo-output.schema.json describes each; every one is a whole
// document, so that a reader can parse all of it. The library's second public header: the first
// (anygeo.hpp) needs no JSON library, this one brings nlohmann's.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include "api/anygeo.hpp"

namespace anygeo {

// The one JSON flavour, keys in the order they are written, and its one writer: declared in
// io/json.hpp too, and again here so that this header stands alone on nlohmann's.
using Json = nlohmann::ordered_json;
// Compact with indent < 0, else indented by so many spaces; bytes that are not UTF-8 replaced.
std::string json_text(const Json& value, int indent = -1);

// What the closing line of a run says ("generation 6: 33560 faces (...), ... peak memory 17 MB").
struct RunSummary {
  int generation = 0;
  double seconds = 0;
  long peak_memory_mb = 0;
  std::optional<std::string> output, wrote;  // the file written and the writer's "wrote ..." line
  std::optional<Json> part;                  // with --part: the part's manifest
};

// The process's peak resident memory so far, in MB: what the closing line reports.
long peak_memory_mb();

Json stats_document(const std::string& file, const std::vector<GenerationStats>& stats, const RunSummary& summary);
// One variant of a --sweep: its parameters, and what a run's stats document holds.
struct SweepRecord {
  std::vector<ParamOverride> parameters;
  std::vector<GenerationStats> stats;
  RunSummary summary;
};
// Every variant's record: {"parameters": {...}} and the stats document's fields.
Json sweep_document(const std::string& file, const std::vector<SweepRecord>& variants);
Json check_document(const std::string& file, const CheckReport& report);
// `anygeo-run FILE --symbols`: the analysis (its diagnostics' document and every symbol with its
// definition and uses, each {file, line, column, end_column}).
Json symbols_document(const std::string& file, const Analysis& analysis);
// The symbols alone, as symbols_document lists them: what the studio's editor hovers and completes.
Json symbols_json(const Analysis& analysis);
// The language's words (language_words()), each {name, kind, written, meaning}.
Json language_words_document();
Json diagnostics_document(const std::string& file, const std::vector<DiagnosticRecord>& records, std::size_t errors);
// A part's manifest (PartManifest) as one object, floats as their bits so that they read back
// exactly: what FILE.part holds, and the "part" of a part's --stats document.
Json manifest_json(const PartManifest& manifest);
// Each `param` of the program: its value as run, default, range and line.
Json parameters_document(const Program& program);

// A document as printed: indented (on one line where a stream may go on after it), then a newline.
std::string document_text(const Json& document, bool one_line = false);

// --count: each generation's faces (exact, or a bound) and their mean over seeds. Counts are
// JSON integers to 2^128, past what a 64-bit reader holds, and past what Json holds: this one
// document is written as text. The list stops where they pass it.
std::string counts_document_text(const std::string& file, const std::vector<PredictedCounts>& counts);

}  // namespace anygeo
