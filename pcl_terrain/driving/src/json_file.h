#pragma once
/// \file json_file.h
/// \brief Reading and atomically writing the driving module's JSON files, with errors naming the
/// file.

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace pcl_terrain {
namespace driving_detail {

/// \brief Parses a JSON file; throws DrivingFileError "<path>: line L, column C: <reason>" for a
/// parse error (truncated files included) and "<path>: cannot open" for a missing file.
nlohmann::json readJsonFile(const std::string& path);
/// \brief Writes j.dump(2) plus a newline through a temporary file and rename; throws
/// DrivingFileError "<path>: <reason>" on failure, leaving an existing file as it was.
void writeJsonFile(const std::string& path, const nlohmann::json& j);
/// \brief Throws DrivingFileError "<where>: key '<k>' <reason>" unless j has no key outside
/// `allowed`.
void checkKeys(const nlohmann::json& j, const std::vector<std::string>& allowed,
               const std::string& where);
/// \brief An integer JSON value as a long long, saturating: 2^64 - 1 is LLONG_MAX, not the -1 that
/// get<long long>() makes of it. For range tests whose messages quote the value as written
/// (dump()).
long long saturatedInteger(const nlohmann::json& integer);
/// \brief Checks the "format" and "version" fields; throws DrivingFileError naming `source`.
void checkFormat(const nlohmann::json& j, const std::string& format, int version,
                 const std::string& source);

}  // namespace driving_detail
}  // namespace pcl_terrain
