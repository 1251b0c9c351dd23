// Counts and sizes as the command line writes them for people: "4 triangles, 1 octagon", "72 MB".
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>

#include <fmt/format.h>

#include "compiler/expectations.hpp"
#include "compiler/limits.hpp"
#include "runtime/face_counts.hpp"

namespace anygeo::cli {

template <typename Counts>
std::string faces_by_size(const Counts& counts, bool grouped = false) {
  std::string out;
  for (int size = 0; size <= kMaxFaceSize; ++size) {
    if (!counts[size]) continue;
    out += fmt::format("{}{} {}", out.empty() ? "" : ", ", to_string(counts[size], grouped),
                       size_name(size, static_cast<std::uint64_t>(counts[size])));
  }
  return out;
}

inline std::string gigabytes(double bytes) {
  if (bytes >= 1e9) return fmt::format("{:.1f} GB", bytes / 1e9);
  if (bytes >= 1e6) return fmt::format("{:.0f} MB", bytes / 1e6);
  return fmt::format("{:.0f} kB", std::max(1.0, bytes / 1e3));
}

// "3 errors in file.rules", after the diagnostics themselves.
inline void print_error_count(std::size_t errors, const std::string& file) {
  fmt::print(stderr, "{} error{} in {}\n", errors, errors == 1 ? "" : "s", file);
}

}  // namespace anygeo::cli
