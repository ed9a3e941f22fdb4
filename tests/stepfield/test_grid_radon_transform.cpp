#include <pcl_terrain/stepfield/grid_radon_transform.h>
#include <pcl_terrain/stepfield/grid_regions.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

using namespace pcl_terrain;

namespace {
constexpr double kStepDeg = M_PI / 180.0;  // named apart from stepfield_test::kDeg (unity build)
constexpr double kStep = 0.006, kCell = 0.09;

// Edge cells of a grid drawn on a 6 mm raster over [0, size)^2 (origin at the lower-left
// corner): both cells either side of every grid line, as a step's Sobel response gives,
// plus uniformly scattered clutter cells.
std::vector<Eigen::Vector2f> rasterGrid(const GridPose& g, double size, int clutter,
                                        std::uint32_t seed) {
  std::set<std::pair<int, int>> cells;
  const int n = static_cast<int>(size / kStep);
  for (int iy = 0; iy < n; ++iy)
    for (int ix = 0; ix < n; ++ix) {
      const Eigen::Vector2d c((ix + 0.5) * kStep, (iy + 0.5) * kStep);
      const Eigen::Vector2d uv = g.toGrid(c);
      const double du = wrapPositive(uv.x() - g.offset_x, g.cell),
                   dv = wrapPositive(uv.y() - g.offset_y, g.cell);
      if (std::min(du, g.cell - du) < 0.5 * kStep + 1e-9 ||
          std::min(dv, g.cell - dv) < 0.5 * kStep + 1e-9 ||
          std::min(du, g.cell - du) < kStep * 0.75 || std::min(dv, g.cell - dv) < kStep * 0.75)
        cells.insert({ix, iy});
    }
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pick(0, n - 1);
  for (int k = 0; k < clutter; ++k) cells.insert({pick(rng), pick(rng)});
  std::vector<Eigen::Vector2f> pts;
  for (const auto& c : cells) pts.emplace_back((c.first + 0.5f) * kStep, (c.second + 0.5f) * kStep);
  return pts;
}
}  // namespace

TEST(GridRadonTransform, SeedAccumulatorShapeAndBadParameters) {
  GridRadonTransform t;  // 90 mm cell, 6 mm step, 1 deg
  EXPECT_EQ(t.numTheta(), 90);
  EXPECT_EQ(t.numOffsets(), 15);
  EXPECT_EQ(t.accumulator().size(), 90u * 15u * 15u);
  EXPECT_FALSE(t.peak().valid());                                        // no votes yet
  EXPECT_THROW(GridRadonTransform(0.09, 0.007), std::invalid_argument);  // 90 / 7 does not divide
  EXPECT_THROW(GridRadonTransform(0.09, 0.0), std::invalid_argument);
  EXPECT_THROW(GridRadonTransform(0.09, 0.006, 2.0), std::invalid_argument);
  EXPECT_NO_THROW(GridRadonTransform(0.1, 0.005, 0.5 * kStepDeg));
}

TEST(GridRadonTransform, EqualsTheSeedsLiteralRowAndColumnVoting) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.f, 1.5f);
  std::vector<Eigen::Vector2f> pts;
  for (int k = 0; k < 500; ++k) pts.emplace_back(u(rng), u(rng));
  GridRadonTransform t;
  t.compute(pts);
  // Literal Fig. 4: for each point and angle, increment the whole column Y and the whole row X.
  std::vector<std::uint32_t> literal(90 * 15 * 15, 0);
  for (const auto& p : pts)
    for (int it = 0; it < 90; ++it) {
      const double th = it * kStepDeg;
      const double y = -p.x() * std::sin(th) + p.y() * std::cos(th);
      const double x = p.x() * std::cos(th) + p.y() * std::sin(th);
      const int Y = std::min(14, int(std::floor(wrapPositive(y, kCell) / kStep + 1e-9)));
      const int X = std::min(14, int(std::floor(wrapPositive(x, kCell) / kStep + 1e-9)));
      for (int i = 0; i < 15; ++i) ++literal[(it * 15 + i) * 15 + Y];
      for (int j = 0; j < 15; ++j) ++literal[(it * 15 + X) * 15 + j];
    }
  const std::vector<std::uint32_t> acc = t.accumulator();
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < acc.size(); ++i) mismatches += acc[i] != literal[i];
  // float vs double rotation may move a point sitting on a bin border: allow a handful.
  EXPECT_LE(mismatches, acc.size() / 200) << "of " << acc.size();
}

