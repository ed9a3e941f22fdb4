#pragma once
/// \file traversability_map.h
/// \brief A Cartesian elevation and traversability map fused over a drive from labelled scans and
/// poses, in the way of elevation_mapping / grid_map: layers of float rasters, NaN = unknown.

#include <pcl_terrain/ground/ground_segmenter.h>
#include <pcl_terrain/ground/map_layers.h>
#include <pcl_terrain/ground/traversability_map_settings.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace pcl_terrain {

/// \brief What one integrate() did.
struct MapIntegration {
  std::size_t points = 0;         ///< \brief finite points within the ranges, in the map [count]
  std::size_t ground_points = 0;  ///< \brief of those, labelled ground [count]
  std::size_t cells = 0;          ///< \brief cells the scan touched [count]
  double time_ms = 0.0;           ///< \brief CPU time of the call on its thread [ms]
};

/// \brief Elevation, obstacle and cost layers over a fixed extent or a window rolling with the
/// robot, fused from scans whose points are labelled ground / non-ground (GroundSegmenter).
///
/// Frame: the map frame the poses are given in (z up). Cell (col, row) covers
/// x in [originX() + col r, + r), y in [originY() + row r, + r) for resolution r: row 0 is the
/// lowest y (south), layers are row-major (index row * cols() + col).
/// Fusion per scan and cell: the ground points' inverse-variance mean is one measurement, fused
/// with the cell's height by a Kalman update; a cell with enough non-ground points between
/// obstacle_height and clearance above the ground is an obstacle hit (log-odds up), one whose
/// ground is seen without such points is a miss (log-odds down), so objects that move away leave
/// no wall behind. Memory: cols() x rows() x kMapLayerCount floats plus per-cell scratch, fixed at
/// construction.
/// Rolling window: storage is a ring buffer indexed by the global cell index modulo the window, so
/// moving the window clears only the rows and columns that leave it; layer() then holds the cells
/// in storage order, startCol()/startRow() is where the window's first cell lies (grid_map's start
/// index), and unrollWindow() rotates the storage so that it is in map order again.
class TraversabilityMap {
 public:
  using Ptr = std::shared_ptr<TraversabilityMap>;
  using ConstPtr = std::shared_ptr<const TraversabilityMap>;

  /// \brief An empty map; throws std::invalid_argument naming the impossible setting.
  explicit TraversabilityMap(const TraversabilityMapSettings& settings = {});
  /// \brief The settings.
  const TraversabilityMapSettings& settings() const { return settings_; }

  /// \brief Fuses one scan of n points given in the sensor frame [m] with per-point labels
  /// (kGroundLabel = ground, anything else non-ground; non-finite points ignored), seen at
  /// map_from_sensor at time [s]. A rolling window is first moved to centre on the sensor.
  /// Never throws on bad data.
  MapIntegration integrate(const float* x, const float* y, const float* z,
                           const std::uint8_t* labels, std::size_t n,
                           const Eigen::Isometry3d& map_from_sensor, double time);
  /// \brief The same for a PCL cloud (sensor frame) and the segmentation's labels (input order).
  template <typename PointT>
  MapIntegration integrate(const pcl::PointCloud<PointT>& cloud,
                           const std::vector<std::uint8_t>& labels,
                           const Eigen::Isometry3d& map_from_sensor, double time);
  /// \brief The same with the labels of a labelled cloud (label 1 ground), e.g. the output of
  /// HoughGroundSegmentation::segment(labels, result); the points are taken from it.
  MapIntegration integrate(const pcl::PointCloud<pcl::PointXYZL>& labelled,
                           const Eigen::Isometry3d& map_from_sensor, double time);
  /// \brief The same from a segmentation as a PCL pipeline runs it: filter()'s ground indices and
  /// getResult(). Nothing is fused (an empty MapIntegration) unless result.status is ok; the
  /// loader's re-centring (result.origin_offset) is added back, so that map_from_sensor applies to
  /// the file's own coordinates (a georeferenced tile with an identity pose lands at its own
  /// easting and northing). Indices outside the cloud are ignored.
  template <typename PointT>
  MapIntegration integrate(const pcl::PointCloud<PointT>& cloud, const pcl::Indices& ground,
                           const GroundSegmentationResult& result,
                           const Eigen::Isometry3d& map_from_sensor, double time);
  /// \brief Only the robot's footprint at map_from_base (x along the heading): drivable cells.
  void markFootprint(const Eigen::Isometry3d& map_from_base);

  /// \brief Recentres a rolling window on (x, y) [m] (map frame); cells leaving it are forgotten.
  /// No effect on a fixed extent.
  void moveTo(double x, double y);
  /// \brief Rotates a rolling window's storage so that startCol() = startRow() = 0 (map order, the
  /// form writers and views want). O(cells); the layer pointers stay valid.
  void unrollWindow();
  /// \brief Forgets every cell (all layers NaN); keeps the extent.
  void clear();

