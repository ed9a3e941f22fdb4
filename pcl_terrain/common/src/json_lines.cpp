#include "pcl_terrain/common/json_lines.h"

#include <cmath>

namespace pcl_terrain::io {

std::string toJsonLine(const nlohmann::json& record) {
  const auto dump = [](const nlohmann::json& j) {
    return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  };
  // nlohmann::json keeps keys sorted; "schema" is written first so that readers (and people) see
  // the version before anything else.
  if (!record.is_object() || record.size() < 2 || !record.contains("schema")) return dump(record);
  nlohmann::json rest = record;
  rest.erase("schema");
  return "{\"schema\":" + dump(record.at("schema")) + "," + dump(rest).substr(1);
}

nlohmann::json newRecord(const std::string& schema) {
  return nlohmann::json{{"schema", schema}};
}

nlohmann::json fileRecord(const std::string& schema, const std::string& file,
                          const std::string& status) {
  nlohmann::json j = newRecord(schema);
  j["file"] = file;
  j["status"] = status;
  return j;
}

double sixDecimals(double v) {
  return std::round(v * 1e6) / 1e6;
}

nlohmann::json failureRecord(const std::string& schema, const std::string& file,
                             const std::string& error) {
  nlohmann::json j = fileRecord(schema, file, "error");
  j["error"] = error;
  return j;
}

}  // namespace pcl_terrain::io
