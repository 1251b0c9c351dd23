#include "compiler/formatter.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <optional>

namespace anygeo {
namespace {

using Kind = LayoutToken::Kind;

bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool digit(char c) { return c >= '0' && c <= '9'; }

// The words that are the language's own where they stand (grammar/rules.hpp, grammar/file.hpp):
// a `(` after one of them is no call, a `-` after one is a sign.
bool keyword(std::string_view w) {
  static constexpr std::array<std::string_view, 21> words = {"param", "import", "from", "start",    "rule",   "default",
                                                             "when",  "and",    "or",   "not",      "let",    "node",
                                                             "aux",   "face",   "for",  "material", "expect", "tiles",
                                                             "in",    "keep",   "drop"};
  return std::find(words.begin(), words.end(), w) != words.end();
}

bool top_keyword(std::string_view w) {
  return w == "param" || w == "import" || w == "start" || w == "rule" || w == "default" || w == "expect";
}

bool is(const LayoutToken& t, std::string_view text) { return t.kind != Kind::string && t.text == text; }
bool operator_token(const LayoutToken& t) {
  return t.kind == Kind::punct && (t.text == "+" || t.text == "-" || t.text == "*" || t.text == "/");
}

// A token after which a `-` is a binary minus: the end of a value.
bool ends_value(const LayoutToken& t) {
  if (t.kind == Kind::number || t.kind == Kind::string) return true;
  if (t.kind == Kind::word) return !keyword(t.text);
  return t.text == ")" || t.text == "]" || t.text == "...";
}

struct Line {
  std::vector<std::string> code;  // the tokens, each with the space before it, as written out
  std::string comment;            // at the end of the line, or the whole line where there is no code
  int indent = 0;
  bool blank_before = false;
  bool opens_block = false, closes_block = false;
};

// Where each `{` closes: the index of its `}` (or the end where it never does).
std::vector<std::size_t> matching_braces(const std::vector<LayoutToken>& tokens) {
  std::vector<std::size_t> match(tokens.size(), tokens.size()), open;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    if (is(tokens[i], "{")) open.push_back(i);
    if (is(tokens[i], "}") && !open.empty()) {
      match[open.back()] = i;
      open.pop_back();
    }
  }
  return match;
}

class Layout {
 public:
  explicit Layout(const std::vector<LayoutToken>& tokens) : tokens_(tokens), match_(matching_braces(tokens)) {}

  std::string run() {
    for (std::size_t i = 0; i < tokens_.size(); ++i) token(i);
    flush();
    drop_blank_lines_at_block_edges();
    return render();
  }

 private:
  struct Block {
    std::string kind;  // "rule" (a rule's body, a loop's), "start", "expect", or "" (anything else)
    bool one_line;
  };

