#pragma once
/// \file ground_segmenter.h
/// \brief The point-type-free core of HoughGroundSegmentation: coordinate arrays in, per-point
/// ground labels and a traversability grid out. Buffers are kept between scans, so a sequence of
/// scans of the same size allocates nothing after the first.

#include <pcl_terrain/common/status.h>
#include <pcl_terrain/ground/ground_segmentation_settings.h>
#include <pcl_terrain/hough/plane_hough_space.h>
#include <pcl_terrain/ground/traversability_grid.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace pcl_terrain {

/// \brief What one segmentation gave, besides the labels and the grid.
struct GroundSegmentationResult {
  Status status = Status::Error;   ///< \brief ok / insufficient data / error
  std::string error;               ///< \brief why status is not ok
  std::size_t points = 0;          ///< \brief input points [count]
  std::size_t voted_points = 0;    ///< \brief finite points between min and max range [count]
  std::size_t ground_points = 0;   ///< \brief points labelled ground [count]
  std::size_t cells = 0;           ///< \brief cells holding points [count]
  std::size_t passable_cells = 0;  ///< \brief passable cells [count]
  /// \brief the sensor's height above the ground under it, as used [m]
  double sensor_height = 0.0;
  bool seed_found = false;  ///< \brief the ground near the sensor was found in the scan
  /// \brief pitch the scan was levelled by, mount plus estimate (positive looking down) [rad]
  double attitude_pitch = 0.0;
  double attitude_roll = 0.0;  ///< \brief roll the scan was levelled by, mount plus estimate [rad]
  /// \brief subtracted from large input coordinates [m]
  Eigen::Vector3d origin_offset = Eigen::Vector3d::Zero();
  /// \brief CPU time of the segmentation on its thread, not loading nor growing buffers to a larger
  /// scan: the figure the benchmarks report, equal to wall_ms on a core nobody else uses [ms]
  double time_ms = 0.0;
  double wall_ms = 0.0;  ///< \brief the same as elapsed time, which a shared machine stretches [ms]
};

/// \brief A square grid over the rings, centred on the sensor; clamped at its border.
struct ColumnGrid {
  int side = 1;          ///< \brief columns per row [count]
  float inv_size = 1.f;  ///< \brief 1 / column side [1/m]
  float half = 0.f;      ///< \brief half the grid's width [m]
  /// \brief Column of a horizontal position [m].
  std::uint32_t of(float x, float y) const {
    const int i = std::clamp(static_cast<int>((x + half) * inv_size), 0, side - 1);
    const int j = std::clamp(static_cast<int>((y + half) * inv_size), 0, side - 1);
    return static_cast<std::uint32_t>(j * side + i);
  }
};

/// \brief A row-major grid of squares over the voted points (levelled frame), for the height grid
/// and the morphological surface.
struct SquareGrid {
  float x0 = 0.f, y0 = 0.f;  ///< \brief corner of the first square [m]
  float size = 1.f;          ///< \brief side of a square [m]
  /// \brief 1 / size, kept so that the per-point lookups need no division [1/m]
  float inv = 1.f;
  int nx = 0, ny = 0;  ///< \brief squares per row and rows [count]
  /// \brief Number of squares [count].
  std::size_t squares() const { return static_cast<std::size_t>(nx) * ny; }
  /// \brief Square of a horizontal position inside the extent [m] (clamped at the far borders).
  std::size_t of(float x, float y) const {
    const int ix = std::min(static_cast<int>((x - x0) * inv), nx - 1);
    const int iy = std::min(static_cast<int>((y - y0) * inv), ny - 1);
    return static_cast<std::size_t>(iy) * nx + ix;
  }
  /// \brief values (one per square, none NaN) interpolated bilinearly between the squares' centres
  /// at a horizontal position [m], clamped at the borders.
  float bilinear(const float* values, float x, float y) const {
    const auto at = [&](int i, int j) {
      i = std::clamp(i, 0, nx - 1);
      j = std::clamp(j, 0, ny - 1);
      return values[static_cast<std::size_t>(j) * nx + i];
    };
    const float fx = (x - x0) * inv - 0.5f, fy = (y - y0) * inv - 0.5f;
    const int ix = static_cast<int>(std::floor(fx)), iy = static_cast<int>(std::floor(fy));
    const float ax = fx - static_cast<float>(ix), ay = fy - static_cast<float>(iy);
    return (1.f - ay) * ((1.f - ax) * at(ix, iy) + ax * at(ix + 1, iy)) +
           ay * ((1.f - ax) * at(ix, iy + 1) + ax * at(ix + 1, iy + 1));
  }
};

