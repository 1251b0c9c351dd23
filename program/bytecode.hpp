// A compiled subdivision: one register program per rule, plus what the scheduler needs to know
// about each rule without running it (its children by size, the nodes it creates).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "program/expectation.hpp"
#include "program/face.hpp"
#include "program/limits.hpp"
#include "program/opcodes.hpp"
#include "program/source.hpp"

namespace anygeo {

// Where a node lives while its rule runs: a node that is a corner of some child face is computed
// straight into that child's slot in the next generation's batch (its "home"), so emitting that
// face copies nothing for it. Child k of size s lands at lanes count + k*n of batch s.
struct NodeHome {
  std::uint32_t reg;    // the node's first register
  std::uint32_t size;   // the child face's size
  std::uint32_t child;  // which child of that size, in statement order
  std::uint32_t corner;
};

struct RuleProgram {
  std::string name;
  std::string source_name;  // the file the rule is written in (an imported one, perhaps)
  std::uint32_t id = 0;  // its index in Subdivision::rules, recorded as the maker of its children
  int size = 0;  // corners of the faces it applies to
  SourcePos pos;
  std::vector<std::uint32_t> code;
  std::vector<float> constants;
  int register_count = 0;
  std::vector<std::string> register_names;  // "A.x", "ab1.z", "s", "t3": for the disassembler
  std::vector<std::size_t> instruction_lines;  // source line of each instruction, in code order
  std::vector<NodeHome> homes;
  std::array<int, kMaxFaceSize + 1> children_by_size{};
  // The seed's allNodes grows by this much per application: a copy of every corner, plus every
  // node the rule constructs (auxiliary ones included).
  int nodes_per_application = 0;
};

// A parameter of the compiled file (its imports' are set by it): what a front end offers as a slider.
struct Parameter {
  std::string name;
  float value = 0;          // as run: after -D, and after parameters computed from overridden ones
  float default_value = 0;  // as the file alone computes it
  // `in MIN .. MAX`, or else 0 .. 1 for a default in it, 0 .. 2x for a larger one, and -2|x| .. 2|x|
  // (at least -1 .. 1) for a negative one: a weight's range, or room either side of a length.
  float min = 0, max = 1;
  bool range_declared = false;
  SourcePos pos;
};

struct Subdivision {
  std::string source_name;
  std::vector<Parameter> params;  // in declaration order
  std::vector<RuleProgram> rules;
  std::array<int, kMaxFaceSize + 1> rule_for_size;  // index into rules, or -1
  std::vector<Face> start;
  std::vector<Expectation> expectations;  // what `anygeo-run --check` verifies

  Subdivision() { rule_for_size.fill(-1); }
  const RuleProgram* rule(int size) const {
    return size >= 0 && size <= kMaxFaceSize && rule_for_size[size] >= 0 ? &rules[rule_for_size[size]] : nullptr;
  }
};

}  // namespace anygeo
