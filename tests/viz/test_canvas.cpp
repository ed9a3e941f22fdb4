#include <pcl_terrain/viz/axis_ticks.h>
#include <pcl_terrain/viz/canvas.h>
#include <pcl_terrain/viz/display.h>
#include <pcl_terrain/viz/image_io.h>

#include <vtkImageData.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

using namespace pcl_terrain::viz;

TEST(Canvas, TextIsDrawnWithoutADisplayAndLandsWhereAnchored) {
  Canvas c(200, 60);
  const Rect r = c.text("d [m] 0.5", 10, 20, {20, {0, 0, 0}});
  ASSERT_FALSE(r.empty());
  EXPECT_EQ(r.x0, 10);
  EXPECT_EQ(r.y0, 20);
  std::size_t dark = 0;
  for (int y = 0; y < c.height(); ++y)
    for (int x = 0; x < c.width(); ++x) {
      const bool ink = c.pixel(x, y).r < 128;
      dark += ink;
      if (ink) {
        EXPECT_GE(x, r.x0);
        EXPECT_LT(x, r.x1);
        EXPECT_GE(y, r.y0);
        EXPECT_LT(y, r.y1);
      }
    }
  EXPECT_GT(dark, 50u);
  const Rect m = c.measure("d [m] 0.5", {20, {0, 0, 0}});
  EXPECT_NEAR(m.width(), r.width(), 2);
}

TEST(Canvas, ImageIsBottomUpForVtk) {
  Canvas c(4, 3);
  c.set(0, 0, {255, 0, 0});  // top-left
  vtkSmartPointer<vtkImageData> img = c.image();
  const auto* p = static_cast<const unsigned char*>(img->GetScalarPointer(0, 2, 0));  // VTK top row
  EXPECT_EQ(p[0], 255);
  EXPECT_EQ(p[1], 0);
}

TEST(AxisTicks, NiceSteps) {
  const std::vector<double> t = niceTicks(-1.0, 2.0, 6);
  ASSERT_FALSE(t.empty());
  EXPECT_DOUBLE_EQ(t.front(), -1.0);
  EXPECT_DOUBLE_EQ(t.back(), 2.0);
  EXPECT_NEAR(t[1] - t[0], 0.5, 1e-12);
  EXPECT_EQ(formatTick(0.5, 0.5), "0.5");
  EXPECT_EQ(formatTick(7670, 2000), "7670");
}

TEST(AtomicWrite, FailedWriteLeavesNothingBehind) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "pcl_terrain_test_viz_atomic";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string target = (dir / "x.png").string();
  std::string error;
  EXPECT_FALSE(writeAtomically(
      target,
      [](const std::string& temp) {
        std::FILE* f = std::fopen(temp.c_str(), "w");
        std::fputs("half", f);
        std::fclose(f);
        return false;  // the writer failed after writing part of the file
      },
      &error));
  EXPECT_FALSE(error.empty());
  EXPECT_TRUE(std::filesystem::is_empty(dir)) << "no temp file, no target";
  EXPECT_TRUE(writeText("ok\n", target));
  EXPECT_TRUE(std::filesystem::exists(target));
  EXPECT_FALSE(writeText("x", (dir / "missing_dir" / "y.csv").string(), &error));
  std::filesystem::remove_all(dir);
}

TEST(Display, NoDisplayIsReportedNotCrashed) {
  const char* saved = std::getenv("DISPLAY");
  const std::string keep = saved ? saved : "";
  unsetenv("DISPLAY");
  std::string why;
  EXPECT_FALSE(openGlAvailable(&why));
  EXPECT_EQ(why, "DISPLAY is not set");
  if (saved) setenv("DISPLAY", keep.c_str(), 1);
}
