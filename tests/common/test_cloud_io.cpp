/// \file test_cloud_io.cpp
/// \brief loadCloud / loadNpyInt32 / checkPcdHeader / atomic writes on fixed, byte-exact inputs.

#include "io_test_utils.h"
#include "support/test_files.h"

#include <pcl_terrain/common/cloud_io.h>

#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <random>

namespace {

using pcl_terrain::io::checkPcdHeader;
using pcl_terrain::io::loadCloud;
using pcl_terrain_test::bytesOf;
using pcl_terrain_test::npyFile;
using ::testing::HasSubstr;

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

using CloudIo = pcl_terrain_test::CloudLoadTest;

/// A 4 x 3 organised cloud with point k = (k, 2k, -k) and a NaN at index 5.
template <typename PointT>
pcl::PointCloud<PointT> organisedCloud() {
  pcl::PointCloud<PointT> c(4, 3);
  for (std::size_t k = 0; k < c.size(); ++k) {
    c[k].x = static_cast<float>(k);
    c[k].y = 2.0f * k;
    c[k].z = -static_cast<float>(k);
  }
  c[5].x = c[5].y = c[5].z = std::numeric_limits<float>::quiet_NaN();
  c.is_dense = false;
  return c;
}

void expectOrganisedValues(const Cloud& c) {
  ASSERT_EQ(c.size(), 12u);
  EXPECT_EQ(c.width, 4u);
  EXPECT_EQ(c.height, 3u);
  EXPECT_FALSE(c.is_dense);
  EXPECT_TRUE(std::isnan(c[5].x));
  EXPECT_FLOAT_EQ(c[7].x, 7.0f);
  EXPECT_FLOAT_EQ(c[7].y, 14.0f);
  EXPECT_FLOAT_EQ(c[11].z, -11.0f);
}

TEST_F(CloudIo, PcdAsciiBinaryCompressedKeepOrganisation) {
  const auto c = organisedCloud<pcl::PointXYZ>();
  ASSERT_EQ(pcl::io::savePCDFileASCII(path("a.pcd"), c), 0);
  ASSERT_EQ(pcl::io::savePCDFileBinary(path("b.pcd"), c), 0);
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(path("c.pcd"), c), 0);
  for (const char* f : {"a.pcd", "b.pcd", "c.pcd"}) {
    SCOPED_TRACE(f);
    std::string error;
    EXPECT_TRUE(checkPcdHeader(path(f), error)) << error;
    expectOrganisedValues(success(path(f)));
  }
}

TEST_F(CloudIo, PcdExtraFieldsIntensityAndRgb) {
  const auto ci = organisedCloud<pcl::PointXYZI>();
  const auto crgb = organisedCloud<pcl::PointXYZRGB>();
  ASSERT_EQ(pcl::io::savePCDFileASCII(path("i.pcd"), ci), 0);
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(path("rgb.pcd"), crgb), 0);
  expectOrganisedValues(success(path("i.pcd")));
  expectOrganisedValues(success(path("rgb.pcd")));
}

TEST_F(CloudIo, PcdDoubleCoordinatesAreConverted) {
  // PCL's own PointXYZ conversion leaves float64 x/y/z unset; ours converts them.
  std::string body;
  const std::vector<double> xyz = {1.5, -2.25, 3.0, 1e3, 2e3, 3e3};
  const std::string header =
      "VERSION 0.7\nFIELDS x y z\nSIZE 8 8 8\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA binary\n";
  const Cloud c = success(write("d.pcd", header + bytesOf(xyz)));
  ASSERT_EQ(c.size(), 2u);
  EXPECT_FLOAT_EQ(c[0].y, -2.25f);
  EXPECT_FLOAT_EQ(c[1].z, 3000.0f);
}

