// refinePlane (hough_decision.cpp) against the literal refinement it replaced: every band pass a
// plain loop that tests each sample point and adds it to the moments at once, the walk's passes
// written out as at commit 69c8c2b. The fast one tests a pass's whole sample first, sums only its
// inliers and reuses an earlier pass's moments for the same inliers; both must give bit-identical
// planes, inlier counts and heights, on every bin that holds votes.
#include <pcl_terrain/hough/hough_decision.h>
#include <pcl_terrain/hough/hough_plane_classifier.h>
#include <pcl_terrain/hough/plane_hough_space.h>
#include <pcl_terrain/hough/plane_moments.h>

#include "support/synthetic_clouds.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

using namespace pcl_terrain;

namespace {

namespace literal {

using detail::Moments;

bool fitPlane(const Moments& m, HoughPlane& plane, double& mean_z) {
  detail::MomentPlane fit;
  if (!detail::fitMomentPlane(m, fit)) return false;
  const Eigen::Vector3d& n = fit.normal;
  plane.rho_x = std::atan(n.x() / n.z());
  plane.rho_y = std::atan(n.y() / n.z());
  plane.d = plane.normal().dot(fit.mean);
  mean_z = fit.mean.z();
  return true;
}

Moments band(const VotePoints& pts, std::size_t stride, const HoughPlane& plane, double band) {
  const Eigen::Vector3d fn = plane.normal();
  Moments near;
  for (std::size_t i = 0; i < pts.size; i += stride) {
    const double px = pts.x[i], py = pts.y[i], pz = pts.z[i];
    if (std::abs(fn.x() * px + fn.y() * py + fn.z() * pz - plane.d) <= band) near.add(px, py, pz);
  }
  return near;
}

HoughPlane refinePlane(const PlaneHoughSpace& space, const HoughBin& bin, const VotePoints& pts,
                       double band_width, std::size_t& inliers, double& mean_z) {
  HoughPlane plane = binPlane(space, bin);
  mean_z = plane.d;
  inliers = 0;
  if (!bin.valid()) return plane;
  const Eigen::Vector3f n = space.normal(bin.rho_x_index, bin.rho_y_index);
  const VoteGeometry& g = space.geometry();
  const float target = static_cast<float>(bin.distance_index);
  const std::size_t first_stride = (pts.size + 2048 - 1) / 2048;
  const std::size_t second_stride = (pts.size + 8192 - 1) / 8192;
  Moments voters;
  for (std::size_t i = 0; i < pts.size; i += first_stride) {
    const float d = (n.x() * pts.x[i] + n.y() * pts.y[i]) + n.z() * pts.z[i];
    if (std::floor((d - g.d_min) * g.inv_d_resolution) == target)
      voters.add(pts.x[i], pts.y[i], pts.z[i]);
  }
  HoughPlane fit;
  double z = 0;
  if (!fitPlane(voters, fit, z)) {
    inliers = static_cast<std::size_t>(voters.n) * first_stride;
    return plane;
  }
  inliers = static_cast<std::size_t>(voters.n) * first_stride;
  mean_z = z;
  HoughPlane narrow;
  double narrow_z = 0;
  const Moments near = band(pts, second_stride, fit, band_width);
  if (!fitPlane(near, narrow, narrow_z)) return fit;
  const Moments seed_band = band(pts, second_stride, narrow, band_width);
  HoughPlane walked = narrow;
  for (int pass = 0; pass < 8; ++pass) {
    HoughPlane next;
    double unused = 0;
    if (!fitPlane(band(pts, second_stride, walked, band_width), next, unused)) break;
    const bool settled =
        std::abs(next.rho_x - walked.rho_x) + std::abs(next.rho_y - walked.rho_y) < 1e-4 &&
        std::abs(next.d - walked.d) < 1e-4;
    walked = next;
    if (settled) break;
  }
  const Moments walked_band = band(pts, second_stride, walked, band_width);
  const double half_step = 0.5 * space.parameters().angular_resolution + 1e-9;
  const bool same_bin = std::abs(walked.rho_x - space.rhoX(bin.rho_x_index)) <= half_step &&
                        std::abs(walked.rho_y - space.rhoY(bin.rho_y_index)) <= half_step;
  HoughPlane final_plane;
  double final_z = 0;
  if (!same_bin || walked_band.n < 1.1 * seed_band.n ||
      !fitPlane(walked_band, final_plane, final_z)) {
    inliers = static_cast<std::size_t>(near.n) * second_stride;
    mean_z = narrow_z;
    return narrow;
  }
  inliers = static_cast<std::size_t>(walked_band.n) * second_stride;
  mean_z = final_z;
  return final_plane;
}

}  // namespace literal

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Levels cloud as the classifier does, votes, and compares both refinements on the 24 bins with
// the most votes and the floor bin, at two band widths.
void expectIdentical(const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud, double resolution_deg,
                     const std::string& what) {
  HoughClassifierSettings p;
  p.space.angular_resolution = deg2rad(resolution_deg);
  p.mount.height = 0.5;
  p.mount.pitch = deg2rad(20.0);
  HoughPlaneClassifier<pcl::PointXYZ> classifier(p);
  classifier.setInputCloud(cloud);
  LevelledPoints pts;
  classifier.levelPoints(pts);
  PlaneHoughSpace space(p.effectiveSpace());
  space.vote(pts.x.data(), pts.y.data(), pts.z.data(), pts.x.size());
  const VotePoints view = pts.view();
  const HoughBin max_bin = space.maxBin();
  ASSERT_TRUE(max_bin.valid()) << what;
  // The 24 fullest bins (bin_max first) and the floor bin.
  std::vector<std::size_t> bins(space.numBins());
  for (std::size_t i = 0; i < bins.size(); ++i) bins[i] = i;
  std::stable_sort(bins.begin(), bins.end(), [&](std::size_t a, std::size_t b) {
    return space.counts()[a] > space.counts()[b];
  });
  bins.resize(std::min<std::size_t>(24, bins.size()));
  const HoughBin floor_bin{space.rhoXIndex(0.0), space.rhoYIndex(0.0),
                           space.distanceBin(static_cast<float>(-p.mount.height))};
  if (floor_bin.valid()) bins.push_back(space.linearIndex(floor_bin));
  int compared = 0;
  for (const std::size_t i : bins) {
    if (space.counts()[i] < 3) continue;
    const HoughBin bin = space.binOf(i);
    for (const double band : {0.5 * p.space.d_resolution, 0.02}) {
      std::size_t fast_inliers = 0, literal_inliers = 0;
      double fast_z = 0, literal_z = 0;
      const HoughPlane fast = refinePlane(space, bin, view, band, fast_inliers, fast_z);
      const HoughPlane lit =
          literal::refinePlane(space, bin, view, band, literal_inliers, literal_z);
      const std::string where =
          what + ", bin " + std::to_string(i) + ", band " + std::to_string(band);
      EXPECT_TRUE(sameBits(fast.rho_x, lit.rho_x)) << where;
      EXPECT_TRUE(sameBits(fast.rho_y, lit.rho_y)) << where;
      EXPECT_TRUE(sameBits(fast.d, lit.d)) << where;
      EXPECT_TRUE(sameBits(fast_z, literal_z)) << where;
      EXPECT_EQ(fast_inliers, literal_inliers) << where;
      ++compared;
    }
  }
  EXPECT_GE(compared, 2) << what;
}

synthetic::SensorSpec sensor() {
  synthetic::SensorSpec s;
  s.noise_sigma = 0.01;
  s.dropout = 0.05;  // NaN pixels among the samples
  return s;
}

}  // namespace

