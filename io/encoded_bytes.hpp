// Megabytes a writer encodes before they go to the file (a part's OBJ text, its PLY records, its
// STL facets): grown by copying what is kept, never zeroed or shrunk, since parts are reused from
// task to task; and on Linux in 2 MiB pages. Fresh memory costs a page fault per page when first
// written: in 4 KiB pages about 5.7 us each on the machines anygeo is measured on (KVM guests),
// 27% of a generation-7 STL's time on 2026-12-25; in 2 MiB pages there are 512 times fewer.
#pragma once

#include <cstddef>

namespace anygeo {

class EncodedBytes {
 public:
  EncodedBytes() = default;
  ~EncodedBytes();
  EncodedBytes(const EncodedBytes&) = delete;
  EncodedBytes& operator=(const EncodedBytes&) = delete;

  // Room for `n` bytes in all, keeping those written.
  void reserve(std::size_t n);
  // `n` more bytes at the end, to be written in place; drop() those that were not.
  char* extend(std::size_t n) {
    if (size_ + n > capacity_) reserve((size_ + n) + (size_ + n) / 2);
    size_ += n;
    return data_ + size_ - n;
  }
  void drop(std::size_t n) { size_ -= n; }
  void clear() { size_ = 0; }
  const char* data() const { return data_; }
  std::size_t size() const { return size_; }

 private:
  char* data_ = nullptr;
  std::size_t size_ = 0, capacity_ = 0;
};

}  // namespace anygeo
