#pragma once
/// \file winn_bank.h
/// \brief The 17-D filter bank of Winn et al. (ICCV 2005) that TextonBoost clusters into textons.

#include <pcl_terrain/texton/colour_image.h>

namespace pcl_terrain::texton {

/// \brief Responses per pixel, in this order: Gaussians of sigma 1, 2, 4 [px] on L, a and b (9;
/// CIE L*a*b* / 100 as convertColour gives it); x and y derivatives of Gaussians of sigma 2 and 4
/// on L (4); Laplacians of Gaussians of sigma 1, 2, 4, 8 on L (4). Derivatives and Laplacians are
/// central differences of the Gaussian-blurred plane (our choice; Winn's code samples the
/// derivative kernels), scaled by sigma and sigma^2 so that every scale answers an edge alike.
ResponseImage winnResponses(const ColourImage& photo);

/// \brief Responses per pixel of winnResponses().
constexpr int kWinnDims = 17;

}  // namespace pcl_terrain::texton
