#include "api/anygeo.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string_view>

#include "io/atomic_file.hpp"
#include "io/material_library.hpp"
#include "io/mesh_sink.hpp"
#include "io/part_manifest.hpp"
#include "io/solid_shell.hpp"
#include "io/solid_sink.hpp"
#include "runtime/stats.hpp"

namespace anygeo {
namespace {

// Reads and writes go in blocks this big: large enough that system calls cost nothing.
constexpr std::size_t kBlock = 8 << 20;
constexpr std::size_t kLongestFaceLine = 4096;

struct Part {
  std::string path;
  PartManifest manifest;
};

[[noreturn]] void damaged(const std::string& path, const std::string& what) {
  throw std::runtime_error(fmt::format("{}: {}; is it the file its manifest describes?", path, what));
}

// A part's file, read in blocks of whole records (lines, PLY faces) from an offset.
class PartFile {
 public:
  PartFile(const std::string& path, std::vector<char>& buffer)
      : path_(path), fd_(::open(path.c_str(), O_RDONLY | O_CLOEXEC)), buffer_(buffer) {
    if (fd_ < 0) throw std::runtime_error(fmt::format("{}: cannot read it: {}", path, std::strerror(errno)));
  }
  ~PartFile() { ::close(fd_); }
  PartFile(const PartFile&) = delete;
  PartFile& operator=(const PartFile&) = delete;

  int fd() const { return fd_; }
  std::uint64_t size() const { return static_cast<std::uint64_t>(::lseek(fd_, 0, SEEK_END)); }
  std::string read(std::uint64_t from, std::uint64_t to) {
    std::string text(static_cast<std::size_t>(to - from), '\0');
    if (fill(text.data(), text.size(), from) != text.size()) damaged(path_, "it ends early");
    return text;
  }
  // Calls `take` with the bytes read of [from, to) that it has not used yet (whole records
  // first, a record cut by the block's end last); it returns how many of them it used, whole
  // records only, and the rest comes again, with the next block after it.
  void records(std::uint64_t from, std::uint64_t to, const std::function<std::size_t(char*, std::size_t)>& take) {
    std::size_t have = 0;
    while (from < to) {
      const auto want = static_cast<std::size_t>(std::min<std::uint64_t>(kBlock, to - from));
      if (buffer_.size() < have + want) buffer_.resize(have + want);
      if (fill(buffer_.data() + have, want, from) != want) damaged(path_, "it ends early");
      from += want;
      have += want;
      const std::size_t used = take(buffer_.data(), have);
      std::memmove(buffer_.data(), buffer_.data() + used, have - used);
      have -= used;
    }
    if (have) damaged(path_, "its last record is cut off");
  }

 private:
  std::size_t fill(char* into, std::size_t size, std::uint64_t from) const {
    std::size_t done = 0;
    while (done < size) {
      const ssize_t got = ::pread(fd_, into + done, size - done, static_cast<off_t>(from + done));
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) break;
      done += static_cast<std::size_t>(got);
    }
    return done;
  }
  std::string path_;
  int fd_;
  std::vector<char>& buffer_;  // one for the merge: fresh memory is slow
};

// Output gathered into large writes.
class Output {
 public:
  explicit Output(AtomicFile& file) : file_(file), text_(new char[2 * kBlock]) {}
  void put(std::string_view bytes) {
    if (bytes.size() >= kBlock / 4) {  // a block of its own goes straight to the file
      flush();
      file_.write(bytes);
      return;
    }
    std::memcpy(room(bytes.size()), bytes.data(), bytes.size());
    size_ += bytes.size();
  }
  // Room for `n` (< kBlock) bytes to be written in place; then advance() past those written.
  char* room(std::size_t n) {
    if (size_ + n > 2 * kBlock) flush();
    return text_.get() + size_;
  }
  void advance(const char* end) {
    size_ = static_cast<std::size_t>(end - text_.get());
    if (size_ >= kBlock) flush();
  }
  void flush() {
    file_.write(text_.get(), size_);
    size_ = 0;
  }
  AtomicFile& file() {
    flush();
    return file_;
  }

