#include "io/atomic_file.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace anygeo {
namespace {

// Temporary files open now, for the signal handler: fixed storage and lock-free flags, since a
// handler may not allocate or lock. More files than this at once just go unprotected.
constexpr int kMaxOpenTemporaries = 16;
constexpr std::size_t kMaxPath = 4096;
char temporary_paths[kMaxOpenTemporaries][kMaxPath];
std::atomic<bool> slot_used[kMaxOpenTemporaries];

int claim_slot(const std::string& path) {
  if (path.size() >= kMaxPath) return -1;
  for (int i = 0; i < kMaxOpenTemporaries; ++i) {
    bool expected = false;
    if (slot_used[i].compare_exchange_strong(expected, true)) {
      std::memcpy(temporary_paths[i], path.c_str(), path.size() + 1);
      return i;
    }
  }
  return -1;
}

void release_slot(int slot) {
  if (slot >= 0) slot_used[slot].store(false);
}

extern "C" void remove_temporaries_and_die(int signal) {
  for (int i = 0; i < kMaxOpenTemporaries; ++i)
    if (slot_used[i].load()) ::unlink(temporary_paths[i]);
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

// A temporary's name says whose it is: ".g9.ply.anygeo.4711@node7.tmp-Zvfhcf" is process 4711's
// on host node7. A SIGKILL (a job's time limit, the OOM killer) leaves it behind; a later write
// into the folder on the same host removes it once that process is gone. The host is in the name
// because a folder may be shared between machines (NFS on a cluster), whose process ids mean
// nothing to each other.
constexpr const char* kMark = ".anygeo.";
constexpr const char* kTail = ".tmp-";
// Links followed to the file a write replaces, as Linux follows at most (past it: ELOOP).
constexpr int kMaxLinksFollowed = 40;

const std::string& host_name() {
  static const std::string name = [] {
    char buffer[256] = {};
    if (gethostname(buffer, sizeof buffer - 1) != 0 || !buffer[0]) return std::string("localhost");
    std::string host = buffer;
    std::replace(host.begin(), host.end(), '/', '_');
    return host;
  }();
  return name;
}

// The process whose temporary `name` is, if it is one of this host's.
std::optional<pid_t> owner_of(const std::string& name) {
  const std::size_t mark = name.find(kMark), tail = name.rfind(kTail);
  if (name.empty() || name[0] != '.' || mark == std::string::npos || tail == std::string::npos || tail < mark)
    return std::nullopt;
  const std::size_t at = name.find('@', mark);
  if (at == std::string::npos || at > tail || name.compare(at + 1, tail - at - 1, host_name()) != 0)
    return std::nullopt;
  const std::string digits = name.substr(mark + std::strlen(kMark), at - mark - std::strlen(kMark));
  if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos)
    return std::nullopt;
  return static_cast<pid_t>(std::stol(digits));
}

// Once per folder and process: what the writers of processes now gone left in it.
void remove_stale_temporaries(const std::string& folder) {
  static std::mutex mutex;
  static std::set<std::string> swept;
  const std::lock_guard lock(mutex);
  if (!swept.insert(folder).second) return;
  DIR* dir = opendir(folder.empty() ? "." : folder.c_str());
  if (!dir) return;  // the write itself says why the folder cannot be used
  while (const dirent* entry = readdir(dir)) {
    const std::string name = entry->d_name;
    const std::optional<pid_t> owner = owner_of(name);
    if (!owner || *owner == getpid() || kill(*owner, 0) == 0 || errno != ESRCH) continue;
    const std::string path = folder + name;
    if (unlink(path.c_str()) == 0)
      std::fprintf(stderr, "anygeo: removed %s, left by process %d, which is gone\n", path.c_str(),
                   static_cast<int>(*owner));
  }
  closedir(dir);
}

// Makes a rename into `folder` survive a power cut: the folder's entry is on disk once this returns.
void sync_folder(const std::string& folder, const std::string& target) {
  const int fd = open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0)
    throw std::runtime_error(target + ": cannot open its folder to make the file durable: " + std::strerror(errno));
  const int status = fsync(fd), error = errno;
  close(fd);
  // Some file systems cannot sync a folder (EINVAL): there the rename is as durable as they make it.
  if (status != 0 && error != EINVAL)
    throw std::runtime_error(target + ": cannot make the file durable: " + std::strerror(error));
}

