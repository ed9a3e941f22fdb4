// The departures from seed 000's Algorithm 3 (the "extended" preset): the obstacle check and ramps
// typed by the refined plane. Each test shows a frame where the seed's tree and the extension
// differ.
#include "classifier_fixtures.h"

#include <pcl_terrain/hough/hough_decision.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace pcl_terrain;
using namespace pcl_terrain::test;
namespace syn = pcl_terrain::synthetic;

namespace extensions_test {

constexpr float kHeight = 0.5f;  // sensor height [m]

// Floor with a box of box_height [m] standing on it, x in [x0, x0 + 0.8] m, |y| < half_width m.
syn::HeightField boxOnFloor(float box_height, float x0, float half_width) {
  return [=](float x, float y) {
    return (x >= x0 && x <= x0 + 0.8f && std::abs(y) < half_width) ? -kHeight + box_height
                                                                   : -kHeight;
  };
}

TerrainClassification classifyWith(const syn::HeightField& scene, const std::string& preset,
                                   double resolution_deg, const ObstacleCheck* check = nullptr) {
  const syn::SensorSpec s = tofSensor();
  auto cloud = syn::renderHeightField(scene, s, kSeed, /*sensor_frame=*/true).makeShared();
  HoughClassifierSettings p = HoughClassifierSettings::preset(preset);
  p.space.angular_resolution = deg2rad(resolution_deg);
  p.mount.height = kHeight;
  p.mount.pitch = deg2rad(s.pitch_deg);
  HoughPlaneClassifier<pcl::PointXYZ> classifier(p);
  if (check) classifier.setObstacleCheck(*check);
  classifier.setInputCloud(cloud);
  TerrainClassification r;
  classifier.classify(r);
  return r;
}

// The oracle: in the rendered robot-frame cloud, the share of points within reach [m] that stand
// more than height [m] above the floor (the box top and front face; nothing lies below the floor).
double shareAboveFloor(const syn::HeightField& scene, double reach, double height) {
  const auto cloud = syn::renderHeightField(scene, tofSensor(), kSeed, /*sensor_frame=*/false);
  std::size_t near = 0, above = 0;
  for (const auto& p : cloud) {
    if (!std::isfinite(p.x) || std::hypot(p.x, p.y) > reach) continue;
    ++near;
    above += p.z > -kHeight + height;
  }
  return near ? static_cast<double>(above) / static_cast<double>(near) : 0.0;
}

}  // namespace extensions_test

using namespace extensions_test;

TEST(ObstacleCheck, BoxOnTheFloorIsFloorForThePaperAndObstacleForTheCheck) {
  const syn::HeightField scene = boxOnFloor(0.6f, 1.4f, 0.6f);
  const ObstacleCheck extended_check = HoughClassifierSettings::preset("extended").obstacle_check;
  const double expected_share =
      shareAboveFloor(scene, extended_check.look_ahead, extended_check.min_height);
  ASSERT_GT(expected_share, 0.3) << "the box must cover a good part of the view, seed " << kSeed;
  for (double res : {45.0, 9.0}) {
    const TerrainClassification paper = classifyWith(scene, "paper", res);
    ASSERT_EQ(paper.status, Status::Ok) << paper.error;
    // Precondition: the floor still holds more than t_h = 1/3, so Algorithm 3 stops at floor.
    EXPECT_GT(paper.floor_hits, paper.points / 3) << res;
    EXPECT_EQ(paper.terrain_class, TerrainClass::Floor) << res;
    EXPECT_DOUBLE_EQ(paper.off_plane_share, 0.0);  // the check does not run in the paper preset
    const TerrainClassification ext = classifyWith(scene, "extended", res);
    EXPECT_EQ(ext.terrain_class, TerrainClass::Obstacle) << res;
    EXPECT_FALSE(ext.passable);
    EXPECT_TRUE(ext.obstacle_by_check);
    // Sampled every few points: within 2 points of percentage of the full count.
    EXPECT_NEAR(ext.off_plane_share, expected_share, 0.02) << res;
  }
}

