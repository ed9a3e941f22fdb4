#include <pcl_terrain/texton/lbp.h>

#include <pcl_terrain/texton/colour_space.h>
#include <pcl_terrain/texton/histogram_distance.h>
#include <pcl_terrain/texton/preprocess.h>
#include <pcl_terrain/texton/view_fusion.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace pcl_terrain::texton {

std::vector<float> lbpHistogram(const GrayImage& image, const std::vector<int>& radii) {
  std::vector<float> out;
  for (int R : radii) {
    const int P = 8 * R;
    std::vector<double> dx(P), dy(P);
    for (int p = 0; p < P; ++p) {
      dx[p] = R * std::cos(2.0 * M_PI * p / P);
      dy[p] = -R * std::sin(2.0 * M_PI * p / P);
    }
    std::vector<double> h(P + 2, 0.0);
    double count = 0.0;
    std::vector<int> bits(P);
    for (int y = R; y < image.height - R; ++y)
      for (int x = R; x < image.width - R; ++x) {
        const float c = image.at(x, y);
        for (int p = 0; p < P; ++p) {
          const double fx = x + dx[p], fy = y + dy[p];
          const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
          const int x1 = std::min(x0 + 1, image.width - 1), y1 = std::min(y0 + 1, image.height - 1);
          const double ax = fx - x0, ay = fy - y0;
          const double g = (1 - ay) * ((1 - ax) * image.at(x0, y0) + ax * image.at(x1, y0)) +
                           ay * ((1 - ax) * image.at(x0, y1) + ax * image.at(x1, y1));
          // A small tolerance: interpolated neighbours equal to the centre up to rounding count as
          // >=.
          bits[p] = g >= c - 1e-6 ? 1 : 0;
        }
        int transitions = 0, ones = 0;
        for (int p = 0; p < P; ++p) {
          transitions += bits[p] != bits[(p + 1) % P];
          ones += bits[p];
        }
        h[transitions <= 2 ? ones : P + 1] += 1.0;
        count += 1.0;
      }
    if (count == 0.0) return {};
    for (double v : h) out.push_back(static_cast<float>(v / count / radii.size()));
  }
  return out;
}

bool LbpClassifier::train(const std::vector<TextonSample>& samples) {
  histograms_.clear();
  labels_.clear();
  for (const auto& s : samples) {
    std::vector<float> h = histogram(s.views);
    if (h.empty()) return false;
    histograms_.push_back(std::move(h));
    labels_.push_back(s.label);
  }
  return !histograms_.empty();
}

std::vector<float> LbpClassifier::histogram(const std::vector<ColourImage>& views) const {
  std::vector<std::vector<float>> hs;
  for (const auto& v : views) {
    std::vector<float> h = lbpHistogram(downsample(toGray(v), downsample_), radii_);
    if (h.empty()) return {};
    hs.push_back(std::move(h));
  }
  return fuseViews(hs, Fusion::Average);
}

TextonResult LbpClassifier::classify(const std::vector<ColourImage>& views) const {
  const std::vector<float> h = histogram(views);
  if (h.empty() || histograms_.empty()) return {};
  return nearestClasses(h, histograms_, labels_, DistanceType::ChiSquared);
}

}  // namespace pcl_terrain::texton
