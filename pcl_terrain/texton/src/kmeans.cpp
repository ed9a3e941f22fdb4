#include <pcl_terrain/texton/kmeans.h>

#include <algorithm>
#include <limits>
#include <random>
#include <stdexcept>

namespace pcl_terrain::texton {
namespace {

float dist2(const float* a, const float* b, int d) {
  float s = 0.0f;
  for (int i = 0; i < d; ++i) {
    const float t = a[i] - b[i];
    s += t * t;
  }
  return s;
}

// Uniform in [0, 1) from the raw engine output: std::uniform_real_distribution is
// implementation-defined, this is the same on every standard library.
double uniform01(std::mt19937& rng) {
  return (rng() >> 8) * (1.0 / 16777216.0);
}

}  // namespace

int nearestCentre(const float* point, const std::vector<float>& centres, int dims,
                  float* squared_distance) {
  const int k = static_cast<int>(centres.size() / dims);
  int best = -1;
  float bd = std::numeric_limits<float>::max();
  for (int c = 0; c < k; ++c) {
    const float d = dist2(point, centres.data() + static_cast<std::size_t>(c) * dims, dims);
    if (d < bd) {
      bd = d;
      best = c;
    }
  }
  if (squared_distance) *squared_distance = bd;
  return best;
}

std::vector<float> kmeans(const std::vector<float>& data, int dims, const KMeansSettings& params) {
  if (dims <= 0 || params.k <= 0)
    throw std::invalid_argument("kmeans: dims and k must be positive");
  const std::size_t n = data.size() / dims;
  if (n == 0) return {};
  std::mt19937 rng(params.seed);
  const auto row = [&](std::size_t i) { return data.data() + i * dims; };

  // k-means++: each next centre drawn with probability proportional to D^2.
  std::vector<float> centres;
  std::vector<float> d2(n, std::numeric_limits<float>::max());
  std::size_t pick = std::min<std::size_t>(static_cast<std::size_t>(uniform01(rng) * n), n - 1);
  for (int c = 0; c < params.k; ++c) {
    centres.insert(centres.end(), row(pick), row(pick) + dims);
    double total = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      d2[i] = std::min(d2[i], dist2(row(i), row(pick), dims));
      total += d2[i];
    }
    if (c + 1 == params.k || total <= 0.0) break;  // total 0: every point already is a centre
    double target = uniform01(rng) * total;
    pick = n - 1;
    for (std::size_t i = 0; i < n; ++i) {
      target -= d2[i];
      if (target < 0.0 && d2[i] > 0.0f) {
        pick = i;
        break;
      }
    }
  }
  const int k = static_cast<int>(centres.size() / dims);

  // Lloyd iterations.
  std::vector<int> assign(n, -1);
  std::vector<double> sum(static_cast<std::size_t>(k) * dims);
  std::vector<std::size_t> count(k);
  std::vector<float> dist(n);
  for (int it = 0; it < params.max_iterations; ++it) {
    bool changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      const int a = nearestCentre(row(i), centres, dims, &dist[i]);
      if (a != assign[i]) {
        assign[i] = a;
        changed = true;
      }
    }
    if (!changed && it > 0) break;
    std::fill(sum.begin(), sum.end(), 0.0);
    std::fill(count.begin(), count.end(), 0);
    for (std::size_t i = 0; i < n; ++i) {
      ++count[assign[i]];
      for (int d = 0; d < dims; ++d)
        sum[static_cast<std::size_t>(assign[i]) * dims + d] += row(i)[d];
    }
    for (int c = 0; c < k; ++c) {
      float* ctr = centres.data() + static_cast<std::size_t>(c) * dims;
      if (count[c] == 0) {
        const std::size_t far =
            static_cast<std::size_t>(std::max_element(dist.begin(), dist.end()) - dist.begin());
        std::copy(row(far), row(far) + dims, ctr);
        dist[far] = 0.0f;
        continue;
      }
      for (int d = 0; d < dims; ++d)
        ctr[d] = static_cast<float>(sum[static_cast<std::size_t>(c) * dims + d] / count[c]);
    }
  }
  return centres;
}

}  // namespace pcl_terrain::texton
