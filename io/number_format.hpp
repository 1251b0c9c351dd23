// Numbers as people read them in pictures and on the command line: "1,193,728,904", "72 MB".
#pragma once

#include <string>

#include "runtime/face_counts.hpp"

namespace anygeo {

// Decimal, with a comma between groups of three digits when `grouped` ("1,193,728,904").
std::string to_string(Count n, bool grouped = false);
// A mean, to three significant figures, grouped as to_string(): "275,000", "2,380", "52.5", "0.18".
std::string about(double n);
// "1.2 GB", "72 MB", "3 kB": a size to one or two significant figures, for an estimate.
std::string gigabytes(double bytes);

}  // namespace anygeo
