// Formatting a rule file: the layout (compiler/formatter.hpp) between two checks, that the file
// parses and that its tokens, comments aside, come out as they went in.
#include <fmt/format.h>

#include "compiler/diagnostics.hpp"
#include "compiler/formatter.hpp"
#include "compiler/parser.hpp"

namespace anygeo {
namespace {

std::vector<LayoutToken> code_tokens(std::string_view text) {
  std::vector<LayoutToken> out = layout_tokens(text);
  std::erase_if(out, [](const LayoutToken& t) { return t.kind == LayoutToken::Kind::comment; });
  return out;
}

bool same_code(std::string_view a, std::string_view b) {
  const std::vector<LayoutToken> x = code_tokens(a), y = code_tokens(b);
  return std::equal(x.begin(), x.end(), y.begin(), y.end(),
                    [](const LayoutToken& s, const LayoutToken& t) { return s.kind == t.kind && s.text == t.text; });
}

}  // namespace

Formatting format_rule_text(const std::string& name, const std::string& text) {
  const Source source(name, text);
  Diagnostics diagnostics(&source);
  parse(source, diagnostics);
  Formatting out;
  if (!diagnostics.has_errors()) {
    std::string laid_out = layout(source.text());
    if (same_code(source.text(), laid_out))
      out.text = std::move(laid_out);
    else
      diagnostics.error_without_position(
          fmt::format("{}: the layout would change the file's tokens, so it is left as it is (a defect of anygeo-fmt)",
                      name));
  }
  out.diagnostics = diagnostics.records();
  out.diagnostics_text = diagnostics.format();
  return out;
}

}  // namespace anygeo
