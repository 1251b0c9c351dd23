// The benchmark's yardstick computes what the VM computes: same faces, same order, same bits.
#include <gtest/gtest.h>

#include <bit>

#include "bench/hand_kernel.hpp"
#include "runtime/vm.hpp"
#include "tests/support.hpp"

namespace anygeo {
namespace {

class Collect final : public Sink {
 public:
  void consume(int, const FaceBatch& batch, std::size_t begin, std::size_t count) override {
    for (std::size_t i = begin; i < begin + count; ++i)
      for (int p = 0; p < batch.planes(); ++p) bits.push_back(std::bit_cast<std::uint32_t>(batch.plane(p)[i]));
  }
  std::unique_ptr<Sink> fork() override { return std::make_unique<Collect>(); }
  void join(Sink& part) override {
    auto& p = static_cast<Collect&>(part);
    bits.insert(bits.end(), p.bits.begin(), p.bits.end());
    p.bits.clear();
  }
  std::vector<std::uint32_t> bits;
};

TEST(HandKernel, ProducesTheVmsFacesInTheVmsOrderBitForBit) {
  const Subdivision sub = test::compile_file("rules/q12_t9_p2_o10.rules");
  Collect a, b;
  test::run_vm(sub, RunOptions{6}, a);
  test::run_vm(sub, RunOptions{6}, b, [](const Subdivision& s) { return std::make_unique<bench::HandKernel>(s); });
  ASSERT_GT(a.bits.size(), 100000u);
  EXPECT_TRUE(a.bits == b.bits);
}

}  // namespace
}  // namespace anygeo