TEST(ObstacleCheck, ABoxLowerThanTheCheckHeightStaysFloor) {
  // 5 cm, under the extended check's 0.1 m.
  const TerrainClassification r = classifyWith(boxOnFloor(0.05f, 1.4f, 0.6f), "extended", 9.0);
  ASSERT_EQ(r.status, Status::Ok) << r.error;
  EXPECT_EQ(r.terrain_class, TerrainClass::Floor);
  EXPECT_TRUE(r.passable);
  EXPECT_FALSE(r.obstacle_by_check);
  EXPECT_LT(r.off_plane_share, 0.01);  // noise (1 cm at 1 m) on a 5 cm box top rarely reaches 0.1 m
}

TEST(ObstacleCheck, PointsBeyondTheLookAheadDoNotCount) {
  const syn::HeightField scene = boxOnFloor(0.6f, 1.4f, 0.6f);
  ObstacleCheck check = HoughClassifierSettings::preset("extended").obstacle_check;
  check.look_ahead = 1.3;  // ends before the box (1.4 m ahead)
  const TerrainClassification near = classifyWith(scene, "extended", 9.0, &check);
  EXPECT_EQ(near.terrain_class, TerrainClass::Floor);
  EXPECT_DOUBLE_EQ(near.off_plane_share, 0.0);
  check.look_ahead = 4.0;
  check.max_share = 0.95;  // the box is there, but the share threshold is not reached
  const TerrainClassification lenient = classifyWith(scene, "extended", 9.0, &check);
  EXPECT_EQ(lenient.terrain_class, TerrainClass::Floor);
  EXPECT_GT(lenient.off_plane_share, 0.25);
}

TEST(ObstacleCheck, TerrainPlanesAreNotObstacles) {
  // Plateau and canyon 0.3 m (beyond the step limit): their points lie on the winning plane.
  for (float step : {0.3f, -0.3f}) {
    const TerrainClassification r =
        classifyWith(syn::stepScene(kHeight, 0.7f, step), "extended", 9.0);
    ASSERT_EQ(r.status, Status::Ok) << r.error;
    EXPECT_EQ(r.terrain_class, step > 0 ? TerrainClass::Plateau : TerrainClass::Canyon) << step;
    EXPECT_LT(r.off_plane_share, 0.02) << step;
  }
  // A ramp rising 18 deg from 0.3 m ahead: every point is on the ramp or on the floor.
  const TerrainClassification ramp =
      classifyWith(syn::rampScene(kHeight, 0.3f, 18.f), "extended", 9.0);
  EXPECT_EQ(ramp.terrain_class, TerrainClass::Ramp);
  EXPECT_LT(ramp.off_plane_share, 0.02);
}

TEST(ObstacleCheck, VerdictFiresOnlyAboveTheShareAndNeverUndoesAnObstacle) {
  TerrainClassification r;
  r.terrain_class = TerrainClass::Floor;
  r.passable = true;
  r.off_plane_share = 0.25;
  EXPECT_FALSE(applyObstacleCheck(r, 0.25));  // strictly more than the share
  EXPECT_EQ(r.terrain_class, TerrainClass::Floor);
  EXPECT_TRUE(applyObstacleCheck(r, 0.2));
  EXPECT_EQ(r.terrain_class, TerrainClass::Obstacle);
  EXPECT_FALSE(r.passable);
  EXPECT_TRUE(r.obstacle_by_check);
  TerrainClassification o;
  o.terrain_class = TerrainClass::Obstacle;
  o.off_plane_share = 0.9;
  EXPECT_FALSE(applyObstacleCheck(o, 0.1));
  EXPECT_FALSE(o.obstacle_by_check);
}

TEST(ObstacleCheck, RejectsImpossibleSettings) {
  HoughPlaneClassifier<pcl::PointXYZ> classifier;
  ObstacleCheck bad;
  bad.look_ahead = 0.0;
  EXPECT_THROW(classifier.setObstacleCheck(bad), std::invalid_argument);
  bad = ObstacleCheck{};
  bad.max_share = 1.5;
  EXPECT_THROW(classifier.setObstacleCheck(bad), std::invalid_argument);
  bad = ObstacleCheck{};
  bad.min_height = -0.1;
  EXPECT_THROW(classifier.setObstacleCheck(bad), std::invalid_argument);
  EXPECT_THROW(classifier.setRampFromRefinedPlane(true, deg2rad(95.0)), std::invalid_argument);
  EXPECT_FALSE(classifier.getObstacleCheck().enabled);  // a rejected setting changes nothing
}

