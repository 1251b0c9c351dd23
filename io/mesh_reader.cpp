#include "io/mesh_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <type_traits>

#include <fmt/format.h>

#include "api/anygeo.hpp"
#include "program/parse_number.hpp"

namespace anygeo {
namespace {

[[noreturn]] void fail(const std::string& path, std::size_t line, const std::string& message) {
  throw std::runtime_error(line ? fmt::format("{}:{}: {}", path, line, message) : fmt::format("{}: {}", path, message));
}

std::string amount_of_bytes(std::uint64_t bytes) {
  if (bytes >= (1u << 30) && bytes % (1u << 30) == 0) return fmt::format("{} GiB", bytes >> 30);
  if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) return fmt::format("{} MiB", bytes >> 20);
  return fmt::format("{} bytes", bytes);
}

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// The words of one line, split at blanks.
class Words {
 public:
  explicit Words(std::string_view line) : rest_(line) {}
  bool next(std::string_view& word) {
    std::size_t begin = 0;
    while (begin < rest_.size() && blank(rest_[begin])) ++begin;
    std::size_t end = begin;
    while (end < rest_.size() && !blank(rest_[end])) ++end;
    word = rest_.substr(begin, end - begin);
    rest_.remove_prefix(end);
    return !word.empty();
  }

 private:
  std::string_view rest_;
};

// A whole word as a number.
template <typename T>
bool parse(std::string_view word, T& value) {
  if constexpr (std::is_floating_point_v<T>)
    if (!word.empty() && word[0] == '+') word.remove_prefix(1);  // C's and C++'s streams read it too
  const std::optional<T> parsed = parse_number<T>(word);
  if (parsed) value = *parsed;
  return parsed.has_value();
}

// A mesh file read a piece at a time: lines (OBJ, a PLY header), then words or bytes (a PLY body).
class MeshFile {
 public:
  MeshFile(const std::string& path, const MeshLimits& limits) : path_(path), limits_(limits) {
    std::error_code error;
    if (std::filesystem::is_directory(path, error)) throw std::runtime_error(path + ": cannot read: it is a directory");
    in_.open(path, std::ios::binary);
    if (!in_) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
  }

  const std::string& path() const { return path_; }
  // The 1-based number of the line last read.
  std::size_t line_number() const { return line_; }

  // The next line, without its line break; false at the end of the file.
  bool line(std::string_view& out) {
    std::size_t scanned = begin_;
    for (;;) {
      const char* found = end_ > scanned
                              ? static_cast<const char*>(std::memchr(buffer_.data() + scanned, '\n', end_ - scanned))
                              : nullptr;
      if (found) {
        const std::size_t at = static_cast<std::size_t>(found - buffer_.data());
        check_length(at - begin_, "line");
        out = std::string_view(buffer_.data() + begin_, at - begin_);
        begin_ = at + 1;
        ++line_;
        return true;
      }
      check_length(end_ - begin_, "line");
      scanned = end_ - begin_;
      if (!fill()) break;
      scanned += begin_;
    }
    if (begin_ == end_) return false;
    out = std::string_view(buffer_.data() + begin_, end_ - begin_);  // the last line, without a line break
    begin_ = end_;
    ++line_;
    return true;
  }

  // The next word of text that runs across lines; false at the end of the file.
  bool word(std::string_view& out) {
    for (;;) {
      while (begin_ < end_ && (blank(buffer_[begin_]) || buffer_[begin_] == '\n')) line_ += buffer_[begin_++] == '\n';
      if (begin_ < end_ || !fill()) break;
    }
    std::size_t end = begin_;
    for (;;) {
      while (end < end_ && !blank(buffer_[end]) && buffer_[end] != '\n') ++end;
      check_length(end - begin_, "word");
      if (end < end_) break;
      const std::size_t offset = end - begin_;
      if (!fill()) break;
      end = begin_ + offset;
    }
    out = std::string_view(buffer_.data() + begin_, end - begin_);
    begin_ = end;
    return !out.empty();
  }

  // The next `size` bytes; false if the file ends first.
  bool bytes(void* out, std::size_t size) {
    lines_end_ = true;
    while (end_ - begin_ < size)
      if (!fill()) return false;
    std::memcpy(out, buffer_.data() + begin_, size);
    begin_ += size;
    return true;
  }

 private:
  static constexpr std::size_t kPiece = std::size_t(1) << 20;

