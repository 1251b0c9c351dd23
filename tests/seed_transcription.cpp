#include "tests/seed_transcription.hpp"

#include <cmath>

namespace anygeo::seed {

Subdivision43::Subdivision43() {
  const Node* n1 = node(-.5f, -.5f, 0, 0);
  const Node* n2 = node(.5f, -.5f, 0, 0);
  const Node* n3 = node(.5f, .5f, 0, 0);
  const Node* n4 = node(-.5f, .5f, 0, 0);
  face({n1, n2, n3, n4}, 0);
}

const Node* Subdivision43::node(float x, float y, float z, int g) {
  nodes_.push_back(std::make_unique<Node>(Node{x, y, z, g}));
  return nodes_.back().get();
}

void Subdivision43::face(std::vector<const Node*> nodes, int g) { faces_.push_back(Face{std::move(nodes), g}); }

// Processing's dist(x1, y1, x2, y2) = (float) Math.sqrt(sq(x2 - x1) + sq(y2 - y1)).
static float dist(float x1, float y1, float x2, float y2) {
  return static_cast<float>(std::sqrt(static_cast<double>((x2 - x1) * (x2 - x1) + (y2 - y1) * (y2 - y1))));
}

void Subdivision43::subdivide(int g) {
  const float w1q = 0.66f, w2q = 0.33f;  // the class fields w1, w2
  const std::size_t numberOfOldFaces = faces_.size();
  for (std::size_t h = 0; h < numberOfOldFaces; ++h) {
    const Face f = faces_[h];
    if (f.g != g) continue;
    if (f.nodes.size() == 4) {
      const Node &nA = *f.nodes[0], &nB = *f.nodes[1], &nC = *f.nodes[2], &nD = *f.nodes[3];
      const float w1 = w1q, w2 = w2q;
      const float shift = dist(nA.x, nA.y, 0, 0) / 10.0f;
      const Node* aa = node(nA.x, nA.y, nA.z, nA.g + 1);
      const Node* bb = node(nB.x, nB.y, nB.z, nB.g + 1);
      const Node* cc = node(nC.x, nC.y, nC.z, nC.g + 1);
      const Node* dd = node(nD.x, nD.y, nD.z, nD.g + 1);
      const Node* ab1 =
          node(w1 * nA.x + (1 - w1) * nB.x, w1 * nA.y + (1 - w1) * nB.y, w1 * nA.z + (1 - w1) * nB.z + shift, g + 1);
      const Node* ab2 =
          node(w2 * nA.x + (1 - w2) * nB.x, w2 * nA.y + (1 - w2) * nB.y, w2 * nA.z + (1 - w2) * nB.z + shift, g + 1);
      const Node* bc1 =
          node(w1 * nB.x + (1 - w1) * nC.x, w1 * nB.y + (1 - w1) * nC.y, w1 * nB.z + (1 - w1) * nC.z + shift, g + 1);
      const Node* bc2 =
          node(w2 * nB.x + (1 - w2) * nC.x, w2 * nB.y + (1 - w2) * nC.y, w2 * nB.z + (1 - w2) * nC.z + shift, g + 1);
      const Node* cd1 =
          node(w1 * nC.x + (1 - w1) * nD.x, w1 * nC.y + (1 - w1) * nD.y, w1 * nC.z + (1 - w1) * nD.z + shift, g + 1);
      const Node* cd2 =
          node(w2 * nC.x + (1 - w2) * nD.x, w2 * nC.y + (1 - w2) * nD.y, w2 * nC.z + (1 - w2) * nD.z + shift, g + 1);
      const Node* da1 =
          node(w1 * nD.x + (1 - w1) * nA.x, w1 * nD.y + (1 - w1) * nA.y, w1 * nD.z + (1 - w1) * nA.z + shift, g + 1);
      const Node* da2 =
          node(w2 * nD.x + (1 - w2) * nA.x, w2 * nD.y + (1 - w2) * nA.y, w2 * nD.z + (1 - w2) * nA.z + shift, g + 1);
      face({aa, ab1, da2}, g + 1);
      face({bb, bc1, ab2}, g + 1);
      face({cc, cd1, bc2}, g + 1);
      face({dd, da1, cd2}, g + 1);
      face({ab1, ab2, bc1, bc2, cd1, cd2, da1, da2}, g + 1);
    } else if (f.nodes.size() == 3) {
      const Node &nA = *f.nodes[0], &nB = *f.nodes[1], &nC = *f.nodes[2];
      const float w1 = .66f, w2 = .33f;
      const float shift = dist(nA.x, nA.y, 0, 0) / 10.0f;
      const Node* aa = node(nA.x, nA.y, nA.z, nA.g + 1);
      const Node* bb = node(nB.x, nB.y, nB.z, nB.g + 1);
      const Node* cc = node(nC.x, nC.y, nC.z, nC.g + 1);
      const Node* ab1 =
          node(w1 * nA.x + (1 - w1) * nB.x, w1 * nA.y + (1 - w1) * nB.y, w1 * nA.z + (1 - w1) * nB.z + shift, g + 1);
      const Node* ab2 =
          node(w2 * nA.x + (1 - w2) * nB.x, w2 * nA.y + (1 - w2) * nB.y, w2 * nA.z + (1 - w2) * nB.z + shift, g + 1);
      const Node* bc1 =
          node(w1 * nB.x + (1 - w1) * nC.x, w1 * nB.y + (1 - w1) * nC.y, w1 * nB.z + (1 - w1) * nC.z + shift, g + 1);
      const Node* bc2 =
          node(w2 * nB.x + (1 - w2) * nC.x, w2 * nB.y + (1 - w2) * nC.y, w2 * nB.z + (1 - w2) * nC.z + shift, g + 1);
      const Node* ca1 =
          node(w1 * nC.x + (1 - w1) * nA.x, w1 * nC.y + (1 - w1) * nA.y, w1 * nC.z + (1 - w1) * nA.z + shift, g + 1);
      const Node* ca2 =
          node(w2 * nC.x + (1 - w2) * nA.x, w2 * nC.y + (1 - w2) * nA.y, w2 * nC.z + (1 - w2) * nA.z + shift, g + 1);
      const Node* cen =
          node((nA.x + nB.x + nC.x) / 3, (nA.y + nB.y + nC.y) / 3, (nA.z + nB.z + nC.z) / 3 + shift, g + 2);
      face({aa, ab1, cen, ca2}, g + 1);
      face({bb, bc1, cen, ab2}, g + 1);
      face({cc, ca1, cen, bc2}, g + 1);
      face({ab1, ab2, cen}, g + 1);
      face({bc1, bc2, cen}, g + 1);
      face({ca1, ca2, cen}, g + 1);
    } else if (f.nodes.size() == 5) {
      const Node &nA = *f.nodes[0], &nB = *f.nodes[1], &nC = *f.nodes[2], &nD = *f.nodes[3], &nE = *f.nodes[4];
      const float shift = dist(nA.x, nA.y, 0, 0) / 10.0f;
      const Node* aa = node(nA.x, nA.y, nA.z, nA.g + 1);
      const Node* bb = node(nB.x, nB.y, nB.z, nB.g + 1);
      const Node* cc = node(nC.x, nC.y, nC.z, nC.g + 1);
      const Node* dd = node(nD.x, nD.y, nD.z, nD.g + 1);
      const Node* ee = node(nE.x, nE.y, nE.z, nE.g + 1);
      const Node* cen = node((nA.x + nB.x + nC.x + nD.x + nE.x) / 5, (nA.y + nB.y + nC.y + nD.y + nE.y) / 5,
                             (nA.z + nB.z + nC.z + nD.z + nE.z) / 5 + shift, g + 1);
      face({aa, bb, cen}, g + 1);
      face({bb, cc, cen}, g + 1);
      face({cc, dd, cen}, g + 1);
      face({dd, ee, cen}, g + 1);
      face({ee, aa, cen}, g + 1);
    } else if (f.nodes.size() == 8) {
      const Node &nA = *f.nodes[0], &nB = *f.nodes[1], &nC = *f.nodes[2], &nD = *f.nodes[3];
      const Node &nE = *f.nodes[4], &nF = *f.nodes[5], &nG = *f.nodes[6], &nH = *f.nodes[7];
      const float w1 = .5f;
      const float shift = dist(nA.x, nA.y, 0, 0) / 10.0f;
      const Node* aa = node(nA.x, nA.y, nA.z, nA.g + 1);
      const Node* bb = node(nB.x, nB.y, nB.z, nB.g + 1);
      const Node* cc = node(nC.x, nC.y, nC.z, nC.g + 1);
      const Node* dd = node(nD.x, nD.y, nD.z, nD.g + 1);
      const Node* ee = node(nE.x, nE.y, nE.z, nE.g + 1);
      const Node* ff = node(nF.x, nF.y, nF.z, nF.g + 1);
      const Node* gg = node(nG.x, nG.y, nG.z, nG.g + 1);
      const Node* hh = node(nH.x, nH.y, nH.z, nH.g + 1);
      const Node* ab =
          node(w1 * nA.x + (1 - w1) * nB.x, w1 * nA.y + (1 - w1) * nB.y, w1 * nA.z + (1 - w1) * nB.z + shift, g + 1);
      const Node* bc =
          node(w1 * nB.x + (1 - w1) * nC.x, w1 * nB.y + (1 - w1) * nC.y, w1 * nB.z + (1 - w1) * nC.z + shift, g + 1);
      const Node* cd =
          node(w1 * nC.x + (1 - w1) * nD.x, w1 * nC.y + (1 - w1) * nD.y, w1 * nC.z + (1 - w1) * nD.z + shift, g + 1);
      const Node* de =
          node(w1 * nD.x + (1 - w1) * nE.x, w1 * nD.y + (1 - w1) * nE.y, w1 * nD.z + (1 - w1) * nE.z + shift, g + 1);
      const Node* ef =
          node(w1 * nE.x + (1 - w1) * nF.x, w1 * nE.y + (1 - w1) * nF.y, w1 * nE.z + (1 - w1) * nF.z + shift, g + 1);
      const Node* fg =
          node(w1 * nF.x + (1 - w1) * nG.x, w1 * nF.y + (1 - w1) * nG.y, w1 * nF.z + (1 - w1) * nG.z + shift, g + 1);
      const Node* gh =
          node(w1 * nG.x + (1 - w1) * nH.x, w1 * nG.y + (1 - w1) * nH.y, w1 * nG.z + (1 - w1) * nH.z + shift, g + 1);
      const Node* ha =
          node(w1 * nH.x + (1 - w1) * nA.x, w1 * nH.y + (1 - w1) * nA.y, w1 * nH.z + (1 - w1) * nA.z + shift, g + 1);
      const Node* cen = node((nA.x + nB.x + nC.x + nD.x + nE.x + nF.x + nG.x + nH.x) / 8,
                             (nA.y + nB.y + nC.y + nD.y + nE.y + nF.y + nG.y + nH.y) / 8,
                             (nA.z + nB.z + nC.z + nD.z + nE.z + nF.z + nG.z + nH.z) / 8 + shift, g + 1);
      const Node* a1 = node((ab->x + cen->x) / 2.0f, (ab->y + cen->y) / 2.0f, (ab->z + cen->z) / 2.0f + shift, g + 1);
      const Node* c1 = node((cd->x + cen->x) / 2.0f, (cd->y + cen->y) / 2.0f, (cd->z + cen->z) / 2.0f + shift, g + 1);
      const Node* e1 = node((ef->x + cen->x) / 2.0f, (ef->y + cen->y) / 2.0f, (ef->z + cen->z) / 2.0f + shift, g + 1);
      const Node* g1 = node((gh->x + cen->x) / 2.0f, (gh->y + cen->y) / 2.0f, (gh->z + cen->z) / 2.0f + shift, g + 1);
      face({aa, bb, bc, a1, ha}, g + 1);
      face({bc, c1, cen, a1}, g + 1);
      face({cc, dd, de, c1, bc}, g + 1);
      face({de, e1, cen, c1}, g + 1);
      face({ee, ff, fg, e1, de}, g + 1);
      face({fg, g1, cen, e1}, g + 1);
      face({gg, hh, ha, g1, fg}, g + 1);
      face({ha, a1, cen, g1}, g + 1);
    }
  }
}

}  // namespace anygeo::seed

