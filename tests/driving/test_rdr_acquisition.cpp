#include "rdr_test_cases.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <iostream>
#include <set>

using namespace pcl_terrain;
using namespace pcl_terrain::rdr_test;

namespace {

/// Expects addRule to throw RuleRejectedError with `fragment` in the message and to leave the tree alone.
void acquisitionExpectRejected(RippleDownRules& t, const RdrCase& c, const std::string& conclusion,
                               const std::vector<RdrCondition>& conditions, const std::string& fragment) {
  const nlohmann::json before = t.toJson();
  try {
    t.addRule(c, conclusion, conditions);
    ADD_FAILURE() << "expected RuleRejectedError containing: " << fragment;
  } catch (const RuleRejectedError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
  EXPECT_EQ(t.toJson(), before);
}

/// The driving policy the scripted operator knows (the seed's, plus "stop" when steep).
std::string acquisitionPolicy(const RdrCase& c) {
  if (c.numbers.at("pitch_deg") > 25.0) return "stop";
  if (c.has("obstacle_front")) return c.has("obstacle_left") ? "go right" : "go left";
  if (c.has("hole_front")) return "reverse";
  return "go forward";
}

}  // namespace

TEST(RdrAcquisition, AcceptedRuleIsAttachedWhereInferenceStoppedWithTheCaseAsCornerstone) {
  RippleDownRules t("go forward");
  const RdrCase c = seedCase(true, false, false);
  EXPECT_EQ(t.addRule(c, "go left", {RdrCondition::present("obstacle_front")}), 1);
  EXPECT_EQ(t.rule(0).except_child, 1);  // the root held: its except branch
  EXPECT_EQ(*t.rule(1).cornerstone, c);
  EXPECT_EQ(t.infer(c).conclusion, "go left");
  // Stopping at rule 1's if-not branch.
  EXPECT_EQ(t.addRule(seedCase(false, false, true), "reverse", {RdrCondition::present("hole_front")}), 2);
  EXPECT_EQ(t.rule(1).if_not_child, 2);
}

TEST(RdrAcquisition, RejectsAConditionThatFailsForTheNewCaseNamingIt) {
  RippleDownRules t = seedTree();
  acquisitionExpectRejected(t, seedCase(true, false, false, 30.0), "stop",
                            {RdrCondition::number("pitch_deg", RdrOp::Greater, 20.0), RdrCondition::present("hole_front")},
                            "condition 'hole_front' does not hold for the new case");
  acquisitionExpectRejected(t, seedCase(true, false, false, 30.0), "stop",
                            {RdrCondition::number("pitch_deg", RdrOp::Less, 20.0)},
                            "condition 'pitch_deg < 20' does not hold for the new case");
}

TEST(RdrAcquisition, RejectsConditionsThatHoldForTheCornerstoneNamingTheRule) {
  RippleDownRules t = seedTree();
  // Obstacle in front and at left, steep: rule 2 concludes; its cornerstone also has both obstacles.
  acquisitionExpectRejected(t, seedCase(true, true, false, 30.0), "stop",
                            {RdrCondition::present("obstacle_front"), RdrCondition::present("obstacle_left")},
                            "conditions 'obstacle_front AND obstacle_left' all hold for the cornerstone case of "
                            "rule 2 ('go right')");
}

TEST(RdrAcquisition, RejectsEmptyConditionsAndAConclusionTheTreeAlreadyGives) {
  RippleDownRules t = seedTree();
  acquisitionExpectRejected(t, seedCase(true, false, false), "stop", {}, "has no conditions");
  acquisitionExpectRejected(t, seedCase(true, false, false), "go left", {RdrCondition::present("obstacle_front")},
                            "already concludes 'go left' for this case (rule 1 ('go left'))");
}

TEST(RdrAcquisition, VocabularyRejectsUnknownFeaturesByName) {
  RippleDownRules t = seedTree();
  RdrVocabulary v;
  v.features = {"obstacle_front", "obstacle_left", "hole_front"};
  v.numbers = {"pitch_deg"};
  t.setVocabulary(v);
  const std::size_t before = t.rules().size();
  try {
    t.addRule(seedCase(true, false, false, 30.0), "stop", {RdrCondition::present("obstacel_front")});
    FAIL() << "expected UnknownFeatureError";
  } catch (const UnknownFeatureError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown feature 'obstacel_front'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(t.rules().size(), before);
  // A vocabulary without one of the tree's features is refused, naming the rule, and not set.
  RdrVocabulary small = v;
  small.features.erase("obstacle_left");
  try {
    t.setVocabulary(small);
    FAIL() << "expected UnknownFeatureError";
  } catch (const UnknownFeatureError& e) {
    EXPECT_NE(std::string(e.what()).find("rule 2 ('go right'): unknown feature 'obstacle_left'"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(t.getVocabulary().features, v.features);
}

TEST(RdrAcquisition, DifferenceListOrderAndNumberMidpoints) {
  RdrCase c, corner;
  c.features = {{"b", true}, {"a", true}, {"same", true}, {"gone", false}};
  c.numbers = {{"pitch_deg", 30.0}, {"roll_deg", -4.0}, {"level", 1.0}, {"only_here", 3.0}};
  corner.features = {{"same", true}, {"gone", true}, {"absent_here", true}};
  corner.numbers = {{"pitch_deg", 10.0}, {"roll_deg", 2.0}, {"level", 1.0}};
  const std::vector<RdrCondition> d = RippleDownRules::differenceList(c, corner);
  const std::vector<RdrCondition> expected = {
      RdrCondition::present("a"),         RdrCondition::present("b"),
      RdrCondition::absent("absent_here"), RdrCondition::absent("gone"),
      RdrCondition::number("pitch_deg", RdrOp::Greater, 20.0), RdrCondition::number("roll_deg", RdrOp::Less, -1.0)};
  ASSERT_EQ(d.size(), expected.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    EXPECT_EQ(d[i], expected[i]) << i << ": " << d[i].toString();
    EXPECT_TRUE(d[i].holds(c)) << d[i].toString();
    EXPECT_FALSE(d[i].holds(corner)) << d[i].toString();
  }
  EXPECT_TRUE(RippleDownRules::differenceList(corner, corner).empty());
}

TEST(RdrAcquisition, DifferenceListSeparatesNeighbouringDoubles) {
  RdrCase c, corner;
  c.numbers = {{"pitch_deg", std::nextafter(1.0, 2.0)}};
  corner.numbers = {{"pitch_deg", 1.0}};
  const auto d = RippleDownRules::differenceList(c, corner);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_TRUE(d[0].holds(c));
  EXPECT_FALSE(d[0].holds(corner));
}

TEST(RdrAcquisition, ScriptedOperatorTrainsATreeToZeroErrors) {
  // Every combination of four features (ridge_along is a distractor) at two pitches, in a fixed
  // scrambled order (stride 11 mod 32). The operator watches each decision; on a mistake it
  // enters the policy's action and, from the engine's candidates, the condition on the feature
  // that action is about (else on any feature it knows matters, else the first candidate).
  std::vector<RdrCase> cases;
  for (int k = 0; k < 32; ++k) {
    const int m = (k * 11) % 32;
    RdrCase c = seedCase(m & 1, m & 2, m & 4, (m & 16) ? 30.0 : 2.0);
    c.features["ridge_along"] = (m & 8) != 0;
    cases.push_back(c);
  }
  const std::set<std::string> relevant = {"obstacle_front", "obstacle_left", "hole_front", "pitch_deg"};
  const std::map<std::string, std::string> reason = {
      {"stop", "pitch_deg"}, {"go left", "obstacle_front"}, {"go right", "obstacle_left"}, {"reverse", "hole_front"}};
  RippleDownRules t("go forward");
  int passes = 0, errors = 0;
  do {
    errors = 0;
    for (const RdrCase& c : cases) {
      const std::string want = acquisitionPolicy(c);
      if (t.infer(c).conclusion == want) continue;
      ++errors;
      const std::vector<RdrCondition> candidates = t.candidateConditions(c);
      ASSERT_FALSE(candidates.empty());
      RdrCondition pick = candidates.front();
      const auto it = reason.find(want);
      const auto about = std::find_if(candidates.begin(), candidates.end(),
                                      [&](const RdrCondition& k) { return it != reason.end() && k.name == it->second; });
      const auto known = std::find_if(candidates.begin(), candidates.end(),
                                      [&](const RdrCondition& k) { return relevant.count(k.name) > 0; });
      if (about != candidates.end()) pick = *about;
      else if (known != candidates.end()) pick = *known;
      ASSERT_NO_THROW(t.addRule(c, want, {pick})) << pick.toString();
      EXPECT_EQ(t.infer(c).conclusion, want);
      // Every cornerstone keeps the conclusion of its rule.
      for (const RdrRule& r : t.rules())
        if (r.cornerstone) {
          EXPECT_EQ(t.infer(*r.cornerstone).conclusion, r.conclusion) << "rule " << r.id;
        }
    }
    ++passes;
  } while (errors > 0 && passes < 6);
  EXPECT_EQ(errors, 0) << "after " << passes << " passes";
  std::cout << "scripted operator: " << t.rules().size() << " rules after " << passes << " passes\n" << t.toText();
  for (const RdrCase& c : cases) EXPECT_EQ(t.infer(c).conclusion, acquisitionPolicy(c));
  // Five actions need at least four rules; generalising means far fewer rules than cases.
  EXPECT_GE(t.rules().size(), 5u);
  EXPECT_LE(t.rules().size(), 12u) << t.toText();
}
