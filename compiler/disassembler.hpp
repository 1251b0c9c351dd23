// `anygeo-run FILE --dump`: each rule's bytecode, one instruction a line, as `luac -l` prints Lua's.
#pragma once

#include <string>

#include "program/bytecode.hpp"

namespace anygeo {

std::string disassemble(const RuleProgram& program, const Subdivision& subdivision);
std::string disassemble(const Subdivision& subdivision);

}  // namespace anygeo
