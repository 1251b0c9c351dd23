// A zip archive written member by member into an AtomicFile, each stored as it is (no
// compression: the members are a run's output, written once, read once), ZIP64 where a size or an
// offset passes 32 bits. write_zip (api/anygeo.hpp) zips files by name; a 3MF writer zips its
// model as it streamed it, its size and CRC counted on the way.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "api/anygeo.hpp"

namespace anygeo {

class AtomicFile;

class ZipWriter {
 public:
  // Dated: the members stamped with the time they are zipped (a download's). Undated: with the
  // zip epoch, 1980-01-01 00:00, so that the same output is the same bytes on every run.
  enum class Dated { yes, no };
  // `zip64_from` is lowered only by tests, which cannot afford 4 GiB files to reach the ZIP64 records.
  explicit ZipWriter(AtomicFile& out, std::uint64_t zip64_from = kZip64From, Dated dated = Dated::yes);
  void add(const std::string& name, std::string_view bytes);
  // The `size` bytes of the open file `fd` from its start, whose CRC-32 is `crc`.
  void add(const std::string& name, int fd, std::uint64_t size, std::uint32_t crc);
  // Everything written to `contents` so far, whose CRC-32 is `crc`.
  void add(const std::string& name, AtomicFile& contents, std::uint32_t crc);
  // The central directory and its end: the archive is then whole (commit the file after).
  void finish();

 private:
  struct Member {
    std::string name;
    std::uint64_t offset, size;
    std::uint32_t crc;
  };
  void local_header(const Member& m);
  AtomicFile& out_;
  std::uint64_t zip64_from_;
  std::uint16_t time_, date_;
  std::vector<Member> members_;
};

}  // namespace anygeo