 private:
  AtomicFile& file_;
  std::unique_ptr<char[]> text_;  // not zeroed: fresh memory is slow
  std::size_t size_ = 0;
};

// Calls `line` with each line (its '\n' included) of [from, to), which must end with a whole line.
void lines(PartFile& file, std::uint64_t from, std::uint64_t to, const std::function<void(std::string_view)>& line) {
  file.records(from, to, [&](char* data, std::size_t size) {
    std::size_t at = 0;
    for (const char* nl; (nl = static_cast<const char*>(std::memchr(data + at, '\n', size - at)));) {
      const auto end = static_cast<std::size_t>(nl - data) + 1;
      line(std::string_view(data + at, end - at));
      at = end;
    }
    return at;
  });
}

// ---- OBJ ----

// The comment, and with materials the line naming the library beside the file.
std::string obj_head(const PartManifest& m, const std::string& path) {
  const std::string head = "# " + m.comment + "\n";
  return m.materials.empty() ? head : head + material_library_line(path);
}

void merge_obj(const std::vector<Part>& parts, std::vector<char>& buffer, AtomicFile& file) {
  Output out(file);
  const PartManifest& first = parts.front().manifest;
  out.put(obj_head(first, file.target()));
  std::uint64_t offset = 0;
  for (const Part& part : parts) {
    PartFile in(part.path, buffer);
    const std::string head = obj_head(first, part.path);
    if (in.read(0, head.size()) != head) damaged(part.path, "it does not open with the run's comment");
    std::uint64_t vertices = 0, faces = 0;
    // Lines go out as they are, in spans, but face lines after the first part's, whose vertex
    // numbers move on.
    in.records(head.size(), in.size(), [&](char* data, std::size_t size) {
      std::size_t at = 0, span = 0;
      for (const char* nl; (nl = static_cast<const char*>(std::memchr(data + at, '\n', size - at)));) {
        const auto end = static_cast<std::size_t>(nl - data) + 1;
        vertices += data[at] == 'v';
        faces += data[at] == 'f';
        if (data[at] == 'f' && offset) {
          out.put(std::string_view(data + span, at - span));
          // At most as many numbers as the line has characters, each at most 20 digits; the
          // writer's lines are short (12 corners at most), so a long one is no face of anygeo's.
          if (end - at > kLongestFaceLine) damaged(part.path, "a face line is too long");
          char* o = out.room((end - at) * 21);
          *o++ = 'f';
          for (const char* p = data + at + 1; p < nl;) {
            if (*p != ' ' || p + 1 == nl) damaged(part.path, "a face line is not 'f' and vertex numbers");
            std::uint64_t index = 0;
            const char* digits = ++p;
            for (; *p >= '0' && *p <= '9'; ++p) index = index * 10 + static_cast<std::uint64_t>(*p - '0');
            if (p == digits || p - digits > 19 || (p != nl && *p != ' '))
              damaged(part.path, "a face line is not 'f' and vertex numbers");
            *o++ = ' ';
            o = std::to_chars(o, o + 20, index + offset).ptr;
          }
          *o++ = '\n';
          out.advance(o);
          span = end;
        }
        at = end;
      }
      out.put(std::string_view(data + span, at - span));
      return at;
    });
    if (vertices != part.manifest.vertices || faces != part.manifest.faces)
      damaged(part.path, fmt::format("it has {} vertices and {} faces, its manifest {} and {}", vertices, faces,
                                     part.manifest.vertices, part.manifest.faces));
    offset += vertices;
  }
  out.flush();
}

// ---- PLY ----

// A part's file has no prediction: its merge appends the face block.
MeshInfo mesh_info(const PartManifest& m) {
  return {m.generation, m.weld, m.comment, m.rule_names, std::nullopt, m.materials};
}

void merge_ply(const std::vector<Part>& parts, std::uint64_t vertices, std::uint64_t faces, std::vector<char>& buffer,
               AtomicFile& file) {
  const MeshInfo info = mesh_info(parts.front().manifest);
  const std::string head = ply_header(info, vertices, faces);
  const std::size_t rule_bytes =
      ply_rule_bytes(info.rule_names.size()) + (info.materials.empty() ? 0 : ply_rule_bytes(info.materials.size()));
  Output out(file);
  out.put(head);
  for (const Part& part : parts) {
    PartFile in(part.path, buffer);
    const PartManifest& m = part.manifest;
    if (in.read(0, head.size()) != ply_header(info, m.vertices, m.faces))
      damaged(part.path, "its header is not the run's");
    if (in.size() < head.size() + m.vertices * 12) damaged(part.path, "it ends early");
    out.file().append_range_of(in.fd(), head.size(), m.vertices * 12);  // copied by the kernel
  }
  std::uint64_t offset = 0;
  for (const Part& part : parts) {
    PartFile in(part.path, buffer);
    const PartManifest& m = part.manifest;
    std::uint64_t count = 0;
    const auto index_offset = static_cast<std::int32_t>(offset);
    // A face record: its corner count, as many int32 indices, the rule, the uint32 root (and the
    // material, counted here with the rule: it follows the root, and the merge leaves both); its
    // indices moved on in place.
    in.records(head.size() + m.vertices * 12, in.size(), [&](char* data, std::size_t size) {
      std::size_t at = 0;
      while (at < size) {
        const std::size_t corners = static_cast<unsigned char>(data[at]);
        const std::size_t record = 1 + corners * 4 + rule_bytes + 4;
        if (at + record > size) break;
        for (char* c = data + at + 1; c < data + at + 1 + corners * 4; c += 4) {
          std::int32_t index;
          std::memcpy(&index, c, 4);
          index += index_offset;
          std::memcpy(c, &index, 4);
        }
        at += record;
        ++count;
      }
      out.put(std::string_view(data, at));
      return at;
    });
    if (count != m.faces) damaged(part.path, fmt::format("it has {} faces, its manifest {}", count, m.faces));
    offset += m.vertices;
  }
  out.flush();
}

// ---- DXF ----

// Group codes whose values are handles (hexadecimal), in DXF's reference.
bool is_handle_code(int code) {
  return code == 5 || code == 105 || (code >= 320 && code <= 369) || (code >= 390 && code <= 399) || code == 480 ||
         code == 481 || code == 1005;
}

// Where a DXF's code/value pairs go: verbatim, with handles at or past `threshold` moved on by
// `shift`. Counts the entities (pairs of code 0) it is given.
class DxfPairs {
 public:
  DxfPairs(Output& out, const std::string& path) : out_(out), path_(path) {}
  // Calls back each pair: its code, its value trimmed, and both lines as they are.
  void run(PartFile& in, const std::function<void(int code, std::string_view value, std::string_view pair)>& pair) {
    lines(in, 0, in.size(), [&](std::string_view line) {
      if (!have_code_) {
        code_line_.assign(line);
        const std::string_view digits = trimmed(line);
        if (std::from_chars(digits.data(), digits.data() + digits.size(), code_).ec != std::errc())
          damaged(path_, "a DXF group code is not a number");
        have_code_ = true;
        return;
      }
      have_code_ = false;
      pair_.assign(code_line_).append(line);
      pair(code_, trimmed(line), pair_);
    });
    if (have_code_) damaged(path_, "its last group has no value");
  }
  void put_shifted(int code, std::string_view value, std::string_view pair, std::uint64_t threshold,
                   std::uint64_t shift) {
    std::uint64_t handle = 0;
    if (shift && is_handle_code(code) &&
        std::from_chars(value.data(), value.data() + value.size(), handle, 16).ec == std::errc() &&
        handle >= threshold) {
      out_.put(code_line_);
      out_.put(fmt::format("{:X}\n", handle + shift));
      return;
    }
    out_.put(pair);
  }

