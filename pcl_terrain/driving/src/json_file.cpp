/// \file json_file.cpp
/// \brief JSON file reading with line/column errors, atomic writing through common's helper.

#include "json_file.h"

#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/common/json_input.h>
#include <pcl_terrain/common/text_file.h>
#include <pcl_terrain/driving/driving_errors.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace pcl_terrain {
namespace driving_detail {

nlohmann::json readJsonFile(const std::string& path) {
  // Regular files only (a FIFO would block), bounded in size, nesting and repeated keys.
  std::string text, error;
  if (!io::readTextFile(path, text, error))
    throw DrivingFileError(path + (error == "is a directory" ? ": is a directory, not a file"
                                                             : ": cannot open (" + error + ")"));
  try {
    return io::parseJson(text);
  } catch (const io::JsonInputError& e) {
    throw DrivingFileError(path + ": " + e.what());
  }
}

void writeJsonFile(const std::string& path, const nlohmann::json& j) {
  const std::string text = j.dump(2) + "\n";
  std::string error;
  const bool ok = io::writeFileAtomically(
      path,
      [&text](const std::string& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        // Thrown messages reach the caller's error (writeFileAtomically catches and removes tmp).
        if (!out)
          throw std::runtime_error("cannot create the temporary file '" + tmp + "' (" +
                                   std::strerror(errno) + ")");
        out << text;
        out.close();
        if (!out)
          throw std::runtime_error("cannot write the temporary file '" + tmp + "' (" +
                                   std::strerror(errno) + ")");
        return true;
      },
      error);
  if (!ok) throw DrivingFileError(path + ": " + error);
}

void checkKeys(const nlohmann::json& j, const std::vector<std::string>& allowed,
               const std::string& where) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const bool known = std::any_of(allowed.begin(), allowed.end(),
                                   [&](const std::string& k) { return it.key() == k; });
    if (known) continue;
    std::string list;
    for (const std::string& k : allowed) list += (list.empty() ? "" : ", ") + k;
    throw DrivingFileError(where + ": unknown key '" + it.key() + "' (allowed: " + list + ")");
  }
}

long long saturatedInteger(const nlohmann::json& integer) {
  if (integer.is_number_unsigned()) {
    const auto v = integer.get<std::uint64_t>();
    return v > static_cast<std::uint64_t>(std::numeric_limits<long long>::max())
               ? std::numeric_limits<long long>::max()
               : static_cast<long long>(v);
  }
  return integer.get<long long>();
}

void checkFormat(const nlohmann::json& j, const std::string& format, int version,
                 const std::string& source) {
  if (!j.is_object()) throw DrivingFileError(source + ": the top level must be a JSON object");
  if (!j.contains("format") || !j["format"].is_string() || j["format"].get<std::string>() != format)
    throw DrivingFileError(source + ": key 'format' must be \"" + format + "\"");
  if (!j.contains("version") || !j["version"].is_number_integer())
    throw DrivingFileError(source + ": key 'version' must be an integer");
  if (saturatedInteger(j["version"]) != version)
    throw DrivingFileError(source + ": unsupported version " + j["version"].dump() +
                           " (this build reads version " + std::to_string(version) + ")");
}

}  // namespace driving_detail
}  // namespace pcl_terrain
