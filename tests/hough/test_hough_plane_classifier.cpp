#include "classifier_fixtures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace pcl_terrain;
using namespace pcl_terrain::test;
namespace syn = pcl_terrain::synthetic;

// ---------------------------------------------------------------- classes on clean geometry
class FloorAtHeight : public ::testing::TestWithParam<std::tuple<float, double>> {};

TEST_P(FloorAtHeight, IsPassableFloorWithTheFloorPlane) {
  const auto [h, res] = GetParam();
  const TerrainClassification r = classifyScene(syn::floorScene(h), h, res);
  ASSERT_EQ(r.status, Status::Ok) << r.error;
  EXPECT_EQ(r.terrain_class, TerrainClass::Floor)
      << "h=" << h << " res=" << res << " seed " << kSeed;
  EXPECT_TRUE(r.passable);
  EXPECT_EQ(r.max_bin, r.floor_bin);
  EXPECT_NEAR(r.plane.d, -h, 0.01);
  EXPECT_NEAR(r.plane.inclination(), 0.0, deg2rad(0.5));
  const pcl::ModelCoefficients c = r.plane.coefficients();  // z + h = 0
  ASSERT_EQ(c.values.size(), 4u);
  EXPECT_NEAR(c.values[2], 1.f, 1e-4f);
  EXPECT_NEAR(c.values[3], h, 0.01f);
  EXPECT_GT(r.floor_hits, r.points / 3);
}

INSTANTIATE_TEST_SUITE_P(Heights, FloorAtHeight,
                         ::testing::Combine(::testing::Values(0.3f, 0.5f, 0.8f),
                                            ::testing::Values(45.0, 15.0, 9.0)));

struct RampCase {
  float angle_deg;  // > 0 rises ahead
  double res_deg;
  bool passable;
};

class RampAhead : public ::testing::TestWithParam<RampCase> {};

TEST_P(RampAhead, IsARampWithItsInclination) {
  const RampCase c = GetParam();
  // The ramp starts under the robot (before the first visible point), so it fills the view.
  const TerrainClassification r =
      classifyScene(syn::rampScene(0.5f, 0.3f, c.angle_deg), 0.5f, c.res_deg);
  ASSERT_EQ(r.status, Status::Ok) << r.error;
  EXPECT_EQ(r.terrain_class, TerrainClass::Ramp) << c.angle_deg << " deg at " << c.res_deg;
  EXPECT_EQ(r.passable, c.passable);
  // The winning bin is the sample nearest the true angle (rising ground = negative rho_x) ...
  EXPECT_NEAR(rad2deg(r.bin_plane.rho_x), -c.angle_deg, 0.5 * c.res_deg);
  // ... and the refined plane recovers the angle itself.
  EXPECT_NEAR(rad2deg(r.inclination), std::abs(c.angle_deg), 0.5);
  EXPECT_NEAR(rad2deg(r.plane.rho_y), 0.0, 0.5);
}

INSTANTIATE_TEST_SUITE_P(Angles, RampAhead,
                         ::testing::Values(RampCase{18.f, 9.0, true}, RampCase{10.f, 9.0, true},
                                           RampCase{-18.f, 9.0, true}, RampCase{-10.f, 9.0, true},
                                           RampCase{30.f, 15.0, true}, RampCase{18.f, 15.0, true},
                                           RampCase{40.f, 15.0, false}));

struct StepCase {
  float height;  // sensor height [m]
  float x0;      // step edge ahead [m]
  float step;    // > 0 plateau, < 0 canyon [m]
  double res_deg;
  TerrainClass expected;
  bool passable;
};

class StepAhead : public ::testing::TestWithParam<StepCase> {};

TEST_P(StepAhead, IsAPlateauOrCanyonWithItsStep) {
  const StepCase c = GetParam();
  const TerrainClassification r =
      classifyScene(syn::stepScene(c.height, c.x0, c.step), c.height, c.res_deg);
  ASSERT_EQ(r.status, Status::Ok) << r.error;
  EXPECT_EQ(r.terrain_class, c.expected) << "step " << c.step << " at " << c.res_deg;
  EXPECT_EQ(r.passable, c.passable);
  EXPECT_NEAR(r.step_height, c.step, 0.02);
  EXPECT_NEAR(r.plane.inclination(), 0.0, deg2rad(1.0));
}

