// HoughGroundSegmentation on synthetic 360-degree lidar64 scans with known ground: per-point F1 per
// scene, cell classes, a tilted sensor whose attitude is not given, the FilterIndices interface,
// label order, re-centring of georeferenced coordinates, no-returns at the origin and priors.
#include <pcl_terrain/ground/ground_segmenter.h>
#include <pcl_terrain/ground/hough_ground_segmentation.h>
#include <pcl_terrain/sim/label.h>

#include "ground_scenes.h"
#include "support/filter_indices_contract.h"
#include "support/ground_scoring.h"

#include <pcl/common/point_tests.h>

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <array>
#include <cmath>
#include <map>
#include <random>

using namespace pcl_terrain;
using namespace pcl_terrain::test;

namespace {
constexpr double kHeight = 1.73;  // the sensor above the ground [m], as on KITTI's car

GroundSegmentationSettings lidarSettings() {
  GroundSegmentationSettings s;
  s.mount.height = kHeight;
  return s;
}

// Per-point scores against the simulator's truth (points without return are not scored).
GroundScore score(const LabelledScan& scan, const pcl::PointCloud<pcl::PointXYZL>& labels) {
  GroundScore s;
  for (std::size_t i = 0; i < scan.truth.size(); ++i) {
    if (scan.truth[i] == 255) continue;
    const bool g = scan.truth[i] == 1, p = labels[i].label == 1;
    s.tp += g && p;
    s.fp += !g && p;
    s.fn += g && !p;
    s.tn += !g && !p;
  }
  return s;
}

struct Segmented {
  pcl::PointCloud<pcl::PointXYZL> labels;
  GroundSegmentationResult result;
  TraversabilityGrid grid;
};

Segmented segment(const LabelledScan& scan,
                  const GroundSegmentationSettings& settings = lidarSettings()) {
  HoughGroundSegmentation<pcl::PointXYZ> seg(settings);
  seg.setInputCloud(scan.cloud);
  Segmented out;
  seg.segment(out.labels, out.result);
  out.grid = seg.getGrid();
  return out;
}

const LabelledScan& scanOf(GroundScene scene, std::uint64_t seed = 101) {
  static std::map<std::pair<int, std::uint64_t>, LabelledScan> cache;
  const auto key = std::make_pair(static_cast<int>(scene), seed);
  auto it = cache.find(key);
  if (it == cache.end())
    it = cache
             .emplace(key,
                      renderScan(makeGroundScene(scene, seed), lidar64(), kHeight, 0.0, 0.0, seed))
             .first;
  return it->second;
}

}  // namespace

struct SceneCase {
  GroundScene scene;
  double min_f1;  // stated tolerance per scene
};
void PrintTo(const SceneCase& c, std::ostream* os) {
  *os << toString(c.scene);
}

class GroundSyntheticScene : public ::testing::TestWithParam<SceneCase> {};

TEST_P(GroundSyntheticScene, PerPointF1) {
  const SceneCase c = GetParam();
  const LabelledScan& scan = scanOf(c.scene);
  const Segmented s = segment(scan);
  ASSERT_EQ(s.result.status, Status::Ok) << s.result.error;
  const GroundScore sc = score(scan, s.labels);
  std::cout << "[ ground ] " << toString(c.scene) << ": " << sc.text() << " ("
            << s.result.voted_points << " points, " << s.result.time_ms << " ms)\n";
  EXPECT_GE(sc.f1(), c.min_f1) << toString(c.scene) << " seed 101";
}

INSTANTIATE_TEST_SUITE_P(
    Lidar64, GroundSyntheticScene,
    ::testing::Values(SceneCase{GroundScene::Flat, 0.99}, SceneCase{GroundScene::Slope, 0.99},
                      SceneCase{GroundScene::CrownedRoad, 0.99}, SceneCase{GroundScene::Ramp, 0.99},
                      SceneCase{GroundScene::Walls, 0.99}, SceneCase{GroundScene::Cars, 0.99},
                      SceneCase{GroundScene::Vegetation, 0.98},
                      SceneCase{GroundScene::NegativeStep, 0.99},
                      SceneCase{GroundScene::Street, 0.98}),
    [](const auto& info) { return toString(info.param.scene); });

namespace {
// The cell of a robot-frame position, which must exist and hold points.
const GroundCell& cellAt(const TraversabilityGrid& grid, double x, double y) {
  const std::uint32_t c = grid.cellAt(x, y);
  EXPECT_NE(c, PolarZoneLayout::kNoCell) << "(" << x << ", " << y << ")";
  static const GroundCell none;
  return c == PolarZoneLayout::kNoCell ? none : grid.cells[c];
}
}  // namespace

TEST(GroundCells, FlatGroundIsPassableFloorAtZero) {
  const Segmented s = segment(scanOf(GroundScene::Flat));
  std::size_t floor = 0, observed = 0;
  for (std::uint32_t c = 0; c < s.grid.cells.size(); ++c) {
    const GroundCell& g = s.grid.cells[c];
    if (g.points < 5 || s.grid.cellCentre(c).head<2>().norm() > 30.0) continue;
    ++observed;
    floor += g.cell_class == GroundCellClass::Floor && g.passable;
    EXPECT_NEAR(s.grid.cellCentre(c).z(), 0.0, 0.03)
        << "cell " << c;  // robot frame: the ground at z = 0
  }
  ASSERT_GT(observed, 200u);
  EXPECT_EQ(floor, observed);
  EXPECT_NEAR(s.result.sensor_height, kHeight, 0.03);
}

