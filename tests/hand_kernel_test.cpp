// The benchmark's yardstick computes what the VM computes: same faces, same order, same bits.
#include <gtest/gtest.h>

#include "bench/plugins/hand_kernel.hpp"
#include "runtime/vm.hpp"
#include "tests/support.hpp"

namespace anygeo {
namespace {

TEST(HandKernel, ProducesTheVmsFacesInTheVmsOrderBitForBit) {
  const Subdivision sub = test::compile_file("rules/q12_t9_p2_o10.rules");
  test::CollectSink a, b;
  test::run_vm(sub, RunOptions{6}, a);
  test::run_vm(sub, RunOptions{6}, b, [](const Subdivision& s) { return std::make_unique<bench::HandKernel>(s); });
  ASSERT_GT(a.faces.size(), 30000u);
  EXPECT_TRUE(a.records() == b.records());
}

}  // namespace
}  // namespace anygeo
