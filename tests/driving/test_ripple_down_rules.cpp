#include "rdr_test_cases.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace pcl_terrain;
using namespace pcl_terrain::rdr_test;

TEST(RippleDownRules, ANewTreeAlwaysGivesTheDefault) {
  const RippleDownRules t("go forward");
  ASSERT_EQ(t.rules().size(), 1u);
  const RdrInference r = t.infer(seedCase(true, true, true));
  EXPECT_EQ(r.conclusion, "go forward");
  EXPECT_EQ(r.fired, std::vector<int>({0}));
  EXPECT_EQ(r.concluding_rule, 0);
  EXPECT_EQ(r.stopped_at, 0);
  EXPECT_EQ(r.stopped_branch, RdrBranch::Except);
  EXPECT_THROW(RippleDownRules(""), std::invalid_argument);
}

TEST(RippleDownRules, SeedExampleTreeHasTheSeedsShape) {
  const RippleDownRules t = seedTree();
  ASSERT_EQ(t.rules().size(), 4u);
  EXPECT_EQ(t.rule(0).except_child, 1);  // IF normal case ... EXCEPT obstacle in front
  EXPECT_EQ(t.rule(0).if_not_child, -1);
  EXPECT_EQ(t.rule(1).except_child, 2);  // ... EXCEPT obstacle at left
  EXPECT_EQ(t.rule(1).if_not_child, 3);  // ... ELSE hole in front
  EXPECT_EQ(t.rule(2).parent, 1);
  EXPECT_EQ(t.rule(3).parent, 1);
  EXPECT_EQ(t.rule(3).conclusion, "reverse");
  EXPECT_FALSE(t.rule(0).cornerstone.has_value());
  ASSERT_TRUE(t.rule(2).cornerstone.has_value());
  EXPECT_EQ(*t.rule(2).cornerstone, seedCase(true, true, false));
  EXPECT_THROW(t.rule(4), std::out_of_range);
}

namespace {

/// Pins one inference of the seed's tree: the action, the rules that fired and where it stopped.
void seedTreeExpect(const RdrCase& c, const std::string& conclusion, const std::vector<int>& fired,
                    const std::vector<int>& evaluated, int stopped_at, RdrBranch branch) {
  const RdrInference r = seedTree().infer(c);
  EXPECT_EQ(r.conclusion, conclusion);
  EXPECT_EQ(r.fired, fired);
  EXPECT_EQ(r.concluding_rule, fired.back());
  EXPECT_EQ(r.evaluated, evaluated);
  EXPECT_EQ(r.stopped_at, stopped_at);
  EXPECT_EQ(r.stopped_branch, branch);
}

}  // namespace

TEST(RippleDownRules, SeedExampleNormalCaseGoesForward) {
  seedTreeExpect(seedCase(false, false, false), "go forward", {0}, {0, 1, 3}, 3, RdrBranch::IfNot);
}

TEST(RippleDownRules, SeedExampleObstacleInFrontGoesLeft) {
  seedTreeExpect(seedCase(true, false, false), "go left", {0, 1}, {0, 1, 2}, 2, RdrBranch::IfNot);
}

TEST(RippleDownRules, SeedExampleObstacleInFrontAndAtLeftGoesRight) {
  seedTreeExpect(seedCase(true, true, false), "go right", {0, 1, 2}, {0, 1, 2}, 2,
                 RdrBranch::Except);
}

TEST(RippleDownRules, SeedExampleHoleWithoutObstacleReverses) {
  seedTreeExpect(seedCase(false, false, true), "reverse", {0, 3}, {0, 1, 3}, 3, RdrBranch::Except);
}

TEST(RippleDownRules, SeedExampleHoleDetectorIsNotUsedWhenThereIsAnObstacle) {
  // "the 'hole in front' feature detector would not be used if there was an obstacle detected".
  const RdrInference r = seedTree().infer(seedCase(true, false, true));
  EXPECT_EQ(r.conclusion, "go left");
  EXPECT_EQ(r.evaluated, std::vector<int>({0, 1, 2}));
  // An obstacle at left alone is not a reason to turn: rule 2 is only reached through rule 1.
  EXPECT_EQ(seedTree().infer(seedCase(false, true, false)).conclusion, "go forward");
  EXPECT_EQ(seedTree().infer(seedCase(true, true, true)).conclusion, "go right");
}

