// What the benchmarks share: medians of repetitions, a stopwatch, and runs that gather no statistics.
#pragma once

#include <algorithm>
#include <chrono>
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

}  // namespace anygeo::bench
