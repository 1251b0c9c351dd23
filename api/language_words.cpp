// The language's words as an editor offers them: the keywords and node constructions, which the
// grammar spells (grammar/rules.hpp, grammar/file.hpp), and the functions and per-face values from
// the tables the compiler checks names against, so that a new one is offered where it is declared.
#include <vector>

#include "api/anygeo.hpp"
#include "compiler/face_values.hpp"
#include "compiler/functions.hpp"

namespace anygeo {
namespace {

std::vector<LanguageWord> collect_words() {
  std::vector<LanguageWord> words = {
      {"param", WordKind::keyword, "param w1 = 0.66 in 0.5 .. 0.8",
       "a named constant; -D and an import's arguments set it, `in MIN .. MAX` is a slider's range"},
      {"import", WordKind::keyword, "import Q10 from \"lib/q10.rules\" (u = 0.66)",
       "rules from another file, its parameters set for this use"},
      {"in", WordKind::keyword, "param w1 = 0.66 in 0.5 .. 0.8",
       "the range a front end's slider spans; it does not bound -D"},
      {"from", WordKind::keyword, "import Q10 from \"lib/q10.rules\"",
       "the file an import reads, relative to this one"},
      {"start", WordKind::keyword, "start { face (-0.5, -0.5, 0) (0.5, -0.5, 0) (0.5, 0.5, 0) (-0.5, 0.5, 0) }",
       "generation 0's faces; without it, the seed's unit quad"},
      {"rule", WordKind::keyword, "rule T9 <A B C> { ... }",
       "the rule for faces of as many corners as the brackets name; <P...> takes any polygon"},
      {"default", WordKind::keyword, "default rule Q <A B C D> { ... }",
       "the fallback of its size, for faces no guarded rule takes"},
      {"when", WordKind::keyword, "rule T <A B C> when area > 0.001 { ... }",
       "a guard: the rule takes a face only where the condition holds"},
      {"and", WordKind::keyword, "when a > 0 and b < 1", "both conditions; binds tighter than or"},
      {"or", WordKind::keyword, "when a > 0 or b < 1", "either condition"},
      {"not", WordKind::keyword, "when not (generation >= 6)", "the condition does not hold"},
      {"let", WordKind::keyword, "let s = length_xy(A) / 10", "a number computed per face"},
      {"node", WordKind::keyword, "node ab1 = edge(A, B, w1) + s", "a new point, a face's possible corner"},
      {"aux", WordKind::keyword, "aux ab = edge(A, B, 0.5)", "a node that only builds other nodes, never a corner"},
      {"face", WordKind::keyword, "face A ab1 cen ca2 -> Frame material \"brass\"",
       "a child face: three or more distinct nodes, in order"},
      {"for", WordKind::keyword, "for i { face P[i] P[i+1] c }",
       "in a rule for any polygon: the statements once per corner, i = 0 .. n-1"},
      {"material", WordKind::keyword, "face A B c material \"brass\"",
       "the child's material and its descendants', until one names another"},
      {"keep", WordKind::keyword, "face A B c -> keep", "the child stays as it is, for good"},
      {"drop", WordKind::keyword, "face A B c -> drop", "the child is never made (it still counts for index)"},
      {"expect", WordKind::keyword, "expect rule Q12 { 4 triangles, 1 octagon, 12 nodes, tiles }",
       "what a rule makes of one face, or a generation holds; anygeo-run --check verifies it"},
      {"tiles", WordKind::keyword, "expect rule Q12 { ..., tiles }",
       "the children cover their parent without gaps or overlaps"},
      {"edge", WordKind::construction, "edge(N, M, w)", "w*N + (1-w)*M per coordinate, as the seed writes it"},
      {"centroid", WordKind::construction, "centroid(A, B, C)", "(A + B + C) / 3 per coordinate, summed left to right"},
      {"mid", WordKind::construction, "mid(N, M)", "(N + M) / 2, the same as centroid(N, M)"},
      {"point", WordKind::construction, "point(x, y, z)", "a node from three scalar expressions"},
  };
  for (const FunctionInfo& f : kFunctions) words.push_back({f.name, WordKind::function, f.signature, f.meaning});
  for (const FaceValueInfo& v : kFaceValues) words.push_back({v.name, WordKind::face_value, v.name, v.meaning});
  return words;
}

}  // namespace

const std::vector<LanguageWord>& language_words() {
  static const std::vector<LanguageWord> words = collect_words();
  return words;
}

}  // namespace anygeo
