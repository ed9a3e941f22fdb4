#pragma once
/// \file filter_kernel.h
/// \brief One 2-D filter and the Gaussian-family generators the banks are built from
/// (definitions as in the VGG texture code; see docs/TEXTON.md).

#include <string>
#include <vector>

namespace pcl_terrain::texton {

/// \brief A square or rectangular 2-D filter, row-major, centred on (width / 2, height / 2).
struct Kernel {
  std::string name;      ///< \brief human-readable id, e.g. "edge s=2 th=30"
  int width = 0;         ///< \brief columns [px], odd
  int height = 0;        ///< \brief rows [px], odd
  std::vector<float> w;  ///< \brief width * height weights, row 0 (dy = -height / 2) first

  /// \brief Weight at offset (dx, dy) [px] from the centre.
  float at(int dx, int dy) const {
    return w[static_cast<std::size_t>(dy + height / 2) * width + dx + width / 2];
  }
};

/// \brief Sampled 1-D Gaussian of standard deviation sigma [px] at x [px], or its derivative of
/// order 1 (-g x / sigma^2) or 2 (g (x^2 - sigma^2) / sigma^4).
double gauss1d(double sigma, double x, int order);

/// \brief Subtracts the mean, then divides by the sum of absolute values, as every VGG bank does:
/// a flat image gives zero response and every filter has the same gain.
void normaliseKernel(Kernel& k);

/// \brief Oriented filter on a support x support grid: gauss1d(3 sigma, order 0) along the rotated
/// x axis times gauss1d(sigma, order) along the rotated y axis; order 1 is an edge, 2 a bar.
/// theta [rad] rotates the sample points by [c -s; s c]. Normalised.
Kernel orientedKernel(int support, double sigma, int order, double theta);

/// \brief Isotropic Gaussian of sigma [px], normalised (so it is zero-mean inside its support).
Kernel gaussianKernel(int support, double sigma);

/// \brief Laplacian of Gaussian, (r^2 - 2 sigma^2) / sigma^4 exp(-r^2 / 2 sigma^2), sigma [px],
/// normalised.
Kernel logKernel(int support, double sigma);

/// \brief Schmid's isotropic filter cos(pi tau r / sigma) exp(-r^2 / 2 sigma^2), sigma [px],
/// normalised.
Kernel schmidKernel(int support, double sigma, double tau);

}  // namespace pcl_terrain::texton