TEST_F(CloudIo, PcdRandomBytesAndEmptyFileAreRejected) {
  std::mt19937 rng(42);
  std::string junk(4096, '\0');
  for (char& ch : junk) ch = static_cast<char>(rng() & 0xff);
  EXPECT_THAT(failure(write("junk.pcd", junk)), HasSubstr("not a PCD file"));
  EXPECT_THAT(failure(write("text.pcd", "hello\nworld\n")), HasSubstr("not a PCD file"));
  EXPECT_EQ(failure(write("empty.pcd", "")), "empty file");
  std::string error;
  EXPECT_FALSE(checkPcdHeader(path("junk.pcd"), error));
  EXPECT_FALSE(checkPcdHeader(path("empty.pcd"), error));
  EXPECT_EQ(error, "empty file");
}

const char* kHeader16 =
    "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n";

TEST_F(CloudIo, PcdTruncatedBinary) {
  const std::string header =
      std::string(kHeader16) + "WIDTH 1000\nHEIGHT 1\nPOINTS 1000\nDATA binary\n";
  EXPECT_EQ(failure(write("t.pcd", header + std::string(320, '\0'))),
            "truncated: header promises 1000 points of 16 bytes, file has 320 data bytes");
}

TEST_F(CloudIo, PcdTruncatedCompressed) {
  pcl::PointCloud<pcl::PointXYZ> c(100, 10);
  for (std::size_t k = 0; k < c.size(); ++k)
    c[k].getVector3fMap() = Eigen::Vector3f(std::sin(k), k, 1.0f / (k + 1));
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(path("full.pcd"), c), 0);
  std::string bytes = pcl_terrain::test::readBytes(path("full.pcd"));
  EXPECT_THAT(failure(write("cut.pcd", bytes.substr(0, bytes.size() / 2))),
              HasSubstr("truncated: compressed block"));
  // A corrupted uncompressed-size word must be caught before PCL allocates from it.
  const std::size_t data = bytes.find("DATA binary_compressed\n") + 23;
  std::string bad = bytes;
  bad[data + 7] = '\x7f';
  EXPECT_THAT(failure(write("bad.pcd", bad)), HasSubstr("corrupt"));
}

TEST_F(CloudIo, PcdWithoutXyzFields) {
  const std::string f =
      write("abc.pcd",
            "VERSION 0.7\nFIELDS a b c\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\n"
            "HEIGHT 1\nPOINTS 2\nDATA ascii\n1 2 3\n4 5 6\n");
  EXPECT_EQ(failure(f), "no x/y/z fields (fields: a b c)");
}

