// What a guard reads, from its code, and, where it reads no more than chance, how often it holds:
// the counts' recurrence is exact where every face of a generation takes the same branch, and
// has a mean over seeds where the branch depends only on `random`.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "program/bytecode.hpp"
#include "runtime/batch.hpp"
#include "runtime/vm.hpp"

namespace anygeo {

enum class GuardReads {
  generation,  // the generation and constants: every face of a generation takes the same branch
  chance,      // those and `random(k)`: the branch depends on the seed and the face's path only
  face,        // the face itself (`area`, `index`, ...)
};

GuardReads guard_reads(const RuleProgram& rule);

// Of the faces offered a chain of rules in generation g, each going to the first whose guard
// holds: the share each rule takes, and last the share none takes. Every guard reads chance at
// most (an unguarded rule takes the rest). The shares are those of draws at evenly spaced points
// of each stream's [0, 1) (4,096 in all, across the streams the guards read), so a threshold on
// one stream is met to within 1/8,192. Each chain's shares are measured once a generation, or
// once where no guard reads the generation; empty where the guards read too many streams.
class DrawShares {
 public:
  // Draws at this many points in all: enough for a threshold to be met to four digits, few enough
  // that every generation's shares of a file cost microseconds before its run.
  static constexpr std::size_t kDrawPoints = 4096;
  // Past this many streams in one chain's guards, two points a stream are more than kDrawPoints.
  static constexpr std::size_t kMostStreams = 12;

  explicit DrawShares(const Subdivision& subdivision) : subdivision_(subdivision), vm_(subdivision) {}
  const std::vector<double>& operator()(const std::vector<std::uint32_t>& rules, int g);

 private:
  std::vector<double> measure(const std::vector<std::uint32_t>& rules, int g);
  const std::vector<std::vector<float>>& grid_for(std::size_t streams);
  // fn(op, operands) for each instruction of the rules' guards.
  template <typename Fn>
  void each_guard_instruction(const std::vector<std::uint32_t>& rules, Fn fn) const;

  const Subdivision& subdivision_;
  Vm vm_;
  std::map<std::pair<std::vector<std::uint32_t>, int>, std::vector<double>> known_;
  std::array<FaceBatch, kMaxFaceSize + 1> faces_;                        // by size, reused: the guards read no corner
  std::array<std::vector<std::vector<float>>, kMostStreams + 1> grids_;  // by the number of streams
  std::vector<std::uint8_t> holds_;
  std::vector<std::size_t> taker_;
};

}  // namespace anygeo
