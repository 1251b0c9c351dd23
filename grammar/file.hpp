// What both kinds of file are made of besides expressions: parameters, files named in quotes with
// arguments for their parameters, and top-level items read one after another, a syntax error
// skipping to the next line that begins with one of the file's keywords, so that one run reports
// every error.
#pragma once

#include "grammar/expressions.hpp"

namespace anygeo::grammar {

template <typename Name> struct declared_name : Name {};
struct kw_param : key<TAO_PEGTL_STRING("param")> {};
// `param w1 = 0.66 in 0 .. 1`: the range bounds a front end's slider, not the value -D may give.
struct kw_in : key<TAO_PEGTL_STRING("in")> {};
struct range_dots : TAO_PEGTL_STRING("..") {};
template <typename Name> struct range_min : expr<Name> {};
template <typename Name> struct range_max : expr<Name> {};
template <typename Name> struct param_range : if_must<kw_in, _, range_min<Name>, _, range_dots, _, range_max<Name>> {};
template <typename Name> struct param_decl : if_must<kw_param, _, declared_name<Name>, _, equals, _, expr<Name>, opt<_, param_range<Name>>> {};

// A file named by another (an import, a facade's mesh or panel), relative to the file that names it.
struct path_text : star<not_one<'"', '\n', '\r'>> {};
struct close_quote : one<'"'> {};
struct import_path : if_must<one<'"'>, path_text, close_quote> {};
template <typename Name> struct argument_name : Name {};
template <typename Name> struct import_argument : if_must<argument_name<Name>, _, equals, _, expr<Name>> {};
template <typename Name> struct import_arguments : if_must<one<'('>, _, opt<import_argument<Name>, star<_, comma, _, import_argument<Name>>>, _, close_paren> {};

struct skip_line : sor<seq<plus<not_one<'\n'>>, opt<eol>>, eol> {};
template <typename Keyword> struct skip_item : seq<skip_line, star<not_at<_, Keyword>, skip_line>> {};
template <typename Item, typename Keyword> struct item_or_skip : sor<try_catch<must<Item>>, skip_item<Keyword>> {};
template <typename Item, typename Keyword> struct file : seq<_, star<not_at<eof>, item_or_skip<Item, Keyword>, _>, eof> {};

}  // namespace anygeo::grammar