TEST_F(CloudIo, PcdHugePointCountReturnsQuickly) {
  const auto start = std::chrono::steady_clock::now();
  for (const char* data : {"binary", "ascii", "binary_compressed"}) {
    SCOPED_TRACE(data);
    const std::string over = std::string(kHeader16) +
                             "WIDTH 1000000000\nHEIGHT 1\nPOINTS 1000000000\nDATA " + data + "\n";
    EXPECT_THAT(failure(write("huge.pcd", over + std::string(1024, '\0'))),
                HasSubstr("limit of 200000000"));
    // Below the limit, the size check against the 1 KB body must catch it.
    const std::string under =
        std::string(kHeader16) + "WIDTH 150000000\nHEIGHT 1\nPOINTS 150000000\nDATA " + data + "\n";
    EXPECT_THAT(failure(write("big.pcd", under + std::string(1024, '1'))),
                ::testing::AnyOf(HasSubstr("truncated"), HasSubstr("corrupt")));
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
}

TEST_F(CloudIo, PcdHeaderInconsistencies) {
  EXPECT_EQ(failure(write("wh.pcd", std::string(kHeader16) +
                                        "WIDTH 10\nHEIGHT 2\nPOINTS 10\nDATA ascii\n" +
                                        std::string(200, ' '))),
            "bad header: WIDTH 10 x HEIGHT 2 != POINTS 10");
  EXPECT_THAT(
      failure(write("size.pcd",
                    "FIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n")),
      HasSubstr("3 FIELDS but 2 SIZE"));
  EXPECT_THAT(failure(write(
                  "type.pcd",
                  "FIELDS x y z\nSIZE 4 4 4\nTYPE F F Q\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n")),
              HasSubstr("field 'z' has SIZE 4 TYPE Q"));
  EXPECT_THAT(
      failure(write("data.pcd",
                    "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA zip\n1 2 3\n")),
      HasSubstr("DATA 'zip'"));
  EXPECT_THAT(
      failure(write("nodata.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\n")),
      HasSubstr("no DATA line"));
  EXPECT_THAT(failure(write(
                  "neg.pcd",
                  "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH -1\nPOINTS 1\nDATA ascii\n1 2 3\n")),
              HasSubstr("WIDTH '-1'"));
  // Fewer ascii rows than POINTS passes the byte bound but the reader's row count catches it.
  EXPECT_THAT(failure(write("rows.pcd",
                            "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 3\nPOINTS 3\nDATA "
                            "ascii\n1.000 2.000 3.000\n")),
              HasSubstr("truncated: the ascii data has 1 rows"));
}

TEST_F(CloudIo, PcdIntegerCoordinatesAndCrlfHeader) {
  // Integer x/y/z pass the header check (PCL can read them) but are not metres we can trust.
  EXPECT_EQ(failure(write(
                "int.pcd",
                "FIELDS x y z\nSIZE 2 2 2\nTYPE I I I\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n")),
            "field x is not float32/float64");
  const Cloud c =
      success(write("crlf.pcd",
                    "VERSION 0.7\r\nFIELDS x y z\r\nSIZE 4 4 4\r\nTYPE F F F\r\n"
                    "WIDTH 2\r\nHEIGHT 1\r\nPOINTS 2\r\nDATA ascii\r\n1 2 3\r\n4 5 6\r\n"));
  ASSERT_EQ(c.size(), 2u);
  EXPECT_FLOAT_EQ(c[1].z, 6.0f);
}

// Extra integer fields of every size, signed and unsigned, each parsed at its own width: the
// extremes of each type load, one past them is named as out of range.
TEST_F(CloudIo, PcdAsciiIntegerFieldsAreCheckedAtTheirWidth) {
  const std::string header =
      "FIELDS x y z a b c d e f g h\nSIZE 4 4 4 1 1 2 2 4 4 8 8\nTYPE F F F I U I U I U I U\n"
      "WIDTH 1\nPOINTS 1\nDATA ascii\n";
  const Cloud c = success(write("ints.pcd", header + "1 2 3 -128 255 -32768 65535 -2147483648 "
                                                     "4294967295 -9223372036854775808 "
                                                     "18446744073709551615\n"));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_FLOAT_EQ(c[0].z, 3.0f);
  EXPECT_THAT(failure(write("u8.pcd", header + "1 2 3 0 256 0 0 0 0 0 0\n")),
              HasSubstr("field 'b': '256' is not a whole number in range"));
  EXPECT_THAT(failure(write("i16.pcd", header + "1 2 3 0 0 32768 0 0 0 0 0\n")),
              HasSubstr("field 'c': '32768'"));
  EXPECT_THAT(failure(write("u32.pcd", header + "1 2 3 0 0 0 0 0 -1 0 0\n")),
              HasSubstr("field 'f': '-1'"));
  EXPECT_THAT(failure(write("u64.pcd", header + "1 2 3 0 0 0 0 0 0 0 18446744073709551616\n")),
              HasSubstr("field 'h'"));
}

TEST_F(CloudIo, PcdZeroPointsIsAnEmptySuccess) {
  const Cloud c = success(
      write("zero.pcd",
            "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 0\nHEIGHT 1\nPOINTS 0\nDATA binary\n"));
  EXPECT_TRUE(c.empty());
  // The last header line may lack its newline when there is no data.
  EXPECT_TRUE(success(write("zero2.pcd",
                            "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 0\nPOINTS 0\nDATA ascii"))
                  .empty());
  // An empty labelled cloud round-trips through savePcdAtomically.
  std::string error;
  ASSERT_TRUE(pcl_terrain::io::savePcdAtomically(path("empty_labels.pcd"),
                                                 pcl::PointCloud<pcl::PointXYZL>(), error))
      << error;
  EXPECT_TRUE(success(path("empty_labels.pcd")).empty());
}

TEST_F(CloudIo, PlyValidBinaryAndAsciiDouble) {
  pcl::PointCloud<pcl::PointXYZ> c;
  for (int k = 0; k < 7; ++k) c.push_back(pcl::PointXYZ(k, -k, 0.5f * k));
  ASSERT_EQ(pcl::io::savePLYFileBinary(path("b.ply"), c), 0);
  const Cloud b = success(path("b.ply"));
  ASSERT_EQ(b.size(), 7u);
  EXPECT_FLOAT_EQ(b[6].y, -6.0f);
  EXPECT_FLOAT_EQ(b[6].z, 3.0f);
  const Cloud a = success(
      write("a.ply",
            "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\n"
            "property double z\nend_header\n1.25 2 3\n4 5 6.5\n"));
  ASSERT_EQ(a.size(), 2u);
  EXPECT_FLOAT_EQ(a[0].x, 1.25f);
  EXPECT_FLOAT_EQ(a[1].z, 6.5f);
}

TEST_F(CloudIo, PlyGarbageAndLyingHeaders) {
  EXPECT_EQ(failure(write("g.ply", "this is not a ply file\n")), "not a PLY file (bad magic)");
  std::mt19937 rng(7);
  std::string junk(2048, '\0');
  for (char& ch : junk) ch = static_cast<char>(rng() & 0xff);
  EXPECT_EQ(failure(write("junk.ply", junk)), "not a PLY file (bad magic)");
  const std::string props = "property float x\nproperty float y\nproperty float z\nend_header\n";
  EXPECT_THAT(failure(write("huge.ply",
                            "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\n" +
                                props + std::string(1024, '\0'))),
              HasSubstr("limit"));
  EXPECT_THAT(
      failure(write("short.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 1000\n" +
                                     props + std::string(1024, '\0'))),
      HasSubstr("truncated: PLY header promises 1000 vertices"));
  EXPECT_EQ(
      failure(write("abc.ply",
                    "ply\nformat ascii 1.0\nelement vertex 1\nproperty float a\nend_header\n1\n")),
      "no x/y/z fields (fields: a)");
}

TEST_F(CloudIo, KittiBinAndNuscenesPcdBin) {
  const std::vector<float> kitti = {1, 2, 3, 0.5f, 4, 5, 6, 0.25f, -7, -8, -9, 0};
  const Cloud k = success(write("000001.bin", bytesOf(kitti)));
  ASSERT_EQ(k.size(), 3u);
  EXPECT_FLOAT_EQ(k[1].y, 5.0f);
  EXPECT_FLOAT_EQ(k[2].z, -9.0f);
  EXPECT_EQ(failure(write("bad.bin", bytesOf(kitti) + "\x01\x02")),
            "size 50 bytes is not a multiple of 16 (KITTI .bin: 4 float32 per point)");
  EXPECT_EQ(failure(write("empty.bin", "")), "empty file");
  // The same 48 bytes as nuScenes 5-float records are not a whole number of points.
  EXPECT_THAT(failure(write("x.pcd.bin", bytesOf(kitti))), HasSubstr("not a multiple of 20"));
  const std::vector<float> nus = {1, 2, 3, 9, 0, 4, 5, 6, 9, 31};
  const Cloud n = success(write("sweep.PCD.BIN", bytesOf(nus)));
  ASSERT_EQ(n.size(), 2u);
  EXPECT_FLOAT_EQ(n[1].x, 4.0f);
  EXPECT_FLOAT_EQ(n[1].z, 6.0f);
}

TEST_F(CloudIo, NpyFloat32Float64AndErrors) {
  const std::vector<float> f32 = {1, 2, 3, 4, 5, 6};
  const Cloud a = success(write("a.npy", npyFile("<f4", "(2, 3)", bytesOf(f32))));
  ASSERT_EQ(a.size(), 2u);
  EXPECT_FLOAT_EQ(a[1].x, 4.0f);
  const std::vector<double> f64 = {1, 2, 3, 100, -4, -5, -6, 200};
  const Cloud b = success(write("b.npy", npyFile("<f8", "(2, 4)", bytesOf(f64), 2)));
  ASSERT_EQ(b.size(), 2u);
  EXPECT_FLOAT_EQ(b[1].x, -4.0f);
  EXPECT_FLOAT_EQ(b[1].z, -6.0f);
  EXPECT_THAT(failure(write("i.npy", npyFile("<i4", "(2, 3)", bytesOf(f32)))),
              HasSubstr("unsupported .npy dtype '<i4'"));
  EXPECT_THAT(failure(write("be.npy", npyFile(">f4", "(2, 3)", bytesOf(f32)))), HasSubstr("'>f4'"));
  EXPECT_THAT(failure(write("s.npy", npyFile("<f4", "(3, 2)", bytesOf(f32)))),
              HasSubstr("shape (3, 2)"));
  EXPECT_THAT(failure(write("f.npy", npyFile("<f4", "(2, 3)", bytesOf(f32), 1, true))),
              HasSubstr("Fortran"));
  EXPECT_EQ(failure(write("t.npy", npyFile("<f4", "(1000, 3)", bytesOf(f32)))),
            "truncated: .npy header promises (1000, 3) <f4 (12000 bytes), file has 24 data bytes");
  EXPECT_THAT(failure(write("huge.npy", npyFile("<f8", "(4000000000, 3)", bytesOf(f32)))),
              HasSubstr("limit"));
  EXPECT_EQ(failure(write("junk.npy", "NUMPY? no")), "not a .npy file (bad magic)");
}

TEST_F(CloudIo, NpyInt32Labels) {
  const std::vector<std::int32_t> labels = {0, 9, 17, -1};
  std::vector<std::int32_t> got;
  std::string error;
  ASSERT_TRUE(pcl_terrain::io::loadNpyInt32(
      write("l.npy", npyFile("<i4", "(4, 1)", bytesOf(labels))), got, error))
      << error;
  EXPECT_EQ(got, labels);
  ASSERT_TRUE(pcl_terrain::io::loadNpyInt32(
      write("l1.npy", npyFile("<i4", "(4,)", bytesOf(labels))), got, error))
      << error;
  EXPECT_EQ(got, labels);
  EXPECT_FALSE(pcl_terrain::io::loadNpyInt32(
      write("f.npy", npyFile("<f4", "(4, 1)", bytesOf(labels))), got, error));
  EXPECT_THAT(error, HasSubstr("need little-endian int32"));
  EXPECT_TRUE(got.empty());
  EXPECT_FALSE(pcl_terrain::io::loadNpyInt32(
      write("t.npy", npyFile("<i4", "(5, 1)", bytesOf(labels))), got, error));
  EXPECT_THAT(error, HasSubstr("truncated"));
  EXPECT_FALSE(pcl_terrain::io::loadNpyInt32(path("missing.npy"), got, error));
  EXPECT_EQ(error, "file not found");
}

TEST_F(CloudIo, PathAndExtensionErrors) {
  EXPECT_EQ(failure(path("missing.pcd")), "file not found");
  EXPECT_EQ(failure(write("cloud.xyz", "1 2 3\n")), "unsupported extension '.xyz'");
  EXPECT_THAT(failure(write("README", "x")), HasSubstr("no file extension"));
  EXPECT_EQ(failure(dir_), "is a directory");
}

TEST_F(CloudIo, FrameLoadAcceptsBlindFramesAndRefusesAbsurdOnes) {
  const std::string header =
      "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT "
      "1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n";
  Cloud cloud;
  std::string error;
  // A blinded sensor: no finite point, but a frame (the tools report insufficient data).
  EXPECT_TRUE(pcl_terrain::io::loadFrameCloud(
      write("blind.pcd", header + "nan nan nan\nnan nan nan\n"), cloud, error))
      << error;
  EXPECT_EQ(cloud.size(), 2u);
  EXPECT_FALSE(pcl_terrain::io::loadFrameCloud(write("far.pcd", header + "1 2 3\n0 4.5e7 1\n"),
                                               cloud, error));
  EXPECT_EQ(error, "absurd coordinates: point 1 has |y| = 4.5e+07 m (limit 1e+07 m)");
  EXPECT_TRUE(cloud.empty());
  EXPECT_FALSE(pcl_terrain::io::loadFrameCloud(path("missing.pcd"), cloud, error));
  EXPECT_EQ(error, "file not found");
}

TEST(CloudIoAbsurd, FindsHugeAndInfiniteButIgnoresNan) {
  Cloud c;
  c.push_back(pcl::PointXYZ(1, 2, 3));
  c.push_back(pcl::PointXYZ(std::nanf(""), std::nanf(""), std::nanf("")));
  std::string reason;
  EXPECT_FALSE(pcl_terrain::io::hasAbsurdCoordinates(c, 1e6, reason));
  EXPECT_TRUE(reason.empty());
  c.push_back(pcl::PointXYZ(0, 0, 3.2e7f));
  EXPECT_TRUE(pcl_terrain::io::hasAbsurdCoordinates(c, 1e6, reason));
  EXPECT_EQ(reason, "point 2 has |z| = 3.2e+07 m (limit 1e+06 m)");
  c[2].z = std::numeric_limits<float>::infinity();
  EXPECT_TRUE(pcl_terrain::io::hasAbsurdCoordinates(c, 1e6, reason));
  EXPECT_EQ(reason, "point 2 has an infinite z");
}

class AtomicWrite : public pcl_terrain_test::TempDirTest {
 protected:
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator(dir_), {}));
  }
};

