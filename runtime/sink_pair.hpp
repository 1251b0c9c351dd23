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
  void unit_done() override {
    first_.unit_done();
    if (second_) second_->unit_done();
  }
  std::unique_ptr<Sink> fork() override {
    owned_first_ = first_.fork();
    if (second_) owned_second_ = second_->fork();
    auto part = std::make_unique<SinkPair>(*owned_first_, owned_second_.get());
    part->owned_first_ = std::move(owned_first_);
    part->owned_second_ = std::move(owned_second_);
    return part;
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
  Sink& first_;
  Sink* second_;
  std::unique_ptr<Sink> owned_first_, owned_second_;
};

}  // namespace anygeo
