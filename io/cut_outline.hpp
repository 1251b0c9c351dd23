// The outline a laser cuts around a panel: the boundary of the union of its faces seen in plan.
//
// Neighbouring faces do not meet exactly: a shared edge point is computed by each face from its
// own corners (in another order, so it may differ in its last bits), and a face's edge may run
// along several smaller neighbours' (T-junctions). So corners closer than a tolerance are one,
// an edge is split where another face's corner lies on it, and then each edge that two faces
// share, in opposite directions, cancels: what is left is the union's boundary, chained into
// loops. Holes (faces that `drop`, and neighbouring ones together) come out as loops of their own,
// each cut once.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace anygeo {

using Point2 = std::array<double, 2>;
using Loop = std::vector<Point2>;

// `corners` holds polygon p's corners at [starts[p], starts[p + 1]), in either winding. The
// result: outer boundaries counter-clockwise, holes clockwise, without corners that lie within
// `tolerance` of the straight line between their neighbours; in an order fixed by the input.
std::vector<Loop> union_outline(const std::vector<Point2>& corners, const std::vector<std::uint32_t>& starts,
                                double tolerance);

// Twice the loop's signed area: positive counter-clockwise.
double twice_signed_area(const Loop& loop);

}  // namespace anygeo
