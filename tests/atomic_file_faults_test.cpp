// Output files against an operating system that fails them: a full disk in the middle of a write,
// a disk that cannot sync, an NFS server that reports the error only at close, a rename refused,
// a call interrupted by a signal, a copy the kernel cannot do. Each failure must give one message
// naming the target and the reason, leave the old target as it was and no temporary behind; each
// interruption must be retried and the file come out whole.
//
// The failures are real calls failing: this executable defines the C library's functions that
// io/atomic_file.cpp calls, and the dynamic linker binds every call in the process to the
// executable's definitions before libc's. Each passes through to the next definition (libc's, or
// a sanitizer's interceptor) unless a Fault is armed for it. That is why these tests are an
// executable of their own: in anygeo_tests, the other tests' calls would go through them too.
#include <dirent.h>
#include <dlfcn.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "io/atomic_file.hpp"
#include "tests/support.hpp"

namespace {

enum class Call {
  write,
  pwrite,
  pread,
  copy_file_range,
  sync_file_range,
  fsync,
  close,
  rename,
  open,
  opendir,
  kill,
  unlink,
  count
};

// A fault armed for one function: its calls pass `skip` times, then fail `times` times with `error`.
struct Armed {
  std::atomic<bool> on{false};
  std::atomic<int> skip{0};
  std::atomic<int> times{0};
  int error = 0;
};
Armed armed[static_cast<int>(Call::count)];
// Writes of at most this many bytes (as a pipe or a signal makes them), 0: as many as asked.
std::atomic<std::size_t> most_bytes_per_write{0};
// The ranges asked to start for the disk, [from, to), failed or not.
std::vector<std::pair<off_t, off_t>> writeback_asked;

// Whether this call of `call` is to fail; errno is set if so.
bool fails(Call call) {
  Armed& fault = armed[static_cast<int>(call)];
  if (!fault.on.load() || fault.skip.fetch_sub(1) > 0 || fault.times.fetch_sub(1) <= 0) return false;
  errno = fault.error;
  return true;
}

// Armed for its lifetime; faults of different functions may be armed at once.
class Fault {
 public:
  Fault(Call call, int error, int times = 1 << 30, int skip = 0) : fault_(armed[static_cast<int>(call)]) {
    fault_.error = error;
    fault_.skip = skip;
    fault_.times = times;
    fault_.on = true;
  }
  ~Fault() { fault_.on = false; }
  Fault(const Fault&) = delete;
  Fault& operator=(const Fault&) = delete;

 private:
  Armed& fault_;
};

class ShortWrites {
 public:
  explicit ShortWrites(std::size_t most_bytes) { most_bytes_per_write = most_bytes; }
  ~ShortWrites() { most_bytes_per_write = 0; }
  ShortWrites(const ShortWrites&) = delete;
  ShortWrites& operator=(const ShortWrites&) = delete;
};

template <typename Function>
Function* next_definition(const char* name) {
  auto* function = reinterpret_cast<Function*>(dlsym(RTLD_NEXT, name));
  if (!function) std::abort();
  return function;
}

}  // namespace

