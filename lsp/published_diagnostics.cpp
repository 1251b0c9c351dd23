// The library's diagnostics as the editor shows them: the CLI's message, from column to end
// column, notes as related information; one in an imported file on the import that brought it in.
#include <filesystem>

#include <fmt/format.h>

#include "lsp/features.hpp"
#include "lsp/symbol_lookup.hpp"

namespace anygeo::lsp {
namespace {

int severity_number(Severity s) {
  switch (s) {
    case Severity::error: return 1;
    case Severity::warning: return 2;
    case Severity::note: return 3;
  }
  return 1;
}

// From the column to the end of the word there (one character where there is none).
SymbolPlace word_place(Workspace& workspace, const SourceLocation& at, std::optional<std::size_t> end_column) {
  SymbolPlace place{at.file, at.line, at.column, at.column};
  if (end_column && *end_column > at.column) {
    place.end_column = *end_column;
    return place;
  }
  const std::size_t offset = workspace.lines_of(at.file).offset(at.line, at.column);
  const auto [start, end] = word_around(workspace.text_of(at.file), offset);
  place.end_column = at.column + (end > offset && start <= offset ? end - offset : 1);
  return place;
}

Json related(Workspace& workspace, const DiagnosticRecord& record) {
  return {{"location", location_json(workspace, word_place(workspace, record.at, record.end_column))},
          {"message", record.message}};
}

}  // namespace

Json diagnostic_json(Workspace& workspace, const std::string& path, const DiagnosticRecord& record) {
  Json out = {{"severity", severity_number(record.severity)}, {"source", "anygeo"}, {"message", record.message}};
  Json information = Json::array();
  if (record.at.line == 0) {
    out["range"] = {{"start", {{"line", 0}, {"character", 0}}}, {"end", {{"line", 0}, {"character", 0}}}};
  } else if (same_file(record.at.file, path) || record.imported_from.empty()) {
    out["range"] = range_json(workspace, word_place(workspace, record.at, record.end_column));
  } else {
    // The outermost import is this file's own line.
    const SourceLocation& import = record.imported_from.back();
    out["range"] = range_json(workspace, word_place(workspace, import, std::nullopt));
    const std::string file = std::filesystem::path(normal_path(record.at.file))
                                 .lexically_relative(std::filesystem::path(path).parent_path())
                                 .generic_string();
    out["message"] = fmt::format("{}:{}:{}: {}", file, record.at.line, record.at.column, record.message);
    information.push_back(related(workspace, record));
  }
  for (const DiagnosticRecord& note : record.notes)
    if (note.at.line > 0) information.push_back(related(workspace, note));
  if (!information.empty()) out["relatedInformation"] = std::move(information);
  return out;
}

Json published_diagnostics(Workspace& workspace, const std::string& uri) {
  const Analysis& analysis = workspace.analysis(uri);
  const std::string path = normal_path(path_of_uri(uri));
  Json list = Json::array();
  for (const DiagnosticRecord& record : analysis.compiled.diagnostics)
    list.push_back(diagnostic_json(workspace, path, record));
  return {{"uri", uri}, {"version", workspace.document(uri)->version()}, {"diagnostics", std::move(list)}};
}

}  // namespace anygeo::lsp
