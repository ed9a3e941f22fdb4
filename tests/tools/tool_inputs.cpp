#include "tool_inputs.h"

#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/sim/scene_library.h>
#include <pcl_terrain/sim/simulator.h>

#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>

namespace pcl_terrain::test {

void writeStepfieldFrame(const std::string& path) {
  SensorMount mount;
  mount.height = 0.75;
  mount.pitch = deg2rad(40.0);
  const sim::Snapshot snap =
      sim::Simulator(sim::makeSensor("sr3000"))
          .render(sim::makeScene("stepfield", {{"distance", "0.3"}}, 3), mount, {}, 4);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::copyPointCloud(snap.sensor_cloud, cloud);
  pcl::io::savePCDFileBinary(path, cloud);
}

}  // namespace pcl_terrain::test
