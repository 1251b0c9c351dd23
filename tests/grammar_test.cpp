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

TEST(Grammar, AFacadesExpressionsMayUseTheSizeOfItsGrid) {
  const std::string out = test::facade_diagnostics_of(
      "size.facade", "columns 3 of 1\nrows 2 of 1\npanel all use \"imports/triangle.rules\" (weight = row / rows) "
                     "generation columns + rows - column - row\n", test::files_under("tests/diagnostics"));
  EXPECT_EQ(out, "");
}

}  // namespace
}  // namespace anygeo
