// Runs split across machines: what --part takes, and what a part says of itself for the merge.
#include <fmt/format.h>

#include <charconv>
#include <stdexcept>

#include "api/plan_state.hpp"
#include "io/part_manifest.hpp"
#include "program/bit_cast.hpp"
#include "program/bytecode.hpp"

namespace anygeo {
namespace {

// FNV-1a, 64 bits: enough to tell runs apart, and the same on every machine.
class Hash {
 public:
  void bytes(const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) value_ = (value_ ^ p[i]) * 0x100000001b3ull;
  }
  template <typename T>
  void number(T v) {
    bytes(&v, sizeof v);
  }
  void text(const std::string& s) {
    number(s.size());
    bytes(s.data(), s.size());
  }
  std::string hex() const { return fmt::format("{:016x}", value_); }

 private:
  std::uint64_t value_ = 0xcbf29ce484222325ull;
};

// Everything a part's faces depend on: the compiled rules (parameters and -D values are in their
// constants), the start faces in the frames they run in and the way back, the generation, and how
// faces without a rule are treated, the seed `random` draws from. Names of files do not enter: a machine may keep them
// elsewhere.
std::string identity(const RunState& state) {
  Hash h;
  const Subdivision& s = state.subdivision;
  h.number(s.rules.size());
  for (const RuleProgram& r : s.rules) {
    h.text(r.name);
    h.number(r.size);
    h.number(r.code.size());
    h.bytes(r.code.data(), r.code.size() * sizeof(r.code[0]));
    h.number(r.constants.size());
    for (float c : r.constants) h.number(bit_cast<std::uint32_t>(c));
    h.number(r.register_count);
    h.number(r.nodes_per_application);
    for (int c : r.children_by_size) h.number(c);
    h.number(r.guard_code.size());
    h.bytes(r.guard_code.data(), r.guard_code.size() * sizeof(r.guard_code[0]));
    for (const Child& c : r.children) {
      h.number(c.target);
      h.number(c.index);
      h.number(c.material);
    }
  }
  for (const auto& chain : s.rules_for_size) {
    h.number(chain.size());
    for (std::uint32_t r : chain) h.number(r);
  }
  h.number(s.materials.size());
  for (const std::string& m : s.materials) h.text(m);
  h.number(s.start.size());
  for (const Face& face : s.start) {
    h.number(face.size());
    for (const auto& corner : face)
      for (float c : corner) h.number(bit_cast<std::uint32_t>(c));
  }
  h.number(state.placements.size());
  for (const Placement& p : state.placements)
    for (double m : p.m) h.number(bit_cast<std::uint64_t>(m));
  h.number(state.settings.generations);
  h.number(static_cast<int>(state.settings.unmatched));
  h.number(state.settings.seed);
  return h.hex();
}

}  // namespace

RunPart parse_part(const std::string& text) {
  RunPart part;
  const std::size_t slash = text.find('/');
  const auto number = [&](std::size_t from, std::size_t to, int& out) {
    const char* end = text.data() + to;
    const auto [at, error] = std::from_chars(text.data() + from, end, out);
    return from < to && error == std::errc() && at == end;
  };
  if (slash == std::string::npos || !number(0, slash, part.index) || !number(slash + 1, text.size(), part.count))
    throw std::invalid_argument("expected K/N, the K-th of N parts, e.g. 2/4");
  if (part.count < 1) throw std::invalid_argument("N, the number of parts, must be 1 or more");
  if (part.index < 1 || part.index > part.count)
    throw std::invalid_argument(fmt::format("K must be 1 to {}: parts are numbered from 1", part.count));
  return part;
}

PartManifest part_manifest(const Plan& plan, const RunReport& report, const Writer* writer, std::string file,
                           std::string run) {
  if (plan.is_facade()) throw std::logic_error("a facade's run has no parts");
  const RunState& state = *plan.state().runs.front();
  PartManifest m;
  m.index = state.settings.part.index;
  m.count = state.settings.part.count;
  const PartSlice slice = plan.slice();
  m.first_unit = slice.begin;
  m.end_unit = slice.end;
  m.units = slice.total;
  m.identity = identity(state);
  m.file = std::move(file);
  m.run = std::move(run);
  m.generation = state.settings.generations;
  for (const RuleProgram& r : state.subdivision.rules) m.rule_names.push_back(r.name);
  if (writer) writer->describe(m);
  m.measured = state.settings.measure;
  m.stats = report.generations;
  m.seconds = report.seconds;
  return m;
}

}  // namespace anygeo
