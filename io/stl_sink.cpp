// STL, binary (an 80-byte header, the triangle count, 50 bytes a triangle) or ASCII: facets only,
// each with its normal, a shell's facets together. STL has no units and no colours.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string_view>

#include "io/atomic_file.hpp"
#include "io/encoded_bytes.hpp"
#include "io/float_text.hpp"
#include "io/solid_sink.hpp"
#include "program/bit_cast.hpp"

namespace anygeo {
namespace {

static_assert(std::endian::native == std::endian::little, "the STL writer writes memory as little-endian");

constexpr std::size_t kHeaderBytes = 80, kCountBytes = 4, kFacetBytes = 50;
// "facet normal" and " outer loop", three "  vertex" lines, " endloop" and "endfacet": 12 numbers
// of at most 15 characters each, with their spaces and the words and line ends.
constexpr std::size_t kAsciiFacetBytes = 12 * 16 + 80;

// Facets' unit normals, a block at a time: the cross product of the edges from a facet's first
// corner, divided by its length, all in double, over arrays of the block's corners, which the compiler
// makes vector instructions of; the square root and the divisions are rounded the same whichever
// instruction computes them. One facet at a time, their latency made the normals a quarter of a
// generation-7 binary STL's time, all of it on the thread that writes the file.
class FacetBlock {
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();

 public:
  static constexpr std::size_t kFacets = 64;
  std::size_t size() const { return size_; }
  void clear() { size_ = 0; }
  void add(const Corner& a, const Corner& b, const Corner& c) {
    for (int k = 0; k < 3; ++k) {
      corners_[k][size_] = a[k];
      corners_[3 + k][size_] = b[k];
      corners_[6 + k][size_] = c[k];
    }
    ++size_;
  }
  // The normals of the facets added, [0, size()).
  void compute_normals() {
    for (std::size_t i = 0; i < kFacets; ++i) {  // every lane, those past size() too: one trip count
      const double ax = corners_[0][i], ay = corners_[1][i], az = corners_[2][i];
      const double ux = static_cast<double>(corners_[3][i]) - ax, uy = static_cast<double>(corners_[4][i]) - ay,
                   uz = static_cast<double>(corners_[5][i]) - az;
      const double vx = static_cast<double>(corners_[6][i]) - ax, vy = static_cast<double>(corners_[7][i]) - ay,
                   vz = static_cast<double>(corners_[8][i]) - az;
      const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
      const double length = std::sqrt(nx * nx + ny * ny + nz * nz);
      // Divided whatever the length, and zero where it is not more than 0 (or is NaN) by a mask of
      // bits: GCC vectorises no loop that chooses between floats by a comparison, which may trap.
      // The length is +0, more, or NaN, so more than 0 is (0, +inf] of its bits.
      const std::uint32_t kept =
          bit_cast<std::uint64_t>(length) - 1 < bit_cast<std::uint64_t>(kInfinity) ? ~std::uint32_t{0} : 0;
      const float x = static_cast<float>(nx / length), y = static_cast<float>(ny / length),
                  z = static_cast<float>(nz / length);
      normals_[0][i] = bit_cast<float>(bit_cast<std::uint32_t>(x) & kept);
      normals_[1][i] = bit_cast<float>(bit_cast<std::uint32_t>(y) & kept);
      normals_[2][i] = bit_cast<float>(bit_cast<std::uint32_t>(z) & kept);
    }
  }
  std::array<float, 3> normal(std::size_t i) const { return {normals_[0][i], normals_[1][i], normals_[2][i]}; }

