#include "io/encoded_bytes.hpp"

#include <cstdlib>
#include <cstring>
#include <new>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace anygeo {
namespace {

// Memory for `capacity` bytes, rounded up to what was allocated.
char* allocate(std::size_t& capacity) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::size_t kHugePage = std::size_t{2} << 20;
  if (capacity >= kHugePage) {
    capacity = (capacity + kHugePage - 1) / kHugePage * kHugePage;
    auto* memory = static_cast<char*>(std::aligned_alloc(kHugePage, capacity));
    // Advice: where the system has no huge pages to give (or gives them only when asked, as
    // Debian's default does), the memory is in 4 KiB pages as before.
    if (memory) madvise(memory, capacity, MADV_HUGEPAGE);
    return memory;
  }
#endif
  return static_cast<char*>(std::malloc(capacity));
}

}  // namespace

EncodedBytes::~EncodedBytes() { std::free(data_); }

void EncodedBytes::reserve(std::size_t n) {
  if (n <= capacity_) return;
  std::size_t capacity = n;
  char* const grown = allocate(capacity);
  if (!grown) throw std::bad_alloc();
  if (size_ > 0) std::memcpy(grown, data_, size_);
  std::free(data_);
  data_ = grown;
  capacity_ = capacity;
}

}  // namespace anygeo
