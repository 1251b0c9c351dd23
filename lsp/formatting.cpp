// Formatting: the file in the one layout (anygeo::format_rule_text, anygeo-fmt's), as one edit.
#include "lsp/features.hpp"
#include "lsp/symbol_lookup.hpp"

namespace anygeo::lsp {

Json formatting(Workspace& workspace, const Json& params) {
  const Cursor cursor = cursor_of(workspace, params);
  const std::string& text = cursor.document->text();
  const Formatting formatted = format_rule_text(cursor.path, text);
  if (!formatted.text)
    throw RequestError(kRequestFailed, "the file is laid out once it parses: " +
                                           (formatted.diagnostics.empty() ? std::string("it does not")
                                                                          : formatted.diagnostics.front().message));
  if (*formatted.text == text) return Json::array();
  const auto [line, column] = cursor.document->index().line_column(text.size());
  const Json whole = {{"start", {{"line", 0}, {"character", 0}}},
                      {"end", cursor.document->index().position(line, column, workspace.encoding)}};
  return Json::array({{{"range", whole}, {"newText", *formatted.text}}});
}

}  // namespace anygeo::lsp
