#include <pcl_terrain/stepfield/block_terrain_extractor.h>

#include <pcl_terrain/common/degenerate_cloud.h>

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>
#include <string>

namespace pcl_terrain {

void BlockExtractionSettings::validate() const {
  auto finite = [](double v, const char* name) {
    if (!std::isfinite(v))
      throw std::invalid_argument(std::string("block extraction: ") + name + " must be finite");
  };
  auto positive = [&](double v, const char* name) {
    finite(v, name);
    if (v <= 0.0)
      throw std::invalid_argument(std::string("block extraction: ") + name + " must be > 0");
  };
  mount.validate();
  range_image.validate();
  positive(heightfield_cell, "heightfield_cell [m]");
  positive(grid_cell, "grid_cell [m]");
  positive(theta_step, "theta_step [rad]");
  if (theta_step > deg2rad(90.0))
    throw std::invalid_argument("block extraction: theta_step must be <= 90 deg");
  const double ratio = grid_cell / heightfield_cell;
  if (std::abs(ratio - std::round(ratio)) > 1e-6 * ratio)
    throw std::invalid_argument(
        "block extraction: grid_cell must be a whole multiple of heightfield_cell");
  finite(edge_threshold, "edge_threshold [m]");
  if (edge_threshold < 0.0)
    throw std::invalid_argument("block extraction: edge_threshold must be >= 0 [m]");
  finite(max_spread, "max_spread [m]");
  if (max_spread < 0.0)
    throw std::invalid_argument("block extraction: max_spread must be >= 0 [m]");
  if (max_grids < 1) throw std::invalid_argument("block extraction: max_grids must be >= 1");
}

BlockTerrainExtractor::BlockTerrainExtractor(const BlockExtractionSettings& settings)
    : settings_(settings) {
  settings_.validate();
}

BlockExtraction BlockTerrainExtractor::extract(
    const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud) const {
  BlockExtraction out;
  // The rule every tool shares (degenerate_cloud.h): empty, all no-returns, all at the origin, one
  // return repeated.
  DegenerateCloudCheck degenerate;
  if (cloud)
    for (const pcl::PointXYZ& p : *cloud) {
      degenerate.add(p.x, p.y, p.z);
      if (degenerate.distinct()) break;
    }
  if (!degenerate.distinct()) {
    out.reason = "insufficient data: " + degenerate.reason();
    return out;
  }
  const BlockExtractionSettings& s = settings_;
  // Into the robot frame, the floor at z = 0 (and cleaned first, for organised clouds).
  auto level = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  if (s.input_frame == CloudFrame::Robot) {
    *level = *cloud;
  } else if (cloud->isOrganized() && s.preprocess) {
    RangeImagePreprocessor<pcl::PointXYZ> pre;
    pre.setSettings(s.range_image);
    pre.setSensorMount(s.mount);
    pre.setInputCloud(cloud);
    pre.filter(*level);
  } else {
    const Eigen::Affine3f robot_from_sensor(s.mount.robotFromSensor().matrix().cast<float>());
    *level = *cloud;
    for (auto& p : *level) p.getVector3fMap() = robot_from_sensor * p.getVector3fMap();
  }

  GridRadonSegmenter<pcl::PointXYZ> seg;
  seg.setHeightfieldResolution(s.heightfield_cell);
  seg.setGridCellSize(s.grid_cell);
  seg.setThetaStep(s.theta_step);
  seg.setEdgeThreshold(s.edge_threshold);
  seg.setMaxGrids(s.max_grids);
  seg.setInputCloud(level);
  std::vector<pcl::PointIndices> regions;
  out.status = seg.segment(regions) ? Status::Ok : Status::InsufficientData;
  if (keep_maps_) {
    // Copies: the segmenter dies with this function, the pictures are drawn later.
    if (!seg.getHeightfield().empty())
      out.heightfield = std::make_shared<Heightfield>(seg.getHeightfield());
    if (!seg.getEdges().strength.empty()) out.edges = std::make_shared<EdgeImage>(seg.getEdges());
    out.transform = seg.getTransform();
  }
  if (!out.found()) {
    out.reason = seg.getHeightfield().empty()        ? "no finite points"
                 : seg.getEdges().edge_cells.empty() ? "no edges in the heightfield"
                                                     : "no grid found";
    return out;
  }
  out.grids = seg.getGrids();
  BlockTerrainModel model;
  model.setMinSupport(s.min_block_support);
  model.setMaxSpread(s.max_spread);
  for (std::size_t g = 0; g < out.grids.size(); ++g)
    model.compute(seg.getHeightfield(), out.grids[g].pose, &seg.getCellLabels(), int(g),
                  out.blocks);
  return out;
}

}  // namespace pcl_terrain
