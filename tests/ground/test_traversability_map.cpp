// TraversabilityMap on simulated lidar64 scans at known poses, labelled by the scene's truth (so
// the map is tested, not the segmentation): ground lands in the right cells, two poses agree, a
// moving box leaves no wall, the rolling window forgets what it leaves, the footprint is drivable.
#include "ground_scenes.h"
#include "map_drive.h"

#include <pcl_terrain/ground/traversability_map.h>
#include <pcl_terrain/sim/primitive.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace pcl_terrain::test {
namespace {

constexpr std::uint64_t kSeed = 27;

TraversabilityMapSettings extent(double half, double resolution = 0.2) {
  TraversabilityMapSettings s;
  s.resolution = resolution;
  s.min_x = s.min_y = -half;
  s.max_x = s.max_y = half;
  return s;
}

// The layer's value at the known cell nearest to (x, y) within radius [m] (scans at range leave
// gaps between their rings), NaN if there is none.
float nearestKnown(const TraversabilityMap& map, MapLayer layer, double x, double y,
                   double radius = 1.0) {
  float best = std::numeric_limits<float>::quiet_NaN();
  double best_d = radius;
  const double r = map.resolution();
  for (double dy = -radius; dy <= radius; dy += r)
    for (double dx = -radius; dx <= radius; dx += r) {
      const float v = map.at(layer, x + dx, y + dy);
      const double d = std::hypot(dx, dy);
      if (!std::isnan(v) && d <= best_d) {
        best = v;
        best_d = d;
      }
    }
  return best;
}

// The largest value of a layer over the box [x0, x1] x [y0, y1] [m] (NaN where nothing is known).
float maxOver(const TraversabilityMap& map, MapLayer layer, double x0, double y0, double x1,
              double y1) {
  float best = std::numeric_limits<float>::quiet_NaN();
  for (double y = y0; y <= y1; y += 0.5 * map.resolution())
    for (double x = x0; x <= x1; x += 0.5 * map.resolution()) {
      const float v = map.at(layer, x, y);
      if (!std::isnan(v)) best = std::isnan(best) ? v : std::max(best, v);
    }
  return best;
}

void integrate(TraversabilityMap& map, const DriveScan& scan, double time) {
  map.integrate(scan.cloud, scan.labels, scan.map_from_sensor, time);
}

TEST(TraversabilityMapSettings, ValidateNamesTheField) {
  TraversabilityMapSettings s;
  s.resolution = 0.0;
  try {
    s.validate();
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("resolution"), std::string::npos) << e.what();
  }
  s = TraversabilityMapSettings();
  s.free_log_odds = 0.5;
  EXPECT_THROW(TraversabilityMap{s}, std::invalid_argument);
  s = TraversabilityMapSettings();
  s.max_x = s.min_x;
  EXPECT_THROW(s.validate(), std::invalid_argument);
}

// The ramp scene turned and shifted: every known cell's height is the scene's exact ground height
// at its centre or at a neighbour's (within one cell), and the ramp is where the pose puts it.
TEST(TraversabilityMap, GroundLandsInTheRightCellsAtAKnownPose) {
  const sim::Scene scene = makeGroundScene(GroundScene::Ramp, kSeed);
  const sim::RobotPose pose{3.f, -2.f, 0.f, 0.4f};
  const DriveScan scan = renderAt(scene, lidar64(), pose, 1.73, kSeed);
  TraversabilityMap map(extent(40.0));
  integrate(map, scan, 0.0);
  std::size_t known = 0, right = 0, raised = 0;
  const double r = map.resolution();
  for (int row = 0; row < map.rows(); ++row)
    for (int col = 0; col < map.cols(); ++col) {
      const float e = map.layer(MapLayer::Elevation)[map.storageIndex(col, row)];
      if (std::isnan(e)) continue;
      ++known;
      const Eigen::Vector2d c = map.cellCentre(col, row);
      bool ok = false;
      for (int dr = -1; dr <= 1 && !ok; ++dr)
        for (int dc = -1; dc <= 1 && !ok; ++dc) {
          const float t = truthGround(scene, static_cast<float>(c.x() + dc * r),
                                      static_cast<float>(c.y() + dr * r));
          ok = !std::isnan(t) && std::abs(e - t) < 0.05f;
        }
      right += ok;
      raised += e > 0.5f;
    }
  ASSERT_GT(known, 10000u) << "seed " << kSeed;
  EXPECT_GT(static_cast<double>(right) / known, 0.99) << right << " of " << known;
  EXPECT_GT(raised, 500u) << "the plateau (0.87 m) is missing";
  // The plateau (world x from 15 m), the ramp's middle and the level ground behind the robot.
  EXPECT_NEAR(nearestKnown(map, MapLayer::Elevation, 20.0, 0.0, 3.0), truthGround(scene, 20.f, 0.f),
              0.05);
  EXPECT_NEAR(nearestKnown(map, MapLayer::Elevation, 12.5, 0.0, 0.3),
              truthGround(scene, 12.5f, 0.f), 0.06);
  EXPECT_NEAR(nearestKnown(map, MapLayer::Elevation, -5.0, 0.0), 0.0, 0.05);
}

