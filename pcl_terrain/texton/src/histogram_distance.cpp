#include <pcl_terrain/texton/histogram_distance.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pcl_terrain::texton {

double histogramDistance(const std::vector<float>& a, const std::vector<float>& b,
                         DistanceType type) {
  if (a.size() != b.size())
    throw std::invalid_argument("histogramDistance: histograms differ in length");
  double s = 0.0;
  switch (type) {
    case DistanceType::Euclidean:
      for (std::size_t i = 0; i < a.size(); ++i)
        s += (static_cast<double>(a[i]) - b[i]) * (static_cast<double>(a[i]) - b[i]);
      return std::sqrt(s);
    case DistanceType::Intersection:
      for (std::size_t i = 0; i < a.size(); ++i) s += std::min(a[i], b[i]);
      return std::max(0.0,
                      1.0 - s);  // float sums of a histogram with itself can exceed 1 by an ulp
    case DistanceType::ChiSquared:
      for (std::size_t i = 0; i < a.size(); ++i) {
        const double sum = static_cast<double>(a[i]) + b[i];
        if (sum > 0.0) s += (a[i] - b[i]) * (static_cast<double>(a[i]) - b[i]) / sum;
      }
      return 0.5 * s;
  }
  return s;
}

}  // namespace pcl_terrain::texton
