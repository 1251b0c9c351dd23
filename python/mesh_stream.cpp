#include "python/mesh_stream.hpp"

#include "python/arrays.hpp"
#include "python/interruptible.hpp"

namespace py = pybind11;

namespace anygeo::python {

static RunSettings cancelled_by(RunSettings settings, const std::atomic<bool>& cancel) {
  settings.cancel = &cancel;
  return settings;
}

MeshStream::MeshStream(const Runnable& runnable, RunSettings settings, Weld weld, std::size_t chunk_faces)
    : plan_(plan_of(runnable, cancelled_by(std::move(settings), cancel_))) {
  if (const FaceLimitError* refused = plan_.refusal()) throw *refused;
  worker_ = std::thread([this, weld, chunk_faces] {
    try {
      ArrayOutput arrays(
          plan_, chunk_faces, [this](MeshArrays&& chunk) { deliver(std::move(chunk)); }, ArraySettings{.weld = weld});
      const RunReport report = execute(plan_, {&arrays.sink()});
      if (!report.cancelled) arrays.close();
    } catch (...) {
      std::lock_guard lock(mutex_);
      failure_ = std::current_exception();
    }
    std::lock_guard lock(mutex_);
    done_ = true;
    changed_.notify_all();
  });
}

MeshStream::~MeshStream() {
  py::gil_scoped_release release;
  close();
}

void MeshStream::deliver(MeshArrays&& chunk) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return queue_.size() < kQueued || closed_; });
  if (closed_) return;
  queue_.push_back(std::move(chunk));
  changed_.notify_all();
}

py::object MeshStream::next() {
  MeshArrays chunk;
  bool got = false;
  const bool answered = wait_interruptibly([&](auto timeout) {
    std::unique_lock lock(mutex_);
    if (!changed_.wait_for(lock, timeout, [this] { return !queue_.empty() || done_; })) return false;
    if (!queue_.empty()) {
      chunk = std::move(queue_.front());
      queue_.pop_front();
      got = true;
      changed_.notify_all();
    }
    return true;
  });
  if (!answered) {
    {
      py::gil_scoped_release release;
      close();
    }
    throw py::error_already_set();
  }
  if (got) return to_numpy(std::move(chunk));
  if (failure_) std::rethrow_exception(std::exchange(failure_, nullptr));
  return py::none();
}

void MeshStream::close() {
  {
    std::lock_guard lock(mutex_);
    if (!done_) cancel_ = true;
    closed_ = true;
    queue_.clear();
    changed_.notify_all();
  }
  if (worker_.joinable()) worker_.join();
}

}  // namespace anygeo::python
