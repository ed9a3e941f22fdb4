#pragma once
/// \file classification_record.h
/// \brief The JSON record of one classification ("classify/1"): written by pcl_terrain_classify
/// --json and the Python module, read back by pcl_terrain_eval --results. Defined once, here.
///
/// Keys: schema, file, status (ok | insufficient_data | error), error (when not ok), points,
/// time_ms [ms], and when ok: class, passable, plane {rho_x_deg, rho_y_deg, d_m: the seed's
/// parameters, d from the sensor; coefficients [a, b, c, d]: a x + b y + c z + d = 0 in the robot
/// frame, floor at z = 0}, bin {rho_x_deg, rho_y_deg, d_m}, step_m, inclination_deg, floor_hits,
/// max_hits, peak_bins, off_plane_share, obstacle_by_check, off_plane_is_terrain, drivable_points.

#include <pcl_terrain/common/sensor_mount.h>
#include <pcl_terrain/hough/terrain_classification.h>

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace pcl_terrain {

/// \brief Name and version of the record; readers refuse other versions.
constexpr const char* kClassifySchema = "classify/1";

/// \brief The fields of a classify/1 record that evaluation reads back.
struct ClassificationRecord {
  std::string file;                           ///< \brief the input, as given
  Status status = Status::Error;              ///< \brief ok / insufficient_data / error
  std::optional<TerrainClass> terrain_class;  ///< \brief set when status is ok
  bool passable = false;                      ///< \brief drivable under the limits
  std::size_t points = 0;                     ///< \brief finite points that voted [count]
  double time_ms = 0.0;                       ///< \brief voting and decision [ms]
  std::string error;                          ///< \brief why status is not ok
};

/// \brief The classify/1 record of one result. mount places the plane coefficients in the robot
/// frame; drivable_points is the number of points on the drivable plane (omitted if negative).
nlohmann::json toClassifyRecord(const std::string& file, const TerrainClassification& result,
                                const SensorMount& mount, long drivable_points = -1);

/// \brief Reads a classify/1 record; a record without "schema" is taken as classify/1 (files of
/// 0.1). Throws std::invalid_argument naming the key for a missing or mistyped key, an unknown
/// class or status, or another schema.
ClassificationRecord fromClassifyRecord(const nlohmann::json& record);

/// \brief Plane coefficients {a, b, c, d} (a x + b y + c z + d = 0, unit normal) of a Hough-frame
/// plane in the robot frame of mount (the floor at z = 0).
pcl::ModelCoefficients robotFrameCoefficients(const HoughPlane& plane, const SensorMount& mount);

}  // namespace pcl_terrain
