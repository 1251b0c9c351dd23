#include "bench/plugins/bytecode_vm.hpp"

#include "runtime/vm.hpp"

namespace anygeo::bench {

std::unique_ptr<Expander> bytecode_vm(const Subdivision& subdivision) { return std::make_unique<Vm>(subdivision); }

}  // namespace anygeo::bench
