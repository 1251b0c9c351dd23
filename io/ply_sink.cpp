#include <fmt/format.h>

#include <bit>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/mesh_sink.hpp"

namespace anygeo {
namespace {

static_assert(std::endian::native == std::endian::little, "the PLY writer writes memory as little-endian");

// The header is written first with room for any counts and rewritten, same length, at the end;
// a comment line absorbs the difference.
constexpr std::size_t kHeaderBytes = 512;

std::string header(const std::string& comment, std::uint64_t vertices, std::uint64_t faces) {
  // One line, short enough to leave room for the counts.
  std::string line = comment.substr(0, 200);
  for (char& c : line)
    if (c == '\n' || c == '\r') c = ' ';
  const std::string head = fmt::format("ply\nformat binary_little_endian 1.0\ncomment {}\n", line);
  const std::string tail = fmt::format(
      "element vertex {}\nproperty float x\nproperty float y\nproperty float z\nelement face {}\n"
      "property list uchar int vertex_indices\nend_header\n",
      vertices, faces);
  const std::size_t used = head.size() + tail.size() + std::strlen("comment \n");
  return head + "comment " + std::string(kHeaderBytes - used, ' ') + "\n" + tail;
}

class PlySink final : public MeshSink {
 public:
  PlySink(AtomicFile* file, std::unique_ptr<AtomicFile> faces, int generation, Weld weld, std::string comment)
      : MeshSink(generation, weld), file_(file), faces_(std::move(faces)), generation_(generation), weld_(weld),
        comment_(std::move(comment)) {}

  void close() override {
    if (vertex_count() > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max()))
      throw std::runtime_error(fmt::format("{} vertices are more than a PLY file's int32 indices can number",
                                           vertex_count()));
    file_->write_at(0, header(comment_, vertex_count(), face_count()));
    file_->append_contents_of(*faces_);
  }

 protected:
  std::unique_ptr<MeshSink> make_part() const override {
    return std::make_unique<PlySink>(nullptr, nullptr, generation_, weld_, comment_);
  }

  // bytes_ holds the vertex block, then the face block; split_ marks where.
  void encode() override {
    const std::size_t vertex_bytes = vertices_.size() * 12;
    bytes_.resize(vertex_bytes + sizes_.size() + indices_.size() * 4);
    std::memcpy(bytes_.data(), vertices_.data(), vertex_bytes);
    char* out = bytes_.data() + vertex_bytes;
    std::size_t at = 0;
    for (std::uint8_t size : sizes_) {
      *out++ = static_cast<char>(size);
      for (std::uint8_t c = 0; c < size; ++c) {
        const auto index = static_cast<std::int32_t>(indices_[at++] + index_offset_);
        std::memcpy(out, &index, 4);
        out += 4;
      }
    }
    split_ = vertex_bytes;
  }

  void write(MeshSink& sink) override {
    auto& part = static_cast<PlySink&>(sink);
    file_->write(part.bytes_.data(), part.split_);
    faces_->write(part.bytes_.data() + part.split_, part.bytes_.size() - part.split_);
  }

 private:
  AtomicFile* file_;
  std::unique_ptr<AtomicFile> faces_;  // the face block, appended after the vertices at the end
  int generation_;
  Weld weld_;
  std::string comment_;
  std::size_t split_ = 0;
};

}  // namespace

std::unique_ptr<MeshSink> make_ply_sink(AtomicFile& file, int generation, Weld weld, const std::string& comment) {
  file.write(header(comment, 0, 0));
  // Never committed: removed when the sink goes.
  auto faces = std::make_unique<AtomicFile>(file.target() + ".faces");
  return std::make_unique<PlySink>(&file, std::move(faces), generation, weld, comment);
}

}  // namespace anygeo
