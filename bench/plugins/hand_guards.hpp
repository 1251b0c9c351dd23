// Guards written in bytecode by hand, on a subdivision compiled from a file without them: what
// the runtime's partitioning is measured and tested on while the front end that parses `when`
// is written beside it. Each guard is the code the compiler would emit for its condition.
#pragma once

#include "api/anygeo.hpp"
#include "program/bytecode.hpp"

namespace anygeo::bench {

// `change` made to a compiled program's bytecode: the variants bench_choices times.
Program variant(const Program& program, Subdivision (*change)(Subdivision));

// `when generation >= 0` on every rule: holds on every face, but is not a constant, so no
// compiler could fold it away.
Subdivision with_generation_guards(Subdivision subdivision);
// Every size's rule split into two copies, the first `when random < 0.5` (its own copy taking
// the faces it refuses): each face goes to exactly one, by chance.
Subdivision with_random_split(Subdivision subdivision);
// `when random < 2` on every rule: holds on every face, but only a run can tell.
Subdivision with_random_guards(Subdivision subdivision);
// `when LEFT OP RIGHT` on `rule`: LEFT a per-face value (GENERATION, INDEX, RANDOM stream 0,
// MEASURE's area) or the constant RIGHT itself, RIGHT a constant.
enum class GuardInput { generation, index, random, area, constant };
void set_guard(Subdivision& subdivision, std::uint32_t rule, GuardInput left, Op comparison, float right);

}  // namespace anygeo::bench
