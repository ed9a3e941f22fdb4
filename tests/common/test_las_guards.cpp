/// \file test_las_guards.cpp
/// \brief readLas and loadCloud on lying LAS headers (each a valid file with one field patched),
/// truncated and foreign files, and LAZ: refused with the reason, the same through both paths.

#include "io_test_utils.h"
#include "las_test_utils.h"
#include "support/test_files.h"

#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/common/las_file.h>

#include <limits>

namespace {

using pcl_terrain::io::kLazRefusal;
using pcl_terrain::io::LasFile;
using pcl_terrain::io::LasHeader;
using pcl_terrain::io::LasVlr;
using pcl_terrain_test::patch;
using pcl_terrain_test::textVlr;

// Header offsets of the fields the tests patch (LAS 1.4 R15, table 3).
constexpr std::size_t kVersionMajor = 24, kHeaderSize = 94, kPointOffset = 96, kVlrCount = 100;
constexpr std::size_t kFormat = 104, kRecordLength = 105, kLegacyCount = 107, kXScale = 131;
constexpr std::size_t kZScale = 147, kFirstEvlr = 235, kPointCount = 247;

class LasGuards : public pcl_terrain_test::CloudLoadTest {
 protected:
  /// The bytes of a valid file of n points written by writeLas().
  std::string valid(int minor, int format, std::size_t n, const std::vector<LasVlr>& vlrs = {}) {
    const LasHeader h = pcl_terrain_test::knownHeader(minor, format);
    std::string error;
    EXPECT_TRUE(pcl_terrain::io::writeLas(path("valid.las"), h, vlrs,
                                          pcl_terrain_test::randomPoints(n, h, 17), error))
        << error;
    return pcl_terrain::test::readBytes(path("valid.las"));
  }
  /// Writes bytes as name, expects readLas and loadCloud to refuse it with one reason; returns it.
  std::string refusal(const std::string& bytes, const std::string& name = "lying.las") {
    const std::string file = write(name, bytes);
    LasFile las;
    std::string error;
    EXPECT_FALSE(pcl_terrain::io::readLas(file, las, error));
    EXPECT_EQ(las.size(), 0u);
    EXPECT_TRUE(las.bytes().empty());
    EXPECT_EQ(failure(file), error);
    return error;
  }
};

TEST_F(LasGuards, CountBeyondTheFileIsTruncated) {
  std::string f = valid(2, 3, 10);  // format 3: 34-byte records
  patch<std::uint32_t>(f, kLegacyCount, 1000);
  EXPECT_EQ(refusal(f),
            "truncated: header says 1000 points of 34 bytes, file holds 340 bytes of "
            "point data");
  patch<std::uint32_t>(f, kLegacyCount, 200000000);  // at the limit: still no allocation
  EXPECT_EQ(refusal(f),
            "truncated: header says 200000000 points of 34 bytes, file holds 340 "
            "bytes of point data");
}

TEST_F(LasGuards, PointDataOffsetOutsideTheFileOrInsideTheHeader) {
  std::string f = valid(2, 0, 4);
  const auto size = static_cast<std::uint32_t>(f.size());
  patch<std::uint32_t>(f, kPointOffset, size + 100);
  EXPECT_EQ(refusal(f), "offset to point data " + std::to_string(size + 100) +
                            " lies beyond the end of the file (" + std::to_string(size) +
                            " bytes)");
  patch<std::uint32_t>(f, kPointOffset, 100);
  EXPECT_EQ(refusal(f), "offset to point data 100 lies inside the 227-byte header");
}

TEST_F(LasGuards, RecordLengthBelowTheFormatsAndUnknownFormat) {
  std::string f = valid(2, 3, 4);
  patch<std::uint16_t>(f, kRecordLength, 20);
  EXPECT_EQ(refusal(f), "point record length 20 is below the 34 bytes of format 3");
  patch<std::uint8_t>(f, kFormat, 11);
  EXPECT_EQ(refusal(f), "point data record format 11 is not one of LAS's 0-10");
}

TEST_F(LasGuards, ExtendedCountDisagreesOrOverflows) {
  std::string f = valid(4, 1, 10);  // format 1 in 1.4: the legacy count is 10 as well
  patch<std::uint64_t>(f, kPointCount, (1ULL << 32) + 10);  // what a 32-bit wrap would leave
  EXPECT_EQ(refusal(f), "legacy point count 10 disagrees with the 1.4 point count 4294967306");
  std::string g = valid(4, 6, 10);  // format 6: legacy count 0, only the 64-bit one
  patch<std::uint64_t>(g, kPointCount, 1ULL << 40);
  EXPECT_EQ(refusal(g), "header says 1099511627776 points, above the limit of 200000000");
}

TEST_F(LasGuards, HeaderSmallerThanTheVersionsOrTheFile) {
  std::string f = valid(4, 6, 2);
  patch<std::uint16_t>(f, kHeaderSize, 235);
  EXPECT_EQ(refusal(f), "header size 235 is below the 375 bytes of LAS 1.4");
  std::string g = valid(2, 0, 2);
  patch<std::uint16_t>(g, kHeaderSize, 200);
  EXPECT_EQ(refusal(g), "header size 200 is below the 227 bytes of LAS 1.2");
  EXPECT_EQ(refusal(g.substr(0, 100)),
            "truncated: file of 100 bytes is smaller than the 227-byte LAS header");
  patch<std::uint8_t>(g, kVersionMajor, 2);
  EXPECT_EQ(refusal(g), "unsupported LAS version 2.2 (reads 1.0-1.4)");
  EXPECT_EQ(refusal("PK\x03\x04 not a las file"), "not a LAS file (no LASF signature)");
}

TEST_F(LasGuards, ZeroOrNanScale) {
  std::string f = valid(3, 2, 3);
  patch<double>(f, kXScale, 0.0);
  EXPECT_EQ(refusal(f), "x scale 0 is not a finite non-zero number");
  patch<double>(f, kXScale, 0.01);
  patch<double>(f, kZScale, std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(refusal(f), "z scale nan is not a finite non-zero number");
}

TEST_F(LasGuards, VlrsRunningPastThePointData) {
  const std::string wkt = "PROJCS[\"x\"]";
  std::string f = valid(2, 1, 3, {textVlr("LASF_Projection", 2112, wkt)});
  const std::string offset = std::to_string(227 + 54 + wkt.size());
  std::string g = f;
  patch<std::uint16_t>(g, 227 + 20, 60000);  // the VLR's length field
  EXPECT_EQ(refusal(g),
            "VLR 0 (LASF_Projection 2112, 60000 bytes) runs past the point data "
            "offset " +
                offset);
  patch<std::uint32_t>(f, kVlrCount, 5);
  EXPECT_EQ(refusal(f), "VLR 1 header runs past the point data offset " + offset);
}

TEST_F(LasGuards, EvlrsInsideThePointsOrPastTheEnd) {
  std::string f = valid(4, 7, 5, {textVlr("pcl_terrain", 8, "after the points", true)});
  const std::uint64_t points_end = 375 + 5 * 37;  // format 7: 36 bytes + 7 % 3 = 1 extra
  std::string g = f;
  patch<std::uint64_t>(g, kFirstEvlr, 375);
  EXPECT_EQ(refusal(g), "EVLRs start at 375, before the end of the point data (" +
                            std::to_string(points_end) + ")");
  patch<std::uint64_t>(f, points_end + 20, 1000000);  // the EVLR's 64-bit length
  EXPECT_EQ(refusal(f), "EVLR 0 (pcl_terrain 8, 1000000 bytes) runs past the end of the file (" +
                            std::to_string(f.size()) + " bytes)");
}

TEST_F(LasGuards, LazIsRefusedByNameOrCompressionBit) {
  const std::string f = valid(2, 1, 3);
  EXPECT_EQ(refusal(f, "tile.laz"), kLazRefusal);
  EXPECT_EQ(refusal(f, "TILE.LAZ"), kLazRefusal);
  std::string g = f;
  patch<std::uint8_t>(g, kFormat, 0x80 | 1);  // LASzip's mark in a file named .las
  EXPECT_EQ(refusal(g), kLazRefusal);
  EXPECT_EQ(std::string(kLazRefusal),
            "compressed LAS (LAZ) is not read; convert it with laszip or PDAL first");
  EXPECT_EQ(failure(path("missing.laz")), "file not found");
}

}  // namespace
