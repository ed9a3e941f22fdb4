#include <pcl_terrain/texton/texton_dictionary.h>

#include <flann/flann.hpp>

#include <algorithm>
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
  if (dims_ > 0 && !centres_.empty()) index_ = std::make_unique<Index>(centres_, dims_);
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
  flann::Matrix<float> q(const_cast<float*>(responses.data.data()), n, dims_);
  flann::Matrix<int> idx(indices.data(), n, knn);
  flann::Matrix<float> dst(squared_distances.data(), n, knn);
  flann::SearchParams sp(flann::FLANN_CHECKS_UNLIMITED, 0.0f, true);  // exact, sorted nearest first
  index_->index.knnSearch(q, idx, dst, knn, sp);
}

}  // namespace pcl_terrain::texton