  void check_length(std::size_t length, const char* what) const {
    if (length > limits_.line_bytes)
      fail(path_, line_ + 1,
           fmt::format("a {} longer than {}: not a mesh file", what, amount_of_bytes(limits_.line_bytes)));
  }

  // Reads the next piece after what is still unread; false at the end of the file. Pointers
  // into the buffer, and the views handed out, are invalid after it.
  bool fill() {
    if (!in_) return false;
    std::copy(buffer_.begin() + static_cast<std::ptrdiff_t>(begin_),
              buffer_.begin() + static_cast<std::ptrdiff_t>(end_), buffer_.begin());
    end_ -= begin_;
    begin_ = 0;
    if (buffer_.size() < end_ + kPiece) buffer_.resize(end_ + kPiece);
    // Up to the limit and no further: a byte past it is found while the line that holds it is read.
    if (read_ == limits_.bytes) {
      if (in_.peek() == std::ifstream::traits_type::eof()) return false;
      fail(path_, lines_end_ ? 0 : line_ + 1,
           fmt::format("the file is larger than {}, more than a mesh may be", amount_of_bytes(limits_.bytes)));
    }
    in_.read(buffer_.data() + end_,
             static_cast<std::streamsize>(std::min<std::uint64_t>(kPiece, limits_.bytes - read_)));
    const auto got = static_cast<std::size_t>(in_.gcount());
    if (in_.bad()) throw std::runtime_error(path_ + ": cannot read: " + std::strerror(errno));
    end_ += got;
    read_ += got;
    return got > 0;
  }

  std::string path_;
  const MeshLimits& limits_;
  std::ifstream in_;
  std::vector<char> buffer_;
  std::size_t begin_ = 0, end_ = 0;  // the unread bytes in buffer_
  std::uint64_t read_ = 0;
  std::size_t line_ = 0;
  bool lines_end_ = false;  // in a binary body, where lines mean nothing
};

void check_face_size(const std::string& path, std::size_t line, std::size_t size) {
  if (size < static_cast<std::size_t>(kMinFaceSize) || size > static_cast<std::size_t>(kMaxFaceSize))
    fail(path, line, fmt::format("a face has {} corners; faces have {} to {}", size, kMinFaceSize, kMaxFaceSize));
}

std::array<float, 3> finite_point(const std::string& path, std::size_t line, double x, double y, double z) {
  const std::array<float, 3> p{static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)};
  for (float c : p)
    if (!std::isfinite(c)) fail(path, line, "a vertex coordinate is not a finite float32 number");
  return p;
}

// What a mesh holds so far, checked against its limits as it grows.
class MeshContents {
 public:
  MeshContents(const std::string& path, const MeshLimits& limits) : path_(path), limits_(limits) {}

  void check_vertex_count(std::size_t line, std::uint64_t count) const {
    if (count > limits_.vertices)
      fail(path_, line, fmt::format("{} vertices, more than a mesh may have ({})", count, limits_.vertices));
  }
  void add_vertex(std::size_t line, const std::array<float, 3>& p) {
    check_vertex_count(line, vertices.size() + 1);
    vertices.push_back(p);
  }
  void add_face(std::size_t line, Face face) {
    check_face_size(path_, line, face.size());
    corners_ += face.size();
    if (corners_ > limits_.corners)
      fail(path_, line,
           fmt::format("the faces have more than {} corners in all, more than a mesh may have", limits_.corners));
    faces.push_back(std::move(face));
  }

  std::vector<std::array<float, 3>> vertices;
  std::vector<Face> faces;

 private:
  const std::string& path_;
  const MeshLimits& limits_;
  std::uint64_t corners_ = 0;
};

std::vector<Face> read_obj(MeshFile& file, const MeshLimits& limits) {
  const std::string& path = file.path();
  MeshContents mesh(path, limits);
  for (std::string_view line; file.line(line);) {
    const std::size_t number = file.line_number();
    Words words(line);
    std::string_view keyword;
    words.next(keyword);
    if (keyword == "v") {
      double xyz[3];
      for (double& c : xyz)
        if (std::string_view w; !words.next(w) || !parse(w, c))
          fail(path, number, "a vertex needs three coordinates: v X Y Z");
      mesh.add_vertex(number, finite_point(path, number, xyz[0], xyz[1], xyz[2]));
    } else if (keyword == "f") {
      const auto& vertices = mesh.vertices;
      Face face;
      for (std::string_view corner; words.next(corner);) {
        // "7", or "7/1/3" with texture and normal indices, which a face has no use for.
        const auto parsed = parse_number<long>(corner.substr(0, corner.find('/')));
        if (!parsed) fail(path, number, fmt::format("'{}' is not a vertex index", corner));
        const long index = *parsed;
        const long resolved = index < 0 ? static_cast<long>(vertices.size()) + index + 1 : index;
        if (index == 0 || resolved < 1 || resolved > static_cast<long>(vertices.size()))
          fail(path, number,
               fmt::format("a face refers to vertex {}, but there {} {} before it", index,
                           vertices.size() == 1 ? "is" : "are", vertices.size()));
        face.push_back(vertices[resolved - 1]);
      }
      mesh.add_face(number, std::move(face));
    }
  }
  return std::move(mesh.faces);
}

