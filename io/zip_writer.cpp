#include "io/zip_writer.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <stdexcept>
#include <tuple>

#include "io/atomic_file.hpp"
#include "io/crc32.hpp"

namespace anygeo {
namespace {

// Every number in a zip is little-endian.
class Record {
 public:
  Record& u16(std::uint64_t v) { return put(v, 2); }
  Record& u32(std::uint64_t v) { return put(v, 4); }
  Record& u64(std::uint64_t v) { return put(v, 8); }
  Record& text(const std::string& s) {
    bytes_ += s;
    return *this;
  }
  const std::string& bytes() const { return bytes_; }

 private:
  Record& put(std::uint64_t v, int width) {
    for (int i = 0; i < width; ++i) bytes_ += static_cast<char>((v >> (8 * i)) & 0xFF);
    return *this;
  }
  std::string bytes_;
};

constexpr std::uint32_t kLocalHeader = 0x04034b50, kCentralHeader = 0x02014b50, kEnd = 0x06054b50;
constexpr std::uint32_t kZip64End = 0x06064b50, kZip64Locator = 0x07064b50;
constexpr std::uint16_t kZip64Extra = 0x0001;
constexpr std::uint16_t kUtf8Names = 0x0800;  // general purpose bit 11: names are UTF-8
constexpr std::uint16_t kStored = 0;
// Version needed: 1.0 for stored files, 4.5 for ZIP64. Made by: 3 (Unix, for the permissions in
// the external attributes) and the APPNOTE version written to, 6.3.
constexpr std::uint16_t kPlainVersion = 10, kZip64Version = 45, kMadeBy = (3 << 8) | 63;
constexpr std::uint32_t kRegularFile = 0100644u << 16;  // -rw-r--r--
constexpr std::uint64_t kMost16 = 0xFFFF, kMost32 = 0xFFFFFFFF;

// An open member file, closed when done with.
class Source {
 public:
  explicit Source(const std::string& path) : path_(path), fd_(::open(path.c_str(), O_RDONLY | O_CLOEXEC)) {
    struct stat status {};
    if (fd_ < 0 || ::fstat(fd_, &status) != 0) fail();
    size_ = static_cast<std::uint64_t>(status.st_size);
  }
  ~Source() {
    if (fd_ >= 0) ::close(fd_);
  }
  Source(const Source&) = delete;
  Source& operator=(const Source&) = delete;
  int fd() const { return fd_; }
  std::uint64_t size() const { return size_; }

  std::uint32_t crc32() const {
    std::vector<unsigned char> buffer(1 << 20);
    std::uint32_t crc = 0;
    for (std::uint64_t at = 0; at < size_;) {
      const ssize_t n = ::pread(fd_, buffer.data(), buffer.size(), static_cast<off_t>(at));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) fail();
      crc = anygeo::crc32(crc, buffer.data(), static_cast<std::size_t>(n));
      at += static_cast<std::uint64_t>(n);
    }
    return crc;
  }

 private:
  [[noreturn]] void fail() const {
    throw std::runtime_error(path_ + ": cannot read: " + std::strerror(errno ? errno : EIO));
  }
  std::string path_;
  int fd_;
  std::uint64_t size_ = 0;
};

// MS-DOS date and time, as the headers hold them: local time, to two seconds.
std::pair<std::uint16_t, std::uint16_t> dos_now() {
  const std::time_t now = std::time(nullptr);
  std::tm t{};
  localtime_r(&now, &t);
  const int year = std::max(t.tm_year + 1900, 1980);
  return {static_cast<std::uint16_t>(t.tm_hour << 11 | t.tm_min << 5 | t.tm_sec / 2),
          static_cast<std::uint16_t>((year - 1980) << 9 | (t.tm_mon + 1) << 5 | t.tm_mday)};
}

}  // namespace

ZipWriter::ZipWriter(AtomicFile& out, std::uint64_t zip64_from, Dated dated) : out_(out), zip64_from_(zip64_from) {
  constexpr std::uint16_t kMidnight = 0, kFirstOfJanuary1980 = 1 << 5 | 1;
  std::tie(time_, date_) = dated == Dated::yes ? dos_now() : std::pair{kMidnight, kFirstOfJanuary1980};
}

