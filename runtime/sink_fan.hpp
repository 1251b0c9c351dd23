// Several sinks fed by one run.
#pragma once

#include <vector>

#include "runtime/scheduler.hpp"

namespace anygeo {

class SinkFan final : public FaceSink {
 public:
  void add(FaceSink& sink) { sinks_.push_back(&sink); }
  void consume(int generation, const FaceBatch& batch, std::size_t begin, std::size_t count) override {
    for (FaceSink* s : sinks_) s->consume(generation, batch, begin, count);
  }

 private:
  std::vector<FaceSink*> sinks_;
};

}  // namespace anygeo
