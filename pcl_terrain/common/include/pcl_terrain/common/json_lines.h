#pragma once
/// \file json_lines.h
/// \brief Writing one JSON object per line (JSON Lines), the machine output of every tool.

#include <nlohmann/json.hpp>

#include <string>

namespace pcl_terrain::io {

/// \brief The object as one line of compact JSON, without the newline. Bytes that are not UTF-8
/// (a file name from a foreign file system, a corrupt header) are replaced by U+FFFD instead of
/// throwing, so a record can always be written.
std::string toJsonLine(const nlohmann::json& record);

/// \brief A record of the given schema ("classify/1", ...): {"schema": schema}, the first key every
/// tool's JSON line carries so that readers can refuse a version they do not know.
nlohmann::json newRecord(const std::string& schema);

/// \brief A per-file result record: {"schema", "file", "status"}, to which the tool adds its
/// fields.
nlohmann::json fileRecord(const std::string& schema, const std::string& file,
                          const std::string& status);

/// \brief v rounded to six decimals: records read the same on every run and machine, and stay
/// short.
double sixDecimals(double v);

/// \brief The one failure shape of every tool: {"schema", "file", "status": "error", "error"}.
nlohmann::json failureRecord(const std::string& schema, const std::string& file,
                             const std::string& error);

}  // namespace pcl_terrain::io
