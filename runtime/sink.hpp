// Where faces go: statistics, mesh files. A parallel run splits a sink into parts, one per task:
//   part = sink.fork()            -- empty, filled by one task with consume() and unit_done()
//   sink.sequence(part)           -- serially, in the run's order (e.g. assign vertex numbers)
//   sink.finish(part)             -- in parallel (e.g. format text)
//   sink.join(part)               -- serially, in order (e.g. write it out)
// so that the result is the same whatever the number of threads and the size of the tasks.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

#include "runtime/batch.hpp"

namespace anygeo {

class Sink {
 public:
  virtual ~Sink() = default;
  // Faces [begin, begin+count) of `batch` belong to `generation`; valid only during the call.
  virtual void consume(int generation, const FaceBatch& batch, std::size_t begin, std::size_t count) = 0;
  // The seed's allNodes grew by `nodes` when the faces of `generation` consumed here were replaced
  // (what --stats reports; a rule's children alone do not tell it, as faces choose among rules).
  virtual void replaced(int /*generation*/, std::uint64_t /*nodes*/) {}
  // The faces of `generation` consumed since the last call were one whole level of a subtree.
  virtual void level_done(int /*generation*/) {}
  // Whether the run may give this sink a level's faces as each rule makes them, while they are
  // still in cache: each size's in the order made, but the sizes interleaved (a rule makes
  // children of several sizes at once), the level closed by level_done(). True where what the
  // sink computes of each size combines afterwards in the sizes' order (statistics), and where
  // it reads of those faces only their corners and their rule, through FaceBatch::rule_of: the
  // run writes no other attribute of them (FaceAttributes::origins).
  virtual bool takes_sizes_interleaved() const { return false; }
  // The faces consumed since the last call all descend from one face: the run's unit of work.
  virtual void unit_done() {}
  virtual std::unique_ptr<Sink> fork() = 0;
  virtual void sequence(Sink&) {}
  virtual void finish(Sink&) {}
  virtual void join(Sink& part) = 0;
};

}  // namespace anygeo
