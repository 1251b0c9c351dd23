// A grammar-aware generator: turns fuzzer bytes into the text of a rule file that is mostly
// valid (names defined before use, faces of distinct nodes), so that mutations reach the checker's
// corners and the runtime rather than dying in the parser. A few choices deliberately break it.
#pragma once

#include <cstdint>
#include <string>

namespace anygeo::fuzz {

class ByteSource {
 public:
  ByteSource(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  // A number in [0, n); 0 once the bytes run out, so every input ends.
  unsigned pick(unsigned n) { return n == 0 || at_ >= size_ ? 0 : data_[at_++] % n; }
  bool empty() const { return at_ >= size_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

std::string generate_rules(ByteSource& in);

}  // namespace anygeo::fuzz
