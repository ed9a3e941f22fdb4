#pragma once
/// \file status.h
/// \brief The one status every compute path of the library reports with its result.
///
/// Error style of the whole library: compute paths never throw on bad data; they return false (or
/// a result whose status is not Ok) with a reason and say it once through PCL_ERROR. Exceptions
/// (std::invalid_argument naming the setting) are only for impossible settings, thrown by the
/// settings struct's validate() and by constructors and setters that call it.

#include <pcl_terrain/common/enum_names.h>

#include <optional>
#include <string>

namespace pcl_terrain {

/// \brief Whether a compute call produced a result.
enum class Status {
  Ok,  ///< a result was produced
  /// the input is well formed but holds too little to decide (too few points, no grid)
  InsufficientData,
  Error  ///< the input could not be processed (no cloud, unreadable, impossible data)
};

/// \brief The spelling of each status in every JSON output.
constexpr auto enumNameTable(Status) {
  return makeEnumNames<Status>("status", "error", {"ok", "insufficient_data", "error"});
}

}  // namespace pcl_terrain
