#include <pcl_terrain/texton/texton_dictionary.h>

#include <flann/flann.hpp>

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace pcl_terrain::texton {

// FLANN stays out of the public header: users of the module do not need its include paths.
struct TextonDictionary::Index {
  flann::Index<flann::L2<float>> index;
  Index(std::vector<float>& centres, int dims)
      : index(flann::Matrix<float>(centres.data(), centres.size() / dims, dims), flann::KDTreeSingleIndexParams(10)) {
    index.buildIndex();
  }
};

TextonDictionary::TextonDictionary() = default;
TextonDictionary::~TextonDictionary() = default;
TextonDictionary::TextonDictionary(const TextonDictionary& other) { setCentres(other.centres_, other.dims_); }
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
      for (int d = 0; d < dims_; ++d) transposed_[static_cast<std::size_t>(d) * padded_ + j] = centres_[static_cast<std::size_t>(j) * dims_ + d];
  }
}

void TextonDictionary::nearest(const ResponseImage& responses, int knn, std::vector<int>& indices,
                               std::vector<float>& squared_distances) const {
  indices.clear();
  squared_distances.clear();
  if (!index_ || responses.dims != dims_ || responses.pixels() == 0) return;
  knn = std::clamp(knn, 1, size());
  const std::size_t n = responses.pixels();
  indices.resize(n * knn);
  squared_distances.resize(n * knn);
  if (knn == 1) {
    nearestOne(responses, indices.data(), squared_distances.data());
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

namespace {

// Nearest of k textons (row-major c, D dims) for kBlock pixels transposed in x (D x kBlock).
// Lanes are pixels, so the distance sums, the running minimum and its index all vectorise
// across pixels (no horizontal argmin). DIMS > 0 fixes the dimension at compile time.
template <int DIMS, int kBlock>
void nearestBlock(const float* x, const float* c, int k, int dims, float* best_out, int* best_j_out) {
  const int D = DIMS > 0 ? DIMS : dims;
  // Local arrays: no aliasing with x or c, so the selects below if-convert and vectorise.
  float best[kBlock];
  int best_j[kBlock];
  for (int l = 0; l < kBlock; ++l) {
    best[l] = std::numeric_limits<float>::infinity();
    best_j[l] = 0;
  }
  for (int j = 0; j < k; ++j, c += D) {
    float acc[kBlock] = {};
    for (int d = 0; d < D; ++d) {
      const float cd = c[d];
      const float* xd = x + d * kBlock;
      // No complete unrolling: otherwise GCC vectorises across d (measured slower) instead of lanes.
#pragma GCC unroll 1
      for (int l = 0; l < kBlock; ++l) {
        const float t = xd[l] - cd;
        acc[l] += t * t;
      }
    }
    for (int l = 0; l < kBlock; ++l) {
      const bool closer = acc[l] < best[l];  // strict: ties keep the lower index
      best[l] = closer ? acc[l] : best[l];
      best_j[l] = closer ? j : best_j[l];
    }
  }
  std::copy(best, best + kBlock, best_out);
  std::copy(best_j, best_j + kBlock, best_j_out);
}

}  // namespace

void TextonDictionary::nearestOne(const ResponseImage& responses, int* indices, float* squared_distances) const {
  const std::size_t n = responses.pixels();
  const int k = size(), dims = dims_;
  auto block = dims == 8 ? &nearestBlock<8, kBlock> : dims == 15 ? &nearestBlock<15, kBlock>
             : dims == 13 ? &nearestBlock<13, kBlock> : &nearestBlock<0, kBlock>;
  std::vector<float> x(static_cast<std::size_t>(dims) * kBlock);
  float best[kBlock];
  int best_j[kBlock];
  for (std::size_t p0 = 0; p0 < n; p0 += kBlock) {
    const int lanes = static_cast<int>(std::min<std::size_t>(kBlock, n - p0));
    for (int l = 0; l < kBlock; ++l) {
      const float* src = responses.pixel(p0 + std::min(l, lanes - 1));  // tail lanes repeat the last pixel
      for (int d = 0; d < dims; ++d) x[static_cast<std::size_t>(d) * kBlock + l] = src[d];
    }
    block(x.data(), centres_.data(), k, dims, best, best_j);
    for (int l = 0; l < lanes; ++l) {
      indices[p0 + l] = best_j[l];
      squared_distances[p0 + l] = best[l];
    }
  }
}

void TextonDictionary::nearestFlann(const ResponseImage& responses, int knn, std::vector<int>& indices,
                                    std::vector<float>& squared_distances) const {
  indices.clear();
  squared_distances.clear();
  if (!index_ || responses.dims != dims_ || responses.pixels() == 0) return;
  knn = std::clamp(knn, 1, size());
  const std::size_t n = responses.pixels();
  indices.resize(n * knn);
  squared_distances.resize(n * knn);
  flann::Matrix<float> q(const_cast<float*>(responses.data.data()), n, dims_);
  flann::Matrix<int> idx(indices.data(), n, knn);
  flann::Matrix<float> dst(squared_distances.data(), n, knn);
  flann::SearchParams sp(flann::FLANN_CHECKS_UNLIMITED, 0.0f, true);  // exact, sorted nearest first
  index_->index.knnSearch(q, idx, dst, knn, sp);
}

}  // namespace pcl_terrain::texton