 private:
  static std::string_view trimmed(std::string_view s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.remove_suffix(1);
    while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
    return s;
  }
  Output& out_;
  const std::string& path_;
  bool have_code_ = false;
  int code_ = 0;
  std::string code_line_, pair_;
};

enum class Phase { head, entities, tail };

void merge_dxf(const std::vector<Part>& parts, std::uint64_t entities, std::vector<char>& buffer, AtomicFile& file) {
  const auto entities_of = [](const PartManifest& m) { return m.faces + m.lines; };
  Output out(file);
  std::uint64_t before = 0;  // entities of the parts before
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const Part& part = parts[k];
    const PartManifest& m = part.manifest;
    PartFile in(part.path, buffer);
    DxfPairs pairs(out, part.path);
    Phase phase = Phase::head;
    bool section = false;
    std::uint64_t count = 0;
    const bool last = k + 1 == parts.size();
    pairs.run(in, [&](int code, std::string_view value, std::string_view pair) {
      switch (phase) {
        case Phase::head:
          if (k == 0) out.put(pair);
          if (section && code == 2 && value == "ENTITIES") phase = Phase::entities;
          section = code == 0 && value == "SECTION";
          return;
        case Phase::entities:
          if (code == 0 && value == "ENDSEC") {
            phase = Phase::tail;
            if (last) out.put(pair);
            return;
          }
          count += code == 0;
          pairs.put_shifted(code, value, pair, m.first_handle, before);
          return;
        case Phase::tail:
          // The OBJECTS section's new handles follow the last entity's.
          if (last) pairs.put_shifted(code, value, pair, m.first_handle + entities_of(m), entities - entities_of(m));
          return;
      }
    });
    if (phase != Phase::tail) damaged(part.path, "it has no whole ENTITIES section");
    if (count != entities_of(m))
      damaged(part.path, fmt::format("it has {} entities, its manifest {}", count, entities_of(m)));
    before += count;
  }
  out.flush();
}

