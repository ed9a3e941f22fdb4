#include "pcl_terrain/ground/dtm_raster.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace pcl_terrain {

void DtmSettings::validate() const {
  if (!(std::isfinite(cell_size) && cell_size > 0.0))
    throw std::invalid_argument("dtm cell_size must be a finite value > 0 m");
  if (!(std::isfinite(search_radius) && search_radius >= 0.0))
    throw std::invalid_argument("dtm search_radius must be a finite value >= 0 m (0: 3 cells)");
  if (!(std::isfinite(power) && power > 0.0))
    throw std::invalid_argument("dtm power must be a finite value > 0");
  if (max_cells == 0) throw std::invalid_argument("dtm max_cells must be at least 1");
}

void DtmRaster::geotransform(double gt[6]) const {
  gt[0] = west;
  gt[1] = cell_size;
  gt[2] = 0.0;
  gt[3] = north;
  gt[4] = 0.0;
  gt[5] = -cell_size;
}

bool buildDtm(const std::vector<Eigen::Vector3d>& ground, const DtmSettings& settings,
              DtmRaster& dtm, std::string& error) {
  dtm = DtmRaster();
  settings.validate();
  const double cell = settings.cell_size, radius = settings.radius();
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  std::vector<const Eigen::Vector3d*> points;
  points.reserve(ground.size());
  for (const Eigen::Vector3d& p : ground) {
    if (!p.allFinite()) continue;
    lo = lo.cwiseMin(p.head<2>());
    hi = hi.cwiseMax(p.head<2>());
    points.push_back(&p);
  }
  if (points.empty()) {
    error = "no ground point to build a DTM from";
    return false;
  }
  const double west = std::floor(lo.x() / cell) * cell, south = std::floor(lo.y() / cell) * cell;
  const double east = std::max(std::ceil(hi.x() / cell) * cell, west + cell),
               north = std::max(std::ceil(hi.y() / cell) * cell, south + cell);
  const double columns = std::round((east - west) / cell),
               rows = std::round((north - south) / cell);
  if (columns * rows > static_cast<double>(settings.max_cells)) {
    error = "a DTM of " + std::to_string(static_cast<long long>(columns)) + " x " +
            std::to_string(static_cast<long long>(rows)) + " cells exceeds the limit of " +
            std::to_string(settings.max_cells) + " (a coarser --dtm-resolution?)";
    return false;
  }
  dtm.west = west;
  dtm.north = north;
  dtm.cell_size = cell;
  dtm.width = static_cast<int>(columns);
  dtm.height = static_cast<int>(rows);
  dtm.heights.assign(std::size_t(dtm.width) * dtm.height, std::numeric_limits<float>::quiet_NaN());

  // Buckets of the search radius over the extent: a cell looks at the 3 x 3 buckets around it.
  const double bucket = radius;
  const int bw = static_cast<int>(std::ceil((east - west) / bucket)) + 1,
            bh = static_cast<int>(std::ceil((north - south) / bucket)) + 1;
  std::vector<std::vector<const Eigen::Vector3d*>> buckets(std::size_t(bw) * bh);
  auto bucketOf = [&](double x, double y, int& bx, int& by) {
    bx = std::clamp(static_cast<int>((x - west) / bucket), 0, bw - 1);
    by = std::clamp(static_cast<int>((y - south) / bucket), 0, bh - 1);
  };
  for (const Eigen::Vector3d* p : points) {
    int bx, by;
    bucketOf(p->x(), p->y(), bx, by);
    buckets[std::size_t(by) * bw + bx].push_back(p);
  }
  const double r2 = radius * radius, half_power = 0.5 * settings.power;
  for (int row = 0; row < dtm.height; ++row)
    for (int col = 0; col < dtm.width; ++col) {
      const Eigen::Vector2d c = dtm.centre(col, row);
      int bx, by;
      bucketOf(c.x(), c.y(), bx, by);
      double sum_w = 0.0, sum_wz = 0.0;
      bool exact = false;
      for (int y = std::max(0, by - 1); y <= std::min(bh - 1, by + 1) && !exact; ++y)
        for (int x = std::max(0, bx - 1); x <= std::min(bw - 1, bx + 1) && !exact; ++x)
          for (const Eigen::Vector3d* p : buckets[std::size_t(y) * bw + x]) {
            const double d2 = (p->head<2>() - c).squaredNorm();
            if (d2 > r2) continue;
            if (d2 < 1e-12) {  // on the centre: its own height, not a division by zero
              sum_w = 1.0;
              sum_wz = p->z();
              exact = true;
              break;
            }
            const double w = 1.0 / std::pow(d2, half_power);
            sum_w += w;
            sum_wz += w * p->z();
          }
      if (sum_w > 0.0)
        dtm.heights[std::size_t(row) * dtm.width + col] = static_cast<float>(sum_wz / sum_w);
    }
  return true;
}

}  // namespace pcl_terrain
