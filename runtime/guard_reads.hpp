// What a guard reads, from its code, and, where it reads no more than chance, how often it holds:
// the counts' recurrence is exact where every face of a generation takes the same branch, and
// has a mean over seeds where the branch depends only on `random`.
#pragma once

#include <cstdint>
#include <vector>

#include "program/bytecode.hpp"
#include "runtime/vm.hpp"

namespace anygeo {

enum class GuardReads {
  generation,  // the generation and constants: every face of a generation takes the same branch
  chance,      // those and `random(k)`: the branch depends on the seed and the face's path only
  face,        // the face itself (`area`, `index`, ...)
};

GuardReads guard_reads(const RuleProgram& rule);

// Of the faces offered `rules` in generation g, in order, each the first whose guard holds: the
// share each rule takes, and last the share none takes. Every guard reads chance at most (an
// unguarded rule takes the rest). The shares are those of draws at evenly spaced points of each
// stream's [0, 1) (4,096 in all, across the streams the guards read), so a threshold on one
// stream is met to within 1/8,192.
std::vector<double> shares_taken(const Subdivision& subdivision, const std::vector<std::uint32_t>& rules, int g,
                                 Vm& vm);

}  // namespace anygeo
