#include "map_session.h"

#include <pcl_terrain/common/cloud_io.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace pcl_terrain::apps {

namespace {
constexpr double kDeg = M_PI / 180.0;
}

double motionQuality(const MapUpdate& update, const BlockTerrainMapSettings& settings) {
  switch (update.status) {
    case MapUpdateStatus::Initialised:
      return 1.0;
    case MapUpdateStatus::Merged:
      return settings.max_score > 0 ? std::clamp(1.0 - update.match.score / settings.max_score, 0.0, 1.0) : 1.0;
    default:
      return 0.0;
  }
}

MapSession::MapSession(const BlockExtractionSettings& extraction, const BlockTerrainMapSettings& map_settings,
                       const DetectorSet& detectors, const RippleDownRules& rules)
    : extraction_(extraction), map_(map_settings), detectors_(detectors), rules_(rules) {
  BlockTerrainExtractor check(extraction_);  // throws std::invalid_argument for impossible settings
}

void MapSession::setPriors(MotionPrior without_odometry, double odometry_per_metre, double odometry_per_radian) {
  prior_ = std::move(without_odometry);
  odometry_per_metre_ = odometry_per_metre;
  odometry_per_radian_ = odometry_per_radian;
}

FrameReport MapSession::process(const std::string& file, const FrameAttitude& attitude,
                                const std::optional<FrameOdometry>& odometry) {
  FrameReport r;
  r.file = file;
  r.attitude = attitude;
  r.odometry = odometry;
  const auto t0 = std::chrono::steady_clock::now();
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::string error;
  if (!io::loadCloud(file, *cloud, error)) {
    r.status = "error";
    r.error = error;
    return r;
  }
  r.status = "ok";
  r.points = cloud->size();

  // The robot's attitude tilts the mounted sensor further: level with mount + attitude.
  BlockExtractionSettings s = extraction_;
  s.pitch += attitude.pitch_deg * kDeg;
  s.roll += attitude.roll_deg * kDeg;
  const BlockExtraction ex = BlockTerrainExtractor(s).extract(cloud);
  r.extraction = ex.found ? "ok" : ex.reason;

  // The map follows the strongest grid; blocks of other patches are left out of the match.
  std::vector<Block> blocks;
  if (ex.found)
    std::copy_if(ex.blocks.begin(), ex.blocks.end(), std::back_inserter(blocks), [](const Block& b) { return b.grid == 0; });
  r.frame_blocks = blocks.size();
  // A motion model's estimate, where there is one, decides between equally good placements.
  map_.matcher().setPrior(odometry ? predictedMotionPrior(PlanarPose{odometry->dx, odometry->dy, odometry->dyaw_deg * kDeg},
                                                          odometry_per_metre_, odometry_per_radian_)
                                   : prior_);
  r.update = map_.update(blocks, ex.found ? ex.grids.front().pose : GridPose{}, 0);
  r.map_blocks = map_.size();

  // Features over the whole map around the robot, including the ground under it.
  const std::vector<MapBlock> around = map_.blocksInRobotFrame();
  std::vector<Block> map_blocks;
  std::vector<double> confidence;
  for (const MapBlock& m : around) {
    map_blocks.push_back(m.block);
    confidence.push_back(m.confidence);
  }
  r.features = detectors_.detect(map_blocks, extraction_.grid_cell, &confidence);
  for (const BlockFeature& f : r.features) {
    r.trigger_centres.emplace_back();
    for (std::size_t i : f.blocks) r.trigger_centres.back().push_back(map_blocks[i].centre);
  }
  r.rule_case = DetectorSet::toCase(r.features, {{"roll_deg", attitude.roll_deg}, {"pitch_deg", attitude.pitch_deg}});
  r.inference = rules_.infer(r.rule_case);
  r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace pcl_terrain::apps