TEST(RippleDownRules, TextRenderingFollowsTheSeedsLayout) {
  // The seed's listing, with our feature names, `true` for "normal case" and the rule ids.
  const std::string expected =
      "IF true THEN go forward  [rule 0]\n"
      "EXCEPT\n"
      "  IF obstacle_front THEN go left  [rule 1]\n"
      "  EXCEPT\n"
      "    IF obstacle_left THEN go right  [rule 2]\n"
      "  ELSE\n"
      "    IF hole_front THEN reverse  [rule 3]\n";
  EXPECT_EQ(seedTree().toText(), expected);
}

// ---- Canonical semantics versus the deviations of the `ripple_down_rules` library (reference
// notes).

TEST(RippleDownRulesCanonical, WhenNoExpertRuleFiresTheDefaultRootAnswersNotTheLastRuleEvaluated) {
  // ripple_down_rules' SingleClassRDR roots the tree at the expert's first rule and answers the
  // last rule evaluated when nothing fires: here that would be rule 3, "reverse".
  const RdrInference r = seedTree().infer(seedCase(false, false, false));
  ASSERT_EQ(r.evaluated.back(), 3);
  EXPECT_EQ(seedTree().rule(r.evaluated.back()).conclusion, "reverse");
  EXPECT_EQ(r.conclusion, "go forward");
  EXPECT_TRUE(seedTree().rule(0).conditions.empty());  // the root is the default rule `true`
}

TEST(RippleDownRulesCanonical, OnlyTheExceptBranchOfASatisfiedRuleIsSearched) {
  // Single classification: once rule 1 holds, its if-not sibling (rule 3) is never evaluated,
  // even though it would hold too; an MCRDR would report both conclusions.
  const RdrInference r = seedTree().infer(seedCase(true, false, true));
  EXPECT_EQ(std::count(r.evaluated.begin(), r.evaluated.end(), 3), 0);
  EXPECT_EQ(r.fired, std::vector<int>({0, 1}));
}

TEST(RippleDownRulesCanonical, CornerstoneOfTheLastSatisfiedRuleNotOfTheParentIsChecked) {
  // A case reaching rule 3's if-not branch: the parent there is rule 3, the last satisfied rule
  // is the root. The library validates against the parent's corner case (pitch 25, which
  // `pitch_deg > 20` would fit, so it would refuse); canonical SCRDR against the root's (none).
  RippleDownRules t("go forward");
  t.addRule(seedCase(true, false, false), "go left", {RdrCondition::present("obstacle_front")});
  t.addRule(seedCase(false, false, true, 25.0), "reverse", {RdrCondition::present("hole_front")});
  const RdrCase steep = seedCase(false, false, false, 30.0);
  const RdrInference before = t.infer(steep);
  ASSERT_EQ(before.stopped_at, 2);
  ASSERT_EQ(before.concluding_rule, 0);
  const int id =
      t.addRule(steep, "stop", {RdrCondition::number("pitch_deg", RdrOp::Greater, 20.0)});
  EXPECT_EQ(t.rule(id).parent, 2);
  EXPECT_EQ(t.rule(2).if_not_child, id);
  EXPECT_EQ(t.infer(steep).conclusion, "stop");
  EXPECT_EQ(t.infer(seedCase(false, false, true, 25.0)).conclusion,
            "reverse");  // the cornerstone keeps its answer
}

TEST(RippleDownRulesCanonical, RuleThatOnlyFailsForTheParentsCornerstoneIsRejected) {
  // Stopping at rule 2's if-not branch: the parent is rule 2, the last satisfied rule is rule 1.
  // `not obstacle_left` fails for rule 2's corner case (the library would accept it) but holds
  // for rule 1's cornerstone, whose answer it would change: canonical SCRDR refuses it.
  RippleDownRules t = seedTree();
  const RdrCase c = seedCase(true, false, false, 30.0);
  ASSERT_EQ(t.infer(c).stopped_at, 2);
  ASSERT_EQ(t.infer(c).concluding_rule, 1);
  try {
    t.addRule(c, "stop", {RdrCondition::absent("obstacle_left")});
    FAIL() << "expected RuleRejectedError";
  } catch (const RuleRejectedError& e) {
    EXPECT_NE(std::string(e.what()).find("hold for the cornerstone case of rule 1 ('go left')"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(t.rules().size(), 4u);
  EXPECT_EQ(t.addRule(c, "stop", {RdrCondition::number("pitch_deg", RdrOp::Greater, 20.0)}), 4);
  EXPECT_EQ(t.infer(seedCase(true, false, false)).conclusion, "go left");
}