INSTANTIATE_TEST_SUITE_P(
    Steps, StepAhead,
    ::testing::Values(StepCase{0.5f, 0.7f, 0.1f, 9.0, TerrainClass::Plateau, true},
                      StepCase{0.5f, 0.7f, 0.1f, 15.0, TerrainClass::Plateau, true},
                      StepCase{0.8f, 0.9f, 0.3f, 9.0, TerrainClass::Plateau, false},
                      StepCase{0.5f, 0.7f, -0.1f, 9.0, TerrainClass::Canyon, true},
                      StepCase{0.5f, 0.7f, -0.3f, 9.0, TerrainClass::Canyon, false},
                      StepCase{0.5f, 0.7f, -0.3f, 45.0, TerrainClass::Canyon, false}));

TEST(HoughPlaneClassifier, NearWallIsAnObstacle) {
  for (double res : {15.0, 9.0}) {
    const TerrainClassification r = classifyScene(syn::wallScene(0.5f, 0.8f), 0.5f, res);
    ASSERT_EQ(r.status, Status::Ok);
    EXPECT_EQ(r.terrain_class, TerrainClass::Obstacle) << res;
    EXPECT_FALSE(r.passable);
  }
}

TEST(HoughPlaneClassifier, RandomClutterIsAnObstacle) {
  auto cloud = syn::randomCloud(5000, 21, 1.5f).makeShared();
  HoughPlaneClassifier<pcl::PointXYZ> classifier;
  classifier.setInputCloud(cloud);
  TerrainClassification r;
  ASSERT_TRUE(classifier.classify(r));
  EXPECT_EQ(r.terrain_class, TerrainClass::Obstacle);
  EXPECT_FALSE(r.passable);
  EXPECT_GE(r.peak_bins, 7u);  // not peaked: the t_n test is what rejects it
}

// ---------------------------------------------------------------- each branch of Algorithm 3
namespace {
TerrainClassification classifyFloorWith(const DecisionThresholds& t) {
  const syn::SensorSpec s = tofSensor();
  auto cloud = syn::renderHeightField(syn::floorScene(0.5f), s, kSeed, true).makeShared();
  HoughClassifierSettings p = paramsFor(0.5f, 9.0);
  p.thresholds = t;
  HoughPlaneClassifier<pcl::PointXYZ> classifier(p);
  classifier.setInputCloud(cloud);
  TerrainClassification r;
  classifier.classify(r);
  return r;
}
}  // namespace

TEST(DecisionTree, FloorRuleIsStrictlyGreaterThanTh) {
  const TerrainClassification base = classifyFloorWith(DecisionThresholds::paper());
  ASSERT_EQ(base.terrain_class, TerrainClass::Floor);
  DecisionThresholds t;
  // floor_hits == t_h * #PC exactly: rule 1 must not fire; rule 2 then decides type(bin_max) =
  // floor.
  t.t_h = static_cast<double>(base.floor_hits) / static_cast<double>(base.points);
  t.t_p = 1.0;  // and rule 2 cannot fire either
  EXPECT_EQ(classifyFloorWith(t).terrain_class, TerrainClass::Obstacle);
  t.t_h = std::nextafter(t.t_h, 0.0);
  EXPECT_EQ(classifyFloorWith(t).terrain_class, TerrainClass::Floor);
}

TEST(DecisionTree, SecondRuleTypesTheMaxBin) {
  DecisionThresholds t;
  t.t_h = 1.0;  // rule 1 never fires
  const TerrainClassification r = classifyFloorWith(t);
  EXPECT_EQ(r.terrain_class, TerrainClass::Floor);  // horizontal at the floor's distance
  EXPECT_LT(r.peak_bins, 7u);
  EXPECT_GT(r.max_hits, r.points / 5);
}

TEST(DecisionTree, PeakednessTestNeedsFewerThanTnPeaks) {
  DecisionThresholds t;
  t.t_h = 1.0;
  const TerrainClassification probe = classifyFloorWith(t);
  t.t_n = static_cast<int>(probe.peak_bins);  // peaks < t_n is now false
  EXPECT_EQ(classifyFloorWith(t).terrain_class, TerrainClass::Obstacle);
  t.t_n = static_cast<int>(probe.peak_bins) + 1;
  EXPECT_EQ(classifyFloorWith(t).terrain_class, TerrainClass::Floor);
}

