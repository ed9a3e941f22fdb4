#pragma once
/// \file confusion_matrix.h
/// \brief Recognition rate, per-class rates and the confusion matrix as Markdown and CSV.

#include <map>
#include <string>
#include <vector>

namespace pcl_terrain::texton {

/// \brief Counts of (true class, predicted class); classes are kept in sorted order.
class ConfusionMatrix {
 public:
  /// \brief Records count classifications of truth as predicted.
  void add(const std::string& truth, const std::string& predicted, int count = 1);
  /// \brief Adds every count of other (pooling the matrices of several splits).
  void add(const ConfusionMatrix& other);
  /// \brief The matrix of groups of classes: group_of maps a class to its group; a class not in
  /// the map is a group of its own. Its rate() counts a prediction in the true class's group as
  /// right.
  ConfusionMatrix grouped(const std::map<std::string, std::string>& group_of) const;
  /// \brief Classes seen as truth or prediction, sorted.
  std::vector<std::string> classes() const;
  /// \brief Number of recorded classifications.
  int total() const;
  /// \brief Fraction correct in [0, 1] (0 when empty).
  double rate() const;
  /// \brief Fraction of truth class c classified as c, in [0, 1] (0 when c never occurred).
  double classRate(const std::string& c) const;
  /// \brief Count of truth t predicted as p.
  int count(const std::string& t, const std::string& p) const;
  /// \brief Markdown table: rows are the true class, columns the prediction, last column the class
  /// rate.
  std::string markdown() const;
  /// \brief CSV with header "truth,<classes...>" and one row per true class.
  std::string csv() const;

 private:
  std::map<std::string, std::map<std::string, int>> counts_;
};

}  // namespace pcl_terrain::texton
