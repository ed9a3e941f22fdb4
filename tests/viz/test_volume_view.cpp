#include "viz_test_scenes.h"

#include <pcl_terrain/viz/display.h>
#include <pcl_terrain/viz/image_io.h>
#include <pcl_terrain/viz/volume_view.h>

#include <vtkImageData.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <set>

using namespace pcl_terrain;
using namespace pcl_terrain::viz;

namespace {

TEST(VolumeView, SlicesIncludeBinMax) {
  for (const char* scene : {"floor", "ramp", "clutter"}) {
    const PlaneHoughSpace space = test::sceneSpace(scene);
    const std::vector<int> s = volumeSlices(space, 6);
    ASSERT_FALSE(s.empty());
    EXPECT_LE(s.size(), 6u);
    EXPECT_TRUE(std::is_sorted(s.begin(), s.end()));
    EXPECT_NE(std::find(s.begin(), s.end(), space.maxBin().distance_index), s.end()) << scene;
  }
}

TEST(VolumeView, WithoutDisplayReportsTheMessage) {
  const char* saved = std::getenv("DISPLAY");
  if (saved) GTEST_SKIP() << "a display is set; the headless path is covered when DISPLAY is unset";
  const PlaneHoughSpace space = test::sceneSpace("floor");
  std::string error;
  EXPECT_EQ(renderVolume(space, test::sceneOptions(space, "floor"), &error), nullptr);
  EXPECT_EQ(error.rfind(kNoDisplayMessage, 0), 0u) << error;
}

class VolumeViewRender : public ::testing::TestWithParam<const char*> {};

TEST_P(VolumeViewRender, RendersANonBlankImageOfTheRequestedSize) {
  if (!std::getenv("DISPLAY")) GTEST_SKIP() << "needs OpenGL: run under xvfb-run -a";
  if (!openGlAvailable()) GTEST_SKIP() << "DISPLAY is set but no X server answers";
  const std::string scene = GetParam();
  const PlaneHoughSpace space = test::sceneSpace(scene);
  ViewSettings o = test::sceneOptions(space, scene, 800, 600);
  std::string error;
  vtkSmartPointer<vtkImageData> img = renderVolume(space, o, &error);
  ASSERT_TRUE(img) << error;
  int dims[3];
  img->GetDimensions(dims);
  EXPECT_EQ(dims[0], 800);
  EXPECT_EQ(dims[1], 600);
  // Non-blank: many distinct colours, a good share of non-white pixels, some dark contour ink,
  // and the orange bin_max ball.
  const int comps = img->GetNumberOfScalarComponents();
  const auto* p = static_cast<const unsigned char*>(img->GetScalarPointer());
  std::set<int> colours;
  std::size_t non_white = 0, dark = 0, orange = 0;
  for (int i = 0; i < dims[0] * dims[1]; ++i, p += comps) {
    colours.insert((p[0] << 16) | (p[1] << 8) | p[2]);
    non_white += p[0] < 250 || p[1] < 250 || p[2] < 250;
    dark += p[0] < 60 && p[1] < 60 && p[2] < 60;
    orange += p[0] > 200 && p[1] > 100 && p[1] < 180 && p[2] < 60;
  }
  EXPECT_GT(colours.size(), 30u);
  EXPECT_GT(non_white, static_cast<std::size_t>(dims[0] * dims[1] / 20));
  EXPECT_GT(dark, 500u);
  EXPECT_GT(orange, 10u);
  EXPECT_TRUE(writePng(img, test::outputDir() + "/volume_" + scene + ".png"));
}

INSTANTIATE_TEST_SUITE_P(Scenes, VolumeViewRender, ::testing::Values("floor", "ramp", "clutter"));

}  // namespace
