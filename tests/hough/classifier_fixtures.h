#pragma once
// Shared helpers for the classifier tests: render a scene with the SR-3000-like test sensor and
// classify it with the matching sensor mount.
#include <pcl_terrain/hough/hough_plane_classifier.h>

#include "support/synthetic_clouds.h"

namespace pcl_terrain::test {

constexpr std::uint32_t kSeed = 5;

inline synthetic::SensorSpec tofSensor() {
  synthetic::SensorSpec s;
  s.noise_sigma = 0.01;  // 1 cm at 1 m, growing with range
  return s;
}

inline HoughClassifierSettings paramsFor(float height, double resolution_deg,
                                         const synthetic::SensorSpec& s = tofSensor()) {
  HoughClassifierSettings p;
  p.space.angular_resolution = deg2rad(resolution_deg);
  p.mount.height = height;
  p.mount.pitch = deg2rad(s.pitch_deg);
  return p;
}

inline TerrainClassification classifyScene(const synthetic::HeightField& scene, float height,
                                           double resolution_deg, std::uint32_t seed = kSeed) {
  const synthetic::SensorSpec s = tofSensor();
  auto cloud = synthetic::renderHeightField(scene, s, seed, /*sensor_frame=*/true).makeShared();
  HoughPlaneClassifier<pcl::PointXYZ> classifier(paramsFor(height, resolution_deg, s));
  classifier.setInputCloud(cloud);
  TerrainClassification result;
  classifier.classify(result);
  return result;
}

}  // namespace pcl_terrain::test