TEST(ObstacleCheck, SettersKeepAFullSensorTransform) {
  HoughPlaneClassifier<pcl::PointXYZ> classifier;
  Eigen::Affine3f robot_from_sensor = Eigen::Affine3f::Identity();
  robot_from_sensor.rotate(Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitY()));
  robot_from_sensor.translation().z() = 0.7f;
  classifier.setSensorTransform(robot_from_sensor);
  ObstacleCheck check;
  check.enabled = true;
  classifier.setObstacleCheck(check);
  classifier.setRampFromRefinedPlane(true);
  EXPECT_TRUE(classifier.getVotingTransform().linear().isApprox(robot_from_sensor.rotation()));
  EXPECT_TRUE(classifier.getObstacleCheck().enabled);
  EXPECT_TRUE(classifier.getRampFromRefinedPlane());
  EXPECT_NEAR(classifier.getParameters().mount.height, 0.7, 1e-6);
}

TEST(RampFromRefinedPlane, A20DegreeRampAt45DegreesIsARamp) {
  // At 45 deg the space samples rho_x at -45 and 0 only: the 20 deg ramp wins a horizontal bin.
  const syn::HeightField scene = syn::rampScene(kHeight, 0.3f, 20.f);
  const TerrainClassification paper = classifyWith(scene, "paper", 45.0);
  ASSERT_EQ(paper.status, Status::Ok) << paper.error;
  EXPECT_NE(paper.terrain_class, TerrainClass::Ramp);
  EXPECT_NEAR(rad2deg(paper.bin_plane.rho_x), 0.0, 1e-9);  // a horizontal bin decided
  const TerrainClassification ext = classifyWith(scene, "extended", 45.0);
  EXPECT_EQ(ext.terrain_class, TerrainClass::Ramp);
  EXPECT_TRUE(ext.passable);
  EXPECT_NEAR(rad2deg(ext.inclination), 20.0, 1.0);
}

TEST(RampFromRefinedPlane, FloorsAndStepsKeepTheirClassAt45Degrees) {
  EXPECT_EQ(classifyWith(syn::floorScene(kHeight), "extended", 45.0).terrain_class,
            TerrainClass::Floor);
  EXPECT_EQ(classifyWith(syn::stepScene(kHeight, 0.7f, -0.3f), "extended", 45.0).terrain_class,
            TerrainClass::Canyon);
  // A 40 deg ramp is never passable (> 35 deg) whichever bin wins.
  EXPECT_FALSE(classifyWith(syn::rampScene(kHeight, 0.3f, 40.f), "extended", 45.0).passable);
}

namespace extensions_test {

// Paper constants at resolution_deg with the test sensor's mount; the caller switches departures
// on.
HoughClassifierSettings paperAt(double resolution_deg) {
  HoughClassifierSettings p = HoughClassifierSettings::preset("paper");
  p.space.angular_resolution = deg2rad(resolution_deg);
  p.mount.height = kHeight;
  p.mount.pitch = deg2rad(tofSensor().pitch_deg);
  return p;
}

TerrainClassification classifyWithParams(const syn::HeightField& scene,
                                         const HoughClassifierSettings& p) {
  auto cloud =
      syn::renderHeightField(scene, tofSensor(), kSeed, /*sensor_frame=*/true).makeShared();
  HoughPlaneClassifier<pcl::PointXYZ> classifier(p);
  classifier.setInputCloud(cloud);
  TerrainClassification r;
  classifier.classify(r);
  return r;
}

// The oracle for max_range: rendered robot-frame points within reach [m] horizontally.
std::size_t pointsWithin(const syn::HeightField& scene, double reach) {
  const auto cloud = syn::renderHeightField(scene, tofSensor(), kSeed, /*sensor_frame=*/false);
  std::size_t n = 0;
  for (const auto& p : cloud) n += std::isfinite(p.x) && std::hypot(p.x, p.y) <= reach;
  return n;
}

}  // namespace extensions_test

