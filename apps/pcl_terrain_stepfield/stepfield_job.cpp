#include "stepfield_job.h"

#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/common/cloud_io.h>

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
  // A frame without a finite point is insufficient data (exit 0), as in pcl_terrain_map.
  if (!io::loadFrameCloud(file, *cloud, error)) {
    out.error = error;
    return out;
  }
  out.points = cloud->size();
  out.organised = cloud->isOrganized();
  if (cloud->empty()) {
    out.error = "no points";
    return out;
  }
  BlockExtraction ex;
  try {
    BlockTerrainExtractor extractor(job);
    extractor.setKeepMaps(job.keep_maps);
    ex = extractor.extract(cloud);
  } catch (const std::exception& e) {
    out.error = std::string("internal error: ") + e.what();
    return out;
  }
  out.heightfield = std::move(ex.heightfield);
  out.edges = std::move(ex.edges);
  out.transform = std::move(ex.transform);
  out.grids = std::move(ex.grids);
  out.blocks = std::move(ex.blocks);
  out.status = ex.found() ? Status::Ok : Status::InsufficientData;
  out.error = ex.reason;
  out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

void fillJson(nlohmann::json& j, const StepfieldOutcome& o, const StepfieldJob& job) {
  j["file"] = o.file;
  j["status"] = toString(o.status);
  if (!o.error.empty()) j["error"] = o.error;
  if (o.status == Status::Error) return;
  j["points"] = o.points;
  j["organised"] = o.organised;
  j["grids"] = nlohmann::json::array();
  for (const GridHypothesis& g : o.grids)
    j["grids"].push_back({{"theta_deg", rad2deg(g.pose.theta)},
                          {"offset_x_m", g.pose.offset_x},
                          {"offset_y_m", g.pose.offset_y},
                          {"cell_m", g.pose.cell},
                          {"support", g.support},
                          {"region_cells", g.region_cells}});
  j["blocks"] = nlohmann::json::array();
  for (const Block& b : o.blocks)
    j["blocks"].push_back({{"x", b.centre.x()},
                           {"y", b.centre.y()},
                           {"height_m", b.height},
                           {"level_m", job.levels.level(b.height)},
                           {"support", b.support},
                           {"spread_m", b.spread},
                           {"grid", b.grid}});
  j["time_ms"] = o.ms;
  if (!o.pngs.empty()) {
    j["png"] = o.pngs;
    j["png_ms"] = o.png_ms;
  }
}

std::string toLine(const StepfieldOutcome& o, const StepfieldJob& job) {
  std::ostringstream s;
  s << o.file << ": ";
  if (o.status == Status::Error) {
    s << o.error;
    return s.str();
  }
  if (o.status == Status::InsufficientData) {
    s << "no grid (" << o.error << ")";
  } else {
    s << o.grids.size() << (o.grids.size() == 1 ? " grid" : " grids");
    for (const GridHypothesis& g : o.grids) {
      char buf[128];
      std::snprintf(buf, sizeof buf, " [theta %.1f deg, offsets %.1f, %.1f mm, %zu edges]",
                    rad2deg(g.pose.theta), g.pose.offset_x * 1000, g.pose.offset_y * 1000,
                    g.support);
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