// glibc declares some of these noexcept (__THROW) and some not (cancellation points); each
// definition repeats its declaration's.
extern "C" {

ssize_t write(int fd, const void* data, size_t size) {
  static auto* next = next_definition<ssize_t(int, const void*, size_t)>("write");
  if (fails(Call::write)) return -1;
  const std::size_t most = most_bytes_per_write.load();
  return next(fd, data, most ? std::min(size, most) : size);
}

ssize_t pwrite(int fd, const void* data, size_t size, off_t offset) {
  static auto* next = next_definition<ssize_t(int, const void*, size_t, off_t)>("pwrite");
  if (fails(Call::pwrite)) return -1;
  return next(fd, data, size, offset);
}

ssize_t pread(int fd, void* data, size_t size, off_t offset) {
  static auto* next = next_definition<ssize_t(int, void*, size_t, off_t)>("pread");
  if (fails(Call::pread)) return -1;
  return next(fd, data, size, offset);
}

ssize_t copy_file_range(int in, off_t* in_offset, int out, off_t* out_offset, size_t size, unsigned flags) {
  static auto* next = next_definition<ssize_t(int, off_t*, int, off_t*, size_t, unsigned)>("copy_file_range");
  if (fails(Call::copy_file_range)) return -1;
  return next(in, in_offset, out, out_offset, size, flags);
}

int sync_file_range(int fd, off_t from, off_t bytes, unsigned int flags) {
  static auto* next = next_definition<int(int, off_t, off_t, unsigned int)>("sync_file_range");
  writeback_asked.emplace_back(from, from + bytes);
  if (fails(Call::sync_file_range)) return -1;
  return next(fd, from, bytes, flags);
}

int fsync(int fd) {
  static auto* next = next_definition<int(int)>("fsync");
  if (fails(Call::fsync)) return -1;
  return next(fd);
}

int close(int fd) {
  static auto* next = next_definition<int(int)>("close");
  if (fails(Call::close)) {
    next(fd);  // as Linux does: the descriptor is gone even when close reports an error
    return -1;
  }
  return next(fd);
}

int rename(const char* from, const char* to) noexcept {
  static auto* next = next_definition<int(const char*, const char*)>("rename");
  if (fails(Call::rename)) return -1;
  return next(from, to);
}

// Only the opening of folders (to sync them) is failed: gtest and the C library open files too.
int open(const char* path, int flags, ...) {
  static auto* next = next_definition<int(const char*, int, ...)>("open");
  mode_t mode = 0;
  if (flags & (O_CREAT | O_TMPFILE)) {
    va_list rest;
    va_start(rest, flags);
    mode = static_cast<mode_t>(va_arg(rest, int));
    va_end(rest);
  }
  if ((flags & O_DIRECTORY) && fails(Call::open)) return -1;
  return next(path, flags, mode);
}

DIR* opendir(const char* path) {
  static auto* next = next_definition<DIR*(const char*)>("opendir");
  if (fails(Call::opendir)) return nullptr;
  return next(path);
}

int kill(pid_t pid, int signal) noexcept {
  static auto* next = next_definition<int(pid_t, int)>("kill");
  if (fails(Call::kill)) return -1;
  return next(pid, signal);
}

int unlink(const char* path) noexcept {
  static auto* next = next_definition<int(const char*)>("unlink");
  if (fails(Call::unlink)) return -1;
  return next(path);
}

}  // extern "C"

namespace anygeo {
namespace {

namespace fs = std::filesystem;

// Text meant to replace a file: big enough to be written in many calls.
std::string new_text() {
  std::string text;
  for (int i = 0; i < 2000; ++i) text += "v " + std::to_string(i) + " 0 0\n";
  return text;
}

class FailingSystemCalls : public testing::Test {
 protected:
  void SetUp() override { dir_ = std::make_unique<test::TempDir>(test_name()); }
  void TearDown() override { dir_.reset(); }

  // A folder per test: AtomicFile sweeps a folder for stale temporaries once per process.
  static std::string test_name() {
    return std::string("faults-") + testing::UnitTest::GetInstance()->current_test_info()->name();
  }
  std::string path(const std::string& name) const { return dir_->path(name); }

  // The folder's file names, temporaries included.
  std::vector<std::string> names() const {
    std::vector<std::string> found;
    for (const auto& entry : fs::directory_iterator(fs::path(path("")))) found.push_back(entry.path().filename());
    std::sort(found.begin(), found.end());
    return found;
  }

  // Writes `text` to `target` in pieces, as the writers do, and commits; returns the error's message,
  // or "" if it succeeded.
  static std::string write_in_pieces(const std::string& target, const std::string& text, bool synced = true) {
    try {
      AtomicFile file(target, synced);
      for (std::size_t at = 0; at < text.size(); at += 1000) file.write(std::string_view(text).substr(at, 1000));
      file.commit();
      return "";
    } catch (const std::runtime_error& e) {
      return e.what();
    }
  }

