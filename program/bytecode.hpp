// A compiled subdivision: one register program per rule, plus what the scheduler needs to know
// about each rule without running it (its children by size, the nodes it creates).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "api/anygeo.hpp"
#include "program/expectation.hpp"
#include "program/opcodes.hpp"
#include "program/source.hpp"

namespace anygeo {

// Where a node lives while its rule runs: a node that is a corner of child faces is computed
// straight into those children's slots in the next generation's batch (its "homes"), stored into
// each in the pass that computes it, as a hand-written rule stores a node from the register it
// computed it in; emitting a child then copies only the parent's corners. The register is its
// first home, which later instructions read. Child k of size s lands at lanes count + k*n of batch
// s. A rule's homes are ordered by register, each node's in the order of its children.
struct NodeHome {
  std::uint32_t reg;    // the node's first register
  std::uint32_t size;   // the child face's size
  std::uint32_t child;  // which child of that size, in statement order
  std::uint32_t corner;
};

// Where a child face goes in the next generation (`face ... -> Frame`): to the rules for its size
// (unlabelled), to one rule (a label, resolved to the program of the child's size), or nowhere: kept
// as it is for good (`-> keep`). A dropped child (`-> drop`) is never made, so it needs no target.
inline constexpr std::uint32_t kBySize = 0xFFFFFFFF;
inline constexpr std::uint32_t kKept = 0xFFFFFFFE;
// A face statement that names no material: the child has its parent's.
inline constexpr std::uint32_t kInheritMaterial = 0xFFFFFFFF;

// What a rule's EMIT instructions make, one entry per EMIT in code order: the k-th EMIT executed
// makes the rule's k-th child. Old files (no labels, no materials) have every entry at its default.
struct Child {
  std::uint32_t target = kBySize;
  std::uint32_t index = 0;                    // its position among the rule's face statements, dropped ones counted
  std::uint32_t material = kInheritMaterial;  // else an index into Subdivision::materials
};

struct RuleProgram {
  std::string name;
  std::string source_name;  // the file the rule is written in (an imported one, perhaps)
  std::uint32_t id = 0;     // its index in Subdivision::rules, recorded as the rule of its children
  int size = 0;             // corners of the faces it applies to
  SourcePos pos;
  std::vector<std::uint32_t> code;
  std::vector<float> constants;
  int register_count = 0;
  std::vector<std::string> register_names;     // "A.x", "ab1.z", "s", "t3": for the disassembler
  std::vector<std::size_t> instruction_lines;  // source line of each instruction, in code order
  std::vector<NodeHome> homes;
  std::vector<Child> children;  // parallel to the EMITs, in code order
  // `when CONDITION`: code over the same registers (corners, per-face values) that leaves 1 in
  // guard_result where the rule takes the face and 0 where not. Empty: no guard, it takes every face.
  std::vector<std::uint32_t> guard_code;
  std::vector<std::size_t> guard_lines;  // source line of each guard instruction
  std::uint32_t guard_result = 0;
  bool guarded() const { return !guard_code.empty(); }
  bool is_default = false;        // `default rule`: the one of its size that unlabelled faces go to
  bool any_polygon = false;       // one size's specialisation of a `<P...>` rule
  std::uint32_t source_rule = 0;  // the rule as written: specialisations of one `<P...>` rule share it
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

// What the faces of a run carry beyond their corners: only what some rule or the sink reads is
// kept up to date, so that a file written for the seed's model runs at its old speed.
struct FaceAttributes {
  bool targets = false;    // some child is labelled (a rule, `keep`): guards alone leave faces going by size
  bool indices = false;    // `index`: each face's position among its parent's children
  bool paths = false;      // `random`: each face's path hash
  bool materials = false;  // some face names a material
  // Each face's generation of making, where a face of the run may outlive its generation (kept
  // for good, or taken by no rule, and carried): set per run by the scheduler (PredictedCounts::carried), as
  // it depends on the start faces, which a run may bring (a mesh).
  bool generations = false;
  // Which rule made each face, in its batch's rule plane, and which start face it descends from:
  // read by no rule, and by every sink but one that takes a generation as it is made
  // (Sink::takes_sizes_interleaved); for such a generation a batch records the one rule that
  // made its faces (FaceBatch::rule_of) and no roots, and the faces go to that sink alone.
  bool origins = true;
};

// What code reads of the faces it runs on beyond their corners: `index` their indices, `random`
// their paths. (Neither their rule nor their root: no code reads those.)
inline FaceAttributes attributes_read(const std::vector<std::uint32_t>& code) {
  FaceAttributes reads{.origins = false};
  for (const std::uint32_t* pc = code.data(); pc < code.data() + code.size();) {
    const Op op = static_cast<Op>(*pc);
    reads.indices |= op == Op::INDEX;
    reads.paths |= op == Op::RANDOM;
    pc += instruction_length(op, pc + 1);
  }
  return reads;
}

struct Subdivision {
  std::string source_name;
  std::vector<Parameter> params;  // in declaration order
  // Every rule program: one per rule as written, and one per size for each `<P...>` rule.
  std::vector<RuleProgram> rules;
  // The rules an unlabelled face of each size is offered, in file order: the first whose guard
  // holds (or that has none) takes it; when none does, the face is unmatched (carried or dropped).
  std::array<std::vector<std::uint32_t>, kMaxFaceSize + 1> rules_for_size;
  std::vector<std::string> materials;  // names by index; 0 is "" (none)
  FaceAttributes attributes;
  std::vector<Face> start;
  std::vector<Expectation> expectations;  // what `anygeo-run --check` verifies

  Subdivision() : materials{std::string()} {}
  // The seed's dispatch: the one rule of a size, without a guard, that every face of that size
  // runs; null when faces of that size are unmatched or must be chosen among rules.
  const RuleProgram* rule(int size) const {
    if (size < 0 || size > kMaxFaceSize || rules_for_size[size].size() != 1) return nullptr;
    const RuleProgram& r = rules[rules_for_size[size][0]];
    return r.guarded() ? nullptr : &r;
  }
};

}  // namespace anygeo
