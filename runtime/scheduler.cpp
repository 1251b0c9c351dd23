#include "runtime/scheduler.hpp"

#include <tbb/concurrent_queue.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <map>
#include <mutex>

#include "runtime/face_counts.hpp"
#include "runtime/face_geometry.hpp"

namespace anygeo {
namespace {

// oneTBB keeps memory for every task_arena ever made (measured here: 2,000 arenas made and
// destroyed left 14 MB more resident), and a long-lived process makes one per run: a fuzzer
// millions, a facade one per panel. So each thread count gets one arena, made once and reused.
// The table is never destroyed, so no arena outlives the TBB library at exit.
tbb::task_arena& arena_for(int threads) {
  static std::mutex mutex;
  static auto* arenas = new std::map<int, std::unique_ptr<tbb::task_arena>>;
  std::lock_guard lock(mutex);
  auto& arena = (*arenas)[threads];
  if (!arena) arena = std::make_unique<tbb::task_arena>(threads);
  return *arena;
}

}  // namespace

// A level of faces at a stage boundary, and how far the generator has walked through it.
struct Scheduler::Frame {
  Level level;
  int generation = 0;
  int size = kMinFaceSize;
  std::size_t lane = 0;
};

// What travels down the pipeline: units from the generator, the generator's own output since
// the previous task (upper generations), and the task's output. Tasks are recycled with their
// buffers, since fresh memory is slow.
struct Scheduler::Task {
  std::vector<LooseFace> units;
  std::unique_ptr<Sink> prefix;
  std::unique_ptr<Sink> part;
  std::uint64_t last_generation_faces = 0;
};

Scheduler::Scheduler(const Subdivision& subdivision, ExpanderFactory make_expander, RunOptions options)
    : subdivision_(subdivision), make_expander_(std::move(make_expander)), options_(options) {
  // The shallowest stage whose subtree, from the start shape, reaches kUnitFaces faces.
  const auto counts = predict_counts(subdivision, kMaxStageDepth, options.unmatched);
  const auto start = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(counts[0].faces));
  stage_depth_ = kMaxStageDepth;
  for (int d = 1; d <= kMaxStageDepth; ++d)
    if (counts[d].overflow || counts[d].faces >= start * kUnitFaces) {
      stage_depth_ = d;
      break;
    }
  unit_generation_ = std::max(0, options.generations - stage_depth_);
  generator_ = std::make_unique<StageRunner>(subdivision, make_expander_(), options.unmatched, options.generations);
}

Scheduler::~Scheduler() = default;

// Stage boundaries are the unit generation and every stage_depth generations above it, down to 0.
int Scheduler::next_boundary(int generation) const {
  return unit_generation_ - (unit_generation_ - generation - 1) / stage_depth_ * stage_depth_;
}

static LooseFace face_at(const FaceBatch& batch, std::size_t lane) {
  LooseFace face{Face(batch.size()), batch.maker()[lane], batch.root()[lane]};
  for (int c = 0; c < batch.size(); ++c)
    face.corners[c] = corner_of(batch, lane, c);
  return face;
}

// Walks the stages above the unit generation depth-first, expanding each face into the next
// boundary's level, until it reaches a face of the unit generation.
bool Scheduler::next_unit(LooseFace& unit, Sink& prefix) {
  while (depth_ > 0) {
    Frame& top = *frames_[depth_ - 1];
    while (top.size <= kMaxFaceSize && top.lane >= top.level[top.size].count()) {
      ++top.size;
      top.lane = 0;
    }
    if (top.size > kMaxFaceSize) {
      --depth_;
      continue;
    }
    LooseFace face = face_at(top.level[top.size], top.lane++);
    if (top.generation == unit_generation_) {
      unit = std::move(face);
      return true;
    }
    const int boundary = next_boundary(top.generation);
    generator_->run(face, top.generation, boundary, prefix, false);
    if (frames_.size() == depth_) frames_.push_back(std::make_unique<Frame>());
    Frame& next = *frames_[depth_++];
    next.level.clear();
    for (int size = kMinFaceSize; size <= kMaxFaceSize; ++size)
      if (generator_->last()[size].count()) next.level[size].append(generator_->last()[size], 0, generator_->last()[size].count());
    next.generation = boundary;
    next.size = kMinFaceSize;
    next.lane = 0;
  }
  return false;
}

