#include "io/float_text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace anygeo {
namespace {

constexpr char kPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// Of a number below 10^19 (a float's shortest significand has at most 9 digits, a whole float
// written in fixed notation at most 14): log2 gives log10 nearly (1233/4096 is just above
// log10(2)), one comparison fixes it.
int digit_count(std::uint64_t n) {
  static constexpr auto kPowers = [] {
    std::array<std::uint64_t, 20> powers{1};
    for (std::size_t k = 1; k < powers.size(); ++k) powers[k] = powers[k - 1] * 10;
    return powers;
  }();
  const int guess = (64 - std::countl_zero(n | 1)) * 1233 >> 12;
  return guess + (n >= kPowers[guess]);
}

// The n decimal digits of `n` at out[0..count).
void write_digits(std::uint64_t n, char* out, int count) {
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
  if (std::signbit(value)) *out++ = '-';
  if (std::isnan(value)) return std::copy_n("nan", 3, out);
  if (std::isinf(value)) return std::copy_n("inf", 3, out);
  if (value == 0) {
    *out = '0';
    return out + 1;
  }
  // The digits to_chars writes: the shortest that read back, the nearest of those to the value
  // (Dragonbox and libstdc++'s Ryu both compute exactly that).
  const auto decimal = fmt::detail::dragonbox::to_decimal(std::fabs(value));
  const auto significand = static_cast<std::uint32_t>(decimal.significand);
  const int n = digit_count(significand), e = decimal.exponent;  // the value is significand x 10^e
  // to_chars takes scientific notation only where it is the shorter.
  const int fixed = e >= 0 ? n + e : n + e > 0 ? n + 1 : 2 - e;
  const int scientific = n + (n > 1) + 4;  // "d.ddde-XX": a float's exponent has two digits
  if (scientific < fixed) {
    write_digits(significand, out + 1, n);
    out[0] = out[1];
    out[1] = '.';
    out += n > 1 ? n + 1 : 1;
    const int exponent = e + n - 1;
    out[0] = 'e';
    out[1] = exponent < 0 ? '-' : '+';
    std::memcpy(out + 2, kPairs + 2 * std::size_t(exponent < 0 ? -exponent : exponent), 2);
    return out + 4;
  }
  // Whole numbers past the digits (e > 0) are written exactly, not rounded to the shortest
  // digits; fixed notation is the shorter only below 10^14, so the value fits 64 bits.
  if (e > 0) {
    const auto whole = static_cast<std::uint64_t>(std::fabs(value));
    const int count = digit_count(whole);
    write_digits(whole, out, count);
    return out + count;
  }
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
