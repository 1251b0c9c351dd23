// Several sinks fed by one run: statistics beside a file, a file beside arrays in memory. Each
// gets every call in the order the run makes them, and forks, sequences and joins its own parts.
#pragma once

#include <algorithm>
#include <initializer_list>
#include <memory>
#include <vector>

#include "runtime/sink.hpp"

namespace anygeo {

class SinkFan final : public Sink {
 public:
  // Null sinks are left out.
  SinkFan(std::initializer_list<Sink*> sinks) {
    for (Sink* s : sinks)
      if (s) sinks_.push_back(s);
  }
  bool empty() const { return sinks_.empty(); }
  // The one sink where there is one: a run into it needs no fan.
  Sink* alone() const { return sinks_.size() == 1 ? sinks_.front() : nullptr; }

  void consume(int generation, const FaceBatch& batch, std::size_t begin, std::size_t count) override {
    for (Sink* s : sinks_) s->consume(generation, batch, begin, count);
  }
  void replaced(int generation, std::uint64_t nodes) override {
    for (Sink* s : sinks_) s->replaced(generation, nodes);
  }
  void level_done(int generation) override {
    for (Sink* s : sinks_) s->level_done(generation);
  }
  bool takes_sizes_interleaved() const override {
    return std::all_of(sinks_.begin(), sinks_.end(), [](const Sink* s) { return s->takes_sizes_interleaved(); });
  }
  void unit_done() override {
    for (Sink* s : sinks_) s->unit_done();
  }
  std::unique_ptr<Sink> fork() override {
    std::unique_ptr<SinkFan> part(new SinkFan({}));
    for (Sink* s : sinks_) {
      part->owned_.push_back(s->fork());
      part->sinks_.push_back(part->owned_.back().get());
    }
    return part;
  }
  void sequence(Sink& p) override { each(p, &Sink::sequence); }
  void finish(Sink& p) override { each(p, &Sink::finish); }
  void join(Sink& p) override { each(p, &Sink::join); }

 private:
  void each(Sink& p, void (Sink::*step)(Sink&)) {
    auto& part = static_cast<SinkFan&>(p);
    for (std::size_t i = 0; i < sinks_.size(); ++i) (sinks_[i]->*step)(*part.sinks_[i]);
  }
  std::vector<Sink*> sinks_;
  std::vector<std::unique_ptr<Sink>> owned_;  // a part's: the parts of the sinks it fans out to
};

}  // namespace anygeo
