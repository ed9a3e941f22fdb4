// The refinement of the winning plane (hough_decision.cpp refinePlane) on gently tilted roads seen
// by a spinning LiDAR, with and without a curb: the walk that follows real roads (issue 12; the
// real-data check against RANSAC is tests/hough/test_refinement_real_data.cpp) must not disturb
// clean ones.
#include <pcl_terrain/hough/hough_plane_classifier.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <cmath>
#include <random>

using namespace pcl_terrain;

namespace {
constexpr std::uint32_t kRoadSeed = 12;

// What a 64-beam spinning LiDAR 1.73 m up (beams from -24.8 to +2 deg, 0.2 deg azimuth steps) sees
// of a road 2-20 m ahead and 8 m wide that rises at tilt [deg] ahead: z = -1.73 + x tan(tilt),
// range noise sigma [m]. Dense rings near the sensor, sparse far away, as on KITTI.
pcl::PointCloud<pcl::PointXYZ>::Ptr tiltedRoad(double tilt_deg, double sigma, double curb = 0.0) {
  std::mt19937 rng(kRoadSeed);
  std::normal_distribution<double> noise(0.0, sigma);
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  const double slope = std::tan(deg2rad(tilt_deg));
  for (int beam = 0; beam < 64; ++beam) {
    const double el = deg2rad(-24.8 + beam * 26.8 / 63.0);
    for (double az_deg = -90.0; az_deg < 90.0; az_deg += 0.2) {
      const double az = deg2rad(az_deg);
      const Eigen::Vector3d d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                              std::sin(el));
      // z = base + slope x along the ray t d: t (d.z - slope d.x) = base; first the road, then the
      // sidewalk (curb higher) where the ray meets the road beyond |y| = 3 m.
      const double denom = d.z() - slope * d.x();
      if (denom >= 0.0) continue;
      double t = -1.73 / denom;
      if (curb > 0.0 && std::abs(t * d.y()) > 3.0) t = (-1.73 + curb) / denom;
      t += noise(rng);
      const Eigen::Vector3d p = t * d;
      if (p.x() < 2.0 || p.x() > 20.0 || std::abs(p.y()) > 4.0) continue;
      cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                     static_cast<float>(p.z())));
    }
  }
  return cloud;
}

HoughClassifierSettings kittiDistanceAxis() {
  HoughClassifierSettings p;  // paper preset, 9 deg
  p.mount.height = 1.73;
  p.space.d_min = -2.5;
  p.space.d_max = 0.5;
  return p;
}
}  // namespace

TEST(PlaneRefinement, FollowsAGentlyTiltedRoad) {
  for (const double tilt : {1.0, 1.8, 2.6}) {
    HoughPlaneClassifier<pcl::PointXYZ> classifier(kittiDistanceAxis());
    const auto road = tiltedRoad(tilt, 0.02);
    classifier.setInputCloud(road);
    TerrainClassification r;
    ASSERT_TRUE(classifier.classify(r)) << r.error;
    EXPECT_NEAR(rad2deg(r.plane.inclination()), tilt, 0.15)
        << "tilt " << tilt << ", seed " << kRoadSeed;
    // Nearly every road point lies within 0.1 m of the refined plane (the tool's
    // --inlier-distance).
    pcl::Indices inliers;
    classifier.planeInliers(r, 0.1, inliers);
    EXPECT_GE(inliers.size(), 0.99 * road->size()) << "tilt " << tilt;
    // Sidewalks 0.15 m up beyond |y| = 3 m: the road's plane still, not a compromise.
    classifier.setInputCloud(tiltedRoad(tilt, 0.02, 0.15));
    ASSERT_TRUE(classifier.classify(r)) << r.error;
    EXPECT_NEAR(rad2deg(r.plane.inclination()), tilt, 0.15) << "tilt " << tilt << " with sidewalks";
  }
}

TEST(PlaneRefinement, LevelFloorStaysLevel) {
  HoughPlaneClassifier<pcl::PointXYZ> classifier(kittiDistanceAxis());
  classifier.setInputCloud(tiltedRoad(0.0, 0.02));
  TerrainClassification r;
  ASSERT_TRUE(classifier.classify(r)) << r.error;
  EXPECT_EQ(r.terrain_class, TerrainClass::Floor);
  EXPECT_LT(rad2deg(r.plane.inclination()), 0.05);
  EXPECT_NEAR(r.plane.d, -1.73, 0.005);
}
