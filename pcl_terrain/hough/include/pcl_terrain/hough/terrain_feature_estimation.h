#pragma once
/// \file terrain_feature_estimation.h
/// \brief A pcl::Feature: per-point terrain class and local plane from a Hough vote over each
/// point's neighbourhood.

#include <pcl_terrain/common/sensor_mount.h>
#include <pcl_terrain/common/terrain_class.h>
#include <pcl_terrain/hough/terrain_point.h>

#include <pcl/features/feature.h>

namespace pcl_terrain {

/// \brief What makes a local plane drivable (defaults: the seed's Rugbot limits).
struct TerrainFeatureSettings {
  SensorMount mount;  ///< \brief where the sensor sits: the robot's up and floor in the input frame
  /// \brief a point higher or lower than this above the floor is plateau/canyon [m]
  double max_step = 0.2;
  double max_incline = 0.6109;  ///< \brief steeper local planes are obstacles [rad] (35 deg)
  /// \brief planes at least this inclined are ramps [rad] (5 deg)
  double ramp_min_incline = 0.0873;
  double max_roughness = 0.03;      ///< \brief rougher neighbourhoods are obstacles [m]
  double plane_threshold = 0.03;    ///< \brief inlier distance of the local plane [m]
  std::size_t min_neighbours = 10;  ///< \brief fewer neighbours: class unknown [count]
  /// \brief vote step of the local planes [rad] (10 deg; they are refined)
  double angular_resolution = 0.1745;
  /// \brief Throws std::invalid_argument naming a value that is negative, not finite or out of
  /// range.
  void validate() const;
};

/// \brief Per point of the input (or its indices): the dominant plane of its neighbours on the
/// search surface (setRadiusSearch or setKSearch, as every pcl::Feature), found by
/// findDominantPlane in any orientation and refined; its normal (turned up), roughness and
/// inclination, the point's height above the robot's floor, and a terrain class: obstacle if too
/// steep or too rough, ramp if inclined, plateau / canyon if above / below the floor by more than
/// max_step, else floor.
///
/// Input frame: the sensor frame of settings.mount. Use it with setInputCloud, setIndices,
/// setSearchSurface, setSearchMethod and compute() as PCL users expect.
template <typename PointInT, typename PointOutT = TerrainPoint>
class TerrainFeatureEstimation : public pcl::Feature<PointInT, PointOutT> {
 public:
  using Ptr = std::shared_ptr<TerrainFeatureEstimation<PointInT, PointOutT>>;
  using ConstPtr = std::shared_ptr<const TerrainFeatureEstimation<PointInT, PointOutT>>;
  using PointCloudOut = typename pcl::Feature<PointInT, PointOutT>::PointCloudOut;

  /// \brief Default settings (SensorMount{}: 0.5 m up, level).
  TerrainFeatureEstimation() { this->feature_name_ = "TerrainFeatureEstimation"; }

  /// \brief Every setting; throws std::invalid_argument if impossible.
  void setSettings(const TerrainFeatureSettings& settings);
  /// \brief Every setting.
  const TerrainFeatureSettings& getSettings() const { return settings_; }
  /// \brief Where the sensor sits on the robot; throws std::invalid_argument if impossible.
  void setSensorMount(const SensorMount& mount);
  /// \brief A level sensor this high above the robot's floor [m] (replaces the mount).
  void setSensorHeight(double height) {
    SensorMount m;
    m.height = height;
    setSensorMount(m);
  }

 protected:
  /// \brief Fills output[i] for every index; unknown points get NaN planes and kUnknownTerrain.
  void computeFeature(PointCloudOut& output) override;

 private:
  TerrainFeatureSettings settings_;
};

}  // namespace pcl_terrain

#ifdef PCL_NO_PRECOMPILE
#include <pcl_terrain/hough/impl/terrain_feature_estimation.hpp>
#endif