  void token(std::size_t i) {
    const LayoutToken& t = tokens_[i];
    const bool gap = last_line_ > 0 && t.line > last_line_ + 1;
    if (t.kind == Kind::comment) {
      if (!current_.code.empty() && t.line == last_line_) {
        current_.comment = t.text;
        flush();
      } else {
        flush();
        Line line;
        line.comment = t.text;
        line.indent = static_cast<int>(blocks_.size());
        line.blank_before = gap;
        lines_.push_back(std::move(line));
      }
      last_line_ = t.line;
      return;
    }
    const bool in_one_line_block = !blocks_.empty() && blocks_.back().one_line;
    const bool statement = !in_one_line_block && parens_ == 0 && brackets_ == 0 && starts_statement(i);
    const bool closes_multi_line = is(t, "}") && !blocks_.empty() && !blocks_.back().one_line;
    const bool new_source_line = !current_.code.empty() && t.line != last_line_;
    // A `{` on a line of its own joins its header's line.
    if (!current_.code.empty() && (break_next_ || statement || closes_multi_line || (new_source_line && !is(t, "{"))))
      flush();
    break_next_ = false;
    if (current_.code.empty()) {
      current_.blank_before = gap;
      current_.indent = static_cast<int>(blocks_.size()) - (closes_multi_line ? 1 : 0);
      if (!statement && !is(t, "}") && !(blocks_.empty() ? false : blocks_.back().kind == "expect")) ++current_.indent;
      if (statement && blocks_.empty()) item_ = t.text == "default" ? "rule" : t.text;
    }
    current_.code.push_back((current_.code.empty() || !space_before(i) ? "" : " ") + t.text);
    if (is(t, "(")) ++parens_;
    if (is(t, ")") && parens_ > 0) --parens_;
    if (is(t, "[")) ++brackets_;
    if (is(t, "]") && brackets_ > 0) --brackets_;
    if (is(t, "<") && i >= 2 && tokens_[i - 1].kind == Kind::word && is(tokens_[i - 2], "rule")) corners_ = true;
    if (is(t, ">")) corners_ = false;
    if (is(t, "{")) {
      const std::size_t close = match_[i];
      bool one_line = close < tokens_.size() && tokens_[close].line == t.line;
      for (std::size_t k = i + 1; one_line && k < close; ++k) one_line = tokens_[k].kind != Kind::comment;
      blocks_.push_back({blocks_.empty() ? item_ : std::string("rule"), one_line});
      if (!one_line) {
        current_.opens_block = true;
        break_next_ = true;
      }
    }
    if (is(t, "}") && !blocks_.empty()) {
      if (closes_multi_line) {
        current_.closes_block = true;
        break_next_ = true;
      }
      blocks_.pop_back();
    }
    last_line_ = t.line;
  }

  // Whether token i begins a statement of the block it is in (or a top-level item).
  bool starts_statement(std::size_t i) const {
    const LayoutToken& t = tokens_[i];
    if (t.kind != Kind::word) return blocks_.empty() ? false : blocks_.back().kind == "expect" && t.line != last_line_;
    if (blocks_.empty())
      return top_keyword(t.text) &&
             !(t.text == "rule" && i > 0 && (is(tokens_[i - 1], "default") || is(tokens_[i - 1], "expect")));
    const std::string& kind = blocks_.back().kind;
    if (kind == "start") return t.text == "face";
    if (kind == "expect") return t.line != last_line_;
    if (kind != "rule") return false;
    if (t.text == "let" || t.text == "node" || t.text == "aux" || t.text == "face") return true;
    return t.text == "for" && i + 2 < tokens_.size() && tokens_[i + 1].kind == Kind::word && is(tokens_[i + 2], "{");
  }

  bool space_before(std::size_t i) const {
    const LayoutToken &p = tokens_[i - 1], &t = tokens_[i];
    if (is(p, "(") || is(p, "[") || is(t, ")") || is(t, "]") || is(t, ",") || is(t, "...")) return false;
    if (is(t, ".") || is(p, ".")) return false;
    if (is(t, "(")) return !(p.kind == Kind::word && !keyword(p.text));
    if (is(t, "[")) return p.kind != Kind::word;
    if (corners_ && (is(p, "<") || is(t, ">"))) return false;
    if (is(p, "-") && (i < 2 || !ends_value(tokens_[i - 2]))) return false;  // a sign
    if (brackets_ > 0 && (operator_token(t) || operator_token(p))) return false;
    // `12-gons`, a unit of an expectation.
    if (!blocks_.empty() && blocks_.back().kind == "expect" && (is(t, "-") || is(p, "-"))) return false;
    return true;
  }

  void flush() {
    if (!current_.code.empty() || !current_.comment.empty()) lines_.push_back(std::move(current_));
    current_ = Line{};
  }

  void drop_blank_lines_at_block_edges() {
    for (std::size_t k = 0; k < lines_.size(); ++k)
      if (lines_[k].blank_before && (k == 0 || lines_[k - 1].opens_block || lines_[k].closes_block))
        lines_[k].blank_before = false;
  }

  static std::string code_of(const Line& line) {
    std::string out(2 * static_cast<std::size_t>(std::max(line.indent, 0)), ' ');
    for (const std::string& c : line.code) out += c;
    return out;
  }

