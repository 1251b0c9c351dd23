// Two sinks fed by one run (statistics, and a file when one is asked for).
#pragma once

#include "runtime/sink.hpp"

namespace anygeo {

class SinkPair final : public Sink {
 public:
  SinkPair(Sink& first, Sink* second) : first_(first), second_(second) {}
  void consume(int generation, const FaceBatch& batch, std::size_t begin, std::size_t count) override {
    first_.consume(generation, batch, begin, count);
    if (second_) second_->consume(generation, batch, begin, count);
  }
  void replaced(int generation, std::uint64_t nodes) override {
    first_.replaced(generation, nodes);
    if (second_) second_->replaced(generation, nodes);
  }
  void unit_done() override {
    first_.unit_done();
    if (second_) second_->unit_done();
  }
  std::unique_ptr<Sink> fork() override {
    return std::unique_ptr<Sink>(new SinkPair(first_.fork(), second_ ? second_->fork() : nullptr));
  }
  void sequence(Sink& p) override { each(p, &Sink::sequence); }
  void finish(Sink& p) override { each(p, &Sink::finish); }
  void join(Sink& p) override { each(p, &Sink::join); }

 private:
  void each(Sink& p, void (Sink::*step)(Sink&)) {
    auto& part = static_cast<SinkPair&>(p);
    (first_.*step)(part.first_);
    if (second_) (second_->*step)(*part.second_);
  }
  // A part: owns the parts of the two sinks it pairs.
  SinkPair(std::unique_ptr<Sink> first, std::unique_ptr<Sink> second)
      : first_(*first), second_(second.get()), owned_first_(std::move(first)), owned_second_(std::move(second)) {}

  Sink& first_;
  Sink* second_;
  std::unique_ptr<Sink> owned_first_, owned_second_;  // set in parts only
};

}  // namespace anygeo
