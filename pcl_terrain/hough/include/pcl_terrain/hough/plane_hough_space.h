#pragma once
/// \file plane_hough_space.h
/// \brief The discretised plane parameter space and its accumulator (seed 000, Algorithm 2).

#include <pcl_terrain/hough/hough_space_settings.h>
#include <pcl_terrain/hough/vote_kernel.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace pcl_terrain {

/// \brief Address of one bin of the accumulator.
struct HoughBin {
  int rho_x_index = -1;     ///< \brief index on the rho_x axis
  int rho_y_index = -1;     ///< \brief index on the rho_y axis
  int distance_index = -1;  ///< \brief index on the d axis
  /// \brief True if the bin addresses a real cell.
  bool valid() const { return rho_x_index >= 0 && rho_y_index >= 0 && distance_index >= 0; }
  bool operator==(const HoughBin& o) const {
    return rho_x_index == o.rho_x_index && rho_y_index == o.rho_y_index &&
           distance_index == o.distance_index;
  }
};

/// \brief Unit plane normal for the angles (rho_x, rho_y), in float as every voting kernel uses it.
///
/// n is proportional to (sin rho_x cos rho_y, cos rho_x sin rho_y, cos rho_x cos rho_y), in the
/// robot frame (x forward, y left, z up). The seed prints the first two components negated and
/// does not normalise. We flip the signs so that rho_x > 0 is ground falling away ahead, which is
/// the seed's own wording ("positive values running downhill"), and normalise so that d = n.p is a
/// true signed distance: without it a 0.1 m distance bin would be narrower at large angles.
/// With these signs d is negative for the floor below the sensor (d = -sensor height).
Eigen::Vector3f planeNormal(float rho_x, float rho_y);

/// \brief Accumulator over (rho_x, rho_y, d) with the axis geometry precomputed.
///
/// Storage: counts()[anglePairIndex(ix, iy) * numDistanceBins() + id], with rho_x iterating fastest
/// inside each rho_y block (the order of the seed's Fig. 9 flattened histogram).
class PlaneHoughSpace {
 public:
  using Ptr = std::shared_ptr<PlaneHoughSpace>;
  using ConstPtr = std::shared_ptr<const PlaneHoughSpace>;

  /// \brief Builds the axes and the normal table; throws std::invalid_argument on bad parameters.
  explicit PlaneHoughSpace(const HoughSpaceSettings& parameters = HoughSpaceSettings());
  /// \brief Copies axes, normal table and counts (the kernel geometry points at the copy's own
  /// tables).
  PlaneHoughSpace(const PlaneHoughSpace& other);
  /// \brief See the copy constructor.
  PlaneHoughSpace& operator=(const PlaneHoughSpace& other);

  /// \brief The discretisation this space was built with.
  const HoughSpaceSettings& parameters() const { return parameters_; }
  /// \brief Number of samples on the rho_x axis.
  int numRhoX() const { return static_cast<int>(rho_x_.size()); }
  /// \brief Number of samples on the rho_y axis.
  int numRhoY() const { return static_cast<int>(rho_y_.size()); }
  /// \brief Number of distance bins.
  int numDistanceBins() const { return num_distance_bins_; }
  /// \brief Number of (rho_x, rho_y) pairs.
  std::size_t numAnglePairs() const { return rho_x_.size() * rho_y_.size(); }
  /// \brief Number of cells of the accumulator.
  std::size_t numBins() const { return counts_.size(); }

  /// \brief Sample ix of the rho_x axis [rad].
  double rhoX(int ix) const { return rho_x_[ix]; }
  /// \brief Sample iy of the rho_y axis [rad].
  double rhoY(int iy) const { return rho_y_[iy]; }
  /// \brief Index of the rho_x sample nearest to angle [rad], -1 if it lies more than half a step
  /// outside.
  int rhoXIndex(double angle) const;
  /// \brief Index of the rho_y sample nearest to angle [rad], -1 if it lies more than half a step
  /// outside.
  int rhoYIndex(double angle) const;
  /// \brief Lower edge of distance bin id [m].
  double distanceBinLower(int id) const {
    return parameters_.d_min + id * parameters_.d_resolution;
  }
  /// \brief Centre of distance bin id [m].
  double distanceBinCenter(int id) const {
    return distanceBinLower(id) + 0.5 * parameters_.d_resolution;
  }
  /// \brief Distance bin that d [m] falls in, with the kernels' float arithmetic; -1 outside
  /// [d_min, d_max).
  int distanceBin(float d) const;

  /// \brief Position of (ix, iy) in the angle-pair order (rho_x fastest).
  std::size_t anglePairIndex(int ix, int iy) const {
    return static_cast<std::size_t>(iy) * rho_x_.size() + ix;
  }
  /// \brief Linear index of a bin in counts().
  std::size_t linearIndex(const HoughBin& b) const {
    return anglePairIndex(b.rho_x_index, b.rho_y_index) * num_distance_bins_ + b.distance_index;
  }
  /// \brief Bin of a linear index of counts().
  HoughBin binOf(std::size_t linear) const;
  /// \brief Unit normal of angle pair (ix, iy), exactly the one the kernels vote with.
  Eigen::Vector3f normal(int ix, int iy) const;

  /// \brief Hits of one bin.
  std::uint32_t count(const HoughBin& b) const { return counts_[linearIndex(b)]; }
  /// \brief All hits, in the storage order documented above.
  const std::vector<std::uint32_t>& counts() const { return counts_; }

  /// \brief Sets every count to zero.
  void reset();
  /// \brief Casts the votes of n points given as coordinate arrays [m] (robot frame, origin at the
  /// sensor). Non-finite points cast no vote. Counts add up over calls until reset(). \param kernel
  /// which implementation votes; every one gives the same counts.
  void vote(const float* x, const float* y, const float* z, std::size_t n,
            VoteKernel kernel = VoteKernel::Auto);

  /// \brief The bin with most hits; ties go to the first in storage order. Invalid if all are zero.
  HoughBin maxBin() const;
  /// \brief Number of bins with strictly more than fraction * hits(maxBin()) hits.
  std::size_t binsAbove(double fraction) const;
  /// \brief Sum of all counts: the votes that landed inside the space.
  std::uint64_t totalVotes() const;

  /// \brief The kernel inputs describing this space (normal table padded to kVoteLanes).
  const VoteGeometry& geometry() const { return geometry_; }

 private:
  void bindGeometry();  // points geometry_ at this object's own tables

  HoughSpaceSettings parameters_;
  std::vector<double> rho_x_;
  std::vector<double> rho_y_;
  int num_distance_bins_ = 0;
  std::vector<float> normal_x_, normal_y_,
      normal_z_;                          // padded with NaN to a multiple of kVoteLanes
  std::vector<float> rho_x_f_, rho_y_f_;  // per angle pair, for the literal reference
  VoteGeometry geometry_;
  std::vector<std::uint32_t> counts_;
};

}  // namespace pcl_terrain
