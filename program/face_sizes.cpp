#include "api/anygeo.hpp"

#include <array>

#include <fmt/format.h>

#include "program/parse_number.hpp"

namespace anygeo {
namespace {

struct SizeName {
  const char* singular;
  const char* abbreviation;
};

// Face sizes with a name of their own; the rest are "N-gons".
constexpr std::array<SizeName, 9> kSizeNames = {{{"", ""},
                                                 {"", ""},
                                                 {"", ""},
                                                 {"triangle", "tri"},
                                                 {"quad", "quad"},
                                                 {"pentagon", "pent"},
                                                 {"hexagon", "hex"},
                                                 {"heptagon", "hept"},
                                                 {"octagon", "oct"}}};

bool has_own_name(int size) { return size >= kMinFaceSize && size < static_cast<int>(kSizeNames.size()); }

}  // namespace

std::string size_name(int size, std::uint64_t count) {
  const char* plural = count == 1 ? "" : "s";
  if (has_own_name(size)) return fmt::format("{}{}", kSizeNames[size].singular, plural);
  return fmt::format("{}-gon{}", size, plural);
}

std::string size_abbreviation(int size) {
  return has_own_name(size) ? kSizeNames[size].abbreviation : fmt::format("{}-gon", size);
}

std::optional<int> size_of_name(std::string_view word) {
  for (int size = kMinFaceSize; has_own_name(size); ++size)
    if (word == kSizeNames[size].singular) return size;
  const std::size_t dash = word.find("-gon");
  if (dash == std::string_view::npos || dash + 4 != word.size()) return std::nullopt;
  const std::optional<int> size = parse_number<int>(word.substr(0, dash));
  if (size && *size >= kMinFaceSize && *size <= kMaxFaceSize) return size;
  return std::nullopt;
}

}  // namespace anygeo
