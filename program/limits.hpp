// Limits of the language, each with the reason it exists.
#pragma once

namespace anygeo {

// The runtime keeps one face batch per polygon size in every generation, indexed by size; 64
// corners is far beyond any rule in the seed's catalog (octagons at most) and keeps that table small.
inline constexpr int kMaxFaceSize = 64;

// Faces are polygons: fewer than three corners enclose nothing.
inline constexpr int kMinFaceSize = 3;

// Runs count faces in 64 bits; Subdivision 43 passes 2^64 at generation 26.
inline constexpr int kMaxRunGenerations = 24;

}  // namespace anygeo
