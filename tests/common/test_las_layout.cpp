/// \file test_las_layout.cpp
/// \brief writeLas's bytes checked at the offsets of the LAS 1.4 R15 tables, not through our own
/// reader: a round trip alone would pass a field that reader and writer both put in the wrong
/// place.

#include "io_test_utils.h"
#include "las_test_utils.h"
#include "support/test_files.h"

#include <pcl_terrain/common/las_file.h>

namespace {

using pcl_terrain::io::LasPoint;

using LasLayout = pcl_terrain_test::TempDirTest;

template <typename T>
T valueAt(const std::string& bytes, std::size_t at) {
  T v{};
  EXPECT_LE(at + sizeof(T), bytes.size());
  if (at + sizeof(T) <= bytes.size()) std::memcpy(&v, bytes.data() + at, sizeof(T));
  return v;
}

/// One point with a distinct value in every field.
LasPoint distinctPoint(const pcl_terrain::io::LasHeader& h, bool extended) {
  LasPoint p;
  p.x = 0x01020304 * h.scale[0] + h.offset[0];
  p.y = -5 * h.scale[1] + h.offset[1];
  p.z = 7 * h.scale[2] + h.offset[2];
  p.intensity = 0xABCD;
  p.return_number = 3;
  p.number_of_returns = extended ? 12 : 5;
  p.scan_direction = true;
  p.classification = extended ? 200 : 9;
  p.key_point = p.withheld = true;
  p.overlap = extended;
  p.scanner_channel = extended ? 2 : 0;
  p.scan_angle = extended ? -1234 : -12;
  p.user_data = 0x5A;
  p.point_source_id = 0x1234;
  p.gps_time = 123.5;
  p.red = 0x1111, p.green = 0x2222, p.blue = 0x3333, p.nir = 0x4444;
  p.wave = {7, 0x0102030405060708ULL, 0xA0B0C0D0u, 1.5f, 2.5f, 3.5f, 4.5f};
  return p;
}

TEST_F(LasLayout, RecordFieldsAtTheSpecOffsets) {
  // Per format: GPS time, RGB, NIR, wave packet offsets; -1 where the format has none.
  const int gps[11] = {-1, 20, -1, 20, 20, 20, 22, 22, 22, 22, 22};
  const int rgb[11] = {-1, -1, 20, 28, -1, 28, -1, 30, 30, -1, 30};
  const int nir[11] = {-1, -1, -1, -1, -1, -1, -1, -1, 36, -1, 36};
  const int wave[11] = {-1, -1, -1, -1, 28, 34, -1, -1, -1, 30, 38};
  for (int f = 0; f <= 10; ++f) {
    SCOPED_TRACE("format " + std::to_string(f));
    const bool ext = f >= 6;
    const auto h = pcl_terrain_test::knownHeader(4, f);
    std::string error;
    ASSERT_TRUE(pcl_terrain::io::writeLas(path("one.las"), h, {}, {distinctPoint(h, ext)}, error))
        << error;
    const std::string b = pcl_terrain::test::readBytes(path("one.las"));
    ASSERT_EQ(b.size(), 375u + h.point_record_length);
    const std::string r = b.substr(375);
    EXPECT_EQ(valueAt<std::int32_t>(r, 0), 0x01020304);
    EXPECT_EQ(valueAt<std::int32_t>(r, 4), -5);
    EXPECT_EQ(valueAt<std::int32_t>(r, 8), 7);
    EXPECT_EQ(valueAt<std::uint16_t>(r, 12), 0xABCD);
    if (!ext) {
      EXPECT_EQ(valueAt<std::uint8_t>(r, 14), 3 | 5 << 3 | 1 << 6);
      EXPECT_EQ(valueAt<std::uint8_t>(r, 15), 9 | 1 << 6 | 1 << 7);
      EXPECT_EQ(valueAt<std::int8_t>(r, 16), -12);
      EXPECT_EQ(valueAt<std::uint16_t>(r, 18), 0x1234);
    } else {
      EXPECT_EQ(valueAt<std::uint8_t>(r, 14), 3 | 12 << 4);
      EXPECT_EQ(valueAt<std::uint8_t>(r, 15), 1 << 1 | 1 << 2 | 1 << 3 | 2 << 4 | 1 << 6);
      EXPECT_EQ(valueAt<std::uint8_t>(r, 16), 200);
      EXPECT_EQ(valueAt<std::int16_t>(r, 18), -1234);
      EXPECT_EQ(valueAt<std::uint16_t>(r, 20), 0x1234);
    }
    EXPECT_EQ(valueAt<std::uint8_t>(r, 17), 0x5A);
    if (gps[f] >= 0) {
      EXPECT_EQ(valueAt<double>(r, gps[f]), 123.5);
    }
    if (rgb[f] >= 0) {
      EXPECT_EQ(valueAt<std::uint16_t>(r, rgb[f]), 0x1111);
      EXPECT_EQ(valueAt<std::uint16_t>(r, rgb[f] + 4), 0x3333);
    }
    if (nir[f] >= 0) {
      EXPECT_EQ(valueAt<std::uint16_t>(r, nir[f]), 0x4444);
    }
    if (wave[f] >= 0) {
      EXPECT_EQ(valueAt<std::uint8_t>(r, wave[f]), 7);
      EXPECT_EQ(valueAt<std::uint64_t>(r, wave[f] + 1), 0x0102030405060708ULL);
      EXPECT_EQ(valueAt<std::uint32_t>(r, wave[f] + 9), 0xA0B0C0D0u);
      EXPECT_EQ(valueAt<float>(r, wave[f] + 13), 1.5f);
      EXPECT_EQ(valueAt<float>(r, wave[f] + 25), 4.5f);
    }
  }
}

TEST_F(LasLayout, HeaderFieldsAtTheSpecOffsets) {
  for (int minor : {2, 4}) {
    SCOPED_TRACE("LAS 1." + std::to_string(minor));
    const auto h = pcl_terrain_test::knownHeader(minor, 1);
    std::string error;
    ASSERT_TRUE(pcl_terrain::io::writeLas(path("one.las"), h, {}, {distinctPoint(h, false)}, error))
        << error;
    const std::string b = pcl_terrain::test::readBytes(path("one.las"));
    const std::uint16_t size = minor == 4 ? 375 : 227;
    EXPECT_EQ(b.substr(0, 4), "LASF");
    EXPECT_EQ(valueAt<std::uint16_t>(b, 4), 31);  // file source id
    EXPECT_EQ(valueAt<std::uint8_t>(b, 8), 1);    // first GUID byte
    EXPECT_EQ(valueAt<std::uint8_t>(b, 25), minor);
    EXPECT_EQ(b.substr(26, 16), "pcl_terrain test");
    EXPECT_EQ(valueAt<std::uint16_t>(b, 90), 359);
    EXPECT_EQ(valueAt<std::uint16_t>(b, 94), size);
    EXPECT_EQ(valueAt<std::uint32_t>(b, 96), size);  // no VLRs: points follow the header
    EXPECT_EQ(valueAt<std::uint8_t>(b, 104), 1);
    EXPECT_EQ(valueAt<std::uint16_t>(b, 105), 29);  // 28 + 1 % 3
    EXPECT_EQ(valueAt<std::uint32_t>(b, 107), 1u);
    EXPECT_EQ(valueAt<std::uint32_t>(b, 111 + 4 * 2), 1u);             // one point of return 3
    EXPECT_EQ(valueAt<double>(b, 139), 0.001);                         // y scale
    EXPECT_EQ(valueAt<double>(b, 163), 5400000.0);                     // y offset
    EXPECT_EQ(valueAt<double>(b, 179), 0x01020304 * 0.01 + 500000.0);  // max x, then min x
    EXPECT_EQ(valueAt<double>(b, 187), 0x01020304 * 0.01 + 500000.0);
    EXPECT_EQ(valueAt<double>(b, 203), -5 * 0.001 + 5400000.0);  // min y
    if (minor == 4) {
      EXPECT_EQ(valueAt<std::uint64_t>(b, 247), 1u);
      EXPECT_EQ(valueAt<std::uint64_t>(b, 255 + 8 * 2), 1u);
    }
  }
}

}  // namespace
