#include "api/anygeo.hpp"

#include <stdexcept>

#include "runtime/face_counts.hpp"

namespace anygeo {

PartSlice slice_of(RunPart part, std::uint64_t total) {
  if (part.count < 1 || part.index < 1 || part.index > part.count)
    throw std::invalid_argument("a part is K/N with 1 <= K <= N");
  // In 128 bits: index x total does not fit 64 for large runs.
  const auto at = [&](int k) {
    return static_cast<std::uint64_t>(static_cast<Count>(total) * static_cast<unsigned>(k) /
                                      static_cast<unsigned>(part.count));
  };
  return {at(part.index - 1), at(part.index), total};
}

}  // namespace anygeo
