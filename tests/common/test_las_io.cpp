/// \file test_las_io.cpp
/// \brief readLas / writeLas / writeClassifiedLas on files the tests write with a known header:
/// every point format round trip, the classified copy byte for byte, the CRS records, and a UTM
/// tile through loadCloud with re-centring.

#include "io_test_utils.h"
#include "las_test_utils.h"
#include "support/test_files.h"

#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/common/las_file.h>

#include <cmath>
#include <random>

namespace {

using pcl_terrain::io::LasFile;
using pcl_terrain::io::LasHeader;
using pcl_terrain::io::LasPoint;
using pcl_terrain::io::LasVlr;
using pcl_terrain::io::readLas;
using pcl_terrain::io::writeClassifiedLas;
using pcl_terrain::io::writeLas;
using pcl_terrain::test::readBytes;
using pcl_terrain_test::knownHeader;
using pcl_terrain_test::randomPoints;
using pcl_terrain_test::textVlr;

using LasIo = pcl_terrain_test::TempDirTest;

constexpr const char* kWkt =
    "PROJCS[\"WGS 84 / UTM zone 32N\",GEOGCS[\"WGS 84\"],AUTHORITY[\"EPSG\",\"32632\"]]";

/// The header fields writeLas() keeps from what it was given.
void expectKeptFields(const LasHeader& got, const LasHeader& want) {
  EXPECT_EQ(got.file_source_id, want.file_source_id);
  EXPECT_EQ(got.global_encoding, want.global_encoding);
  EXPECT_EQ(got.project_id, want.project_id);
  EXPECT_EQ(got.version_major, want.version_major);
  EXPECT_EQ(got.version_minor, want.version_minor);
  EXPECT_EQ(got.system_identifier, want.system_identifier);
  EXPECT_EQ(got.generating_software, want.generating_software);
  EXPECT_EQ(got.creation_day, want.creation_day);
  EXPECT_EQ(got.creation_year, want.creation_year);
  EXPECT_EQ(got.point_format, want.point_format);
  EXPECT_EQ(got.point_record_length, want.point_record_length);
  EXPECT_EQ(got.scale, want.scale);
  EXPECT_EQ(got.offset, want.offset);
}

/// The header fields writeLas() derives, recomputed from the points and VLRs.
void expectDerivedFields(const LasHeader& got, const std::vector<LasPoint>& points,
                         const std::vector<LasVlr>& vlrs, std::uint64_t file_size) {
  const int minor = got.version_minor;
  EXPECT_EQ(got.header_size, minor >= 4 ? 375u : minor == 3 ? 235u : 227u);
  std::uint32_t offset = got.header_size, vlr_count = 0;
  for (const LasVlr& v : vlrs)
    if (!v.extended) offset += 54 + static_cast<std::uint32_t>(v.data.size()), ++vlr_count;
  EXPECT_EQ(got.offset_to_point_data, offset);
  EXPECT_EQ(got.number_of_vlrs, vlr_count);
  EXPECT_EQ(got.point_count, points.size());
  const bool legacy = minor < 4 || got.point_format < 6;
  EXPECT_EQ(got.legacy_point_count, legacy ? points.size() : 0u);
  std::array<std::uint64_t, 15> by_return{};
  std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const LasPoint& p : points) {
    ++by_return[p.return_number - 1];
    const double v[3] = {p.x, p.y, p.z};
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], v[a]), hi[a] = std::max(hi[a], v[a]);
  }
  if (minor < 4) std::fill(by_return.begin() + 5, by_return.end(), 0);  // files hold returns 1-5
  EXPECT_EQ(got.points_by_return, by_return);
  for (int r = 0; r < 5; ++r) EXPECT_EQ(got.legacy_points_by_return[r], legacy ? by_return[r] : 0);
  EXPECT_EQ(got.min, lo);
  EXPECT_EQ(got.max, hi);
  std::uint64_t evlr_bytes = 0;
  for (const LasVlr& v : vlrs)
    if (v.extended) evlr_bytes += 60 + v.data.size();
  const std::uint64_t points_end = offset + points.size() * std::uint64_t{got.point_record_length};
  EXPECT_EQ(got.start_of_first_evlr, evlr_bytes ? points_end : 0u);
  EXPECT_EQ(file_size, points_end + evlr_bytes);
}

