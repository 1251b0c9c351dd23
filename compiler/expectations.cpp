#include "compiler/expectations.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "api/anygeo.hpp"
#include "program/parse_number.hpp"

namespace anygeo {
namespace {

// Generations beyond this are beyond any run; a larger number is a slip of the keyboard.
constexpr int kMaxExpectedGeneration = 1000;

std::string describe_count(int what) {
  if (what == kCountAllFaces) return "faces";
  if (what == kCountNodes) return "nodes";
  return size_name(what);
}

}  // namespace

std::optional<int> counted_thing(const std::string& unit) {
  std::string word = unit;
  if (word.size() > 1 && word.back() == 's') word.pop_back();
  if (word == "face") return kCountAllFaces;
  if (word == "node") return kCountNodes;
  return size_of_name(word);
}

std::optional<Expectation> check_expectation(const ast::Expectation& block, const std::vector<std::string>& rules,
                                             Diagnostics& diagnostics) {
  const std::size_t errors = diagnostics.error_count();
  Expectation out;
  out.source = diagnostics.source();
  out.pos = block.pos;
  out.tiles = block.tiles;
  if (block.of_rule) {
    out.rule_name = block.rule.text;
    for (std::size_t i = 0; i < rules.size(); ++i)
      if (rules[i] == block.rule.text) out.rule = static_cast<int>(i);
    if (out.rule < 0) {
      diagnostics.error(block.rule.pos,
                        fmt::format("there is no rule '{}' here{}", block.rule.text,
                                    rules.empty() ? std::string()
                                                  : fmt::format(" (the rules: {})", fmt::join(rules, ", "))));
    }
    if (!block.size.empty()) {
      const auto size = parse_number<std::uint64_t>(block.size);
      if (!size || *size < static_cast<std::uint64_t>(kMinFaceSize) || *size > static_cast<std::uint64_t>(kMaxFaceSize))
        diagnostics.error(block.size_pos,
                          fmt::format("a face has {} to {} corners, not {}", kMinFaceSize, kMaxFaceSize, block.size));
      else
        out.size = static_cast<int>(*size);
    }
  } else {
    const auto generation = parse_number<std::uint64_t>(block.generation);
    if (!generation || *generation > static_cast<std::uint64_t>(kMaxExpectedGeneration))
      diagnostics.error(block.generation_pos, fmt::format("generation {} is beyond any run (at most {})",
                                                          block.generation, kMaxExpectedGeneration));
    else
      out.generation = static_cast<int>(*generation);
    if (block.tiles)
      diagnostics.error(*block.tiles, "'tiles' is a property of a rule; write it in 'expect rule NAME { ... }'");
  }
  for (const ast::ExpectedCount& c : block.counts) {
    const auto what = counted_thing(c.unit);
    const auto value = parse_number<std::uint64_t>(c.value);
    if (!what) {
      diagnostics.error(c.pos, fmt::format("cannot count '{}': the things counted are faces, nodes, triangles, quads, "
                                           "pentagons, hexagons, heptagons, octagons and N-gons (3 to {})",
                                           c.unit, kMaxFaceSize));
      continue;
    }
    if (!value) {
      diagnostics.error(c.pos, fmt::format("{} is too large for a count (at most 2^64 - 1)", c.value));
      continue;
    }
    bool repeated = false;
    for (const ExpectedCount& earlier : out.counts)
      if (earlier.what == *what) {
        diagnostics.error(c.pos, fmt::format("{} are already counted in this block", describe_count(*what)));
        diagnostics.note(earlier.pos, "counted here");
        repeated = true;
      }
    if (!repeated) out.counts.push_back({c.pos, *what, *value});
  }
  if (block.counts.empty() && !block.tiles)
    diagnostics.warning(block.pos, "this block expects nothing: give counts such as '4 triangles' or '12 nodes'");
  if (diagnostics.error_count() != errors) return std::nullopt;
  return out;
}

}  // namespace anygeo
