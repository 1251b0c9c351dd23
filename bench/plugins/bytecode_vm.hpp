// The runtime's own expander, for benchmarks that put it beside the hand-written kernel outside a
// run (bench_expand): the benchmarks proper see the runtime only through its plugins.
#pragma once

#include <memory>

#include "runtime/expander.hpp"

namespace anygeo::bench {

std::unique_ptr<Expander> bytecode_vm(const Subdivision& subdivision);

}  // namespace anygeo::bench
