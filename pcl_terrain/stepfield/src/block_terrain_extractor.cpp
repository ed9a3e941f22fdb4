#include <pcl_terrain/stepfield/block_terrain_extractor.h>

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>
#include <string>

namespace pcl_terrain {

BlockTerrainExtractor::BlockTerrainExtractor(const BlockExtractionSettings& settings) : settings_(settings) {
  auto finite = [](double v, const char* name) {
    if (!std::isfinite(v)) throw std::invalid_argument(std::string("BlockTerrainExtractor: ") + name + " must be finite");
  };
  auto positive = [&](double v, const char* name) {
    finite(v, name);
    if (v <= 0.0) throw std::invalid_argument(std::string("BlockTerrainExtractor: ") + name + " must be > 0");
  };
  finite(settings.sensor_height, "sensor_height [m]");
  finite(settings.sensor_forward, "sensor_forward [m]");
  finite(settings.pitch, "pitch [rad]");
  finite(settings.roll, "roll [rad]");
  positive(settings.heightfield_cell, "heightfield_cell [m]");
  positive(settings.grid_cell, "grid_cell [m]");
  positive(settings.theta_step, "theta_step [rad]");
  finite(settings.edge_threshold, "edge_threshold [m]");
  finite(settings.max_spread, "max_spread [m]");
  if (settings.max_grids < 1) throw std::invalid_argument("BlockTerrainExtractor: max_grids must be >= 1");
  if (settings.smoothing < 0) throw std::invalid_argument("BlockTerrainExtractor: smoothing must be >= 0 [px]");
}

BlockExtraction BlockTerrainExtractor::extract(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud) const {
  BlockExtraction out;
  if (!cloud || cloud->empty()) {
    out.reason = "no finite points";
    return out;
  }
  const BlockExtractionSettings& s = settings_;
  // Level (and clean, for organised clouds) into the robot frame, then put the ground at z = 0.
  auto level = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  if (cloud->isOrganized() && s.preprocess) {
    RangeImagePreprocessor<pcl::PointXYZ> pre;
    for (const PixelRect& m : s.masks) pre.addMaskRegion(m);
    pre.setSmoothingKernel(s.smoothing);
    pre.setAttitude(s.roll, s.pitch);
    pre.setInputCloud(cloud);
    pre.filter(*level);
  } else {
    const Eigen::Matrix3f r = (Eigen::AngleAxisf(float(s.pitch), Eigen::Vector3f::UnitY()) *
                               Eigen::AngleAxisf(float(s.roll), Eigen::Vector3f::UnitX())).toRotationMatrix();
    *level = *cloud;
    for (auto& p : *level) p.getVector3fMap() = r * p.getVector3fMap();
  }
  for (auto& p : *level) {
    p.x += static_cast<float>(s.sensor_forward);
    p.z += static_cast<float>(s.sensor_height);
  }

  GridRadonSegmenter<pcl::PointXYZ> seg;
  seg.setHeightfieldResolution(s.heightfield_cell);
  seg.setGridCellSize(s.grid_cell);
  seg.setThetaStep(s.theta_step);
  seg.setEdgeThreshold(s.edge_threshold);
  seg.setMaxGrids(s.max_grids);
  seg.setInputCloud(level);
  std::vector<pcl::PointIndices> regions;
  out.found = seg.segment(regions);
  if (keep_maps_) {
    // Copies: the segmenter dies with this function, the pictures are drawn later.
    if (!seg.getHeightfield().empty()) out.heightfield = std::make_shared<Heightfield>(seg.getHeightfield());
    if (!seg.getEdges().strength.empty()) out.edges = std::make_shared<EdgeImage>(seg.getEdges());
    out.transform = seg.getTransform();
  }
  if (!out.found) {
    out.reason = seg.getHeightfield().empty() ? "no finite points"
                 : seg.getEdges().edge_cells.empty() ? "no edges in the heightfield"
                                                     : "no grid found";
    return out;
  }
  out.grids = seg.getGrids();
  BlockTerrainModel model;
  model.setMinSupport(s.min_block_support);
  model.setMaxSpread(s.max_spread);
  for (std::size_t g = 0; g < out.grids.size(); ++g)
    model.compute(seg.getHeightfield(), out.grids[g].pose, &seg.getCellLabels(), int(g), out.blocks);
  return out;
}

}  // namespace pcl_terrain
