// The names of polygon sizes, in one table: "triangles" and "quads" in messages, expectations and
// legends, "tri" and "quad" in the statistics table's narrow columns, "9-gons" past the octagon.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace anygeo {

// "triangles" for 3 (or "triangle" when count is 1), "9-gons" for 9.
std::string size_name(int size, std::uint64_t count = 2);
// "tri", "quad", ..., "oct", "9-gon": a column heading.
std::string size_abbreviation(int size);
// The size named by "triangle", "quad", ..., "9-gon" (singular); nothing for other words.
std::optional<int> size_of_name(std::string_view word);

}  // namespace anygeo
