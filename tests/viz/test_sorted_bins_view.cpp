#include "viz_test_scenes.h"

#include <pcl_terrain/viz/image_io.h>
#include <pcl_terrain/viz/palette.h>
#include <pcl_terrain/viz/sorted_bins_view.h>

#include <gtest/gtest.h>

using namespace pcl_terrain;
using namespace pcl_terrain::viz;

namespace {

// Height of the bar of a rank in pixels, read back from the picture: bar pixels are the two bar
// greys/blues, so count them upward from the baseline, looking through a threshold line drawn over.
int barHeight(const Canvas& c, const SortedBinsLayout& L, int rank) {
  const int x = L.bar(rank).x0 + 1;  // off centre: the t_n mark runs down the centre of its bar
  int top = L.plot.y1;
  for (int y = L.plot.y1 - 1; y >= L.plot.y0; --y) {
    const Rgb p = c.pixel(x, y);
    const bool bar =
        p == Rgb{110, 110, 110} || p == Rgb{40, 90, 200};  // the legend box is blended, not these
    if (bar)
      top = y;
    else if (p == palette::kBackground)
      break;
  }
  return L.plot.y1 - top;
}

class SortedBinsView : public ::testing::TestWithParam<const char*> {};

TEST_P(SortedBinsView, BarsDescendAndPeakBarsMatchBinsAbove) {
  const std::string scene = GetParam();
  const PlaneHoughSpace space = test::sceneSpace(scene);
  const ViewSettings o = test::sceneOptions(space, scene, 900, 500);
  const Canvas c = renderSortedBins(space, o);
  ASSERT_EQ(c.width(), 900);
  ASSERT_EQ(c.height(), 500);
  const SortedBinsLayout L = sortedBinsLayout(space, o);
  ASSERT_GE(L.bars, 5 * o.thresholds.t_n);
  int prev = barHeight(c, L, 0);
  EXPECT_NEAR(prev, L.plot.height(), 1) << "the first bar is bin_max, full height";
  std::size_t blue = 0;
  for (int r = 0; r < L.bars; ++r) {
    const int h = barHeight(c, L, r);
    EXPECT_LE(h, prev) << scene << " rank " << r;
    prev = h;
    blue += c.pixel(L.bar(r).x0 + 1, L.plot.y1 - 1) == Rgb{40, 90, 200};
  }
  EXPECT_EQ(blue, std::min<std::size_t>(space.binsAbove(o.thresholds.t_m), L.bars)) << scene;
  // The t_n mark crosses the plot at rank t_n.
  const int xn = L.bar(o.thresholds.t_n - 1).cx();
  EXPECT_EQ(c.pixel(xn, L.plot.y0 + 1), palette::kMaxMarker);
  EXPECT_TRUE(writePng(c.image(), test::outputDir() + "/sorted_" + scene + ".png"));
}

INSTANTIATE_TEST_SUITE_P(Scenes, SortedBinsView, ::testing::Values("floor", "ramp", "clutter"));

TEST(SortedBinsViewData, SortedCountsAreAPermutationInDescendingOrder) {
  const PlaneHoughSpace space = test::sceneSpace("clutter");
  const std::vector<std::uint32_t> v = sortedCounts(space);
  ASSERT_EQ(v.size(), space.numBins());
  EXPECT_TRUE(std::is_sorted(v.rbegin(), v.rend()));
  EXPECT_EQ(v.front(), space.count(space.maxBin()));
  std::uint64_t sum = 0;
  for (auto n : v) sum += n;
  EXPECT_EQ(sum, space.totalVotes());
}

}  // namespace