TEST(ExtendedPreset, PaperAndPlanetaryKeepTheSeedsTreeExactly) {
  for (const char* name : {"paper", "planetary"}) {
    const HoughClassifierSettings p = HoughClassifierSettings::preset(name);
    EXPECT_FALSE(p.obstacle_check.enabled) << name;
    EXPECT_FALSE(p.ramp_from_refined_plane) << name;
    EXPECT_DOUBLE_EQ(p.max_range, 0.0) << name;
    EXPECT_FALSE(p.floor_must_lead) << name;
    EXPECT_DOUBLE_EQ(p.dominant_share, 0.0) << name;
  }
  const HoughClassifierSettings e = HoughClassifierSettings::preset("extended");
  EXPECT_TRUE(e.obstacle_check.enabled);
  EXPECT_TRUE(e.ramp_from_refined_plane);
  EXPECT_DOUBLE_EQ(e.max_range, 4.0);
  EXPECT_TRUE(e.floor_must_lead);
  EXPECT_DOUBLE_EQ(e.dominant_share, 0.4);
  EXPECT_DOUBLE_EQ(e.obstacle_check.min_height, 0.1);
  EXPECT_DOUBLE_EQ(e.obstacle_check.max_share, 0.2);
  EXPECT_DOUBLE_EQ(e.obstacle_check.max_terrain_rms, 0.03);
  // The extended preset keeps the paper's thresholds: only the departures differ.
  EXPECT_DOUBLE_EQ(e.thresholds.t_h, 1.0 / 3.0);
  EXPECT_EQ(e.thresholds.t_n, 7);
}

TEST(ExtendedPreset, AddExtensionsGivesAnyPresetTheDeparturesAndKeepsItsThresholds) {
  HoughClassifierSettings planetary = HoughClassifierSettings::preset("planetary");
  const DecisionThresholds seed001 = planetary.thresholds;
  planetary.mount.height = 0.45;
  planetary.addExtensions();
  const HoughClassifierSettings e = HoughClassifierSettings::preset("extended");
  EXPECT_TRUE(planetary.obstacle_check.enabled);
  EXPECT_TRUE(planetary.ramp_from_refined_plane);
  EXPECT_TRUE(planetary.floor_must_lead);
  EXPECT_DOUBLE_EQ(planetary.max_range, e.max_range);
  EXPECT_DOUBLE_EQ(planetary.dominant_share, e.dominant_share);
  EXPECT_DOUBLE_EQ(planetary.obstacle_check.min_height, e.obstacle_check.min_height);
  EXPECT_DOUBLE_EQ(planetary.obstacle_check.max_share, e.obstacle_check.max_share);
  EXPECT_DOUBLE_EQ(planetary.obstacle_check.max_terrain_rms, e.obstacle_check.max_terrain_rms);
  // Seed 001's constants, its point minimum and the mount stay: only the departures are added.
  EXPECT_DOUBLE_EQ(planetary.thresholds.t_m, seed001.t_m);
  EXPECT_DOUBLE_EQ(planetary.thresholds.t_h, seed001.t_h);
  EXPECT_EQ(planetary.thresholds.t_n, seed001.t_n);
  EXPECT_NE(planetary.thresholds.t_h, e.thresholds.t_h);
  EXPECT_EQ(planetary.requirements.min_points, 50u);
  EXPECT_DOUBLE_EQ(planetary.mount.height, 0.45);
}

