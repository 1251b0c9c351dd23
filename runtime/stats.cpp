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
      generations_(generations + 1),
      area_(kVectorLanes),
      perimeter_(kVectorLanes),
      jaggedness_(kVectorLanes),
      bad_(kVectorLanes) {}

void StatsSink::consume(int generation, const FaceBatch& batch, std::size_t begin, std::size_t count) {
  Reduction& r = generations_[generation];
  r.faces_by_size[batch.size()] += count;
  const FaceMeasures out{area_.data(), perimeter_.data(), jaggedness_.data(), bad_.data()};
  for (std::size_t at = begin; at < begin + count; at += kVectorLanes) {
    const std::size_t n = std::min(kVectorLanes, begin + count - at);
    if (measure_faces(batch, at, n, out, measure_geometry_))
      for (std::size_t i = 0; i < n; ++i)
        if (bad_[i]) {
          const std::uint32_t maker = batch.maker()[at + i];
          ++r.non_finite_by_maker[maker == kStartShape ? kMaxFaceSize + 1 : maker];
        }
    if (!measure_geometry_) continue;
    add(r.min_area, r.max_area, area_.data(), n);
    add(r.min_perimeter, r.max_perimeter, perimeter_.data(), n);
    add(r.min_jaggedness, r.max_jaggedness, jaggedness_.data(), n);
  }
}

std::unique_ptr<Sink> StatsSink::fork() {
  return std::make_unique<StatsSink>(subdivision_, static_cast<int>(generations_.size()) - 1, unmatched_,
                                     measure_geometry_);
}

void StatsSink::join(Sink& sink) {
  auto& part = static_cast<StatsSink&>(sink);
  for (std::size_t g = 0; g < generations_.size(); ++g) {
    Reduction& r = generations_[g];
    Reduction& p = part.generations_[g];
    for (int size = 0; size <= kMaxFaceSize; ++size) r.faces_by_size[size] += p.faces_by_size[size];
    for (std::size_t m = 0; m < r.non_finite_by_maker.size(); ++m) r.non_finite_by_maker[m] += p.non_finite_by_maker[m];
    r.min_area.append(p.min_area);
    r.max_area.append(p.max_area);
    r.min_perimeter.append(p.min_perimeter);
    r.max_perimeter.append(p.max_perimeter);
    r.min_jaggedness.append(p.min_jaggedness);
    r.max_jaggedness.append(p.max_jaggedness);
    p = Reduction{};
  }
}

std::vector<GenerationStats> StatsSink::results(const std::vector<double>& seconds_per_generation) const {
  std::vector<GenerationStats> out(generations_.size());
  std::uint64_t nodes = 0;
  for (std::size_t g = 0; g < out.size(); ++g) {
    const Reduction& r = generations_[g];
    GenerationStats& s = out[g];
    s.faces_by_size = r.faces_by_size;
    for (int size = 0; size <= kMaxFaceSize; ++size) {
      s.faces += r.faces_by_size[size];
      s.corners += r.faces_by_size[size] * size;
    }
    if (g == 0) {
      nodes = s.corners;
    } else {
      for (int size = 0; size <= kMaxFaceSize; ++size)
        nodes += out[g - 1].faces_by_size[size] * nodes_created(subdivision_, size, unmatched_);
    }
    s.all_nodes = nodes;
    s.non_finite_by_maker = r.non_finite_by_maker;
    for (std::uint64_t n : r.non_finite_by_maker) s.non_finite += n;
    // The seed starts its minima at 100000 and its maxima at -100000.
    s.min_area = r.min_area.result(100000);
    s.max_area = r.max_area.result(-100000);
    s.min_perimeter = r.min_perimeter.result(100000);
    s.max_perimeter = r.max_perimeter.result(-100000);
    s.min_jaggedness = r.min_jaggedness.result(100000);
    s.max_jaggedness = r.max_jaggedness.result(-100000);
    s.seconds = g < seconds_per_generation.size() ? seconds_per_generation[g] : 0.0;
  }
  return out;
}

}  // namespace anygeo
