#pragma once
/// \file traversability_grid.h
/// \brief The per-cell result of HoughGroundSegmentation: polar cells with class, plane, step,
/// incline, roughness and counts, in the robot frame.

#include <pcl_terrain/ground/ground_cell.h>
#include <pcl_terrain/ground/polar_zone_layout.h>

#include <pcl/PCLPointCloud2.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace pcl_terrain {

/// \brief Cells of a PolarZoneLayout around the sensor, each with its GroundCell.
///
/// Frame: the robot frame of the segmentation (levelled by the mount or by the estimated attitude,
/// the ground under the sensor at z = 0, x along the sensor's heading). Cell planes are in that
/// frame. For a re-centred (georeferenced) input, world = robot + origin_offset.
struct TraversabilityGrid {
  PolarZoneLayout layout;         ///< \brief the cells' geometry (sensor-centred) [m]
  std::vector<GroundCell> cells;  ///< \brief one per layout cell
  Eigen::Vector3d sensor_position =
      Eigen::Vector3d::Zero();  ///< \brief sensor in the robot frame [m]
  Eigen::Vector3d origin_offset =
      Eigen::Vector3d::Zero();  ///< \brief subtracted from the input before segmenting [m]

  /// \brief Cells that hold at least one point [count].
  std::size_t observedCells() const;
  /// \brief Cells that are passable [count].
  std::size_t passableCells() const;
  /// \brief Centre of a cell in the robot frame, at its ground height (the sensor's floor if it has
  /// none) [m].
  Eigen::Vector3d cellCentre(std::uint32_t cell) const;
  /// \brief Cell of a robot-frame position (x, y) [m]; PolarZoneLayout::kNoCell outside.
  std::uint32_t cellAt(double x, double y) const;
};

/// \brief The grid's cells that hold points as a cloud of cell centres with the fields x y z
/// (robot frame [m]), class (GroundCellClass as uint8), passable (uint8), step [m], incline [deg],
/// roughness [m], points (uint32), ground_points (uint32), ring, sector (uint16): a PCD a machine
/// reads.
pcl::PCLPointCloud2 gridToCloud(const TraversabilityGrid& grid);

/// \brief The same as CSV text: a header line, then one line per cell that holds points.
std::string gridToCsv(const TraversabilityGrid& grid);

}  // namespace pcl_terrain
