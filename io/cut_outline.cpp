#include "io/cut_outline.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

namespace anygeo {
namespace {

// A uniform grid of corners, for the corners near a point or along an edge.
class Grid {
 public:
  // For corners numbered from 0 to `corners`, added in that order.
  Grid(double cell, std::size_t corners) : cell_(cell) {
    cells_.reserve(corners);
    next_.reserve(corners);
  }
  void add(const Point2& p, std::uint32_t id) {
    next_.resize(std::max<std::size_t>(next_.size(), id + 1), kNone);
    const auto [cell, fresh] = cells_.try_emplace(key(cell_of(p[0]), cell_of(p[1])), Chain{id, id});
    if (fresh) return;
    next_[cell->second.last] = id;
    cell->second.last = id;
  }
  // Calls visit(id) for every corner in the 3 x 3 cells around p.
  template <class Visit>
  void around(const Point2& p, Visit&& visit) const {
    const std::int64_t x = cell_of(p[0]), y = cell_of(p[1]);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy) visit_cell(x + dx, y + dy, visit);
  }
  // Calls visit(id) for every corner within `margin` of the segment from a to b (and some more
  // beyond it), each once: the segment in pieces of at most a cell, the cells of each piece's
  // box grown by the margin, those a piece shares with the one before visited once.
  template <class Visit>
  void along(const Point2& a, const Point2& b, double margin, Visit&& visit) const {
    const int pieces =
        std::max(1, static_cast<int>(std::ceil(std::max(std::fabs(b[0] - a[0]), std::fabs(b[1] - a[1])) / cell_)));
    std::array<std::int64_t, 4> before{1, 0, 1, 0};  // x0, x1, y0, y1 of the piece before: none
    for (int k = 0; k < pieces; ++k) {
      const double t0 = static_cast<double>(k) / pieces, t1 = static_cast<double>(k + 1) / pieces;
      const Point2 p{a[0] + t0 * (b[0] - a[0]), a[1] + t0 * (b[1] - a[1])};
      const Point2 q = k + 1 == pieces ? b : Point2{a[0] + t1 * (b[0] - a[0]), a[1] + t1 * (b[1] - a[1])};
      const std::array<std::int64_t, 4> box{cell_of(std::min(p[0], q[0]) - margin),
                                            cell_of(std::max(p[0], q[0]) + margin),
                                            cell_of(std::min(p[1], q[1]) - margin),
                                            cell_of(std::max(p[1], q[1]) + margin)};
      for (std::int64_t x = box[0]; x <= box[1]; ++x)
        for (std::int64_t y = box[2]; y <= box[3]; ++y)
          if (x < before[0] || x > before[1] || y < before[2] || y > before[3]) visit_cell(x, y, visit);
      before = box;
    }
  }

 private:
  template <class Visit>
  void visit_cell(std::int64_t x, std::int64_t y, Visit& visit) const {
    if (const auto found = cells_.find(key(x, y)); found != cells_.end())
      for (std::uint32_t id = found->second.first; id != kNone; id = next_[id]) visit(id);
  }
  std::int64_t cell_of(double v) const { return static_cast<std::int64_t>(std::floor(v / cell_)); }
  static std::uint64_t key(std::int64_t x, std::int64_t y) {
    return static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ULL ^ static_cast<std::uint64_t>(y);
  }
  // A cell's corners in the order they were added, chained through next_: no allocation per cell,
  // where the weld's cells (the tolerance wide) hold one corner each.
  struct Chain {
    std::uint32_t first, last;
  };
  static constexpr std::uint32_t kNone = UINT32_MAX;
  double cell_;
  std::unordered_map<std::uint64_t, Chain> cells_;
  std::vector<std::uint32_t> next_;  // by corner: the next in its cell
};

double cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

double distance(const Point2& a, const Point2& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]));
}

// Corners closer than the tolerance made one, the first of them standing for all.
struct Welded {
  std::vector<Point2> points;
  std::vector<std::uint32_t> of_corner;
};

