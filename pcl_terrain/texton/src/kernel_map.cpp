#include <pcl_terrain/texton/kernel_map.h>

#include <cmath>
#include <stdexcept>

namespace pcl_terrain::texton {
namespace {

// The kernel's signature: its spectrum at frequency l (VZ 2012, table 1).
double kappa(KernelType type, double l) {
  return type == KernelType::Chi2 ? 1.0 / std::cosh(M_PI * l) : 2.0 / (M_PI * (1.0 + 4.0 * l * l));
}

}  // namespace

void appendKernelMap(const float* x, int n, KernelType type, std::vector<float>& out, int order,
                     double period) {
  // The spectrum samples do not depend on x: computed once per call.
  double amp[8];
  if (order < 0 || order > 7)
    throw std::invalid_argument("appendKernelMap: order must be in [0, 7]");
  for (int j = 0; j <= order; ++j) amp[j] = (j == 0 ? 1.0 : 2.0) * period * kappa(type, j * period);
  for (int i = 0; i < n; ++i) {
    const double v = x[i];
    if (!(v > 0.0)) {
      out.insert(out.end(), 2 * order + 1, 0.0f);
      continue;
    }
    const double lv = std::log(v);
    out.push_back(static_cast<float>(std::sqrt(v * amp[0])));
    for (int j = 1; j <= order; ++j) {
      const double a = std::sqrt(v * amp[j]);
      out.push_back(static_cast<float>(a * std::cos(j * period * lv)));
      out.push_back(static_cast<float>(a * std::sin(j * period * lv)));
    }
  }
}

}  // namespace pcl_terrain::texton
