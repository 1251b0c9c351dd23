// The functions a scalar expression may call, with the kind of each argument.
#pragma once

#include <optional>
#include <string_view>

namespace anygeo {

enum class Function { sqrt, length, length_xy, distance, distance_xy };

struct FunctionInfo {
  Function function;
  std::string_view name;
  int arguments;
  bool takes_nodes;  // true: the arguments are node names; false: scalar expressions
  std::string_view signature;
  std::string_view meaning;  // one line, for an editor's hover
};

// length_xy(A) is the seed's dist(A.x, A.y, 0, 0): the same float32 result, since 0 - x is -x exactly.
inline constexpr FunctionInfo kFunctions[] = {
    {Function::sqrt, "sqrt", 1, false, "sqrt(e)", "the square root of e"},
    {Function::length, "length", 1, true, "length(N)",
     "sqrt(N.x*N.x + N.y*N.y + N.z*N.z): N's distance from the origin"},
    {Function::length_xy, "length_xy", 1, true, "length_xy(N)",
     "sqrt(N.x*N.x + N.y*N.y): the seed's dist(N.x, N.y, 0, 0), bit for bit"},
    {Function::distance, "distance", 2, true, "distance(N, M)", "the distance from N to M: Processing's 3D dist"},
    {Function::distance_xy, "distance_xy", 2, true, "distance_xy(N, M)",
     "the distance from N to M in x and y: Processing's dist(N.x, N.y, M.x, M.y)"},
};

inline const FunctionInfo* find_function(std::string_view name) {
  for (const FunctionInfo& f : kFunctions)
    if (f.name == name) return &f;
  return nullptr;
}

}  // namespace anygeo
