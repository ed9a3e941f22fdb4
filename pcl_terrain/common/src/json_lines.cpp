#include "pcl_terrain/common/json_lines.h"

namespace pcl_terrain::io {

std::string toJsonLine(const nlohmann::json& record) {
  return record.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

nlohmann::json newRecord(const std::string& schema) { return nlohmann::json{{"schema", schema}}; }

nlohmann::json failureRecord(const std::string& schema, const std::string& file, const std::string& error) {
  nlohmann::json j = newRecord(schema);
  j["file"] = file;
  j["status"] = "error";
  j["error"] = error;
  return j;
}

}  // namespace pcl_terrain::io
