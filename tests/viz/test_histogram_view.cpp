#include "viz_test_scenes.h"

#include <pcl_terrain/viz/histogram_view.h>
#include <pcl_terrain/viz/image_io.h>
#include <pcl_terrain/viz/palette.h>

#include <vtkImageData.h>

#include <gtest/gtest.h>

using namespace pcl_terrain;
using namespace pcl_terrain::viz;

namespace {

class HistogramView : public ::testing::TestWithParam<const char*> {};

TEST_P(HistogramView, WhiteCellsAreTheBinsAboveTmAndTheFloorBinIsFramed) {
  const std::string scene = GetParam();
  const PlaneHoughSpace space = test::sceneSpace(scene);
  const ViewSettings o = test::sceneOptions(space, scene);
  const Canvas c = renderHistogram(space, o);
  ASSERT_EQ(c.width(), 1024);
  ASSERT_EQ(c.height(), 640);
  const HistogramLayout L = histogramLayout(space, o);
  ASSERT_GE(L.plot.width(), L.columns) << "cells must be at least a pixel wide for this test";

  // Count white cells by the centre pixel of every cell.
  std::size_t white = 0, non_black = 0;
  for (std::size_t i = 0; i < space.numBins(); ++i) {
    const Rect r = L.cell(space, space.binOf(i));
    const Rgb p = c.pixel(r.cx(), r.cy());
    white += p == palette::kPeak;
    non_black += p != Rgb{0, 0, 0};
  }
  EXPECT_EQ(white, space.binsAbove(o.thresholds.t_m)) << scene;
  EXPECT_GT(non_black, white) << "a grey scale below the peaks, not only black and white";

  // The floor frame: two pixels just outside the floor cell, on all four sides.
  ASSERT_TRUE(o.floor_bin.valid());
  const Rect f = L.cell(space, o.floor_bin);
  EXPECT_EQ(c.pixel(f.cx(), f.y0 - 1), palette::kFloorFrame);
  EXPECT_EQ(c.pixel(f.cx(), f.y1), palette::kFloorFrame);
  EXPECT_EQ(c.pixel(f.x0 - 1, f.cy()), palette::kFloorFrame);
  EXPECT_EQ(c.pixel(f.x1, f.cy()), palette::kFloorFrame);
  EXPECT_NE(c.pixel(f.cx(), f.cy()), palette::kFloorFrame) << "the frame must not hide the cell";
  // Nowhere else in the plot is there frame red (the legend swatch lies outside the plot).
  std::size_t red = 0;
  for (int y = L.plot.y0 + 2; y < L.plot.y1 - 2; ++y)
    for (int x = L.plot.x0 + 2; x < L.plot.x1 - 2; ++x)
      red += c.pixel(x, y) == palette::kFloorFrame;
  EXPECT_LE(red, static_cast<std::size_t>(2 * 2 * (f.width() + f.height() + 4)));

  std::string error;
  EXPECT_TRUE(writePng(c.image(), test::outputDir() + "/histogram_" + scene + ".png", &error))
      << error;
}

INSTANTIATE_TEST_SUITE_P(Scenes, HistogramView, ::testing::Values("floor", "ramp", "clutter"));

TEST(HistogramViewLayout, DistanceRunsDownAndRhoXFastest) {
  const PlaneHoughSpace space = test::sceneSpace("floor");
  const ViewSettings o = test::sceneOptions(space, "floor");
  const HistogramLayout L = histogramLayout(space, o);
  const Rect a = L.cell(space, {0, 0, 0}), b = L.cell(space, {1, 0, 0}),
             d = L.cell(space, {0, 0, 1});
  const Rect next_block = L.cell(space, {0, 1, 0});
  EXPECT_EQ(b.x0, a.x1);                                         // rho_x is the next column
  EXPECT_EQ(next_block.x0, a.x0 + space.numRhoX() * a.width());  // rho_y starts a block
  EXPECT_EQ(d.y0, a.y1);                                         // d grows downward
  EXPECT_EQ(a.x0, L.plot.x0);
  EXPECT_EQ(a.y0, L.plot.y0);
}

TEST(HistogramViewLayout, EmptySpaceIsAllBlackAndTooSmallThrows) {
  PlaneHoughSpace space;
  ViewSettings o;
  const Canvas c = renderHistogram(space, o);
  const HistogramLayout L = histogramLayout(space, o);
  EXPECT_EQ(c.pixel(L.plot.cx(), L.plot.cy()), (Rgb{0, 0, 0}));
  o.width = 100;
  o.height = 80;
  EXPECT_THROW(histogramLayout(space, o), std::invalid_argument);
}

TEST(HistogramViewLayout, SizeFollowsTheOptionAndPngRoundTrips) {
  const PlaneHoughSpace space = test::sceneSpace("floor");
  const ViewSettings o = test::sceneOptions(space, "floor", 640, 400);
  const Canvas c = renderHistogram(space, o);
  const std::string path = test::outputDir() + "/histogram_small.png";
  ASSERT_TRUE(writePng(c.image(), path));
  vtkSmartPointer<vtkImageData> back = readPng(path);
  ASSERT_TRUE(back);
  int dims[3];
  back->GetDimensions(dims);
  EXPECT_EQ(dims[0], 640);
  EXPECT_EQ(dims[1], 400);
}

}  // namespace
