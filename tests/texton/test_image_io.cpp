// Image reading and writing, bad files, and organised clouds to gray.
#include "support/temp_dir_test.h"
#include "support/test_files.h"
#include "support/thrown_message.h"

#include <pcl_terrain/texton/cloud_to_gray.h>
#include <pcl_terrain/texton/image_io.h>
#include <pcl_terrain/texton/preprocess.h>

#include <gtest/gtest.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkJPEGWriter.h>
#include <vtkPNGWriter.h>

#include <filesystem>
#include <fstream>

using namespace pcl_terrain::texton;
namespace fs = std::filesystem;

namespace {

// Each test's files in a directory of its own, removed afterwards.
using ImageIo = pcl_terrain::test::TempDirTest;

std::string expectImageError(const std::string& path) {
  return pcl_terrain::test::thrownMessage<ImageError>([&] { loadGrayImage(path); });
}

}  // namespace

TEST_F(ImageIo, PngRoundTripKeepsRowOrderAndAveragesChannels) {
  const fs::path p = fs::path(dir_) / "rgb.png";
  const int w = 9, h = 8;
  std::vector<std::uint8_t> rgb(w * h * 3, 0);
  rgb[0] = 255;                               // top-left pixel pure red: gray 1/3
  rgb[((h - 1) * w + (w - 1)) * 3 + 2] = 90;  // bottom-right blue 90: gray 30/255
  writeRgbPng(p.string(), w, h, rgb);
  const GrayImage g = loadGrayImage(p.string());
  ASSERT_EQ(g.width, w);
  ASSERT_EQ(g.height, h);
  EXPECT_NEAR(g.at(0, 0), 1.0f / 3.0f, 1e-6);
  EXPECT_NEAR(g.at(w - 1, h - 1), 30.0f / 255.0f, 1e-6);
  EXPECT_NEAR(g.at(1, 0), 0.0f, 1e-6);
}

TEST_F(ImageIo, BadFilesNameTheFile) {
  const fs::path d = fs::path(dir_);
  const std::string missing = (d / "missing.png").string();
  EXPECT_NE(expectImageError(missing).find(missing), std::string::npos);

  const fs::path empty = d / "empty.jpg";
  std::ofstream(empty).close();
  EXPECT_NE(expectImageError(empty.string()).find("empty.jpg: empty file"), std::string::npos);

  const fs::path text = d / "text.png";
  std::ofstream(text) << "this is not an image at all";
  EXPECT_NE(expectImageError(text.string()).find("text.png: not a PNG or JPEG"), std::string::npos);

  // A valid PNG signature followed by garbage: the decoder must fail, and we must say so.
  const fs::path corrupt = d / "corrupt.png";
  {
    std::ofstream o(corrupt, std::ios::binary);
    const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    o.write(reinterpret_cast<const char*>(sig), 8);
    for (int i = 0; i < 200; ++i) o.put(static_cast<char>(i * 37));
  }
  const std::string msg = expectImageError(corrupt.string());
  EXPECT_NE(msg.find("corrupt.png"), std::string::npos) << msg;
  EXPECT_NE(msg, "no error");

  // Truncated real PNG.
  const fs::path good = d / "good.png";
  writeRgbPng(good.string(), 64, 64, std::vector<std::uint8_t>(64 * 64 * 3, 128));
  const fs::path trunc = d / "truncated.png";
  pcl_terrain::test::writeTruncatedCopy(good.string(), trunc.string(), 0.5);
  EXPECT_NE(expectImageError(trunc.string()).find("truncated.png"), std::string::npos);

  const fs::path tiny = d / "tiny.png";
  writeRgbPng(tiny.string(), 1, 1, {1, 2, 3});
  EXPECT_NE(expectImageError(tiny.string()).find("too small"), std::string::npos);
}

