#include <fmt/format.h>

#include <algorithm>
#include <charconv>

#include "io/atomic_file.hpp"
#include "io/float_text.hpp"
#include "io/material_library.hpp"
#include "io/mesh_sink.hpp"

namespace anygeo {
namespace {

class ObjSink final : public MeshSink {
 public:
  ObjSink(AtomicFile* file, const MeshInfo& info)
      : MeshSink(info.generation, info.weld, !info.materials.empty()), file_(file), info_(info) {
    for (const std::string& name : info.rule_names) groups_.push_back(fmt::format("g g{}_{}\n", info.generation, name));
    groups_.push_back(fmt::format("g g{}_start\n", info.generation));
    for (const std::string& name : obj_material_names(info.materials)) uses_.push_back("usemtl " + name + "\n");
  }
  void close() override {}

 protected:
  std::unique_ptr<MeshSink> make_part() const override { return std::make_unique<ObjSink>(nullptr, info_); }

  void encode() override {
    // Worst cases: "v " + 3 x (15 + 1) + "\n"; "f" + per corner " " + 20 digits, + "\n"; a group
    // line and a usemtl line.
    std::size_t longest_group = 0;
    for (const std::string& g : groups_) longest_group = std::max(longest_group, g.size());
    for (const std::string& u : uses_) longest_group = std::max(longest_group, u.size());
    const std::size_t most = columns_.positions.size() * 51 + columns_.face_sizes.size() * (2 + 2 * longest_group) +
                             columns_.face_corners.size() * 21;
    bytes_.clear();
    char* const start = bytes_.extend(most);
    char* out = start;
    std::size_t vertex = 0, face = 0, at = 0;
    for (const UnitEnd& unit : unit_ends_) {
      for (; vertex < unit.vertices; ++vertex) {
        *out++ = 'v';
        for (float c : columns_.positions[vertex]) {
          *out++ = ' ';
          out = write_shortest(c, out);
        }
        *out++ = '\n';
      }
      std::uint32_t group = kNoGroup;  // every unit opens with its group, whatever came before
      std::uint32_t used = kNoGroup;   // and its material
      for (; face < unit.faces; ++face) {
        const std::uint32_t g =
            columns_.rule[face] == kStartShape ? static_cast<std::uint32_t>(groups_.size() - 1) : columns_.rule[face];
        if (g != group) {
          group = g;
          used = kNoGroup;
          out = std::copy(groups_[g].begin(), groups_[g].end(), out);
        }
        if (!uses_.empty() && columns_.material[face] != used) {
          used = columns_.material[face];
          const std::string& u = uses_[used < uses_.size() ? used : 0];
          out = std::copy(u.begin(), u.end(), out);
        }
        *out++ = 'f';
        for (std::uint8_t c = 0; c < columns_.face_sizes[face]; ++c) {
          *out++ = ' ';
          out = std::to_chars(out, out + 20, columns_.face_corners[at++] + index_offset_ + 1).ptr;
        }
        *out++ = '\n';
      }
    }
    bytes_.drop(most - static_cast<std::size_t>(out - start));
  }

  void write(MeshSink& part) override {
    const EncodedBytes& bytes = static_cast<ObjSink&>(part).bytes_;
    file_->write(bytes.data(), bytes.size());
  }

 private:
  static constexpr std::uint32_t kNoGroup = 0xFFFFFFFF;
  AtomicFile* file_;
  MeshInfo info_;
  std::vector<std::string> groups_;  // "g g5_Q12\n" by rule index, the start shape's last
  std::vector<std::string> uses_;    // "usemtl brass\n" by material index; none without materials
};

}  // namespace

std::unique_ptr<MeshSink> make_obj_sink(AtomicFile& file, const MeshInfo& info) {
  file.write("# " + info.comment + "\n");
  if (!info.materials.empty()) file.write(material_library_line(file.target()));
  return std::make_unique<ObjSink>(&file, info);
}

}  // namespace anygeo
