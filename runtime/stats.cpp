#include "runtime/stats.hpp"

#include <fmt/format.h>

#include "runtime/face_measures.hpp"

namespace anygeo {

std::uint64_t nodes_created(const Subdivision& subdivision, int size, Unmatched unmatched) {
  if (const RuleProgram* rule = subdivision.rule(size)) return rule->nodes_per_application;
  // A carried face is copied into the next generation, corners and all, as the seed copies corners.
  return unmatched == Unmatched::keep ? size : 0;
}

StatsSink::StatsSink(const Subdivision& subdivision, int generations, Unmatched unmatched, bool measure_geometry)
    : subdivision_(subdivision),
      unmatched_(unmatched),
      measure_geometry_(measure_geometry),
      stats_(generations + 1),
      area_(kVectorLanes),
      perimeter_(kVectorLanes) {}

// Processing's min(a, b) is (a < b) ? a : b and max(a, b) is (a > b) ? a : b; kept for NaN's sake.
static float seed_min(float a, float b) { return a < b ? a : b; }
static float seed_max(float a, float b) { return a > b ? a : b; }

void StatsSink::consume(int generation, const FaceBatch& batch, std::size_t begin, std::size_t count) {
  GenerationStats& s = stats_[generation];
  s.faces_by_size[batch.size()] += count;
  s.faces += count;
  s.corners += count * batch.size();
  if (!measure_geometry_) return;
  for (std::size_t at = begin; at < begin + count; at += kVectorLanes) {
    const std::size_t n = std::min(kVectorLanes, begin + count - at);
    face_areas(batch, at, n, area_.data());
    face_perimeters(batch, at, n, perimeter_.data());
    for (std::size_t i = 0; i < n; ++i) {
      const float area = area_[i], perimeter = perimeter_[i], jaggedness = perimeter / area;
      s.min_area = seed_min(s.min_area, area);
      s.max_area = seed_max(s.max_area, area);
      s.min_perimeter = seed_min(s.min_perimeter, perimeter);
      s.max_perimeter = seed_max(s.max_perimeter, perimeter);
      s.min_jaggedness = seed_min(s.min_jaggedness, jaggedness);
      s.max_jaggedness = seed_max(s.max_jaggedness, jaggedness);
    }
  }
}

const std::vector<GenerationStats>& StatsSink::finish(const std::vector<double>& seconds_per_generation) {
  std::uint64_t nodes = 0;
  for (std::size_t g = 0; g < stats_.size(); ++g) {
    if (g == 0) {
      nodes = stats_[0].corners;
    } else {
      for (int size = 0; size <= kMaxFaceSize; ++size)
        nodes += stats_[g - 1].faces_by_size[size] * nodes_created(subdivision_, size, unmatched_);
    }
    stats_[g].all_nodes = nodes;
    stats_[g].seconds = g < seconds_per_generation.size() ? seconds_per_generation[g] : 0.0;
  }
  return stats_;
}

std::string format_stats(const std::vector<GenerationStats>& stats) {
  std::vector<int> sizes;
  for (int size = 0; size <= kMaxFaceSize; ++size)
    for (const GenerationStats& s : stats)
      if (s.faces_by_size[size]) {
        sizes.push_back(size);
        break;
      }
  static const char* const names[] = {"", "", "", "tri", "quad", "pent", "hex", "hept", "oct"};
  std::string out = fmt::format("{:>3} {:>12}", "g", "faces");
  for (int size : sizes)
    out += size < 9 ? fmt::format(" {:>11}", names[size]) : fmt::format(" {:>11}", fmt::format("{}-gon", size));
  out += fmt::format(" {:>13} {:>13} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>9}\n", "corners", "allNodes",
                     "area.min", "area.max", "perim.min", "perim.max", "jagged.min", "jagged.max", "ms");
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

}  // namespace anygeo
