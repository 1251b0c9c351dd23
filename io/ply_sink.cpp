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

// The face element's `rule` property: the narrowest unsigned type whose maximum, the number that
// marks start faces, is above every rule index (files of up to 255 rules keep the uchar they always had).
struct RuleType {
  const char* name;
  std::size_t bytes;
  std::uint32_t start;  // the type's maximum
};

RuleType rule_type(std::size_t rules) {
  if (rules <= 0xFFu) return {"uchar", 1, 0xFFu};
  if (rules <= 0xFFFFu) return {"ushort", 2, 0xFFFFu};
  return {"uint", 4, 0xFFFFFFFFu};
}

std::string one_line(const std::string& text) {
  std::string line = text.substr(0, 200);
  for (char& c : line)
    if (c == '\n' || c == '\r') c = ' ';
  return line;
}

}  // namespace

// The header is written first with room for any counts and rewritten, same length, at the
// end; a padding comment absorbs the difference.
std::string ply_header(const MeshInfo& info, std::uint64_t vertices, std::uint64_t faces) {
  std::string head = fmt::format("ply\nformat binary_little_endian 1.0\ncomment {}\n", one_line(info.comment));
  const RuleType rule = rule_type(info.rule_names.size());
  for (std::size_t r = 0; r < info.rule_names.size(); ++r)
    head += fmt::format("comment rule {} = {}\n", r, one_line(info.rule_names[r]));
  head += fmt::format("comment rule {} = start shape\n", rule.start);
  for (std::size_t m = 1; m < info.materials.size(); ++m)
    head += fmt::format("comment material {} {}\n", m, one_line(info.materials[m]));
  const std::string material =
      info.materials.empty() ? "" : fmt::format("property {} material\n", rule_type(info.materials.size()).name);
  const std::string tail = fmt::format(
      "element vertex {}\nproperty float x\nproperty float y\nproperty float z\nelement face {}\n"
      "property list uchar int vertex_indices\nproperty {} rule\nproperty uint root\n{}end_header\n",
      vertices, faces, rule.name, material);
  // Room for two 20-digit counts, whatever they turn out to be.
  const std::size_t room = head.size() + tail.size() + 64;
  const std::size_t used = head.size() + tail.size() + std::strlen("comment \n");
  return head + "comment " + std::string(room - used - fmt::formatted_size("{}{}", vertices, faces) + 2, ' ') + "\n" +
         tail;
}

std::size_t ply_rule_bytes(std::size_t rules) { return rule_type(rules).bytes; }

namespace {

// Unwelded with the counts predicted, every block's place in the file is known once the parts
// before it are: the header is written first with the final counts, and each part writes its
// vertices and faces there as soon as it is encoded, in parallel. Otherwise the face block goes
// to a temporary file, appended when the vertices are all written.
bool writes_in_place(const MeshInfo& info) { return info.weld == Weld::none && info.predicted.has_value(); }

class PlySink final : public MeshSink {
 public:
  PlySink(AtomicFile* file, std::unique_ptr<AtomicFile> faces, const MeshInfo& info)
      : MeshSink(info.generation, info.weld, !info.materials.empty()),
        file_(file),
        faces_(std::move(faces)),
        info_(info),
        rule_(rule_type(info.rule_names.size())),
        material_bytes_(info.materials.empty() ? 0 : rule_type(info.materials.size()).bytes),
        record_(1 + rule_.bytes + 4 + material_bytes_),
        in_place_(writes_in_place(info)) {
    if (in_place_ && file_) {
      vertex_at_ = file_->size();
      face_at_ = vertex_at_ + 12 * info.predicted->corners;
      face_end_ = face_at_ + info.predicted->faces * record_ + 4 * info.predicted->corners;
    }
  }

  void close() override {
    if (vertex_count() > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max()))
      throw std::runtime_error(
          fmt::format("{} vertices are more than a PLY file's int32 indices can number", vertex_count()));
    if (in_place_) {
      if (vertex_count() != info_.predicted->corners || face_count() != info_.predicted->faces)
        throw std::logic_error(fmt::format("the run made {} faces of {} corners, not the {} of {} predicted",
                                           face_count(), vertex_count(), info_.predicted->faces,
                                           info_.predicted->corners));
      return;
    }
    file_->write_at(0, ply_header(info_, vertex_count(), face_count()));
    file_->append_contents_of(*faces_);
  }

