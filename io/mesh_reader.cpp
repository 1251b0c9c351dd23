#include "io/mesh_reader.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "compiler/limits.hpp"
#include "compiler/parse_number.hpp"
#include "compiler/source.hpp"

namespace anygeo {
namespace {

[[noreturn]] void fail(const std::string& path, std::size_t line, const std::string& message) {
  throw std::runtime_error(line ? fmt::format("{}:{}: {}", path, line, message) : fmt::format("{}: {}", path, message));
}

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

std::vector<Face> read_obj(const std::string& path, const std::string& text) {
  std::vector<std::array<float, 3>> vertices;
  std::vector<Face> faces;
  std::istringstream in(text);
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "v") {
      double x, y, z;
      if (!(words >> x >> y >> z)) fail(path, number, "a vertex needs three coordinates: v X Y Z");
      vertices.push_back(finite_point(path, number, x, y, z));
    } else if (keyword == "f") {
      Face face;
      for (std::string corner; words >> corner;) {
        // "7", or "7/1/3" with texture and normal indices, which a face has no use for.
        const auto parsed = parse_number<long>(std::string_view(corner).substr(0, corner.find('/')));
        if (!parsed) fail(path, number, fmt::format("'{}' is not a vertex index", corner));
        const long index = *parsed;
        const long resolved = index < 0 ? static_cast<long>(vertices.size()) + index + 1 : index;
        if (index == 0 || resolved < 1 || resolved > static_cast<long>(vertices.size()))
          fail(path, number, fmt::format("a face refers to vertex {}, but there {} {} before it", index,
                                         vertices.size() == 1 ? "is" : "are", vertices.size()));
        face.push_back(vertices[resolved - 1]);
      }
      check_face_size(path, number, face.size());
      faces.push_back(std::move(face));
    }
  }
  return faces;
}

// PLY: a header of elements and their properties, then the body.
struct PlyProperty {
  std::string name, type, count_type;  // count_type set for lists
};
struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::vector<PlyProperty> properties;
};

std::size_t type_size(const std::string& path, std::size_t line, const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" || type == "float32") return 4;
  if (type == "double" || type == "float64") return 8;
  fail(path, line, fmt::format("unknown property type '{}'", type));
}

class PlyBody {
 public:
  PlyBody(const std::string& path, const std::string& text, std::size_t offset, std::string format)
      : path_(path), text_(text), pos_(offset), format_(std::move(format)), ascii_(format_ == "ascii") {
    if (ascii_) words_.str(text.substr(offset));
  }

  double read(const std::string& type, const std::string& what) {
    if (ascii_) {
      double v;
      if (!(words_ >> v)) fail(path_, 0, fmt::format("the body ends before {}", what));
      return v;
    }
    const std::size_t size = type_size(path_, 0, type);
    if (pos_ + size > text_.size()) fail(path_, 0, fmt::format("the body ends before {}", what));
    unsigned char bytes[8];
    std::memcpy(bytes, text_.data() + pos_, size);
    pos_ += size;
    if (format_ == "binary_big_endian")
      for (std::size_t i = 0; i < size / 2; ++i) std::swap(bytes[i], bytes[size - 1 - i]);
    auto as = [&](auto value) {
      std::memcpy(&value, bytes, sizeof value);
      return static_cast<double>(value);
    };
    if (type == "char" || type == "int8") return as(std::int8_t{});
    if (type == "uchar" || type == "uint8") return as(std::uint8_t{});
    if (type == "short" || type == "int16") return as(std::int16_t{});
    if (type == "ushort" || type == "uint16") return as(std::uint16_t{});
    if (type == "int" || type == "int32") return as(std::int32_t{});
    if (type == "uint" || type == "uint32") return as(std::uint32_t{});
    if (type == "float" || type == "float32") return as(float{});
    return as(double{});
  }

 private:
  const std::string& path_;
  const std::string& text_;
  std::size_t pos_;
  std::string format_;
  bool ascii_;
  std::istringstream words_;
};

std::vector<Face> read_ply(const std::string& path, const std::string& text) {
  std::istringstream in(text);
  std::string line, format;
  std::vector<PlyElement> elements;
  std::size_t number = 0, body = std::string::npos;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (number == 1 && keyword != "ply") fail(path, 1, "not a PLY file: the first line must be 'ply'");
    if (keyword == "format") {
      words >> format;
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
        fail(path, number, fmt::format("unknown PLY format '{}'", format));
    } else if (keyword == "element") {
      PlyElement e;
      if (!(words >> e.name >> e.count)) fail(path, number, "expected 'element NAME COUNT'");
      elements.push_back(e);
    } else if (keyword == "property") {
      if (elements.empty()) fail(path, number, "a property before any element");
      PlyProperty p;
      words >> p.type;
      if (p.type == "list") words >> p.count_type >> p.type;
      words >> p.name;
      type_size(path, number, p.type);
      if (!p.count_type.empty()) type_size(path, number, p.count_type);
      elements.back().properties.push_back(p);
    } else if (keyword == "end_header") {
      body = static_cast<std::size_t>(in.tellg());
      break;
    }
  }
  if (body == std::string::npos || format.empty()) fail(path, 0, "the PLY header has no format or no end_header");

  PlyBody reader(path, text, body, format);
  std::vector<std::array<float, 3>> vertices;
  std::vector<Face> faces;
  for (const PlyElement& e : elements) {
    for (std::size_t i = 0; i < e.count; ++i) {
      double xyz[3] = {0, 0, 0};
      int found = 0;
      Face face;
      for (const PlyProperty& p : e.properties) {
        const std::string what = fmt::format("{} {} of {}", e.name, i + 1, e.count);
        if (!p.count_type.empty()) {
          const double count = reader.read(p.count_type, what);
          if (count < 0 || count > 1e6) fail(path, 0, fmt::format("{} has a list of {} items", what, count));
          for (std::size_t k = 0; k < static_cast<std::size_t>(count); ++k) {
            const double index = reader.read(p.type, what);
            if (e.name != "face" || (p.name != "vertex_indices" && p.name != "vertex_index")) continue;
            if (index < 0 || index >= static_cast<double>(vertices.size()) || index != std::floor(index))
              fail(path, 0, fmt::format("{} refers to vertex {}, but there are {}", what, index, vertices.size()));
            face.push_back(vertices[static_cast<std::size_t>(index)]);
          }
          continue;
        }
        const double v = reader.read(p.type, what);
        if (e.name == "vertex")
          for (int axis = 0; axis < 3; ++axis)
            if (p.name == std::string(1, static_cast<char>('x' + axis))) xyz[axis] = v, found |= 1 << axis;
      }
      if (e.name == "vertex") {
        if (found != 7) fail(path, 0, "the vertices lack an x, y or z property");
        vertices.push_back(finite_point(path, 0, xyz[0], xyz[1], xyz[2]));
      } else if (e.name == "face") {
        check_face_size(path, 0, face.size());
        faces.push_back(std::move(face));
      }
    }
  }
  return faces;
}

}  // namespace

std::vector<Face> read_mesh(const std::string& path) {
  const Source file = Source::read_file(path);
  const std::string extension = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  std::vector<Face> faces;
  if (extension == ".obj" || extension == ".OBJ")
    faces = read_obj(path, file.text());
  else if (extension == ".ply" || extension == ".PLY")
    faces = read_ply(path, file.text());
  else
    fail(path, 0, "cannot read this mesh: give an .obj or .ply file");
  if (faces.empty()) fail(path, 0, "the mesh has no faces");
  return faces;
}

}  // namespace anygeo