namespace anygeo::seed {

static float determinant(float a, float b, float c, float d, float e, float f, float g, float h, float i) {
  return (a * e * i - a * f * h - b * d * i + b * f * g + c * d * h - c * e * g);
}

// Processing's pow(x, 2) is (float) Math.pow(x, 2): the double square of a float is exact, so
// rounding it to float gives x * x.
static float pow2(float x) { return static_cast<float>(static_cast<double>(x) * static_cast<double>(x)); }

static float triangleArea(float xa, float ya, float za, float xb, float yb, float zb, float xc, float yc, float zc) {
  return .5f * static_cast<float>(std::sqrt(static_cast<double>(pow2(determinant(xa, xb, xc, ya, yb, yc, 1, 1, 1)) +
                                                                pow2(determinant(ya, yb, yc, za, zb, zc, 1, 1, 1)) +
                                                                pow2(determinant(za, zb, zc, xa, xb, xc, 1, 1, 1)))));
}

static float tri(const Node* a, const Node* b, const Node* c) {
  return triangleArea(a->x, a->y, a->z, b->x, b->y, b->z, c->x, c->y, c->z);
}

float area(const Face& f) {
  const auto& n = f.nodes;
  float area = 0;
  if (n.size() == 3) area = tri(n[0], n[1], n[2]);
  if (n.size() == 4) area = tri(n[0], n[1], n[2]) + tri(n[2], n[3], n[0]);
  if (n.size() == 5) area = tri(n[0], n[1], n[2]) + tri(n[2], n[4], n[0]) + tri(n[2], n[3], n[4]);
  if (n.size() == 8)
    area = tri(n[0], n[1], n[2]) + tri(n[0], n[2], n[3]) + tri(n[0], n[3], n[4]) + tri(n[0], n[4], n[5]) +
           tri(n[0], n[5], n[6]) + tri(n[0], n[6], n[7]);
  return area;
}

float perimeter(const Face& f) {
  float perimeter = 0;
  for (std::size_t c = 0; c < f.nodes.size(); ++c) {
    const Node* n1 = f.nodes[c];
    std::size_t cplus = c + 1;
    if (cplus == f.nodes.size()) cplus = 0;
    const Node* n2 = f.nodes[cplus];
    const float dx = n2->x - n1->x, dy = n2->y - n1->y, dz = n2->z - n1->z;
    perimeter = perimeter + static_cast<float>(std::sqrt(static_cast<double>(dx * dx + dy * dy + dz * dz)));
  }
  return perimeter;
}

}  // namespace anygeo::seed
