#include "rdr_test_cases.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <iostream>
#include <random>
#include <set>

using namespace pcl_terrain;
using namespace pcl_terrain::rdr_test;

namespace {

/// Expects addRule to throw RuleRejectedError with `fragment` in the message and to leave the tree
/// alone.
void acquisitionExpectRejected(RippleDownRules& t, const RdrCase& c, const std::string& conclusion,
                               const std::vector<RdrCondition>& conditions,
                               const std::string& fragment) {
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
  EXPECT_EQ(
      t.addRule(seedCase(false, false, true), "reverse", {RdrCondition::present("hole_front")}), 2);
  EXPECT_EQ(t.rule(1).if_not_child, 2);
}

TEST(RdrAcquisition, RejectsAConditionThatFailsForTheNewCaseNamingIt) {
  RippleDownRules t = seedTree();
  acquisitionExpectRejected(t, seedCase(true, false, false, 30.0), "stop",
                            {RdrCondition::number("pitch_deg", RdrOp::Greater, 20.0),
                             RdrCondition::present("hole_front")},
                            "condition 'hole_front' does not hold for the new case");
  acquisitionExpectRejected(t, seedCase(true, false, false, 30.0), "stop",
                            {RdrCondition::number("pitch_deg", RdrOp::Less, 20.0)},
                            "condition 'pitch_deg < 20' does not hold for the new case");
}

TEST(RdrAcquisition, RejectsConditionsThatHoldForTheCornerstoneNamingTheRule) {
  RippleDownRules t = seedTree();
  // Obstacle in front and at left, steep: rule 2 concludes; its cornerstone also has both
  // obstacles.
  acquisitionExpectRejected(
      t, seedCase(true, true, false, 30.0), "stop",
      {RdrCondition::present("obstacle_front"), RdrCondition::present("obstacle_left")},
      "conditions 'obstacle_front AND obstacle_left' all hold for the cornerstone case of "
      "rule 2 ('go right')");
}

TEST(RdrAcquisition, RejectsEmptyConditionsAndAConclusionTheTreeAlreadyGives) {
  RippleDownRules t = seedTree();
  acquisitionExpectRejected(t, seedCase(true, false, false), "stop", {}, "has no conditions");
  acquisitionExpectRejected(t, seedCase(true, false, false), "go left",
                            {RdrCondition::present("obstacle_front")},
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
    t.addRule(seedCase(true, false, false, 30.0), "stop",
              {RdrCondition::present("obstacel_front")});
    FAIL() << "expected UnknownFeatureError";
  } catch (const UnknownFeatureError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown feature 'obstacel_front'"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(t.rules().size(), before);
  // A vocabulary without one of the tree's features is refused, naming the rule, and not set.
  RdrVocabulary small = v;
  small.features.erase("obstacle_left");
  try {
    t.setVocabulary(small);
    FAIL() << "expected UnknownFeatureError";
  } catch (const UnknownFeatureError& e) {
    EXPECT_NE(std::string(e.what()).find("rule 2 ('go right'): unknown feature 'obstacle_left'"),
              std::string::npos)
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
      RdrCondition::present("a"),
      RdrCondition::present("b"),
      RdrCondition::absent("absent_here"),
      RdrCondition::absent("gone"),
      RdrCondition::number("pitch_deg", RdrOp::Greater, 20.0),
      RdrCondition::number("roll_deg", RdrOp::Less, -1.0)};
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
  const std::set<std::string> relevant = {"obstacle_front", "obstacle_left", "hole_front",
                                          "pitch_deg"};
  const std::map<std::string, std::string> reason = {{"stop", "pitch_deg"},
                                                     {"go left", "obstacle_front"},
                                                     {"go right", "obstacle_left"},
                                                     {"reverse", "hole_front"}};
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
      const auto about = std::find_if(
          candidates.begin(), candidates.end(),
          [&](const RdrCondition& k) { return it != reason.end() && k.name == it->second; });
      const auto known =
          std::find_if(candidates.begin(), candidates.end(),
                       [&](const RdrCondition& k) { return relevant.count(k.name) > 0; });
      if (about != candidates.end())
        pick = *about;
      else if (known != candidates.end())
        pick = *known;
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
  std::cout << "scripted operator: " << t.rules().size() << " rules after " << passes << " passes\n"
            << t.toText();
  for (const RdrCase& c : cases) EXPECT_EQ(t.infer(c).conclusion, acquisitionPolicy(c));
  // Five actions need at least four rules; generalising means far fewer rules than cases.
  EXPECT_GE(t.rules().size(), 5u);
  EXPECT_LE(t.rules().size(), 12u) << t.toText();
}

// ---- A scripted operator with a hidden policy trains a tree case by case on random cases.

namespace {

/// One random situation: eight features (three of them distractors the policy ignores) and
/// attitude.
RdrCase operatorRandomCase(std::mt19937& rng) {
  std::bernoulli_distribution on(0.25);
  std::uniform_real_distribution<double> pitch(-10.0, 30.0), roll(-25.0, 25.0);
  RdrCase c;
  for (const char* f : {"obstacle_front", "obstacle_left", "hole_front", "block_left_side",
                        "ridge_along", "gap_front", "unobserved_front", "rut_along"})
    c.features[f] = on(rng);
  c.numbers["pitch_deg"] = pitch(rng);
  c.numbers["roll_deg"] = roll(rng);
  return c;
}

/// The operator's answer for a case: the action, the short reason it states first and a full
/// reason (conditions that imply the action under the policy whatever else holds).
struct OperatorAnswer {
  std::string action;
  std::vector<RdrCondition> short_reason;
  std::vector<RdrCondition> full_reason;
};

/// The hidden policy, a decision list: steep -> stop; obstacle in front -> left, or right when the
/// left is blocked too; hole -> reverse; block at the left side -> veer right; else forward.
OperatorAnswer operatorPolicy(const RdrCase& c) {
  using K = RdrCondition;
  const double pitch = c.numbers.at("pitch_deg"), roll = c.numbers.at("roll_deg");
  if (pitch > 25.0)
    return {"stop",
            {K::number("pitch_deg", RdrOp::Greater, 25.0)},
            {K::number("pitch_deg", RdrOp::Greater, 25.0)}};
  if (roll > 20.0)
    return {"stop",
            {K::number("roll_deg", RdrOp::Greater, 20.0)},
            {K::number("roll_deg", RdrOp::Greater, 20.0)}};
  if (roll < -20.0)
    return {"stop",
            {K::number("roll_deg", RdrOp::Less, -20.0)},
            {K::number("roll_deg", RdrOp::Less, -20.0)}};
  std::vector<RdrCondition> level = {K::number("pitch_deg", RdrOp::LessEqual, 25.0),
                                     K::number("roll_deg", RdrOp::LessEqual, 20.0),
                                     K::number("roll_deg", RdrOp::GreaterEqual, -20.0)};
  const auto with = [&level](std::vector<RdrCondition> more) {
    more.insert(more.begin(), level.begin(), level.end());
    return more;
  };
  if (c.has("obstacle_front") && c.has("obstacle_left"))
    return {"go right",
            {K::present("obstacle_left")},
            with({K::present("obstacle_front"), K::present("obstacle_left")})};
  if (c.has("obstacle_front"))
    return {"go left",
            {K::present("obstacle_front")},
            with({K::present("obstacle_front"), K::absent("obstacle_left")})};
  if (c.has("hole_front"))
    return {"reverse",
            {K::present("hole_front")},
            with({K::absent("obstacle_front"), K::present("hole_front")})};
  if (c.has("block_left_side"))
    return {"veer right",
            {K::present("block_left_side")},
            with({K::absent("obstacle_front"), K::absent("hole_front"),
                  K::present("block_left_side")})};
  const std::vector<RdrCondition> forward =
      with({K::absent("obstacle_front"), K::absent("hole_front"), K::absent("block_left_side")});
  return {"go forward", forward, forward};
}

/// The operator corrects one wrong decision: its short reason first; if the engine refuses it
/// (it fits the cornerstone it must be told apart from), the full reason, which must be accepted.
/// With `engine_thresholds` the operator does not know the policy's thresholds and takes, for a
/// number test of its short reason, the engine's candidate on that number (same direction).
void operatorTeach(RippleDownRules& t, const RdrCase& c, int& full_reasons,
                   bool engine_thresholds = false) {
  const OperatorAnswer a = operatorPolicy(c);
  std::vector<RdrCondition> reason = a.short_reason;
  if (engine_thresholds) {
    const std::vector<RdrCondition> candidates = t.candidateConditions(c);
    for (RdrCondition& k : reason) {
      if (k.isFeatureTest()) continue;
      const bool up = k.op == RdrOp::Greater || k.op == RdrOp::GreaterEqual;
      for (const RdrCondition& e : candidates)
        if (e.name == k.name && !e.isFeatureTest() &&
            up == (e.op == RdrOp::Greater || e.op == RdrOp::GreaterEqual)) {
          k = e;
          break;
        }
    }
  }
  try {
    t.addRule(c, a.action, reason);
    return;
  } catch (const RuleRejectedError&) {
    ++full_reasons;
  }
  ASSERT_NO_THROW(t.addRule(c, a.action, a.full_reason)) << conditionsToString(a.full_reason);
}

double operatorAgreement(const RippleDownRules& t, const std::vector<RdrCase>& cases) {
  std::size_t agree = 0;
  for (const RdrCase& c : cases) agree += t.infer(c).conclusion == operatorPolicy(c).action ? 1 : 0;
  return static_cast<double>(agree) / static_cast<double>(cases.size());
}

/// Runs the training cases past the tree in order, the operator correcting each mistake, until
/// a whole pass needs no correction (later rules can change an earlier non-cornerstone case).
void operatorTrain(RippleDownRules& t, const std::vector<RdrCase>& train, bool engine_thresholds,
                   int& passes, int& errors, int& full_reasons) {
  passes = 0;
  do {
    errors = 0;
    for (const RdrCase& c : train) {
      if (t.infer(c).conclusion == operatorPolicy(c).action) continue;
      ++errors;
      operatorTeach(t, c, full_reasons, engine_thresholds);
      if (::testing::Test::HasFatalFailure()) return;
      ASSERT_EQ(t.infer(c).conclusion, operatorPolicy(c).action);
    }
    ++passes;
  } while (errors > 0 && passes < 10);
}

/// 300 training and 2000 held-out cases from one fixed-seed generator.
void operatorCases(std::vector<RdrCase>& train, std::vector<RdrCase>& held_out) {
  std::mt19937 rng(20261217);
  for (int i = 0; i < 300; ++i) train.push_back(operatorRandomCase(rng));
  for (int i = 0; i < 2000; ++i) held_out.push_back(operatorRandomCase(rng));
}

}  // namespace

TEST(RdrAcquisition, ScriptedOperatorWithAHiddenPolicyGeneralisesToHeldOutCases) {
  std::vector<RdrCase> train, held_out;
  operatorCases(train, held_out);
  RippleDownRules t("go forward");
  RdrVocabulary v;
  v.features = {"obstacle_front", "obstacle_left", "hole_front",       "block_left_side",
                "ridge_along",    "gap_front",     "unobserved_front", "rut_along"};
  v.numbers = {"pitch_deg", "roll_deg"};
  t.setVocabulary(v);
  // Case by case, as the robot drives: the operator only acts when the tree is wrong.
  int passes = 0, errors = 0, full_reasons = 0;
  const double before = operatorAgreement(t, held_out);
  operatorTrain(t, train, false, passes, errors, full_reasons);
  if (HasFatalFailure()) return;
  const double train_rate = operatorAgreement(t, train),
               held_out_rate = operatorAgreement(t, held_out);
  std::cout << "hidden-policy operator: " << t.rules().size() << " rules, " << passes << " passes, "
            << full_reasons << " full reasons; agreement: default tree " << before << ", training "
            << train_rate << ", held-out " << held_out_rate << "\n";
  EXPECT_EQ(errors, 0) << "after " << passes << " passes";
  EXPECT_EQ(train_rate, 1.0);
  EXPECT_GE(held_out_rate, 0.95);
  EXPECT_LT(before, 0.5);  // the policy is far from "always forward": the rules did the work
  // Every cornerstone is still decided by the rule it was made for.
  for (const RdrRule& r : t.rules()) {
    if (r.cornerstone) {
      EXPECT_EQ(t.infer(*r.cornerstone).concluding_rule, r.id) << "rule " << r.id;
    }
  }
  // The distractors never enter a rule: the operator states only what the policy is about.
  for (const RdrRule& r : t.rules())
    for (const RdrCondition& k : r.conditions)
      EXPECT_TRUE(k.name != "ridge_along" && k.name != "gap_front" &&
                  k.name != "unobserved_front" && k.name != "rut_along")
          << "rule " << r.id << ": " << k.toString();
}

TEST(RdrAcquisition, ScriptedOperatorUsingTheEnginesThresholdsStillGeneralises) {
  // The operator names the features but takes the numbers' thresholds from the engine's
  // difference list (midpoints to the cornerstone, or the case's own value under the default
  // rule): steepness limits are then learnt from the cases, so a few held-out cases near
  // 25 deg pitch / 20 deg roll go wrong. Measured 2026-12-17: see the report; we assert >= 95 %.
  std::vector<RdrCase> train, held_out;
  operatorCases(train, held_out);
  RippleDownRules t("go forward");
  int passes = 0, errors = 0, full_reasons = 0;
  operatorTrain(t, train, true, passes, errors, full_reasons);
  if (HasFatalFailure()) return;
  const double train_rate = operatorAgreement(t, train),
               held_out_rate = operatorAgreement(t, held_out);
  std::cout << "engine-threshold operator: " << t.rules().size() << " rules, " << passes
            << " passes, " << full_reasons << " full reasons; agreement: training " << train_rate
            << ", held-out " << held_out_rate << "\n";
  EXPECT_EQ(errors, 0) << "after " << passes << " passes";
  EXPECT_EQ(train_rate, 1.0);
  EXPECT_GE(held_out_rate, 0.95);
  EXPECT_LT(held_out_rate, 1.0);  // the learnt limits are not the policy's exactly
}
