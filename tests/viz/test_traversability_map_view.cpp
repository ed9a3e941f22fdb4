// renderTraversabilityMap: the map's cost drawn north up with the path, a legend and a scale bar;
// no display needed (Canvas draws in memory).
#include <pcl_terrain/viz/traversability_map_view.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace pcl_terrain;

namespace {

// A flat patch 3 .. 15 m ahead of a sensor 1.7 m up with a post at (9, 0), seen from two poses.
TraversabilityMap patchMap() {
  TraversabilityMapSettings s;
  s.resolution = 0.25;
  s.min_x = -10.0;
  s.max_x = 30.0;
  s.min_y = -10.0;
  s.max_y = 10.0;
  TraversabilityMap map(s);
  std::vector<float> x, y, z;
  std::vector<std::uint8_t> l;
  for (float px = 3.f; px < 15.f; px += 0.1f)
    for (float py = -5.f; py < 5.f; py += 0.1f) {
      x.push_back(px);
      y.push_back(py);
      z.push_back(-1.7f);
      l.push_back(kGroundLabel);
    }
  for (float pz = -1.5f; pz < 0.f; pz += 0.05f) {
    x.push_back(9.f);
    y.push_back(0.05f);
    z.push_back(pz);
    l.push_back(0);
  }
  for (double ox : {0.0, 2.0}) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(ox, 0.0, 1.7);
    // The points are the same in the sensor frame: shift them back so the world stays put.
    std::vector<float> xs(x);
    for (float& v : xs) v -= static_cast<float>(ox);
    map.integrate(xs.data(), y.data(), z.data(), l.data(), x.size(), pose, ox);
  }
  return map;
}

TEST(TraversabilityMapView, PictureHasCellsPathAndLegend) {
  const TraversabilityMap map = patchMap();
  viz::TraversabilityMapViewSettings o;
  o.title = "test map";
  o.max_side = 600;
  const viz::Canvas c = viz::renderTraversabilityMap(map, o);
  ASSERT_GT(c.width(), 600);
  std::size_t free_px = 0, lethal_px = 0, unknown_px = 0, path_px = 0, legend_ink = 0;
  const viz::Rgb free_c = viz::costColour(0.f), lethal_c = viz::costColour(1.f),
                 unknown_c = viz::costColour(NAN), path_c{30, 90, 220};
  for (int v = 0; v < c.height(); ++v)
    for (int u = 0; u < c.width(); ++u) {
      const viz::Rgb p = c.pixel(u, v);
      free_px += p == free_c;
      lethal_px += p == lethal_c;
      unknown_px += p == unknown_c;
      path_px += p == path_c;
      // Right of the map area (600 px + margin): the legend's text and swatches.
      if (u > 20 + 600 + 10 && p.r < 100 && p.g < 100 && p.b < 100) ++legend_ink;
    }
  EXPECT_GT(free_px, 10000u) << "the free patch";
  EXPECT_GT(lethal_px, 20u) << "the post";
  EXPECT_GT(unknown_px, 20000u) << "what was never seen";
  EXPECT_GT(path_px, 20u) << "the robot's path";
  EXPECT_GT(legend_ink, 500u) << "legend text and scale bar";
  EXPECT_THROW(viz::renderTraversabilityMap(map, {50, "", ""}), std::invalid_argument);
}

}  // namespace
