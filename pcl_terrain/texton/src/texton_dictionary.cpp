#include <pcl_terrain/texton/texton_dictionary.h>

#include <flann/flann.hpp>

#include "simd_kernels.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace pcl_terrain::texton {

// FLANN stays out of the public header: users of the module do not need its include paths.
struct TextonDictionary::Index {
  flann::Index<flann::L2<float>> index;
  Index(std::vector<float>& centres, int dims)
      : index(flann::Matrix<float>(centres.data(), centres.size() / dims, dims),
              flann::KDTreeSingleIndexParams(10)) {
    index.buildIndex();
  }
};

TextonDictionary::TextonDictionary() = default;
TextonDictionary::~TextonDictionary() = default;
TextonDictionary::TextonDictionary(const TextonDictionary& other) {
  setCentres(other.centres_, other.dims_);
}
TextonDictionary& TextonDictionary::operator=(const TextonDictionary& other) {
  if (this != &other) setCentres(other.centres_, other.dims_);
  return *this;
}

void TextonDictionary::setCentres(std::vector<float> centres, int dims) {
  if (dims < 0 || (dims > 0 && centres.size() % dims != 0))
    throw std::invalid_argument("TextonDictionary: centres size is not a multiple of dims");
  centres_ = std::move(centres);
  dims_ = dims;
  index_.reset();
  transposed_.clear();
  padded_ = 0;
  if (dims_ > 0 && !centres_.empty()) {
    index_ = std::make_unique<Index>(centres_, dims_);
    const int k = size();
    padded_ = (k + kBlock - 1) / kBlock * kBlock;
    // Padding textons sit at 1e15 in every dimension: never nearest for finite responses.
    transposed_.assign(static_cast<std::size_t>(dims_) * padded_, 1e15f);
    for (int j = 0; j < k; ++j)
      for (int d = 0; d < dims_; ++d)
        transposed_[static_cast<std::size_t>(d) * padded_ + j] =
            centres_[static_cast<std::size_t>(j) * dims_ + d];
  }
}

std::size_t TextonDictionary::prepareSearch(const ResponseImage& responses, int& knn,
                                            std::vector<int>& indices,
                                            std::vector<float>& squared_distances) const {
  indices.clear();
  squared_distances.clear();
  if (!index_ || responses.dims != dims_ || responses.pixels() == 0) return 0;
  knn = std::clamp(knn, 1, size());
  const std::size_t n = responses.pixels();
  indices.resize(n * knn);
  squared_distances.resize(n * knn);
  return n;
}

void TextonDictionary::nearest(const ResponseImage& responses, int knn, std::vector<int>& indices,
                               std::vector<float>& squared_distances, TextonKernel kernel) const {
  const std::size_t n = prepareSearch(responses, knn, indices, squared_distances);
  if (n == 0) return;
  if (knn == 1) {
    nearestOne(responses, indices.data(), squared_distances.data(), kernel);
    return;
  }
  const int k = size(), blocks = padded_ / kBlock;
  std::vector<float> dist(padded_);
  for (std::size_t p = 0; p < n; ++p) {
    const float* x = responses.pixel(p);
    // Squared distances to all textons, kBlock at a time with the block's sums in registers.
    for (int b = 0; b < blocks; ++b) {
      float acc[kBlock] = {};
      for (int d = 0; d < dims_; ++d) {
        const float xd = x[d];
        const float* c = transposed_.data() + static_cast<std::size_t>(d) * padded_ + b * kBlock;
        for (int j = 0; j < kBlock; ++j) {
          const float t = xd - c[j];
          acc[j] += t * t;
        }
      }
      std::copy(acc, acc + kBlock, dist.data() + b * kBlock);
    }
    int* oi = indices.data() + p * knn;
    float* od = squared_distances.data() + p * knn;
    // Sorted insertion into the knn best (knn is small: the seed's 8).
    int m = 0;
    for (int j = 0; j < k; ++j) {
      const float v = dist[j];
      if (m == knn && v >= od[m - 1]) continue;
      int i = m < knn ? m++ : knn - 1;
      while (i > 0 && od[i - 1] > v) {
        od[i] = od[i - 1];
        oi[i] = oi[i - 1];
        --i;
      }
      od[i] = v;
      oi[i] = j;
    }
  }
}

void TextonDictionary::nearestOne(const ResponseImage& responses, int* indices,
                                  float* squared_distances, TextonKernel kernel) const {
  thread_local std::vector<float>
      scratch;  // kept here: the AVX2 unit must not instantiate std::vector
  scratch.resize(static_cast<std::size_t>(dims_) * 8 + size());
  const long n = static_cast<long>(responses.pixels());
  if (resolveTextonKernel(kernel) == TextonKernel::Avx2)
    detail::nearestAvx2(responses.data.data(), n, dims_, centres_.data(), size(), indices,
                        squared_distances, scratch.data());
  else
    detail::nearestPortable(responses.data.data(), n, dims_, centres_.data(), size(), indices,
                            squared_distances, scratch.data());
}

void TextonDictionary::nearestFlann(const ResponseImage& responses, int knn,
                                    std::vector<int>& indices,
                                    std::vector<float>& squared_distances) const {
  const std::size_t n = prepareSearch(responses, knn, indices, squared_distances);
  if (n == 0) return;
  flann::Matrix<float> q(const_cast<float*>(responses.data.data()), n, dims_);
  flann::Matrix<int> idx(indices.data(), n, knn);
  flann::Matrix<float> dst(squared_distances.data(), n, knn);
  flann::SearchParams sp(flann::FLANN_CHECKS_UNLIMITED, 0.0f, true);  // exact, sorted nearest first
  index_->index.knnSearch(q, idx, dst, knn, sp);
}

}  // namespace pcl_terrain::texton