void ZipWriter::local_header(const Member& m) {
  const bool big = m.size >= zip64_from_;
  // A local header's ZIP64 field holds both sizes, and only the sizes (APPNOTE 4.5.3).
  Record extra;
  if (big) extra.u16(kZip64Extra).u16(16).u64(m.size).u64(m.size);
  const std::uint64_t size32 = big ? kMost32 : m.size;
  Record header;
  header.u32(kLocalHeader).u16(big ? kZip64Version : kPlainVersion).u16(kUtf8Names).u16(kStored);
  header.u16(time_).u16(date_).u32(m.crc).u32(size32).u32(size32);
  header.u16(m.name.size()).u16(extra.bytes().size()).text(m.name).text(extra.bytes());
  out_.write(header.bytes());
}

void ZipWriter::add(const std::string& name, std::string_view bytes) {
  const Member m{name, out_.size(), bytes.size(),
                 crc32(0, reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size())};
  local_header(m);
  out_.write(bytes);
  members_.push_back(m);
}

void ZipWriter::add(const std::string& name, int fd, std::uint64_t size, std::uint32_t crc) {
  const Member m{name, out_.size(), size, crc};
  local_header(m);
  out_.append_range_of(fd, 0, size);
  members_.push_back(m);
}

void ZipWriter::add(const std::string& name, AtomicFile& contents, std::uint32_t crc) {
  const Member m{name, out_.size(), contents.size(), crc};
  local_header(m);
  out_.append_contents_of(contents);
  members_.push_back(m);
}

void ZipWriter::finish() {
  const auto big = [&](std::uint64_t v) { return v >= zip64_from_; };
  const auto field32 = [&](std::uint64_t v) { return big(v) ? kMost32 : v; };
  const std::uint64_t directory_at = out_.size();
  for (const Member& m : members_) {
    // The central directory's ZIP64 field holds what its 32-bit fields could not, in this order.
    Record extra;
    if (big(m.size) || big(m.offset)) {
      extra.u16(kZip64Extra).u16((big(m.size) ? 16 : 0) + (big(m.offset) ? 8 : 0));
      if (big(m.size)) extra.u64(m.size).u64(m.size);
      if (big(m.offset)) extra.u64(m.offset);
    }
    Record entry;
    entry.u32(kCentralHeader).u16(kMadeBy).u16(extra.bytes().empty() ? kPlainVersion : kZip64Version);
    entry.u16(kUtf8Names).u16(kStored).u16(time_).u16(date_).u32(m.crc).u32(field32(m.size)).u32(field32(m.size));
    entry.u16(m.name.size()).u16(extra.bytes().size()).u16(0);     // no comment
    entry.u16(0).u16(0).u32(kRegularFile).u32(field32(m.offset));  // disk 0, binary
    entry.text(m.name).text(extra.bytes());
    out_.write(entry.bytes());
  }
  const std::uint64_t directory_size = out_.size() - directory_at, count = members_.size();
  Record end;
  if (big(directory_at) || big(directory_size) || count >= std::min(kMost16, zip64_from_)) {
    const std::uint64_t zip64_end_at = out_.size();
    end.u32(kZip64End).u64(44).u16(kMadeBy).u16(kZip64Version).u32(0).u32(0);
    end.u64(count).u64(count).u64(directory_size).u64(directory_at);
    end.u32(kZip64Locator).u32(0).u64(zip64_end_at).u32(1);
    end.u32(kEnd).u16(0).u16(0).u16(kMost16).u16(kMost16).u32(kMost32).u32(kMost32).u16(0);
  } else {
    end.u32(kEnd).u16(0).u16(0).u16(count).u16(count).u32(directory_size).u32(directory_at).u16(0);
  }
  out_.write(end.bytes());
}

void write_zip(const std::string& path, const std::vector<ZipMember>& members, std::uint64_t zip64_from) {
  AtomicFile out(path);
  ZipWriter zip(out, zip64_from);
  for (const ZipMember& m : members) {
    const Source source(m.file);
    zip.add(m.name, source.fd(), source.size(), source.crc32());
  }
  zip.finish();
  out.commit();
}

}  // namespace anygeo