TEST(DecisionTree, MaxBinMustExceedTp) {
  DecisionThresholds t;
  t.t_h = 1.0;
  const TerrainClassification probe = classifyFloorWith(t);
  t.t_p = static_cast<double>(probe.max_hits) / static_cast<double>(probe.points);  // equal: not >
  EXPECT_EQ(classifyFloorWith(t).terrain_class, TerrainClass::Obstacle);
  t.t_p = std::nextafter(t.t_p, 0.0);
  EXPECT_EQ(classifyFloorWith(t).terrain_class, TerrainClass::Floor);
}

TEST(DecisionTree, PeakBinsCountBinsStrictlyAboveTmTimesMax) {
  const TerrainClassification r = classifyFloorWith(DecisionThresholds::paper());
  ASSERT_TRUE(r.space);
  const double threshold = 2.0 / 3.0 * r.max_hits;
  std::size_t expected = 0;
  for (std::uint32_t c : r.space->counts()) expected += c > threshold ? 1 : 0;
  EXPECT_EQ(r.peak_bins, expected);
}

TEST(DecisionTree, Presets) {
  const auto paper = HoughClassifierSettings::preset("paper").thresholds;
  EXPECT_DOUBLE_EQ(paper.t_m, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(paper.t_h, 1.0 / 3.0);
  EXPECT_EQ(paper.t_n, 7);
  EXPECT_DOUBLE_EQ(paper.t_p, 0.2);
  const auto planetary = HoughClassifierSettings::preset("planetary").thresholds;
  EXPECT_DOUBLE_EQ(planetary.t_m, 0.667);
  EXPECT_DOUBLE_EQ(planetary.t_h, 0.15);
  EXPECT_EQ(planetary.t_n, 6);
  EXPECT_DOUBLE_EQ(planetary.t_p, 0.125);
  EXPECT_THROW(HoughClassifierSettings::preset("mars"), std::invalid_argument);
}

TEST(DecisionTree, PresetNamesComeFromOneTable) {
  // --preset's check, the eval tables and this message all read enumNameTable(HoughPreset).
  EXPECT_EQ(enumNames<HoughPreset>(), (std::vector<std::string>{"paper", "planetary", "extended"}));
  try {
    HoughClassifierSettings::preset("mars");
    FAIL() << "an unknown preset was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown preset 'mars' (paper, planetary, extended)");
  }
  for (const HoughPreset p : {HoughPreset::Paper, HoughPreset::Planetary, HoughPreset::Extended}) {
    const HoughClassifierSettings by_value = HoughClassifierSettings::preset(p),
                                  by_name = HoughClassifierSettings::preset(toString(p));
    EXPECT_EQ(by_value.thresholds.t_h, by_name.thresholds.t_h) << toString(p);
    EXPECT_EQ(by_value.obstacle_check.enabled, by_name.obstacle_check.enabled) << toString(p);
    EXPECT_EQ(by_value.requirements.min_points, by_name.requirements.min_points) << toString(p);
  }
  EXPECT_TRUE(HoughClassifierSettings::preset(HoughPreset::Extended).obstacle_check.enabled);
  EXPECT_EQ(HoughClassifierSettings::preset(HoughPreset::Planetary).requirements.min_points, 50u);
}

TEST(DecisionTree, PassabilityLimitsAreSettable) {
  const syn::SensorSpec s = tofSensor();
  auto cloud =
      syn::renderHeightField(syn::stepScene(0.5f, 0.7f, 0.1f), s, kSeed, true).makeShared();
  HoughClassifierSettings p = paramsFor(0.5f, 9.0);
  p.limits.max_step = 0.05;
  HoughPlaneClassifier<pcl::PointXYZ> classifier(p);
  classifier.setInputCloud(cloud);
  TerrainClassification r;
  ASSERT_TRUE(classifier.classify(r));
  EXPECT_EQ(r.terrain_class, TerrainClass::Plateau);
  EXPECT_FALSE(r.passable);
}

