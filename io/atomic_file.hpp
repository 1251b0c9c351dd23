// An output file that appears whole or not at all, and stays so through a power cut: written to a
// temporary file beside the target, synced to disk, renamed over it, and the folder synced. If
// anything fails before commit(), the temporary is removed; a signal removes it too, once
// remove_temporaries_on_signals() (api/anygeo.hpp) is called; and what a SIGKILL leaves, the next
// write into the folder removes, its name telling whose it was (atomic_file.cpp).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "api/anygeo.hpp"

namespace anygeo {

class AtomicFile {
 public:
  // Throws std::runtime_error naming the path and the reason: at once when it names a folder.
  // A target that is a symbolic link stays one: the file it leads to is replaced. Not `synced`:
  // commit() renames without waiting for the disk (a scratch output).
  explicit AtomicFile(std::string target, bool synced = true);

  // A scratch file beside `file`, named for it with `suffix`: part of writing it (never
  // committed), so its errors name `file`'s target.
  AtomicFile(const AtomicFile& file, const std::string& suffix);

  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Large writes go through a buffer that stays in cache, copied there by the process's memcpy, in
  // pieces of kThroughCache bytes; smaller ones go to the system as they are. On the machines
  // anygeo is measured on (KVM guests), the kernel copies into the page cache from a buffer that is
  // not in cache at a tenth of its rate from one that is (103 MB, 2026-12-25: 0.20 to 0.35 s
  // written straight from an encoded part, 0.03 s through 256 KiB); dd is fast for the same reason,
  // its one buffer always in cache. Elsewhere the copy costs a memcpy, a few percent.
  static constexpr std::size_t kThroughCache = 256 << 10;
  void write(const void* data, std::size_t size);
  void write(std::string_view text) { write(text.data(), text.size()); }
  // Writes at an offset: over bytes already written (a header whose counts are known only at the
  // end), or past the end (a part's block at its final place). Parts may write disjoint ranges
  // from several threads at once; size() counts only what write() and the appends added.
  void write_at(std::size_t offset, const void* data, std::size_t size);
  void write_at(std::size_t offset, std::string_view bytes) { write_at(offset, bytes.data(), bytes.size()); }
  // Appends everything written to `other` so far (copied by the kernel, not through memory).
  void append_contents_of(AtomicFile& other);
  // Appends bytes [from, from + size) of the open file `fd` (a merge's part), the same way.
  void append_range_of(int fd, std::size_t from, std::size_t size);
  std::size_t size() const { return size_; }
  const std::string& target() const { return target_; }
  // For libraries that insist on writing by name (dxflib): they write the temporary file, and
  // commit() still renames it into place.
  const std::string& temporary_path() const { return temporary_; }
  void commit();

 private:
  void create_temporary();
  void write_from(const char* p, std::size_t size);
  void grown(std::size_t bytes);             // by write() or a copy
  [[noreturn]] void fail(const char* what);  // for the reason errno gives
  [[noreturn]] void fail(const char* what, const char* reason);
  void copy_from(int fd, std::size_t offset, std::size_t size);
  std::string target_;       // as given, for messages
  std::string destination_;  // what it names once symbolic links are followed: the file replaced
  std::string folder_;       // the destination's, with its '/'; empty: the working directory
  bool synced_;
  std::string temporary_;
  int slot_ = -1;  // in the table the signal handler reads
  int fd_ = -1;
  std::size_t size_ = 0;
#ifdef __linux__                  // as AtomicFile::grown asks the kernel for writeback there only
  std::size_t written_back_ = 0;  // the bytes already on their way to the disk
#endif
};

}  // namespace anygeo
