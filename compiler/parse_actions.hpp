// What the two parsers (compiler/parser.cpp for rule files, compiler/facade_parser.cpp for facades)
// share: the state that expressions are built in, the control class that reports syntax errors,
// and the actions for the rules of grammar/expressions.hpp and grammar/file.hpp.
#pragma once

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "compiler/ast.hpp"
#include "compiler/diagnostics.hpp"
#include "compiler/parser.hpp"
#include "grammar/errors.hpp"

namespace anygeo::parsing {

namespace pegtl = tao::pegtl;
namespace g = grammar;

template <typename Input>
SourcePos position_of(const Input& in) {
  const auto p = in.position();
  return SourcePos{p.byte, p.line, p.column};
}

// A statement's text on one line, each run of spaces, tabs and line breaks one space.
template <typename Input>
std::string as_written(const Input& in) {
  std::string out;
  for (const char c : in.string_view()) {
    const bool space = c == ' ' || c == '\t' || c == '\n' || c == '\r';
    if (!space)
      out += c;
    else if (!out.empty() && out.back() != ' ')
      out += ' ';
  }
  return out;
}

template <typename Input>
ast::Name name_of(const Input& in) {
  return ast::Name{in.string(), position_of(in)};
}

// Operand stacks for the expression under construction, and the pieces of the item being parsed;
// the keyword that begins a statement clears them, so a statement abandoned by error recovery
// leaves nothing behind. Each parser adds the pieces of its own items.
struct ParseState {
  ParseState(Diagnostics& d, std::vector<ast::Param>& p) : diagnostics(d), params(p) {}
  Diagnostics& diagnostics;
  std::vector<ast::Param>& params;
  int depth = 0;

  std::vector<ast::ExprPtr> exprs;
  std::vector<std::pair<char, SourcePos>> operators;
  struct PendingCall {
    std::size_t first_argument;
    std::string function;
    SourcePos pos;
  };
  std::vector<PendingCall> calls;

  // Where a try that may fail after building expressions began (a parenthesis that might open a
  // condition): the stack's size to go back to.
  std::vector<std::size_t> marks;

  SourcePos statement_pos;
  ast::Name declared;
  ast::Import import;  // the file named last (imported, a mesh, a panel's), with its arguments
  ast::Name argument;
  ast::ExprPtr range_min, range_max;       // a parameter's `in MIN .. MAX`, until its declaration ends
  std::shared_ptr<const ast::Expr> index;  // the last `[...]` read, until its element takes it

  void begin_statement(SourcePos pos) {
    exprs.clear();
    range_min.reset();
    range_max.reset();
    operators.clear();
    calls.clear();
    marks.clear();
    statement_pos = pos;
  }
  ast::ExprPtr pop_expr() {
    ast::ExprPtr e = std::move(exprs.back());
    exprs.pop_back();
    return e;
  }
  std::vector<ast::ExprPtr> pop_exprs(std::size_t count) {
    std::vector<ast::ExprPtr> out;
    for (std::size_t i = exprs.size() - count; i < exprs.size(); ++i) out.push_back(std::move(exprs[i]));
    exprs.resize(exprs.size() - count);
    return out;
  }
};

template <typename Rule>
inline constexpr bool is_unary = false;
template <typename Name>
inline constexpr bool is_unary<g::unary<Name>> = true;
template <>
inline constexpr bool is_unary<g::rules::condition_atom> = true;
template <typename Rule>
inline constexpr bool backtracks = false;
template <>
inline constexpr bool backtracks<g::rules::condition_paren> = true;

template <typename Rule>
struct control : pegtl::normal<Rule> {
  template <typename Input>
  static void start(const Input& in, ParseState& st) {
    if constexpr (is_unary<Rule>) {
      if (++st.depth > kMaxExpressionDepth) {
        --st.depth;
        raise_message(in, st,
                      fmt::format("expression nested too deeply (the limit is {} levels)", kMaxExpressionDepth));
      }
    }
    if constexpr (backtracks<Rule>) st.marks.push_back(st.exprs.size());
  }
  template <typename Input>
  static void success(const Input&, ParseState& st) {
    if constexpr (is_unary<Rule>) --st.depth;
    if constexpr (backtracks<Rule>) st.marks.pop_back();
  }
  template <typename Input>
  static void failure(const Input&, ParseState& st) {
    if constexpr (is_unary<Rule>) --st.depth;
    if constexpr (backtracks<Rule>) {
      st.exprs.resize(st.marks.back());
      st.marks.pop_back();
    }
  }
  template <typename Input>
  [[noreturn]] static void raise(const Input& in, ParseState& st) {
    raise_message(in, st, g::error_message<Rule>);
  }
  template <typename Input>
  [[noreturn]] static void raise_message(const Input& in, ParseState& st, const std::string& message) {
    st.diagnostics.error(position_of(in), message);
    throw pegtl::parse_error(message, in);
  }
};

inline ast::ExprPtr make_expr(ast::Expr::Kind kind, SourcePos pos) {
  auto e = std::make_unique<ast::Expr>();
  e->kind = kind;
  e->pos = pos;
  return e;
}

// The base of each parser's actions: a parser's action for a rule of its own derives from
// pegtl::nothing, one for a shared rule from the specialisation here.
template <typename Rule>
struct action : pegtl::nothing<Rule> {};

struct begins_statement {
  template <typename Input, typename State>
  static void apply(const Input& in, State& st) {
    st.begin_statement(position_of(in));
  }
};
template <>
struct action<g::kw_param> : begins_statement {};

// The keyword of a statement that names a file (an import, a facade's mesh).
struct begins_naming_a_file {
  template <typename Input, typename State>
  static void apply(const Input& in, State& st) {
    st.begin_statement(position_of(in));
    st.import = ast::Import{};
    st.import.pos = position_of(in);
  }
};

template <>
struct action<g::number_literal> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    auto e = make_expr(ast::Expr::Kind::number, position_of(in));
    e->text = in.string();
    errno = 0;
    e->number = std::strtof(e->text.c_str(), nullptr);
    if (errno == ERANGE && std::isinf(e->number))
      st.diagnostics.error(e->pos, fmt::format("number '{}' is too large for float32 (at most about 3.4e38)", e->text));
    st.exprs.push_back(std::move(e));
  }
};