// PLY: a header of elements and their properties, then the body.
enum class PlyType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

PlyType ply_type(const std::string& path, std::size_t line, std::string_view name) {
  if (name == "char" || name == "int8") return PlyType::int8;
  if (name == "uchar" || name == "uint8") return PlyType::uint8;
  if (name == "short" || name == "int16") return PlyType::int16;
  if (name == "ushort" || name == "uint16") return PlyType::uint16;
  if (name == "int" || name == "int32") return PlyType::int32;
  if (name == "uint" || name == "uint32") return PlyType::uint32;
  if (name == "float" || name == "float32") return PlyType::float32;
  if (name == "double" || name == "float64") return PlyType::float64;
  fail(path, line, fmt::format("unknown property type '{}'", name));
}

std::size_t size_of(PlyType type) {
  switch (type) {
    case PlyType::int8:
    case PlyType::uint8: return 1;
    case PlyType::int16:
    case PlyType::uint16: return 2;
    case PlyType::int32:
    case PlyType::uint32:
    case PlyType::float32: return 4;
    case PlyType::float64: return 8;
  }
  return 8;
}

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::float32;
  bool list = false;
  PlyType count_type = PlyType::uint8;  // for lists
};
struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::vector<PlyProperty> properties;
};

enum class PlyFormat { ascii, binary_little_endian, binary_big_endian };

// The values of a PLY body, one at a time.
class PlyBody {
 public:
  PlyBody(MeshFile& file, PlyFormat format) : file_(file), format_(format) {}

  // A value of the `index`th element of `element` (for the message when the body ends before it).
  double read(PlyType type, const PlyElement& element, std::size_t index) {
    if (format_ == PlyFormat::ascii) {
      double v;
      if (std::string_view w; !file_.word(w) || !parse(w, v)) ends_before(element, index);
      return v;
    }
    const std::size_t size = size_of(type);
    unsigned char bytes[8];
    if (!file_.bytes(bytes, size)) ends_before(element, index);
    if (format_ == PlyFormat::binary_big_endian) std::reverse(bytes, bytes + size);
    auto as = [&](auto value) {
      std::memcpy(&value, bytes, sizeof value);
      return static_cast<double>(value);
    };
    switch (type) {
      case PlyType::int8: return as(std::int8_t{});
      case PlyType::uint8: return as(std::uint8_t{});
      case PlyType::int16: return as(std::int16_t{});
      case PlyType::uint16: return as(std::uint16_t{});
      case PlyType::int32: return as(std::int32_t{});
      case PlyType::uint32: return as(std::uint32_t{});
      case PlyType::float32: return as(float{});
      case PlyType::float64: return as(double{});
    }
    return 0;
  }

 private:
  [[noreturn]] void ends_before(const PlyElement& element, std::size_t index) const {
    fail(file_.path(), 0, fmt::format("the body ends before {} {} of {}", element.name, index + 1, element.count));
  }

  MeshFile& file_;
  PlyFormat format_;
};

// The header's elements with their properties, and the body's format.
struct PlyHeader {
  std::vector<PlyElement> elements;
  PlyFormat format;
};