 private:
  std::array<std::array<float, kFacets>, 9> corners_{};  // each facet's a, b and c, x y z each
  std::array<std::array<float, kFacets>, 3> normals_{};
  std::size_t size_ = 0;
};

// What the header and `solid` line say: the comment on one line.
std::string one_line(const std::string& text, std::size_t most) {
  std::string line = text.substr(0, most);
  for (char& c : line)
    if (c == '\n' || c == '\r') c = ' ';
  return line;
}

// A part keeps its shells packed, not as facets: each shell's vertex and triangle counts (16 bits
// each), its vertices, and its triangles as 8-bit numbers of them. A quad's shell is then 136
// bytes where its twelve facets are 600, and it is the file that encodes the facets, as it writes
// them, into a buffer that stays in cache: the parts in flight (two a thread) held their facets,
// about 20 MB each at generation 10, and all of it fresh memory the kernel had to clear first.
using ShellCount = std::uint16_t;
using VertexNumber = std::uint8_t;
static_assert(4 * kMaxFaceSize <= 256 && 8 * kMaxFaceSize <= 0xFFFF,
              "a frame's shell has 4 vertices a corner, numbered in 8 bits, and 8 triangles, counted in 16");
constexpr std::size_t kPackedVertexBytes = sizeof(Corner), kPackedTriangleBytes = 3 * sizeof(VertexNumber);

class BinaryStlSink final : public SolidSink {
 public:
  BinaryStlSink(AtomicFile* file, const SolidInfo& info) : SolidSink(info), file_(file) {
    if (!file_) return;
    file_->write(binary_stl_header(info.mesh.comment, 0));  // counted at close
    facets_ = std::make_unique<char[]>(kFacetsAtOnce * kFacetBytes);
  }

  void close() override {
    refuse_without_shells(file_->target());
    if (report().triangles > 0xFFFFFFFFull)
      throw std::runtime_error(file_->target() + ": " + std::to_string(report().triangles) +
                               " triangles, more than a binary STL counts (2^32 - 1): write a 3MF");
    const auto count = static_cast<std::uint32_t>(report().triangles);
    file_->write_at(kHeaderBytes, &count, sizeof count);
  }

 protected:
  std::unique_ptr<MeshSink> make_part() const override { return std::make_unique<BinaryStlSink>(nullptr, info()); }
  // A face's corners, four vertices and eight triangles each at most, and its shell's two counts.
  void expect(std::size_t corners) override {
    shells_.reserve(corners * (4 * kPackedVertexBytes + 8 * kPackedTriangleBytes + 2 * sizeof(ShellCount)));
  }
  void begin_unit(std::uint32_t) override {}
  void end_unit() override {}

  void add_shell(const Shell& shell, std::size_t) override {
    const std::size_t vertices = shell.vertices.size(), triangles = shell.triangles.size();
    char* out =
        shells_.extend(2 * sizeof(ShellCount) + vertices * kPackedVertexBytes + triangles * kPackedTriangleBytes);
    const std::array<ShellCount, 2> counts{static_cast<ShellCount>(vertices), static_cast<ShellCount>(triangles)};
    std::memcpy(out, counts.data(), sizeof counts);
    out += sizeof counts;
    std::memcpy(out, shell.vertices.data(), vertices * kPackedVertexBytes);
    out += vertices * kPackedVertexBytes;
    for (const auto& triangle : shell.triangles) {
      const std::array<VertexNumber, 3> numbers{static_cast<VertexNumber>(triangle[0]),
                                                static_cast<VertexNumber>(triangle[1]),
                                                static_cast<VertexNumber>(triangle[2])};
      std::memcpy(out, numbers.data(), sizeof numbers);
      out += sizeof numbers;
    }
  }

  void write_solids(SolidSink& part) override {
    EncodedBytes& shells = static_cast<BinaryStlSink&>(part).shells_;
    char* const facets = facets_.get();
    std::size_t held = 0;
    const auto add_normals = [&] {
      block_.compute_normals();
      const std::size_t first = held - block_.size();
      for (std::size_t i = 0; i < block_.size(); ++i)
        std::memcpy(facets + (first + i) * kFacetBytes, block_.normal(i).data(), 12);
      block_.clear();
    };
    for (const char *p = shells.data(), *end = p + shells.size(); p < end;) {
      std::array<ShellCount, 2> counts;
      std::memcpy(counts.data(), p, sizeof counts);
      const char* const vertices = p + sizeof counts;
      p = vertices + counts[0] * kPackedVertexBytes;
      for (ShellCount t = 0; t < counts[1]; ++t, p += kPackedTriangleBytes) {
        std::array<VertexNumber, 3> numbers;
        std::memcpy(numbers.data(), p, sizeof numbers);
        std::array<Corner, 3> corners;
        for (int k = 0; k < 3; ++k)
          std::memcpy(&corners[k], vertices + numbers[k] * kPackedVertexBytes, sizeof(Corner));
        char* const out = facets + held * kFacetBytes;
        std::memcpy(out + 12, corners.data(), 36);
        out[48] = out[49] = 0;  // the attribute byte count
        block_.add(corners[0], corners[1], corners[2]);
        ++held;
        if (block_.size() == FacetBlock::kFacets) add_normals();
        if (held == kFacetsAtOnce) {
          file_->write(facets, held * kFacetBytes);
          held = 0;
        }
      }
    }
    add_normals();
    file_->write(facets, held * kFacetBytes);
    shells.clear();
  }

