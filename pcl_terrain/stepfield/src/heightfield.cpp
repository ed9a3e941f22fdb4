#include <pcl_terrain/common/point_types.h>
#include <pcl_terrain/stepfield/heightfield.h>

#include <pcl_terrain/stepfield/impl/heightfield.hpp>

#include <pcl/impl/instantiate.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace pcl_terrain {

void Heightfield::setResolution(double resolution) {
  if (!std::isfinite(resolution) || resolution <= 0.0)
    throw std::invalid_argument("Heightfield: resolution must be finite and > 0 [m]");
  resolution_ = resolution;
}

void Heightfield::setExtent(double origin_x, double origin_y, double size_x, double size_y) {
  if (!std::isfinite(origin_x) || !std::isfinite(origin_y) || !std::isfinite(size_x) ||
      !std::isfinite(size_y) || size_x <= 0.0 || size_y <= 0.0)
    throw std::invalid_argument("Heightfield: extent must be finite with a positive size [m]");
  origin_x_ = origin_x;
  origin_y_ = origin_y;
  size_x_ = size_x;
  size_y_ = size_y;
  auto_extent_ = false;
}

void Heightfield::clear() {
  cols_ = rows_ = 0;
  num_observed_ = 0;
  count_.clear();
  max_.clear();
  mean_.clear();
  min_.clear();
  mid_.clear();
  point_cell_.clear();
}

bool Heightfield::allocate(double min_x, double min_y, double max_x, double max_y) {
  // Snap an automatic origin to a multiple of the resolution so that two frames of the same
  // scene share cell borders (the grid search bins offsets in heightfield steps).
  if (auto_extent_) {
    min_x = std::floor(min_x / resolution_) * resolution_;
    min_y = std::floor(min_y / resolution_) * resolution_;
  }
  // A fixed extent that is a whole number of cells must not gain a sliver cell from rounding.
  const double cx = std::max(1.0, std::ceil((max_x - min_x) / resolution_ - 1e-6));
  const double cy = std::max(1.0, std::ceil((max_y - min_y) / resolution_ - 1e-6));
  if (!(cx >= 1.0 && cy >= 1.0) || cx * cy > static_cast<double>(max_cells_)) {
    PCL_ERROR(
        "[pcl_terrain::Heightfield::compute] %.0f x %.0f cells exceeds the limit of %zu "
        "(set an extent or raise setMaxCells)\n",
        cx, cy, max_cells_);
    return false;
  }
  origin_x_ = min_x;
  origin_y_ = min_y;
  cols_ = static_cast<int>(cx);
  rows_ = static_cast<int>(cy);
  const std::size_t n = static_cast<std::size_t>(cols_) * rows_;
  count_.assign(n, 0u);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  max_.assign(n, nan);
  mean_.assign(n, nan);
  min_.assign(n, nan);
  mid_.assign(n, nan);
  return true;
}

std::vector<std::uint8_t> Heightfield::observedMask() const {
  std::vector<std::uint8_t> mask(count_.size());
  for (std::size_t i = 0; i < count_.size(); ++i) mask[i] = count_[i] > 0;
  return mask;
}

}  // namespace pcl_terrain

#define PCL_INSTANTIATE_PclTerrainHeightfield(T)                                \
  template bool pcl_terrain::Heightfield::compute<T>(const pcl::PointCloud<T>&, \
                                                     const pcl::Indices*);
PCL_INSTANTIATE(PclTerrainHeightfield, PCL_TERRAIN_POINT_TYPES)
