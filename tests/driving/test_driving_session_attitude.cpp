// Issue 26: the robot's attitude (an IMU's roll and pitch) tilts the mounted sensor with the
// mount's own sign convention, REP-103's: positive roll = left side up, positive pitch = nose down
// (SensorMountSigns in tests/common pins those against hand-made rotations). A session given the
// attitude (p, r) on a level mount must see exactly the blocks of a session whose mount is already
// tilted by (p, r), and not those of (-p, -r): a flipped sign anywhere in DrivingSession fails.
#include "rdr_test_cases.h"

#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/driving/driving_data.h>
#include <pcl_terrain/driving/driving_session.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace pcl_terrain;

namespace {

// The blocks one session maps from one frame (samples/map/frame_00.pcd: SR-3000, 0.75 m up, 40 deg
// down, a stepfield ahead), with the session's mount tilted by `mount_tilt` and `attitude` given.
std::vector<MapBlock> blocksSeen(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud,
                                 const RobotAttitude& mount_tilt, const RobotAttitude& attitude) {
  DrivingSessionSettings settings;
  settings.extraction.mount.height = 0.75;
  settings.extraction.mount.pitch = deg2rad(40.0);
  settings.extraction.mount = settings.extraction.mount.tilted(mount_tilt.pitch, mount_tilt.roll);
  DetectorSet detectors = DetectorSet::load(drivingDataPath("detectors.json"));
  RippleDownRules rules =
      RippleDownRules::load(drivingDataPath("rules_seed_example.json"), detectors.vocabulary());
  DrivingSession session(settings, std::move(detectors), std::move(rules));
  const DrivingFrame frame = session.process(cloud, attitude);
  EXPECT_EQ(frame.status, Status::Ok) << frame.error;
  return session.map().blocksInMapFrame();
}

double largestHeightDifference(const std::vector<MapBlock>& a, const std::vector<MapBlock>& b) {
  if (a.size() != b.size()) return INFINITY;
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max({worst, std::abs(a[i].block.height - b[i].block.height),
                      (a[i].block.centre - b[i].block.centre).norm()});
  return worst;
}

}  // namespace

TEST(DrivingSessionAttitude, TiltsTheMountWithTheMountsOwnSigns) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::string error;
  ASSERT_TRUE(io::loadCloud(rdr_test::sourceDir() + "/samples/map/frame_00.pcd", *cloud, error))
      << error;
  const RobotAttitude none;
  for (const RobotAttitude tilt :
       {RobotAttitude{deg2rad(3.0), 0.0}, RobotAttitude{0.0, deg2rad(3.0)},
        RobotAttitude{deg2rad(-2.0), deg2rad(2.0)}}) {
    SCOPED_TRACE("roll " + std::to_string(rad2deg(tilt.roll)) + " deg, pitch " +
                 std::to_string(rad2deg(tilt.pitch)) + " deg");
    const std::vector<MapBlock> mounted = blocksSeen(cloud, tilt, none);
    ASSERT_GE(mounted.size(), 20u) << "the tilted mount still sees the stepfield";
    EXPECT_EQ(largestHeightDifference(blocksSeen(cloud, none, tilt), mounted), 0.0);
    const RobotAttitude flipped{-tilt.roll, -tilt.pitch};
    EXPECT_GT(largestHeightDifference(blocksSeen(cloud, none, flipped), mounted), 0.01);
  }
}