  // What a failed write leaves: the old file as it was, and no temporary beside it.
  void expect_old_file_alone(const std::string& target) const {
    EXPECT_EQ(test::read_text(target), "the old file\n");
    EXPECT_EQ(names(), std::vector<std::string>{"out.obj"});
  }

  // A target holding "the old file".
  std::string old_target() const {
    const std::string target = path("out.obj");
    write_file(target, "the old file\n");
    return target;
  }

  std::unique_ptr<test::TempDir> dir_;
};

TEST_F(FailingSystemCalls, AFullDiskInTheMiddleOfAWriteKeepsTheOldFileAndLeavesNoTemporary) {
  const std::string target = old_target();
  std::string message;
  {
    const Fault full(Call::write, ENOSPC, 1, 5);
    message = write_in_pieces(target, new_text());
  }
  EXPECT_EQ(message, target + ": cannot write: No space left on device");
  expect_old_file_alone(target);
}

TEST_F(FailingSystemCalls, ADiskThatCannotSyncTheFileFailsTheWriteBeforeTheRename) {
  const std::string target = old_target();
  std::string message;
  {
    const Fault failing(Call::fsync, EIO, 1);
    message = write_in_pieces(target, new_text());
  }
  EXPECT_EQ(message, target + ": cannot write it to disk: Input/output error");
  expect_old_file_alone(target);
}

TEST_F(FailingSystemCalls, AScratchOutputIsNeverSynced) {
  const std::string target = old_target();
  std::string message;
  {
    const Fault failing(Call::fsync, EIO);
    message = write_in_pieces(target, new_text(), false);
  }
  EXPECT_EQ(message, "");
  EXPECT_EQ(test::read_text(target), new_text());
}

// NFS and quotas report a failed write only when the file is closed.
TEST_F(FailingSystemCalls, AnErrorReportedOnlyAtCloseFailsTheWrite) {
  const std::string target = old_target();
  std::string message;
  {
    const Fault failing(Call::close, EDQUOT, 1);
    message = write_in_pieces(target, new_text());
  }
  EXPECT_EQ(message, target + ": cannot write: Disk quota exceeded");
  expect_old_file_alone(target);
}

TEST_F(FailingSystemCalls, ARefusedRenameKeepsTheOldFileAndRemovesTheFinishedOne) {
  const std::string target = old_target();
  std::string message;
  {
    const Fault refused(Call::rename, EBUSY, 1);
    message = write_in_pieces(target, new_text());
  }
  EXPECT_EQ(message, target + ": cannot rename the finished file into place: Device or resource busy");
  expect_old_file_alone(target);
}

// After the rename the new file is in place; what fails is the promise that it survives a power
// cut, and the write says so rather than return as if it were durable.
TEST_F(FailingSystemCalls, AFolderThatCannotBeSyncedIsAnErrorAfterTheFileIsInPlace) {
  const std::string target = old_target();
  std::string cannot_open, cannot_sync;
  {
    const Fault refused(Call::open, EACCES, 1);
    cannot_open = write_in_pieces(target, new_text());
  }
  EXPECT_EQ(cannot_open, target + ": cannot open its folder to make the file durable: Permission denied");
  {
    const Fault failing(Call::fsync, EIO, 1, 1);  // the file's sync passes, the folder's fails
    cannot_sync = write_in_pieces(target, "the third file\n");
  }
  EXPECT_EQ(cannot_sync, target + ": cannot make the file durable: Input/output error");
  EXPECT_EQ(test::read_text(target), "the third file\n");
  EXPECT_EQ(names(), std::vector<std::string>{"out.obj"});
}

// Some file systems cannot sync a folder at all (EINVAL): the rename is as durable as they make it.
TEST_F(FailingSystemCalls, AFileSystemThatCannotSyncFoldersStillTakesTheWrite) {
  const std::string target = old_target();
  std::string message;
  {
    const Fault unsupported(Call::fsync, EINVAL, 1, 1);
    message = write_in_pieces(target, new_text());
  }
  EXPECT_EQ(message, "");
  EXPECT_EQ(test::read_text(target), new_text());
}

// A synced file asks the disk to take its pages every 8 MiB as it grows, so that commit's fsync has
// only the last to wait for; the request is advice, and one that fails leaves the sync to fsync.
TEST_F(FailingSystemCalls, ASyncedFileStartsItsPagesForTheDiskAsItGrowsAndAFailedRequestLeavesThemToFsync) {
  const std::string target = old_target();
  const std::string text(20 << 20, 'x');
  writeback_asked.clear();
  EXPECT_EQ(write_in_pieces(target, text), "");
  // After the first of write_in_pieces' 1000-byte writes that reaches 8 MiB, and again 8 MiB on.
  const off_t first = ((8 << 20) + 999) / 1000 * 1000, second = first + ((8 << 20) + 999) / 1000 * 1000;
  EXPECT_EQ(writeback_asked, (std::vector<std::pair<off_t, off_t>>{{0, first}, {first, second}}));
  writeback_asked.clear();
  EXPECT_EQ(write_in_pieces(target, text, false), "");
  EXPECT_TRUE(writeback_asked.empty()) << "a scratch output is never synced";
  std::string message;
  {
    const Fault failing(Call::sync_file_range, EIO);
    message = write_in_pieces(target, text + "y");
  }
  EXPECT_EQ(message, "");
  EXPECT_EQ(test::read_text(target), text + "y");
}

TEST_F(FailingSystemCalls, InterruptedAndShortWritesAreCarriedOnUntilTheFileIsWhole) {
  const std::string target = old_target();
  std::string interrupted, short_written;
  {
    const Fault signals(Call::write, EINTR, 3, 2);
    interrupted = write_in_pieces(target, new_text());
  }
  EXPECT_EQ(interrupted, "");
  EXPECT_EQ(test::read_text(target), new_text());
  {
    const ShortWrites pipe_like(7);
    short_written = write_in_pieces(target, new_text() + "the end\n");
  }
  EXPECT_EQ(short_written, "");
  EXPECT_EQ(test::read_text(target), new_text() + "the end\n");
}

// A part's encoded bytes, megabytes, go to the kernel in pieces through a buffer in cache
// (io/atomic_file.cpp says why): each piece may itself be written short or interrupted.
TEST_F(FailingSystemCalls, ALargeWriteGoesThroughInPiecesAndComesOutWholeAtTheEndOrAtAnOffset) {
  std::string large(3 * (1 << 20) + 7, '\0');
  for (std::size_t i = 0; i < large.size(); ++i) large[i] = static_cast<char>('a' + i * 7919 % 26);
  const std::string target = old_target();
  {
    AtomicFile file(target);
    const ShortWrites short_by_a_pipe(100'000);
    const Fault signals(Call::write, EINTR, 4, 3);
    file.write(large);
    const Fault pwrite_signals(Call::pwrite, EINTR, 2, 1);
    file.write_at(1 << 20, std::string_view(large).substr(0, 300'000));
    file.commit();
  }
  std::string expected = large;
  expected.replace(1 << 20, 300'000, large.substr(0, 300'000));
  EXPECT_TRUE(test::read_text(target) == expected) << "the file differs from what was written";
}

// write_at: a header patched at the end, a part's block at its place.
TEST_F(FailingSystemCalls, AWriteAtAnOffsetIsRetriedWhenInterruptedAndReportedWhenItFails) {
  const std::string target = old_target();
  {
    AtomicFile file(target);
    file.write("header: ?? faces\n");
    const Fault signals(Call::pwrite, EINTR, 2);
    file.write_at(8, "12");
    file.commit();
  }
  EXPECT_EQ(test::read_text(target), "header: 12 faces\n");
  try {
    AtomicFile file(target);
    file.write("header: ?? faces\n");
    const Fault failing(Call::pwrite, EIO);
    file.write_at(8, "12");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), target + ": cannot write: Input/output error");
  }
  EXPECT_EQ(test::read_text(target), "header: 12 faces\n");
  EXPECT_EQ(names(), std::vector<std::string>{"out.obj"});
}

// What a merge does: a file's own scratch file appended to it, and a range of a part's file.
std::string append_both(const std::string& target, std::size_t range_past_end = 0) {
  AtomicFile file(target);
  AtomicFile scratch(file, ".faces");
  scratch.write(new_text());
  file.write("# header\n");
  file.append_contents_of(scratch);
  const int part = ::open(scratch.temporary_path().c_str(), O_RDONLY | O_CLOEXEC);
  try {
    file.append_range_of(part, 2, 5 + range_past_end);
  } catch (...) {
    ::close(part);
    throw;
  }
  ::close(part);
  file.commit();
  return test::read_text(target);
}

// Copied by the kernel, or through a buffer where the kernel cannot copy between the two files
// (another file system: EXDEV; an older kernel: ENOSYS; a file system without it: EINVAL).
TEST_F(FailingSystemCalls, AppendedBytesAreTheSameWhetherTheKernelOrABufferCopiesThem) {
  const std::string target = path("merged.obj");
  const std::string expected = "# header\n" + new_text() + "0 0 0";
  EXPECT_EQ(append_both(target), expected);
  for (int error : {EXDEV, ENOSYS, EINVAL}) {
    const Fault no_kernel_copy(Call::copy_file_range, error);
    EXPECT_EQ(append_both(target), expected) << "copy_file_range failing with " << std::strerror(error);
  }
  {
    const Fault signals(Call::copy_file_range, EINTR, 2);
    EXPECT_EQ(append_both(target), expected) << "copy_file_range interrupted";
  }
  EXPECT_EQ(names(), std::vector<std::string>{"merged.obj"});
}

TEST_F(FailingSystemCalls, ACopyThatFailsOrRunsOutOfSourceIsAnErrorNamingTheTarget) {
  const std::string target = old_target();
  auto message = [&](std::size_t range_past_end) {
    try {
      append_both(target, range_past_end);
      return std::string("no error");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
  };
  {
    const Fault failing(Call::copy_file_range, EIO);
    EXPECT_EQ(message(0), target + ": cannot write: Input/output error");
  }
  EXPECT_EQ(message(new_text().size()), target + ": cannot copy: source ended early");
  {
    const Fault no_kernel_copy(Call::copy_file_range, EXDEV);
    EXPECT_EQ(message(new_text().size()), target + ": cannot copy: source ended early");
    const Fault failing(Call::pread, EIO);
    EXPECT_EQ(message(0), target + ": cannot copy: Input/output error");
  }
  expect_old_file_alone(target);
}

// The signal handler's table holds 16 paths (it may not allocate): files past it are written as
// well, only unprotected from a signal.
TEST_F(FailingSystemCalls, MoreFilesAtOnceThanTheSignalHandlerTracksAreAllWritten) {
  {
    std::vector<std::unique_ptr<AtomicFile>> files;
    for (int i = 0; i < 20; ++i) {
      files.push_back(std::make_unique<AtomicFile>(path("out" + std::to_string(i) + ".obj")));
      files.back()->write("file " + std::to_string(i) + "\n");
    }
    for (auto& file : files) file->commit();
  }
  for (int i = 0; i < 20; ++i)
    EXPECT_EQ(test::read_text(path("out" + std::to_string(i) + ".obj")), "file " + std::to_string(i) + "\n");
  EXPECT_EQ(names().size(), 20U);
}

// As io/atomic_file.cpp names this host in temporaries.
std::string host() {
  char name[256] = {};
  gethostname(name, sizeof name - 1);
  std::string host = name;
  std::replace(host.begin(), host.end(), '/', '_');
  return host;
}

// A process id that no process has now: a child's, once it has ended.
pid_t gone_process() {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);
  return child;
}

class StaleTemporaries : public FailingSystemCalls {
 protected:
  // Not through AtomicFile, whose first write into the folder would sweep it.
  void leave(const std::string& name) { std::ofstream(path(name)) << "left behind\n"; }
  // Writes out.obj into the folder, which sweeps it; returns what the write printed on stderr.
  std::string write_into_folder() {
    testing::internal::CaptureStderr();
    write_file(path("out.obj"), "v 0 0 0\n");
    return testing::internal::GetCapturedStderr();
  }
};

TEST_F(StaleTemporaries, OnlyThisHostsTemporariesOfProcessesThatAreGoneAreRemoved) {
  const std::string gone = std::to_string(gone_process()), here = host();
  const std::string removed = ".a.obj.anygeo." + gone + "@" + here + ".tmp-Zvfhcf";
  const std::vector<std::string> kept = {
      ".b.obj.anygeo." + gone + "@another-host.tmp-Zvfhcf",                   // another machine's, on NFS
      ".c.obj.anygeo." + std::to_string(getpid()) + "@" + here + ".tmp-Zvf",  // this process's own
      ".d.obj.anygeo.1@" + here + ".tmp-Zvfhcf",                              // a process still running
      ".e.obj.anygeo.12x@" + here + ".tmp-Zvfhcf",                            // not a process id
      ".f.obj.anygeo.1234567890@" + here + ".tmp-Zvfhcf",                     // past any process id
      ".g.obj.anygeo.@" + here + ".tmp-Zvfhcf",
      "h.obj.anygeo." + gone + "@" + here + ".tmp-Zvfhcf",  // not hidden: a user's file
      ".i.obj.tmp-Zvfhcf.anygeo." + gone + "@" + here,      // the marks the wrong way round
      ".j.obj.anygeo." + gone + ".tmp-Zvfhcf",              // no host
      ".k.obj.anygeo." + gone + ".tmp-Zvfhcf@" + here,
  };
  leave(removed);
  for (const std::string& name : kept) leave(name);
  EXPECT_EQ(write_into_folder(),
            "anygeo: removed " + path(removed) + ", left by process " + gone + ", which is gone\n");
  std::vector<std::string> expected = kept;
  expected.push_back("out.obj");
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(names(), expected);
}

// kill(pid, 0) fails with EPERM for another user's process: it is running, its file is kept.
TEST_F(StaleTemporaries, ATemporaryOfAProcessOfAnotherUserIsKept) {
  const std::string name = ".a.obj.anygeo." + std::to_string(gone_process()) + "@" + host() + ".tmp-Zvfhcf";
  leave(name);
  std::string printed;
  {
    const Fault not_ours(Call::kill, EPERM);
    printed = write_into_folder();
  }
  EXPECT_EQ(printed, "");
  EXPECT_EQ(names(), (std::vector<std::string>{name, "out.obj"}));
}

// Neither a stale file that cannot be removed nor a folder that cannot be listed stops the write.
TEST_F(StaleTemporaries, AStaleFileThatCannotBeRemovedIsLeftQuietly) {
  const std::string name = ".a.obj.anygeo." + std::to_string(gone_process()) + "@" + host() + ".tmp-Zvfhcf";
  leave(name);
  std::string printed;
  {
    const Fault refused(Call::unlink, EACCES, 1);
    printed = write_into_folder();
  }
  EXPECT_EQ(printed, "");
  EXPECT_EQ(names(), (std::vector<std::string>{name, "out.obj"}));
}

TEST_F(StaleTemporaries, AFolderThatCannotBeListedIsWrittenWithoutASweep) {
  const std::string name = ".a.obj.anygeo." + std::to_string(gone_process()) + "@" + host() + ".tmp-Zvfhcf";
  leave(name);
  std::string printed;
  {
    const Fault refused(Call::opendir, EACCES);
    printed = write_into_folder();
  }
  EXPECT_EQ(printed, "");
  EXPECT_EQ(names(), (std::vector<std::string>{name, "out.obj"}));
}

}  // namespace
}  // namespace anygeo