  int cols() const { return cols_; }                          ///< \brief cells along x [count]
  int rows() const { return rows_; }                          ///< \brief cells along y [count]
  double resolution() const { return settings_.resolution; }  ///< \brief cell side [m]
  /// \brief x of the window's west edge (column 0 in map order), map frame [m].
  double originX() const;
  /// \brief y of the window's south edge (row 0 in map order), map frame [m].
  double originY() const;
  int startCol() const;  ///< \brief storage column of the window's first column (ring buffer)
  int startRow() const;  ///< \brief storage row of the window's first row (ring buffer)

  /// \brief A layer's cols() x rows() floats, row-major in storage order (see the class note).
  const float* layer(MapLayer l) const { return layers_[static_cast<std::size_t>(l)].data(); }
  /// \brief Mutable access, for bindings that expose the memory (the map writes it on integrate).
  float* mutableLayer(MapLayer l) { return layers_[static_cast<std::size_t>(l)].data(); }
  /// \brief The value of a layer at a map-frame position [m]; NaN outside the window or unknown.
  float at(MapLayer l, double x, double y) const;
  /// \brief Storage index of the cell holding (x, y) [m], or -1 outside the window.
  long cellIndex(double x, double y) const;
  /// \brief Centre of the cell at map-order (col, row), map frame [m].
  Eigen::Vector2d cellCentre(int col, int row) const;
  /// \brief Storage index of map-order (col, row), both inside the window.
  long storageIndex(int col, int row) const { return row_offset_[row] + storage_col_[col]; }
  /// \brief Cells whose elevation is known [count].
  std::size_t knownCells() const;
  /// \brief Sensor positions of the integrated scans, map frame [m] (the drive's path).
  const std::vector<Eigen::Vector3d>& path() const { return path_; }
  /// \brief Bytes held by the layers and scratch (constant for a map's life).
  std::size_t memoryBytes() const;

 private:
  struct Scratch {            // one scan's sums per cell (valid where stamp == scan_)
    float w = 0.f, wz = 0.f;  // sum of 1/sigma^2 and z/sigma^2 of the ground points
    float z = 0.f, zz = 0.f;  // sum of z and z^2 of the ground points
    float lo = 0.f;           // lowest point [m]
    float hi_any = 0.f;       // highest point below the clearance [m]
    float hi_obst = 0.f;      // highest obstacle point [m]
    float ref = 0.f;          // ground the obstacle heights are measured from [m]
    std::uint32_t ground = 0, other = 0, obst = 0;
  };
  float& cell(MapLayer l, long i) { return layers_[static_cast<std::size_t>(l)][i]; }
  float cellValue(MapLayer l, long i) const { return layers_[static_cast<std::size_t>(l)][i]; }
  void forgetCell(long i);
  void refreshIndexMaps();
  void binPoints(const float* x, const float* y, const float* z, const std::uint8_t* labels,
                 std::size_t n, const Eigen::Isometry3d& map_from_sensor, MapIntegration& out);
  void fuseGround(long i, double time);
  float groundReference(long i) const;
  void countObstacles(const std::uint8_t* labels, std::size_t n);
  void fuseEvidence(long i);
  void updateDerived();
  void deriveCell(int col, int row);

  TraversabilityMapSettings settings_;
  int cols_ = 0, rows_ = 0;
  double base_x_ = 0.0, base_y_ = 0.0;    // where global cell 0 begins [m]
  long origin_col_ = 0, origin_row_ = 0;  // global index of the window's first cell
  long shift_col_ = 0, shift_row_ = 0;    // global index stored at storage (0, 0) modulo the size
  int bbox_[4] = {0, 0, -1, -1};          // window cells the scan touched: col, row min / max
  // Per window column its storage column, per window row its storage row times cols_: the ring
  // buffer's modulo once per move instead of twice per point and neighbour.
  std::vector<long> storage_col_, row_offset_;
  std::array<std::vector<float>, kMapLayerCount> layers_;
  std::vector<Scratch> scratch_;
  std::vector<std::uint32_t> stamp_;
  std::vector<std::uint32_t> touched_;
  std::uint32_t scan_ = 0;
  std::vector<Eigen::Vector3d> path_;
  std::vector<std::int32_t> cell_of_;  // per point of the scan: storage index or -1
  std::vector<float> mz_;              // per point: map-frame height [m]
  std::vector<float> px_, py_, pz_;    // PCL clouds as arrays, reused
  std::vector<std::uint8_t> pl_;
};

/// \brief The map frame of one scan without poses: the segmentation's robot frame (levelled by the
/// attitude it used, the ground under the sensor at z = 0, x along the sensor's heading), i.e.
/// map_from_sensor = translation (0, 0, sensor_height) * pitch * roll of the result.
Eigen::Isometry3d levelledFromSensor(const GroundSegmentationResult& result);

}  // namespace pcl_terrain

// A short template over any PCL point with x, y, z: always compiled in (no instantiation list).
#include <pcl_terrain/ground/impl/traversability_map.hpp>