TEST_F(LasIo, EveryPointFormatRoundTripsWithEveryField) {
  for (int minor : {2, 3, 4}) {
    const int last_format = minor == 2 ? 3 : minor == 3 ? 5 : 10;
    for (int format = 0; format <= last_format; ++format) {
      const unsigned seed = 1000u * minor + format;
      SCOPED_TRACE("LAS 1." + std::to_string(minor) + " format " + std::to_string(format) +
                   " seed " + std::to_string(seed));
      const LasHeader h = knownHeader(minor, format);
      const auto points = randomPoints(200, h, seed);
      std::vector<LasVlr> vlrs = {textVlr("LASF_Projection", 2112, kWkt + std::string(1, '\0')),
                                  textVlr("pcl_terrain", 7, "a second record")};
      if (minor == 4) vlrs.push_back(textVlr("pcl_terrain", 8, "an extended record", true));
      const std::string file = path("f.las");
      std::string error;
      ASSERT_TRUE(writeLas(file, h, vlrs, points, error)) << error;
      LasFile las;
      ASSERT_TRUE(readLas(file, las, error)) << error;
      expectKeptFields(las.header(), h);
      expectDerivedFields(las.header(), points, vlrs, readBytes(file).size());
      ASSERT_EQ(las.vlrs().size(), vlrs.size());
      for (std::size_t k = 0; k < vlrs.size(); ++k) {
        EXPECT_EQ(las.vlrs()[k].user_id, vlrs[k].user_id);
        EXPECT_EQ(las.vlrs()[k].record_id, vlrs[k].record_id);
        EXPECT_EQ(las.vlrs()[k].description, vlrs[k].description);
        EXPECT_EQ(las.vlrs()[k].data, vlrs[k].data);
        EXPECT_EQ(las.vlrs()[k].extended, vlrs[k].extended);
      }
      EXPECT_EQ(las.crsWkt(), kWkt);
      ASSERT_EQ(las.size(), points.size());
      for (std::size_t i = 0; i < points.size(); ++i) {
        pcl_terrain_test::expectSamePoint(las.point(i), points[i]);
        EXPECT_EQ(las.x(i), points[i].x);
        EXPECT_EQ(las.y(i), points[i].y);
        EXPECT_EQ(las.z(i), points[i].z);
        EXPECT_EQ(las.classification(i), points[i].classification);
        EXPECT_EQ(las.returnNumber(i), points[i].return_number);
        EXPECT_EQ(las.numberOfReturns(i), points[i].number_of_returns);
        EXPECT_EQ(las.intensity(i), points[i].intensity);
        EXPECT_EQ(las.gpsTime(i), points[i].gps_time);
        const std::array<std::uint16_t, 3> rgb = {points[i].red, points[i].green, points[i].blue};
        EXPECT_EQ(las.rgb(i), rgb);
        if (::testing::Test::HasFailure()) return;  // one point's story is enough
      }
    }
  }
}

