#include "stepfield_job.h"

#include <pcl_terrain/common/cloud_io.h>

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <map>
#include <sstream>

namespace pcl_terrain::apps {

StepfieldOutcome runStepfield(const std::string& file, const StepfieldJob& job) {
  StepfieldOutcome out;
  out.file = file;
  const auto t0 = std::chrono::steady_clock::now();
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::string error;
  if (!io::loadCloud(file, *cloud, error)) {
    out.status = "error";
    out.error = error;
    return out;
  }
  out.points = cloud->size();
  out.organised = cloud->isOrganized();
  if (cloud->empty()) {
    out.status = "error";
    out.error = "no points";
    return out;
  }
  // Level (and clean, for organised clouds) into the robot frame, then put the ground at z = 0.
  auto level = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  if (out.organised && job.preprocess) {
    RangeImagePreprocessor<pcl::PointXYZ> pre;
    for (const PixelRect& m : job.masks) pre.addMaskRegion(m);
    pre.setSmoothingKernel(job.smoothing);
    pre.setAttitude(job.roll, job.pitch);
    pre.setInputCloud(cloud);
    pre.filter(*level);
  } else {
    const Eigen::Matrix3f r = (Eigen::AngleAxisf(float(job.pitch), Eigen::Vector3f::UnitY()) *
                               Eigen::AngleAxisf(float(job.roll), Eigen::Vector3f::UnitX())).toRotationMatrix();
    *level = *cloud;
    for (auto& p : *level) p.getVector3fMap() = r * p.getVector3fMap();
  }
  for (auto& p : *level) p.z += static_cast<float>(job.sensor_height);

  GridRadonSegmenter<pcl::PointXYZ> seg;
  seg.setHeightfieldResolution(job.heightfield_cell);
  seg.setGridCellSize(job.grid_cell);
  seg.setThetaStep(job.theta_step);
  seg.setEdgeThreshold(job.edge_threshold);
  seg.setMaxGrids(job.max_grids);
  seg.setInputCloud(level);
  std::vector<pcl::PointIndices> regions;
  const bool found = seg.segment(regions);
  if (job.keep_maps) {
    // Copies: the segmenter dies with this function, the pictures are drawn later.
    if (!seg.getHeightfield().empty()) out.heightfield = std::make_shared<Heightfield>(seg.getHeightfield());
    if (!seg.getEdges().strength.empty()) out.edges = std::make_shared<EdgeImage>(seg.getEdges());
    out.transform = seg.getTransform();
  }
  if (found) {
    out.grids = seg.getGrids();
    BlockTerrainModel model;
    model.setMinSupport(job.min_block_support);
    model.setMaxSpread(job.max_spread);
    for (std::size_t g = 0; g < out.grids.size(); ++g)
      model.compute(seg.getHeightfield(), out.grids[g].pose, &seg.getCellLabels(), int(g), out.blocks);
    out.status = "ok";
  } else {
    out.status = "no_grid";
    out.error = seg.getHeightfield().empty() ? "no finite points"
                : seg.getEdges().edge_cells.empty() ? "no edges in the heightfield"
                                                    : "no grid found";
  }
  out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

nlohmann::json toJson(const StepfieldOutcome& o, const StepfieldJob& job) {
  nlohmann::json j{{"file", o.file}, {"status", o.status}};
  if (!o.error.empty()) j["error"] = o.error;
  if (o.status == "error") return j;
  j["points"] = o.points;
  j["organised"] = o.organised;
  j["grids"] = nlohmann::json::array();
  for (const GridHypothesis& g : o.grids)
    j["grids"].push_back({{"theta_deg", g.pose.theta * 180.0 / M_PI}, {"offset_x_m", g.pose.offset_x},
                          {"offset_y_m", g.pose.offset_y}, {"cell_m", g.pose.cell}, {"support", g.support},
                          {"region_cells", g.region_cells}});
  j["blocks"] = nlohmann::json::array();
  for (const Block& b : o.blocks)
    j["blocks"].push_back({{"x", b.centre.x()}, {"y", b.centre.y()}, {"height_m", b.height},
                           {"level_m", job.levels.level(b.height)}, {"support", b.support},
                           {"spread_m", b.spread}, {"grid", b.grid}});
  j["time_ms"] = o.ms;
  if (!o.pngs.empty()) {
    j["png"] = o.pngs;
    j["png_ms"] = o.png_ms;
  }
  return j;
}

std::string toLine(const StepfieldOutcome& o, const StepfieldJob& job) {
  std::ostringstream s;
  s << o.file << ": ";
  if (o.status == "error") {
    s << "error: " << o.error;
    return s.str();
  }
  if (o.status == "no_grid") {
    s << "no grid (" << o.error << ")";
  } else {
    s << o.grids.size() << (o.grids.size() == 1 ? " grid" : " grids");
    for (const GridHypothesis& g : o.grids) {
      char buf[128];
      std::snprintf(buf, sizeof buf, " [theta %.1f deg, offsets %.1f, %.1f mm, %zu edges]", g.pose.theta * 180 / M_PI,
                    g.pose.offset_x * 1000, g.pose.offset_y * 1000, g.support);
      s << buf;
    }
    std::map<double, int> per_level;
    for (const Block& b : o.blocks) ++per_level[job.levels.level(b.height)];
    s << ", " << o.blocks.size() << " blocks";
    for (const auto& kv : per_level) s << " " << std::lround(kv.first * 1000) << "mm:" << kv.second;
  }
  char buf[96];
  std::snprintf(buf, sizeof buf, " [done, %.1f ms : %zu points]", o.ms, o.points);
  s << buf;
  return s.str();
}

}  // namespace pcl_terrain::apps
