// `--stats`: per generation, faces by size, corners, the seed's cumulative node count (allNodes)
// and the seed's getMinMaxValues (area, perimeter, jaggedness = perimeter / area), reduced as
// the faces stream past.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "compiler/bytecode.hpp"
#include "runtime/scheduler.hpp"

namespace anygeo {

struct GenerationStats {
  std::array<std::uint64_t, kMaxFaceSize + 1> faces_by_size{};
  std::uint64_t faces = 0;
  std::uint64_t corners = 0;
  std::uint64_t all_nodes = 0;
  // The seed starts its minima at 100000 and maxima at -100000.
  float min_area = 100000, max_area = -100000;
  float min_perimeter = 100000, max_perimeter = -100000;
  float min_jaggedness = 100000, max_jaggedness = -100000;
  double seconds = 0;
};

class StatsSink final : public FaceSink {
 public:
  StatsSink(const Subdivision& subdivision, int generations, Unmatched unmatched, bool measure_geometry = true);
  void consume(int generation, const FaceBatch& batch, std::size_t begin, std::size_t count) override;

  // Fills in allNodes and the times, once the run is over.
  const std::vector<GenerationStats>& finish(const std::vector<double>& seconds_per_generation);
  const std::vector<GenerationStats>& generations() const { return stats_; }

 private:
  const Subdivision& subdivision_;
  Unmatched unmatched_;
  bool measure_geometry_;
  std::vector<GenerationStats> stats_;
  std::vector<float> area_, perimeter_, jaggedness_;
};

// The seed's allNodes grows by this much when a face of `size` corners is replaced.
std::uint64_t nodes_created(const Subdivision& subdivision, int size, Unmatched unmatched);

std::string format_stats(const std::vector<GenerationStats>& stats);

}  // namespace anygeo