TEST(GroundCells, HillIsAPassableRampOfItsIncline) {
  const Segmented s = segment(scanOf(GroundScene::Slope));
  for (const double x : {18.0, 24.0, 30.0}) {  // the top beam (+2 deg) meets the hill at 32 m
    for (const double y : {-6.0, 0.0, 6.0}) {
      const GroundCell& g = cellAt(s.grid, x, y);
      EXPECT_EQ(g.cell_class, GroundCellClass::Ramp) << x << ", " << y;
      EXPECT_NEAR(rad2deg(g.incline), 8.0, 1.0) << x << ", " << y;
      EXPECT_TRUE(g.passable);
    }
  }
}

TEST(GroundCells, RampIsFollowedUpToItsPlateau) {
  const Segmented s = segment(scanOf(GroundScene::Ramp));
  for (const double x : {11.0, 13.0}) {
    const GroundCell& g = cellAt(s.grid, x, 0.0);
    EXPECT_TRUE(g.observed) << x;
    EXPECT_NEAR(rad2deg(g.incline), 10.0, 2.0) << x;
    EXPECT_TRUE(g.passable) << x;
  }
  // The plateau's points are ground at 0.87 m.
  const LabelledScan& scan = scanOf(GroundScene::Ramp);
  std::size_t plateau = 0, labelled = 0;
  for (std::size_t i = 0; i < scan.truth.size(); ++i) {
    const auto& p = (*scan.cloud)[i];
    if (scan.truth[i] != 1 || !(p.x > 16.f)) continue;
    ++plateau;
    labelled += s.labels[i].label == 1;
  }
  ASSERT_GT(plateau, 100u);
  EXPECT_GE(labelled, 0.98 * plateau);
}

TEST(GroundCells, CurbIsAPassableStepBetweenTwoDrivablePlanes) {
  const Segmented s = segment(scanOf(GroundScene::CrownedRoad));
  // The sidewalks lie 0.15 m above the road's edges, 0.03 m above its crown; both are ground. The
  // robot frame's z = 0 is the seed plane, a fit to the crown, the sidewalks and the verge around
  // the sensor, within 0.1 m of the crown the robot stands on.
  const double crown = s.grid.cellCentre(s.grid.cellAt(12.0, 0.0)).z();
  EXPECT_NEAR(crown, 0.0, 0.1);
  EXPECT_NEAR(s.grid.cellCentre(s.grid.cellAt(12.0, 5.5)).z() - crown, 0.03, 0.04);
  std::size_t steps = 0, curb_cells = 0;
  for (double x = -20.0; x <= 20.0; x += 2.0) {
    for (const double y : {-4.0, 4.0}) {
      const GroundCell& g = cellAt(s.grid, x, y);
      if (g.points < 5) continue;
      ++curb_cells;
      if (g.cell_class != GroundCellClass::Step) continue;
      ++steps;
      EXPECT_TRUE(g.passable) << x << ", " << y;
      EXPECT_NEAR(std::abs(g.step), 0.15, 0.07) << x << ", " << y;
    }
  }
  // Cells that straddle the curb fit one plane through both sides (0.15 m is within a 0.2 m slab)
  // and see a smaller step: a third of the cells on the line is what this layout gives.
  ASSERT_GT(curb_cells, 15u);
  EXPECT_GE(3 * steps, curb_cells) << "cells on the curb line that see the step";
}

TEST(GroundCells, DropIsAnImpassableNegativeStep) {
  const Segmented s = segment(scanOf(GroundScene::NegativeStep));
  const GroundCell& edge = cellAt(s.grid, 14.0, 0.0);
  EXPECT_EQ(edge.cell_class, GroundCellClass::Step);
  EXPECT_NEAR(edge.step, 0.5, 0.05);
  EXPECT_FALSE(edge.passable);
  const std::uint32_t below = s.grid.cellAt(24.0, 0.0);
  EXPECT_TRUE(s.grid.cells[below].observed);
  EXPECT_NEAR(s.grid.cellCentre(below).z(), -0.5, 0.03);
}