TEST(RefinementIdentical, SyntheticFramesAtEveryResolution) {
  const std::vector<std::pair<std::string, synthetic::HeightField>> scenes = {
      {"floor", synthetic::floorScene(0.5f)},
      {"ramp up", synthetic::rampScene(0.5f, 1.5f, 12.0f)},
      {"ramp down", synthetic::rampScene(0.5f, 1.5f, -8.0f)},
      {"plateau", synthetic::stepScene(0.5f, 1.5f, 0.2f)},
      {"canyon", synthetic::stepScene(0.5f, 1.5f, -0.3f)},
      {"wall", synthetic::wallScene(0.5f, 2.0f)},
      {"clutter 3", synthetic::clutterScene(0.5f, 3)},
      {"clutter 7", synthetic::clutterScene(0.5f, 7)},
  };
  for (const auto& [name, scene] : scenes) {
    const auto cloud =
        synthetic::renderHeightField(scene, sensor(), 11, /*sensor_frame=*/true).makeShared();
    for (const double deg : {45.0, 15.0, 9.0}) {
      SCOPED_TRACE(name + " at " + std::to_string(deg) + " deg, seed 11");
      expectIdentical(cloud, deg, name);
    }
  }
}

TEST(RefinementIdentical, SmallAndUnorganisedClouds) {
  // Below the sample size every point is examined (stride 1), and a cloud of random points has
  // inliers scattered through the sample.
  for (const std::size_t n : {std::size_t{500}, std::size_t{5000}, std::size_t{20000}}) {
    const auto cloud = synthetic::randomCloud(n, 9, 2.0f).makeShared();
    SCOPED_TRACE("random cloud of " + std::to_string(n) + ", seed 9");
    expectIdentical(cloud, 9.0, "random " + std::to_string(n));
  }
}
