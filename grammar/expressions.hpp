// What rule files and facades share: blanks and comments, keywords, numbers and scalar
// expressions. A name is any identifier but the keywords of its kind of file (so `columns` names a
// parameter in a rule file), and expressions are made of names: each rule that holds one takes
// its file's `Name` rule.
#pragma once

#include <tao/pegtl.hpp>

namespace anygeo::grammar {

using namespace tao::pegtl;

// Lexical: blanks and comments (# or //, to the end of the line).
struct line_comment : seq<sor<one<'#'>, two<'/'>>, until<eolf>> {};
struct blank : sor<space, line_comment> {};
struct _ : star<blank> {};

template <typename Word> struct key : seq<Word, not_at<identifier_other>> {};
template <typename Keyword> struct name_but : seq<not_at<Keyword>, identifier> {};

// Numbers: 0.66, .33, 10, 1e-3, and the seed's Java spelling .66f; in `0..1` the dots are a range's.
struct digits : plus<digit> {};
struct exponent : seq<one<'e', 'E'>, opt<one<'+', '-'>>, digits> {};
struct number : seq<sor<seq<digits, opt<one<'.'>, not_at<one<'.'>>, star<digit>>>, seq<one<'.'>, digits>>, opt<exponent>, opt<one<'f', 'F'>>, not_at<identifier_other>> {};

struct comma : one<','> {};
struct equals : one<'='> {};
struct open_paren : one<'('> {};
struct close_paren : one<')'> {};

// Scalar expressions, float32, evaluated left to right as written.
template <typename Name> struct expr;
template <typename Name> struct unary;
template <typename Name> struct paren : if_must<one<'('>, _, expr<Name>, _, close_paren> {};
struct component_letter : one<'x', 'y', 'z'> {};
template <typename Name> struct component : seq<Name, one<'.'>, must<component_letter>> {};
template <typename Name> struct call_open : seq<Name, _, one<'('>> {};
template <typename Name> struct call_args : opt<expr<Name>, star<_, one<','>, _, expr<Name>>> {};
template <typename Name> struct function_call : if_must<call_open<Name>, _, call_args<Name>, _, close_paren> {};
struct number_literal : number {};
template <typename Name> struct name_reference : Name {};
// `P[i + 1]`, `P[0].x`: an element of a `<P...>` rule's corners or of a node array (the compiler
// refuses them elsewhere); the index is an integer expression, folded when the rule is unrolled.
// One rule for both, so that the index's expression is built once.
struct close_bracket : one<']'> {};
template <typename Name> struct element_index : if_must<one<'['>, _, expr<Name>, _, close_bracket> {};
template <typename Name> struct element_reference : seq<Name, element_index<Name>, opt<one<'.'>, must<component_letter>>> {};
template <typename Name> struct primary : sor<number_literal, paren<Name>, function_call<Name>, component<Name>, element_reference<Name>, name_reference<Name>> {};
template <typename Name> struct negation : if_must<one<'-'>, _, unary<Name>> {};
template <typename Name> struct unary : sor<negation<Name>, primary<Name>> {};
struct mul_op : one<'*', '/'> {};
struct add_op : one<'+', '-'> {};
template <typename Name> struct product_tail : if_must<seq<_, mul_op>, _, unary<Name>> {};
template <typename Name> struct product : seq<unary<Name>, star<product_tail<Name>>> {};
template <typename Name> struct sum_tail : if_must<seq<_, add_op>, _, product<Name>> {};
template <typename Name> struct expr : seq<product<Name>, star<sum_tail<Name>>> {};

}  // namespace anygeo::grammar
