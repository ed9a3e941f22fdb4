#pragma once
// The RANSAC-plane baseline's one call into PCL, pcl::SACSegmentation, lives in the tool's plugin
// libpcl_terrain_eval_baselines.so (ransac_baseline.cpp): PCL's segmentation library and the
// algorithm libraries under it (128,000 relocations before main) are loaded by the runs that use
// the baseline, not by --version or a --results run (issue 28).
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <string>
#include <vector>

namespace pcl_terrain::apps {

/// \brief The largest plane pcl::SACSegmentation (SACMODEL_PLANE, SAC_RANSAC, optimised
///        coefficients) finds in a cloud.
struct RansacPlaneFit {
  std::vector<float> coefficients;  ///< \brief a, b, c, d of a x + b y + c z + d = 0; empty: none
  std::size_t inliers = 0;          ///< \brief points within the distance of that plane [count]
};

/// \brief The plugin's function that fits: points, inlier distance [m], iterations, the result.
using FitRansacPlaneFn = void (*)(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr&, double, int,
                                  RansacPlaneFit&);

/// \brief The plugin's fitting function, loaded on the first call; nullptr with the loader's
///        reason in \a error when the plugin cannot be loaded.
FitRansacPlaneFn ransacPlaneFitter(std::string& error);

}  // namespace pcl_terrain::apps