// ---- STL ----

// Facets are copied as they are, by the kernel: a shell is the same bytes in whichever file holds
// it; only the head (a binary STL's triangle count, or the `solid` line) is the whole run's.
void merge_stl(const std::vector<Part>& parts, const PartManifest& whole, std::vector<char>& buffer, AtomicFile& file) {
  const bool ascii = whole.solid->ascii_stl;
  if (!ascii && whole.solid_report.triangles > 0xFFFFFFFFull)
    throw std::runtime_error(
        fmt::format("{} triangles are more than a binary STL counts (2^32 - 1)", whole.solid_report.triangles));
  const std::string head =
      ascii ? ascii_stl_line("solid", whole.comment)
            : binary_stl_header(whole.comment, static_cast<std::uint32_t>(whole.solid_report.triangles));
  const std::string tail = ascii ? ascii_stl_line("endsolid", whole.comment) : std::string();
  file.write(head);
  for (const Part& part : parts) {
    PartFile in(part.path, buffer);
    const PartManifest& m = part.manifest;
    const std::string own_head =
        ascii ? head : binary_stl_header(m.comment, static_cast<std::uint32_t>(m.solid_report.triangles));
    constexpr std::uint64_t kFacetBytes = 50;  // a binary STL's
    const std::uint64_t size = in.size();
    const std::uint64_t facets = ascii ? size - std::min<std::uint64_t>(size, head.size() + tail.size())
                                       : m.solid_report.triangles * kFacetBytes;
    if (size != own_head.size() + facets + tail.size() || in.read(0, own_head.size()) != own_head ||
        (ascii && in.read(size - tail.size(), size) != tail))
      damaged(part.path,
              ascii ? "its first or last line is not the run's" : "its header or size is not its manifest's");
    file.append_range_of(in.fd(), own_head.size(), facets);
  }
  file.write(tail);
}

// ---- The parts ----

