// What `pcl_terrain_map --sensor-height 0.75 --sensor-pitch 40 FRAME...` does, through the
// installed library's DrivingSession: blocks, map, features and the rules' action per frame.
#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/driving/driving_data.h>
#include <pcl_terrain/driving/driving_session.h>

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
  pcl_terrain::DrivingSessionSettings settings;                  // the library's tuned defaults
  settings.extraction.mount.height = 0.75;                       // [m]
  settings.extraction.mount.pitch = pcl_terrain::deg2rad(40.0);  // looking down [rad]
  pcl_terrain::DetectorSet detectors =
      pcl_terrain::DetectorSet::load(pcl_terrain::drivingDataPath("detectors.json"));
  pcl_terrain::RippleDownRules rules = pcl_terrain::RippleDownRules::load(
      pcl_terrain::drivingDataPath("rules_seed_example.json"), detectors.vocabulary());
  pcl_terrain::DrivingSession session(settings, std::move(detectors), std::move(rules));

  for (int i = 1; i < argc; ++i) {  // the frames, in driving order
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    std::string error;
    if (!pcl_terrain::io::loadCloud(argv[i], *cloud, error))
      return std::fprintf(stderr, "%s\n", error.c_str()), 1;
    const pcl_terrain::DrivingFrame frame = session.process(cloud);
    std::printf("%s action=%s map_blocks=%zu dx=%.3f\n", argv[i],
                frame.inference.conclusion.c_str(), frame.map_blocks, frame.update.motion.x);
  }
  return 0;
}
