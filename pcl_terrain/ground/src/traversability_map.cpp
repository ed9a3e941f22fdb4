/// \file traversability_map.cpp
/// \brief The map's geometry: extent, ring-buffer indexing, moving and unrolling the window.

#include "pcl_terrain/ground/traversability_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_terrain {

namespace {
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
long floorMod(long a, long n) {
  const long m = a % n;
  return m < 0 ? m + n : m;
}
}  // namespace

TraversabilityMap::TraversabilityMap(const TraversabilityMapSettings& settings)
    : settings_(settings) {
  settings_.validate();
  const double r = settings_.resolution;
  if (settings_.rolling) {
    cols_ = rows_ = std::max(2, static_cast<int>(std::lround(settings_.window_size / r)));
    base_x_ = base_y_ = 0.0;  // global cell k covers [k r, (k + 1) r)
    origin_col_ = origin_row_ = -cols_ / 2;
  } else {
    // The extent's lower corner is the grid's origin exactly, so a GeoTIFF of it has the extent
    // asked for; a remainder below one cell is rounded up.
    cols_ = static_cast<int>(std::ceil((settings_.max_x - settings_.min_x) / r - 1e-9));
    rows_ = static_cast<int>(std::ceil((settings_.max_y - settings_.min_y) / r - 1e-9));
    base_x_ = settings_.min_x;
    base_y_ = settings_.min_y;
  }
  const std::size_t cells = static_cast<std::size_t>(cols_) * rows_;
  for (auto& l : layers_) l.assign(cells, kNaN);
  scratch_.assign(cells, Scratch());
  stamp_.assign(cells, 0);
  cell_of_.reserve(1 << 17);
  refreshIndexMaps();
}

int TraversabilityMap::startCol() const {
  return static_cast<int>(floorMod(origin_col_ - shift_col_, cols_));
}

int TraversabilityMap::startRow() const {
  return static_cast<int>(floorMod(origin_row_ - shift_row_, rows_));
}

double TraversabilityMap::originX() const {
  return base_x_ + origin_col_ * settings_.resolution;
}

double TraversabilityMap::originY() const {
  return base_y_ + origin_row_ * settings_.resolution;
}

void TraversabilityMap::refreshIndexMaps() {
  storage_col_.resize(static_cast<std::size_t>(cols_));
  row_offset_.resize(static_cast<std::size_t>(rows_));
  for (int c = 0; c < cols_; ++c) storage_col_[c] = floorMod(origin_col_ + c - shift_col_, cols_);
  for (int r = 0; r < rows_; ++r)
    row_offset_[r] = floorMod(origin_row_ + r - shift_row_, rows_) * cols_;
}

long TraversabilityMap::cellIndex(double x, double y) const {
  if (!std::isfinite(x) || !std::isfinite(y)) return -1;
  const double inv = 1.0 / settings_.resolution;
  const double col = std::floor((x - base_x_) * inv) - origin_col_;
  const double row = std::floor((y - base_y_) * inv) - origin_row_;
  if (col < 0 || row < 0 || col >= cols_ || row >= rows_) return -1;
  return storageIndex(static_cast<int>(col), static_cast<int>(row));
}

float TraversabilityMap::at(MapLayer l, double x, double y) const {
  const long i = cellIndex(x, y);
  return i < 0 ? kNaN : cellValue(l, i);
}

Eigen::Vector2d TraversabilityMap::cellCentre(int col, int row) const {
  return {originX() + (col + 0.5) * settings_.resolution,
          originY() + (row + 0.5) * settings_.resolution};
}

std::size_t TraversabilityMap::knownCells() const {
  const auto& e = layers_[static_cast<std::size_t>(MapLayer::Elevation)];
  return static_cast<std::size_t>(
      std::count_if(e.begin(), e.end(), [](float v) { return !std::isnan(v); }));
}

std::size_t TraversabilityMap::memoryBytes() const {
  const std::size_t cells = static_cast<std::size_t>(cols_) * rows_;
  return cells * (kMapLayerCount * sizeof(float) + sizeof(Scratch) + sizeof(std::uint32_t)) +
         touched_.capacity() * sizeof(std::uint32_t) +
         cell_of_.capacity() * (sizeof(std::int32_t) + 3 * sizeof(float));
}

void TraversabilityMap::forgetCell(long i) {
  for (auto& l : layers_) l[i] = kNaN;
}

void TraversabilityMap::clear() {
  for (auto& l : layers_) std::fill(l.begin(), l.end(), kNaN);
  path_.clear();
}

void TraversabilityMap::moveTo(double x, double y) {
  if (!settings_.rolling || !std::isfinite(x) || !std::isfinite(y)) return;
  const double inv = 1.0 / settings_.resolution;
  const long col = static_cast<long>(std::floor(x * inv)) - cols_ / 2;
  const long row = static_cast<long>(std::floor(y * inv)) - rows_ / 2;
  const long dc = col - origin_col_, dr = row - origin_row_;
  if (std::abs(dc) >= cols_ || std::abs(dr) >= rows_) {
    for (auto& l : layers_) std::fill(l.begin(), l.end(), kNaN);
  } else {
    // The columns that leave on one side are the storage the entering columns reuse.
    for (long k = 0; k < std::abs(dc); ++k) {
      const long g = dc > 0 ? origin_col_ + k : origin_col_ + cols_ - 1 - k;
      const long s = floorMod(g - shift_col_, cols_);
      for (int r = 0; r < rows_; ++r) forgetCell(r * cols_ + s);
    }
    for (long k = 0; k < std::abs(dr); ++k) {
      const long g = dr > 0 ? origin_row_ + k : origin_row_ + rows_ - 1 - k;
      const long s = floorMod(g - shift_row_, rows_);
      for (int c = 0; c < cols_; ++c) forgetCell(s * cols_ + c);
    }
  }
  origin_col_ = col;
  origin_row_ = row;
  refreshIndexMaps();
}

void TraversabilityMap::unrollWindow() {
  if (startCol() == 0 && startRow() == 0) return;
  std::vector<float> tmp(static_cast<std::size_t>(cols_) * rows_);  // one layer at a time
  for (auto& l : layers_) {
    for (int r = 0; r < rows_; ++r)
      for (int c = 0; c < cols_; ++c)
        tmp[static_cast<std::size_t>(r) * cols_ + c] = l[storageIndex(c, r)];
    std::copy(tmp.begin(), tmp.end(), l.begin());  // in place: views of the layer stay valid
  }
  shift_col_ = origin_col_;
  shift_row_ = origin_row_;
  refreshIndexMaps();
}

Eigen::Isometry3d levelledFromSensor(const GroundSegmentationResult& result) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(Eigen::Vector3d(0.0, 0.0, result.sensor_height));
  T.rotate(Eigen::AngleAxisd(result.attitude_pitch, Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(result.attitude_roll, Eigen::Vector3d::UnitX()));
  return T;
}

}  // namespace pcl_terrain