Welded weld(const std::vector<Point2>& corners, double tolerance) {
  Welded w;
  Grid grid(tolerance, corners.size());
  w.of_corner.reserve(corners.size());
  for (const Point2& p : corners) {
    std::uint32_t same = UINT32_MAX;
    grid.around(p, [&](std::uint32_t id) {
      if (same == UINT32_MAX && distance(w.points[id], p) <= tolerance) same = id;
    });
    if (same == UINT32_MAX) {
      same = static_cast<std::uint32_t>(w.points.size());
      w.points.push_back(p);
      grid.add(p, same);
    }
    w.of_corner.push_back(same);
  }
  return w;
}

// Each polygon's edges, counter-clockwise, split at every other corner that lies on them.
std::vector<std::array<std::uint32_t, 2>> split_edges(const Welded& w, const std::vector<std::uint32_t>& starts,
                                                      double tolerance) {
  std::vector<std::array<std::uint32_t, 2>> edges;
  std::vector<double> lengths;
  for (std::size_t p = 0; p + 1 < starts.size(); ++p)
    for (std::uint32_t c = starts[p]; c < starts[p + 1]; ++c) {
      const std::uint32_t next = c + 1 == starts[p + 1] ? starts[p] : c + 1;
      lengths.push_back(distance(w.points[w.of_corner[c]], w.points[w.of_corner[next]]));
    }
  // Cells about as long as the median edge: the seed's faces span orders of magnitude in size, and
  // cells as long as the mean edge would each hold hundreds of the smallest faces' corners.
  std::nth_element(lengths.begin(), lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2), lengths.end());
  Grid grid(std::max(lengths.empty() ? 1.0 : lengths[lengths.size() / 2], 4 * tolerance), w.points.size());
  for (std::uint32_t id = 0; id < w.points.size(); ++id) grid.add(w.points[id], id);
  std::vector<std::pair<double, std::uint32_t>> on_edge;
  std::vector<std::uint32_t> polygon;
  for (std::size_t p = 0; p + 1 < starts.size(); ++p) {
    polygon.clear();
    for (std::uint32_t c = starts[p]; c < starts[p + 1]; ++c)
      if (polygon.empty() || polygon.back() != w.of_corner[c]) polygon.push_back(w.of_corner[c]);
    while (polygon.size() > 1 && polygon.back() == polygon.front()) polygon.pop_back();
    if (polygon.size() < 3) continue;
    double twice = 0;
    for (std::size_t i = 0; i < polygon.size(); ++i)
      twice += cross({0, 0}, w.points[polygon[i]], w.points[polygon[(i + 1) % polygon.size()]]);
    if (twice < 0) std::reverse(polygon.begin(), polygon.end());
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const std::uint32_t a = polygon[i], b = polygon[(i + 1) % polygon.size()];
      const Point2 &pa = w.points[a], &pb = w.points[b];
      const double length = distance(pa, pb);
      on_edge.clear();
      grid.along(pa, pb, tolerance, [&](std::uint32_t id) {
        if (id == a || id == b) return;
        const Point2& q = w.points[id];
        const double along = ((q[0] - pa[0]) * (pb[0] - pa[0]) + (q[1] - pa[1]) * (pb[1] - pa[1])) / length;
        if (along <= tolerance || along >= length - tolerance) return;
        if (std::fabs(cross(pa, pb, q)) / length > tolerance) return;
        on_edge.emplace_back(along, id);
      });
      std::sort(on_edge.begin(), on_edge.end());
      std::uint32_t from = a;
      for (const auto& [along, id] : on_edge) {
        edges.push_back({from, id});
        from = id;
      }
      edges.push_back({from, b});
    }
  }
  return edges;
}

