#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <stdexcept>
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

}  // namespace

void remove_temporaries_on_signals() {
  for (int s : {SIGINT, SIGTERM, SIGHUP}) std::signal(s, remove_temporaries_and_die);
}

void write_file(const std::string& path, std::string_view bytes) {
  AtomicFile file(path);
  file.write(bytes);
  file.commit();
}

AtomicFile::AtomicFile(std::string target) : target_(std::move(target)) {
  const std::size_t slash = target_.rfind('/');
  const std::string dir = slash == std::string::npos ? "" : target_.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? target_ : target_.substr(slash + 1);
  temporary_ = dir + "." + base + ".tmp-XXXXXX";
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

void AtomicFile::fail(const char* what) {
  const int error = errno;
  close(fd_);
  unlink(temporary_.c_str());
  fd_ = -1;
  throw std::runtime_error(target_ + ": " + what + ": " + std::strerror(error));
}

void AtomicFile::write(const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd_, p, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("cannot write");
    }
    p += n;
    size -= static_cast<std::size_t>(n);
    size_ += static_cast<std::size_t>(n);
  }
}

void AtomicFile::write_at(std::size_t offset, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  for (std::size_t done = 0; done < size;) {
    const ssize_t n = ::pwrite(fd_, p + done, size - done, static_cast<off_t>(offset + done));
    if (n < 0) {
      if (errno == EINTR) continue;
      // Not fail(): other threads may be writing through the descriptor; the destructor removes the file.
      throw std::runtime_error(target_ + ": cannot write: " + std::strerror(errno));
    }
    done += static_cast<std::size_t>(n);
  }
}

void AtomicFile::append_contents_of(AtomicFile& other) { copy_from(other.fd_, 0, other.size_); }

void AtomicFile::append_range_of(int fd, std::size_t from, std::size_t size) { copy_from(fd, from, size); }

void AtomicFile::copy_from(int fd, std::size_t offset, std::size_t size) {
  auto from = static_cast<loff_t>(offset);
  const auto end = static_cast<loff_t>(offset + size);
  std::vector<char> buffer;
  while (from < end) {
    ssize_t n = ::copy_file_range(fd, &from, fd_, nullptr, static_cast<std::size_t>(end - from), 0);
    if (n < 0 && (errno == EXDEV || errno == ENOSYS || errno == EINVAL)) {
      // No in-kernel copy between these files: read and write through a buffer.
      buffer.resize(1 << 20);
      n = ::pread(fd, buffer.data(), std::min<std::size_t>(buffer.size(), static_cast<std::size_t>(end - from)), from);
      if (n > 0) {
        write(buffer.data(), static_cast<std::size_t>(n));
        from += n;
        continue;
      }
    }
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("cannot write");
    }
    if (n == 0) fail("cannot copy: source ended early");
    size_ += static_cast<std::size_t>(n);
  }
}

void AtomicFile::commit() {
  if (close(fd_) != 0) {
    const int error = errno;
    unlink(temporary_.c_str());
    fd_ = -1;
    throw std::runtime_error(target_ + ": cannot write: " + std::strerror(error));
  }
  fd_ = -1;
  if (std::rename(temporary_.c_str(), target_.c_str()) != 0) {
    const int error = errno;
    unlink(temporary_.c_str());
    throw std::runtime_error(target_ + ": cannot rename the finished file into place: " + std::strerror(error));
  }
}

}  // namespace anygeo