PlyHeader read_ply_header(MeshFile& file, MeshContents& mesh) {
  const std::string& path = file.path();
  std::vector<PlyElement> elements;
  std::optional<PlyFormat> format;
  bool header_ends = false;
  for (std::string_view line; !header_ends && file.line(line);) {
    const std::size_t number = file.line_number();
    Words words(line);
    std::string_view keyword, word;
    words.next(keyword);
    if (number == 1 && keyword != "ply") fail(path, 1, "not a PLY file: the first line must be 'ply'");
    if (keyword == "format") {
      words.next(word);
      if (word == "ascii")
        format = PlyFormat::ascii;
      else if (word == "binary_little_endian")
        format = PlyFormat::binary_little_endian;
      else if (word == "binary_big_endian")
        format = PlyFormat::binary_big_endian;
      else
        fail(path, number, fmt::format("unknown PLY format '{}'", word));
    } else if (keyword == "element") {
      PlyElement e;
      if (std::string_view count; !words.next(word) || !words.next(count) || !parse(count, e.count))
        fail(path, number, "expected 'element NAME COUNT'");
      e.name = word;
      if (e.name == "vertex") mesh.check_vertex_count(number, e.count);
      elements.push_back(e);
    } else if (keyword == "property") {
      if (elements.empty()) fail(path, number, "a property before any element");
      PlyProperty p;
      words.next(word);
      if (word == "list") {
        p.list = true;
        words.next(word);
        p.count_type = ply_type(path, number, word);
        words.next(word);
      }
      p.type = ply_type(path, number, word);
      words.next(word);
      p.name = word;
      elements.back().properties.push_back(p);
    } else if (keyword == "end_header") {
      header_ends = true;
    }
  }
  if (!header_ends || !format) fail(path, 0, "the PLY header has no format or no end_header");
  return {std::move(elements), *format};
}

// Item `i` of element `e`: a vertex's position, a face's corners (of the vertices read so far), or
// anything else read past.
void read_ply_item(PlyBody& body, const std::string& path, const PlyElement& e, std::size_t i, MeshContents& mesh) {
  const bool vertex = e.name == "vertex", face = e.name == "face";
  double xyz[3] = {0, 0, 0};
  int found = 0;
  Face corners;
  for (const PlyProperty& p : e.properties) {
    if (p.list) {
      const double count = body.read(p.count_type, e, i);
      if (count < 0 || count > 1e6)
        fail(path, 0, fmt::format("{} {} of {} has a list of {} items", e.name, i + 1, e.count, count));
      const bool indices = face && (p.name == "vertex_indices" || p.name == "vertex_index");
      for (std::size_t k = 0; k < static_cast<std::size_t>(count); ++k) {
        const double index = body.read(p.type, e, i);
        if (!indices) continue;
        if (index < 0 || index >= static_cast<double>(mesh.vertices.size()) || index != std::floor(index))
          fail(path, 0,
               fmt::format("{} {} of {} refers to vertex {}, but there are {}", e.name, i + 1, e.count, index,
                           mesh.vertices.size()));
        corners.push_back(mesh.vertices[static_cast<std::size_t>(index)]);
      }
      continue;
    }
    const double v = body.read(p.type, e, i);
    if (vertex && p.name.size() == 1 && p.name[0] >= 'x' && p.name[0] <= 'z') {
      xyz[p.name[0] - 'x'] = v;
      found |= 1 << (p.name[0] - 'x');
    }
  }
  if (vertex) {
    if (found != 7) fail(path, 0, "the vertices lack an x, y or z property");
    mesh.add_vertex(0, finite_point(path, 0, xyz[0], xyz[1], xyz[2]));
  } else if (face) {
    mesh.add_face(0, std::move(corners));
  }
}

std::vector<Face> read_ply(MeshFile& file, const MeshLimits& limits) {
  MeshContents mesh(file.path(), limits);
  const PlyHeader header = read_ply_header(file, mesh);
  PlyBody body(file, header.format);
  for (const PlyElement& e : header.elements) {
    if (e.properties.empty()) continue;  // nothing to read, however many there are
    if (e.name == "vertex") mesh.vertices.reserve(e.count);
    for (std::size_t i = 0; i < e.count; ++i) read_ply_item(body, file.path(), e, i, mesh);
  }
  return std::move(mesh.faces);
}

}  // namespace

std::vector<Face> read_mesh_within(const std::string& path, const MeshLimits& limits) {
  const std::string extension = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  const bool obj = extension == ".obj" || extension == ".OBJ", ply = extension == ".ply" || extension == ".PLY";
  if (!obj && !ply) fail(path, 0, "cannot read this mesh: give an .obj or .ply file");
  MeshFile file(path, limits);
  std::vector<Face> faces = obj ? read_obj(file, limits) : read_ply(file, limits);
  if (faces.empty()) fail(path, 0, "the mesh has no faces");
  return faces;
}

std::vector<Face> read_mesh(const std::string& path) { return read_mesh_within(path, MeshLimits{}); }

}  // namespace anygeo
