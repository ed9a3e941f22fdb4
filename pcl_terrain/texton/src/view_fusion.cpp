#include <pcl_terrain/texton/view_fusion.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pcl_terrain::texton {

std::vector<float> fuseViews(const std::vector<std::vector<float>>& views, Fusion fusion) {
  if (views.empty()) return {};
  if (views.size() == 1) return views.front();
  const std::size_t n = views.front().size();
  for (const auto& v : views)
    if (v.size() != n) throw std::invalid_argument("fuseViews: histograms differ in length");
  std::vector<double> out(n, 0.0);
  switch (fusion) {
    case Fusion::Average:
      for (const auto& v : views)
        for (std::size_t i = 0; i < n; ++i) out[i] += v[i] / static_cast<double>(views.size());
      break;
    case Fusion::Minimum:
      for (std::size_t i = 0; i < n; ++i) {
        double m = views[0][i];
        for (const auto& v : views) m = std::min<double>(m, v[i]);
        out[i] = m;
      }
      break;
    case Fusion::Subtraction:
      for (std::size_t k = 0; k + 1 < views.size(); ++k)
        for (std::size_t i = 0; i < n; ++i)
          out[i] += std::fabs(static_cast<double>(views[k][i]) - views[k + 1][i]);
      break;
  }
  double sum = 0.0;
  for (double v : out) sum += v;
  std::vector<float> h(n);
  for (std::size_t i = 0; i < n; ++i) h[i] = static_cast<float>(sum > 0.0 ? out[i] / sum : out[i]);
  return h;
}

}  // namespace pcl_terrain::texton
