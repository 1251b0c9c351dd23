// An open file's text as the editor has it, and the translation between the library's positions
// (1-based lines, 1-based byte columns) and the protocol's (0-based lines, characters counted in
// UTF-16 code units unless the client agreed to UTF-8).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace anygeo::lsp {

using Json = nlohmann::json;

enum class PositionEncoding { utf8, utf16 };

class LineIndex {
 public:
  explicit LineIndex(const std::string& text);
  // {"line", "character"} of a 1-based line and byte column (clamped to the text).
  Json position(std::size_t line, std::size_t column, PositionEncoding encoding) const;
  // {"start", "end"} of columns [column, end_column) on one line.
  Json range(std::size_t line, std::size_t column, std::size_t end_column, PositionEncoding encoding) const;
  // The byte offset of a protocol position (clamped to its line and to the text).
  std::size_t offset(const Json& position, PositionEncoding encoding) const;
  // The byte offset of a 1-based line and byte column (clamped to the line and to the text).
  std::size_t offset(std::size_t line, std::size_t column) const;
  // The 1-based line and byte column of a byte offset.
  std::pair<std::size_t, std::size_t> line_column(std::size_t offset) const;

 private:
  const std::string* text_;
  std::vector<std::size_t> starts_;
  std::size_t line_end(std::size_t line0) const;
};

class TextDocument {
 public:
  TextDocument(std::string text, long version) : text_(std::move(text)), index_(text_), version_(version) {}
  TextDocument(const TextDocument&) = delete;
  TextDocument& operator=(const TextDocument&) = delete;

  const std::string& text() const { return text_; }
  const LineIndex& index() const { return index_; }
  long version() const { return version_; }
  // didChange's contentChanges, in order: each the whole text, or a range and its new text.
  void apply(const Json& changes, long version, PositionEncoding encoding);

 private:
  std::string text_;
  LineIndex index_;
  long version_;
};

// file:///home/a%20b/x.rules <-> /home/a b/x.rules; a URI of another scheme has no path ("").
std::string path_of_uri(const std::string& uri);
std::string uri_of_path(const std::string& path);
// A path as one spelling, so that "lib/../q.rules" and "q.rules" are one file.
std::string normal_path(const std::string& path);

}  // namespace anygeo::lsp
