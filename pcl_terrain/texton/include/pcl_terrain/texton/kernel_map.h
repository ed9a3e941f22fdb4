#pragma once
/// \file kernel_map.h
/// \brief Homogeneous kernel maps (Vedaldi and Zisserman, PAMI 2012): a finite feature map whose
/// dot products approximate the chi-squared or the intersection kernel, so that a linear SVM on the
/// mapped histograms behaves like a kernel SVM on the histograms.

#include <pcl_terrain/common/enum_names.h>

#include <string>
#include <vector>

namespace pcl_terrain::texton {

/// \brief Additive kernel approximated by the map.
enum class KernelType {
  /// k(x, y) = 2 x y / (x + y); 2 - 2 sum k = chi-squared distance sum (x - y)^2 / (x + y) on
  /// normalised histograms
  Chi2,
  Intersection  ///< k(x, y) = min(x, y)
};

/// \brief The SVM kernel names of --svm-kernel and model files.
constexpr auto enumNameTable(KernelType) {
  return makeEnumNames<KernelType>("kernel", "intersection", {"chi2", "intersection"});
}

/// \brief Sampling order n of the map (2 n + 1 outputs per input value) and period L of its
/// spectrum samples. n = 2, L = 0.5 keeps the chi-squared approximation within 1.6 % of
/// max(x, y) for bins in [1e-4, 1] (k(x, x) comes out 0.985 x); the intersection kernel's spectrum
/// decays only as 1 / l^2, so the same sampling is a coarse approximation (24 % of max(x, y)),
/// a smoothed intersection kernel. Both bounds are checked in tests/texton/test_kernel_map.cpp.
constexpr int kKernelMapOrder = 2;
/// \brief See kKernelMapOrder.
constexpr double kKernelMapPeriod = 0.5;

/// \brief Appends the (2 n + 1)-value map of each entry of x (entries must be >= 0; entries <= 0
/// map to zeros) to out. Psi_0(x) = sqrt(x L kappa(0)), Psi_2j-1,2j(x) = sqrt(2 x L kappa(j L))
/// (cos, sin)(j L log x), with kappa(l) = sech(pi l) (chi2) or 2 / (pi (1 + 4 l^2)) (intersection).
void appendKernelMap(const float* x, int n, KernelType type, std::vector<float>& out,
                     int order = kKernelMapOrder, double period = kKernelMapPeriod);

}  // namespace pcl_terrain::texton
