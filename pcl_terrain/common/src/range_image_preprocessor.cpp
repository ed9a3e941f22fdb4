#include <pcl_terrain/common/point_types.h>
#include <pcl_terrain/common/range_image_preprocessor.h>
#include <pcl_terrain/common/impl/range_image_preprocessor.hpp>

#include <pcl/impl/instantiate.hpp>

#include <cmath>
#include <stdexcept>

#define PCL_INSTANTIATE_PclTerrainRangeImagePreprocessor(T) \
  template class pcl_terrain::RangeImagePreprocessor<T>;
PCL_INSTANTIATE(PclTerrainRangeImagePreprocessor, PCL_TERRAIN_POINT_TYPES)

namespace pcl_terrain {

void RangeImageSettings::validate() const {
  for (const PixelRect& m : masks)
    if (m.width < 0 || m.height < 0)
      throw std::invalid_argument("range image: mask rectangle sizes must be >= 0 [px]");
  if (!std::isfinite(jump_absolute) || !std::isfinite(jump_relative) || jump_absolute < 0 ||
      jump_relative < 0)
    throw std::invalid_argument(
        "range image: jump threshold parts must be finite and >= 0 [m, m/m]");
  if (!(mixed_margin >= 0.0 && mixed_margin <= 1.0))
    throw std::invalid_argument("range image: mixed margin must be in [0, 1]");
  if (smoothing < 1 || smoothing % 2 == 0)
    throw std::invalid_argument("range image: smoothing kernel must be odd and >= 1 [px]");
}

}  // namespace pcl_terrain
