// A downstream user's program: a floor 0.4 m below the sensor, classified with the installed
// library.
#include <pcl_terrain/hough/hough_plane_classifier.h>

#include <pcl/point_types.h>

#include <cstdio>

int main() {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 40; ++j)
      cloud->push_back(pcl::PointXYZ(0.8f + 0.05f * i, -1.f + 0.05f * j, -0.4f));
  pcl_terrain::HoughPlaneClassifier<pcl::PointXYZ> classifier;
  classifier.setSensorHeight(0.4);
  classifier.setInputCloud(cloud);
  pcl_terrain::TerrainClassification result;
  if (!classifier.classify(result)) return 1;
  std::printf("class=%s passable=%d\n", pcl_terrain::toString(result.terrain_class),
              result.passable ? 1 : 0);
  return 0;
}
