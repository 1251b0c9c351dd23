#include "runtime/scheduler.hpp"

#if ANYGEO_THREADS
#include <tbb/concurrent_queue.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <deque>
#include <map>
#include <mutex>
#include <stdexcept>

#include "runtime/face_counts.hpp"
#include "runtime/face_geometry.hpp"
#include "runtime/face_path.hpp"

namespace anygeo {
namespace {

#if ANYGEO_THREADS
// oneTBB keeps memory for every task_arena ever made (measured here: 2,000 arenas made and
// destroyed left 14 MB more resident), and a long-lived process makes one per run: a fuzzer
// millions, a facade one per panel. So arenas are made once and reused, by thread count. Runs at
// the same time (a sweep's variants) each take an arena of their own: two runs executing in one
// arena of one slot would take turns. The pool is never destroyed, so no arena outlives the TBB
// library at exit.
class ArenaPool {
 public:
  static ArenaPool& instance() {
    static auto* pool = new ArenaPool;
    return *pool;
  }
  std::unique_ptr<tbb::task_arena> take(int threads) {
    std::lock_guard lock(mutex_);
    auto& idle = idle_[threads];
    if (idle.empty()) return std::make_unique<tbb::task_arena>(threads);
    std::unique_ptr<tbb::task_arena> arena = std::move(idle.back());
    idle.pop_back();
    return arena;
  }
  void give_back(int threads, std::unique_ptr<tbb::task_arena> arena) {
    std::lock_guard lock(mutex_);
    idle_[threads].push_back(std::move(arena));
  }

 private:
  std::mutex mutex_;
  std::map<int, std::vector<std::unique_ptr<tbb::task_arena>>> idle_;
};

// An arena of the pool for the length of one run.
class ArenaLease {
 public:
  explicit ArenaLease(int threads) : threads_(threads), arena_(ArenaPool::instance().take(threads)) {}
  ~ArenaLease() { ArenaPool::instance().give_back(threads_, std::move(arena_)); }
  ArenaLease(const ArenaLease&) = delete;
  ArenaLease& operator=(const ArenaLease&) = delete;
  tbb::task_arena& arena() { return *arena_; }

 private:
  int threads_;
  std::unique_ptr<tbb::task_arena> arena_;
};

template <typename T>
using ConcurrentQueue = tbb::concurrent_queue<T>;
#else
// A build without threads (ANYGEO_THREADS off: WebAssembly, embedders) runs the same stages in the
// same order on the calling thread; the queue of idle tasks needs no lock there.
template <typename T>
class ConcurrentQueue {
 public:
  void push(T item) { items_.push_back(std::move(item)); }
  bool try_pop(T& item) {
    if (items_.empty()) return false;
    item = std::move(items_.front());
    items_.pop_front();
    return true;
  }

