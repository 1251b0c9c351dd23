// The bits of a value as another type of the same size: std::bit_cast, through the builtin that
// GCC and Clang both have, since the libc++ of Debian's Emscripten (LLVM 14) has no std::bit_cast.
#pragma once

#include <type_traits>

namespace anygeo {

template <typename To, typename From>
constexpr To bit_cast(const From& from) noexcept {
  static_assert(sizeof(To) == sizeof(From) && std::is_trivially_copyable_v<To> && std::is_trivially_copyable_v<From>);
  return __builtin_bit_cast(To, from);
}

}  // namespace anygeo
