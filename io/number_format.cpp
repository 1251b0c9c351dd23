#include "api/anygeo.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace anygeo {

std::string to_string(Count n, bool grouped) {
  std::string digits;
  int in_group = 0;
  do {
    if (grouped && in_group == 3) {
      digits += ',';
      in_group = 0;
    }
    digits += static_cast<char>('0' + static_cast<int>(n % 10));
    n /= 10;
    ++in_group;
  } while (n);
  return std::string(digits.rbegin(), digits.rend());
}

std::string about(double n) {
  if (n < 100) return fmt::format("{:.3g}", n);
  const double unit = std::pow(10.0, std::floor(std::log10(n)) - 2);
  return to_string(static_cast<Count>(std::round(n / unit) * unit), true);
}

std::string gigabytes(double bytes) {
  if (bytes >= 1e9) return fmt::format("{:.1f} GB", bytes / 1e9);
  if (bytes >= 1e6) return fmt::format("{:.0f} MB", bytes / 1e6);
  return fmt::format("{:.0f} kB", std::max(1.0, bytes / 1e3));
}

}  // namespace anygeo
