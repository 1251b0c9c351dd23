// A face as a closed shell for printing: the face, its back (the face moved against its normal by
// the thickness, or dropped onto the base plane) and the walls between them; or, framed, the ring
// between the face's outline and the outline shrunk towards its centroid, with walls outside and
// inside. Every shell is a 2-manifold, its triangles wound counter-clockwise seen from outside.
//
// Faces are not planar (the seed's shift lifts nodes by different amounts), so the face is
// triangulated in its projection on the plane across its Newell normal (across z onto a base),
// by ear clipping: the catalog's pentagons and octagons are not convex at some weights, where a
// fan would cover what is not the face. The back is triangulated the same way, so the shell
// closes exactly.
//
// Why the frame's opening is the outline shrunk towards the centroid: the ring of a polygon and
// its copy scaled by s < 1 about a point c is the union of the trapezoids (p_i, p_i+1, c + s(p_i+1
// - c), c + s(p_i - c)), each inside its fan triangle (c, p_i, p_i+1). Where c sees every edge
// from inside (its distance to every edge's line is positive), those triangles tile the face
// without overlap, so the ring never crosses itself, convex face or not; an offset of the edges
// by a constant width would cross itself at the reflex corners of those pentagons and octagons.
// The ring is widest at the edges farthest from c and exactly the frame width at the nearest.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "api/anygeo.hpp"
#include "runtime/face_geometry.hpp"

namespace anygeo {

struct Shell {
  std::vector<Corner> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

enum class ShellMade {
  solid,        // the face whole
  frame,        // the ring, its opening through
  frame_whole,  // framed, but the ring would vanish or cross itself: the face whole instead
  degenerate,   // no area, collinear or repeated corners, crossing edges, a back on the face: none
};

class ShellMaker {
 public:
  explicit ShellMaker(const SolidSettings& settings);
  // The shell of one face of `size` corners into `shell` (cleared first; its room is reused).
  // `framed`: made a frame where it can be (false for a face that a `keep` carried over).
  ShellMade make(const Corner* corners, int size, bool framed, Shell& shell);
  // Of the last shell made: its narrowest wall, frame, opening or face, in the file's units.
  double narrowest() const { return narrowest_; }

 private:
  bool project(int size);
  bool flatten(const std::array<double, 3>& u, const std::array<double, 3>& v);
  bool triangulate(int size);
  void close_solid(int size, Shell& shell) const;
  bool close_frame(int size, Shell& shell);
  Corner behind(const Corner& p) const;
  SolidSettings settings_;
  std::vector<Corner> top_, back_;           // the face's corners at scale, in the shell's winding, and behind them
  std::vector<std::array<double, 2>> flat_;  // the corners projected, counter-clockwise
  std::vector<int> remaining_;
  std::vector<std::array<int, 3>> ears_;
  std::array<double, 3> normal_{};                    // unit, outward from the face's side of the shell
  double area_ = 0, perimeter_ = 0, least_area_ = 0;  // of the projection; of the face
  double narrowest_ = 0;
};

// A report of nothing yet: no shells, an empty bounding box.
SolidReport empty_solid_report();
// A later part of the file into `file`: counts added, boxes joined, and the part's units' volumes
// added one by one in the file's order, so that the sum is the same for any grouping of units.
void add_solid_report(SolidReport& file, const SolidReport& part, const std::vector<double>& unit_volumes);
// Counts a shell made (or a face left out, or framed whole) into `report`, all but its volume,
// which it returns: the writers add volumes unit by unit, so that the sum is the same for any
// grouping of units.
double record_shell(SolidReport& report, ShellMade made, const ShellMaker& maker, const Shell& shell,
                    const SolidSettings& settings);

// The volume a closed shell's triangles enclose (the divergence theorem: the signed tetrahedra
// from the origin), in double.
double shell_volume(const Shell& shell);

}  // namespace anygeo
