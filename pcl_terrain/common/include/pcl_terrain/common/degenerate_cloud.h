#pragma once
/// \file degenerate_cloud.h
/// \brief The one rule for clouds that hold no terrain at all, whatever their size (issue 30): no
/// finite point (every point a no-return), every finite point at the origin (the no-return of
/// KITTI and many drivers), or every finite point the same (one return repeated). Every compute
/// path that decides "insufficient data" (HoughPlaneClassifier, GroundSegmenter,
/// BlockTerrainExtractor) asks this first, so classify, ground, stepfield and map say the same.

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>

namespace pcl_terrain {

/// \brief Accumulates points [m] and says whether they are degenerate. O(1) memory, one compare per
/// point: cheap enough to run on every frame.
class DegenerateCloudCheck {
 public:
  /// \brief Adds one point [m]; NaN or infinite coordinates count as a no-return.
  void add(float x, float y, float z) {
    ++points_;
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) return;
    if (finite_++ == 0) {
      first_[0] = x;
      first_[1] = y;
      first_[2] = z;
    } else if (x != first_[0] || y != first_[1] || z != first_[2]) {
      distinct_ = true;
    }
  }
  /// \brief True if at least two different finite points were added.
  bool distinct() const { return distinct_; }
  /// \brief Empty if the points may hold terrain, else why not ("no finite point (all 5 are
  /// no-returns)", "all 7 finite points are at the origin (no-returns)", "all 7 finite points are
  /// the same point (1, 2, 3)", "one finite point only (1, 2, 3)"); no point at all: "no points".
  std::string reason() const {
    if (distinct_) return "";
    if (points_ == 0) return "no points";
    if (finite_ == 0) return "no finite point (all " + std::to_string(points_) + " are no-returns)";
    char p[96];
    std::snprintf(p, sizeof(p), "(%.6g, %.6g, %.6g)", first_[0], first_[1], first_[2]);
    if (finite_ == 1) return std::string("one finite point only ") + p;
    const std::string all = "all " + std::to_string(finite_) + " finite points are ";
    if (first_[0] == 0.0f && first_[1] == 0.0f && first_[2] == 0.0f)
      return all + "at the origin (no-returns)";
    return all + "the same point " + p;
  }

 private:
  std::size_t points_ = 0;
  std::size_t finite_ = 0;
  float first_[3] = {0.0f, 0.0f, 0.0f};
  bool distinct_ = false;
};

}  // namespace pcl_terrain