TEST_F(LasIo, ClassifiedCopyDiffersOnlyInClassBitsAndKeepsFlags) {
  for (int format : {1, 3, 6, 10}) {
    SCOPED_TRACE("format " + std::to_string(format) + " seed " + std::to_string(31 + format));
    const LasHeader h = knownHeader(format >= 6 ? 4 : 2, format);
    const auto points = randomPoints(300, h, 31 + format);
    const std::string in_file = path("in.las"), out_file = path("out.las");
    std::string error;
    std::vector<LasVlr> vlrs = {textVlr("LASF_Projection", 2112, kWkt)};
    if (format >= 6) vlrs.push_back(textVlr("pcl_terrain", 9, "kept after the points", true));
    ASSERT_TRUE(writeLas(in_file, h, vlrs, points, error)) << error;
    LasFile las;
    ASSERT_TRUE(readLas(in_file, las, error)) << error;
    std::vector<std::uint8_t> classes(las.size());
    std::mt19937 rng(7u + format);
    for (auto& c : classes) c = static_cast<std::uint8_t>(rng() % (format >= 6 ? 256 : 32));
    ASSERT_TRUE(writeClassifiedLas(out_file, las, classes, error)) << error;

    const std::string a = readBytes(in_file), b = readBytes(out_file);
    ASSERT_EQ(a.size(), b.size());
    const std::size_t begin = las.header().offset_to_point_data;
    const std::size_t len = las.header().point_record_length, at = format >= 6 ? 16 : 15;
    std::size_t changed = 0;
    for (std::size_t k = 0; k < a.size(); ++k) {
      if (a[k] == b[k]) continue;
      ++changed;
      ASSERT_GE(k, begin) << "byte " << k << " changed in the header or VLRs";
      ASSERT_EQ((k - begin) % len, at) << "byte " << k << " is not a classification byte";
      ASSERT_LT((k - begin) / len, las.size()) << "byte " << k << " after the points changed";
    }
    EXPECT_GT(changed, las.size() / 2);  // random classes: most bytes must differ
    LasFile out;
    ASSERT_TRUE(readLas(out_file, out, error)) << error;
    for (std::size_t i = 0; i < out.size(); ++i) {
      const LasPoint p = out.point(i);
      EXPECT_EQ(p.classification, classes[i]) << i;
      EXPECT_EQ(p.synthetic, points[i].synthetic) << i;
      EXPECT_EQ(p.key_point, points[i].key_point) << i;
      EXPECT_EQ(p.withheld, points[i].withheld) << i;
    }
  }
}

TEST_F(LasIo, ClassifiedCopyRefusesClassesTheFormatCannotHold) {
  const LasHeader h = knownHeader(2, 1);
  std::string error;
  ASSERT_TRUE(writeLas(path("in.las"), h, {}, randomPoints(5, h, 3), error)) << error;
  LasFile las;
  ASSERT_TRUE(readLas(path("in.las"), las, error)) << error;
  std::vector<std::uint8_t> classes(5, 2);
  classes[3] = 40;
  EXPECT_FALSE(writeClassifiedLas(path("out.las"), las, classes, error));
  EXPECT_EQ(error, "class 40 of point 3 does not fit format 1 (0-31)");
  EXPECT_FALSE(writeClassifiedLas(path("out.las"), las, {2, 2}, error));
  EXPECT_EQ(error, "2 classes for 5 points");
  EXPECT_TRUE(readBytes(path("out.las")).empty());
}

TEST_F(LasIo, GeoKeyDirectoryGivesTheEpsgCode) {
  // Directory 1.1.0 with 3 keys: model type (1024), projected CS (3072), a key stored elsewhere.
  const std::vector<std::uint16_t> keys = {1,    1, 0, 3,     1024, 0,     1, 1,
                                           3072, 0, 1, 32632, 4099, 34736, 1, 0};
  LasVlr geo;
  geo.user_id = "LASF_Projection";
  geo.record_id = 34735;
  geo.data.resize(keys.size() * 2);
  std::memcpy(geo.data.data(), keys.data(), geo.data.size());
  const LasHeader h = knownHeader(2, 0);
  std::string error;
  ASSERT_TRUE(writeLas(path("geo.las"), h, {geo}, randomPoints(3, h, 5), error)) << error;
  LasFile las;
  ASSERT_TRUE(readLas(path("geo.las"), las, error)) << error;
  EXPECT_EQ(las.geoKeys(), keys);
  EXPECT_EQ(las.epsg(), 32632);
  EXPECT_EQ(las.crsWkt(), "");
  EXPECT_EQ(las.crs(), "EPSG:32632") << "no WKT: the GeoKeyDirectory's code";
}

