#include <pcl_terrain/driving/driving_errors.h>
#include <pcl_terrain/driving/rdr_case.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace pcl_terrain;

TEST(RdrCondition, FeatureTestsTreatUnlistedFeaturesAsAbsent) {
  RdrCase c;
  c.features = {{"obstacle_front", true}, {"hole_front", false}};
  EXPECT_TRUE(RdrCondition::present("obstacle_front").holds(c));
  EXPECT_FALSE(RdrCondition::present("hole_front").holds(c));
  EXPECT_FALSE(RdrCondition::present("never_listed").holds(c));
  EXPECT_TRUE(RdrCondition::absent("hole_front").holds(c));
  EXPECT_TRUE(RdrCondition::absent("never_listed").holds(c));
  EXPECT_FALSE(RdrCondition::absent("obstacle_front").holds(c));
}

TEST(RdrCondition, NumberTestsCompareStrictlyOrNotAndFailOnUnknownNumbers) {
  RdrCase c;
  c.numbers = {{"pitch_deg", 20.0}, {"roll_deg", std::nan("")}};
  EXPECT_FALSE(RdrCondition::number("pitch_deg", RdrOp::Greater, 20.0).holds(c));
  EXPECT_TRUE(RdrCondition::number("pitch_deg", RdrOp::GreaterEqual, 20.0).holds(c));
  EXPECT_FALSE(RdrCondition::number("pitch_deg", RdrOp::Less, 20.0).holds(c));
  EXPECT_TRUE(RdrCondition::number("pitch_deg", RdrOp::LessEqual, 20.0).holds(c));
  EXPECT_TRUE(RdrCondition::number("pitch_deg", RdrOp::Greater, 19.5).holds(c));
  // Unknown (missing or NaN) numbers: neither a test nor its opposite holds.
  EXPECT_FALSE(RdrCondition::number("yaw_deg", RdrOp::Less, 1e9).holds(c));
  EXPECT_FALSE(RdrCondition::number("yaw_deg", RdrOp::GreaterEqual, -1e9).holds(c));
  EXPECT_FALSE(RdrCondition::number("roll_deg", RdrOp::Less, 1e9).holds(c));
  EXPECT_FALSE(RdrCondition::number("roll_deg", RdrOp::GreaterEqual, -1e9).holds(c));
}

TEST(RdrCondition, ReadableFormsAndOperatorSymbols) {
  EXPECT_EQ(RdrCondition::present("obstacle_front").toString(), "obstacle_front");
  EXPECT_EQ(RdrCondition::absent("obstacle_left").toString(), "not obstacle_left");
  EXPECT_EQ(RdrCondition::number("pitch_deg", RdrOp::GreaterEqual, 12.5).toString(),
            "pitch_deg >= 12.5");
  EXPECT_EQ(conditionsToString({}), "true");
  EXPECT_EQ(conditionsToString(
                {RdrCondition::present("a"), RdrCondition::number("roll_deg", RdrOp::Less, -3)}),
            "a AND roll_deg < -3");
  for (const RdrOp op : {RdrOp::Less, RdrOp::LessEqual, RdrOp::Greater, RdrOp::GreaterEqual})
    EXPECT_EQ(rdrOpFromSymbol(rdrOpSymbol(op)), op);
  EXPECT_THROW(rdrOpFromSymbol("=="), std::invalid_argument);
  EXPECT_THROW(rdrOpSymbol(RdrOp::Present), std::invalid_argument);
}

TEST(RdrVocabulary, RejectsUnknownNamesByNameAndChecksNothingWhenEmpty) {
  RdrVocabulary v;
  EXPECT_NO_THROW(v.check(RdrCondition::present("anything")));
  v.features = {"hole_front", "obstacle_front"};
  v.numbers = {"pitch_deg"};
  EXPECT_NO_THROW(v.check(RdrCondition::absent("hole_front")));
  EXPECT_NO_THROW(v.check(RdrCondition::number("pitch_deg", RdrOp::Less, 3)));
  try {
    v.check(RdrCondition::present("obstacel_front"), "rule 4: ");
    FAIL() << "expected UnknownFeatureError";
  } catch (const UnknownFeatureError& e) {
    EXPECT_STREQ(e.what(),
                 "rule 4: unknown feature 'obstacel_front' (known: hole_front, obstacle_front)");
  }
  // A feature name used as a number is unknown as a number.
  try {
    v.check(RdrCondition::number("hole_front", RdrOp::Greater, 0));
    FAIL() << "expected UnknownFeatureError";
  } catch (const UnknownFeatureError& e) {
    EXPECT_STREQ(e.what(), "unknown number 'hole_front' (known: pitch_deg)");
  }
}
