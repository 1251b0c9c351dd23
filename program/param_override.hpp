// A parameter's value set from outside its file: `-D w1=0.5` on the command line, an import's or
// a facade panel's argument. It replaces the default in the file's own `param` statement.
#pragma once

#include <string>

namespace anygeo {

struct ParamOverride {
  std::string name;
  float value;
};

}  // namespace anygeo
