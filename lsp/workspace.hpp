// What the server knows of the editor's files: the open documents (their unsaved text is what
// imports read), the workspace's folders, the settings, and each file's analysis, made once per
// state of the files.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "api/anygeo.hpp"
#include "lsp/text_document.hpp"

namespace anygeo::lsp {

// A workspace folder's rule files are read for references and renames across the files that
// import one; past this many the folder is no project but a disk, and only the open files count.
inline constexpr std::size_t kMaxWorkspaceFiles = 2000;

class Workspace {
 public:
  PositionEncoding encoding = PositionEncoding::utf16;
  // `anygeo.defines` of the settings: parameters set as `-D` sets them, where a file has them.
  std::map<std::string, float> defines;
  std::vector<std::string> folders;

  void open(const std::string& uri, std::string text, long version);
  void change(const std::string& uri, const Json& changes, long version);
  void close(const std::string& uri);
  // Files changed on the disk (didSave, didChangeWatchedFiles): every analysis is made again.
  void files_changed();

  const TextDocument* document(const std::string& uri) const;
  std::vector<std::string> open_uris() const;
  // An open document's analysis, of its text as it is now and of its imports as they are now.
  const Analysis& analysis(const std::string& uri);
  // Names of the document's last analysis that had any: a file being typed (a syntax error stops
  // the checks) still offers the names it had a keystroke ago.
  const std::vector<SymbolRecord>& recent_symbols(const std::string& uri);
  // The analysis of any rule file by path (open or on the disk), for the files that import another.
  const Analysis& analysis_of_path(const std::string& path);
  // The open files and those of the workspace's folders.
  std::vector<std::string> rule_files();

  // The URI the editor names a file by where it is open, else the file's own.
  std::string uri_of(const std::string& path) const;
  // A file's text: the editor's buffer where it is open, else the disk's (empty where unreadable).
  const std::string& text_of(const std::string& path);
  const LineIndex& lines_of(const std::string& path);

 private:
  struct Document {
    Document(std::string text, long version) : text(std::move(text), version) {}
    TextDocument text;
    std::optional<Analysis> analysis;
    std::uint64_t analysed_in = 0;
    std::vector<SymbolRecord> recent_symbols;
  };
  struct DiskFile {
    std::string text;                  // empty where it cannot be read
    std::optional<std::string> error;  // why not, as read_rule_text says
    std::unique_ptr<LineIndex> lines;
    std::optional<Analysis> analysis;
  };

  Analysis analyze_file(const std::string& path, const std::string& text);
  Document* open_document(const std::string& path);
  DiskFile& disk_file(const std::string& path);

  std::map<std::string, std::unique_ptr<Document>> documents_;  // by URI
  std::map<std::string, DiskFile> disk_;                        // by normal path, this state's
  std::uint64_t state_ = 1;                                     // one more on every change of a file: the analyses' age
};

}  // namespace anygeo::lsp
