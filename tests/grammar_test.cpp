// The grammars of rule files and facades: what each accepts, and what a word means in which.
#include <gtest/gtest.h>
#include <tao/pegtl/contrib/analyze.hpp>

#include "compiler/parser.hpp"
#include "grammar/facade.hpp"
#include "grammar/rules.hpp"
#include "tests/support.hpp"

namespace anygeo {
namespace {

TEST(Grammar, HasNoRuleThatCanLoopWithoutConsumingInput) {
  EXPECT_EQ(tao::pegtl::analyze<grammar::rules::file>(), 0u);
  EXPECT_EQ(tao::pegtl::analyze<grammar::facade::file>(), 0u);
}

TEST(Grammar, AByteOrderMarkBeforeARuleFileIsNotPartOfItsText) {
  EXPECT_EQ(test::diagnostics_of("bom.rules", "\xEF\xBB\xBFrule T <A B C> { face A B C }\n"), "");
}

TEST(Grammar, ARuleFileMayNameParametersRulesCornersAndNodesWithTheWordsOfFacades) {
  const Subdivision sub = test::compile_text(R"(param columns = 0.5
param rows = 0.25
rule mesh <panel all faces> {
  let every = columns + rows
  node use = edge(panel, all, every)
  aux mirror = mid(all, faces)
  node rotate = edge(mirror, faces, columns) + rows
  node of = mid(panel, faces)
  face panel use all rotate faces of
}
)");
  EXPECT_EQ(sub.rules.size(), 1u);
}

TEST(Grammar, AFacadeStatementInARuleFileSaysThatItBelongsInAFacade) {
  const std::string out = test::diagnostics_of("grid.rules",
                                               "param w = 1\ncolumns 2 of 1\nrows 1 of 1\n"
                                               "panel all use \"t.rules\" generation 1\n");
  EXPECT_EQ(out.find("grid.rules:2:1: error: columns, rows, mesh and panel make a facade: give the file the "
                     "extension .facade"),
            0u)
      << out;
}

TEST(Grammar, EachItemOfARuleFileInAFacadeIsRefusedWhereItStands) {
  const std::string out =
      test::facade_diagnostics_of("items.facade",
                                  "import T from \"t.rules\"\nstart { face (0, 0, 0) (1, 0, 0) (0, 1, 0) }\n"
                                  "expect generation 1 { 1 quad }\nrule Q <A B C D> {\n  face A B C D\n}\n",
                                  test::files_under("tests/diagnostics"));
  const char* expected[] = {"items.facade:1:1: error: a facade holds panels, not imports",
                            "items.facade:2:1: error: a facade holds panels, not start shapes",
                            "items.facade:3:1: error: a facade holds panels, not expectations",
                            "items.facade:4:6: error: a facade holds panels, not rules"};
  for (const char* e : expected) EXPECT_NE(out.find(e), std::string::npos) << e << "\n" << out;
}

TEST(Grammar, AFacadesExpressionsMayUseTheSizeOfItsGrid) {
  const std::string out = test::facade_diagnostics_of(
      "size.facade",
      "columns 3 of 1\nrows 2 of 1\npanel all use \"imports/triangle.rules\" (weight = row / rows) "
      "generation columns + rows - column - row\n",
      test::files_under("tests/diagnostics"));
  EXPECT_EQ(out, "");
}

ast::Module parsed(const std::string& text) {
  const Source source("choose.rules", text);
  Diagnostics diagnostics(&source);
  ast::Module module = parse(source, diagnostics);
  EXPECT_FALSE(diagnostics.has_errors()) << diagnostics.format();
  return module;
}

TEST(Grammar, InAGuardAndBindsTighterThanOrAndNotTakesOneCondition) {
  const ast::Module m = parsed("rule T <A B C> when A.x < 1 or A.y < 2 and not A.z < 3 { face A B C }");
  const ast::Expr& guard = *m.rules.at(0).guard;
  ASSERT_EQ(guard.kind, ast::Expr::Kind::logical);
  EXPECT_EQ(guard.text, "or");
  EXPECT_EQ(guard.operands[0]->kind, ast::Expr::Kind::compare);
  const ast::Expr& conjunction = *guard.operands[1];
  EXPECT_EQ(conjunction.text, "and");
  EXPECT_EQ(conjunction.operands[1]->kind, ast::Expr::Kind::negation);
  EXPECT_EQ(conjunction.operands[1]->operands[0]->text, "<");
}

TEST(Grammar, AParenthesisInAGuardIsAConditionOnlyWhenNoOperatorFollowsIt) {
  const ast::Module m = parsed("rule T <A B C> when (A.x < 1) and (A.x + 1) * 2 >= (A.y) { face A B C }");
  const ast::Expr& guard = *m.rules.at(0).guard;
  ASSERT_EQ(guard.text, "and");
  EXPECT_EQ(guard.operands[0]->kind, ast::Expr::Kind::compare);
  const ast::Expr& right = *guard.operands[1];
  EXPECT_EQ(right.text, ">=");
  EXPECT_EQ(right.operands[0]->kind, ast::Expr::Kind::binary);
  EXPECT_EQ(right.operands[1]->kind, ast::Expr::Kind::component);
}

TEST(Grammar, AFacesMaterialAndLabelComeInEitherOrderAndKeepAndDropAreWordsOnlyThere) {
  const ast::Module m = parsed(
      "default rule T <A B C> {\n  let keep = 1  let drop = keep\n"
      "  face A B C -> keep material \"m\"\n  face A B C material \"n\" -> T\n  face A C B -> drop\n}");
  const ast::Rule& t = m.rules.at(0);
  EXPECT_TRUE(t.is_default);
  const auto& first = std::get<ast::FaceDecl>(t.body[2]);
  const auto& second = std::get<ast::FaceDecl>(t.body[3]);
  EXPECT_EQ(first.target.kind, ast::FaceTarget::Kind::keep);
  EXPECT_EQ(first.material->text, "m");
  EXPECT_EQ(second.target.kind, ast::FaceTarget::Kind::rule);
  EXPECT_EQ(second.target.label.text, "T");
  EXPECT_EQ(second.material->text, "n");
  EXPECT_EQ(std::get<ast::FaceDecl>(t.body[4]).target.kind, ast::FaceTarget::Kind::drop);
}

// A face's corners run up to the next statement, whichever it is: a loop's `for` too (which once
// read as two more corners, `for` and `i`, and failed at its `{`), after a label or a material too.
TEST(Grammar, EveryStatementEndsAFacesCornersALoopToo) {
  const std::vector<std::string> nexts = {"let s = 1", "node m = mid(P[0], P[1])", "aux a = mid(P[0], P[1])",
                                          "face P[0] P[1] P[2]", "for i { face P[i] e[i] e[i-1] }"};
  for (const char* suffix : {"", " -> Ring", " material \"glass\"", " -> keep material \"glass\""}) {
    for (const std::string& next : nexts) {
      const ast::Module m = parsed("rule Ring <P...> {\n  for i { node e[i] = edge(P[i], P[i+1], 0.5) }\n  face e..." +
                                   std::string(suffix) + "\n  " + next + "\n}\n");
      const ast::Rule& ring = m.rules.at(0);
      ASSERT_EQ(ring.body.size(), 3u) << suffix << " then " << next;
      EXPECT_EQ(std::get<ast::FaceDecl>(ring.body[1]).corners.size(), 1u) << suffix << " then " << next;
    }
  }
  // `for` not followed by a loop is a name, as in files written before loops: here a corner.
  const ast::Module named = parsed("rule T <A B C> {\n  node for = mid(A, B)\n  face A for C\n}\n");
  EXPECT_EQ(std::get<ast::FaceDecl>(named.rules.at(0).body[1]).corners.size(), 3u);
}

TEST(Grammar, TheWordsOfGuardsAndMaterialsAreKeywordsNotNames) {
  for (const char* word : {"default", "when", "and", "or", "not", "material"}) {
    const std::string out =
        test::diagnostics_of("k.rules", std::string("param ") + word + " = 1\nrule T <A B C> { face A B C }");
    EXPECT_NE(out.find("k.rules:1:7: error: expected a name"), std::string::npos) << word << ": " << out;
  }
}

}  // namespace
}  // namespace anygeo
