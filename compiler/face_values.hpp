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
  std::string_view meaning;  // one line, for an editor's hover
};

inline constexpr FaceValueInfo kFaceValues[] = {
    {FaceValue::generation, "generation", "the generation of the face being subdivided: 0 for the start shape"},
    {FaceValue::area, "area", "the face's area, the seed's getArea, bit for bit what --stats measures"},
    {FaceValue::perimeter, "perimeter", "the length of the face's edges, added in order"},
    {FaceValue::jaggedness, "jaggedness", "the seed's getJaggedness of the face, as --stats measures it"},
    {FaceValue::corners, "corners", "the rule's size, a constant"},
    {FaceValue::index, "index", "the face's place among its parent's face statements, or in the start shape, from 0"},
    {FaceValue::random, "random",
     "uniform in [0, 1) from the face's path, the same on every run of a seed; random(k) is stream k"},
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
