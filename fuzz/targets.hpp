// The fuzz targets, as plain functions: libFuzzer drives them from fuzz/fuzz_*.cpp, and the test
// suite replays the saved corpus and every past finding through them (tests/fuzz_replay_test.cpp).
#pragma once

#include <cstddef>
#include <cstdint>

namespace anygeo::fuzz {

// Arbitrary bytes as a rule file: parse, check, lower, and format the diagnostics.
void parse_compile(const std::uint8_t* data, std::size_t size);

// Bytes as choices that build a well-formed rule file (rule_generator.hpp), so that most inputs
// compile; then a few generations run through the VM on two threads, with the statistics.
void compile_run(const std::uint8_t* data, std::size_t size);

}  // namespace anygeo::fuzz
