#include "fuzz/rule_generator.hpp"

#include <fmt/format.h>

#include <vector>

namespace anygeo::fuzz {
namespace {

const char* const kNumbers[] = {"0", "0.5", "0.66", ".33f", "1", "2", "10", "-1", "1e-3", "3.4e38", "1e-40", "0.0"};

std::string scalar(ByteSource& in, const std::vector<std::string>& nodes, const std::vector<std::string>& lets, int depth) {
  switch (depth > 3 ? in.pick(3) : in.pick(9)) {
    case 0: return kNumbers[in.pick(12)];
    case 1: return nodes[in.pick(static_cast<unsigned>(nodes.size()))] + "." + "xyz"[in.pick(3)];
    case 2: return lets.empty() ? "w" : lets[in.pick(static_cast<unsigned>(lets.size()))];
    case 3: return "(" + scalar(in, nodes, lets, depth + 1) + " " + "+-*/"[in.pick(4)] + " " + scalar(in, nodes, lets, depth + 1) + ")";
    case 4: return "-" + scalar(in, nodes, lets, depth + 1);
    case 5: return "sqrt(" + scalar(in, nodes, lets, depth + 1) + ")";
    case 6: return "length_xy(" + nodes[in.pick(static_cast<unsigned>(nodes.size()))] + ")";
    case 7: return "distance(" + nodes[in.pick(static_cast<unsigned>(nodes.size()))] + ", " + nodes[in.pick(static_cast<unsigned>(nodes.size()))] + ")";
    default: return "length(" + nodes[in.pick(static_cast<unsigned>(nodes.size()))] + ")";
  }
}

}  // namespace

std::string generate_rules(ByteSource& in) {
  std::string text = "param w = " + std::string(kNumbers[in.pick(12)]) + "\n";
  if (in.pick(3) == 0) {
    text += "start {\n";
    for (unsigned f = 0, faces = 1 + in.pick(3); f < faces; ++f) {
      text += "  face";
      for (unsigned c = 0, corners = 3 + in.pick(4); c < corners; ++c)
        text += fmt::format(" ({}, {}, {})", static_cast<int>(in.pick(9)) - 4, static_cast<int>(in.pick(9)) - 4, in.pick(3));
      text += "\n";
    }
    text += "}\n";
  }
  // fuzz/targets.cpp serves "lib.rules" (a triangle rule T with a parameter w) from memory.
  if (in.pick(4) == 0) text += "import T from \"lib.rules\" (w = " + std::string(kNumbers[in.pick(12)]) + ")\n";
  const unsigned rules = 1 + in.pick(3);
  for (unsigned r = 0; r < rules; ++r) {
    const unsigned size = 3 + in.pick(6);
    std::vector<std::string> nodes, lets, faceable;
    text += fmt::format("rule R{} <", r);
    for (unsigned c = 0; c < size; ++c) {
      nodes.push_back(fmt::format("C{}", c));
      faceable.push_back(nodes.back());
      text += (c ? " " : "") + nodes.back();
    }
    text += "> {\n";
    for (unsigned s = 0, statements = in.pick(12); s < statements; ++s) {
      const std::string name = fmt::format("n{}", s);
      switch (in.pick(6)) {
        case 0:
          text += "  let " + name + " = " + scalar(in, nodes, lets, 0) + "\n";
          lets.push_back(name);
          continue;
        case 1:
          text += "  node " + name + " = edge(" + nodes[in.pick(nodes.size())] + ", " + nodes[in.pick(nodes.size())] + ", " +
                  scalar(in, nodes, lets, 2) + ")";
          break;
        case 2: {
          text += "  node " + name + " = centroid(";
          for (unsigned k = 0, n = 1 + in.pick(4); k < n; ++k) text += (k ? ", " : "") + nodes[in.pick(nodes.size())];
          text += ")";
          break;
        }
        case 3: text += "  node " + name + " = mid(" + nodes[in.pick(nodes.size())] + ", " + nodes[in.pick(nodes.size())] + ")"; break;
        case 4:
          text += "  aux " + name + " = point(" + scalar(in, nodes, lets, 2) + ", " + scalar(in, nodes, lets, 2) + ", " +
                  scalar(in, nodes, lets, 2) + ")";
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
      text += "\n";
    }
    text += "}\n";
  }
  static constexpr const char* kCounted[] = {"triangles", "quads", "pentagons", "faces", "nodes", "9-gons"};
  for (unsigned e = 0, blocks = in.pick(3); e < blocks; ++e) {
    text += in.pick(2) ? fmt::format("expect rule R{} {{", in.pick(rules + 1)) : fmt::format("expect generation {} {{", in.pick(4));
    for (unsigned c = 0, counts = in.pick(4); c < counts; ++c) text += fmt::format(" {} {},", in.pick(20), kCounted[in.pick(6)]);
    text += in.pick(2) ? " tiles }\n" : " }\n";
  }
  if (in.pick(8) == 0) text.insert(in.pick(static_cast<unsigned>(text.size())), 1, "{}()<>,=.+#\n\x80"[in.pick(13)]);
  return text;
}

}  // namespace anygeo::fuzz
