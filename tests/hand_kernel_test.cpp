// The benchmark's yardstick computes what the VM computes: same faces, same order, same bits.
#include <gtest/gtest.h>

#include <bit>

#include "bench/hand_kernel.hpp"
#include "runtime/vm.hpp"
#include "tests/support.hpp"

namespace anygeo {
namespace {

class Collect final : public FaceSink {
 public:
  void consume(int, const FaceBatch& batch, std::size_t begin, std::size_t count) override {
    for (std::size_t i = begin; i < begin + count; ++i)
      for (int p = 0; p < batch.planes(); ++p) bits.push_back(std::bit_cast<std::uint32_t>(batch.plane(p)[i]));
  }
  std::vector<std::uint32_t> bits;
};

TEST(HandKernel, ProducesTheVmsFacesInTheVmsOrderBitForBit) {
  const Subdivision sub = test::compile_file("rules/q12_t9_p2_o10.rules");
  Vm vm(sub);
  bench::HandKernel hand;
  Collect a, b;
  Scheduler(sub, vm, RunOptions{6}).run(a);
  Scheduler(sub, hand, RunOptions{6}).run(b);
  ASSERT_GT(a.bits.size(), 100000u);
  EXPECT_TRUE(a.bits == b.bits);
}

}  // namespace
}  // namespace anygeo
