// A rule file held in memory, and positions inside it.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "api/anygeo.hpp"

namespace anygeo {

// 1-based line and column, the way editors and compilers print them; byte is 0-based.
struct SourcePos {
  std::size_t byte = 0;
  std::size_t line = 0;
  std::size_t column = 0;
};

// A rule file is text that people write: anything larger is not one, and reading it whole (from
// /dev/zero, say) would only exhaust memory. Meshes have limits of their own (io/mesh_reader.hpp).
inline constexpr std::size_t kMaxSourceBytes = std::size_t(64) << 20;

class Source {
 public:
  // The text without a leading UTF-8 byte-order mark (Windows Notepad writes one): it is no
  // character of the file, and positions count from after it, as an editor shows them.
  Source(std::string name, std::string text);

  // Reads a whole file (read_rule_text); throws std::runtime_error with the OS's reason when it cannot.
  static Source read_file(const std::string& path) { return Source(path, read_rule_text(path)); }

  const std::string& name() const { return name_; }
  const std::string& text() const { return text_; }
  // The text of one 1-based line, without its line break.
  std::string_view line(std::size_t number) const;
  // A file that this one names (an import, a facade's mesh or panel file), relative to this file.
  std::string resolve(const std::string& path) const;

  // The import statement that brought this file in, if any: diagnostics print the chain.
  const Source* importer() const { return importer_; }
  SourcePos import_pos() const { return import_pos_; }
  void set_importer(const Source* importer, SourcePos pos) {
    importer_ = importer;
    import_pos_ = pos;
  }

 private:
  std::string name_;
  std::string text_;
  std::vector<std::size_t> line_starts_;
  const Source* importer_ = nullptr;
  SourcePos import_pos_;
};

}  // namespace anygeo
