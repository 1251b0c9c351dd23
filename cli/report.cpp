#include "cli/report.hpp"

#include <cmath>
#include <cstdio>

namespace anygeo::cli {

std::string expected_by_size(const std::array<double, kMaxFaceSize + 1>& means) {
  std::vector<std::string> items;
  for (int size = 0; size <= kMaxFaceSize; ++size)
    if (means[size] >= 1e-3)
      items.push_back(fmt::format("{} {}", about(means[size]), size_name(size, std::round(means[size]) == 1 ? 1 : 2)));
  return fmt::format("{}", fmt::join(items, ", "));
}

std::string non_finite_warnings(const std::vector<GenerationStats>& stats, const std::vector<std::string>& rule_names) {
  std::string out;
  for (std::size_t g = 0; g < stats.size(); ++g) {
    if (!stats[g].non_finite) continue;
    std::vector<std::string> rules;
    for (std::size_t m = 0; m < stats[g].non_finite_by_rule.size(); ++m) {
      if (!stats[g].non_finite_by_rule[m]) continue;
      const std::string name =
          m + 1 == stats[g].non_finite_by_rule.size() ? "the start shape" : "rule " + rule_names[m];
      rules.push_back(fmt::format("{} ({})", name, stats[g].non_finite_by_rule[m]));
    }
    out += fmt::format("warning: generation {}: {} face{} with NaN or infinite coordinates, made by {}\n", g,
                       stats[g].non_finite, stats[g].non_finite == 1 ? "" : "s", fmt::join(rules, ", "));
  }
  return out;
}

std::vector<int> sizes_in(const std::vector<GenerationStats>& stats) {
  std::vector<int> sizes;
  for (int size = 0; size <= kMaxFaceSize; ++size)
    for (const GenerationStats& s : stats)
      if (s.faces_by_size[size]) {
        sizes.push_back(size);
        break;
      }
  return sizes;
}

std::string format_stats(const std::vector<GenerationStats>& stats) {
  const std::vector<int> sizes = sizes_in(stats);
  std::string out = fmt::format("{:>3} {:>12}", "g", "faces");
  for (int size : sizes) out += fmt::format(" {:>11}", size_abbreviation(size));
  const auto& c = kMeasureColumns;
  out += fmt::format(" {:>13} {:>13} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>9}\n", c[0], c[1], c[2], c[3], c[4],
                     c[5], c[6], c[7], c[8]);
  for (std::size_t g = 0; g < stats.size(); ++g) {
    const GenerationStats& s = stats[g];
    out += fmt::format("{:>3} {:>12}", g, s.faces);
    for (int size : sizes) out += fmt::format(" {:>11}", s.faces_by_size[size]);
    out += fmt::format(" {:>13} {:>13} {:>11.5g} {:>11.5g} {:>11.5g} {:>11.5g} {:>11.5g} {:>11.5g} {:>9.2f}\n",
                       s.corners, s.all_nodes, s.min_area, s.max_area, s.min_perimeter, s.max_perimeter,
                       s.min_jaggedness, s.max_jaggedness, s.seconds * 1e3);
  }
  return out;
}

std::vector<std::string> writer_warnings(const Writer& writer, const Options& o) {
  if (const std::optional<SolidReport> report = writer.solid_report(); report && o.solid)
    return solid_warnings(*report, *o.solid);
  if (const std::optional<CutSheetReport> report = writer.cut_sheet_report(); report && o.cut_sheet)
    return cut_sheet_warnings(*report, *o.cut_sheet);
  return {};
}

void print_warnings(const std::vector<std::string>& warnings) {
  std::fflush(stdout);  // after the summary, whatever stdout is
  for (const std::string& warning : warnings) fmt::print(stderr, "anygeo-run: warning: {}\n", warning);
}

void commit_all(std::initializer_list<Writer*> writers, const Options& o) {
  for (Writer* w : writers) {
    if (!w) continue;
    try {
      w->commit();
    } catch (...) {
      print_warnings(writer_warnings(*w, o));
      throw;
    }
  }
}

void print_error_count(std::size_t errors, const std::string& file) {
  fmt::print(stderr, "{} error{} in {}\n", errors, errors == 1 ? "" : "s", file);
}

std::string stats_csv(const std::vector<GenerationStats>& stats) {
  const std::vector<int> sizes = sizes_in(stats);
  std::vector<std::string> header{"g", "faces"};
  for (int size : sizes) header.push_back(size_abbreviation(size));
  header.insert(header.end(), kMeasureColumns.begin(), kMeasureColumns.end());
  std::string out = fmt::format("{}\n", fmt::join(header, ","));
  for (std::size_t g = 0; g < stats.size(); ++g) {
    const GenerationStats& s = stats[g];
    out += fmt::format("{},{}", g, s.faces);
    for (int size : sizes) out += fmt::format(",{}", s.faces_by_size[size]);
    out += fmt::format(",{},{},{},{},{},{},{},{},{}\n", s.corners, s.all_nodes, s.min_area, s.max_area, s.min_perimeter,
                       s.max_perimeter, s.min_jaggedness, s.max_jaggedness, s.seconds * 1e3);
  }
  return out;
}

}  // namespace anygeo::cli
