#pragma once
/// \file dtm_raster.h
/// \brief A digital terrain model (DTM) from labelled ground points: a north-up raster of the
/// ground height, interpolated by inverse distance, NaN where no ground point is within reach.
///
/// World coordinates stay double throughout (a UTM northing needs it); the raster's corners are
/// multiples of the cell size, so the DTMs of neighbouring tiles share their grid.

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace pcl_terrain {

/// \brief How buildDtm() interpolates.
struct DtmSettings {
  double cell_size = 1.0;  ///< \brief raster cell (pixel) size [m], > 0
  /// \brief ground points farther from a cell centre than this never count for it [m]; 0 means
  /// 3 * cell_size. A cell with none within reach is NaN (nodata): under a building wider than
  /// twice the radius, in gaps.
  double search_radius = 0.0;
  double power = 2.0;           ///< \brief inverse-distance weight exponent (1 / d^power), > 0
  std::size_t max_cells = 1e8;  ///< \brief largest raster accepted [cells]
  /// \brief Throws std::invalid_argument naming the setting for an impossible value.
  void validate() const;
  /// \brief search_radius with the 0 default resolved [m].
  double radius() const { return search_radius > 0.0 ? search_radius : 3.0 * cell_size; }
};

/// \brief A north-up ground-height raster: row 0 is the northern edge.
struct DtmRaster {
  double west = 0.0;           ///< \brief x of the raster's western edge [m, the points' CRS]
  double north = 0.0;          ///< \brief y of the raster's northern edge [m]
  double cell_size = 1.0;      ///< \brief pixel size [m]
  int width = 0;               ///< \brief columns (west to east) [cells]
  int height = 0;              ///< \brief rows (north to south) [cells]
  std::vector<float> heights;  ///< \brief width * height ground heights, row-major [m]; NaN nodata
  /// \brief GDAL's geotransform of the raster (pixel corners): x = gt[0] + col * gt[1],
  /// y = gt[3] + row * gt[5], gt[5] = -cell_size.
  void geotransform(double gt[6]) const;
  /// \brief Centre of cell (col, row) [m].
  Eigen::Vector2d centre(int col, int row) const {
    return {west + (col + 0.5) * cell_size, north - (row + 0.5) * cell_size};
  }
};

/// \brief Builds the DTM of \a ground (world x, y, z of the ground points, double [m]): extent the
/// points' bounds, widened to multiples of cell_size; each cell the inverse-distance weighted mean
/// height of the ground points within settings.radius() of its centre (a point on the centre
/// gives its own height), NaN where there is none.
/// \return false with the reason (no finite point, a raster beyond max_cells); \a dtm is then empty
bool buildDtm(const std::vector<Eigen::Vector3d>& ground, const DtmSettings& settings,
              DtmRaster& dtm, std::string& error);

}  // namespace pcl_terrain
