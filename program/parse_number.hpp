// A number read from text: the whole text or nothing, so a slip is never half read. It is
// std::from_chars's spelling (no blanks, no '+', no locale); a value the type cannot hold is nothing.
#pragma once

#include <charconv>
#include <optional>
#include <string_view>

namespace anygeo {

template <typename Number>
std::optional<Number> parse_number(std::string_view text) {
  Number value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace anygeo
