// The per-face values: names that mean something of the face a rule is subdividing. They are
// names, not keywords, and a user's own name of the same spelling (a parameter, a `let`) shadows
// them, so that a file written before they existed means what it meant.
#pragma once

#include <string_view>

namespace anygeo {

enum class FaceValue { generation, area, perimeter, jaggedness, corners, index, random };

struct FaceValueInfo {
  FaceValue value;
  std::string_view name;
};

inline constexpr FaceValueInfo kFaceValues[] = {
    {FaceValue::generation, "generation"}, {FaceValue::area, "area"},       {FaceValue::perimeter, "perimeter"},
    {FaceValue::jaggedness, "jaggedness"}, {FaceValue::corners, "corners"}, {FaceValue::index, "index"},
    {FaceValue::random, "random"},
};

inline const FaceValueInfo* find_face_value(std::string_view name) {
  for (const FaceValueInfo& v : kFaceValues)
    if (v.name == name) return &v;
  return nullptr;
}

inline std::string_view name_of(FaceValue value) {
  for (const FaceValueInfo& v : kFaceValues)
    if (v.value == value) return v.name;
  return {};
}

// `random(k)`: the k-th independent stream of a face's chance; `random` alone is stream 0.
inline constexpr std::string_view kRandomStream = "random";
// Streams are numbered by whole floats as written: up to 2^24 every one is exact.
inline constexpr float kMaxRandomStream = 16777216.0f;

}  // namespace anygeo
