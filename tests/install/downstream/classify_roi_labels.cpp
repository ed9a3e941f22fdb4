// What `pcl_terrain_classify --sensor-pitch 20 --roi 0,3,-1,1 --labels DIR` does, through the
// installed library's pipeline: classify the frame ahead of a tilted camera and write its labels.
#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/common/atomic_write.h>
#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/hough/hough_terrain_pipeline.h>

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
  if (argc != 3) return 2;  // usage: classify_roi_labels INPUT.pcd LABELS.pcd
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::string error;
  if (!pcl_terrain::io::loadCloud(argv[1], *cloud, error))
    return std::fprintf(stderr, "%s\n", error.c_str()), 1;

  pcl_terrain::HoughTerrainSettings settings;                    // the paper's classifier
  settings.classifier.mount.height = 0.5;                        // sensor 0.5 m above the floor [m]
  settings.classifier.mount.pitch = pcl_terrain::deg2rad(20.0);  // looking 20 deg down [rad]
  settings.region = pcl_terrain::RobotRegion{0.0, 3.0, -1.0, 1.0};  // robot frame [m]
  pcl_terrain::HoughTerrainPipeline<pcl::PointXYZ> pipeline(settings);
  const pcl_terrain::HoughTerrainResult result = pipeline.process(cloud);
  if (result.classification.status == pcl_terrain::Status::Error) return 1;

  const auto labels =
      pcl_terrain::HoughTerrainPipeline<pcl::PointXYZ>::labelCloud(*cloud, result.drivable);
  if (!pcl_terrain::io::savePcdAtomically(argv[2], labels, error))
    return std::fprintf(stderr, "%s\n", error.c_str()), 1;
  std::printf("class=%s passable=%d drivable=%zu\n",
              pcl_terrain::toString(result.classification.terrain_class),
              result.classification.passable ? 1 : 0, result.drivable.size());
  return 0;
}