TEST(GroundCells, CarsAndWallsBlockTheirCells) {
  const Segmented walls = segment(scanOf(GroundScene::Walls));
  for (double x = -12.0; x <= 12.0; x += 4.0) {
    EXPECT_EQ(cellAt(walls.grid, x, 7.9).cell_class, GroundCellClass::Obstacle)
        << x;  // the face is at y = 8
    EXPECT_FALSE(cellAt(walls.grid, x, 7.9).passable);
  }
  EXPECT_EQ(cellAt(walls.grid, 29.9, 0.0).cell_class, GroundCellClass::Obstacle);
  // Every cell holding a car's side is blocked (the cell under a car's centre sees only the ground
  // through its 0.3 m clearance, or nothing).
  const LabelledScan& scan = scanOf(GroundScene::Cars);
  const Segmented cars = segment(scan);
  std::map<std::uint32_t, int> car_points;
  for (std::size_t i = 0; i < scan.labels.size(); ++i) {
    const auto& p = (*scan.cloud)[i];
    if (std::isfinite(p.x) && sim::labelKind(scan.labels[i]) == sim::SurfaceKind::Vehicle)
      ++car_points[cars.grid.cellAt(p.x, p.y)];
  }
  int checked = 0;
  for (const auto& [cell, count] : car_points) {
    if (cell == PolarZoneLayout::kNoCell || count < 20) continue;
    ++checked;
    EXPECT_EQ(cars.grid.cells[cell].cell_class, GroundCellClass::Obstacle)
        << "cell " << cell << ", " << count << " car points";
    EXPECT_FALSE(cars.grid.cells[cell].passable);
  }
  EXPECT_GE(checked, 10);
}

TEST(GroundSegmentationTilt, AttitudeNotGivenLosesAtMostOneF1Point) {
  // The street scanned by a sensor pitched and rolled by 10 deg; the segmentation is told only the
  // height.
  const sim::Scene street = makeGroundScene(GroundScene::Street, 202);
  const double level = score(renderScan(street, lidar64(), kHeight, 0, 0, 202),
                             segment(renderScan(street, lidar64(), kHeight, 0, 0, 202)).labels)
                           .f1();
  for (const auto& [pitch, roll] :
       {std::pair{10.0, 0.0}, {-10.0, 0.0}, {0.0, 10.0}, {0.0, -10.0}}) {
    const LabelledScan tilted = renderScan(street, lidar64(), kHeight, pitch, roll, 202);
    const Segmented s = segment(tilted);
    const double f1 = score(tilted, s.labels).f1();
    EXPECT_GE(f1, level - 0.01) << "pitch " << pitch << " roll " << roll;
    // The estimated attitude is the mount's tilt.
    EXPECT_NEAR(rad2deg(s.result.attitude_pitch), pitch, 1.0);
    EXPECT_NEAR(rad2deg(s.result.attitude_roll), roll, 1.0);
  }
}

TEST(GroundSegmentationFilter, NegativeAndKeepOrganizedFollowPcl) {
  const LabelledScan& scan = scanOf(GroundScene::Street);
  HoughGroundSegmentation<pcl::PointXYZ> seg(lidarSettings(), /*extract_removed_indices=*/true);
  seg.setInputCloud(scan.cloud);
  pcl::Indices ground, rest;
  seg.filter(ground);
  const pcl::Indices removed = *seg.getRemovedIndices();  // a copy: the next filter() overwrites it
  seg.setNegative(true);
  seg.filter(rest);
  // The rest is every finite non-ground point: the no-returns are removed in both modes.
  std::size_t finite = 0;
  for (const auto& p : *scan.cloud) finite += pcl::isXYZFinite(p);
  ASSERT_LT(finite, scan.cloud->size()) << "the scan needs no-return points";
  EXPECT_EQ(ground.size() + rest.size(), finite);
  pcl::Indices finite_removed;
  for (const auto i : removed)
    if (pcl::isXYZFinite((*scan.cloud)[i])) finite_removed.push_back(i);
  EXPECT_EQ(finite_removed, rest);
  EXPECT_EQ(ground.size(), seg.getResult().ground_points);
  // The labels agree with the indices, in the input's order and organised layout.
  pcl::PointCloud<pcl::PointXYZL> labels;
  GroundSegmentationResult r;
  seg.segment(labels, r);
  ASSERT_EQ(labels.size(), scan.cloud->size());
  EXPECT_EQ(labels.width, scan.cloud->width);
  EXPECT_EQ(labels.height, scan.cloud->height);
  for (const auto i : ground) EXPECT_EQ(labels[i].label, 1u);
  for (const auto i : rest) ASSERT_EQ(labels[i].label, 0u);
  for (std::size_t i = 0; i < labels.size(); i += 997) {
    if (std::isfinite(labels[i].x)) {
      EXPECT_EQ(labels[i].x, (*scan.cloud)[i].x) << i;
    }
  }
  // keep organised: the non-ground points become NaN, the layout stays.
  seg.setNegative(false);
  seg.setKeepOrganized(true);
  pcl::PointCloud<pcl::PointXYZ> organised;
  seg.filter(organised);
  EXPECT_EQ(organised.width, scan.cloud->width);
  EXPECT_EQ(organised.height, scan.cloud->height);
  std::size_t kept_finite = 0;
  for (const auto& p : organised) kept_finite += std::isfinite(p.x);
  EXPECT_EQ(kept_finite, ground.size());
}

TEST(GroundSegmentationFilter, KeepsPclsFilterIndicesContract) {
  // The assertions tests/hough runs on PCL's PassThrough, on the segmentation of a street scan.
  const LabelledScan& scan = scanOf(GroundScene::Street);
  HoughGroundSegmentation<pcl::PointXYZ> seg(lidarSettings(), /*extract_removed_indices=*/true);
  seg.setInputCloud(scan.cloud);
  pcl::Indices every_third;
  for (int i = 0; i < static_cast<int>(scan.cloud->size()); i += 3) every_third.push_back(i);
  expectFilterIndicesContract(seg, *scan.cloud, every_third, "HoughGroundSegmentation");
}