std::string extension(const std::string& path) {
  const std::size_t dot = path.rfind('.');
  if (dot == std::string::npos || path.find('/', dot) != std::string::npos) return {};
  std::string e = path.substr(dot + 1);
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

// A part's shells into the whole run's report: counts added, boxes joined, and its units' volumes
// added in the file's order, as the single run adds them.
void add_solids(PartManifest& whole, const PartManifest& part) {
  if (!part.solid) return;
  add_solid_report(whole.solid_report, part.solid_report, part.unit_volumes);
  whole.unit_volumes.insert(whole.unit_volumes.end(), part.unit_volumes.begin(), part.unit_volumes.end());
}

// Sorted by index, each of 1..N once, all of one run; or std::runtime_error saying which is not.
std::vector<Part> checked(std::vector<Part> parts) {
  if (parts.empty()) throw std::runtime_error("no parts to merge");
  std::sort(parts.begin(), parts.end(),
            [](const Part& a, const Part& b) { return a.manifest.index < b.manifest.index; });
  const PartManifest& first = parts.front().manifest;
  for (const Part& p : parts) {
    const PartManifest& m = p.manifest;
    const auto differs = [&](const char* what) {
      throw std::runtime_error(fmt::format("{} and {} are parts of different runs ({} differs): {} against {}",
                                           parts.front().path, p.path, what, first.run, m.run));
    };
    if (m.identity != first.identity || m.generation != first.generation || m.rule_names != first.rule_names ||
        m.materials != first.materials)
      differs("the rules, their parameters, the start faces or the generation");
    if (m.count != first.count) differs("the number of parts");
    if (m.format != first.format || m.comment != first.comment || m.weld != first.weld ||
        m.outlines != first.outlines || m.solid.has_value() != first.solid.has_value() ||
        (m.solid && solid_settings_json(*m.solid) != solid_settings_json(*first.solid)))
      differs("the output's format or settings");
    if (m.measured != first.measured) differs("--stats");
  }
  const int n = first.count;
  std::map<int, const Part*> by_index;
  for (const Part& p : parts) {
    if (p.manifest.index < 1 || p.manifest.index > n)
      throw std::runtime_error(fmt::format("{}: part {}/{} is no part of {}", p.path, p.manifest.index, n, n));
    const auto [at, fresh] = by_index.emplace(p.manifest.index, &p);
    if (!fresh)
      throw std::runtime_error(
          fmt::format("{} and {} are both part {}/{}", at->second->path, p.path, p.manifest.index, n));
  }
  std::string missing;
  for (int k = 1; k <= n; ++k)
    if (!by_index.count(k)) missing += fmt::format("{}{}/{}", missing.empty() ? "" : ", ", k, n);
  if (!missing.empty()) {
    const bool one = missing.find(',') == std::string::npos;
    throw std::runtime_error(fmt::format("part{} {} {} missing", one ? "" : "s", missing, one ? "is" : "are"));
  }
  for (std::size_t k = 0; k + 1 < parts.size(); ++k)
    if (parts[k].manifest.end_unit != parts[k + 1].manifest.first_unit || parts[k].manifest.units != first.units)
      throw std::runtime_error(
          fmt::format("{} and {}: their units of work do not follow on", parts[k].path, parts[k + 1].path));
  return parts;
}

}  // namespace

PartManifest merge_parts(const std::string& out, const std::vector<std::string>& paths) {
  std::vector<Part> parts;
  parts.reserve(paths.size());
  for (const std::string& path : paths) parts.push_back({path, read_manifest(path)});
  parts = checked(std::move(parts));
  PartManifest whole = parts.front().manifest;
  whole.index = whole.count = 1;
  whole.first_unit = 0;
  whole.end_unit = whole.units;
  whole.vertices = whole.faces = whole.lines = 0;
  whole.seconds = 0;
  whole.solid_report = empty_solid_report();
  whole.unit_volumes.clear();
  whole.stats.assign(whole.stats.size(), GenerationStats{});
  for (const Part& p : parts) {
    whole.vertices += p.manifest.vertices;
    whole.faces += p.manifest.faces;
    whole.lines += p.manifest.lines;
    whole.seconds = std::max(whole.seconds, p.manifest.seconds);
    append_stats(whole.stats, p.manifest.stats);
    add_solids(whole, p.manifest);
  }
  if (out.empty()) return whole;
  const std::string format = extension(out);
  if (format != "obj" && format != "ply" && format != "dxf" && format != "stl")
    throw std::runtime_error(out + ": parts merge into .obj, .ply, .dxf or .stl");
  for (const Part& p : parts)
    if (p.manifest.format != format)
      throw std::runtime_error(
          fmt::format("{} is {}, not the .{} of {}", p.path,
                      p.manifest.format.empty() ? "no file, only statistics" : "a ." + p.manifest.format, format, out));
  if (whole.weld == Weld::global)
    throw std::runtime_error("parts weld per unit or not at all: these were welded globally");
  if (format == "ply" && whole.vertices > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max()))
    throw std::runtime_error(
        fmt::format("{} vertices are more than a PLY file's int32 indices can number", whole.vertices));
  AtomicFile file(out);
  std::vector<char> buffer;
  std::optional<AtomicFile> library;  // an OBJ's materials, beside it, committed first
  if (format == "obj" && !whole.materials.empty()) {
    library.emplace(material_library_path(out));
    library->write(material_library(whole.materials, whole.comment));
  }
  if (format == "obj") merge_obj(parts, buffer, file);
  if (format == "ply") merge_ply(parts, whole.vertices, whole.faces, buffer, file);
  if (format == "dxf") merge_dxf(parts, whole.faces + whole.lines, buffer, file);
  if (format == "stl") merge_stl(parts, whole, buffer, file);
  if (library) library->commit();
  file.commit();
  return whole;
}

}  // namespace anygeo
