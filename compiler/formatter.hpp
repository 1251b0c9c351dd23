// The one layout of a rule file (docs/language.md#layout), as anygeo-fmt and the language
// server write it. It works on the file's tokens, not its tree, so that every comment stays where
// it was written; the tokens other than comments come out as they went in, in order, so the
// meaning cannot change (api/format.cpp checks that, and that the text parses, around it).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace anygeo {

// What the layout sees of a rule file: words, numbers, strings, comments and punctuation, each
// on its 1-based source line. Spaces and line breaks are not tokens.
struct LayoutToken {
  enum class Kind { word, number, string, comment, punct };
  Kind kind;
  std::string text;
  std::size_t line;
};
std::vector<LayoutToken> layout_tokens(std::string_view text);

// The text laid out:
// - two spaces of indent per open block; a line that continues a statement, two more;
// - a block written on one line stays on one line (`expect rule Q12 { 4 triangles, tiles }`,
//   `for i { face P[i] P[i+1] c }`); in any other, each statement begins a line, and so does `}`;
// - the author's line breaks are kept, and blank lines, one of a run; none at a block's edges;
// - one space between tokens, but none inside ( ) and [ ], before `,`, around `.`, after a unary
//   minus, between a function and its `(`, an array and its `[`, a name and its `...`, and around
//   the operators of an index (`P[i+1]`); corners as `<A B C>`;
// - comments at the end of consecutive lines aligned, two spaces past the longest line that has one.
std::string layout(std::string_view text);

}  // namespace anygeo
