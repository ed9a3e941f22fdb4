#include <pcl_terrain/stepfield/offset_binner.h>

#include <cmath>

namespace pcl_terrain {

bool OffsetBinner::setBound(double bound) {
  fast_valid_ = std::isfinite(bound) && bound >= 0.0 && bound <= 1e6 * cell_;
  bound_ = fast_valid_ ? bound : 0.0;
  // Worst rounding, in steps, between the estimate, the reference and the exact remainder; each
  // operation errs by at most half an ulp (2^-53 relative): k * cell and the subtraction
  // (|v| + 3 cell) / step; the product by 1 / step and 1 / step itself 4 ratio; the reference's
  // fmod + cell for negative v and its division 2 ratio; both + 1e-9 2 (ratio + 1). The margin is
  // 16 times their sum, still far below the 1e-9 nudge that keeps lattice points off the borders.
  const double ulp = std::ldexp(1.0, -53);
  margin_ = 16.0 * ulp * ((fast_valid_ ? bound + 3.0 * cell_ : 0.0) / step_ + 8.0 * ratio_ + 2.0);
  top_ = ratio_ - margin_;
  return fast_valid_;
}

}  // namespace pcl_terrain
