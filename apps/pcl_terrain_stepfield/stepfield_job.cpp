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
    out.fail(error);
    return out;
  }
  out.frame.points = cloud->size();
  out.frame.organised = cloud->isOrganized();
  if (cloud->empty()) {
    out.fail("no points");
    return out;
  }
  try {
    BlockTerrainExtractor extractor(job);
    extractor.setKeepMaps(job.keep_maps);
    out.extraction = extractor.extract(cloud);
  } catch (const std::exception& e) {
    out.fail(std::string("internal error: ") + e.what());
    return out;
  }
  out.frame.time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

nlohmann::json toRecord(const StepfieldOutcome& o, const StepfieldJob& job) {
  nlohmann::json j = toStepfieldRecord(o.file, o.extraction, job.levels, o.frame);
  if (!o.pngs.empty()) {
    j["outputs"] = o.pngs;
    j["png_ms"] = o.png_ms;
  }
  return j;
}

std::string toLine(const StepfieldOutcome& o, const StepfieldJob& job) {
  std::ostringstream s;
  s << o.file << ": ";
  const BlockExtraction& ex = o.extraction;
  if (ex.status == Status::Error) {
    s << ex.reason;
    return s.str();
  }
  if (ex.status == Status::InsufficientData) {
    s << "no grid (" << ex.reason << ")";
  } else {
    s << ex.grids.size() << (ex.grids.size() == 1 ? " grid" : " grids");
    for (const GridHypothesis& g : ex.grids) {
      char buf[128];
      std::snprintf(buf, sizeof buf, " [theta %.1f deg, offsets %.1f, %.1f mm, %zu edges]",
                    rad2deg(g.pose.theta), g.pose.offset_x * 1000, g.pose.offset_y * 1000,
                    g.support);
      s << buf;
    }
    std::map<double, int> per_level;
    for (const Block& b : ex.blocks) ++per_level[job.levels.level(b.height)];
    s << ", " << ex.blocks.size() << " blocks";
    for (const auto& kv : per_level) s << " " << std::lround(kv.first * 1000) << "mm:" << kv.second;
  }
  char buf[96];
  std::snprintf(buf, sizeof buf, " [done, %.1f ms : %zu points]", o.frame.time_ms, o.frame.points);
  s << buf;
  return s.str();
}

}  // namespace pcl_terrain::apps
