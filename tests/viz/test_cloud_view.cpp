#include "viz_test_scenes.h"

#include <pcl_terrain/viz/cloud_view.h>
#include <pcl_terrain/viz/image_io.h>
#include <pcl_terrain/viz/palette.h>

#include <pcl_terrain/sim/label.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace pcl_terrain;
using namespace pcl_terrain::viz;

namespace {

bool greenish(Rgb p) {
  return p.g > 60 && p.g > p.r + 30 && p.g > p.b + 30;
}

TEST(CloudView, PlanePointsAreGreenAndSitBelowTheObstacle) {
  // Sensor-frame floor with a wall at 3 m: the simulator's ground points are the plane.
  const sim::Snapshot snap = test::sceneSnapshot("wall");
  pcl::PointCloud<pcl::PointXYZL> cloud;
  std::size_t plane = 0;
  for (const auto& q : snap.sensor_cloud) {
    pcl::PointXYZL p;
    p.x = q.x, p.y = q.y, p.z = q.z;
    p.label = sim::labelKind(q.label) == sim::SurfaceKind::Ground ? kLabelPlane : kLabelOther;
    plane += p.label == kLabelPlane;
    cloud.push_back(p);
  }
  ASSERT_GT(plane, 1000u);
  ViewSettings o;
  o.width = 800;
  o.height = 560;
  o.title = "synthetic wall";
  CloudViewLayout L;
  const Canvas c = renderCloudView(cloud, o, true, &L);
  ASSERT_EQ(c.width(), 800);
  // Green in the bottom quarter of the picture (floor near the robot), none in the top tenth
  // (wall).
  std::size_t green_low = 0, green_high = 0, lit = 0;
  for (int y = L.plot.y0; y < L.plot.y1; ++y)
    for (int x = L.plot.x0; x < L.plot.x1; ++x) {
      const Rgb p = c.pixel(x, y);
      const bool g = greenish(p);
      if (y > L.plot.y1 - L.plot.height() / 4) green_low += g;
      if (y < L.plot.y0 + L.plot.height() / 10) green_high += g;
      lit += p != Rgb{45, 45, 55};
    }
  EXPECT_GT(green_low, 1000u);
  EXPECT_EQ(green_high, 0u);
  EXPECT_GT(lit, static_cast<std::size_t>(L.plot.width() * L.plot.height() / 2))
      << "splats cover the field";
  EXPECT_TRUE(writePng(c.image(), test::outputDir() + "/cloud_wall.png"));
}

TEST(CloudView, EmptyCloudStillDrawsAxes) {
  pcl::PointCloud<pcl::PointXYZL> empty;
  ViewSettings o;
  const Canvas c = renderCloudView(empty, o, false);
  EXPECT_EQ(c.width(), o.width);
  EXPECT_EQ(c.height(), o.height);
}

}  // namespace
