// A downstream user's driving program: the installed detectors and the seed's example rules
// (found through drivingDataPath), a decision for "tall block in front", and an empty block map.
#include <pcl_terrain/driving/detector_set.h>
#include <pcl_terrain/driving/driving_data.h>
#include <pcl_terrain/driving/ripple_down_rules.h>
#include <pcl_terrain/stepfield/block_terrain_map.h>

#include <cstdio>

int main() {
  const std::string detectors_path = pcl_terrain::drivingDataPath("detectors.json");
  const pcl_terrain::DetectorSet detectors = pcl_terrain::DetectorSet::load(detectors_path);
  const pcl_terrain::RippleDownRules rules = pcl_terrain::RippleDownRules::load(
      pcl_terrain::drivingDataPath("rules_seed_example.json"), detectors.vocabulary());
  pcl_terrain::RdrCase tall_block_ahead;
  tall_block_ahead.features["obstacle_front"] = true;
  const pcl_terrain::RdrInference decision = rules.infer(tall_block_ahead);
  pcl_terrain::BlockTerrainMap map;
  const pcl_terrain::MapUpdate update = map.update({}, pcl_terrain::GridPose{});
  std::printf("detectors=%s action=%s rules=%zu map=%s\n", detectors_path.c_str(),
              decision.conclusion.c_str(), decision.fired.size(),
              pcl_terrain::toString(update.status));
  return 0;
}
