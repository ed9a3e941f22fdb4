#pragma once
/// \file view_settings.h
/// \brief What every view needs besides its data: size, title, thresholds and the decision overlay.

#include <pcl_terrain/hough/decision_thresholds.h>
#include <pcl_terrain/hough/plane_hough_space.h>
#include <pcl_terrain/hough/terrain_classification.h>

#include <optional>
#include <pcl_terrain/common/status.h>

#include <string>

namespace pcl_terrain::viz {

/// \brief The decision of Algorithm 3 as the overlay prints it: each test value against its
/// threshold.
struct DecisionSummary {
  Status status = Status::Error;  ///< \brief how the classification went
  std::string terrain_class;      ///< \brief class name (meaningful when status is ok)
  bool passable = false;          ///< \brief drivable under the passability limits
  double floor_fraction = 0.0;    ///< \brief hits(floor bin) / #PC, tested > t_h [fraction]
  double t_h = 0.0;               ///< \brief floor threshold [fraction]
  std::size_t peak_bins = 0;      ///< \brief bins above t_m * max, tested < t_n [count]
  int t_n = 0;                    ///< \brief peakedness threshold [count]
  double max_fraction = 0.0;      ///< \brief hits(bin_max) / #PC, tested > t_p [fraction]
  double t_p = 0.0;               ///< \brief dominance threshold [fraction]
  std::size_t points = 0;         ///< \brief #PC, finite points that voted [count]
};

/// \brief Builds the summary from a classification and the thresholds it was made with.
DecisionSummary summarize(const TerrainClassification& result,
                          const DecisionThresholds& thresholds);

/// \brief Options shared by all views.
struct ViewSettings {
  int width = 1024;               ///< \brief image width [px]
  int height = 640;               ///< \brief image height [px]
  std::string title;              ///< \brief names the input (file name or scene)
  DecisionThresholds thresholds;  ///< \brief t_m and t_n drive the pictures; t_h, t_p the overlay
  HoughBin floor_bin;             ///< \brief the robot's own floor bin, framed (invalid: none)
  std::optional<DecisionSummary> decision;  ///< \brief overlay in the corner when set (--classify)
};

/// \brief The floor bin of a space for a sensor height [m]: rho = (0, 0), d = -height. Invalid if
/// outside.
HoughBin floorBinOf(const PlaneHoughSpace& space, double sensor_height);

}  // namespace pcl_terrain::viz
