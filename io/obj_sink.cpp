#include <charconv>

#include "io/atomic_file.hpp"
#include "io/mesh_sink.hpp"

namespace anygeo {
namespace {

class ObjSink final : public MeshSink {
 public:
  ObjSink(AtomicFile* file, int generation, Weld weld) : MeshSink(generation, weld), file_(file), generation_(generation), weld_(weld) {}
  void close() override {}

 protected:
  std::unique_ptr<MeshSink> make_part() const override { return std::make_unique<ObjSink>(nullptr, generation_, weld_); }

  void encode() override {
    // Worst cases: "v " + 3 x (15 + 1) + "\n"; "f" + per corner " " + 20 digits, + "\n".
    bytes_.resize(vertices_.size() * 51 + sizes_.size() * 2 + indices_.size() * 21);
    char* out = bytes_.data();
    std::size_t vertex = 0, face = 0, at = 0;
    for (const UnitEnd& unit : unit_ends_) {
      for (; vertex < unit.vertices; ++vertex) {
        *out++ = 'v';
        for (float c : vertices_[vertex]) {
          *out++ = ' ';
          out = std::to_chars(out, out + 16, c).ptr;
        }
        *out++ = '\n';
      }
      for (; face < unit.faces; ++face) {
        *out++ = 'f';
        for (std::uint8_t c = 0; c < sizes_[face]; ++c) {
          *out++ = ' ';
          out = std::to_chars(out, out + 20, indices_[at++] + index_offset_ + 1).ptr;
        }
        *out++ = '\n';
      }
    }
    bytes_.resize(static_cast<std::size_t>(out - bytes_.data()));
  }

  void write(MeshSink& part) override { file_->write(static_cast<ObjSink&>(part).bytes_); }

 private:
  AtomicFile* file_;
  int generation_;
  Weld weld_;
};

}  // namespace

std::unique_ptr<MeshSink> make_obj_sink(AtomicFile& file, int generation, Weld weld, const std::string& comment) {
  file.write("# " + comment + "\n");
  return std::make_unique<ObjSink>(&file, generation, weld);
}

}  // namespace anygeo
