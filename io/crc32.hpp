// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320): what a zip archive records of each
// member. The project's own, so that zip archives are written in every build, WebAssembly's
// (which has no zlib) included.
#pragma once

#include <cstddef>
#include <cstdint>

namespace anygeo {

// The CRC of `bytes` following on from `crc`, the CRC of what came before them (0 for none).
std::uint32_t crc32(std::uint32_t crc, const unsigned char* bytes, std::size_t n);

}  // namespace anygeo
