// The grammars of rule files and facades: what each accepts, and what a word means in which.
#include <gtest/gtest.h>
#include <tao/pegtl/contrib/analyze.hpp>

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
  const std::string out = test::diagnostics_of("grid.rules", "param w = 1\ncolumns 2 of 1\nrows 1 of 1\n"
                                                             "panel all use \"t.rules\" generation 1\n");
  EXPECT_EQ(out.find("grid.rules:2:1: error: columns, rows, mesh and panel make a facade: give the file the "
                     "extension .facade"), 0u) << out;
}

TEST(Grammar, EachItemOfARuleFileInAFacadeIsRefusedWhereItStands) {
  const std::string out = test::facade_diagnostics_of(
      "items.facade", "import T from \"t.rules\"\nstart { face (0, 0, 0) (1, 0, 0) (0, 1, 0) }\n"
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
      "size.facade", "columns 3 of 1\nrows 2 of 1\npanel all use \"imports/triangle.rules\" (weight = row / rows) "
                     "generation columns + rows - column - row\n", test::files_under("tests/diagnostics"));
  EXPECT_EQ(out, "");
}

}  // namespace
}  // namespace anygeo