TEST(GroundSegmentationFilter, IndicesRestrictTheInput) {
  const LabelledScan& scan = scanOf(GroundScene::Flat);
  auto half = std::make_shared<pcl::Indices>();
  for (int i = 0; i < static_cast<int>(scan.cloud->size()); i += 2) half->push_back(i);
  HoughGroundSegmentation<pcl::PointXYZ> seg(lidarSettings());
  seg.setInputCloud(scan.cloud);
  seg.setIndices(half);
  pcl::PointCloud<pcl::PointXYZL> labels;
  GroundSegmentationResult r;
  ASSERT_TRUE(seg.segment(labels, r));
  std::size_t ground_in = 0;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (i % 2)
      EXPECT_EQ(labels[i].label, 0u) << "outside the indices";
    else
      ground_in += labels[i].label;
  }
  EXPECT_EQ(ground_in, r.ground_points);
  EXPECT_GT(ground_in, 30000u);
}

TEST(GroundSegmentationInput, NoReturnsAtTheOriginNeverVote) {
  // An Ouster-like scan: 14 % of the pixels are (0, 0, 0).
  LabelledScan scan = scanOf(GroundScene::Street);
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>(*scan.cloud);
  std::size_t zeros = 0;
  for (std::size_t i = 0; i < cloud->size(); i += 7) {
    (*cloud)[i] = pcl::PointXYZ(0.f, 0.f, 0.f);
    scan.truth[i] = 255;
    ++zeros;
  }
  scan.cloud = cloud;
  GroundSegmentationSettings s = lidarSettings();
  s.zones.min_range = 0.0;  // even with no minimum range
  const Segmented out = segment(scan, s);
  for (std::size_t i = 0; i < cloud->size(); i += 7) ASSERT_EQ(out.labels[i].label, 0u) << i;
  EXPECT_GT(score(scan, out.labels).f1(), 0.98);
  EXPECT_NEAR(out.result.sensor_height, kHeight,
              0.15);  // the crowned street's ground under the sensor
  EXPECT_EQ(out.result.voted_points + zeros <= cloud->size(), true);
}

TEST(GroundSegmentationInput, GeoreferencedCoordinatesAreRecentred) {
  // The flat scene as a survey cloud would hold it: UTM-like x, y and an ellipsoidal height.
  const LabelledScan& scan = scanOf(GroundScene::Flat);
  auto utm = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>(*scan.cloud);
  const Eigen::Vector3d offset(512345.0, 5401234.0, 250.0);
  // Only exactly representable shifts keep the test exact: the points are floats already.
  for (auto& p : *utm) {
    p.x = static_cast<float>(p.x + offset.x());
    p.y = static_cast<float>(p.y + offset.y());
    p.z = static_cast<float>(p.z + offset.z());
  }
  HoughGroundSegmentation<pcl::PointXYZ> seg(lidarSettings());
  seg.setInputCloud(utm);
  pcl::PointCloud<pcl::PointXYZL> labels;
  GroundSegmentationResult r;
  ASSERT_TRUE(seg.segment(labels, r)) << r.error;
  EXPECT_GT(r.origin_offset.norm(), 1e6);
  // The sensor is no longer at the origin, so the rings are centred elsewhere; the ground is still
  // found (float32 UTM holds y to 0.5 m, so only ground vs. building is asked).
  EXPECT_GT(score(scan, labels).f1(), 0.9);
}

TEST(GroundSegmentationSequence, PriorsCarryCellPlanesOver) {
  GroundSegmentationSettings s = lidarSettings();
  s.use_priors = true;
  HoughGroundSegmentation<pcl::PointXYZ> seg(s);
  const LabelledScan& first = scanOf(GroundScene::Street, 301);
  const LabelledScan& second = scanOf(GroundScene::Street, 302);
  pcl::PointCloud<pcl::PointXYZL> a, b, c;
  GroundSegmentationResult r;
  seg.setInputCloud(first.cloud);
  seg.segment(a, r);
  seg.setInputCloud(second.cloud);
  seg.segment(b, r);
  const double with_prior = score(second, b).f1();
  seg.resetPriors();
  seg.segment(c, r);
  const double without = score(second, c).f1();
  EXPECT_GT(with_prior, 0.98);
  EXPECT_GE(with_prior, without - 0.002);
}

TEST(GroundSegmentationSettingsTest, ValidateNamesTheField) {
  GroundSegmentationSettings s;
  s.zones.max_range = 0.5;
  EXPECT_THROW(
      {
        try {
          s.validate();
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("zones.max_range"), std::string::npos) << e.what();
          throw;
        }
      },
      std::invalid_argument);
  s = GroundSegmentationSettings();
  s.decision.band_above = -1.0;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = GroundSegmentationSettings();
  s.vote.angle_step = 0.0;
  EXPECT_THROW(HoughGroundSegmentation<pcl::PointXYZ>{s}, std::invalid_argument);
  EXPECT_NO_THROW(GroundSegmentationSettings().validate());
}