TEST(GridRadonTransform, VotersAreTheRowAndColumnMembers) {
  const GridPose truth{25 * kStepDeg, 0.072, 0.078, kCell};  // the seed's Fig. 5 maximum
  const auto pts = rasterGrid(truth, 1.2, 300, 3);
  GridRadonTransform t;
  t.compute(pts);
  const GridRadonPeak p = t.peak();
  ASSERT_TRUE(p.valid());
  const std::vector<int> ids = t.voters(p.theta_index, p.x_index, p.y_index);
  std::size_t both = 0;
  for (int k : ids) {
    const Eigen::Vector2d w = t.wrapped(pts[k], p.theta_index);
    const bool in_row = t.bin(w.x()) == p.x_index, in_col = t.bin(w.y()) == p.y_index;
    ASSERT_TRUE(in_row || in_col);
    both += in_row && in_col;
  }
  EXPECT_EQ(ids.size() + both, p.votes);
  EXPECT_EQ(p.theta_index, 25);
}

TEST(GridRadonTransform, RecoversAngleWithinOneDegreeAndOffsetsWithinOneCell) {
  const double angles[] = {0.0, 0.4, 7.3, 25.0, 44.6, 45.5, 63.2, 88.9, 89.3, 89.8};
  const double offsets[][2] = {{0.0, 0.0}, {0.072, 0.078}, {0.0449, 0.003}, {0.089, 0.031}};
  int trial = 0, ok = 0;
  for (double a : angles)
    for (const auto& o : offsets) {
      ++trial;
      const GridPose truth{a * kStepDeg, o[0], o[1], kCell};
      GridRadonTransform t;
      t.compute(rasterGrid(truth, 1.2, 400, trial));
      const GridRadonPeak p = t.peak();
      ASSERT_TRUE(p.valid());
      const double theta = refineTheta(t, p);
      const Eigen::Vector2d off = refineOffsets(t, p, theta);
      // Offsets compared at the centre of the 1.2 m field, where the data is.
      const GridPoseError e =
          compareGrids(GridPose{theta, off.x(), off.y(), kCell}, truth, {0.6, 0.6});
      const bool good = e.theta <= 1.0 * kStepDeg && e.offset <= kStep;
      ok += good;
      EXPECT_TRUE(good) << "theta " << a << " deg, offsets " << o[0] << ", " << o[1] << ": error "
                        << e.theta / kStepDeg << " deg, " << e.offset * 1000 << " mm";
    }
  EXPECT_EQ(ok, trial);
}

TEST(GridPose, SymmetriesAndOriginShift) {
  const GridPose g{30 * kStepDeg, 0.01, 0.02, kCell};
  // A quarter turn with (ox, oy) -> (oy, -ox) and a whole-cell shift describe the same grid.
  const GridPose turned{120 * kStepDeg, 0.02, 0.08, kCell};
  EXPECT_NEAR(compareGrids(g, turned).theta, 0.0, 1e-9);
  EXPECT_NEAR(compareGrids(g, turned).offset, 0.0, 1e-9);
  const GridPose near0{0.2 * kStepDeg, 0.0, 0.0, kCell}, near90{89.9 * kStepDeg, 0.0, 0.0, kCell};
  EXPECT_NEAR(compareGrids(near0, near90).theta, 0.3 * kStepDeg, 1e-9);
  // Cell centres are the same physical points in both frames.
  const Eigen::Vector2d origin(0.37, -0.81);
  const GridPose shifted = g.shiftedOrigin(origin);
  const Eigen::Vector2d c = g.cellCentre(3, -2);
  const Eigen::Vector2i ab = shifted.cellOf(c - origin);
  EXPECT_LT((shifted.cellCentre(ab.x(), ab.y()) + origin - c).norm(), 1e-9);
}
