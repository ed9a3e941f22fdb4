#pragma once
/// \file cloud_view.h
/// \brief View 4: the cloud coloured by per-point labels, seen from the sensor. Needs no display.
///
/// A pinhole at the sensor origin looking along +x of the sensor frame (x forward, y left, z up):
/// exactly what the range camera saw. Points are splatted with a z-buffer (nearest wins) and
/// shaded by range so the geometry stays readable; axes are azimuth (left positive) and elevation.

#include <pcl_terrain/viz/canvas.h>
#include <pcl_terrain/viz/view_settings.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>

namespace pcl_terrain::viz {

/// \brief Label of a point that is not on the winning plane.
constexpr std::uint32_t kLabelOther = 0;
/// \brief Label of a point on the classifier's winning (refined) plane.
constexpr std::uint32_t kLabelPlane = 1;

/// \brief Where the cloud is drawn.
struct CloudViewLayout {
  Rect plot;                ///< \brief image area [px]
  double az_max = 0.0;      ///< \brief azimuth at plot.x0 [deg]
  double el_max = 0.0;      ///< \brief elevation at plot.y0 [deg]
  double px_per_deg = 1.0;  ///< \brief scale, equal on both axes [px/deg]
};

/// \brief Renders the labelled cloud (sensor frame [m]); plane_passable picks the plane's colour.
Canvas renderCloudView(const pcl::PointCloud<pcl::PointXYZL>& cloud, const ViewSettings& options,
                       bool plane_passable, CloudViewLayout* layout = nullptr);

}  // namespace pcl_terrain::viz
