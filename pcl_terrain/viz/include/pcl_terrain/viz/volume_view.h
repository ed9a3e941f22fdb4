#pragma once
/// \file volume_view.h
/// \brief View 2: the (d, rho_x, rho_y) space with iso-contours on planes normal to d (seed 000
/// Fig. 10/11), from an oblique camera. The one view that needs OpenGL, hence an X display.

#include <pcl_terrain/hough/plane_hough_space.h>
#include <pcl_terrain/viz/view_settings.h>

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

namespace pcl_terrain::viz {

/// \brief Distance bins that get a plane: those holding at least 5 % of the maximum, at most
/// max_planes of them spread evenly, always including bin_max's.
std::vector<int> volumeSlices(const PlaneHoughSpace& space, int max_planes = 6);

/// \brief Renders off screen into an RGB image of options.width x options.height [px].
/// Returns nullptr and sets *error to kNoDisplayMessage when no X display answers (never crashes).
vtkSmartPointer<vtkImageData> renderVolume(const PlaneHoughSpace& space,
                                           const ViewSettings& options,
                                           std::string* error = nullptr);

}  // namespace pcl_terrain::viz
