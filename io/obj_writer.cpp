#include <charconv>
#include <string>

#include "io/atomic_file.hpp"
#include "io/mesh_writers.hpp"

namespace anygeo {

namespace {
// Text is built in blocks of this size and written as each fills, bounding memory for any mesh.
constexpr std::size_t kBlockBytes = 1 << 20;

class TextBlock {
 public:
  explicit TextBlock(AtomicFile& file) : file_(file) { text_.reserve(kBlockBytes + 1024); }
  ~TextBlock() = default;
  void number(float v) {
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    text_.append(buf, r.ptr);
  }
  void number(std::uint32_t v) {
    char buf[16];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    text_.append(buf, r.ptr);
  }
  void text(std::string_view s) { text_ += s; }
  void end_line() {
    text_ += '\n';
    if (text_.size() >= kBlockBytes) flush();
  }
  void flush() {
    file_.write(text_);
    text_.clear();
  }

 private:
  AtomicFile& file_;
  std::string text_;
};
}  // namespace

void write_obj(const Mesh& mesh, AtomicFile& file, const std::string& comment) {
  TextBlock out(file);
  out.text("# ");
  out.text(comment);
  out.end_line();
  for (const auto& v : mesh.vertices) {
    out.text("v ");
    out.number(v[0]);
    out.text(" ");
    out.number(v[1]);
    out.text(" ");
    out.number(v[2]);
    out.end_line();
  }
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    out.text("f");
    for (std::uint32_t i = mesh.face_starts[f]; i < mesh.face_starts[f + 1]; ++i) {
      out.text(" ");
      out.number(mesh.indices[i] + 1);
    }
    out.end_line();
  }
  out.flush();
  file.commit();
}

}  // namespace anygeo