// The file a write replaces: a symbolic link's destination, followed as far as links lead, so that
// writing through a link keeps the link (as editors do) instead of putting a file in its place.
std::string destination_of(const std::string& target) {
  std::string path = target;
  for (int hops = 0; hops < kMaxLinksFollowed; ++hops) {
    struct stat link;
    if (lstat(path.c_str(), &link) != 0 || !S_ISLNK(link.st_mode)) return path;
    std::vector<char> leads(static_cast<std::size_t>(link.st_size) + 1);
    const ssize_t n = readlink(path.c_str(), leads.data(), leads.size());
    if (n < 0 || static_cast<std::size_t>(n) >= leads.size()) return path;  // changed meanwhile: rename finds out
    const std::string to(leads.data(), static_cast<std::size_t>(n));
    const std::size_t slash = path.rfind('/');
    if (to.starts_with('/') || slash == std::string::npos) {
      path = to;
    } else {  // relative to the link's own folder
      path.resize(slash + 1);
      path += to;
    }
  }
  throw std::runtime_error(target + ": cannot write: " + std::strerror(ELOOP));
}

}  // namespace

void remove_temporaries_on_signals() {
  for (int s : {SIGINT, SIGTERM, SIGHUP}) std::signal(s, remove_temporaries_and_die);
}

void write_file(const std::string& path, std::string_view bytes) {
  AtomicFile file(path);
  file.write(bytes);
  file.commit();
}

AtomicFile::AtomicFile(std::string target, bool synced)
    : target_(std::move(target)), destination_(destination_of(target_)), synced_(synced) {
  // Before any work: a rename over a folder would fail only once the whole file is written.
  struct stat existing;
  if (stat(destination_.c_str(), &existing) == 0 && S_ISDIR(existing.st_mode))
    throw std::runtime_error(target_ + ": is a folder; give the name of a file to write");
  create_temporary();
}

AtomicFile::AtomicFile(const AtomicFile& file, const std::string& suffix)
    : target_(file.target_), destination_(file.destination_ + suffix), synced_(false) {
  create_temporary();
}

void AtomicFile::create_temporary() {
  const std::size_t slash = destination_.rfind('/');
  folder_ = slash == std::string::npos ? "" : destination_.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? destination_ : destination_.substr(slash + 1);
  remove_stale_temporaries(folder_);
  temporary_ = folder_ + "." + base + kMark + std::to_string(getpid()) + "@" + host_name() + kTail + "XXXXXX";
  std::vector<char> name(temporary_.begin(), temporary_.end());
  name.push_back('\0');
  fd_ = mkstemp(name.data());
  if (fd_ < 0) throw std::runtime_error(target_ + ": cannot create: " + std::strerror(errno));
  temporary_ = name.data();
  slot_ = claim_slot(temporary_);
  // mkstemp makes the file private; an output file should have the usual permissions.
  const mode_t mask = umask(0);
  umask(mask);
  fchmod(fd_, 0666 & ~mask);
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) {
    close(fd_);
    unlink(temporary_.c_str());
  }
  release_slot(slot_);
}

void AtomicFile::fail(const char* what) { fail(what, std::strerror(errno)); }

// Ends the write: the temporary removed, the target as it was.
void AtomicFile::fail(const char* what, const char* reason) {
  const std::string message = target_ + ": " + what + ": " + reason;
  if (fd_ >= 0) close(fd_);
  unlink(temporary_.c_str());
  fd_ = -1;
  throw std::runtime_error(message);
}

char* cache_sized_buffer() {
  thread_local const std::unique_ptr<char[]> buffer(new char[AtomicFile::kThroughCache]);
  return buffer.get();
}

// Hands `put` the bytes in pieces of at most AtomicFile::kThroughCache, each with its offset in them: the bytes
// themselves if they fit, else each piece copied into the buffer in cache.
template <typename Put>
void through_cache(const void* data, std::size_t size, Put put) {
  const char* p = static_cast<const char*>(data);
  if (size <= AtomicFile::kThroughCache) return put(p, size, 0);
  char* const through = cache_sized_buffer();
  for (std::size_t done = 0; done < size; done += AtomicFile::kThroughCache) {
    const std::size_t n = std::min(AtomicFile::kThroughCache, size - done);
    std::memcpy(through, p + done, n);
    put(through, n, done);
  }
}

