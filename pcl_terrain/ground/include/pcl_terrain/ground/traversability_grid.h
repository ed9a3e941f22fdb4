#pragma once
/// \file traversability_grid.h
/// \brief The per-cell result of HoughGroundSegmentation: polar cells with class, plane, step,
/// incline, roughness and counts, in the robot frame.

#include <pcl_terrain/ground/ground_cell.h>
#include <pcl_terrain/ground/polar_zone_layout.h>

#include <pcl/PCLPointCloud2.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace pcl_terrain {

/// \brief Cells of a PolarZoneLayout around the sensor, each with its GroundCell.
///
/// Frame: the robot frame of the segmentation (levelled by the mount or by the estimated attitude,
/// the ground under the sensor at z = 0, x along the sensor's heading). Cell planes are in that
/// frame. input_from_robot takes them back to the input cloud's frame; for a re-centred
/// (georeferenced) input, world = input_from_robot * robot + origin_offset (worldOf()).
struct TraversabilityGrid {
  PolarZoneLayout layout;         ///< \brief the cells' geometry (sensor-centred) [m]
  std::vector<GroundCell> cells;  ///< \brief one per layout cell
  /// \brief sensor in the robot frame [m]
  Eigen::Vector3d sensor_position = Eigen::Vector3d::Zero();
  /// \brief subtracted from the input before segmenting [m]
  Eigen::Vector3d origin_offset = Eigen::Vector3d::Zero();
  /// \brief Robot frame -> the input cloud's frame (the mount, the estimated attitude and the
  /// sensor's height undone) [m]; identity until a segmentation has run.
  Eigen::Isometry3d input_from_robot = Eigen::Isometry3d::Identity();

  /// \brief Cells that hold at least one point [count].
  std::size_t observedCells() const;
  /// \brief Cells that are passable [count].
  std::size_t passableCells() const;
  /// \brief Centre of a cell in the robot frame, at its ground height (the sensor's floor if it has
  /// none) [m].
  Eigen::Vector3d cellCentre(std::uint32_t cell) const;
  /// \brief A robot-frame position in the input file's coordinates: input_from_robot * robot +
  /// origin_offset + input_offset (what a loader subtracted before the segmentation) [m].
  Eigen::Vector3d worldOf(const Eigen::Vector3d& robot,
                          const Eigen::Vector3d& input_offset = Eigen::Vector3d::Zero()) const {
    return input_from_robot * robot + origin_offset + input_offset;
  }
  /// \brief Cell of a robot-frame position (x, y) [m]; PolarZoneLayout::kNoCell outside.
  std::uint32_t cellAt(double x, double y) const;
};

/// \brief The grid's cells that hold points as a cloud of cell centres with the fields x y z
/// (robot frame [m]), class (GroundCellClass as uint8), passable (uint8), step [m], incline [deg],
/// roughness [m], points (uint32), ground_points (uint32), ring, sector (uint16): a PCD a machine
/// reads.
/// \param[in] input_offset what a loader subtracted before the segmentation saw the cloud [m]
/// (io::loadCheckedCloud). Where grid.origin_offset + input_offset is non-zero (a georeferenced
/// input), x y z are float64 in the input file's coordinates (worldOf()), since float32 holds a UTM
/// northing only to 0.5 m; otherwise float32 in the robot frame as before.
pcl::PCLPointCloud2 gridToCloud(const TraversabilityGrid& grid,
                                const Eigen::Vector3d& input_offset = Eigen::Vector3d::Zero());

/// \brief The same as CSV text: a header line, then one line per cell that holds points; x_m,
/// y_m, z_m as gridToCloud()'s, to the millimetre.
std::string gridToCsv(const TraversabilityGrid& grid,
                      const Eigen::Vector3d& input_offset = Eigen::Vector3d::Zero());

}  // namespace pcl_terrain