TEST_F(AtomicWrite, SavePcdWritesALoadableFileAndNoTemporary) {
  pcl::PointCloud<pcl::PointXYZL> c(3, 2);
  for (std::size_t k = 0; k < c.size(); ++k) {
    c[k].x = k;
    c[k].label = k % 2;
  }
  std::string error;
  ASSERT_TRUE(pcl_terrain::io::savePcdAtomically(path("labels.pcd"), c, error)) << error;
  EXPECT_EQ(entries(), 1u);
  pcl::PointCloud<pcl::PointXYZL> back;
  ASSERT_EQ(pcl::io::loadPCDFile(path("labels.pcd"), back), 0);
  EXPECT_EQ(back.width, 3u);
  EXPECT_EQ(back.height, 2u);
  EXPECT_EQ(back[5].label, 1u);
  EXPECT_FLOAT_EQ(back[5].x, 5.0f);
}

TEST_F(AtomicWrite, FailureLeavesNoTemporaryAndKeepsTheOldFile) {
  const std::string target = write("out.txt", "old");
  std::string error, seen_tmp;
  const auto partial = [&](const std::string& tmp) {
    seen_tmp = tmp;
    std::ofstream(tmp) << "half";
    return false;
  };
  EXPECT_FALSE(pcl_terrain::io::writeFileAtomically(target, partial, error));
  EXPECT_EQ(error, "writing failed");
  EXPECT_EQ(std::filesystem::path(seen_tmp).parent_path(), std::filesystem::path(dir_));
  EXPECT_FALSE(std::filesystem::exists(seen_tmp));
  EXPECT_EQ(entries(), 1u);
  std::ifstream in(target);
  std::string content;
  in >> content;
  EXPECT_EQ(content, "old");

  const auto throwing = [&](const std::string& tmp) -> bool {
    std::ofstream(tmp) << "half";
    throw std::runtime_error("disk full");
  };
  EXPECT_FALSE(pcl_terrain::io::writeFileAtomically(path("new.txt"), throwing, error));
  EXPECT_EQ(error, "writing failed: disk full");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicWrite, MissingDirectoryIsAnError) {
  std::string error;
  pcl::PointCloud<pcl::PointXYZL> c(1, 1);
  EXPECT_FALSE(pcl_terrain::io::savePcdAtomically(path("no/such/dir/l.pcd"), c, error));
  EXPECT_THAT(error, HasSubstr("does not exist"));
}

}  // namespace
