// STL, binary (an 80-byte header, the triangle count, 50 bytes a triangle) or ASCII: facets only,
// each with its normal, a shell's facets together. STL has no units and no colours.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string_view>

#include "io/atomic_file.hpp"
#include "io/encoded_bytes.hpp"
#include "io/float_text.hpp"
#include "io/solid_sink.hpp"

namespace anygeo {
namespace {

static_assert(std::endian::native == std::endian::little, "the STL writer writes memory as little-endian");

constexpr std::size_t kHeaderBytes = 80, kCountBytes = 4, kFacetBytes = 50;
// "facet normal" and " outer loop", three "  vertex" lines, " endloop" and "endfacet": 12 numbers
// of at most 15 characters each, with their spaces and the words and line ends.
constexpr std::size_t kAsciiFacetBytes = 12 * 16 + 80;

std::array<float, 3> unit_normal(const Corner& a, const Corner& b, const Corner& c) {
  const std::array<double, 3> n = triangle_normal(a, b, c);
  const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(length > 0)) return {0, 0, 0};
  return {static_cast<float>(n[0] / length), static_cast<float>(n[1] / length), static_cast<float>(n[2] / length)};
}

// What the header and `solid` line say: the comment on one line. A binary header must not begin
// "solid", which readers take for ASCII; the comment begins "anygeo".
std::string one_line(const std::string& text, std::size_t most) {
  std::string line = text.substr(0, most);
  for (char& c : line)
    if (c == '\n' || c == '\r') c = ' ';
  return line;
}

class StlSink final : public SolidSink {
 public:
  StlSink(AtomicFile* file, const SolidInfo& info) : SolidSink(info), file_(file) {
    if (!file_) return;
    if (info.solid.ascii_stl) {
      file_->write("solid " + one_line(info.mesh.comment, 200) + "\n");
    } else {
      std::string header = one_line(info.mesh.comment, kHeaderBytes);
      if (header.starts_with("solid")) header.insert(0, "# ");
      header.resize(kHeaderBytes, ' ');
      file_->write(header);
      file_->write(std::string(kCountBytes, '\0'));  // counted at close
    }
  }

  void close() override {
    refuse_without_shells(file_->target());
    if (info().solid.ascii_stl) {
      file_->write("endsolid " + one_line(info().mesh.comment, 200) + "\n");
      return;
    }
    if (report().triangles > 0xFFFFFFFFull)
      throw std::runtime_error(file_->target() + ": " + std::to_string(report().triangles) +
                               " triangles, more than a binary STL counts (2^32 - 1): write a 3MF");
    const auto count = static_cast<std::uint32_t>(report().triangles);
    file_->write_at(kHeaderBytes, &count, sizeof count);
  }

 protected:
  std::unique_ptr<MeshSink> make_part() const override { return std::make_unique<StlSink>(nullptr, info()); }
  void expect(std::size_t corners) override {
    facets_.reserve(corners * 8 * (info().solid.ascii_stl ? kAsciiFacetBytes : kFacetBytes));
  }
  void begin_unit(std::uint32_t) override {}
  void end_unit() override {}

  void add_shell(const Shell& shell, std::size_t) override {
    const bool ascii = info().solid.ascii_stl;
    // Written in place: a facet at most kAsciiFacetBytes as text ("facet normal", 4 lines of 3
    // numbers of 15 characters at most, the loop's words), kFacetBytes in binary.
    const std::size_t room = shell.triangles.size() * (ascii ? kAsciiFacetBytes : kFacetBytes);
    char* const start = facets_.extend(room);
    char* out = start;
    for (const auto& [a, b, c] : shell.triangles) {
      const Corner &p = shell.vertices[a], &q = shell.vertices[b], &r = shell.vertices[c];
      const std::array<float, 3> n = unit_normal(p, q, r);
      if (ascii) {
        out = text(out, "facet normal");
        out = numbers(n, out);
        out = text(out, "\n outer loop\n");
        for (const Corner* v : {&p, &q, &r}) {
          out = text(out, "  vertex");
          out = numbers(*v, out);
          *out++ = '\n';
        }
        out = text(out, " endloop\nendfacet\n");
      } else {
        std::memcpy(out, n.data(), 12);
        std::memcpy(out + 12, p.data(), 12);
        std::memcpy(out + 24, q.data(), 12);
        std::memcpy(out + 36, r.data(), 12);
        out[48] = out[49] = 0;  // the attribute byte count
        out += kFacetBytes;
      }
    }
    facets_.drop(room - static_cast<std::size_t>(out - start));
  }

  void write_solids(SolidSink& part) override {
    EncodedBytes& facets = static_cast<StlSink&>(part).facets_;
    file_->write(facets.data(), facets.size());
    facets.clear();
  }

 private:
  static char* text(char* out, std::string_view words) { return std::copy(words.begin(), words.end(), out); }
  static char* numbers(const std::array<float, 3>& v, char* out) {
    for (const float c : v) {
      *out++ = ' ';
      out = write_shortest(c, out);
    }
    return out;
  }
  AtomicFile* file_;
  EncodedBytes facets_;  // a part's
};

}  // namespace

std::unique_ptr<SolidSink> make_stl_sink(AtomicFile& file, const SolidInfo& info) {
  return std::make_unique<StlSink>(&file, info);
}

}  // namespace anygeo
