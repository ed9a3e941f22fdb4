// Decoding through libpng and libjpeg from one read of the file (issue 30): the four PNGs that
// crashed VTK's reader give a reason, truncated files are refused, huge headers are refused before
// any pixel is allocated, valid files of every layout decode to the pixels put into them, and a
// file replaced after it was read cannot change what is decoded.
#include "support/hand_made_images.h"
#include "support/temp_dir_test.h"
#include "support/test_files.h"
#include "support/thrown_message.h"

#include <pcl_terrain/texton/image_io.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>

using namespace pcl_terrain::texton;
using namespace pcl_terrain::test;
using ::testing::HasSubstr;
using ::testing::StartsWith;

namespace image_decode_test {

/// The message decoding \a bytes (as file \a name) throws, or "loaded".
std::string decodeFailure(const std::string& bytes) {
  const std::string message =
      thrownMessage<ImageError>([&] { decodeColourImage(bytes, "in.img"); });
  return message == "no error" ? "loaded" : message;
}

/// Milliseconds \a f takes.
template <typename F>
double millis(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

/// The seven Adam7 passes of a w x h image of bpp bytes per pixel, filter byte 0 on each row.
std::string adam7Rows(int w, int h, int bpp, int (*sample)(int x, int y, int c)) {
  static const int pass[7][4] = {{0, 0, 8, 8}, {4, 0, 8, 8}, {0, 4, 4, 8}, {2, 0, 4, 4},
                                 {0, 2, 2, 4}, {1, 0, 2, 2}, {0, 1, 1, 2}};
  std::string out;
  for (const auto& p : pass) {
    if (p[0] >= w || p[1] >= h) continue;
    for (int y = p[1]; y < h; y += p[3]) {
      out += '\0';
      for (int x = p[0]; x < w; x += p[2])
        for (int c = 0; c < bpp; ++c) out += static_cast<char>(sample(x, y, c));
    }
  }
  return out;
}

/// RGB test pattern: each 8 x 8 block one flat colour, so JPEG keeps it within a few levels.
int blockColour(int x, int y, int c) {
  return (40 + 70 * c + 37 * (x / 8) + 53 * (y / 8)) % 256;
}

std::string blockPixels(int w, int h, int components) {
  std::string px;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < components; ++c) px += static_cast<char>(blockColour(x, y, c));
  return px;
}

using ImageDecode = TempDirTest;

TEST_F(ImageDecode, TheFourPngsThatCrashedVtkGiveTheirReason) {
  // Each passes the structural checks (valid CRCs, enough data) and fails inside libpng: through
  // VTK's reader that was a longjmp into freed state (SIGSEGV); now it is our own frame's error.
  EXPECT_EQ(decodeFailure(pngWithBadAdler32()),
            "in.img: corrupt PNG (libpng: IDAT: incorrect data check)");
  EXPECT_EQ(decodeFailure(pngWithUnknownCriticalChunk()),
            "in.img: corrupt PNG (libpng: CRIT: unhandled critical chunk)");
  EXPECT_EQ(decodeFailure(pngWithSecondIhdr()), "in.img: corrupt PNG (libpng: IHDR: out of place)");
  EXPECT_EQ(decodeFailure(pngWithFilterByte5()),
            "in.img: corrupt PNG (libpng: bad adaptive filter value)");
  // The same through a file, as the tools read them: the file is named.
  const std::string p = write("filter5.png", pngWithFilterByte5());
  EXPECT_THAT(thrownMessage<ImageError>([&] { loadColourImage(p); }),
              StartsWith(p + ": corrupt PNG (libpng:"));
}

TEST_F(ImageDecode, TruncatedPngAndJpegAreRefused) {
  const std::string png = handMadePng(
      32, 32, 8, 2, pngRows(96, 32, [](int x, int y) { return (x * 7 + y * 13) % 256; }));
  EXPECT_THAT(decodeFailure(png.substr(0, png.size() / 2)), HasSubstr("truncated PNG"));
  const std::string jpeg = encodeJpeg(64, 64, 3, blockPixels(64, 64, 3), false);
  ASSERT_EQ(decodeFailure(jpeg), "loaded");
  // Cut in the entropy data: the header checks pass, libjpeg's "premature end" is an error.
  EXPECT_EQ(decodeFailure(jpeg.substr(0, jpeg.size() * 2 / 3)),
            "in.img: truncated JPEG (libjpeg: Premature end of JPEG file)");
  const std::string progressive = encodeJpeg(64, 64, 3, blockPixels(64, 64, 3), true);
  EXPECT_EQ(decodeFailure(progressive.substr(0, progressive.size() * 2 / 3)),
            "in.img: truncated JPEG (libjpeg: Premature end of JPEG file)");
}

TEST_F(ImageDecode, HugeHeadersInTinyFilesAreRefusedQuickly) {
  // 8000 x 8000 gray is 64 Mpx, within kMaxImagePixels, but 64 MB of pixel data cannot come from
  // a file of a few dozen bytes honestly: refused before anything is inflated or allocated.
  const std::string png = handMadePng(8000, 8000, 8, 0, std::string(100, '\0'));
  std::string message;
  const double png_ms = millis([&] { message = decodeFailure(png); });
  EXPECT_THAT(message, HasSubstr("image too large for its file (8000 x 8000 px inflate to "
                                 "64008000 bytes from a file of " +
                                 std::to_string(png.size())));
  EXPECT_THAT(message, HasSubstr("at most 16 times its size"));
  EXPECT_LT(png_ms, 250.0);
  // The same header with all its data, a zlib bomb of 62 KB: through VTK it decoded (1.4 s,
  // 840 MB for the load alone); now refused from the IHDR, before inflating.
  const std::string bomb = handMadePng(8000, 8000, 8, 0, std::string(8000u * 8001u, '\0'));
  ASSERT_LT(bomb.size(), 100'000u);
  const double bomb_ms = millis([&] { message = decodeFailure(bomb); });
  EXPECT_THAT(message, HasSubstr("image too large for its file (8000 x 8000 px inflate to "
                                 "64008000 bytes from a file of " +
                                 std::to_string(bomb.size())));
  EXPECT_LT(bomb_ms, 250.0);
  // A progressive 8000 x 6000 colour JPEG keeps 288 MB of coefficients: over
  // kMaxJpegDecoderBytes, refused by libjpeg's memory manager before it allocates them.
  const std::string jpeg = jpegHeaderWithFrame(0xC2, 8, 6000, 8000, 3);
  const double jpeg_ms = millis([&] { message = decodeFailure(jpeg); });
  EXPECT_THAT(message, HasSubstr("image too large to decode (the decoder would need more than "
                                 "256 MiB; libjpeg: Backing store not supported)"));
  EXPECT_LT(jpeg_ms, 250.0);
  // 8000 x 8000 gray progressive fits the memory (128 MB) but has no scan data: an error, fast.
  const double gray_ms =
      millis([&] { message = decodeFailure(jpegHeaderWithFrame(0xC2, 8, 8000, 8000, 1)); });
  EXPECT_THAT(message, StartsWith("in.img: corrupt JPEG (libjpeg: "));
  EXPECT_LT(gray_ms, 250.0);
}

TEST_F(ImageDecode, PngsOfEveryLayoutDecodeToTheirPixels) {
  const int w = 13, h = 11;  // odd sides: partial Adam7 blocks, no row padding luck
  // 8-bit gray.
  const ColourImage gray = decodeColourImage(
      handMadePng(w, h, 8, 0, pngRows(w, h, [](int x, int y) { return 10 * x + y; })), "g");
  ASSERT_EQ(gray.width(), w);
  ASSERT_EQ(gray.height(), h);
  EXPECT_FLOAT_EQ(gray.rgb[0].at(12, 10), 130 / 255.0f);
  EXPECT_FLOAT_EQ(gray.rgb[2].at(3, 4), 34 / 255.0f);  // gray fills all three planes
  // RGB: sample c of pixel x is x + 100 c, row y adds y.
  const ColourImage rgb = decodeColourImage(
      handMadePng(w, h, 8, 2,
                  pngRows(3 * w, h, [](int b, int y) { return b / 3 + 100 * (b % 3) + y; })),
      "rgb");
  EXPECT_FLOAT_EQ(rgb.rgb[0].at(5, 2), 7 / 255.0f);
  EXPECT_FLOAT_EQ(rgb.rgb[1].at(5, 2), 107 / 255.0f);
  EXPECT_FLOAT_EQ(rgb.rgb[2].at(5, 2), 207 / 255.0f);
  // RGBA: alpha (the fourth byte, 0 here) is ignored.
  const ColourImage rgba = decodeColourImage(
      handMadePng(
          w, h, 8, 6,
          pngRows(4 * w, h, [](int b, int y) { return b % 4 == 3 ? 0 : 50 * (b % 4) + y; })),
      "rgba");
  EXPECT_FLOAT_EQ(rgba.rgb[0].at(0, 9), 9 / 255.0f);
  EXPECT_FLOAT_EQ(rgba.rgb[2].at(12, 9), 109 / 255.0f);
  // 16-bit gray at full precision: 0x1234 + 257 x, most significant byte first.
  const ColourImage deep = decodeColourImage(handMadePng(w, h, 16, 0,
                                                         pngRows(2 * w, h,
                                                                 [](int b, int) {
                                                                   const int v =
                                                                       0x1234 + 257 * (b / 2);
                                                                   return b % 2 ? v & 0xff : v >> 8;
                                                                 })),
                                             "deep");
  EXPECT_FLOAT_EQ(deep.rgb[0].at(4, 6), (0x1234 + 257 * 4) / 65535.0f);
  // Palette: three entries, index (x + y) % 3.
  const std::string plte = pngChunk("PLTE", std::string("\x0a\x14\x1e\x28\x32\x3c\xc8\xd2\xdc", 9));
  const ColourImage pal = decodeColourImage(
      handMadePng(w, h, 8, 3, pngRows(w, h, [](int x, int y) { return (x + y) % 3; }), plte), "p");
  EXPECT_FLOAT_EQ(pal.rgb[0].at(1, 1), 0xc8 / 255.0f);  // index 2
  EXPECT_FLOAT_EQ(pal.rgb[1].at(1, 0), 0x32 / 255.0f);  // index 1
  EXPECT_FLOAT_EQ(pal.rgb[2].at(0, 0), 0x1e / 255.0f);  // index 0
  // Adam7-interlaced RGB: every pixel where its pass put it.
  auto sample = [](int x, int y, int c) { return (x * 19 + y * 7 + c * 80) % 256; };
  const ColourImage adam7 =
      decodeColourImage(handMadePng(w, h, 8, 2, adam7Rows(w, h, 3, sample), "", 1), "adam7");
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c)
        ASSERT_FLOAT_EQ(adam7.rgb[c].at(x, y), sample(x, y, c) / 255.0f) << x << "," << y;
}

TEST_F(ImageDecode, BaselineAndProgressiveJpegsDecodeWithinTolerance) {
  // Quality 100, no chroma subsampling, flat 8 x 8 blocks: within 3 levels of 255 of the input
  // (the colour transform's rounding), away from block edges.
  const int w = 48, h = 40;
  const float tolerance = 3.0f / 255.0f;
  for (bool progressive : {false, true}) {
    const ColourImage rgb =
        decodeColourImage(encodeJpeg(w, h, 3, blockPixels(w, h, 3), progressive), "rgb.jpg");
    ASSERT_EQ(rgb.width(), w);
    ASSERT_EQ(rgb.height(), h);
    for (int by = 0; by < h / 8; ++by)
      for (int bx = 0; bx < w / 8; ++bx)
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(rgb.rgb[c].at(8 * bx + 4, 8 * by + 3),
                      blockColour(8 * bx, 8 * by, c) / 255.0f, tolerance)
              << (progressive ? "progressive" : "baseline") << " block " << bx << "," << by;
    const ColourImage gray =
        decodeColourImage(encodeJpeg(w, h, 1, blockPixels(w, h, 1), progressive), "gray.jpg");
    EXPECT_NEAR(gray.rgb[1].at(20, 36), blockColour(16, 32, 0) / 255.0f, tolerance);
  }
}

TEST_F(ImageDecode, JpegsLargerThanNeededDecodeAtReducedScale) {
  const std::string jpeg = encodeJpeg(256, 192, 3, blockPixels(256, 192, 3), false);
  EXPECT_EQ(decodeColourImage(jpeg, "j").width(), 256);
  // The caller shrinks to 64 px: 1/4 keeps the longer side at 64, so libjpeg does the work.
  const ColourImage quarter = decodeColourImage(jpeg, "j", 64);
  EXPECT_EQ(quarter.width(), 64);
  EXPECT_EQ(quarter.height(), 48);
  // A block's colour survives the DCT scaling (2 x 2 pixels per block now).
  EXPECT_NEAR(quarter.rgb[1].at(2 * 5 + 1, 2 * 3 + 1), blockColour(40, 24, 1) / 255.0f, 4 / 255.0f);
  // 100 px needs 1/2 (128 px), not 1/4 (64 px).
  EXPECT_EQ(decodeColourImage(jpeg, "j", 100).width(), 128);
  // Over kMaxJpegPixels (16 Mpx) with no max_side: 6000 x 3000 decodes at 1/2.
  const ColourImage big =
      decodeColourImage(encodeJpeg(6000, 3000, 1, std::string(6000 * 3000, '\x60'), false), "big");
  EXPECT_EQ(big.width(), 3000);
  EXPECT_EQ(big.height(), 1500);
  EXPECT_NEAR(big.rgb[0].at(1000, 700), 0x60 / 255.0f, 2 / 255.0f);
}

TEST_F(ImageDecode, AFileReplacedAfterItWasReadCannotChangeWhatIsDecoded) {
  const std::string a = handMadePng(16, 16, 8, 0, pngRows(16, 16, [](int, int) { return 10; }));
  const std::string path = write("photo.png", a);
  const std::string bytes = readBytes(path);
  // Replaced by a file that crashed VTK's reader, after the read: the decoder sees the first.
  writeBytes(path, pngWithSecondIhdr());
  const ColourImage img = decodeColourImage(bytes, path);
  EXPECT_FLOAT_EQ(img.rgb[0].at(7, 7), 10 / 255.0f);
  // Swapped by rename while loaded over and over: every load is the good file or a clean error
  // about the bad one, never a crash and never the good file's check with the bad file's decode.
  const std::string good = write("good.png", a), bad = write("bad.png", pngWithFilterByte5());
  writeBytes(path, a);
  std::atomic<bool> stop{false};
  std::thread swapper([&] {
    for (int i = 0; !stop; ++i) {
      const std::string tmp = path + ".tmp";
      std::filesystem::copy_file(i % 2 ? bad : good, tmp,
                                 std::filesystem::copy_options::overwrite_existing);
      std::filesystem::rename(tmp, path);
    }
  });
  // Until each file was seen often (the swapper needs a moment to start), 20000 loads at most.
  int goods = 0, refused = 0;
  for (int i = 0; i < 20000 && (goods < 100 || refused < 100); ++i) {
    try {
      const ColourImage got = loadColourImage(path);
      EXPECT_FLOAT_EQ(got.rgb[0].at(3, 3), 10 / 255.0f);
      ++goods;
    } catch (const ImageError& e) {
      EXPECT_THAT(e.what(), HasSubstr("bad adaptive filter value"));
      ++refused;
    }
  }
  stop = true;
  swapper.join();
  EXPECT_GE(goods, 100);
  EXPECT_GE(refused, 100);
  std::printf("swap race: %d good loads, %d refused\n", goods, refused);
}

}  // namespace image_decode_test