 private:
  // As many facets as the file writes without copying them again (AtomicFile::kThroughCache),
  // whole blocks of them.
  static constexpr std::size_t kFacetsAtOnce =
      AtomicFile::kThroughCache / kFacetBytes / FacetBlock::kFacets * FacetBlock::kFacets;
  AtomicFile* file_;
  std::unique_ptr<char[]> facets_;  // the file's
  FacetBlock block_;
  EncodedBytes shells_;  // a part's, packed
};

// ASCII facets are text, twelve numbers each written shortest: costly enough to encode in the
// parts, in parallel, where binary facets are a copy.
class AsciiStlSink final : public SolidSink {
 public:
  AsciiStlSink(AtomicFile* file, const SolidInfo& info) : SolidSink(info), file_(file) {
    if (file_) file_->write(ascii_stl_line("solid", info.mesh.comment));
  }

  void close() override {
    refuse_without_shells(file_->target());
    file_->write(ascii_stl_line("endsolid", info().mesh.comment));
  }

 protected:
  std::unique_ptr<MeshSink> make_part() const override { return std::make_unique<AsciiStlSink>(nullptr, info()); }
  void expect(std::size_t corners) override { facets_.reserve(corners * 8 * kAsciiFacetBytes); }
  void begin_unit(std::uint32_t) override {}
  void end_unit() override {}

  void add_shell(const Shell& shell, std::size_t) override {
    // Written in place, kAsciiFacetBytes a facet at most.
    const std::size_t room = shell.triangles.size() * kAsciiFacetBytes;
    char* const start = facets_.extend(room);
    char* out = start;
    for (std::size_t first = 0; first < shell.triangles.size(); first += FacetBlock::kFacets) {
      const std::size_t last = std::min(shell.triangles.size(), first + FacetBlock::kFacets);
      block_.clear();
      for (std::size_t t = first; t < last; ++t) {
        const auto& [a, b, c] = shell.triangles[t];
        block_.add(shell.vertices[a], shell.vertices[b], shell.vertices[c]);
      }
      block_.compute_normals();
      for (std::size_t t = first; t < last; ++t) {
        out = text(out, "facet normal");
        out = numbers(block_.normal(t - first), out);
        out = text(out, "\n outer loop\n");
        for (const std::uint32_t v : shell.triangles[t]) {
          out = text(out, "  vertex");
          out = numbers(shell.vertices[v], out);
          *out++ = '\n';
        }
        out = text(out, " endloop\nendfacet\n");
      }
    }
    facets_.drop(room - static_cast<std::size_t>(out - start));
  }

  void write_solids(SolidSink& part) override {
    EncodedBytes& facets = static_cast<AsciiStlSink&>(part).facets_;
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
  FacetBlock block_;
};

}  // namespace

std::string binary_stl_header(const std::string& comment, std::uint32_t triangles) {
  std::string header = one_line(comment, kHeaderBytes);
  if (header.starts_with("solid")) header.insert(0, "# ");
  header.resize(kHeaderBytes, ' ');
  header.append(reinterpret_cast<const char*>(&triangles), kCountBytes);
  return header;
}

std::string ascii_stl_line(const char* word, const std::string& comment) {
  return std::string(word) + " " + one_line(comment, 200) + "\n";
}

std::unique_ptr<SolidSink> make_stl_sink(AtomicFile& file, const SolidInfo& info) {
  if (info.solid.ascii_stl) return std::make_unique<AsciiStlSink>(&file, info);
  return std::make_unique<BinaryStlSink>(&file, info);
}

}  // namespace anygeo