/// \brief CPU time used by the calling thread so far [ms] (CLOCK_THREAD_CPUTIME_ID).
double threadCpuMs();

/// \brief Label of a ground point in labels() and in the label clouds.
constexpr std::uint8_t kGroundLabel = 1;

/// \brief Ground segmentation of one scan given as coordinate arrays in the input frame [m].
///
/// Steps (docs/GROUND.md): (1) the ground near the sensor from a Hough vote of the near points (the
/// seed: height and, unless the attitude is known, the tilt); (2) level and bin every point into
/// the polar cells; (3) ring by ring outward, each cell votes in a Hough space relative to the
/// ground its inner neighbours predict, takes the lowest well-supported surface, refits it by least
/// squares and rejects it if rough (vegetation) or above the prediction (roofs); (4) neighbouring
/// cells are compared at their boundaries (steps, isolated raised cells); (5) points within a band
/// of their cell's plane are ground; (6) if settings().surface.passes, every voted point is
/// relabelled by its height over a grid of ground heights built from those labels; (7) if
/// settings().morphology.max_window, every voted point is relabelled by its height over a
/// morphologically opened minimum surface (survey clouds).
class GroundSegmenter {
 public:
  /// \brief A segmenter with the given settings; throws std::invalid_argument if impossible.
  explicit GroundSegmenter(
      const GroundSegmentationSettings& settings = GroundSegmentationSettings());
  /// \brief Replaces the settings (and forgets the priors); throws std::invalid_argument if
  /// impossible.
  void setSettings(const GroundSegmentationSettings& settings);
  /// \brief The settings.
  const GroundSegmentationSettings& settings() const { return settings_; }

  /// \brief Segments n points given in the input frame [m]; non-finite points and points at the
  /// origin (no-returns) never vote and are non-ground. Never throws on bad data. \return false
  /// with result.status InsufficientData or Error if no ground could be computed; labels()
  ///         are then all non-ground
  bool segment(const float* x, const float* y, const float* z, std::size_t n,
               GroundSegmentationResult& result);

  /// \brief Sizes every per-point buffer for scans of up to n points, so that segment() allocates
  /// nothing (and touches no fresh page) for them; segment() grows the buffers itself when needed.
  void reserve(std::size_t n);

  /// \brief Per input point, kGroundLabel or 0, from the last segment().
  const std::vector<std::uint8_t>& labels() const { return labels_; }
  /// \brief The traversability grid of the last segment() (robot frame).
  const TraversabilityGrid& grid() const { return grid_; }
  /// \brief Forgets the cell planes carried over from the previous scan.
  void resetPriors();

 private:
  /// \brief Per-cell working state: the ground its inner neighbours predict.
  struct CellState {
    HeightPlane prediction;  // predicted ground, levelled frame [m]
    int age = 0;             // rings since that ground was last seen [count]
    std::uint32_t source = PolarZoneLayout::kNoCell;  // the observed cell it comes from (age 0)
  };
  struct Seed {
    bool found = false;
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
    double d = 0.0;  // n . p = d in the mount-levelled frame (origin at the sensor)
  };

