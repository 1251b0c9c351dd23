#include "runtime/stats.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "runtime/face_measures.hpp"

namespace anygeo {

SeedFolds::SeedFolds(const StatsFolds& f)
    : min_area(f.min_area),
      min_perimeter(f.min_perimeter),
      min_jaggedness(f.min_jaggedness),
      max_area(f.max_area),
      max_perimeter(f.max_perimeter),
      max_jaggedness(f.max_jaggedness) {}

StatsFolds SeedFolds::state() const {
  return {min_area.state(), min_perimeter.state(), min_jaggedness.state(),
          max_area.state(), max_perimeter.state(), max_jaggedness.state()};
}

void SeedFolds::append(const SeedFolds& later) {
  min_area.append(later.min_area);
  max_area.append(later.max_area);
  min_perimeter.append(later.min_perimeter);
  max_perimeter.append(later.max_perimeter);
  min_jaggedness.append(later.min_jaggedness);
  max_jaggedness.append(later.max_jaggedness);
}

// The figures of the folds: the seed starts its minima at 100000 and its maxima at -100000.
static void read_extremes(GenerationStats& s, const SeedFolds& folds) {
  s.folds = folds.state();
  s.min_area = folds.min_area.result(100000);
  s.max_area = folds.max_area.result(-100000);
  s.min_perimeter = folds.min_perimeter.result(100000);
  s.max_perimeter = folds.max_perimeter.result(-100000);
  s.min_jaggedness = folds.min_jaggedness.result(100000);
  s.max_jaggedness = folds.max_jaggedness.result(-100000);
}

// allNodes is a sum over the faces of the generations before, so the parts' add up to the run's.
void append_stats(std::vector<GenerationStats>& earlier, const std::vector<GenerationStats>& later) {
  if (earlier.size() != later.size()) throw std::invalid_argument("statistics of different generations");
  for (std::size_t g = 0; g < earlier.size(); ++g) {
    GenerationStats& s = earlier[g];
    const GenerationStats& t = later[g];
    for (int size = 0; size <= kMaxFaceSize; ++size) s.faces_by_size[size] += t.faces_by_size[size];
    s.faces += t.faces;
    s.corners += t.corners;
    s.all_nodes += t.all_nodes;
    s.seconds += t.seconds;
    s.non_finite += t.non_finite;
    // An empty part (no face, no figures) may have none.
    s.non_finite_by_rule.resize(std::max(s.non_finite_by_rule.size(), t.non_finite_by_rule.size()));
    for (std::size_t m = 0; m < t.non_finite_by_rule.size(); ++m) s.non_finite_by_rule[m] += t.non_finite_by_rule[m];
    SeedFolds folds(s.folds);
    folds.append(SeedFolds(t.folds));
    read_extremes(s, folds);
  }
}

StatsSink::StatsSink(const Subdivision& subdivision, int generations, bool measure_geometry)
    : subdivision_(subdivision),
      measure_geometry_(measure_geometry),
      empty_{{}, {}, std::vector<std::uint64_t>(subdivision.rules.size() + 1), 0},
      generations_(generations + 1, empty_),
      area_(kVectorLanes),
      perimeter_(kVectorLanes),
      jaggedness_(kVectorLanes),
      bad_(kVectorLanes) {}

void StatsSink::append_open_level(SeedFolds& folds) const {
  for (int size = kMinFaceSize; size <= kMaxFaceSize; ++size)
    if (open_sizes_[size]) folds.append(open_[size]);
}

void StatsSink::close_level() {
  if (open_generation_ < 0) return;
  append_open_level(generations_[open_generation_].folds);
  for (int size = kMinFaceSize; size <= kMaxFaceSize; ++size)
    if (open_sizes_[size]) open_[size] = SeedFolds();
  open_sizes_.reset();
  open_generation_ = -1;
}

void StatsSink::consume(int generation, const FaceBatch& batch, std::size_t begin, std::size_t count) {
  if (generation != open_generation_) close_level();
  open_generation_ = generation;
  open_sizes_.set(static_cast<std::size_t>(batch.size()));
  SeedFolds& folds = open_[batch.size()];
  Reduction& r = generations_[generation];
  r.touched = true;
  r.faces_by_size[batch.size()] += count;
  const FaceMeasures out{area_.data(), perimeter_.data(), jaggedness_.data(), bad_.data()};
  const std::array<SeedFold<false>*, 3> minima{&folds.min_area, &folds.min_perimeter, &folds.min_jaggedness};
  const std::array<SeedFold<true>*, 3> maxima{&folds.max_area, &folds.max_perimeter, &folds.max_jaggedness};
  for (std::size_t at = begin; at < begin + count; at += kVectorLanes) {
    const std::size_t n = std::min(kVectorLanes, begin + count - at);
    // Most slices are folded as they are measured; those with a face whose measures are not
    // finite are measured into arrays first.
    if (measure_geometry_)
      if (const std::optional<Extremes<3>> e = fold_face_measures(batch, at, n)) {
        add(minima, maxima, *e);
        continue;
      }
    if (measure_faces(batch, at, n, out, measure_geometry_))
      for (std::size_t i = 0; i < n; ++i)
        if (bad_[i]) {
          const std::uint32_t rule = batch.rule_of(at + i);
          ++r.non_finite_by_rule[rule == kStartShape ? r.non_finite_by_rule.size() - 1 : rule];
        }
    if (measure_geometry_) add<3>(minima, maxima, {area_.data(), perimeter_.data(), jaggedness_.data()}, n, 2);
  }
}

std::unique_ptr<Sink> StatsSink::fork() {
  return std::make_unique<StatsSink>(subdivision_, static_cast<int>(generations_.size()) - 1, measure_geometry_);
}

void StatsSink::join(Sink& sink) {
  close_level();
  auto& part = static_cast<StatsSink&>(sink);
  part.close_level();
  for (std::size_t g = 0; g < generations_.size(); ++g) {
    Reduction& r = generations_[g];
    Reduction& p = part.generations_[g];
    if (!p.touched) continue;
    r.touched = true;
    for (int size = 0; size <= kMaxFaceSize; ++size) r.faces_by_size[size] += p.faces_by_size[size];
    for (std::size_t m = 0; m < r.non_finite_by_rule.size(); ++m) r.non_finite_by_rule[m] += p.non_finite_by_rule[m];
    r.folds.append(p.folds);
    r.nodes_made += p.nodes_made;
    p = empty_;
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
      nodes += generations_[g - 1].nodes_made;
    }
    s.all_nodes = nodes;
    s.non_finite_by_rule = r.non_finite_by_rule;
    for (std::uint64_t n : r.non_finite_by_rule) s.non_finite += n;
    SeedFolds folds = r.folds;  // and a level still open (a run cancelled in it)
    if (static_cast<int>(g) == open_generation_) append_open_level(folds);
    read_extremes(s, folds);
    s.seconds = g < seconds_per_generation.size() ? seconds_per_generation[g] : 0.0;
  }
  return out;
}

}  // namespace anygeo
