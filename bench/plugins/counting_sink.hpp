// A sink that only counts the faces it is given, so that a run's own time can be told from a
// writer's: what the benchmarks feed a run that should do everything but write.
#pragma once

#include <cstdint>
#include <memory>
#include <utility>

#include "runtime/sink.hpp"

namespace anygeo::bench {

class CountingSink final : public Sink {
 public:
  void consume(int, const FaceBatch&, std::size_t, std::size_t count) override { faces += count; }
  std::unique_ptr<Sink> fork() override { return std::make_unique<CountingSink>(); }
  void join(Sink& part) override { faces += std::exchange(static_cast<CountingSink&>(part).faces, 0); }
  std::uint64_t faces = 0;
};

}  // namespace anygeo::bench