TEST(MaxRange, OnlyPointsWithinTheRangeVote) {
  // Floor with a 3 m wall at 5 m: beyond 4 m nothing votes.
  const syn::HeightField scene = syn::wallScene(kHeight, 5.0f);
  HoughClassifierSettings p = paperAt(9.0);
  const TerrainClassification all = classifyWithParams(scene, p);
  p.max_range = 4.0;
  const TerrainClassification near = classifyWithParams(scene, p);
  ASSERT_EQ(near.status, Status::Ok) << near.error;
  const std::size_t expected = pointsWithin(scene, 4.0);
  ASSERT_LT(expected, all.points) << "the wall must lie partly beyond 4 m, seed " << kSeed;
  // Levelling in float vs the renderer's robot frame: a point or two may fall either side of 4 m.
  EXPECT_NEAR(static_cast<double>(near.points), static_cast<double>(expected), 2.0);
  EXPECT_EQ(near.terrain_class, TerrainClass::Floor);
}

TEST(MaxRange, FewPointsInRangeStillPassTheValidPixelTest) {
  // 1 m range: few of the frame's pixels vote, but the sensor saw a valid frame (all pixels
  // finite).
  HoughClassifierSettings p = paperAt(9.0);
  p.max_range = 1.0;
  p.requirements.min_valid_fraction = 0.5;
  const std::size_t expected = pointsWithin(syn::floorScene(kHeight), 1.0);
  ASSERT_LT(static_cast<double>(expected), 0.5 * 176 * 144)
      << "precondition: under half the pixels within 1 m";
  const TerrainClassification r = classifyWithParams(syn::floorScene(kHeight), p);
  ASSERT_EQ(r.status, Status::Ok) << r.error;
  EXPECT_NEAR(static_cast<double>(r.points), static_cast<double>(expected), 2.0);
  EXPECT_EQ(r.terrain_class, TerrainClass::Floor);
}

TEST(FloorMustLead, ARampCoveringMostOfTheViewIsARampNotFloor) {
  // An 18 deg ramp from 1.0-1.1 m: the robot's floor still holds more than t_h = 1/3 of the points,
  // but the ramp's bin holds more. The paper's floor test fires first; floor_must_lead types
  // bin_max.
  int checked = 0;
  for (float x0 : {1.0f, 1.05f, 1.1f}) {
    const syn::HeightField scene = syn::rampScene(kHeight, x0, 18.f);
    HoughClassifierSettings p = paperAt(9.0);
    const TerrainClassification paper = classifyWithParams(scene, p);
    ASSERT_EQ(paper.status, Status::Ok) << paper.error;
    if (!(paper.floor_hits > paper.points / 3 && paper.max_hits > paper.floor_hits))
      continue;  // not this case
    ++checked;
    EXPECT_EQ(paper.terrain_class, TerrainClass::Floor) << x0;
    p.floor_must_lead = true;
    const TerrainClassification led = classifyWithParams(scene, p);
    EXPECT_NE(led.terrain_class, TerrainClass::Floor) << x0;
    // With the dominant-share rule as in the extended preset, bin_max is typed: the ramp.
    p.dominant_share = 0.4;
    const TerrainClassification typed = classifyWithParams(scene, p);
    EXPECT_EQ(typed.terrain_class, TerrainClass::Ramp) << x0;
    EXPECT_NEAR(rad2deg(typed.inclination), 18.0, 1.5) << x0;
    EXPECT_TRUE(typed.passable) << x0;
  }
  EXPECT_GE(checked, 1) << "no ramp start gave floor > 1/3 with a larger ramp bin, seed " << kSeed;
}

TEST(FloorMustLead, APlainFloorStaysFloor) {
  HoughClassifierSettings p = paperAt(9.0);
  p.floor_must_lead = true;
  const TerrainClassification r = classifyWithParams(syn::floorScene(kHeight), p);
  ASSERT_EQ(r.status, Status::Ok) << r.error;
  EXPECT_EQ(r.max_hits, r.floor_hits);  // the floor bin is bin_max
  EXPECT_EQ(r.terrain_class, TerrainClass::Floor);
}

