#include "lsp/text_document.hpp"

#include <algorithm>
#include <filesystem>

namespace anygeo::lsp {
namespace {

// The bytes of the UTF-8 sequence a lead byte starts (1 for a stray continuation byte, which
// an editor would show as one replacement character).
std::size_t sequence_length(unsigned char lead) {
  if (lead >= 0xF0) return 4;
  if (lead >= 0xE0) return 3;
  if (lead >= 0xC0) return 2;
  return 1;
}

}  // namespace

LineIndex::LineIndex(const std::string& text) : text_(&text), starts_{0} {
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') starts_.push_back(i + 1);
}

std::size_t LineIndex::line_end(std::size_t line0) const {
  std::size_t end = line0 + 1 < starts_.size() ? starts_[line0 + 1] - 1 : text_->size();
  if (end > starts_[line0] && (*text_)[end - 1] == '\r') --end;
  return end;
}

std::size_t LineIndex::offset(std::size_t line, std::size_t column) const {
  const std::size_t line0 = std::min(line == 0 ? 0 : line - 1, starts_.size() - 1);
  return std::min(starts_[line0] + (column == 0 ? 0 : column - 1), line_end(line0));
}

Json LineIndex::position(std::size_t line, std::size_t column, PositionEncoding encoding) const {
  const std::size_t line0 = std::min(line == 0 ? 0 : line - 1, starts_.size() - 1);
  const std::size_t start = starts_[line0];
  const std::size_t byte = offset(line, column);
  if (encoding == PositionEncoding::utf8) return {{"line", line0}, {"character", byte - start}};
  std::size_t units = 0;
  for (std::size_t i = start; i < byte;) {
    const std::size_t n = sequence_length(static_cast<unsigned char>((*text_)[i]));
    units += n == 4 ? 2 : 1;
    i += n;
  }
  return {{"line", line0}, {"character", units}};
}

Json LineIndex::range(std::size_t line, std::size_t column, std::size_t end_column, PositionEncoding encoding) const {
  return {{"start", position(line, column, encoding)}, {"end", position(line, end_column, encoding)}};
}

std::size_t LineIndex::offset(const Json& position, PositionEncoding encoding) const {
  const std::size_t line0 = position.value("line", std::size_t(0));
  if (line0 >= starts_.size()) return text_->size();
  const std::size_t start = starts_[line0], end = line_end(line0);
  const std::size_t character = position.value("character", std::size_t(0));
  if (encoding == PositionEncoding::utf8) return std::min(start + character, end);
  std::size_t i = start;
  for (std::size_t units = 0; i < end && units < character;) {
    const std::size_t n = sequence_length(static_cast<unsigned char>((*text_)[i]));
    units += n == 4 ? 2 : 1;
    i = std::min(i + n, end);
  }
  return i;
}

std::pair<std::size_t, std::size_t> LineIndex::line_column(std::size_t offset) const {
  const auto after = std::upper_bound(starts_.begin(), starts_.end(), offset);
  const std::size_t line0 = static_cast<std::size_t>(after - starts_.begin()) - 1;
  return {line0 + 1, offset - starts_[line0] + 1};
}

void TextDocument::apply(const Json& changes, long version, PositionEncoding encoding) {
  for (const Json& change : changes) {
    const std::string replacement = change.value("text", std::string());
    if (!change.contains("range")) {
      text_ = replacement;
    } else {
      const std::size_t from = index_.offset(change["range"]["start"], encoding);
      const std::size_t to = std::max(from, index_.offset(change["range"]["end"], encoding));
      text_.replace(from, to - from, replacement);
    }
    index_ = LineIndex(text_);
  }
  version_ = version;
}

std::string path_of_uri(const std::string& uri) {
  constexpr std::string_view scheme = "file://";
  if (uri.rfind(scheme, 0) != 0) return "";
  std::string path;
  for (std::size_t i = scheme.size(); i < uri.size(); ++i) {
    const auto hex = [](char c) -> int {
      if (c >= '0' && c <= '9') return c - '0';
      if (c >= 'a' && c <= 'f') return c - 'a' + 10;
      if (c >= 'A' && c <= 'F') return c - 'A' + 10;
      return -1;
    };
    if (uri[i] == '%' && i + 2 < uri.size() && hex(uri[i + 1]) >= 0 && hex(uri[i + 2]) >= 0) {
      path += static_cast<char>(hex(uri[i + 1]) * 16 + hex(uri[i + 2]));
      i += 2;
    } else {
      path += uri[i];
    }
  }
  // file:///C:/x on Windows: the drive, not a folder called "/C:".
  if (path.size() > 2 && path[0] == '/' && path[2] == ':') path.erase(0, 1);
  return path;
}

std::string uri_of_path(const std::string& path) {
  std::string uri = "file://";
  if (!path.empty() && path[0] != '/') uri += '/';
  constexpr char digits[] = "0123456789ABCDEF";
  for (const char c : path) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || std::string_view("/-._~:").find(c) != std::string_view::npos) {
      uri += c;
    } else {
      uri += '%';
      uri += digits[u >> 4];
      uri += digits[u & 15];
    }
  }
  return uri;
}

std::string normal_path(const std::string& path) {
  return std::filesystem::path(path).lexically_normal().generic_string();
}

}  // namespace anygeo::lsp
