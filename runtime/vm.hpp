// The bytecode interpreter: runs a rule's program one instruction at a time over a whole slice
// of lanes, so dispatch is paid once per slice and every instruction is a vectorisable loop.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "program/bytecode.hpp"
#include "runtime/expander.hpp"

namespace anygeo {

// Values that stand in for `random(k)`'s draws, lane by lane, in place of the faces' paths: for
// asking how often a guard holds over chosen draws. values[i] holds stream streams[i]'s, one a
// lane of the batch the guard runs on.
struct Draws {
  std::vector<std::uint32_t> streams;
  std::vector<const float*> values;
  const float* of(std::uint32_t stream) const;
};

class Vm final : public Expander {
 public:
  // Each register's homes (NodeHome) in the next generation's batches, as planes for the slice
  // being run: where an instruction that writes the register stores its values, in the same pass,
  // and where a corner of the parent is copied. A register without homes is stored in place.
  struct Homes {
    const std::uint32_t* first;  // per register and one more: its homes are planes[first[r], first[r+1])
    float* const* planes;
    std::span<float* const> of(std::uint32_t reg) const { return {planes + first[reg], planes + first[reg + 1]}; }
  };
  // Corners an instruction stores into their homes in the passes it makes anyway, one per axis, that
  // read them: so that a corner is read once from L2 rather than once to be copied and again to be
  // used. Per axis, `count` pairs of a corner's register and the index in Homes::planes of a home.
  static constexpr std::size_t kCarriedAtOnce = 2;
  struct Carried {
    struct Copy {
      std::uint32_t reg, home;
    };
    std::array<std::uint8_t, 3> count{};
    std::array<std::array<Copy, kCarriedAtOnce>, 3> by_axis{};
  };
  explicit Vm(const Subdivision& subdivision);
  void expand(const RuleProgram& rule, const FaceBatch& in, std::size_t begin, std::size_t count, int generation,
              const FaceAttributes& written, Level& out) override;
  // Runs a guarded rule's guard over faces [begin, begin+count): taken[i] is 1 where it holds.
  // With `draws`, `random(k)` reads them rather than the faces' paths. Returns how many it takes.
  std::size_t evaluate_guard(const RuleProgram& rule, const FaceBatch& in, std::size_t begin, std::size_t count,
                             int generation, std::uint8_t* taken, const Draws* draws = nullptr);

 private:
  // A node's home in a child, for binding: where in planes_ its x, y and z planes go; the child's
  // size, which of its children of that size, and the plane of the corner's x.
  struct Home {
    std::uint32_t x, y, z;
    std::uint32_t size, child, plane;
  };
  // What is fixed of a rule's registers: scratch planes, and the homes of each.
  struct Layout {
    std::vector<float*> registers;       // corners and homed nodes bound per slice
    std::vector<std::uint32_t> first;    // as Homes::first
    std::vector<Home> homes;             // one per corner of a child, by the child's size
    std::vector<std::size_t> homes_end;  // by `children`: where the homes of that size end
    std::vector<std::uint32_t> homed;    // nodes (not corners) that have homes
    std::vector<std::pair<std::uint32_t, std::uint32_t>> homed_planes;  // their registers, and planes_ of each
    std::vector<Carried> carried;                                       // by instruction, in the code's order
    std::vector<std::uint32_t> copied;                  // corners with homes that no instruction carries
    std::size_t before_emits = 0;                       // where the EMITs that end the code begin
    std::vector<std::pair<int, std::size_t>> children;  // how many of each size the rule makes
  };
  static void plan_carrying(const RuleProgram& rule, Layout& layout);
  float* scratch(std::size_t reg, std::size_t corners) const;
  void bind(const RuleProgram& rule, const FaceBatch& in, std::size_t begin, std::size_t count, Level* out);
  void execute(const RuleProgram& rule, std::span<const std::uint32_t> code, const FaceBatch& in, std::size_t begin,
               std::size_t count, int generation, const FaceAttributes& written, Level* out,
               const Draws* draws = nullptr);

  std::unique_ptr<float[]> scratch_;     // kVectorLanes floats per non-corner register, reused
  std::vector<Layout> layouts_;          // by rule
  std::vector<float*> planes_;           // the bound rule's homes, for the slice being run
  std::vector<std::uint32_t> no_homes_;  // a Homes::first where no register has any
  std::vector<std::uint8_t> flags_;      // MEASURE's non-finite flags, unread
};

}  // namespace anygeo
