// What a rule file says its rules and generations must produce (`expect` blocks), as the compiler
// hands them on to be verified (`anygeo-run FILE --check`):
//   expect rule Q12 { 4 triangles, 1 octagon, 12 nodes, tiles }
//   expect generation 2 { 12 triangles, 16 quads, 4 pentagons, 77 nodes }
// Once any size is counted, every size not named is expected to be absent.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "api/anygeo.hpp"
#include "program/source.hpp"

namespace anygeo {

// What an expected count counts, besides faces of one size (3 and up).
inline constexpr int kCountAllFaces = 0;
inline constexpr int kCountNodes = -1;

struct ExpectedCount {
  SourcePos pos;
  int what;  // a face size, kCountAllFaces or kCountNodes
  std::uint64_t value;
};

struct Expectation {
  const Source* source = nullptr;
  SourcePos pos;
  int rule = -1;  // an index into the rules, or -1 for a generation's expectations
  std::string rule_name;
  int size = 0;  // the corners of the face the rule is applied to (`<6>`); 0 where not written
  int generation = 0;
  std::vector<ExpectedCount> counts;
  // The rule's children, applied to a regular polygon, all run counter-clockwise and their areas
  // add up to the parent's: they cover it without folding over.
  std::optional<SourcePos> tiles;

  bool counts_sizes() const {
    for (const ExpectedCount& c : counts)
      if (c.what >= kMinFaceSize) return true;
    return false;
  }
};

}  // namespace anygeo
