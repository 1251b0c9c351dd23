#include <gtest/gtest.h>
#include <tao/pegtl/contrib/analyze.hpp>

#include "grammar/grammar.hpp"
#include "tests/support.hpp"

TEST(Grammar, HasNoRuleThatCanLoopWithoutConsumingInput) {
  EXPECT_EQ(tao::pegtl::analyze<anygeo::grammar::file>(), 0u);
}

TEST(Grammar, AByteOrderMarkBeforeARuleFileIsNotPartOfItsText) {
  EXPECT_EQ(anygeo::test::diagnostics_of("bom.rules", "\xEF\xBB\xBFrule T <A B C> { face A B C }\n"), "");
}
