#include <pcl_terrain/hough/plane_hough_space.h>

#include "support/synthetic_clouds.h"

#include <gtest/gtest.h>

#include <vector>

using namespace pcl_terrain;

namespace {
struct Soa {
  std::vector<float> x, y, z;
};
Soa toSoa(const pcl::PointCloud<pcl::PointXYZ>& c) {
  Soa s;
  for (const auto& p : c) {
    s.x.push_back(p.x);
    s.y.push_back(p.y);
    s.z.push_back(p.z);
  }
  return s;
}
std::vector<std::uint32_t> countsWith(VoteKernel k, const HoughSpaceParameters& p, const Soa& s) {
  PlaneHoughSpace space(p);
  space.vote(s.x.data(), s.y.data(), s.z.data(), s.x.size(), k);
  return space.counts();
}
}  // namespace

class VoteKernelEquality : public ::testing::TestWithParam<VoteKernel> {};

TEST_P(VoteKernelEquality, MatchesTheLiteralReference) {
  const VoteKernel kernel = GetParam();
  if (!voteKernelSupported(kernel)) GTEST_SKIP() << toString(kernel) << " not supported on this CPU";
  const std::uint32_t seed = 11;
  const Soa cloud = toSoa(synthetic::randomCloud(3001, seed));
  for (double res : {45.0, 15.0, 9.0, 4.0}) {
    HoughSpaceParameters p;
    p.angular_resolution = deg2rad(res);
    EXPECT_EQ(countsWith(kernel, p, cloud), countsWith(VoteKernel::Reference, p, cloud))
        << toString(kernel) << " at " << res << " deg, seed " << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(AllKernels, VoteKernelEquality,
                         ::testing::Values(VoteKernel::Portable, VoteKernel::Avx2, VoteKernel::Avx512,
                                           VoteKernel::Auto),
                         [](const auto& info) { return std::string(toString(info.param)); });