void AtomicFile::write(const void* data, std::size_t size) {
  through_cache(data, size, [this](const char* p, std::size_t n, std::size_t) { write_from(p, n); });
}

void AtomicFile::write_from(const char* p, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd_, p, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("cannot write");
    }
    p += n;
    size -= static_cast<std::size_t>(n);
    grown(static_cast<std::size_t>(n));
  }
}

// A synced file's pages start for the disk every few megabytes, while the run goes on making the
// rest, so that commit's fsync waits for the last few only: a generation-7 STL (103 MB) spent 64
// ms in fsync after its run, where dd, the same bytes, writes and syncs in 104 ms in all. The
// request does not wait for the disk; an error it meets, fsync reports.
void AtomicFile::grown(std::size_t bytes) {
  size_ += bytes;
#ifdef __linux__  // Emscripten declares sync_file_range, and has none
  constexpr std::size_t kWritebackBytes = std::size_t{8} << 20;
  if (!synced_ || size_ - written_back_ < kWritebackBytes) return;
  sync_file_range(fd_, static_cast<off_t>(written_back_), static_cast<off_t>(size_ - written_back_),
                  SYNC_FILE_RANGE_WRITE);
  written_back_ = size_;
#endif
}

void AtomicFile::write_at(std::size_t offset, const void* data, std::size_t size) {
  through_cache(data, size, [&](const char* p, std::size_t n, std::size_t at) {
    for (std::size_t done = 0; done < n;) {
      const ssize_t written = ::pwrite(fd_, p + done, n - done, static_cast<off_t>(offset + at + done));
      if (written < 0) {
        if (errno == EINTR) continue;
        // Not fail(): other threads may be writing through the descriptor; the destructor removes the file.
        throw std::runtime_error(target_ + ": cannot write: " + std::strerror(errno));
      }
      done += static_cast<std::size_t>(written);
    }
  });
}

void AtomicFile::append_contents_of(AtomicFile& other) { copy_from(other.fd_, 0, other.size_); }

void AtomicFile::append_range_of(int fd, std::size_t from, std::size_t size) { copy_from(fd, from, size); }

// Linux's copy between files in the kernel; elsewhere (WebAssembly's file system) none, so the
// buffered copy below, as for two files the kernel cannot copy between.
static ssize_t copy_in_kernel([[maybe_unused]] int from_fd, [[maybe_unused]] loff_t* from, [[maybe_unused]] int to_fd,
                              [[maybe_unused]] std::size_t size) {
#ifdef __linux__
  return ::copy_file_range(from_fd, from, to_fd, nullptr, size, 0);
#else
  errno = ENOSYS;
  return -1;
#endif
}

void AtomicFile::copy_from(int fd, std::size_t offset, std::size_t size) {
  auto from = static_cast<loff_t>(offset);
  const auto end = static_cast<loff_t>(offset + size);
  while (from < end) {
    const auto wanted = static_cast<std::size_t>(end - from);
    ssize_t n = copy_in_kernel(fd, &from, fd_, wanted);
    if (n < 0 && (errno == EXDEV || errno == ENOSYS || errno == EINVAL)) {
      // No in-kernel copy between these files: read and write through the buffer in cache.
      char* const through = cache_sized_buffer();
      n = ::pread(fd, through, std::min(AtomicFile::kThroughCache, wanted), from);
      if (n < 0 && errno != EINTR) fail("cannot copy");
      if (n > 0) {
        write(through, static_cast<std::size_t>(n));
        from += n;
        continue;
      }
    }
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("cannot write");
    }
    if (n == 0) fail("cannot copy", "source ended early");
    grown(static_cast<std::size_t>(n));
  }
}

// Durable as SQLite and git make their files: the data on disk before the rename (else a power
// cut may leave the new name on an empty file), the rename on disk before commit returns.
void AtomicFile::commit() {
  if (synced_ && fsync(fd_) != 0) fail("cannot write it to disk");
  // The descriptor is gone even when close fails (Linux), and must not be closed again.
  const int closed = close(fd_);
  fd_ = -1;
  if (closed != 0) fail("cannot write");
  if (std::rename(temporary_.c_str(), destination_.c_str()) != 0) fail("cannot rename the finished file into place");
  if (synced_) sync_folder(folder_, target_);
}

}  // namespace anygeo
