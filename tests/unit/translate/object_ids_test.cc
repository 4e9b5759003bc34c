#include "core/translate/object_ids.h"

#include "core/ltl/parser.h"
#include "core/ltl/printer.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ltlcg::translate {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

TEST(ObjectIds, UnknownIdsInText) {
  EXPECT_THAT(UnknownObjectIds("go to object_1, then object_3 and object_12.", 3),
              ElementsAre("object_12"));
  EXPECT_THAT(UnknownObjectIds("object_0 object_x object_4 object_4 myobject_9", 3),
              ElementsAre("object_0", "object_x", "object_4"));
  EXPECT_TRUE(UnknownObjectIds("no ids here", 0).empty());
}

TEST(ObjectIds, MapsIdsBackToNames) {
  auto f = ltl::ParseFormula("F(object_2 & F object_1) & G !tv");
  ASSERT_TRUE(f.ok());
  auto named = MapIdsToNames(*f, {"chair", "potted plant", "tv"});
  ASSERT_TRUE(named.ok()) << named.status();
  EXPECT_EQ(ltl::ToSpot(*named), "F(\"potted plant\" & F chair) & G !tv");
}

TEST(ObjectIds, RejectsPropositionsOutsideTheList) {
  auto f = ltl::ParseFormula("F object_3 & F lamp");
  ASSERT_TRUE(f.ok());
  auto named = MapIdsToNames(*f, {"chair", "tv"});
  ASSERT_FALSE(named.ok());
  EXPECT_THAT(named.status().message(), HasSubstr("'object_3', 'lamp'"));
  EXPECT_THAT(named.status().message(), HasSubstr("ap(\"object_2\")"));
}

TEST(ObjectIds, RenameKeepsSharedStructure) {
  auto f = ltl::ParseFormula("G(a -> F b) & (a U b) & X X a");
  ASSERT_TRUE(f.ok());
  auto g = RenamePropositions(*f, {{"a", "x"}});
  auto expected = ltl::ParseFormula("G(x -> F b) & (x U b) & X X x");
  EXPECT_EQ(g, *expected);
  EXPECT_EQ(RenamePropositions(g, {{"x", "a"}}), *f);
}

}  // namespace
}  // namespace ltlcg::translate