  std::string render() const {
    std::string out;
    for (std::size_t k = 0; k < lines_.size();) {
      // A run of code lines, unbroken by a blank line or a comment's own line: its comments align.
      std::size_t end = k + 1;
      if (!lines_[k].code.empty())
        while (end < lines_.size() && !lines_[end].code.empty() && !lines_[end].blank_before) ++end;
      std::size_t column = 0;
      for (std::size_t j = k; j < end; ++j)
        if (!lines_[j].code.empty() && !lines_[j].comment.empty())
          column = std::max(column, code_of(lines_[j]).size() + 2);
      for (std::size_t j = k; j < end; ++j) {
        const Line& line = lines_[j];
        if (line.blank_before) out += '\n';
        std::string text = code_of(line);
        if (!line.comment.empty()) {
          if (!line.code.empty()) text.resize(column, ' ');
          text += line.comment;
        }
        out += text + '\n';
      }
      k = end;
    }
    return out;
  }

  const std::vector<LayoutToken>& tokens_;
  const std::vector<std::size_t> match_;
  std::vector<Line> lines_;
  Line current_;
  std::vector<Block> blocks_;
  std::string item_;  // the top-level item being laid out: its keyword, `default` as `rule`
  int parens_ = 0, brackets_ = 0;
  bool corners_ = false;  // between a rule's `<` and `>`
  bool break_next_ = false;
  std::size_t last_line_ = 0;
};

}  // namespace

std::vector<LayoutToken> layout_tokens(std::string_view text) {
  std::vector<LayoutToken> out;
  std::size_t line = 1;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    const std::size_t start = i;
    if (c == '\n') {
      ++line;
      ++i;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r') {
      ++i;
      continue;
    }
    Kind kind = Kind::punct;
    if (c == '#' || (c == '/' && i + 1 < text.size() && text[i + 1] == '/')) {
      kind = Kind::comment;
      i = std::min(text.find('\n', i), text.size());
      while (i > start && (text[i - 1] == ' ' || text[i - 1] == '\t' || text[i - 1] == '\r')) --i;
      out.push_back({kind, std::string(text.substr(start, i - start)), line});
      i = std::min(text.find('\n', i), text.size());
      continue;
    }
    if (c == '"') {
      kind = Kind::string;
      i = std::min(text.find_first_of("\"\n", i + 1), text.size());
      if (i < text.size() && text[i] == '"') ++i;
    } else if (digit(c) || (c == '.' && i + 1 < text.size() && digit(text[i + 1]))) {
      kind = Kind::number;
      while (i < text.size() && digit(text[i])) ++i;
      if (i + 1 < text.size() && text[i] == '.' && text[i + 1] != '.') ++i;
      while (i < text.size() && digit(text[i])) ++i;
      if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
        std::size_t e = i + 1;
        if (e < text.size() && (text[e] == '+' || text[e] == '-')) ++e;
        if (e < text.size() && digit(text[e])) {
          i = e;
          while (i < text.size() && digit(text[i])) ++i;
        }
      }
      if (i < text.size() && (text[i] == 'f' || text[i] == 'F')) ++i;
    } else if (word_char(c)) {
      kind = Kind::word;
      while (i < text.size() && word_char(text[i])) ++i;
    } else {
      static constexpr std::array<std::string_view, 7> pairs = {"...", "..", "->", "==", "!=", "<=", ">="};
      std::size_t length = 1;
      for (std::string_view p : pairs)
        if (text.substr(i, p.size()) == p) {
          length = p.size();
          break;
        }
      // A byte of a UTF-8 character (in a file that parses, only in comments and strings) whole.
      while (length == 1 && i + length < text.size() && (static_cast<unsigned char>(text[i + length]) & 0xC0) == 0x80)
        ++length;
      i += length;
    }
    out.push_back({kind, std::string(text.substr(start, i - start)), line});
  }
  return out;
}

std::string layout(std::string_view text) { return Layout(layout_tokens(text)).run(); }

}  // namespace anygeo