bool Scheduler::run(Sink& sink, const std::function<void(std::uint64_t)>& progress) {
  if (frames_.empty()) frames_.push_back(std::make_unique<Frame>());
  Frame& root = *frames_[0];
  root.level.clear();
  for (std::size_t i = 0; i < subdivision_.start.size(); ++i) {
    const Face& face = subdivision_.start[i];
    root.level[static_cast<int>(face.size())].append(face, kStartShape, static_cast<std::uint32_t>(i));
  }
  root.generation = 0;
  root.size = kMinFaceSize;
  root.lane = 0;
  depth_ = 1;

  const int threads = options_.threads > 0 ? options_.threads : tbb::this_task_arena::max_concurrency();
  const std::size_t units_per_task = std::max(1, options_.units_per_task);
  tbb::concurrent_queue<Task*> idle;
  std::vector<std::unique_ptr<Task>> tasks;
  // Workers (an expander and its levels each) outlive the run, so the next run reuses their memory.
  tbb::enumerable_thread_specific<StageRunner*> worker_of_thread([&] {
    std::lock_guard lock(workers_mutex_);
    if (!idle_workers_.empty()) {
      StageRunner* w = idle_workers_.back();
      idle_workers_.pop_back();
      return w;
    }
    workers_.push_back(std::make_unique<StageRunner>(subdivision_, make_expander_(), options_.unmatched,
                                                     options_.generations));
    return workers_.back().get();
  });
  std::uint64_t delivered = 0;
  bool exhausted = false;
  std::atomic<bool> stopped = false;
  auto cancelled = [&] {
    if (options_.cancel && options_.cancel->load(std::memory_order_relaxed)) stopped = true;
    return stopped.load(std::memory_order_relaxed);
  };

  auto take_units = [&](tbb::flow_control& control) -> Task* {
    if (exhausted || cancelled()) {
      control.stop();
      return nullptr;
    }
    Task* task = nullptr;
    if (!idle.try_pop(task)) {
      tasks.push_back(std::make_unique<Task>());
      task = tasks.back().get();
      task->prefix = sink.fork();
      task->part = sink.fork();
    }
    task->units.clear();
    LooseFace unit;
    while (task->units.size() < units_per_task && next_unit(unit, *task->prefix)) task->units.push_back(std::move(unit));
    if (task->units.size() < units_per_task) exhausted = true;
    return task;
  };
  auto expand_units = [&](Task* task) -> Task* {
    StageRunner& worker = *worker_of_thread.local();
    task->last_generation_faces = 0;
    for (const LooseFace& unit : task->units) {
      if (cancelled()) break;
      worker.run(unit, unit_generation_, options_.generations, *task->part, true);
      task->part->unit_done();
      task->last_generation_faces += worker.last().face_count();
    }
    return task;
  };
  auto join = [&](Task* task) {
    sink.join(*task->prefix);
    sink.join(*task->part);
    delivered += task->last_generation_faces;
    if (progress) progress(delivered);
    idle.push(task);
  };

  // A pipeline stage applying one of the sink's steps to both of a task's parts.
  auto step = [&](void (Sink::*apply)(Sink&)) {
    return [&sink, apply](Task* t) {
      (sink.*apply)(*t->prefix);
      (sink.*apply)(*t->part);
      return t;
    };
  };

  // Asked for more threads than cores (tests of determinism do), TBB needs leave to oversubscribe.
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  arena_for(threads).execute([&] {
    tbb::parallel_pipeline(
        static_cast<std::size_t>(threads) * 2,
        tbb::make_filter<void, Task*>(tbb::filter_mode::serial_in_order, take_units) &
            tbb::make_filter<Task*, Task*>(tbb::filter_mode::parallel, expand_units) &
            tbb::make_filter<Task*, Task*>(tbb::filter_mode::serial_in_order, step(&Sink::sequence)) &
            tbb::make_filter<Task*, Task*>(tbb::filter_mode::parallel, step(&Sink::finish)) &
            tbb::make_filter<Task*, void>(tbb::filter_mode::serial_in_order, join));
  });
  for (StageRunner* w : worker_of_thread) idle_workers_.push_back(w);
  return !stopped;
}

std::vector<double> Scheduler::seconds_per_generation() const {
  std::vector<double> total = generator_->seconds();
  for (const auto& w : workers_)
    for (std::size_t g = 0; g < total.size(); ++g) total[g] += w->seconds()[g];
  return total;
}

}  // namespace anygeo