// The edge out of `at` that keeps the material on the left: the first one clockwise from the way
// back along the edge that came in (where loops touch at a corner, each stays a loop of its own).
std::size_t next_edge(const std::vector<Point2>& points, const Point2& in, std::uint32_t at,
                      const std::vector<std::size_t>& candidates,
                      const std::vector<std::array<std::uint32_t, 2>>& edges) {
  const Point2& p = points[at];
  const double back = std::atan2(in[1] - p[1], in[0] - p[0]);
  std::size_t best = candidates.front();
  double best_turn = 10;
  for (const std::size_t e : candidates) {
    const Point2& q = points[edges[e][1]];
    double turn = back - std::atan2(q[1] - p[1], q[0] - p[0]);  // clockwise from the way back
    while (turn <= 0) turn += 2 * M_PI;
    while (turn > 2 * M_PI) turn -= 2 * M_PI;
    if (turn < best_turn) {
      best_turn = turn;
      best = e;
    }
  }
  return best;
}

// Corners within the tolerance of the line between their neighbours (the T-junctions along a
// straight side) are not corners of the cut.
Loop straightened(Loop loop, double tolerance) {
  bool changed = true;
  while (changed && loop.size() > 3) {
    changed = false;
    for (std::size_t i = 0; i < loop.size() && loop.size() > 3; ++i) {
      const Point2 &a = loop[(i + loop.size() - 1) % loop.size()], &b = loop[i], &c = loop[(i + 1) % loop.size()];
      const double span = distance(a, c);
      const bool ahead = (b[0] - a[0]) * (c[0] - a[0]) + (b[1] - a[1]) * (c[1] - a[1]) > 0 &&
                         (c[0] - b[0]) * (c[0] - a[0]) + (c[1] - b[1]) * (c[1] - a[1]) > 0;
      if (span > 0 && ahead && std::fabs(cross(a, c, b)) / span <= tolerance) {
        loop.erase(loop.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
        --i;
      }
    }
  }
  return loop;
}

}  // namespace

double twice_signed_area(const Loop& loop) {
  double twice = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) twice += cross({0, 0}, loop[i], loop[(i + 1) % loop.size()]);
  return twice;
}

std::vector<Loop> union_outline(const std::vector<Point2>& corners, const std::vector<std::uint32_t>& starts,
                                double tolerance) {
  const Welded w = weld(corners, tolerance);
  // An edge two faces share runs once each way: the two cancel, and what is left bounds the union.
  // Each edge as (lower corner, higher corner, its direction), sorted so that an edge's runs meet.
  std::vector<std::array<std::uint32_t, 3>> runs;
  for (const auto& [a, b] : split_edges(w, starts, tolerance))
    if (a != b) runs.push_back({std::min(a, b), std::max(a, b), a < b ? 1u : 0u});
  std::sort(runs.begin(), runs.end());
  std::vector<std::array<std::uint32_t, 2>> boundary;
  for (std::size_t i = 0; i < runs.size();) {
    int net = 0;
    const std::size_t first = i;
    for (; i < runs.size() && runs[i][0] == runs[first][0] && runs[i][1] == runs[first][1]; ++i)
      net += runs[i][2] ? 1 : -1;
    if (net > 0) boundary.push_back({runs[first][0], runs[first][1]});
    if (net < 0) boundary.push_back({runs[first][1], runs[first][0]});
  }
  std::sort(boundary.begin(), boundary.end());
  std::vector<std::vector<std::size_t>> leaving(w.points.size());
  for (std::size_t e = 0; e < boundary.size(); ++e) leaving[boundary[e][0]].push_back(e);
  std::vector<bool> used(boundary.size(), false);
  std::vector<Loop> loops;
  std::vector<std::size_t> candidates;
  for (std::size_t first = 0; first < boundary.size(); ++first) {
    if (used[first]) continue;
    Loop loop;
    std::size_t e = first;
    while (true) {
      used[e] = true;
      const auto [from, to] = boundary[e];
      loop.push_back(w.points[from]);
      if (to == boundary[first][0]) break;
      candidates.clear();
      for (const std::size_t out : leaving[to])
        if (!used[out]) candidates.push_back(out);
      if (candidates.empty()) break;  // an open chain (faces that overlap): cut it as far as it goes
      e = next_edge(w.points, w.points[from], to, candidates, boundary);
    }
    loop = straightened(std::move(loop), tolerance);
    if (loop.size() >= 3 && std::fabs(twice_signed_area(loop)) > tolerance * tolerance)
      loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace anygeo