template <typename Name>
struct action<g::name_reference<Name>> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    auto e = make_expr(ast::Expr::Kind::name, position_of(in));
    e->text = in.string();
    st.exprs.push_back(std::move(e));
  }
};

template <typename Name>
struct action<g::component<Name>> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    auto e = make_expr(ast::Expr::Kind::component, position_of(in));
    const std::string text = in.string();
    e->text = text.substr(0, text.size() - 2);
    e->op = text.back();
    st.exprs.push_back(std::move(e));
  }
};

template <typename Name>
struct action<g::element_index<Name>> {
  template <typename Input>
  static void apply(const Input&, ParseState& st) {
    st.index = st.pop_expr();
  }
};

// `P[i]` or `P[i].x`: the name is what precedes the '[', the letter what follows the last '.'.
template <typename Name>
struct action<g::element_reference<Name>> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    const std::string text = in.string();
    const bool component = text.back() != ']';
    auto e = make_expr(component ? ast::Expr::Kind::component : ast::Expr::Kind::name, position_of(in));
    e->text = text.substr(0, text.find('['));
    if (component) e->op = text.back();
    e->index = std::move(st.index);
    st.exprs.push_back(std::move(e));
  }
};

template <typename Name>
struct action<g::call_open<Name>> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    std::string text = in.string();
    std::size_t end = 0;
    while (end < text.size() && (std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '_')) ++end;
    st.calls.push_back({st.exprs.size(), text.substr(0, end), position_of(in)});
  }
};

template <typename Name>
struct action<g::function_call<Name>> {
  template <typename Input>
  static void apply(const Input&, ParseState& st) {
    ParseState::PendingCall call = std::move(st.calls.back());
    st.calls.pop_back();
    auto e = make_expr(ast::Expr::Kind::call, call.pos);
    e->text = std::move(call.function);
    e->operands = st.pop_exprs(st.exprs.size() - call.first_argument);
    st.exprs.push_back(std::move(e));
  }
};

template <typename Name>
struct action<g::negation<Name>> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    auto e = make_expr(ast::Expr::Kind::negate, position_of(in));
    e->operands.push_back(st.pop_expr());
    st.exprs.push_back(std::move(e));
  }
};

struct pushes_operator {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.operators.emplace_back(in.peek_char(), position_of(in));
  }
};
template <>
struct action<g::mul_op> : pushes_operator {};
template <>
struct action<g::add_op> : pushes_operator {};

struct folds_binary {
  template <typename Input>
  static void apply(const Input&, ParseState& st) {
    auto [op, pos] = st.operators.back();
    st.operators.pop_back();
    auto e = make_expr(ast::Expr::Kind::binary, pos);
    e->op = op;
    e->operands = st.pop_exprs(2);
    st.exprs.push_back(std::move(e));
  }
};
template <typename Name>
struct action<g::product_tail<Name>> : folds_binary {};
template <typename Name>
struct action<g::sum_tail<Name>> : folds_binary {};

template <ast::Name ParseState::*Field>
struct keeps_name {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    st.*Field = name_of(in);
  }
};
template <typename Name>
struct action<g::declared_name<Name>> : keeps_name<&ParseState::declared> {};
template <typename Name>
struct action<g::argument_name<Name>> : keeps_name<&ParseState::argument> {};

template <typename Name>
struct action<g::param_decl<Name>> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    ast::ExprPtr max = std::move(st.range_max), min = std::move(st.range_min);
    st.params.push_back(ast::Param{st.declared, st.pop_expr(), std::move(min), std::move(max), as_written(in)});
  }
};

// The range's bounds are the last two expressions; the value, under them, is the declaration's.
template <typename Name>
struct action<g::param_range<Name>> {
  template <typename Input>
  static void apply(const Input&, ParseState& st) {
    st.range_max = st.pop_expr();
    st.range_min = st.pop_expr();
  }
};

template <>
struct action<g::import_path> {
  template <typename Input>
  static void apply(const Input& in, ParseState& st) {
    const std::string quoted = in.string();
    st.import.path = quoted.substr(1, quoted.size() - 2);
    st.import.path_pos = position_of(in);
  }
};

template <typename Name>
struct action<g::import_argument<Name>> {
  template <typename Input>
  static void apply(const Input&, ParseState& st) {
    st.import.arguments.push_back(ast::ImportArgument{st.argument, st.pop_expr()});
  }
};

// Reports every syntax error it can find; what the actions built is complete only without one.
template <typename File, template <typename> class Action, typename State>
void parse_file(const Source& source, State& state) {
  pegtl::memory_input<> in(source.text(), source.name());
  try {
    pegtl::parse<File, Action, control>(in, state);
  } catch (const pegtl::parse_error&) {
    // Already reported by control::raise; nothing more can be read past it.
  }
}

}  // namespace anygeo::parsing
