#include "io/float_text.hpp"

#include <fmt/format.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace anygeo {
namespace {

constexpr char kPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// Of a significand below 10^9 (a float's shortest has at most 9 digits): log2 gives log10
// nearly (1233/4096 is just above log10(2)), one comparison fixes it.
int digit_count(std::uint32_t n) {
  static constexpr std::uint32_t kPowers[] = {1,      10,      100,      1000,      10000,
                                              100000, 1000000, 10000000, 100000000, 1000000000};
  const int guess = (32 - std::countl_zero(n | 1)) * 1233 >> 12;
  return guess + (n >= kPowers[guess]);
}

// The n decimal digits of `n` at out[0..count).
void write_digits(std::uint32_t n, char* out, int count) {
  char* p = out + count;
  while (n >= 100) {
    p -= 2;
    std::memcpy(p, kPairs + 2 * std::size_t(n % 100), 2);
    n /= 100;
  }
  if (n >= 10) {
    p -= 2;
    std::memcpy(p, kPairs + 2 * std::size_t(n), 2);
  } else {
    *--p = static_cast<char>('0' + n);
  }
}

}  // namespace

char* write_shortest(float value, char* out) {
  // Zero, infinities and NaN keep to_chars' own spelling.
  if (value == 0 || !std::isfinite(value)) return std::to_chars(out, out + 15, value).ptr;
  // The same digits as to_chars: the shortest that read back, the nearest of those to the value
  // (Dragonbox and libstdc++'s Ryu both compute exactly that).
  const auto decimal = fmt::detail::dragonbox::to_decimal(std::fabs(value));
  const auto significand = static_cast<std::uint32_t>(decimal.significand);
  const int n = digit_count(significand), e = decimal.exponent;  // the value is significand x 10^e
  // Whole numbers past the digits (e > 0) are written exactly in fixed notation, not rounded
  // to the shortest digits; they, and scientific notation (where it is the shorter), are rare.
  const int fixed = e >= 0 ? n + e : n + e > 0 ? n + 1 : 2 - e;
  const int scientific = n + (n > 1) + 4;  // "d.ddde-XX": a float's exponent has two digits
  if (e > 0 || scientific < fixed) return std::to_chars(out, out + 15, value).ptr;
  if (value < 0) *out++ = '-';
  if (e == 0) {
    write_digits(significand, out, n);
    return out + n;
  }
  if (n + e > 0) {  // the point falls among the digits
    const int whole = n + e;
    write_digits(significand, out + 1, n);
    std::memmove(out, out + 1, static_cast<std::size_t>(whole));
    out[whole] = '.';
    return out + n + 1;
  }
  out[0] = '0';
  out[1] = '.';
  std::memset(out + 2, '0', static_cast<std::size_t>(-(n + e)));
  write_digits(significand, out + 2 - (n + e), n);
  return out + 2 - e;
}

}  // namespace anygeo
