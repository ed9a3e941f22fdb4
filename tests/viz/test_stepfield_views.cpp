// The stepfield pictures (seed 003) by content, not bytes: sizes, colours that mean something
// counted against the data (unobserved cells, edge cells, blocks), the framed accumulator maximum.
// The tool's --png end to end is in tests/tools/test_stepfield_tool.cpp.
#include "stepfield_scene.h"

#include <pcl_terrain/stepfield/grid_radon_segmenter.h>
#include <pcl_terrain/viz/image_io.h>
#include <pcl_terrain/viz/palette.h>
#include <pcl_terrain/viz/stepfield_views.h>

#include <nlohmann/json.hpp>
#include <pcl/io/pcd_io.h>
#include <vtkImageData.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <set>

using namespace pcl_terrain;
using namespace pcl_terrain::viz;
namespace fs = std::filesystem;

namespace {

constexpr double kDeg = M_PI / 180.0;

// One segmented synthetic stepfield (grid at 18 deg, seed heights), shared by all cases.
struct Stepfield {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud;
  Heightfield field;
  EdgeImage edges;
  GridRadonTransform::ConstPtr transform;
  std::vector<Block> blocks;
  double threshold = 0.0;
};

const Stepfield& stepfield() {
  static const Stepfield s = [] {
    Stepfield r;
    const stepfield_test::Scene scene =
        stepfield_test::onePatchScene(GridPose{18 * kDeg, 0.033, 0.061, 0.09}, 21);
    r.cloud = stepfield_test::sampleDense(scene, stepfield_test::DenseSampling(), 22).makeShared();
    GridRadonSegmenter<pcl::PointXYZ> seg;
    seg.setInputCloud(r.cloud);
    std::vector<pcl::PointIndices> regions;
    if (!seg.segment(regions)) throw std::runtime_error("synthetic stepfield: no grid");
    r.field = seg.getHeightfield();
    r.edges = seg.getEdges();
    r.transform = seg.getTransform();
    r.threshold = seg.getEdgeThreshold();
    BlockTerrainModel model;
    for (std::size_t g = 0; g < seg.getGrids().size(); ++g)
      model.compute(r.field, seg.getGrids()[g].pose, &seg.getCellLabels(), int(g), r.blocks);
    return r;
  }();
  return s;
}

ViewSettings options(const std::string& title) {
  ViewSettings o;
  o.title = title;
  return sizedForField(o, stepfield().field);
}

std::size_t countInside(const Canvas& c, const Rect& r, Rgb colour) {
  std::size_t n = 0;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) n += c.pixel(x, y) == colour;
  return n;
}

std::size_t distinctColours(const Canvas& c) {
  std::set<std::uint32_t> seen;
  for (int y = 0; y < c.height(); ++y)
    for (int x = 0; x < c.width(); ++x) {
      const Rgb p = c.pixel(x, y);
      seen.insert(p.r << 16 | p.g << 8 | p.b);
    }
  return seen.size();
}

// Bounding box of the pixels of one colour inside r (empty if none).
Rect boundingBox(const Canvas& c, const Rect& r, Rgb colour) {
  Rect b{r.x1, r.y1, r.x0, r.y0};
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x)
      if (c.pixel(x, y) == colour)
        b = {std::min(b.x0, x), std::min(b.y0, y), std::max(b.x1, x + 1), std::max(b.y1, y + 1)};
  return b;
}

}  // namespace

