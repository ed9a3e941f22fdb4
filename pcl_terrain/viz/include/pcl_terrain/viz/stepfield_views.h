#pragma once
/// \file stepfield_views.h
/// \brief The stepfield pipeline's pictures (seed 003): heightfield, masked Sobel edges, grid Radon
/// accumulator (Fig. 5) and the block model. Drawn in memory like the histogram; needs no display.
///
/// Built only when the stepfield module is (PCL_TERRAIN_VIZ_HAS_STEPFIELD). The three map views
/// share one top view of the robot frame: x [m] to the right, y [m] upward (left of the robot is
/// up), equal scale on both axes, one heightfield cell = a whole number of pixels when it fits.

#include <pcl_terrain/stepfield/block_terrain_model.h>
#include <pcl_terrain/stepfield/grid_radon_transform.h>
#include <pcl_terrain/stepfield/height_levels.h>
#include <pcl_terrain/stepfield/heightfield.h>
#include <pcl_terrain/stepfield/masked_sobel.h>
#include <pcl_terrain/viz/canvas.h>
#include <pcl_terrain/viz/view_settings.h>

#include <Eigen/Core>

#include <vector>

namespace pcl_terrain::viz {

/// \brief Where the cells of a heightfield-shaped map go.
struct GridMapLayout {
  Rect plot;                              ///< \brief the map area [px]
  int cols = 0, rows = 0;                 ///< \brief heightfield cells along x and y
  double px_per_cell = 1.0;               ///< \brief scale [px per cell], whole when >= 1
  double origin_x = 0.0, origin_y = 0.0;  ///< \brief lower-left corner of the map [m]
  double resolution = 0.006;              ///< \brief heightfield cell [m]
  Rect legend;                            ///< \brief the colour bar [px]
  /// \brief Pixels of cell (ix, iy) (iy = 0 is the bottom row); empty below one pixel per cell.
  Rect cell(int ix, int iy) const;
  /// \brief Pixel position of a point (x, y) [m] of the heightfield's frame.
  Eigen::Vector2d toPixel(double x, double y) const;
};

/// \brief Layout of a map of the field's grid; throws std::invalid_argument on an empty field or
/// an image too small for the axes.
GridMapLayout gridMapLayout(const Heightfield& field, const ViewSettings& options);
/// \brief Layout of a map of cols x rows cells of resolution [m] from (origin_x, origin_y) [m].
GridMapLayout gridMapLayout(double origin_x, double origin_y, int cols, int rows, double resolution,
                            const ViewSettings& options);
/// \brief Options sized so that the map gets a whole number of pixels per cell and at most about
/// max_plot_px pixels along its longer side (the tool's default image size).
ViewSettings sizedForField(ViewSettings options, const Heightfield& field, int max_plot_px = 900);

/// \brief (a) Heightfield colour map of statistic s: height ramp over the observed range, legend in
/// mm, unobserved cells palette::kUnobserved.
Canvas renderHeightfield(const Heightfield& field, const ViewSettings& options,
                         CellStatistic s = CellStatistic::Max);
/// \brief (b) Masked Sobel edge image: strength below threshold [m] in the histogram's grey scale,
/// edge cells white, unobserved cells palette::kUnobserved.
Canvas renderEdges(const Heightfield& field, const EdgeImage& edges, double threshold,
                   const ViewSettings& options);

/// \brief Where the accumulator slices go: a mosaic of numTheta() slices, theta increasing row by
/// row; inside a slice X_grid runs downward and Y_grid to the right (the slice() order).
struct AccumulatorLayout {
  Rect plot;                     ///< \brief the whole mosaic [px]
  int slice_cols = 0;            ///< \brief slices per mosaic row
  int slice_rows = 0;            ///< \brief mosaic rows
  int entry_px = 1;              ///< \brief side of one entry [px]
  int offsets = 0;               ///< \brief entries per slice side (15 by default)
  int pitch_x = 0, pitch_y = 0;  ///< \brief distance between slice origins [px]
  int label_h = 0;               ///< \brief height of the theta label above each slice [px]
  Rect legend;                   ///< \brief the grey bar [px]
  /// \brief Pixels of slice it (entries only, not its label).
  Rect slice(int it) const;
  /// \brief Pixels of entry (it, ix, iy).
  Rect entry(int it, int ix, int iy) const;
};

/// \brief Mosaic layout with the largest whole entry size that fits; throws std::invalid_argument
/// if the image cannot give every entry a pixel.
AccumulatorLayout accumulatorLayout(const GridRadonTransform& transform,
                                    const ViewSettings& options);
/// \brief (c) The accumulator as in seed 003 Fig. 5: one linear grey scale for all slices (black 0,
/// light grey the maximum), the winning slice framed palette::kWinnerSlice and its winning entry
/// palette::kWinnerCell, each slice titled with its theta [deg].
Canvas renderAccumulator(const GridRadonTransform& transform, const ViewSettings& options);

/// \brief (d) Top view of the blocks over the field's extent: each block a square of its side
/// rotated by its theta, coloured by its nearest level (palette::levelColour), over the observed
/// cells in palette::kObserved; a legend of the levels with their block counts. Blocks are drawn a
/// pixel short of their side so that neighbours stay apart.
Canvas renderBlocks(const Heightfield& field, const std::vector<Block>& blocks,
                    const HeightLevels& levels, const ViewSettings& options);

/// \brief Top view of a block map (pcl_terrain_map --map): the map's blocks (map frame) coloured by
/// their nearest level as in renderBlocks, the robot's path through the frames as a line with a dot
/// per frame and the last pose as an arrow, a legend of the levels with their block counts.
Canvas renderBlockMap(const std::vector<Block>& blocks, const HeightLevels& levels,
                      const std::vector<Eigen::Vector3d>& path, const ViewSettings& options);

}  // namespace pcl_terrain::viz
