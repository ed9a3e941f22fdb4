#pragma once
/// \file offset_binner.h
/// \brief Offset bin of a coordinate modulo the grid cell: fmod-free, bit-for-bit the fmod answer.

#include <pcl_terrain/stepfield/grid_pose.h>

#include <algorithm>
#include <cmath>

namespace pcl_terrain {

/// \brief Bin of v modulo the cell, in steps: the reference is floor(wrapPositive(v, cell) / step
/// + 1e-9), clamped to [0, bins).
///
/// fmod costs a loop per call in glibc; the Radon transform asks for 2 bins per point and angle.
/// fastBin() instead takes v - k cell in doubles, k = floor of the rounded v / cell, and answers
/// only when that estimate lies further from every bin border (and from the cell's ends, where
/// fmod's wrap decides) than its worst rounding error: there the reference gives the same bin.
/// Near a border it declines (-1) and bin() asks the reference, so the result never differs.
class OffsetBinner {
 public:
  /// \brief Bins of width step [m] over [0, cell) [m], `bins` of them (cell / step, rounded).
  OffsetBinner(double cell, double step, int bins)
      : cell_(cell),
        step_(step),
        bins_(bins),
        inv_cell_(1.0 / cell),
        inv_step_(1.0 / step),
        ratio_(cell / step) {
    setBound(0.0);
  }

  /// \brief Bin of a coordinate already in [0, cell) [m] (the reference's floor and clamp).
  int binOfWrapped(double w) const {
    const int b = static_cast<int>(std::floor(w / step_ + 1e-9));
    return std::min(std::max(b, 0), bins_ - 1);
  }
  /// \brief The reference: bin of v [m] wrapped with wrapPositive (fmod).
  int exactBin(double v) const { return binOfWrapped(wrapPositive(v, cell_)); }

  /// \brief Make fastBin() valid for |v| <= bound [m] (its error margin grows with |v|); returns
  /// false, and fastBin() must not be called, if bound is not finite or too large (> 1e6 cells).
  bool setBound(double bound);
  /// \brief True if the last setBound() allows fastBin().
  bool fastValid() const { return fast_valid_; }

  /// \brief Bin of v [m] with |v| <= the bound, or -1 where only the reference can tell.
  int fastBin(double v) const {
    const double q = v * inv_cell_;
    // k = floor(q); were it one off floor(v / cell) (q is rounded), t would fall outside
    // (0, ratio) and be declined. Everything in double, selects rather than branches: loops over
    // fastBin() become SIMD.
    double k = static_cast<int>(q);
    k = k > q ? k - 1.0 : k;
    const double t = (v - k * cell_) * inv_step_;
    const double z = t + 1e-9;
    const double b = static_cast<int>(z);
    const bool clear =
        (t > margin_) & (t < top_) & (z - b > margin_) & ((b + 1.0) - z > margin_) & (b < bins_);
    return static_cast<int>(clear ? b : -1.0);
  }
  /// \brief Bin of any v [m]: fastBin() where it answers (|v| within the bound), else the
  /// reference; the same answer always.
  int bin(double v) const {
    const int b = fast_valid_ && std::abs(v) <= bound_ ? fastBin(v) : -1;
    return b >= 0 ? b : exactBin(v);
  }

 private:
  double cell_, step_;
  int bins_;
  double inv_cell_, inv_step_, ratio_;
  double bound_ = 0.0, margin_ = 0.0, top_ = 0.0;
  bool fast_valid_ = false;
};

}  // namespace pcl_terrain