 private:
  std::deque<T> items_;
};
#endif

// Where the generator's output goes on its way to units of other parts.
class DiscardSink final : public Sink {
 public:
  void consume(int, const FaceBatch&, std::size_t, std::size_t) override {}
  std::unique_ptr<Sink> fork() override { return std::make_unique<DiscardSink>(); }
  void join(Sink&) override {}
};

}  // namespace

// A level of faces at a stage boundary, and how far the generator has walked through it.
struct Scheduler::Frame {
  Level level;
  int generation = 0;
  int size = kMinFaceSize;
  std::size_t lane = 0;
  // For walked_share(), where the run weighs faces: each face's weight and those before it, in
  // walk order (size by size), and all of them.
  std::vector<double> weight, before;
  double weight_total = 0;
};

// What travels down the pipeline: units from the generator, the generator's own output since
// the previous task (upper generations), and the task's output. Tasks are recycled with their
// buffers, since fresh memory is slow.
struct Scheduler::Task {
  std::vector<LooseFace> units;
  std::unique_ptr<Sink> prefix;
  std::unique_ptr<Sink> part;
  std::uint64_t last_generation_faces = 0;
  double share = 0;  // of the run's units handed out, up to this task's
};

Scheduler::Scheduler(const Subdivision& subdivision, ExpanderFactory make_expander, RunOptions options,
                     const std::vector<PredictedCounts>& counts)
    : subdivision_(subdivision), make_expander_(std::move(make_expander)), options_(options) {
  if (counts.size() <= static_cast<std::size_t>(scheduled_generations(options.generations)))
    throw std::invalid_argument("a scheduler reads the counts of generations 0 to scheduled_generations()");
  // The shallowest stage whose subtree, from the start shape, reaches kUnitFaces faces (where
  // guards decide, by the bound: each face's largest subtree, which a split between rules that
  // make alike, or a guard that always holds, meets).
  const auto start = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(counts[0].faces));
  stage_depth_ = kMaxStageDepth;
  for (int d = 1; d <= kMaxStageDepth; ++d)
    if (counts[d].overflow || counts[d].faces >= Count(start) * kUnitFaces) {
      stage_depth_ = d;
      break;
    }
  unit_generation_ = std::max(0, options.generations - stage_depth_);
  slice_ = slice_of(options.part, static_cast<std::uint64_t>(counts[unit_generation_].faces));
  attributes_ = subdivision.attributes;
  attributes_.generations = counts[options.generations].carried;
  generator_ =
      std::make_unique<StageRunner>(subdivision, attributes_, make_expander_(), options.unmatched, options.generations);
}

Scheduler::~Scheduler() = default;

// Stage boundaries are the unit generation and every stage_depth generations above it, down to 0.
int Scheduler::next_boundary(int generation) const {
  return unit_generation_ - (unit_generation_ - generation - 1) / stage_depth_ * stage_depth_;
}

static LooseFace face_at(const FaceBatch& batch, std::size_t lane) {
  LooseFace face{Face(batch.size()),     batch.rule_of(lane), batch.root()[lane], batch.target()[lane],
                 batch.material()[lane], batch.index()[lane], batch.path()[lane], batch.generation_of(lane)};
  for (int c = 0; c < batch.size(); ++c) face.corners[c] = corner_of(batch, lane, c);
  return face;
}

// The next unit of the part's slice; units before it are walked past, their output discarded.
bool Scheduler::next_unit(LooseFace& unit, Sink& prefix) {
  DiscardSink discard;
  for (; walked_ < slice_.begin; ++walked_)
    if (!walk(unit, discard)) return false;
  if (walked_ == slice_.end && slice_.end < slice_.total) return false;
  if (!walk(unit, prefix)) return false;
  ++walked_;
  return true;
}

// Walks the stages above the unit generation depth-first, expanding each face into the next
// boundary's level, until it reaches a face of the unit generation.
bool Scheduler::walk(LooseFace& unit, Sink& prefix) {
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
      if (generator_->last()[size].count())
        next.level[size].append(generator_->last()[size], 0, generator_->last()[size].count());
    next.generation = boundary;
    next.size = kMinFaceSize;
    next.lane = 0;
    weigh(next);
  }
  return false;
}

// The share of the run walked so far, from where the walk stands: each frame's faces before the
// one being expanded, and that face's share of the frames below it, down to the unit just handed
// out, which counts whole. A face weighs what its subtree can make (weigh()), or all alike where
// no weights were made. A part counts its own units, of its slice.
double Scheduler::walked_share() const {
  if (options_.part.count > 1) {
    const std::uint64_t units = std::max<std::uint64_t>(1, slice_.end - slice_.begin);
    return std::min(1.0, static_cast<double>(walked_ - slice_.begin) / static_cast<double>(units));
  }
  double share = 1;
  for (std::size_t k = depth_; k-- > 0;) {
    const Frame& frame = *frames_[k];
    std::size_t taken = frame.lane;
    for (int size = kMinFaceSize; size < frame.size; ++size) taken += frame.level[size].count();
    const std::size_t current = taken - 1;
    if (frame.weight_total > 0)
      share = (frame.before[current] + frame.weight[current] * share) / frame.weight_total;
    else
      share = (static_cast<double>(current) + share) / static_cast<double>(frame.level.face_count());
  }
  return share;
}

