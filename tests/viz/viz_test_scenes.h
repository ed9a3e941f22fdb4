#pragma once
// The scenes the viz tests draw (floor, ramp, clutter, wall), rendered by the simulator's SR-3000,
// and their Hough spaces voted directly with PlaneHoughSpace::vote so that the tests do not depend
// on the classifier's decisions.
#include <pcl_terrain/hough/plane_hough_space.h>
#include <pcl_terrain/sim/simulator.h>
#include <pcl_terrain/viz/view_settings.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>

namespace pcl_terrain::viz::test {

constexpr double kSensorHeight = 0.5;  // [m]

/// The simulator's SR-3000 frame of a scene, kSensorHeight up and pitched 20 deg down (the seed's
/// robot): "floor" (lab floor), "ramp" (25 deg from 1 m), "clutter" (boxes on the floor) or
/// "wall" (3 m ahead); fixed seeds. Labels are the simulator's surface kinds.
sim::Snapshot sceneSnapshot(const std::string& name);
/// The scene's levelled cloud with its origin at the sensor (the floor at z = -kSensorHeight), as
/// the Hough space is voted.
pcl::PointCloud<pcl::PointXYZ> sceneCloud(const std::string& name);
/// A seed-default space with the scene's votes.
PlaneHoughSpace sceneSpace(const std::string& name);
/// View options with the scene's title and floor bin.
ViewSettings sceneOptions(const PlaneHoughSpace& space, const std::string& name, int w = 1024,
                          int h = 640);
/// Where test images go (under the build tree's working directory, removed by nobody: small).
std::string outputDir();

}  // namespace pcl_terrain::viz::test