TEST(GroundSegmentationInput, EmptyAndAllNanCloudsReportInsufficientData) {
  HoughGroundSegmentation<pcl::PointXYZ> seg;
  auto empty = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  seg.setInputCloud(empty);
  GroundSegmentationResult r;
  EXPECT_FALSE(seg.segment(r));
  auto nan = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  nan->resize(100, pcl::PointXYZ(NAN, NAN, NAN));
  seg.setInputCloud(nan);
  pcl::PointCloud<pcl::PointXYZL> labels;
  EXPECT_FALSE(seg.segment(labels, r));
  EXPECT_EQ(r.status, Status::InsufficientData);
  ASSERT_EQ(labels.size(), 100u);
  for (const auto& p : labels) EXPECT_EQ(p.label, 0u);
}

TEST(GroundSegmenterReserve, FirstScanAfterReserveTouchesNoFreshPages) {
  // reserve(n) is there so that the first scan's time_ms is the segmentation, like every later
  // scan's: a page faulted in inside segment() costs about 9 us on this VM. The seed's sample once
  // grew by push_back inside the timed call (93 faults, +0.8 ms of 3.4 ms on a KITTI scan).
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "ASan's shadow memory and quarantine fault in pages of their own";
#endif
  const LabelledScan& scan = scanOf(GroundScene::Street, 401);
  std::vector<float> x, y, z;
  for (const auto& p : *scan.cloud) {
    x.push_back(p.x);
    y.push_back(p.y);
    z.push_back(p.z);
  }
  GroundSegmenter core(lidarSettings());
  core.reserve(x.size());
  GroundSegmentationResult r;
  rusage before{}, after{};
  getrusage(RUSAGE_THREAD, &before);
  ASSERT_TRUE(core.segment(x.data(), y.data(), z.data(), x.size(), r)) << r.error;
  getrusage(RUSAGE_THREAD, &after);
  const long faults = after.ru_minflt - before.ru_minflt;
  // A few pages (the grid's small per-cell vectors, the stack) are allowed; the per-point and seed
  // buffers are 100+ pages each.
  EXPECT_LT(faults, 40) << "page faults in the first segment() after reserve(" << x.size() << ")";
}

namespace {
/// An airborne-like cloud, 1 point per m^2 with 0.1 m height noise (fixed seed): rolling terrain
/// (a 2 % slope plus 1.5 m swells over 80 m) and two flat roofs, 30 x 30 m 6 m and 16 x 40 m 4 m
/// above the highest terrain under them, away from the centre. truth: 1 terrain, 0 roof.
struct AirborneScene {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::vector<std::uint8_t> truth;
};
AirborneScene airborneWithRoofs() {
  AirborneScene s;
  std::mt19937 rng(20261223);
  std::uniform_real_distribution<float> jitter(-0.5f, 0.5f);
  std::normal_distribution<float> noise(0.f, 0.1f);
  auto terrain = [](float x, float y) {
    return 0.02f * x + 1.5f * std::sin(x / 12.7f) * std::cos(y / 15.3f);
  };
  // A roof stands its height above the highest terrain under it (its walls' feet).
  auto top = [&](float x0, float x1, float y0, float y1) {
    float hi = -1e9f;
    for (float x = x0; x <= x1; x += 0.5f)
      for (float y = y0; y <= y1; y += 0.5f) hi = std::max(hi, terrain(x, y));
    return hi;
  };
  const float roof_a = top(30, 60, 20, 50) + 6.f, roof_b = top(-70, -54, -60, -20) + 4.f;
  for (int i = -100; i < 100; ++i)
    for (int j = -100; j < 100; ++j) {
      const float x = static_cast<float>(i) + jitter(rng), y = static_cast<float>(j) + jitter(rng);
      float z = terrain(x, y);
      bool roof = false;
      if (x > 30 && x < 60 && y > 20 && y < 50) z = roof_a, roof = true;
      if (x > -70 && x < -54 && y > -60 && y < -20) z = roof_b, roof = true;
      s.cloud->push_back(pcl::PointXYZ(x, y, z + noise(rng)));
      s.truth.push_back(roof ? 0 : 1);
    }
  return s;
}

/// Per kind k < K of scene.truth, the share of its points called ground; the grid's ground counts
/// must follow the labels.
template <std::size_t K>
std::array<double, K> groundSharesByKind(const AirborneScene& scene,
                                         const GroundSegmentationSettings& s) {
  HoughGroundSegmentation<pcl::PointXYZ> seg(s);
  seg.setInputCloud(scene.cloud);
  pcl::PointCloud<pcl::PointXYZL> labels;
  GroundSegmentationResult r;
  EXPECT_TRUE(seg.segment(labels, r)) << r.error;
  std::array<double, K> all{}, ground{};
  for (std::size_t i = 0; i < labels.size(); ++i) {
    all[scene.truth[i]] += 1.0;
    ground[scene.truth[i]] += labels[i].label;
  }
  std::size_t in_cells = 0;
  for (const GroundCell& g : seg.getGrid().cells) in_cells += g.ground_points;
  EXPECT_EQ(in_cells, r.ground_points);
  std::array<double, K> shares{};
  for (std::size_t k = 0; k < K; ++k) shares[k] = ground[k] / std::max(all[k], 1.0);
  return shares;
}

/// Shares of the terrain (truth 1) and of the other points (truth 0) called ground.
std::pair<double, double> groundShares(const AirborneScene& scene,
                                       const GroundSegmentationSettings& s) {
  const std::array<double, 2> shares = groundSharesByKind<2>(scene, s);
  return {shares[1], shares[0]};
}
}  // namespace