// A frame's faces weighed by how many faces of the last generation they can have below them, so
// that a face kept for good (one face) is not taken for a share of the run as large as a cell's
// that goes on dividing. Uniform where the counts are exact; none without progress to report.
void Scheduler::weigh(Frame& frame) const {
  frame.weight.clear();
  frame.before.clear();
  frame.weight_total = 0;
  if (subtree_bounds_.empty()) return;
  const std::vector<double>& of_state = subtree_bounds_[static_cast<std::size_t>(frame.generation)];
  for (int size = kMinFaceSize; size <= kMaxFaceSize; ++size) {
    const FaceBatch& batch = frame.level[size];
    for (std::size_t lane = 0; lane < batch.count(); ++lane) {
      frame.before.push_back(frame.weight_total);
      frame.weight.push_back(of_state[count_state(subdivision_, size, batch.target()[lane])]);
      frame.weight_total += frame.weight.back();
    }
  }
}

// One run's pipeline: a serial stage hands out units (the generator's walk), a parallel stage
// expands them, then the sink's three steps (serial sequence, parallel finish, serial join in
// order). Its members are what the stages share for the length of the run.
class Scheduler::Pipeline {
 public:
  Pipeline(Scheduler& scheduler, Sink& sink, const Progress& progress)
      : scheduler_(scheduler),
        sink_(sink),
        progress_(progress),
        units_per_task_(std::max(1, scheduler.options_.units_per_task))
#if ANYGEO_THREADS
        ,
        worker_of_thread_([this] { return scheduler_.take_worker(); })
#endif
  {
  }

  // False when it was cancelled.
#if ANYGEO_THREADS
  bool run(int threads) {
    using tbb::filter_mode;
    const auto take_or_stop = [this](tbb::flow_control& control) {
      Task* task = take();
      if (!task) control.stop();
      return task;
    };
    tbb::parallel_pipeline(
        static_cast<std::size_t>(threads) * 2,
        tbb::make_filter<void, Task*>(filter_mode::serial_in_order, take_or_stop) &
            tbb::make_filter<Task*, Task*>(filter_mode::parallel, [this](Task* t) { return expand(t); }) &
            tbb::make_filter<Task*, Task*>(filter_mode::serial_in_order,
                                           [this](Task* t) { return step(&Sink::sequence, t); }) &
            tbb::make_filter<Task*, Task*>(filter_mode::parallel, [this](Task* t) { return step(&Sink::finish, t); }) &
            tbb::make_filter<Task*, void>(filter_mode::serial_in_order, [this](Task* t) { join(t); }));
    for (StageRunner* w : worker_of_thread_) scheduler_.idle_workers_.push_back(w);
    return !stopped_;
  }
#else
  bool run(int) {
    while (Task* task = take()) join(step(&Sink::finish, step(&Sink::sequence, expand(task))));
    if (worker_) scheduler_.idle_workers_.push_back(worker_);
    return !stopped_;
  }
#endif

 private:
  bool cancelled() {
    const std::atomic<bool>* cancel = scheduler_.options_.cancel;
    if (cancel && cancel->load(std::memory_order_relaxed)) stopped_ = true;
    return stopped_.load(std::memory_order_relaxed);
  }

  // The next task, or none when the units are all handed out or the run is cancelled.
  Task* take() {
    if (exhausted_ || cancelled()) return nullptr;
    Task* task = nullptr;
    if (!idle_.try_pop(task)) {
      tasks_.push_back(std::make_unique<Task>());
      task = tasks_.back().get();
      task->prefix = sink_.fork();
      task->part = sink_.fork();
    }
    task->units.clear();
    LooseFace unit;
    while (task->units.size() < units_per_task_ && scheduler_.next_unit(unit, *task->prefix))
      task->units.push_back(std::move(unit));
    if (task->units.size() < units_per_task_) exhausted_ = true;
    task->share = exhausted_ ? 1.0 : scheduler_.walked_share();
    return task;
  }

