#include <pcl_terrain/texton/vlad.h>

#include <cmath>

namespace pcl_terrain::texton {

std::vector<float> vladEncode(const TextonDictionary& dictionary, const ResponseImage& responses,
                              const std::vector<int>& nearest) {
  const int k = dictionary.size(), d = dictionary.dims();
  if (k == 0 || responses.dims != d || nearest.size() != responses.pixels()) return {};
  std::vector<double> v(static_cast<std::size_t>(k) * d, 0.0);
  std::vector<std::size_t> count(k, 0);
  for (std::size_t p = 0; p < nearest.size(); ++p) {
    const int t = nearest[p];
    if (t < 0 || t >= k) return {};
    const float* f = responses.pixel(p);
    double* acc = v.data() + static_cast<std::size_t>(t) * d;
    for (int i = 0; i < d; ++i) acc[i] += f[i];
    ++count[t];
  }
  // sum (f - c) = sum f - n c: the centres are subtracted once per texton, not once per pixel.
  const std::vector<float>& c = dictionary.centres();
  double norm = 0.0;
  for (int t = 0; t < k; ++t)
    for (int i = 0; i < d; ++i) {
      double& x = v[static_cast<std::size_t>(t) * d + i];
      x -= static_cast<double>(count[t]) * c[static_cast<std::size_t>(t) * d + i];
      // Signed square root ("power normalisation", Perronnin et al. 2010): damps the few textons
      // that collect most pixels, which otherwise dominate the L2 norm.
      x = std::copysign(std::sqrt(std::fabs(x)), x);
      norm += x * x;
    }
  norm = std::sqrt(norm);
  std::vector<float> out(v.size(), 0.0f);
  if (norm > 0.0)
    for (std::size_t i = 0; i < v.size(); ++i) out[i] = static_cast<float>(v[i] / norm);
  return out;
}

}  // namespace pcl_terrain::texton
