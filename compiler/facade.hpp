// Facades: subdivision files laid out as panels, in the rule language's own terms (a `.facade`
// file: parameters, then a layout and panel statements).
//
//   param bay = 3.048
//   columns 22 of bay                         # widths, left to right
//   rows (2.438, 3.048)                       # heights, bottom to top
//   panel all use "../../rules/q3_t5.rules" generation 4
//   panel columns 8..15 generation 5          # later statements override earlier ones
//   panel columns 12..22 mirror x             # the right half reflects the left
//   panel all use "../../rules/q9.rules" (w1 = 0.6 + column / 100) generation 3 + row
//
// or `mesh "building.obj"` and `panel faces 1..4 ...`. Panel statements apply in order to the
// panels they select; expressions may use `column`, `row`, `columns` and `rows` (or `face` and
// `faces`), and a generation is rounded down. A grid panel runs its subdivision on the
// subdivision's own start shape (the unit square, for the catalog), mirrored and rotated in that
// square, then scaled onto the panel's rectangle; a mesh panel runs on the mesh face, in the face's
// own frame. Each panel is a separate run: any one can change without touching the others.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compiler/checker.hpp"
#include "compiler/diagnostics.hpp"
#include "compiler/linker.hpp"
#include "program/bytecode.hpp"

namespace anygeo {

// A facade of more panels than this is a slip (a size given as a count): each panel is a run.
inline constexpr int kMaxFacadePanels = 100000;

struct FacadePanel {
  int column = 0, row = 0;  // 1-based, for grid panels
  int face = 0;             // 1-based, for mesh panels
  int subdivision = -1;     // into FacadeLayout::subdivisions
  int generation = 0;
  // Grid panels: the rectangle, from its lower left corner, and the symmetry applied in the unit
  // square before scaling onto it.
  double x = 0, y = 0, width = 1, height = 1;
  char mirror = 0;  // 'x': x -> -x, 'y': y -> -y, 0: none
  int rotate = 0;   // degrees counter-clockwise: 0, 90, 180, 270
  Face mesh_face;   // mesh panels: the face, in world coordinates
};

struct FacadeLayout {
  std::string source_name;
  // One per distinct file and arguments, with a name for its rules ("q3_t5", "q9(w1=0.61)").
  std::vector<std::unique_ptr<Subdivision>> subdivisions;
  std::vector<std::string> subdivision_names;
  std::vector<FacadePanel> panels;  // grid: row by row from the bottom, left to right
};

// Nothing when any error was reported.
std::optional<FacadeLayout> compile_facade(const Source& source, const std::vector<ParamOverride>& overrides,
                                           Diagnostics& diagnostics, const MeshReader& read_mesh,
                                           const SourceReader& read = read_rule_text);

}  // namespace anygeo
