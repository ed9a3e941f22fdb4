#include "pcl_terrain/hough/hough_space_settings.h"

#include <stdexcept>
#include <string>

namespace pcl_terrain {

namespace {
void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("HoughSpaceSettings: " + what);
}
bool holdsSample(double lo, double hi, double step) {
  return std::floor(hi / step + 1e-9) >= std::ceil(lo / step - 1e-9);
}
}  // namespace

void HoughSpaceSettings::validate() const {
  const double limit = deg2rad(90.0) - 1e-9;
  require(std::isfinite(angular_resolution) && angular_resolution > 0.0,
          "angular resolution must be > 0");
  require(angular_resolution <= deg2rad(90.0), "angular resolution must be <= 90 deg");
  require(std::isfinite(rho_x_min) && std::isfinite(rho_x_max) && rho_x_min <= rho_x_max,
          "rho_x range must satisfy min <= max");
  require(std::isfinite(rho_y_min) && std::isfinite(rho_y_max) && rho_y_min <= rho_y_max,
          "rho_y range must satisfy min <= max");
  require(std::abs(rho_x_min) < limit && std::abs(rho_x_max) < limit, "|rho_x| must be < 90 deg");
  require(std::abs(rho_y_min) < limit && std::abs(rho_y_max) < limit, "|rho_y| must be < 90 deg");
  require(holdsSample(rho_x_min, rho_x_max, angular_resolution),
          "rho_x range holds no multiple of the angular resolution");
  require(holdsSample(rho_y_min, rho_y_max, angular_resolution),
          "rho_y range holds no multiple of the angular resolution");
  require(std::isfinite(d_resolution) && d_resolution > 0.0, "distance resolution must be > 0");
  require(std::isfinite(d_min) && std::isfinite(d_max) && d_min < d_max,
          "distance range must satisfy min < max");
  require((d_max - d_min) / d_resolution <= 4096.0 + 1e-6, "more than 4096 distance bins");
  require((std::floor(1.0 / angular_resolution * deg2rad(180.0)) + 1) *
                  (std::floor(1.0 / angular_resolution * deg2rad(180.0)) + 1) *
                  std::ceil((d_max - d_min) / d_resolution - 1e-9) <=
              5e7,
          "more than 5e7 bins: use a coarser resolution");
}

}  // namespace pcl_terrain