  Seed estimateSeed(const float* x, const float* y, const float* z, std::size_t n,
                    const Eigen::Affine3f& T);
  void levelAndBin(const float* x, const float* y, const float* z, std::size_t n,
                   const Eigen::Affine3f& T);
  void fitCells();
  void fitCell(std::uint32_t cell);
  void predictCell(std::uint32_t cell);
  float lowerSurface(std::size_t n);
  void checkNeighbours();
  void rejectRaisedIslands();
  void buildLayout(const GroundZoneSettings& zones);
  void fitZonesToCloud(const float* x, const float* y, const float* z, std::size_t n,
                       const Eigen::Affine3f& T);
  void setupColumns();
  void measureCell(std::uint32_t cell);
  void labelCell(std::uint32_t cell);
  void labelPoints();
  /// The per-point arrays as plain pointers, for the relabelling loops: through the vectors, every
  /// label store (a byte, which may alias anything) made the compiler reload their data pointers.
  struct PointView {
    const float *x, *y, *z;     // levelled coordinates [m]
    const std::uint32_t* cell;  // cell or tag
    std::uint8_t* label;        // kGroundLabel or 0
    std::size_t n;              // points
  };
  PointView pointView() {
    return {lx_.data(), ly_.data(), lz_.data(), cell_of_.data(), labels_.data(), cell_of_.size()};
  }
  void relabelBySurface();
  SquareGrid layOutSquares(double size) const;
  bool buildHeightGrid();
  void fillEmptySquares(std::vector<float>& values, const SquareGrid& grid);
  void relabelByMorphology();
  void openProgressively();
  void countCellGround();
  void classifyCells();
  void planesToRobotFrame();

  GroundSegmentationSettings settings_;
  PolarZoneLayout layout_;
  bool layout_pending_ = false;  ///< zones fitted to the cloud: no layout until the first one
  PlaneHoughSpace cell_space_;   // the shared normal table every cell votes with
  PlaneHoughSpace seed_space_;   // the near-ground vote
  TraversabilityGrid grid_;
  std::vector<std::uint8_t> labels_;
  // Per point (input order): levelled coordinates and cell (or a near/far/invalid tag).
  std::vector<float> lx_, ly_, lz_, range_, azimuth_;
  std::vector<std::uint32_t> cell_of_;
  // Points sorted by cell (counting sort): coordinates and input index.
  std::vector<std::uint32_t> cell_begin_, cursor_;
  std::vector<float> sx_, sy_, sz_;
  std::vector<std::uint32_t> sidx_;
  // Scratch of one cell: local coordinates and its accumulator.
  std::vector<float> ux_, uy_, uz_, below_;
  std::vector<std::uint32_t> counts_;
  std::vector<float> seed_x_, seed_y_, seed_z_;
  std::vector<CellState> state_;
  std::vector<HeightPlane> prior_planes_;
  std::vector<std::uint8_t> prior_valid_;
  std::vector<std::uint32_t> neighbour_scratch_, rejected_;
  // rejectRaisedIslands: union-find parents, and per component its outside boundaries, how many
  // of them step down, and whether it reaches the ring nearest the sensor.
  std::vector<std::uint32_t> island_parent_, island_outside_, island_down_;
  std::vector<std::uint8_t> island_near_;
  /// \brief The vertical plane the standing points of a cell form, if they do.
  struct WallPlane {
    bool found = false;
    Eigen::Vector3f normal = Eigen::Vector3f::UnitX();
    float d = 0.f;
  };
  std::vector<std::int8_t> column_lo_, column_hi_;  // per column [cm] (measureCell)
  std::vector<std::uint32_t> point_column_;         // per input point
  std::vector<std::uint32_t> column_of_;            // per sorted point
  std::vector<float> res_;        // per sorted point: height above its cell's ground [m]
  std::vector<WallPlane> walls_;  // per cell
  ColumnGrid columns_;
  // relabelBySurface: the height grid (row-major, NaN where empty), its origin and square size,
  // and the ground heights sorted by square.
  std::vector<float> height_grid_, height_next_, square_z_;
  std::vector<std::uint32_t> square_begin_, square_cursor_, ring_, next_ring_;
  std::vector<std::uint8_t> queued_;
  std::vector<float> fill_values_;  // fillEmptySquares: the grid with a border of one square
  SquareGrid height_squares_;
  // relabelByMorphology: the minimum-height grid, its opened surface, the squares standing on
  // something, the provisional surface and its slope, and the openings' scratch.
  SquareGrid morph_squares_;
  std::vector<float> morph_min_, morph_open_, morph_surface_, morph_slope_, morph_a_, morph_b_,
      morph_c_, morph_d_;
  std::vector<std::uint8_t> morph_object_;
  HeightPlane seed_plane_;  // ground near the sensor in the levelled frame
  bool has_seed_plane_ = false;
  double sensor_height_ = 0.0;  // as used [m]
  bool has_prior_seed_ = false;
  Seed prior_seed_;
};

}  // namespace pcl_terrain
