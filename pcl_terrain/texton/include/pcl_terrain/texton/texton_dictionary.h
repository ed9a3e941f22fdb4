#pragma once
/// \file texton_dictionary.h
/// \brief The texton dictionary (k-means centres in response space) and nearest-texton queries by
/// FLANN.

#include <pcl_terrain/texton/gray_image.h>
#include <pcl_terrain/texton/texton_kernel.h>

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
  /// distances (eq. 5.1), each pixels() * knn long. knn is clipped to size(). Exact brute force
  /// (why: for 100 textons of 8-15 dims a k-d tree visits most leaves anyway, and a loop over
  /// the textons in blocks of kBlock vectorises); ties go to the lower index. knn == 1 runs the
  /// SIMD kernel `kernel` (lanes = pixels, exact partial-distance pruning; same result for every
  /// kernel).
  void nearest(const ResponseImage& responses, int knn, std::vector<int>& indices,
               std::vector<float>& squared_distances,
               TextonKernel kernel = TextonKernel::Auto) const;
  /// \brief The same through FLANN's exact k-d tree (the path before the speed work; the
  /// benchmark baseline and the tests' reference for nearest()).
  void nearestFlann(const ResponseImage& responses, int knn, std::vector<int>& indices,
                    std::vector<float>& squared_distances) const;

 private:
  /// \brief Textons per block of the brute-force loop (a multiple of every SIMD width).
  static constexpr int kBlock = 16;
  // knn == 1 (hard bins, texton maps): src/nearest_kernel.h, vectorised across pixels.
  void nearestOne(const ResponseImage& responses, int* indices, float* squared_distances,
                  TextonKernel kernel) const;
  // Clears the outputs, clamps knn to [1, size()] and sizes them for every pixel; the pixel count,
  // 0 when there is nothing to search (no textons, other dimensions, an empty image).
  std::size_t prepareSearch(const ResponseImage& responses, int& knn, std::vector<int>& indices,
                            std::vector<float>& squared_distances) const;
  struct Index;
  std::vector<float> centres_;
  std::vector<float> transposed_;  // dims x padded_, textons beyond size() far away
  int padded_ = 0;
  int dims_ = 0;
  std::unique_ptr<Index> index_;
};

}  // namespace pcl_terrain::texton
