// libFuzzer entry point for anygeo::fuzz::parse_compile (fuzz/targets.hpp); built by scripts/fuzz.
#include "fuzz/targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  anygeo::fuzz::parse_compile(data, size);
  return 0;
}
