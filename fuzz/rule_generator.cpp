#include "fuzz/rule_generator.hpp"

#include <fmt/format.h>

#include <vector>

namespace anygeo::fuzz {
namespace {

const char* const kNumbers[] = {"0", "0.5", "0.66", ".33f", "1", "2", "10", "-1", "1e-3", "3.4e38", "1e-40", "0.0"};

// The values a rule reads from the face it is applied to.
const char* const kPerFace[] = {"generation", "area",   "perimeter", "jaggedness", "corners",
                                "index",      "random", "random(1)", "random(7)"};

std::string scalar(ByteSource& in, const std::vector<std::string>& nodes, const std::vector<std::string>& lets,
                   int depth) {
  if (in.pick(8) == 0) return kPerFace[in.pick(9)];
  switch (depth > 3 ? in.pick(3) : in.pick(9)) {
    case 0: return kNumbers[in.pick(12)];
    case 1: return nodes[in.pick(static_cast<unsigned>(nodes.size()))] + "." + "xyz"[in.pick(3)];
    case 2: return lets.empty() ? "w" : lets[in.pick(static_cast<unsigned>(lets.size()))];
    case 3:
      return "(" + scalar(in, nodes, lets, depth + 1) + " " + "+-*/"[in.pick(4)] + " " +
             scalar(in, nodes, lets, depth + 1) + ")";
    case 4: return "-" + scalar(in, nodes, lets, depth + 1);
    case 5: return "sqrt(" + scalar(in, nodes, lets, depth + 1) + ")";
    case 6: return "length_xy(" + nodes[in.pick(static_cast<unsigned>(nodes.size()))] + ")";
    case 7:
      return "distance(" + nodes[in.pick(static_cast<unsigned>(nodes.size()))] + ", " +
             nodes[in.pick(static_cast<unsigned>(nodes.size()))] + ")";
    default: return "length(" + nodes[in.pick(static_cast<unsigned>(nodes.size()))] + ")";
  }
}

// A guard: comparisons of scalars joined by and, or, not; now and then something that is no condition.
std::string condition(ByteSource& in, const std::vector<std::string>& nodes, int depth) {
  static constexpr const char* kComparisons[] = {"<", "<=", ">", ">=", "==", "!="};
  switch (depth > 2 ? 0 : in.pick(6)) {
    case 1: return condition(in, nodes, depth + 1) + " and " + condition(in, nodes, depth + 1);
    case 2: return condition(in, nodes, depth + 1) + " or " + condition(in, nodes, depth + 1);
    case 3: return "not (" + condition(in, nodes, depth + 1) + ")";
    case 4: return in.pick(4) ? "(" + condition(in, nodes, depth + 1) + ")" : scalar(in, nodes, {}, 2);
    default: return scalar(in, nodes, {}, 2) + " " + kComparisons[in.pick(6)] + " " + scalar(in, nodes, {}, 2);
  }
}

// What follows a face's corners: where the child goes, and its material.
std::string face_suffix(ByteSource& in, unsigned rules) {
  std::string text;
  if (in.pick(4) == 0) text += fmt::format(" material \"m{}\"", in.pick(3));
  switch (in.pick(8)) {
    case 0: text += fmt::format(" -> R{}", in.pick(rules + 1)); break;
    case 1: text += " -> keep"; break;
    case 2: text += " -> drop"; break;
  }
  return text;
}

// A rule for any polygon: a loop of edge points, and faces made of them, the corners or the centre.
std::string any_polygon_rule(ByteSource& in, unsigned r, unsigned rules) {
  static constexpr const char* kIndices[] = {"i", "i+1", "i-1", "0", "n-1", "2*i", "i+n"};
  const std::vector<std::string> corners = {"P[0]", "P[1]"};
  std::string text = fmt::format("rule R{} <P...>{} {{\n", r, in.pick(3) ? "" : " when " + condition(in, corners, 0));
  text += "  node c = centroid(P...)";
  if (in.pick(2)) text += " + " + scalar(in, corners, {}, 2);
  text += "\n  for i {\n";
  text += fmt::format("    node e[i] = edge(P[{}], P[{}], {})\n", kIndices[in.pick(7)], kIndices[in.pick(7)],
                      scalar(in, corners, {}, 2));
  for (unsigned f = 0, faces = in.pick(3); f < faces; ++f) {
    text += fmt::format("    face P[{}] e[{}] c", kIndices[in.pick(3)], kIndices[in.pick(7)]);
    if (in.pick(2)) text += fmt::format(" e[{}]", kIndices[in.pick(7)]);
    text += face_suffix(in, rules) + "\n";
  }
  text += "  }\n";
  if (in.pick(2)) text += std::string("  face ") + (in.pick(2) ? "e..." : "P...") + face_suffix(in, rules) + "\n";
  if (in.pick(16) == 0) text += "  face e[i] c P[0]\n";  // outside its loop
  return text + "}\n";
}

}  // namespace

std::string generate_rules(ByteSource& in) {
  std::string text = "param w = " + std::string(kNumbers[in.pick(12)]) + "\n";
  if (in.pick(3) == 0) {
    text += "start {\n";
    for (unsigned f = 0, faces = 1 + in.pick(3); f < faces; ++f) {
      text += "  face";
      for (unsigned c = 0, corners = 3 + in.pick(4); c < corners; ++c)
        text += fmt::format(" ({}, {}, {})", static_cast<int>(in.pick(9)) - 4, static_cast<int>(in.pick(9)) - 4,
                            in.pick(3));
      text += "\n";
    }
    text += "}\n";
  }
  // fuzz/targets.cpp serves "lib.rules" (a triangle rule T with a parameter w) from memory.
  if (in.pick(4) == 0) text += "import T from \"lib.rules\" (w = " + std::string(kNumbers[in.pick(12)]) + ")\n";
  const unsigned rules = 1 + in.pick(3);
  for (unsigned r = 0; r < rules; ++r) {
    if (in.pick(6) == 0) {
      text += any_polygon_rule(in, r, rules);
      continue;
    }
    const unsigned size = 3 + in.pick(6);
    std::vector<std::string> nodes, lets, faceable;
    text += fmt::format("{}rule R{} <", in.pick(5) ? "" : "default ", r);
    for (unsigned c = 0; c < size; ++c) {
      nodes.push_back(fmt::format("C{}", c));
      faceable.push_back(nodes.back());
      text += (c ? " " : "") + nodes.back();
    }
    text += in.pick(3) ? "> {\n" : "> when " + condition(in, nodes, 0) + " {\n";
    for (unsigned s = 0, statements = in.pick(12); s < statements; ++s) {
      const std::string name = fmt::format("n{}", s);
      switch (in.pick(6)) {
        case 0:
          text += "  let " + name + " = " + scalar(in, nodes, lets, 0) + "\n";
          lets.push_back(name);
          continue;
        case 1:
          text += "  node " + name + " = edge(" + nodes[in.pick(nodes.size())] + ", " + nodes[in.pick(nodes.size())] +
                  ", " + scalar(in, nodes, lets, 2) + ")";
          break;
        case 2: {
          text += "  node " + name + " = centroid(";
          for (unsigned k = 0, n = 1 + in.pick(4); k < n; ++k) text += (k ? ", " : "") + nodes[in.pick(nodes.size())];
          text += ")";
          break;
        }
        case 3:
          text +=
              "  node " + name + " = mid(" + nodes[in.pick(nodes.size())] + ", " + nodes[in.pick(nodes.size())] + ")";
          break;
        case 4:
          text += "  aux " + name + " = point(" + scalar(in, nodes, lets, 2) + ", " + scalar(in, nodes, lets, 2) +
                  ", " + scalar(in, nodes, lets, 2) + ")";
          nodes.push_back(name);
          text += "\n";
          continue;
        default: text += "  node " + name + " = " + nodes[in.pick(nodes.size())]; break;
      }
      if (in.pick(2)) text += " + " + scalar(in, nodes, lets, 2);
      text += "\n";
      nodes.push_back(name);
      faceable.push_back(name);
    }
    for (unsigned f = 0, faces = in.pick(5); f < faces; ++f) {
      // Distinct corners, mostly: the checker must catch the rest.
      std::vector<std::string> pool = faceable;
      text += "  face";
      for (unsigned c = 0, corners = 3 + in.pick(4); c < corners && !pool.empty(); ++c) {
        const unsigned i = in.pick(static_cast<unsigned>(pool.size()));
        text += " " + pool[i];
        if (in.pick(16)) pool.erase(pool.begin() + i);
      }
      text += face_suffix(in, rules) + "\n";
    }
    text += "}\n";
  }
  static constexpr const char* kCounted[] = {"triangles", "quads", "pentagons", "faces", "nodes", "9-gons"};
  for (unsigned e = 0, blocks = in.pick(3); e < blocks; ++e) {
    // A size for any rule, of any polygon or not, and out of range at times: `<2>` .. `<9>`.
    const std::string size = in.pick(2) ? fmt::format(" <{}>", 2 + in.pick(8)) : std::string();
    text += in.pick(2) ? fmt::format("expect rule R{}{} {{", in.pick(rules + 1), size)
                       : fmt::format("expect generation {} {{", in.pick(4));
    for (unsigned c = 0, counts = in.pick(4); c < counts; ++c)
      text += fmt::format(" {} {},", in.pick(20), kCounted[in.pick(6)]);
    text += in.pick(2) ? " tiles }\n" : " }\n";
  }
  if (in.pick(8) == 0) text.insert(in.pick(static_cast<unsigned>(text.size())), 1, "{}()<>,=.+#\n\x80"[in.pick(13)]);
  return text;
}

}  // namespace anygeo::fuzz
