#include <pcl_terrain/texton/texton_histogram.h>

#include <algorithm>
#include <stdexcept>

namespace pcl_terrain::texton {

void softBinWeights(const float* d, int k, float* w) {
  if (k <= 1) {
    if (k == 1) w[0] = 1.0f;
    return;
  }
  double sum = 0.0;
  for (int i = 0; i < k; ++i) sum += d[i];
  for (int i = 0; i < k; ++i)
    w[i] = sum > 0.0 ? static_cast<float>((1.0 - d[i] / sum) / (k - 1)) : 1.0f / k;
}

std::vector<float> textonHistogram(const TextonDictionary& dictionary,
                                   const ResponseImage& responses, BinMode mode,
                                   int soft_neighbours) {
  const int knn = mode == BinMode::Hard ? 1 : std::min(soft_neighbours, dictionary.size());
  std::vector<int> idx;
  std::vector<float> d2;
  dictionary.nearest(responses, knn, idx, d2);
  if (idx.empty()) return {};
  std::vector<double> h(dictionary.size(), 0.0);
  const std::size_t n = responses.pixels();
  std::vector<float> w(knn);
  for (std::size_t p = 0; p < n; ++p) {
    if (knn == 1) {
      h[idx[p]] += 1.0;
      continue;
    }
    softBinWeights(d2.data() + p * knn, knn, w.data());
    for (int j = 0; j < knn; ++j) h[idx[p * knn + j]] += w[j];
  }
  std::vector<float> out(h.size());
  for (std::size_t i = 0; i < h.size(); ++i) out[i] = static_cast<float>(h[i] / n);
  return out;
}

std::vector<int> textonMap(const TextonDictionary& dictionary, const ResponseImage& responses) {
  std::vector<int> idx;
  std::vector<float> d2;
  dictionary.nearest(responses, 1, idx, d2);
  return idx;
}

}  // namespace pcl_terrain::texton