TEST_F(LasIo, TheCheckedLoadHandsBackTheFileItRead) {
  // One read of a LAS input serves the cloud, the classified copy's records and the DTM's CRS.
  const LasHeader h = knownHeader(4, 6);
  const auto points = randomPoints(300, h, 77);
  std::string error;
  ASSERT_TRUE(writeLas(path("tile.las"), h,
                       {textVlr("LASF_Projection", 2112, kWkt + std::string(1, '\0'))}, points,
                       error))
      << error;
  pcl::PointCloud<pcl::PointXYZ> cloud, plain;
  Eigen::Vector3d offset, plain_offset;
  LasFile las;
  ASSERT_TRUE(pcl_terrain::io::loadCheckedCloud(path("tile.las"), cloud, offset, error, las))
      << error;
  ASSERT_TRUE(pcl_terrain::io::loadCheckedCloud(path("tile.las"), plain, plain_offset, error));
  EXPECT_EQ(std::string(las.bytes().begin(), las.bytes().end()), readBytes(path("tile.las")))
      << "the file as read, every byte";
  EXPECT_EQ(las.crs(), kWkt);
  ASSERT_EQ(las.size(), points.size());
  ASSERT_EQ(cloud.size(), plain.size());
  EXPECT_EQ(offset, plain_offset);
  for (std::size_t i = 0; i < cloud.size(); ++i)
    ASSERT_EQ(cloud[i].getVector3fMap(), plain[i].getVector3fMap()) << i;
  // Another format leaves it empty; a refused file too.
  pcl::PointCloud<pcl::PointXYZ> pcd;
  pcd.push_back({1.0f, 2.0f, 3.0f});
  ASSERT_TRUE(pcl_terrain::io::savePcdAtomically(path("p.pcd"), pcd, error)) << error;
  ASSERT_TRUE(pcl_terrain::io::loadCheckedCloud(path("p.pcd"), cloud, offset, error, las));
  EXPECT_EQ(las.size(), 0u);
  EXPECT_TRUE(las.bytes().empty());
  pcl_terrain::test::writeBytes(path("bad.las"), std::string(50, '\0'));
  EXPECT_FALSE(pcl_terrain::io::loadCheckedCloud(path("bad.las"), cloud, offset, error, las));
  EXPECT_EQ(las.size(), 0u);
}

TEST_F(LasIo, UtmTileLoadsRecentredToTheMillimetre) {
  LasHeader h = knownHeader(2, 1);
  h.scale = {0.001, 0.001, 0.001};
  h.offset = {500000.0, 5400000.0, 0.0};
  std::mt19937 rng(2026);
  std::uniform_int_distribution<int> mm(-500000, 500000);
  std::vector<LasPoint> points(2000);
  for (LasPoint& p : points) {
    p.x = 512345.0 + mm(rng) * 0.001;
    p.y = 5400000.0 + mm(rng) * 0.001;
    p.z = 250.0 + (mm(rng) / 10) * 0.001;  // +-50 m
  }
  std::string error;
  ASSERT_TRUE(writeLas(path("utm.las"), h, {}, points, error)) << error;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  Eigen::Vector3d offset;
  ASSERT_TRUE(pcl_terrain::io::loadCloud(path("utm.las"), cloud, error, &offset)) << error;
  ASSERT_EQ(cloud.size(), points.size());
  EXPECT_EQ(cloud.width, points.size());
  EXPECT_EQ(cloud.height, 1u);
  EXPECT_NEAR(offset.y(), 5400000.0, 600.0);  // re-centred, not stored as float32 UTM
  EXPECT_NEAR(offset.x(), 512345.0, 600.0);
  double worst = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    worst = std::max(worst, std::fabs(cloud[i].x + offset.x() - points[i].x));
    worst = std::max(worst, std::fabs(cloud[i].y + offset.y() - points[i].y));
    worst = std::max(worst, std::fabs(cloud[i].z + offset.z() - points[i].z));
  }
  EXPECT_LT(worst, 1e-3) << "[m], seed 2026";
}

}  // namespace
