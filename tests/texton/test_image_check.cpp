// The PNG and JPEG header checks (issue 15): hand-made files with a bad bit depth or colour type,
// sides of 2^31, a pixel count over the budget, a palette without PLTE, image data that ends
// early, and their well-formed twins (which must still load, so the checks are not too strict).
#include "support/hand_made_images.h"
#include "support/temp_dir_test.h"
#include "support/thrown_message.h"

#include <pcl_terrain/texton/image_io.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>
#include <vector>

using namespace pcl_terrain::texton;
using namespace pcl_terrain::test;
using ::testing::HasSubstr;

namespace {

/// Filtered rows (filter byte 0) of w x h pixels of bpp bytes, every sample \a value.
std::string rows(int w, int h, int bpp, char value) {
  std::string r;
  for (int y = 0; y < h; ++y) r += '\0' + std::string(static_cast<std::size_t>(w * bpp), value);
  return r;
}

class ImageCheck : public TempDirTest {
 protected:
  /// The error loading \a name gives (file name first), or "loaded".
  std::string failure(const std::string& name, const std::string& bytes) {
    const std::string message =
        thrownMessage<ImageError>([&] { loadColourImage(write(name, bytes)); });
    if (message == "no error") return "loaded";
    EXPECT_THAT(message, HasSubstr(name));
    return message;
  }
};

TEST_F(ImageCheck, PngHeadersOutsideTheSpecAreRefused) {
  EXPECT_THAT(failure("depth.png", handMadePng(16, 16, 4, 2, rows(16, 16, 3, 0))),
              HasSubstr("bit depth 4 is not allowed for colour type 2"));
  EXPECT_THAT(failure("type.png", handMadePng(16, 16, 8, 5, rows(16, 16, 3, 0))),
              HasSubstr("unknown colour type 5"));
  EXPECT_THAT(failure("wide.png", handMadePng(0x80000000u, 8, 8, 0, rows(16, 8, 1, 0))),
              HasSubstr("IHDR size 2147483648 x 8"));
  EXPECT_THAT(failure("zero.png", handMadePng(16, 0, 8, 0, rows(16, 1, 1, 0))),
              HasSubstr("IHDR size 16 x 0"));
  EXPECT_THAT(failure("huge.png", handMadePng(40000, 40000, 8, 0, rows(16, 16, 1, 0))),
              HasSubstr("image too large (40000 x 40000 px; the limit is 64 Mpx)"));
  std::string bad_method = handMadePng(16, 16, 8, 0, rows(16, 16, 1, 0), "", 2);
  EXPECT_THAT(failure("interlace.png", bad_method),
              HasSubstr("unknown compression, filter or interlace"));
}

TEST_F(ImageCheck, PaletteNeedsPlteAndDataMustBeComplete) {
  EXPECT_THAT(failure("noplte.png", handMadePng(16, 16, 8, 3, rows(16, 16, 1, 0))),
              HasSubstr("palette image without PLTE"));
  EXPECT_THAT(failure("plte.png", handMadePng(16, 16, 8, 3, rows(16, 16, 1, 0),
                                              pngChunk("PLTE", std::string(4, 'x')))),
              HasSubstr("PLTE of 4 bytes"));
  // Half the rows the header promises: libpng would read past the data.
  EXPECT_THAT(failure("short.png", handMadePng(16, 16, 8, 2, rows(16, 8, 3, 0))),
              HasSubstr("image data ends early: 392 of 784 bytes"));
}

TEST_F(ImageCheck, WellFormedTwinsStillLoad) {
  // RGB, every sample 51 (0.2).
  const std::string p = write("rgb.png", handMadePng(16, 12, 8, 2, rows(16, 12, 3, 51)));
  const ColourImage rgb = loadColourImage(p);
  ASSERT_EQ(rgb.width(), 16);
  ASSERT_EQ(rgb.height(), 12);
  EXPECT_NEAR(rgb.rgb[1].at(5, 7), 0.2f, 1e-6);
  // Adam7 interlaced gray: the seven passes' rows are what the header implies.
  std::string passes;
  const int pass[7][4] = {{0, 0, 8, 8}, {4, 0, 8, 8}, {0, 4, 4, 8}, {2, 0, 4, 4},
                          {0, 2, 2, 4}, {1, 0, 2, 2}, {0, 1, 1, 2}};
  for (const auto& q : pass) {
    const int w = (16 - q[0] + q[2] - 1) / q[2], h = (12 - q[1] + q[3] - 1) / q[3];
    if (w > 0 && h > 0) passes += rows(w, h, 1, 102);
  }
  const ColourImage gray =
      loadColourImage(write("adam7.png", handMadePng(16, 12, 8, 0, passes, "", 1)));
  EXPECT_NEAR(gray.rgb[0].at(15, 11), 0.4f, 1e-6);
  // One pass short of the interlaced size is refused.
  EXPECT_THAT(failure("adam7_short.png",
                      handMadePng(16, 12, 8, 0, passes.substr(0, passes.size() - 20), "", 1)),
              HasSubstr("ends early"));
}

TEST_F(ImageCheck, JpegFrameHeadersAreChecked) {
  EXPECT_THAT(failure("huge.jpg", jpegHeader(8, 40000, 40000, 3)),
              HasSubstr("image too large (40000 x 40000 px; the limit is 64 Mpx)"));
  EXPECT_THAT(failure("deep.jpg", jpegHeader(12, 16, 16, 3)),
              HasSubstr("this JPEG has 12-bit samples"));
  EXPECT_THAT(failure("flat.jpg", jpegHeader(8, 0, 16, 1)), HasSubstr("frame size 16 x 0"));
  EXPECT_THAT(failure("cmyk.jpg", jpegHeader(8, 16, 16, 4)), HasSubstr("4 colour components"));
  const std::string soi_sos =
      std::string{char(0xFF), char(0xD8), char(0xFF), char(0xDA), 0, 8, 1, 1, 0, 0, 63, 0};
  EXPECT_THAT(failure("noframe.jpg", soi_sos), HasSubstr("a scan before any frame header"));
  EXPECT_THAT(failure("cut.jpg", jpegHeader(8, 16, 16, 3).substr(0, 9)),
              HasSubstr("truncated JPEG"));
}

TEST_F(ImageCheck, AFifoIsNotReadAsAnImage) {
  const std::string p = path("pipe.png");
  ASSERT_EQ(::mkfifo(p.c_str(), 0600), 0);
  try {
    loadColourImage(p);
    FAIL() << "a FIFO loaded";
  } catch (const ImageError& e) {
    EXPECT_THAT(e.what(), HasSubstr("not a regular file"));
  }
}

}  // namespace
