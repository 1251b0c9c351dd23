#include "compiler/reachability.hpp"

#include <fmt/format.h>

#include <vector>

namespace anygeo {
namespace {

// The programs that faces grown from the start reach, and the sizes those faces have. A rule
// reached makes children of each size it makes; which of them carry labels the compiled form does
// not say per child, so every size it makes counts as offered to the rules of that size: more
// reached than may be, never less, so that no rule is said unreachable that a face reaches.
struct Reach {
  std::vector<bool> programs;
  std::vector<bool> sizes;
};

Reach reach_of(const Subdivision& s) {
  Reach reach{std::vector<bool>(s.rules.size(), false), std::vector<bool>(kMaxFaceSize + 1, false)};
  std::vector<std::uint32_t> next;
  const auto offer_size = [&](std::size_t size) {
    if (size > static_cast<std::size_t>(kMaxFaceSize) || reach.sizes[size]) return;
    reach.sizes[size] = true;
    for (const std::uint32_t p : s.rules_for_size[size]) next.push_back(p);
  };
  for (const Face& f : s.start) offer_size(f.size());
  while (!next.empty()) {
    const std::uint32_t p = next.back();
    next.pop_back();
    if (reach.programs[p]) continue;
    reach.programs[p] = true;
    const RuleProgram& rule = s.rules[p];
    for (int size = kMinFaceSize; size <= kMaxFaceSize; ++size)
      if (rule.children_by_size[size]) offer_size(size);
    for (const Child& c : rule.children)
      if (c.target != kBySize && c.target != kKept) next.push_back(c.target);
  }
  return reach;
}

// By rule as written (a `<P...>` rule's programs, one per size, together): how faces could come
// to it, and whether one does.
struct RuleReach {
  bool by_size = false;   // it is among the rules offered some size's unlabelled faces
  bool by_label = false;  // some child is sent to it
  bool reached = false;
};

}  // namespace

void warn_of_rules_the_start_cannot_reach(const LinkedSubdivision& linked, const Subdivision& compiled,
                                          Diagnostics& diagnostics) {
  if (!linked.start_written) return;
  const Reach reach = reach_of(compiled);
  std::vector<RuleReach> rules(linked.rules.size());
  for (const RuleProgram& p : compiled.rules) {
    if (reach.programs[p.id]) rules[p.source_rule].reached = true;
    for (const Child& c : p.children)
      if (c.target != kBySize && c.target != kKept) rules[compiled.rules[c.target].source_rule].by_label = true;
  }
  for (int size = 0; size <= kMaxFaceSize; ++size)
    for (const std::uint32_t p : compiled.rules_for_size[size]) rules[compiled.rules[p].source_rule].by_size = true;
  for (std::size_t r = 0; r < linked.rules.size(); ++r) {
    const RuleReach& how = rules[r];
    if (how.reached || !(how.by_size || how.by_label)) continue;  // never offered: the linker's warning
    const ast::Rule& rule = *linked.rules[r].rule;
    std::string why;
    if (how.by_size)
      why = rule.any_polygon ? "no face of a size it takes is made"
                             : fmt::format("no {}-gon is made", rule.corners.size());
    if (how.by_label)
      why += fmt::format("{}the rules that send faces to it (-> {}) are not reached either",
                         how.by_size ? ", and " : "", rule.name.text);
    diagnostics.warning(linked.rules[r].use,
                        fmt::format("rule {} is never reached from the start shape: {}; a mesh's faces (--start) "
                                    "may still reach it",
                                    rule.name.text, why));
  }
}

}  // namespace anygeo