TEST(GroundSegmentationSurvey, RoofsLargerThanACellAreNotGround) {
  // A roof of many cells is one surface whose every neighbour lies metres below: the island test
  // (decision.island_step) rejects it; the single-cell test alone keeps its inner cells.
  const AirborneScene scene = airborneWithRoofs();
  // Step (7) removes these roofs too (the whole preset is checked last), so it is off here, where
  // the island test is measured alone.
  const GroundSegmentationSettings preset = GroundSegmentationSettings::preset("survey");
  GroundSegmentationSettings with = preset;
  with.morphology.max_window = 0.0;
  GroundSegmentationSettings without = with;
  without.decision.island_step = 0.0;
  const auto [terrain_on, roof_on] = groundShares(scene, with);
  const auto [terrain_off, roof_off] = groundShares(scene, without);
  const auto [terrain_all, roof_all] = groundShares(scene, preset);
  std::printf("[ survey ] roofs as ground %.3f (off %.3f), terrain as ground %.3f (off %.3f)\n",
              roof_on, roof_off, terrain_on, terrain_off);
  EXPECT_LT(roof_on, 0.05) << "share of roof points called ground";
  EXPECT_GT(terrain_on, 0.97) << "share of terrain points called ground";
  EXPECT_GT(roof_off, 0.3) << "precondition: without the island test the roofs are ground";
  EXPECT_LT(roof_all, 0.05) << "the whole survey preset: share of roof points called ground";
  EXPECT_GT(terrain_all, 0.97) << "the whole survey preset: share of terrain points called ground";
}

namespace {
/// A survey cloud (1 point per m^2, 0.05 m noise) of a wooded hillside: terrain rising 30 degrees
/// with a 3 m ripple, and a forest over x > 0 whose canopy (3-15 m up) returns 70 % of the pulses,
/// so the cells there hold a few ground points under many canopy points. truth: 1 terrain.
AirborneScene woodedHillside() {
  AirborneScene s;
  std::mt19937 rng(20261224);
  std::uniform_real_distribution<float> jitter(-0.5f, 0.5f), u01(0.f, 1.f), canopy(3.f, 15.f);
  std::normal_distribution<float> noise(0.f, 0.05f);
  const float rise = std::tan(30.f * static_cast<float>(M_PI) / 180.f);
  for (int i = -80; i < 80; ++i)
    for (int j = -80; j < 80; ++j) {
      const float x = static_cast<float>(i) + jitter(rng), y = static_cast<float>(j) + jitter(rng);
      const float z = rise * x + 3.f * std::sin(x / 9.f) * std::cos(y / 11.f);
      const bool leaf = x > 0.f && u01(rng) < 0.7f;
      s.cloud->push_back(pcl::PointXYZ(x, y, z + (leaf ? canopy(rng) : 0.f) + noise(rng)));
      s.truth.push_back(leaf ? 0 : 1);
    }
  return s;
}
}  // namespace

TEST(GroundSegmentationSurvey, HeightGridRecoversTheTerrainUnderACanopyOnASlope) {
  // Step (6), the height grid of the labelled ground, gives back the terrain points of cells whose
  // plane the canopy spoilt: it is filled from the ground around them and follows the slope. These
  // are the type I errors of ISPRS samp52/53 (wooded steep slopes). On bare synthetic hills the
  // cell planes alone already find 98-99 % (measured while writing this test), so a canopy it must
  // be.
  const AirborneScene scene = woodedHillside();
  // Step (7) recovers this terrain too (the whole preset is checked last), so it is off here,
  // where the height grid is measured alone, with the settings it had as the preset's last step
  // (above 0.8 m, 3 passes; the preset now takes 0.5 m and 2 passes before step (7)).
  const GroundSegmentationSettings preset = GroundSegmentationSettings::preset("survey");
  ASSERT_GT(preset.surface.passes, 0) << "the survey preset relabels by the height grid";
  GroundSegmentationSettings with = preset;
  with.morphology.max_window = 0.0;
  with.surface.above = 0.8;
  with.surface.passes = 3;
  GroundSegmentationSettings without = with;
  without.surface.passes = 0;
  const auto [terrain_with, canopy_with] = groundShares(scene, with);
  const auto [terrain_without, canopy_without] = groundShares(scene, without);
  const auto [terrain_all, canopy_all] = groundShares(scene, preset);
  std::printf(
      "[ survey ] wooded hillside: terrain as ground %.3f, canopy %.3f (without the height "
      "grid %.3f, %.3f)\n",
      terrain_with, canopy_with, terrain_without, canopy_without);
  // Measured 0.959 / 0.004 with the grid, 0.838 / 0.000 without, 0.995 / 0.000 with the whole
  // preset (step (7) on; seed 20261224).
  EXPECT_GT(terrain_with, 0.94) << "terrain points called ground";
  EXPECT_LT(canopy_with, 0.02) << "canopy points called ground";
  EXPECT_LT(terrain_without, terrain_with - 0.05)
      << "precondition: the cell planes alone miss some";
  EXPECT_GT(terrain_all, 0.94) << "the whole survey preset: terrain points called ground";
  EXPECT_LT(canopy_all, 0.02) << "the whole survey preset: canopy points called ground";
}