TEST(StepfieldViews, HeightfieldShowsEveryUnobservedCellInItsOwnColour) {
  const Stepfield& s = stepfield();
  const ViewSettings o = options("synthetic 18 deg");
  const Canvas c = renderHeightfield(s.field, o);
  EXPECT_EQ(c.width(), o.width);
  EXPECT_EQ(c.height(), o.height);
  EXPECT_GT(distinctColours(c), 50u) << "a colour map, not a blank page";
  const GridMapLayout L = gridMapLayout(s.field, o);
  ASSERT_GE(L.px_per_cell, 1.0);
  const std::size_t px = static_cast<std::size_t>(L.px_per_cell * L.px_per_cell);
  const std::size_t unobserved = s.field.size() - s.field.numObserved();
  ASSERT_GT(unobserved, 0u) << "the scene has holes";
  EXPECT_EQ(countInside(c, L.plot, palette::kUnobserved), unobserved * px);
  // The highest observed cell gets the top of the ramp.
  std::size_t top = 0;
  for (std::size_t i = 0; i < s.field.size(); ++i)
    if (s.field.observed(i) && s.field.maxHeight(i) > s.field.maxHeight(top)) top = i;
  const Rect cell = L.cell(int(top % s.field.cols()), int(top / s.field.cols()));
  EXPECT_EQ(c.pixel(cell.x0, cell.y0), palette::heightRamp(1.0));
  writePng(c.image(),
           (fs::temp_directory_path() / "pcl_terrain_test_viz_heightfield.png").string());
}

TEST(StepfieldViews, EdgeImageWhiteCellsAreTheEdgeCells) {
  const Stepfield& s = stepfield();
  const ViewSettings o = options("synthetic 18 deg");
  const Canvas c = renderEdges(s.field, s.edges, s.threshold, o);
  EXPECT_EQ(c.width(), o.width);
  const GridMapLayout L = gridMapLayout(s.field, o);
  const std::size_t px = static_cast<std::size_t>(L.px_per_cell * L.px_per_cell);
  ASSERT_GT(s.edges.edge_cells.size(), 100u);
  EXPECT_EQ(countInside(c, L.plot, palette::kPeak), s.edges.edge_cells.size() * px);
  EXPECT_EQ(countInside(c, L.plot, palette::kUnobserved),
            (s.field.size() - s.field.numObserved()) * px);
  EXPECT_THROW(renderEdges(s.field, EdgeImage(), s.threshold, o), std::invalid_argument);
}

TEST(StepfieldViews, AccumulatorFramesTheTransformMaximum) {
  const Stepfield& s = stepfield();
  ViewSettings o;
  o.title = "synthetic 18 deg";
  o.width = 1280;
  o.height = 640;
  const Canvas c = renderAccumulator(*s.transform, o);
  const AccumulatorLayout L = accumulatorLayout(*s.transform, o);
  EXPECT_EQ(s.transform->numTheta(), 90);
  EXPECT_EQ(s.transform->numOffsets(), 15);
  EXPECT_GE(L.slice_cols * L.slice_rows, 90);
  EXPECT_GE(L.entry_px, 3);
  EXPECT_LE(L.plot.x1, o.width);
  EXPECT_LE(L.plot.y1, o.height);
  // The maximum by brute force over the whole 90 x 15 x 15 accumulator.
  const std::vector<std::uint32_t> acc = s.transform->accumulator();
  const std::size_t best = std::max_element(acc.begin(), acc.end()) - acc.begin();
  const int it = int(best / 225), ix = int(best / 15 % 15), iy = int(best % 15);
  const Rect mosaic{L.plot.x0 - 4, L.plot.y0 - 4, L.plot.x1 + 4, L.plot.y1 + 4};
  const Rect cell = boundingBox(c, mosaic, palette::kWinnerCell);
  const Rect e = L.entry(it, ix, iy);
  EXPECT_EQ(cell.x0, e.x0 - 1);
  EXPECT_EQ(cell.y0, e.y0 - 1);
  EXPECT_EQ(cell.x1, e.x1 + 1);
  EXPECT_EQ(cell.y1, e.y1 + 1);
  const Rect slice = boundingBox(c, mosaic, palette::kWinnerSlice);
  const Rect sl = L.slice(it);
  EXPECT_EQ(slice.x0, sl.x0 - 2);
  EXPECT_EQ(slice.y0, sl.y0 - 2);
  EXPECT_EQ(slice.x1, sl.x1 + 2);
  EXPECT_EQ(slice.y1, sl.y1 + 2);
  // The winning slice is near the scene's 18 deg (or its 90 deg twin), and the entry is the
  // brightest grey.
  EXPECT_TRUE(std::abs(it - 18) <= 1 || std::abs(it - 108) <= 1) << it;
  EXPECT_EQ(c.pixel(e.cx(), e.cy()), palette::binGrey(acc[best], acc[best]));
  writePng(c.image(),
           (fs::temp_directory_path() / "pcl_terrain_test_viz_accumulator.png").string());
}

