// What anygeo-run prints for people: the statistics table, counts by size ("4 triangles,
// 1 octagon"), warnings about non-finite faces and the closing error count.
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "api/anygeo.hpp"
#include "api/documents.hpp"
#include "cli/options.hpp"

namespace anygeo::cli {

// "4 triangles, 1 octagon" from counts indexed by size (64- or 128-bit).
template <typename Counts>
std::string faces_by_size(const Counts& counts, bool grouped = false) {
  std::vector<std::string> items;
  for (int size = 0; size <= kMaxFaceSize; ++size)
    if (counts[size])
      items.push_back(fmt::format("{} {}", to_string(counts[size], grouped),
                                  size_name(size, static_cast<std::uint64_t>(counts[size]))));
  return fmt::format("{}", fmt::join(items, ", "));
}

// "2,380 quads, 52.5 octagons" from mean counts indexed by size; a size whose mean is
// below one face in a thousand is left out.
std::string expected_by_size(const std::array<double, kMaxFaceSize + 1>& means);

// `--stats`: a row per generation, a column per size that occurs, then the seed's measures.
std::string format_stats(const std::vector<GenerationStats>& stats);
// The sizes that occur in any generation, smallest first: the table's columns after "faces".
std::vector<int> sizes_in(const std::vector<GenerationStats>& stats);
// The table as CSV (`--format csv`): a header row, then a row per generation.
std::string stats_csv(const std::vector<GenerationStats>& stats);
// The table's columns after the sizes, as its header names them (CSV's header too).
inline constexpr std::array<const char*, 9> kMeasureColumns{"corners",    "allNodes",   "area.min",
                                                            "area.max",   "perim.min",  "perim.max",
                                                            "jagged.min", "jagged.max", "cpu ms"};

// "generation 5: 12 faces with NaN or infinite coordinates, made by R1", one line per generation
// that has any; empty when none do.
std::string non_finite_warnings(const std::vector<GenerationStats>& stats, const std::vector<std::string>& rule_names);

// An STL's, 3MF's or cut sheet's warnings ("12 faces were left out: ..."), where the writer wrote
// solids or sheets; none for the other files.
std::vector<std::string> writer_warnings(const Writer& writer, const Options& o);
// Them on stderr ("anygeo-run: warning: ..."): after the summary on stdout, which it flushes first.
void print_warnings(const std::vector<std::string>& warnings);
// Commits each writer given (null: none) in turn. One whose commit fails prints its warnings
// before the error goes on: a solid of no shell fails as it closes, and the faces its warnings
// count as left out are why.
void commit_all(std::initializer_list<Writer*> writers, const Options& o);

// "3 errors in file.rules", after the diagnostics themselves.
void print_error_count(std::size_t errors, const std::string& file);

// Prints a compilation's diagnostics on stderr, and the error count when it failed, or (`json`)
// one document of both, even when empty: whether it gave something to run.
template <typename T>
bool reported(const Compilation<T>& compiled, const std::string& file, bool json) {
  if (json) {
    // On one line: stderr may go on with a progress bar or a warning after it.
    std::fputs(document_text(diagnostics_document(file, compiled.diagnostics, compiled.errors), true).c_str(), stderr);
  } else {
    std::fputs(compiled.text.c_str(), stderr);
    if (!compiled.value) print_error_count(compiled.errors, file);
  }
  return compiled.value.has_value();
}

}  // namespace anygeo::cli