TEST(GroundSegmentationSurvey, HeightGridSettingsAreValidated) {
  GroundSegmentationSettings s = GroundSegmentationSettings::preset("survey");
  EXPECT_TRUE(std::isinf(s.surface.below)) << "nothing stands under an airborne cloud's ground";
  s.validate();
  auto message = [](GroundSegmentationSettings t) {
    try {
      t.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  GroundSegmentationSettings t = s;
  t.surface.cell_size = 0.05;
  EXPECT_EQ(message(t), "surface.cell_size must be in [0.1, 1000] m");
  t = s;
  t.surface.passes = 9;
  EXPECT_EQ(message(t), "surface.passes must be in [0, 8]");
  t = s;
  t.surface.below = std::nan("");
  EXPECT_EQ(message(t), "surface.below must be >= 0 m (or infinity)");
  t = s;
  t.surface.above = -0.1;
  EXPECT_EQ(message(t), "surface.above must be a finite value >= 0 m");
  EXPECT_EQ(GroundSegmentationSettings::preset("lidar").surface.passes, 0)
      << "off for LiDAR scans: the KITTI figures do not use it";
}

TEST(GroundSegmentationSurvey, HeightGridStaysSmallAndFastOnASparseCloudKilometresWide) {
  // Two 40 m x 40 m flat patches 30 km apart in x and in y: the 5 m squares would number 3.6e7,
  // almost all empty. The grid coarsens to at most 2048 x 2048 squares and fills each empty square
  // once; a fill that swept the whole grid once per ring took 286 s here (measured 0.47 s now).
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.f, 0.05f);
  for (const float corner : {0.f, 30000.f})
    for (int i = 0; i < 40; ++i)
      for (int j = 0; j < 40; ++j)
        cloud->push_back(pcl::PointXYZ(corner + static_cast<float>(i),
                                       corner + static_cast<float>(j), noise(rng)));
  HoughGroundSegmentation<pcl::PointXYZ> seg(GroundSegmentationSettings::preset("survey"));
  seg.setInputCloud(cloud);
  pcl::PointCloud<pcl::PointXYZL> labels;
  GroundSegmentationResult r;
  ASSERT_TRUE(seg.segment(labels, r)) << r.error;
  EXPECT_EQ(r.ground_points, cloud->size()) << "both patches are flat ground";
  EXPECT_LT(r.time_ms, 20000.0) << "CPU time of the segmentation [ms]";
}

namespace {
/// A survey cloud (1 point per m^2, 0.05 m noise, fixed seed) of rolling terrain (a 3 % slope and
/// 2 m swells over 90 m) with what the cells' 2 m band takes as ground on the ISPRS samples: six
/// patches of shrubs 16 x 16 m whose tops (85 % of the pulses there) stand 0.8-1.8 m over the
/// terrain, and a low building 20 x 24 m with a flat roof 1.6 m over the highest terrain under it
/// (1.6-3.5 m over the rest).
/// truth: 0 terrain, 1 shrub, 2 roof.
AirborneScene terrainWithLowObjects() {
  AirborneScene s;
  std::mt19937 rng(20261225);
  std::uniform_real_distribution<float> jitter(-0.5f, 0.5f), u01(0.f, 1.f), shrub(0.8f, 1.8f);
  std::normal_distribution<float> noise(0.f, 0.05f);
  auto terrain = [](float x, float y) {
    return 0.03f * x + 2.f * std::sin(x / 14.3f) * std::cos(y / 13.1f);
  };
  const float patches[6][2] = {{-70, -60}, {-20, 45}, {40, -70}, {55, 10}, {-60, 30}, {10, -25}};
  float roof = -1e9f;  // the shed's roof stands 1.8 m over the highest terrain under it
  for (float x = -45.f; x <= -25.f; x += 0.5f)
    for (float y = -30.f; y <= -6.f; y += 0.5f) roof = std::max(roof, terrain(x, y) + 1.6f);
  for (int i = -100; i < 100; ++i)
    for (int j = -100; j < 100; ++j) {
      const float x = static_cast<float>(i) + jitter(rng), y = static_cast<float>(j) + jitter(rng);
      float z = terrain(x, y);
      std::uint8_t kind = 0;
      for (const auto& p : patches)
        if (std::abs(x - p[0]) < 8.f && std::abs(y - p[1]) < 8.f && u01(rng) < 0.85f) {
          z += shrub(rng);
          kind = 1;
        }
      if (x > -45.f && x < -25.f && y > -30.f && y < -6.f) {
        z = roof;
        kind = 2;
      }
      s.cloud->push_back(pcl::PointXYZ(x, y, z + noise(rng)));
      s.truth.push_back(kind);
    }
  return s;
}

}  // namespace

TEST(GroundSegmentationSurvey, MorphologyTakesLowShrubsAndALowRoofOffTheGround) {
  // Step (7), the opened minimum surface: shrubs and a shed roof within 2 m of the terrain lie in
  // the cells' band and under the height grid's reach, so steps (1)-(6) call them ground (the type
  // II errors of every ISPRS sample); over the opened surface they stand out.
  const AirborneScene scene = terrainWithLowObjects();
  GroundSegmentationSettings with = GroundSegmentationSettings::preset("survey");
  ASSERT_GT(with.morphology.max_window, 0.0) << "the survey preset runs step (7)";
  GroundSegmentationSettings without = with;
  without.morphology.max_window = 0.0;
  const auto on = groundSharesByKind<3>(scene, with);
  const auto off = groundSharesByKind<3>(scene, without);
  std::printf(
      "[ survey ] low objects: terrain as ground %.3f, shrubs %.3f, roof %.3f (without step (7) "
      "%.3f, %.3f, %.3f)\n",
      on[0], on[1], on[2], off[0], off[1], off[2]);
  // Measured 1.000 / 0.130 / 0.253 with the step, 1.000 / 0.355 / 0.455 without (seed 20261225).
  // A roof this wide and this low is where the step stops: its squares drop by less than slope x
  // the radius that removes them (0.2 x 10-12 m), so only its edges are flagged.
  EXPECT_GT(on[0], 0.98) << "terrain points called ground";
  EXPECT_LT(on[1], 0.18) << "shrub points called ground";
  EXPECT_LT(on[2], 0.33) << "roof points called ground";
  EXPECT_GT(off[1], 0.30) << "precondition: without step (7) a third of the shrubs are ground";
  EXPECT_GT(off[2], 0.40) << "precondition: without step (7) the roof is mostly ground";
}

TEST(GroundSegmentationSurvey, MorphologySettingsAreValidatedAndOffOutsideTheSurveyPreset) {
  auto message = [](GroundSegmentationSettings t) {
    try {
      t.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const GroundSegmentationSettings s = GroundSegmentationSettings::preset("survey");
  EXPECT_EQ(message(s), "");
  GroundSegmentationSettings t = s;
  t.morphology.max_window = -1.0;
  EXPECT_EQ(message(t), "morphology.max_window must be in [0, 1000] m");
  t = s;
  t.morphology.cell_size = 0.05;
  EXPECT_EQ(message(t), "morphology.cell_size must be in [0.1, 100] m");
  t = s;
  t.morphology.window_step = 0.0;
  EXPECT_EQ(message(t), "morphology.window_step must be a finite value > 0 m");
  t = s;
  t.morphology.max_window = 1000.0;
  t.morphology.cell_size = 0.5;
  t.morphology.window_step = 0.5;
  EXPECT_EQ(message(t), "morphology.max_window / window_step must be at most 1000 (openings)");
  t = s;
  t.morphology.slope = std::nan("");
  EXPECT_EQ(message(t), "morphology.slope must be a finite value >= 0");
  t = s;
  t.morphology.ground_threshold = -0.1;
  EXPECT_EQ(message(t), "morphology.ground_threshold must be a finite value >= 0");
  t = s;
  t.morphology.below = std::nan("");
  EXPECT_EQ(message(t), "morphology.below must be >= 0 m (or infinity)");
  for (const char* name : {"lidar", "indoor"})
    EXPECT_EQ(GroundSegmentationSettings::preset(name).morphology.max_window, 0.0)
        << name << ": off, so that the KITTI / Ouster / indoor figures do not change";
}

TEST(GroundSegmentationSettingsPresets, NamesComeFromOneTable) {
  // --preset's check, Python's keyword and this message read enumNameTable(GroundPreset).
  EXPECT_EQ(enumNames<GroundPreset>(), (std::vector<std::string>{"lidar", "survey", "indoor"}));
  try {
    GroundSegmentationSettings::preset("forest");
    FAIL() << "an unknown preset was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown ground preset 'forest' (lidar, survey, indoor)");
  }
  for (const GroundPreset p : {GroundPreset::Lidar, GroundPreset::Survey, GroundPreset::Indoor}) {
    const GroundSegmentationSettings by_value = GroundSegmentationSettings::preset(p),
                                     by_name = GroundSegmentationSettings::preset(toString(p));
    EXPECT_EQ(by_value.zones.cell_size, by_name.zones.cell_size) << toString(p);
    EXPECT_EQ(by_value.morphology.max_window, by_name.morphology.max_window) << toString(p);
    EXPECT_EQ(by_value.seed.estimate_height, by_name.seed.estimate_height) << toString(p);
  }
  EXPECT_GT(GroundSegmentationSettings::preset(GroundPreset::Survey).morphology.max_window, 0.0);
  EXPECT_EQ(GroundSegmentationSettings::preset(GroundPreset::Indoor).zones.cell_size, 0.5);
}
