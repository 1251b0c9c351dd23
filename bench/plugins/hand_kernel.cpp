#include "bench/plugins/hand_kernel.hpp"

#include <cmath>

namespace anygeo::bench {
namespace {

struct P {
  float x, y, z;
};

// The planes of corner c of faces begin.. of a batch, and of a child's corners in the next
// generation, resolved before the lane loop so that the loop body is plain loads and stores.
struct Planes {
  const float* x;
  const float* y;
  const float* z;
  P at(std::size_t i) const { return {x[i], y[i], z[i]}; }
};
struct Target {
  float* x;
  float* y;
  float* z;
  void put(std::size_t i, P p) const {
    x[i] = p.x;
    y[i] = p.y;
    z[i] = p.z;
  }
};
inline Planes corner(const FaceBatch& b, int c, std::size_t begin) {
  return {b.plane(c * 3) + begin, b.plane(c * 3 + 1) + begin, b.plane(c * 3 + 2) + begin};
}
inline P edge(P a, P b, float w, float s) {
  const float v = 1 - w;
  return {w * a.x + v * b.x, w * a.y + v * b.y, w * a.z + v * b.z + s};
}
inline float shift(P a) { return std::sqrt(a.x * a.x + a.y * a.y) / 10; }

// The rule that makes the children, the generation they are made in, and whether they take their
// parents' roots (FaceAttributes::origins), as the VM's children do.
struct Made {
  std::uint32_t rule, generation;
  bool origins;
};

// Child `child` of lane i goes to lane at + child*n + i of its batch, as the VM's EMIT puts it.
template <int Size, int Children>
struct Out {
  Target t[Children][Size];
  Out(FaceBatch& batch, std::size_t n, const FaceBatch& in, std::size_t begin, Made made) {
    const std::size_t at = batch.count();
    for (int child = 0; child < Children; ++child)
      for (int c = 0; c < Size; ++c)
        t[child][c] = {batch.plane(c * 3) + at + child * n, batch.plane(c * 3 + 1) + at + child * n,
                       batch.plane(c * 3 + 2) + at + child * n};
    batch.grow_children(Children, n, made.rule, made.origins ? in.root() + begin : nullptr, made.generation);
  }
  // Always inlined: GCC's identical-code folding otherwise merges put<0> of Out<3, 3> and of
  // Out<3, 4>, inlines the merged one into t9 and warns that Out<3, 4> overruns t9's Out<3, 3>.
  template <int Child, typename... Ps>
  [[gnu::always_inline]] void put(std::size_t i, Ps... corners) const {
    static_assert(Child < Children && sizeof...(Ps) == Size);
    int c = 0;
    (t[Child][c++].put(i, corners), ...);
  }
};

void q12(const FaceBatch& in, std::size_t begin, std::size_t n, Level& out, Made made) {
  const Out<3, 4> tri(out[3], n, in, begin, made);
  const Out<8, 1> oct(out[8], n, in, begin, made);
  const Planes pa = corner(in, 0, begin), pb = corner(in, 1, begin), pc = corner(in, 2, begin),
               pd = corner(in, 3, begin);
  const float w1 = 0.66f, w2 = 0.33f;
#pragma GCC ivdep
  for (std::size_t i = 0; i < n; ++i) {
    const P A = pa.at(i), B = pb.at(i), C = pc.at(i), D = pd.at(i);
    const float s = shift(A);
    const P ab1 = edge(A, B, w1, s), ab2 = edge(A, B, w2, s), bc1 = edge(B, C, w1, s), bc2 = edge(B, C, w2, s);
    const P cd1 = edge(C, D, w1, s), cd2 = edge(C, D, w2, s), da1 = edge(D, A, w1, s), da2 = edge(D, A, w2, s);
    tri.put<0>(i, A, ab1, da2);
    tri.put<1>(i, B, bc1, ab2);
    tri.put<2>(i, C, cd1, bc2);
    tri.put<3>(i, D, da1, cd2);
    oct.put<0>(i, ab1, ab2, bc1, bc2, cd1, cd2, da1, da2);
  }
}

void t9(const FaceBatch& in, std::size_t begin, std::size_t n, Level& out, Made made) {
  // The VM emits in statement order: three quads, then three triangles.
  const Out<4, 3> quad(out[4], n, in, begin, made);
  const Out<3, 3> tri(out[3], n, in, begin, made);
  const Planes pa = corner(in, 0, begin), pb = corner(in, 1, begin), pc = corner(in, 2, begin);
  const float w1 = 0.66f, w2 = 0.33f;
#pragma GCC ivdep
  for (std::size_t i = 0; i < n; ++i) {
    const P A = pa.at(i), B = pb.at(i), C = pc.at(i);
    const float s = shift(A);
    const P ab1 = edge(A, B, w1, s), ab2 = edge(A, B, w2, s), bc1 = edge(B, C, w1, s), bc2 = edge(B, C, w2, s);
    const P ca1 = edge(C, A, w1, s), ca2 = edge(C, A, w2, s);
    const P cen{(A.x + B.x + C.x) / 3, (A.y + B.y + C.y) / 3, (A.z + B.z + C.z) / 3 + s};
    quad.put<0>(i, A, ab1, cen, ca2);
    quad.put<1>(i, B, bc1, cen, ab2);
    quad.put<2>(i, C, ca1, cen, bc2);
    tri.put<0>(i, ab1, ab2, cen);
    tri.put<1>(i, bc1, bc2, cen);
    tri.put<2>(i, ca1, ca2, cen);
  }
}

void p2(const FaceBatch& in, std::size_t begin, std::size_t n, Level& out, Made made) {
  const Out<3, 5> tri(out[3], n, in, begin, made);
  Planes p[5];
  for (int k = 0; k < 5; ++k) p[k] = corner(in, k, begin);
#pragma GCC ivdep
  for (std::size_t i = 0; i < n; ++i) {
    const P A = p[0].at(i), B = p[1].at(i), C = p[2].at(i), D = p[3].at(i), E = p[4].at(i);
    const float s = shift(A);
    const P cen{(A.x + B.x + C.x + D.x + E.x) / 5, (A.y + B.y + C.y + D.y + E.y) / 5,
                (A.z + B.z + C.z + D.z + E.z) / 5 + s};
    tri.put<0>(i, A, B, cen);
    tri.put<1>(i, B, C, cen);
    tri.put<2>(i, C, D, cen);
    tri.put<3>(i, D, E, cen);
    tri.put<4>(i, E, A, cen);
  }
}

void o10(const FaceBatch& in, std::size_t begin, std::size_t n, Level& out, Made made) {
  // Statement order: pentagon, quad, pentagon, quad, ...; each size keeps its own child index.
  const Out<5, 4> pent(out[5], n, in, begin, made);
  const Out<4, 4> quad(out[4], n, in, begin, made);
  Planes p[8];
  for (int k = 0; k < 8; ++k) p[k] = corner(in, k, begin);
  const float h = .5f;
#pragma GCC ivdep
  for (std::size_t i = 0; i < n; ++i) {
    const P A = p[0].at(i), B = p[1].at(i), C = p[2].at(i), D = p[3].at(i);
    const P E = p[4].at(i), F = p[5].at(i), G = p[6].at(i), H = p[7].at(i);
    const float s = shift(A);
    const P ab = edge(A, B, h, s), bc = edge(B, C, h, s), cd = edge(C, D, h, s), de = edge(D, E, h, s);
    const P ef = edge(E, F, h, s), fg = edge(F, G, h, s), gh = edge(G, H, h, s), ha = edge(H, A, h, s);
    const P cen{(A.x + B.x + C.x + D.x + E.x + F.x + G.x + H.x) / 8,
                (A.y + B.y + C.y + D.y + E.y + F.y + G.y + H.y) / 8,
                (A.z + B.z + C.z + D.z + E.z + F.z + G.z + H.z) / 8 + s};
    auto mid = [&](P a) { return P{(a.x + cen.x) / 2, (a.y + cen.y) / 2, (a.z + cen.z) / 2 + s}; };
    const P a1 = mid(ab), c1 = mid(cd), e1 = mid(ef), g1 = mid(gh);
    pent.put<0>(i, A, B, bc, a1, ha);
    quad.put<0>(i, bc, c1, cen, a1);
    pent.put<1>(i, C, D, de, c1, bc);
    quad.put<1>(i, de, e1, cen, c1);
    pent.put<2>(i, E, F, fg, e1, de);
    quad.put<2>(i, fg, g1, cen, e1);
    pent.put<3>(i, G, H, ha, g1, fg);
    quad.put<3>(i, ha, a1, cen, g1);
  }
}

}  // namespace

HandKernel::HandKernel(const Subdivision& subdivision) {
  for (int size : {3, 4, 5, 8}) rules_[size] = subdivision.rule(size)->id;
}

void HandKernel::expand(const RuleProgram&, const FaceBatch& in, std::size_t begin, std::size_t count, int generation,
                        const FaceAttributes& written, Level& out) {
  const auto made = [&](int size) {
    return Made{rules_[size], static_cast<std::uint32_t>(generation + 1), written.origins};
  };
  switch (in.size()) {
    case 3: t9(in, begin, count, out, made(3)); break;
    case 4: q12(in, begin, count, out, made(4)); break;
    case 5: p2(in, begin, count, out, made(5)); break;
    case 8: o10(in, begin, count, out, made(8)); break;
  }
}

}  // namespace anygeo::bench
