#pragma once
/// \file dataset.h
/// \brief Finding labelled images on disk: a directory whose sub-folders are the class names.

#include <cstdint>
#include <string>
#include <vector>

namespace pcl_terrain::texton {

/// \brief One image file with its class and its view group.
struct ImageEntry {
  std::string path;   ///< \brief file path
  std::string label;  ///< \brief class (the sub-folder's name)
  /// \brief sample id: with views, the file stem before its last '_' (grass3_1.png -> grass3); else
  /// the stem
  std::string group;
};

/// \brief The PNG/JPEG files (by extension) of every sub-folder of dir, sorted by class then
/// file name. group_views: group files as views of one sample by their stem before the last '_'.
/// Sub-folders without images are reported in empty_classes (and yield no entry).
/// \throws std::runtime_error when dir is not a readable directory.
std::vector<ImageEntry> scanClassDirectory(const std::string& dir, bool group_views,
                                           std::vector<std::string>* empty_classes = nullptr);

/// \brief Photo-disjoint, class-balanced random split of samples given by their labels: within
/// each class, a permutation of its samples drawn from std::mt19937(seed) (Fisher-Yates on the raw
/// engine output, the same on every standard library); its first train_per_class samples train.
/// train_per_class <= 0 means half of the class (rounded down). Every class with two or more
/// samples keeps at least one test sample. \return true for the training samples.
/// \note Split samples, not tiles: tiles and views of one sample then never straddle train and
/// test.
std::vector<bool> randomSplit(const std::vector<std::string>& labels, int train_per_class,
                              std::uint32_t seed);

/// \brief The image files of a path: the file itself, or a directory's image files (recursive,
/// sorted). \throws std::runtime_error when path does not exist.
std::vector<std::string> listImages(const std::string& path);

}  // namespace pcl_terrain::texton
