// Quick fixes: the library's own (FixRecord), "did you mean ..." for an unknown name, function
// or rule and the declaration of a missing parameter, offered on the lines of their diagnostics.
#include "lsp/features.hpp"
#include "lsp/symbol_lookup.hpp"

namespace anygeo::lsp {

Json code_actions(Workspace& workspace, const Json& params) {
  const Cursor cursor = cursor_of(workspace, params);
  const std::size_t first = params.at("range").at("start").at("line").get<std::size_t>() + 1;
  const std::size_t last = params.at("range").at("end").at("line").get<std::size_t>() + 1;
  Json out = Json::array();
  for (const DiagnosticRecord& d : workspace.analysis(cursor.uri).compiled.diagnostics) {
    if (d.fixes.empty() || !same_file(d.at.file, cursor.path) || d.at.line < first || d.at.line > last) continue;
    const Json diagnostic = diagnostic_json(workspace, cursor.path, d);
    for (const FixRecord& fix : d.fixes) {
      const Json edit = {{"range", workspace.lines_of(cursor.path)
                                       .range(fix.at.line, fix.at.column, fix.end_column, workspace.encoding)},
                         {"newText", fix.replacement}};
      out.push_back({{"title", fix.title},
                     {"kind", "quickfix"},
                     {"diagnostics", Json::array({diagnostic})},
                     {"isPreferred", &fix == &d.fixes.front()},
                     {"edit", {{"changes", {{cursor.uri, Json::array({edit})}}}}}});
    }
  }
  return out;
}

}  // namespace anygeo::lsp