  StageRunner& worker() {
#if ANYGEO_THREADS
    return *worker_of_thread_.local();
#else
    if (!worker_) worker_ = scheduler_.take_worker();
    return *worker_;
#endif
  }

  Task* expand(Task* task) {
    StageRunner& worker = this->worker();
    task->last_generation_faces = 0;
    for (const LooseFace& unit : task->units) {
      if (cancelled()) break;
      task->last_generation_faces +=
          worker.run(unit, scheduler_.unit_generation_, scheduler_.options_.generations, *task->part, true);
      task->part->unit_done();
    }
    return task;
  }

  // One of the sink's steps, on both of a task's parts.
  Task* step(void (Sink::*apply)(Sink&), Task* task) {
    (sink_.*apply)(*task->prefix);
    (sink_.*apply)(*task->part);
    return task;
  }

  void join(Task* task) {
    sink_.join(*task->prefix);
    sink_.join(*task->part);
    delivered_ += task->last_generation_faces;
    if (progress_) progress_(delivered_, task->share);
    idle_.push(task);
  }

  Scheduler& scheduler_;
  Sink& sink_;
  const Progress& progress_;
  const std::size_t units_per_task_;
  ConcurrentQueue<Task*> idle_;
  std::vector<std::unique_ptr<Task>> tasks_;
#if ANYGEO_THREADS
  tbb::enumerable_thread_specific<StageRunner*> worker_of_thread_;
#else
  StageRunner* worker_ = nullptr;
#endif
  std::uint64_t delivered_ = 0;
  bool exhausted_ = false;
  std::atomic<bool> stopped_ = false;
};

// Workers (an expander and its levels each) outlive the run, so the next run reuses their memory.
StageRunner* Scheduler::take_worker() {
  std::lock_guard lock(workers_mutex_);
  if (!idle_workers_.empty()) {
    StageRunner* w = idle_workers_.back();
    idle_workers_.pop_back();
    return w;
  }
  workers_.push_back(std::make_unique<StageRunner>(subdivision_, attributes_, make_expander_(), options_.unmatched,
                                                   options_.generations));
  return workers_.back().get();
}

bool Scheduler::run(Sink& sink, const Progress& progress) {
  if (frames_.empty()) frames_.push_back(std::make_unique<Frame>());
  Frame& root = *frames_[0];
  root.level.clear();
  for (std::size_t i = 0; i < subdivision_.start.size(); ++i) {
    const Face& face = subdivision_.start[i];
    const auto index = static_cast<std::uint32_t>(i);
    root.level[static_cast<int>(face.size())].append(
        LooseFace{face, kStartShape, index, kBySize, kNoMaterial, index, root_path(options_.seed, index)});
  }
  root.generation = 0;
  root.size = kMinFaceSize;
  root.lane = 0;
  if (progress && subtree_bounds_.empty())
    subtree_bounds_ = subtree_bounds(subdivision_, options_.generations, options_.unmatched);
  weigh(root);
  depth_ = 1;
  walked_ = 0;

#if ANYGEO_THREADS
  const int threads = options_.threads > 0 ? options_.threads : tbb::this_task_arena::max_concurrency();
  // Asked for more threads than cores (tests of determinism do), TBB needs leave to oversubscribe.
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  bool finished = false;
  ArenaLease lease(threads);
  lease.arena().execute([&] { finished = Pipeline(*this, sink, progress).run(threads); });
  return finished;
#else
  return Pipeline(*this, sink, progress).run(1);
#endif
}

std::vector<double> Scheduler::seconds_per_generation() const {
  std::vector<double> total = generator_->seconds();
  for (const auto& w : workers_)
    for (std::size_t g = 0; g < total.size(); ++g) total[g] += w->seconds()[g];
  return total;
}

}  // namespace anygeo
