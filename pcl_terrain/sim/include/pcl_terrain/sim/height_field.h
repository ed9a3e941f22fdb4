#pragma once
/// \file height_field.h
/// \brief A digital elevation model (DEM) as a scene surface: a regular grid of heights, bilinear
/// between the nodes, intersected exactly by rays (no mesh).
///
/// World frame: metres, z up. Node (i, j) stands at (origin.x + i * resolution, origin.y + j *
/// resolution) with height heights[j * nx + i]; i grows with x, j with y. Cell (i, j) is the
/// bilinear patch over nodes (i, j), (i+1, j), (i, j+1), (i+1, j+1); a cell with a NaN (nodata)
/// corner is a hole that rays pass through.

#include <pcl_terrain/sim/primitive.h>

#include <Eigen/Core>

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace pcl_terrain::sim {

/// \brief The largest DEM accepted along either axis [nodes] (20000 x 20000 floats = 1.6 GB).
constexpr int kMaxDemNodes = 20000;
/// \brief Most nodes of a DEM in all: 64 Mi (256 MiB of float heights). A compressed or sparse
/// GeoTIFF of a few hundred bytes may claim 20000 x 20000 nodes (1.6 GB) and read without error.
constexpr std::int64_t kMaxDemTotalNodes = std::int64_t(64) * 1024 * 1024;
/// \brief Whether a grid of nx x ny nodes fits kMaxDemNodes per axis (and at least 2) and
/// kMaxDemTotalNodes in all; false with "<nx> x <ny> nodes is ..." in \a why. Asked before anything
/// is allocated (loadDem's readers) and again by HeightField::finalize().
bool demSizeFits(std::int64_t nx, std::int64_t ny, std::string& why);
/// \brief The coarsest DEM resolution accepted [m].
constexpr double kMaxDemResolution = 100.0;

/// \brief A regular grid of heights; NaN marks nodata.
struct HeightField {
  int nx = 0;                                        ///< \brief nodes along x [count]
  int ny = 0;                                        ///< \brief nodes along y [count]
  double resolution = 0.1;                           ///< \brief node spacing [m]
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< \brief world x, y of node (0, 0) [m]
  std::vector<float> heights;  ///< \brief row-major heights[j * nx + i] [m], NaN = nodata
  float z_min = 0.f;           ///< \brief lowest height [m], set by finalize()
  float z_max = 0.f;           ///< \brief highest height [m], set by finalize()

  /// \brief Height of node (i, j) [m]; NaN outside the grid or where there is no data.
  float at(int i, int j) const {
    if (i < 0 || j < 0 || i >= nx || j >= ny) return std::numeric_limits<float>::quiet_NaN();
    return heights[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) +
                   static_cast<std::size_t>(i)];
  }
  /// \brief World x, y of node (i, j) [m].
  Eigen::Vector2d node(int i, int j) const { return origin + resolution * Eigen::Vector2d(i, j); }
  /// \brief Bilinear height at world (x, y) [m]; NaN off the grid or in a cell touching nodata.
  float heightAt(double x, double y) const;
  /// \brief Upward unit normal of the bilinear surface at world (x, y); false where heightAt() is
  /// NaN.
  bool normalAt(double x, double y, Eigen::Vector3f& normal) const;
  /// \brief Checks the grid; false with the reason (sizes, resolution, no data at all, NaN/inf
  /// where the caller did not mark nodata is the loader's job). Sets z_min / z_max.
  bool finalize(std::string& error);
};

/// \brief The surface around a point of the DEM: what the per-point label is decided by.
struct SurfaceAt {
  bool valid = false;      ///< \brief the point lies on data (all nodes used are finite)
  double slope = 0.0;      ///< \brief incline of the bilinear surface at the point [rad]
  double step = 0.0;       ///< \brief largest height jump between 4-neighbour nodes around it [m]
  double roughness = 0.0;  ///< \brief RMS distance of those nodes from their best plane [m]
};

/// \brief Slope at (x, y), and step and roughness over the 4 x 4 nodes of the cell holding (x, y)
/// and its 8 neighbours (about 3 cells across: a wheel's reach at the ERC's 0.094 m).
SurfaceAt surfaceAt(const HeightField& field, double x, double y);

/// \brief Nearest hit in (t_min, t_max) of the ray with the bilinear surface: the grid walked cell
/// by cell (2D DDA), the quadratic of each cell solved. hit.face is the cell index j * (nx-1) + i,
/// hit.normal the upward surface normal at the hit.
bool intersectHeightField(const HeightField& field, const Ray& ray, float t_min, float t_max,
                          Hit& hit);

/// \brief A scene primitive for the field (SurfaceKind::Regolith; the label per point comes from
/// surfaceAt()). The primitive shares the grid, so copying scenes does not copy a large DEM.
Primitive makeHeightField(std::shared_ptr<const HeightField> field);

}  // namespace pcl_terrain::sim