TEST(StepfieldViews, TopViewHasOneRegionPerBlock) {
  const Stepfield& s = stepfield();
  const ViewSettings o = options("synthetic 18 deg");
  const HeightLevels levels;
  const Canvas c = renderBlocks(s.field, s.blocks, levels, o);
  const GridMapLayout L = gridMapLayout(s.field, o);
  ASSERT_GT(s.blocks.size(), 50u);
  std::vector<Rgb> colours;
  std::set<int> used_levels;
  for (int i = 0; i < int(levels.levels().size()); ++i)
    colours.push_back(palette::levelColour(i, int(levels.levels().size())));
  for (const Block& b : s.blocks) used_levels.insert(levels.classify(b.height));
  // 4-connected regions of level colours inside the map: one per block.
  const int w = L.plot.width(), h = L.plot.height();
  std::vector<int> level_of(std::size_t(w) * h, -1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const auto it =
          std::find(colours.begin(), colours.end(), c.pixel(L.plot.x0 + x, L.plot.y0 + y));
      if (it != colours.end()) level_of[std::size_t(y) * w + x] = int(it - colours.begin());
    }
  std::set<int> seen_levels;
  std::size_t regions = 0;
  std::vector<char> done(level_of.size(), 0);
  for (std::size_t start = 0; start < level_of.size(); ++start) {
    if (level_of[start] < 0 || done[start]) continue;
    ++regions;
    seen_levels.insert(level_of[start]);
    std::vector<std::size_t> stack{start};
    done[start] = 1;
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      const int x = int(i % w), y = int(i / w);
      const std::pair<int, int> nb[] = {{x - 1, y}, {x + 1, y}, {x, y - 1}, {x, y + 1}};
      for (const auto& [nx, ny] : nb) {
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const std::size_t j = std::size_t(ny) * w + nx;
        if (!done[j] && level_of[j] == level_of[i]) done[j] = 1, stack.push_back(j);
      }
    }
  }
  EXPECT_EQ(regions, s.blocks.size());
  EXPECT_EQ(seen_levels, used_levels);
  writePng(c.image(), (fs::temp_directory_path() / "pcl_terrain_test_viz_blocks.png").string());
}

TEST(StepfieldViews, TooSmallOrEmptyInputsThrow) {
  ViewSettings tiny;
  tiny.width = 200;
  tiny.height = 100;
  EXPECT_THROW(renderHeightfield(stepfield().field, tiny), std::invalid_argument);
  EXPECT_THROW(renderHeightfield(Heightfield(), ViewSettings()), std::invalid_argument);
  EXPECT_THROW(renderAccumulator(*stepfield().transform, tiny), std::invalid_argument);
  // An empty accumulator still draws (all black, no frame).
  GridRadonTransform empty;
  ViewSettings o;
  o.width = 1280;
  const Canvas c = renderAccumulator(empty, o);
  EXPECT_EQ(boundingBox(c, {0, 0, c.width(), c.height()}, palette::kWinnerCell).empty(), false)
      << "the legend swatch still shows the frame colour";
  const AccumulatorLayout L = accumulatorLayout(empty, o);
  EXPECT_TRUE(boundingBox(c, L.plot, palette::kWinnerCell).empty());
}