// ---------------------------------------------------------------- frames, indices, bad data
TEST(HoughPlaneClassifier, PitchLevelsTheCloud) {
  const syn::SensorSpec s = tofSensor();
  auto cloud = syn::renderHeightField(syn::floorScene(0.5f), s, kSeed, true).makeShared();
  HoughClassifierSettings p = paramsFor(0.5f, 9.0);
  p.mount.pitch = 0.0;  // ignore the 20 deg tilt: the floor now looks like a ramp
  HoughPlaneClassifier<pcl::PointXYZ> untilted(p);
  untilted.setInputCloud(cloud);
  TerrainClassification wrong;
  untilted.classify(wrong);
  EXPECT_NE(wrong.terrain_class, TerrainClass::Floor);

  HoughPlaneClassifier<pcl::PointXYZ> tilted(p);
  tilted.setSensorAttitude(deg2rad(20.0), 0.0);
  tilted.setInputCloud(cloud);
  TerrainClassification right;
  tilted.classify(right);
  EXPECT_EQ(right.terrain_class, TerrainClass::Floor);

  // The same through a full transform (its z translation is the sensor height).
  HoughPlaneClassifier<pcl::PointXYZ> transformed(p);
  Eigen::Affine3f T =
      Eigen::Translation3f(0.1f, 0.f, 0.5f) *
      Eigen::AngleAxisf(static_cast<float>(deg2rad(20.0)), Eigen::Vector3f::UnitY());
  transformed.setSensorTransform(T);
  transformed.setInputCloud(cloud);
  TerrainClassification same;
  transformed.classify(same);
  EXPECT_EQ(same.terrain_class, TerrainClass::Floor);
  EXPECT_EQ(same.floor_hits, right.floor_hits);
}

TEST(HoughPlaneClassifier, RollIsLevelledToo) {
  syn::SensorSpec s = tofSensor();
  s.roll_deg = 12.0;
  auto cloud = syn::renderHeightField(syn::floorScene(0.5f), s, kSeed, true).makeShared();
  HoughClassifierSettings p = paramsFor(0.5f, 9.0, s);
  p.mount.roll = deg2rad(12.0);
  HoughPlaneClassifier<pcl::PointXYZ> classifier(p);
  classifier.setInputCloud(cloud);
  TerrainClassification r;
  ASSERT_TRUE(classifier.classify(r));
  EXPECT_EQ(r.terrain_class, TerrainClass::Floor);
  EXPECT_NEAR(r.plane.inclination(), 0.0, deg2rad(0.5));
}

TEST(HoughPlaneClassifier, IndicesRestrictTheVote) {
  const syn::SensorSpec s = tofSensor();
  auto cloud = syn::renderHeightField(syn::floorScene(0.5f), s, kSeed, true).makeShared();
  auto indices = std::make_shared<pcl::Indices>();
  for (int i = 0; i < static_cast<int>(cloud->size()); i += 3)
    if (std::isfinite((*cloud)[i].x)) indices->push_back(i);
  HoughPlaneClassifier<pcl::PointXYZ> classifier(paramsFor(0.5f, 9.0));
  classifier.setInputCloud(cloud);
  classifier.setIndices(indices);
  TerrainClassification r;
  ASSERT_TRUE(classifier.classify(r));
  EXPECT_EQ(r.points, indices->size());
  EXPECT_EQ(r.terrain_class, TerrainClass::Floor);
}

TEST(HoughPlaneClassifier, SameInputSameResult) {
  const TerrainClassification a = classifyScene(syn::clutterScene(0.5f, 4), 0.5f, 9.0);
  const TerrainClassification b = classifyScene(syn::clutterScene(0.5f, 4), 0.5f, 9.0);
  EXPECT_EQ(a.terrain_class, b.terrain_class);
  EXPECT_EQ(a.space->counts(), b.space->counts());
  EXPECT_EQ(a.plane.d, b.plane.d);
}

TEST(HoughPlaneClassifier, ResultKeepsItsSpaceAcrossCalls) {
  const syn::SensorSpec s = tofSensor();
  auto floor = syn::renderHeightField(syn::floorScene(0.5f), s, kSeed, true).makeShared();
  auto wall = syn::renderHeightField(syn::wallScene(0.5f, 0.8f), s, kSeed, true).makeShared();
  HoughPlaneClassifier<pcl::PointXYZ> classifier(paramsFor(0.5f, 9.0));
  classifier.setInputCloud(floor);
  TerrainClassification first, second;
  classifier.classify(first);
  const auto kept = first.space->counts();
  classifier.setInputCloud(wall);
  classifier.classify(second);
  EXPECT_EQ(first.space->counts(), kept);  // the second call did not overwrite the first's space
  EXPECT_NE(second.space->counts(), kept);
}

