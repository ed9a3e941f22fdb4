#pragma once
/// \file texton_dictionary.h
/// \brief The texton dictionary (k-means centres in response space) and nearest-texton queries by FLANN.

#include <pcl_terrain/texton/gray_image.h>

#include <memory>
#include <vector>

namespace pcl_terrain::texton {

/// \brief Textons and an exact FLANN k-d tree (single-tree, unlimited checks) over them.
class TextonDictionary {
 public:
  TextonDictionary();
  ~TextonDictionary();
  /// \brief Copies share nothing mutable; the FLANN index is rebuilt for the copy's own centres.
  TextonDictionary(const TextonDictionary& other);
  /// \brief Copy assignment; rebuilds the index.
  TextonDictionary& operator=(const TextonDictionary& other);

  /// \brief Sets the textons (k x dims, row-major) and rebuilds the index.
  void setCentres(std::vector<float> centres, int dims);
  /// \brief The textons, row-major.
  const std::vector<float>& centres() const { return centres_; }
  /// \brief Response dimensions per texton.
  int dims() const { return dims_; }
  /// \brief Number of textons.
  int size() const { return dims_ > 0 ? static_cast<int>(centres_.size() / dims_) : 0; }

  /// \brief For each pixel the knn nearest textons, nearest first: indices and squared Euclidean
  /// distances (eq. 5.1), each pixels() * knn long. knn is clipped to size().
  void nearest(const ResponseImage& responses, int knn, std::vector<int>& indices, std::vector<float>& squared_distances) const;

 private:
  struct Index;
  std::vector<float> centres_;
  int dims_ = 0;
  std::unique_ptr<Index> index_;
};

}  // namespace pcl_terrain::texton