  // Places the part after those before it.
  void sequence(Sink& sink) override {
    MeshSink::sequence(sink);
    if (!in_place_) return;
    auto& part = static_cast<PlySink&>(sink);
    part.vertex_at_ = vertex_at_ + 12 * part.index_offset_;
    part.face_at_ = face_at_;
    face_at_ += part.columns_.face_sizes.size() * record_ + part.columns_.face_corners.size() * 4;
    if (vertex_count() > info_.predicted->corners || face_at_ > face_end_)
      throw std::logic_error("the run made more faces than were predicted");
  }

  void finish(Sink& sink) override {
    MeshSink::finish(sink);
    if (!in_place_) return;
    auto& part = static_cast<PlySink&>(sink);
    file_->write_at(part.vertex_at_, part.columns_.positions.data(), part.columns_.positions.size() * 12);
    file_->write_at(part.face_at_, part.bytes_.data(), part.bytes_.size());
  }

 protected:
  std::unique_ptr<MeshSink> make_part() const override {
    return std::make_unique<PlySink>(in_place_ ? file_ : nullptr, nullptr, info_);
  }

  // bytes_ holds the vertex block (unless written in place from columns_.positions), then the face block;
  // split_ marks where.
  void encode() override {
    const std::size_t vertex_bytes = in_place_ ? 0 : columns_.positions.size() * 12;
    bytes_.clear();
    char* const start =
        bytes_.extend(vertex_bytes + columns_.face_sizes.size() * record_ + columns_.face_corners.size() * 4);
    if (vertex_bytes) std::memcpy(start, columns_.positions.data(), vertex_bytes);
    char* out = start + vertex_bytes;
    std::size_t at = 0;
    for (std::size_t f = 0; f < columns_.face_sizes.size(); ++f) {
      *out++ = static_cast<char>(columns_.face_sizes[f]);
      for (std::uint8_t c = 0; c < columns_.face_sizes[f]; ++c) {
        const auto index = static_cast<std::int32_t>(columns_.face_corners[at++] + index_offset_);
        std::memcpy(out, &index, 4);
        out += 4;
      }
      // Little-endian: the low bytes of the number are the narrower type's.
      const std::uint32_t rule = columns_.rule[f] == kStartShape ? rule_.start : columns_.rule[f];
      std::memcpy(out, &rule, rule_.bytes);
      out += rule_.bytes;
      std::memcpy(out, &columns_.root[f], 4);
      out += 4;
      if (material_bytes_) {
        std::memcpy(out, &columns_.material[f], material_bytes_);
        out += material_bytes_;
      }
    }
    split_ = vertex_bytes;
  }

  void write(MeshSink& sink) override {
    if (in_place_) return;  // written when finished
    auto& part = static_cast<PlySink&>(sink);
    file_->write(part.bytes_.data(), part.split_);
    faces_->write(part.bytes_.data() + part.split_, part.bytes_.size() - part.split_);
  }

 private:
  AtomicFile* file_;
  std::unique_ptr<AtomicFile> faces_;  // the face block, appended after the vertices at the end
  MeshInfo info_;
  RuleType rule_;
  std::size_t material_bytes_;  // 0 without materials
  std::size_t record_;          // a face's bytes besides its indices
  bool in_place_;
  // In place: the file offsets of the part's vertices and faces; of the whole, the next part's,
  // and the face block's end.
  std::uint64_t vertex_at_ = 0, face_at_ = 0, face_end_ = 0;
  std::size_t split_ = 0;
};

}  // namespace

std::unique_ptr<MeshSink> make_ply_sink(AtomicFile& file, const MeshInfo& info) {
  if (writes_in_place(info)) {
    if (info.predicted->corners > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max()))
      throw std::runtime_error(
          fmt::format("{} vertices are more than a PLY file's int32 indices can number", info.predicted->corners));
    file.write(ply_header(info, info.predicted->corners, info.predicted->faces));
    return std::make_unique<PlySink>(&file, nullptr, info);
  }
  file.write(ply_header(info, 0, 0));
  // Never committed: removed when the sink goes.
  auto faces = std::make_unique<AtomicFile>(file, ".faces");
  return std::make_unique<PlySink>(&file, std::move(faces), info);
}

}  // namespace anygeo
