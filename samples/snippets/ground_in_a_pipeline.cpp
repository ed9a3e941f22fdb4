// PassThrough -> DrivableGroundFilter -> ExtractIndices: the drivable ground of a tilted camera's
// frame.
#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/hough/drivable_ground_filter.h>

#include <pcl/filters/extract_indices.h>
#include <pcl/filters/passthrough.h>
#include <pcl/io/pcd_io.h>

#include <iostream>

int main(int argc, char** argv) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  if (argc < 2 || pcl::io::loadPCDFile(argv[1], *cloud) < 0)
    return 1;  // sensor frame, x fwd, y left, z up

  pcl::PassThrough<pcl::PointXYZ> near;  // keep what is within 4 m
  near.setInputCloud(cloud);
  near.setFilterFieldName("x");
  near.setFilterLimits(0.0f, 4.0f);
  pcl::IndicesPtr ahead(new pcl::Indices);
  near.filter(*ahead);

  pcl_terrain::SensorMount mount;                           // where the sensor sits on the robot
  mount.height = 0.5;                                       // [m] above the robot's floor
  mount.pitch = pcl_terrain::deg2rad(20.0);                 // looking down [rad]; roll, yaw too
  pcl_terrain::DrivableGroundFilter<pcl::PointXYZ> ground;  // a pcl::FilterIndices
  ground.setSensorMount(mount);                             // without it: 0.5 m up and level
  ground.setInputCloud(cloud);
  ground.setIndices(ahead);
  pcl::PointIndices::Ptr drivable(new pcl::PointIndices);
  ground.filter(drivable->indices);  // setNegative(true): the rest

  pcl::ExtractIndices<pcl::PointXYZ> extract;
  extract.setInputCloud(cloud);
  extract.setIndices(drivable);
  pcl::PointCloud<pcl::PointXYZ> floor;
  extract.filter(floor);
  const pcl_terrain::TerrainClassification& c = ground.getClassification();
  std::cout << toString(c.terrain_class) << (c.passable ? " passable " : " blocked ")
            << floor.size() << " drivable points\n";
  return 0;
}