// integrate() from filter()'s indices and getResult(): only the indexed points are ground, the
// loader's re-centring is added back (a tile at easting 512,000 lands there), and a result that is
// not ok fuses nothing.
TEST(TraversabilityMap, IntegratesASegmentationsIndicesAndResult) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::Indices ground;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      ground.push_back(static_cast<int>(cloud.size()));
      cloud.push_back(pcl::PointXYZ(3.0f + 0.1f * i, 0.1f * j, 0.5f));  // a floor 0.5 m up
    }
  cloud.push_back(pcl::PointXYZ(5.0f, 5.0f, 0.5f));  // not indexed: not ground
  GroundSegmentationResult result;
  result.status = Status::Ok;
  result.origin_offset = Eigen::Vector3d(512000.0, 5400000.0, 300.0);
  TraversabilityMapSettings s;
  s.resolution = 0.5;
  s.min_x = 511990.0;
  s.min_y = 5399990.0;
  s.max_x = 512010.0;
  s.max_y = 5400010.0;
  s.min_range = 0.0;
  TraversabilityMap map(s);
  const MapIntegration got =
      map.integrate(cloud, ground, result, Eigen::Isometry3d::Identity(), 0.0);
  EXPECT_EQ(got.ground_points, ground.size());
  EXPECT_EQ(got.points, cloud.size());
  EXPECT_NEAR(map.at(MapLayer::Elevation, 512004.0, 5400001.0), 300.5, 1e-3);
  EXPECT_TRUE(std::isnan(map.at(MapLayer::Elevation, 512005.2, 5400005.2)));
  EXPECT_TRUE(std::isnan(map.at(MapLayer::Elevation, 4.0, 1.0)));
  result.status = Status::InsufficientData;
  TraversabilityMap untouched(s);
  EXPECT_EQ(untouched.integrate(cloud, ground, result, Eigen::Isometry3d::Identity(), 0.0).points,
            0u);
  EXPECT_EQ(untouched.knownCells(), 0u);
}

// The same place seen from two poses: the two maps agree where both know the ground.
TEST(TraversabilityMap, TwoPosesOfTheSamePlaceAgree) {
  const sim::Scene scene = makeGroundScene(GroundScene::Ramp, kSeed);
  TraversabilityMap a(extent(40.0)), b(extent(40.0));
  integrate(a, renderAt(scene, lidar64(), sim::RobotPose{0.f, 0.f, 0.f, 0.f}, 1.73, kSeed), 0.0);
  integrate(b, renderAt(scene, lidar64(), sim::RobotPose{6.f, 3.f, 0.f, -0.8f}, 1.73, kSeed + 1),
            0.0);
  std::vector<float> diff;
  for (std::size_t i = 0; i < static_cast<std::size_t>(a.cols()) * a.rows(); ++i) {
    const float ea = a.layer(MapLayer::Elevation)[i], eb = b.layer(MapLayer::Elevation)[i];
    if (!std::isnan(ea) && !std::isnan(eb)) diff.push_back(std::abs(ea - eb));
  }
  ASSERT_GT(diff.size(), 5000u);
  std::sort(diff.begin(), diff.end());
  EXPECT_LT(diff[diff.size() / 2], 0.02f);
  EXPECT_LT(diff[diff.size() * 95 / 100], 0.06f);
}

// A box stands 8 m ahead for five scans, then is gone for ten: an obstacle while it is there, no
// wall after.
TEST(TraversabilityMap, AMovingBoxLeavesNoWall) {
  sim::Scene with_box = makeGroundScene(GroundScene::Flat, kSeed);
  const sim::Scene without = with_box;
  sim::Primitive box = sim::makeBox(Eigen::Vector3f(8.f, 0.f, 0.75f),
                                    Eigen::Vector3f(1.f, 1.f, 1.5f), 0.f, sim::SurfaceKind::Box);
  box.walkable = false;
  with_box.add(box);
  TraversabilityMap map(extent(30.0));
  const sim::RobotPose pose{0.f, 0.f, 0.f, 0.f};
  int scan = 0;
  for (; scan < 5; ++scan)
    integrate(map, renderAt(with_box, lidar64(), pose, 1.73, kSeed + scan), 0.1 * scan);
  EXPECT_EQ(maxOver(map, MapLayer::Cost, 7.4, -0.5, 8.5, 0.5), 1.f);
  EXPECT_GT(maxOver(map, MapLayer::ObstacleHeight, 7.4, -0.5, 8.5, 0.5), 1.2f);
  for (; scan < 15; ++scan)
    integrate(map, renderAt(without, lidar64(), pose, 1.73, kSeed + scan), 0.1 * scan);
  EXPECT_LT(maxOver(map, MapLayer::Cost, 7.4, -0.5, 8.5, 0.5), 0.5f);
  EXPECT_LE(maxOver(map, MapLayer::ObstacleEvidence, 7.4, -0.5, 8.5, 0.5), 0.f);
  EXPECT_EQ(maxOver(map, MapLayer::ObstacleHeight, 7.4, -0.5, 8.5, 0.5), 0.f);
  EXPECT_NEAR(nearestKnown(map, MapLayer::Elevation, 8.0, 0.0), 0.f, 0.05f);
}

