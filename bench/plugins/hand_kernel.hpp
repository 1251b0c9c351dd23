// Subdivision 43's four rules written by hand as one loop per rule over the lanes of a batch,
// computing every node in registers and storing it straight into its children's planes: the
// yardstick the bytecode runtime is measured against. Same batches, same child layout, same
// float32 operations, so its output is the VM's bit for bit (tests/hand_kernel_test.cpp).
#pragma once

#include "api/anygeo.hpp"
#include "runtime/expander.hpp"

namespace anygeo::bench {

class HandKernel final : public Expander {
 public:
  // The subdivision supplies the rule numbers its children record as their rule.
  explicit HandKernel(const Subdivision& subdivision);
  // Subdivision 43 has one rule per size: the program is known from the batch.
  // It writes no attributes: Subdivision 43 reads none.
  void expand(const RuleProgram& rule, const FaceBatch& in, std::size_t begin, std::size_t count, int generation,
              const FaceAttributes& written, Level& out) override;

 private:
  std::uint32_t rules_[9] = {};
};

}  // namespace anygeo::bench
