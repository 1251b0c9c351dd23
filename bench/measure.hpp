// What the benchmarks share: medians of repetitions, a stopwatch, and a sink that only counts, so
// that a run's own time can be told from a writer's.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "api/anygeo.hpp"

namespace anygeo::bench {

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// A run that only counts, so that a comparison measures the rules, not a sink's statistics.
inline RunSettings rules_only(int generations, int threads) {
  RunSettings s;
  s.generations = generations;
  s.threads = threads;
  s.statistics = false;
  return s;
}

class CountingSink final : public Sink {
 public:
  void consume(int, const FaceBatch&, std::size_t, std::size_t count) override { faces += count; }
  std::unique_ptr<Sink> fork() override { return std::make_unique<CountingSink>(); }
  void join(Sink& part) override { faces += std::exchange(static_cast<CountingSink&>(part).faces, 0); }
  std::uint64_t faces = 0;
};

}  // namespace anygeo::bench