// A 40 m window driven 30 m east: what is behind is forgotten, what is around the robot is kept,
// the memory does not grow, and unrolling changes the storage order only.
TEST(TraversabilityMap, RollingWindowKeepsTheCellsAroundTheRobotAndForgetsTheRest) {
  TraversabilityMapSettings s;
  s.rolling = true;
  s.window_size = 40.0;
  s.resolution = 0.25;
  TraversabilityMap map(s);
  const sim::Scene scene = makeGroundScene(GroundScene::Flat, kSeed);
  integrate(map, renderAt(scene, lidar64(), sim::RobotPose{0.f, 0.f, 0.f, 0.f}, 1.73, kSeed), 0.0);
  const std::size_t bytes = map.memoryBytes();
  EXPECT_FALSE(std::isnan(nearestKnown(map, MapLayer::Elevation, -8.0, 0.0)));
  EXPECT_FALSE(std::isnan(nearestKnown(map, MapLayer::Elevation, 12.0, 0.0)));
  integrate(map, renderAt(scene, lidar64(), sim::RobotPose{30.f, 0.f, 0.f, 0.f}, 1.73, kSeed), 1.0);
  EXPECT_NEAR(map.originX(), 10.0, s.resolution);
  EXPECT_TRUE(std::isnan(nearestKnown(map, MapLayer::Elevation, -8.0, 0.0)));  // outside
  EXPECT_TRUE(std::isnan(map.at(MapLayer::Elevation, 9.0, 0.0)));
  // Seen by the second scan (x = 30 m) at 18 m behind it: kept; nothing older survives.
  EXPECT_FALSE(std::isnan(nearestKnown(map, MapLayer::Elevation, 12.0, 0.0)));
  // Cells from the first scan survive only where both windows overlap (x < 20 m): the storage the
  // window reused for x >= 20 m was cleared, not left holding the forgotten cells.
  std::size_t stale = 0, kept = 0;
  for (int row = 0; row < map.rows(); ++row)
    for (int col = 0; col < map.cols(); ++col) {
      const float t = map.layer(MapLayer::LastSeen)[map.storageIndex(col, row)];
      if (t != 0.f) continue;
      (map.cellCentre(col, row).x() < 20.0 ? kept : stale) += 1;
    }
  EXPECT_EQ(stale, 0u);
  EXPECT_GT(kept, 100u);
  EXPECT_EQ(map.memoryBytes(), bytes);
  const float before = nearestKnown(map, MapLayer::Elevation, 25.0, 3.0);
  ASSERT_FALSE(std::isnan(before));
  const float* elevation = map.layer(MapLayer::Elevation);
  map.unrollWindow();
  EXPECT_EQ(map.startCol(), 0);
  EXPECT_EQ(map.startRow(), 0);
  EXPECT_EQ(map.layer(MapLayer::Elevation), elevation);  // views stay valid
  EXPECT_FLOAT_EQ(nearestKnown(map, MapLayer::Elevation, 25.0, 3.0), before);
  const long i = map.cellIndex(25.0, 3.0);
  const int col = static_cast<int>(std::floor((25.0 - map.originX()) / s.resolution));
  const int row = static_cast<int>(std::floor((3.0 - map.originY()) / s.resolution));
  EXPECT_EQ(i, static_cast<long>(row) * map.cols() + col);
}

// The cells under the robot (no points there: inside min_range) are drivable along the path.
TEST(TraversabilityMap, FootprintAlongThePathIsDrivable) {
  TraversabilityMap map(extent(30.0));
  const sim::Scene scene = makeGroundScene(GroundScene::Flat, kSeed);
  for (int k = 0; k < 3; ++k)
    integrate(map, renderAt(scene, lidar64(), sim::RobotPose{2.f * k, 0.f, 0.f, 0.f}, 1.73, kSeed),
              k);
  ASSERT_EQ(map.path().size(), 3u);
  for (double x = -1.5; x <= 5.5; x += 0.5) {
    EXPECT_EQ(map.at(MapLayer::Driven, x, 0.5), 1.f) << x;
    EXPECT_EQ(map.at(MapLayer::Cost, x, 0.5), 0.f) << x;
  }
  EXPECT_TRUE(std::isnan(map.at(MapLayer::Driven, 2.0, 3.0)));
}

}  // namespace
}  // namespace pcl_terrain::test
