// A zip archive of files stored as they are, uncompressed: how one download carries an OBJ and
// the .mtl its mtllib line names, which a browser would otherwise save as two downloads (and ask
// before the second). Sizes and offsets past 4 GiB get ZIP64 records. The format is PKWARE's
// APPNOTE.TXT, version 6.3.10: local headers (4.3.7), the central directory (4.3.12), ZIP64
// extra fields (4.5.3), and the ZIP64 end of central directory (4.3.14, 4.3.15).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace anygeo {

struct ZipMember {
  std::string name;  // its path in the archive, '/'-separated
  std::string file;  // the file on disk whose bytes it holds
};

// Sizes and offsets at or past this get ZIP64 records: the largest a 32-bit field holds, since
// 0xFFFFFFFF itself says "see the ZIP64 record".
inline constexpr std::uint64_t kZip64From = 0xFFFFFFFF;

// Writes the archive whole or not at all (an AtomicFile). `zip64_from` is lowered only by tests,
// which cannot afford 4 GiB files to reach the ZIP64 records. Throws std::runtime_error naming the
// file that could not be read or written.
void write_zip(const std::string& path, const std::vector<ZipMember>& members, std::uint64_t zip64_from = kZip64From);

}  // namespace anygeo
