// PCL's plane segmentation with one type changed: pcl::SACSegmentation -> HoughPlaneSegmentation.
#include <pcl_terrain/hough/hough_plane_segmentation.h>

#include <pcl/io/pcd_io.h>

#include <iostream>

int main(int argc, char** argv) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  if (argc < 2 || pcl::io::loadPCDFile(argv[1], *cloud) < 0) return 1;

  pcl_terrain::HoughPlaneSegmentation<pcl::PointXYZ>
      seg;  // was pcl::SACSegmentation<pcl::PointXYZ>
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);  // recorded; the method is the Hough transform
  seg.setDistanceThreshold(0.02);
  seg.setInputCloud(cloud);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients plane;  // a x + b y + c z + d = 0, input frame
  seg.segment(inliers, plane);
  if (plane.values.size() != 4) return 1;
  std::cout << "plane " << plane.values[0] << " " << plane.values[1] << " " << plane.values[2]
            << " " << plane.values[3] << ", " << inliers.indices.size() << " inliers\n";
  return 0;
}
