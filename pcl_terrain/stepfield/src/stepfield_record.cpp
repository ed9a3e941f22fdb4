#include "pcl_terrain/stepfield/stepfield_record.h"

#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/common/json_lines.h>

namespace pcl_terrain {

nlohmann::json toGridRecord(const GridHypothesis& g) {
  return {{"theta_deg", rad2deg(g.pose.theta)},
          {"offset_x_m", g.pose.offset_x},
          {"offset_y_m", g.pose.offset_y},
          {"cell_m", g.pose.cell},
          {"support", g.support},
          {"region_cells", g.region_cells}};
}

nlohmann::json toBlockRecord(const Block& b, const HeightLevels& levels) {
  return {{"x", b.centre.x()},
          {"y", b.centre.y()},
          {"height_m", b.height},
          {"level_m", levels.level(b.height)},
          {"support", b.support},
          {"spread_m", b.spread},
          {"grid", b.grid},
          {"a", b.a},
          {"b", b.b}};
}

nlohmann::json toStepfieldRecord(const std::string& file, const BlockExtraction& ex,
                                 const HeightLevels& levels, const StepfieldFrameInfo& frame) {
  nlohmann::json j = io::fileRecord(kStepfieldSchema, file, toString(ex.status));
  if (!ex.reason.empty()) j["error"] = ex.reason;
  if (ex.status == Status::Error) return j;
  j["points"] = frame.points;
  j["organised"] = frame.organised;
  j["grids"] = nlohmann::json::array();
  for (const GridHypothesis& g : ex.grids) j["grids"].push_back(toGridRecord(g));
  j["blocks"] = nlohmann::json::array();
  for (const Block& b : ex.blocks) j["blocks"].push_back(toBlockRecord(b, levels));
  j["time_ms"] = frame.time_ms;
  return j;
}

}  // namespace pcl_terrain