TEST(HoughPlaneClassifier, InsufficientData) {
  HoughPlaneClassifier<pcl::PointXYZ> classifier;
  TerrainClassification r;
  EXPECT_FALSE(classifier.classify(r));  // no input at all
  EXPECT_EQ(r.status, Status::Error);

  auto empty = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  classifier.setInputCloud(empty);
  EXPECT_FALSE(classifier.classify(r));
  EXPECT_EQ(r.status, Status::InsufficientData);

  const float nan = std::numeric_limits<float>::quiet_NaN();
  auto all_nan =
      std::make_shared<pcl::PointCloud<pcl::PointXYZ>>(176, 144, pcl::PointXYZ(nan, nan, nan));
  classifier.setInputCloud(all_nan);
  EXPECT_FALSE(classifier.classify(r));
  EXPECT_EQ(r.status, Status::InsufficientData);
  EXPECT_EQ(r.points, 0u);

  // 500 valid pixels of 25,344 is 2 %: enough points, too sparse a frame.
  auto sparse = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>(*all_nan);
  for (int i = 0; i < 500; ++i) (*sparse)[i * 50] = pcl::PointXYZ(1.f + 0.01f * i, 0.f, -0.5f);
  classifier.setInputCloud(sparse);
  EXPECT_FALSE(classifier.classify(r));
  EXPECT_EQ(r.status, Status::InsufficientData);
  EXPECT_NE(r.error.find("2% valid pixels"), std::string::npos) << r.error;

  auto few = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (int i = 0; i < 99; ++i) few->push_back(pcl::PointXYZ(1.f, 0.01f * i, -0.5f));
  classifier.setInputCloud(few);
  EXPECT_FALSE(classifier.classify(r));
  EXPECT_NE(r.error.find("99 finite points (need 100)"), std::string::npos) << r.error;
  few->push_back(pcl::PointXYZ(1.f, 1.f, -0.5f));
  EXPECT_TRUE(classifier.classify(r));
}

TEST(HoughPlaneClassifier, RejectsImpossibleParameters) {
  HoughClassifierSettings p;
  p.thresholds.t_m = 1.5;
  EXPECT_THROW(HoughPlaneClassifier<pcl::PointXYZ>{p}, std::invalid_argument);
  p = HoughClassifierSettings();
  p.mount.pitch = deg2rad(95.0);
  EXPECT_THROW(HoughPlaneClassifier<pcl::PointXYZ>{p}, std::invalid_argument);
  HoughPlaneClassifier<pcl::PointXYZ> c;
  EXPECT_THROW(c.setSensorHeight(std::numeric_limits<double>::infinity()), std::invalid_argument);
}

TEST(HoughPlaneClassifier, FloorBinIsCentredOnTheFloorUnlessDisabled) {
  HoughClassifierSettings p;
  p.mount.height = 0.5;  // on a bin edge of the seed's grid
  const HoughSpaceSettings centred = p.effectiveSpace();
  EXPECT_NEAR(centred.d_min, -1.05, 1e-12);
  EXPECT_NEAR(centred.d_max, 1.95, 1e-12);
  p.center_floor_bin = false;
  EXPECT_NEAR(p.effectiveSpace().d_min, -1.0, 1e-12);
  // With the seed's grid the floor's hits split over two bins.
  const syn::SensorSpec s = tofSensor();
  auto cloud = syn::renderHeightField(syn::floorScene(0.5f), s, kSeed, true).makeShared();
  HoughClassifierSettings seed_grid = paramsFor(0.5f, 9.0);
  seed_grid.center_floor_bin = false;
  HoughPlaneClassifier<pcl::PointXYZ> classifier(seed_grid);
  classifier.setInputCloud(cloud);
  TerrainClassification r;
  classifier.classify(r);
  EXPECT_LT(r.floor_hits, 0.75 * r.points);
  EXPECT_GT(r.floor_hits, 0.25 * r.points);
}