TEST(DominantShare, ADominantBinIsOnePlaneWhateverThePeakCount) {
  // t_n = 1 makes the seed's peak test fail always (bin_max itself is a peak): obstacle. A bin_max
  // holding more than the dominant share is one plane: the ramp.
  const syn::HeightField scene = syn::rampScene(kHeight, 0.3f, 18.f);
  HoughClassifierSettings p = paperAt(9.0);
  p.thresholds.t_n = 1;
  const TerrainClassification seed_rule = classifyWithParams(scene, p);
  ASSERT_EQ(seed_rule.status, Status::Ok) << seed_rule.error;
  ASSERT_GT(seed_rule.max_hits, 0.4 * static_cast<double>(seed_rule.points))
      << "precondition: a dominant ramp bin";
  EXPECT_EQ(seed_rule.terrain_class, TerrainClass::Obstacle);
  p.dominant_share = 0.4;
  const TerrainClassification dominant = classifyWithParams(scene, p);
  EXPECT_EQ(dominant.terrain_class, TerrainClass::Ramp);
  p.dominant_share = 1.0;  // no bin holds more than every point: the seed's verdict again
  EXPECT_EQ(classifyWithParams(scene, p).terrain_class, TerrainClass::Obstacle);
}

TEST(ExtendedPreset, RejectsImpossibleDepartures) {
  HoughClassifierSettings p = HoughClassifierSettings::preset("extended");
  p.dominant_share = 1.5;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = HoughClassifierSettings::preset("extended");
  p.max_range = -1.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p.max_range = std::numeric_limits<double>::infinity();
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

TEST(ObstacleCheck, ACurbTopBeyondTheFloorIsTerrainNotAnObstacle) {
  // A 0.15 m curb (passable) from 1.2 m at 45 deg, check height 0.1 m: the floor wins the tree and
  // the curb top stands 0.15 m off it. Without the plane test those points make an obstacle; they
  // fit one horizontal plane (noise 1 cm at 1 m), so with it they are terrain.
  const syn::HeightField scene = syn::stepScene(kHeight, 1.2f, 0.15f);
  HoughClassifierSettings p = paperAt(45.0);
  p.obstacle_check.enabled = true;
  p.obstacle_check.min_height = 0.1;
  const TerrainClassification plain = classifyWithParams(scene, p);
  ASSERT_EQ(plain.status, Status::Ok) << plain.error;
  ASSERT_GT(plain.off_plane_share, p.obstacle_check.max_share)
      << "precondition: the curb top counts, seed " << kSeed;
  EXPECT_EQ(plain.terrain_class, TerrainClass::Obstacle);
  EXPECT_TRUE(plain.obstacle_by_check);
  EXPECT_FALSE(plain.off_plane_is_terrain);  // the plane test is off (rms 0)
  p.obstacle_check.max_terrain_rms = 0.03;
  const TerrainClassification tested = classifyWithParams(scene, p);
  EXPECT_TRUE(tested.off_plane_is_terrain);
  EXPECT_FALSE(tested.obstacle_by_check);
  EXPECT_NE(tested.terrain_class, TerrainClass::Obstacle);
  EXPECT_TRUE(tested.passable);
  EXPECT_NEAR(tested.off_plane_share, plain.off_plane_share, 1e-12);  // the share is measured alike
}

TEST(ObstacleCheck, AWallIsNoTerrainPlaneEvenIfFlat) {
  // A wall at 1.5 m: its points fit one plane perfectly, but vertical, steeper than the 35 deg
  // limit.
  HoughClassifierSettings p = paperAt(9.0);
  p.obstacle_check.enabled = true;
  p.obstacle_check.max_terrain_rms = 0.03;
  const TerrainClassification r = classifyWithParams(syn::wallScene(kHeight, 1.5f), p);
  ASSERT_EQ(r.status, Status::Ok) << r.error;
  EXPECT_FALSE(r.off_plane_is_terrain);
  EXPECT_EQ(r.terrain_class, TerrainClass::Obstacle);
  EXPECT_FALSE(r.passable);
}

TEST(ObstacleCheck, VerdictRespectsATerrainPlane) {
  TerrainClassification r;
  r.terrain_class = TerrainClass::Floor;
  r.passable = true;
  r.off_plane_share = 0.9;
  r.off_plane_is_terrain = true;
  EXPECT_FALSE(applyObstacleCheck(r, 0.1));
  EXPECT_EQ(r.terrain_class, TerrainClass::Floor);
  EXPECT_TRUE(r.passable);
}
