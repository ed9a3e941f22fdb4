#pragma once
/// \file sensor_model.h
/// \brief Range sensors: resolution, field of view, range limits and their failure modes.

#include <string>
#include <vector>

namespace pcl_terrain::sim {

/// \brief How pixels map to rays.
enum class Projection {
  Pinhole,  ///< camera: width x height pixels over hfov x vfov, x forward
  /// multi-beam LiDAR: `width` azimuth steps over 360 deg, `height` beams from vfov_top to
  /// vfov_bottom
  Spinning,
};

/// \brief Parameters of one range sensor. Angles in degrees (this is a tool-facing description).
struct SensorModel {
  std::string name;  ///< \brief "sr3000", "stereo_stoc", "lidar64", "usarsim_tof"
  Projection projection = Projection::Pinhole;  ///< \brief pixel-to-ray mapping
  int width = 176;                              ///< \brief columns [px] (Spinning: azimuth steps)
  int height = 144;                             ///< \brief rows [px] (Spinning: beams)
  double hfov_deg = 47.0;          ///< \brief Pinhole horizontal field of view, (0, 180) [deg]
  double vfov_deg = 39.0;          ///< \brief Pinhole vertical field of view, (0, 180) [deg]
  double vfov_top_deg = 2.0;       ///< \brief Spinning: elevation of the top beam [deg]
  double vfov_bottom_deg = -24.8;  ///< \brief Spinning: elevation of the bottom beam [deg]
  double min_range = 0.6;          ///< \brief nearest return [m] (stereo: depth)
  double max_range = 7.5;          ///< \brief farthest return [m] (ToF: the ambiguity range)
  bool range_is_depth = false;     ///< \brief stereo measures depth along x, others the ray length
  double noise_base = 0.0;         ///< \brief range/depth noise sigma at 0 m [m]
  double noise_linear = 0.0;       ///< \brief sigma growth per metre [m/m] (ToF)
  /// \brief sigma growth per metre squared [1/m] (stereo: sigma ~ z^2)
  double noise_quadratic = 0.0;
  /// \brief chance a pixel at a depth edge blends both sides [0, 1]
  double mixed_pixel_probability = 0.0;
  double mixed_pixel_jump = 0.15;  ///< \brief range jump to a neighbour that makes a depth edge [m]
  double min_amplitude = 0.0;  ///< \brief ToF: no return if reflectivity / range^2 is below [1/m^2]
  /// \brief stereo: a pixel returns with the surface's texture probability
  bool needs_texture = false;
  double dropout = 0.0;  ///< \brief independent chance of losing a return [0, 1]
  /// \brief ToF bright-sunlight failure strength [0, 1]: share of corrupted pixels
  double sunlight = 0.0;
  /// \brief no return at grazing incidence beyond this angle [deg]
  double incidence_cutoff_deg = 85.0;

  /// \brief Number of pixels.
  std::size_t size() const {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  }
  /// \brief Throws std::invalid_argument naming the first impossible value (FOV >= 180, sizes <= 0,
  /// ...).
  void validate() const;
};

/// \brief Built-in sensors: sr3000 (SwissRanger SR-3000), stereo_stoc (Videre STOC), lidar64
/// (64-beam spinning LiDAR, 0.2 deg azimuth), usarsim_tof (48 x 40 ToF like seed 001's small
/// clouds).
std::vector<std::string> sensorNames();
/// \brief The named sensor; throws std::invalid_argument("unknown sensor 'x'") otherwise.
SensorModel makeSensor(const std::string& name);

}  // namespace pcl_terrain::sim
