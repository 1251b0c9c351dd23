// What anygeo-run prints for programs (`--format json|csv`, `--diagnostics json`): the statistics,
// the check report and the compile diagnostics as documents that docs/schema/anygeo-output.schema.json
// describes. Each is one document, so that a reader can parse all of it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "api/anygeo.hpp"

namespace anygeo::cli {

// What the closing line of a run says ("generation 6: 33560 faces (...), ... peak memory 17 MB").
struct RunSummary {
  int generation = 0;
  double seconds = 0;
  long peak_memory_mb = 0;
  std::optional<std::string> output, wrote;  // the file written and the writer's "wrote ..." line
  std::optional<std::string> part;           // with --part: the part's manifest (a JSON object)
};

// The process's peak resident memory so far, in MB: what the closing line reports.
long peak_memory_mb();

std::string stats_json(const std::string& file, const std::vector<GenerationStats>& stats, const RunSummary& summary);
// One variant of a --sweep: its parameters, and what a run's stats document holds.
struct SweepRecord {
  std::vector<ParamOverride> parameters;
  std::vector<GenerationStats> stats;
  RunSummary summary;
};
// One document of every variant's record: {"parameters": {...}} and the stats document's fields.
std::string sweep_json(const std::string& file, const std::vector<SweepRecord>& variants);
// A header row, then a row per generation: the columns of the table.
std::string stats_csv(const std::vector<GenerationStats>& stats);
std::string check_json(const std::string& file, const CheckReport& report);
// --count: each generation's faces (exact, or a bound) and their mean over seeds. Counts are
// JSON integers to 2^128, past what a 64-bit reader holds; the list stops where they pass it.
std::string counts_json(const std::string& file, const std::vector<PredictedCounts>& counts);
std::string diagnostics_json(const std::string& file, const std::vector<DiagnosticRecord>& diagnostics,
                             std::size_t errors);

}  // namespace anygeo::cli
