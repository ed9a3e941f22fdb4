#pragma once
// Hough spaces of the three synthetic scenes the viz tests draw (floor, ramp, clutter), voted
// directly with PlaneHoughSpace::vote so the tests do not depend on the classifier's decisions.
#include <pcl_terrain/hough/plane_hough_space.h>
#include <pcl_terrain/viz/view_options.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>

namespace pcl_terrain::viz::test {

constexpr double kSensorHeight = 0.5;  // [m]

/// The levelled robot-frame cloud of a scene: "floor", "ramp" or "clutter" (fixed seeds).
pcl::PointCloud<pcl::PointXYZ> sceneCloud(const std::string& name);
/// A seed-default space with the scene's votes.
PlaneHoughSpace sceneSpace(const std::string& name);
/// View options with the scene's title and floor bin.
ViewOptions sceneOptions(const PlaneHoughSpace& space, const std::string& name, int w = 1024,
                         int h = 640);
/// Where test images go (under the build tree's working directory, removed by nobody: small).
std::string outputDir();

}  // namespace pcl_terrain::viz::test
