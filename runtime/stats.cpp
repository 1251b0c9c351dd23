#include "runtime/stats.hpp"

#include <fmt/format.h>

#include <algorithm>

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
      perimeter_(kVectorLanes),
      jaggedness_(kVectorLanes) {}

// Processing's min(a, b) is (a < b) ? a : b and max(a, b) is (a > b) ? a : b, folded left to
// right over the faces. Where a block holds no NaN the fold does not depend on the order: the
// measures are never -0 (square roots, sums and quotients of non-negative floats), so equal
// values are equal bits. Such blocks are folded in parallel lanes; a block with a NaN is folded
// one value at a time, exactly as the seed would.
static float seed_min(float a, float b) { return a < b ? a : b; }
static float seed_max(float a, float b) { return a > b ? a : b; }

static void fold_extremes(const float* __restrict v, std::size_t n, float& lo, float& hi) {
  constexpr std::size_t kLanes = 16;
  std::size_t i = 0;
  int nans = 0;
  for (std::size_t k = 0; k < n; ++k) nans += v[k] != v[k];
  if (nans == 0) {
    float lanes_lo[kLanes], lanes_hi[kLanes];
    for (std::size_t j = 0; j < kLanes; ++j) lanes_lo[j] = lo, lanes_hi[j] = hi;
    for (; i + kLanes <= n; i += kLanes) {
      const float* __restrict block = v + i;
      for (std::size_t j = 0; j < kLanes; ++j) {
        lanes_lo[j] = block[j] < lanes_lo[j] ? block[j] : lanes_lo[j];
        lanes_hi[j] = block[j] > lanes_hi[j] ? block[j] : lanes_hi[j];
      }
    }
    for (std::size_t j = 0; j < kLanes; ++j) {
      lo = seed_min(lo, lanes_lo[j]);
      hi = seed_max(hi, lanes_hi[j]);
    }
  }
  for (; i < n; ++i) {
    lo = seed_min(lo, v[i]);
    hi = seed_max(hi, v[i]);
  }
}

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
    for (std::size_t i = 0; i < n; ++i) jaggedness_[i] = perimeter_[i] / area_[i];
    fold_extremes(area_.data(), n, s.min_area, s.max_area);
    fold_extremes(perimeter_.data(), n, s.min_perimeter, s.max_perimeter);
    fold_extremes(jaggedness_.data(), n, s.min_jaggedness, s.max_jaggedness);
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
                     "area.min", "area.max", "perim.min", "perim.max", "jagged.min", "jagged.max", "expand ms");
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