// 16-bit files were refused while VTK's reader gave unsigned shorts the loader did not take;
// libpng decodes them (issue 30), at full precision.
TEST_F(ImageIo, SixteenBitIsReadAtFullPrecision) {
  const fs::path p = fs::path(dir_) / "deep.png";
  vtkNew<vtkImageData> img;
  img->SetDimensions(16, 16, 1);
  img->AllocateScalars(VTK_UNSIGNED_SHORT, 1);
  auto* px = static_cast<unsigned short*>(img->GetScalarPointer());
  for (int i = 0; i < 16 * 16; ++i) px[i] = static_cast<unsigned short>(1000 + 200 * i);
  vtkNew<vtkPNGWriter> w;
  w->SetFileName(p.string().c_str());
  w->SetInputData(img);
  w->Write();
  const GrayImage g = loadGrayImage(p.string());
  // VTK's row 0 is the bottom row: its first pixel is the file's (0, 15).
  EXPECT_FLOAT_EQ(g.at(0, 15), 1000 / 65535.0f);
  EXPECT_FLOAT_EQ(g.at(3, 15), 1600 / 65535.0f);
}

TEST(CloudToGray, RgbAndIntensity) {
  pcl::PointCloud<pcl::PointXYZRGB> rgb(3, 2);
  rgb.at(2, 1).r = 255;
  rgb.at(2, 1).g = 255;
  rgb.at(2, 1).b = 0;
  const GrayImage g = cloudToGray(rgb);
  ASSERT_EQ(g.width, 3);
  ASSERT_EQ(g.height, 2);
  EXPECT_NEAR(g.at(2, 1), 2.0f / 3.0f, 1e-6);
  EXPECT_NEAR(g.at(0, 0), 0.0f, 1e-6);

  pcl::PointCloud<pcl::PointXYZI> in(2, 2);
  in.at(0, 0).intensity = 100;
  in.at(1, 0).intensity = 300;
  in.at(0, 1).intensity = std::numeric_limits<float>::quiet_NaN();
  in.at(1, 1).intensity = 200;
  const GrayImage gi = cloudToGray(in);
  EXPECT_NEAR(gi.at(0, 0), 0.0f, 1e-6);
  EXPECT_NEAR(gi.at(1, 0), 1.0f, 1e-6);
  EXPECT_NEAR(gi.at(1, 1), 0.5f, 1e-6);
  EXPECT_EQ(gi.at(0, 1), 0.0f);

  pcl::PointCloud<pcl::PointXYZI> flat;
  flat.resize(5);  // unorganised
  EXPECT_TRUE(cloudToGray(flat).empty());
}

TEST(Preprocess, DownsampleSizeAndMean) {
  GrayImage img(100, 60, 0.25f);
  const GrayImage d = downsample(img, 4.0);
  EXPECT_EQ(d.width, 25);
  EXPECT_EQ(d.height, 15);
  for (float v : d.data) EXPECT_NEAR(v, 0.25f, 1e-5);
  // A checkerboard at the Nyquist rate must be averaged away, not aliased into stripes.
  GrayImage chk(64, 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) chk.at(x, y) = ((x + y) % 2) ? 1.0f : 0.0f;
  const GrayImage dc = downsample(chk, 4.0);
  for (float v : dc.data) EXPECT_NEAR(v, 0.5f, 0.02f);
  EXPECT_THROW(downsample(img, 0.5), std::invalid_argument);
}

TEST_F(ImageIo, TruncatedAndGarbledJpegNamed) {
  const fs::path d = fs::path(dir_);
  const fs::path good = d / "good.jpg";
  vtkNew<vtkImageData> img;
  img->SetDimensions(64, 64, 1);
  img->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* px = static_cast<unsigned char*>(img->GetScalarPointer());
  for (int i = 0; i < 64 * 64 * 3; ++i) px[i] = static_cast<unsigned char>((i * 131) % 251);
  vtkNew<vtkJPEGWriter> w;
  w->SetFileName(good.string().c_str());
  w->SetInputData(img);
  w->Write();
  ASSERT_EQ(loadGrayImage(good.string()).width, 64);
  const fs::path trunc = d / "truncated.jpg";
  pcl_terrain::test::writeTruncatedCopy(good.string(), trunc.string(), 1.0 / 3.0);
  EXPECT_NE(expectImageError(trunc.string()).find("truncated.jpg: "), std::string::npos);
  std::string bytes = pcl_terrain::test::readBytes(good.string());
  for (std::size_t i = 200; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i * 7);
  const fs::path garbled = d / "garbled.jpg";
  pcl_terrain::test::writeBytes(garbled.string(), bytes);
  EXPECT_NE(expectImageError(garbled.string()).find("garbled.jpg: "), std::string::npos);
}
