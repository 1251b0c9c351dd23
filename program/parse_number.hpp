// A number read from text: the whole text or nothing, so a slip is never half read. It is
// std::from_chars's spelling (no blanks, no '+', no locale); a value the type cannot hold is nothing.
#pragma once

#include <fast_float/fast_float.h>

#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>
#include <type_traits>

namespace anygeo {

// Floating-point numbers through fast_float, the parser libstdc++'s from_chars is built on, with
// from_chars' out-of-range answers added (fast_float gives the infinity or the zero): the libc++
// of Debian's Emscripten has no floating-point from_chars.
template <typename Number>
std::optional<Number> parse_number(std::string_view text) {
  Number value{};
  const char* const first = text.data();
  const char* const last = first + text.size();
  if constexpr (std::is_floating_point_v<Number>) {
    const auto [end, error] = fast_float::from_chars(first, last, value);
    if (error != std::errc() || end != last) return std::nullopt;
    const std::string_view digits = text.substr(0, text.find_first_of("eE"));
    const bool spells_infinity = digits.find_first_of("iI") != std::string_view::npos;
    if (std::isinf(value) && !spells_infinity) return std::nullopt;  // too large
    const bool spells_zero = digits.find_first_of("123456789") == std::string_view::npos;
    if (value == 0 && !spells_zero) return std::nullopt;  // too small
    return value;
  } else {
    const auto [end, error] = std::from_chars(first, last, value);
    if (error != std::errc() || end != last) return std::nullopt;
    return value;
  }
}

}  // namespace anygeo
