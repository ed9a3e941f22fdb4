/// \file test_pcd_reader.cpp
/// \brief Our PCD body reader on the files PCL 1.13 gets wrong (issue 15): header keywords in
///        binary data, "_" padding in compressed planes, lying LZF blocks, words in ascii data.

#include "io_test_utils.h"

#include <pcl_terrain/common/cloud_io.h>

#include <pcl/io/lzf.h>
#include <pcl/io/pcd_io.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <random>

namespace {

using pcl_terrain::io::checkPcdHeader;
using pcl_terrain::io::loadCloud;
using pcl_terrain_test::bytesOf;
using ::testing::HasSubstr;

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

using PcdReader = pcl_terrain_test::CloudLoadTest;

/// The uint32 words of a binary_compressed block followed by its LZF bytes.
std::string compressedBlock(const std::string& raw) {
  std::vector<char> out(raw.size() * 2 + 64);
  const unsigned n = pcl::lzfCompress(raw.data(), static_cast<unsigned>(raw.size()), out.data(),
                                      static_cast<unsigned>(out.size()));
  EXPECT_GT(n, 0u);
  std::uint32_t words[2] = {n, static_cast<std::uint32_t>(raw.size())};
  return std::string(reinterpret_cast<const char*>(words), 8) + std::string(out.data(), n);
}

std::string header(const std::string& fields, const std::string& sizes, const std::string& types,
                   std::size_t points, const std::string& data) {
  return "VERSION 0.7\nFIELDS " + fields + "\nSIZE " + sizes + "\nTYPE " + types + "\nWIDTH " +
         std::to_string(points) + "\nHEIGHT 1\nPOINTS " + std::to_string(points) + "\nDATA " +
         data + "\n";
}

TEST_F(PcdReader, BinaryDataStartingWithAHeaderKeywordIsData) {
  // PCL 1.13 reads "FIELDS" here as a header line, empties the field list and segfaults.
  std::string data = "FIELDS\nx y z\nSIZE 4";  // 19 bytes ...
  data.resize(24, '\0');                       // ... of two 12-byte points
  const std::string file =
      write("fields.pcd", header("x y z", "4 4 4", "F F F", 2, "binary") + data);
  const Cloud c = success(file);
  ASSERT_EQ(c.size(), 2u);
  float expected[6];
  std::memcpy(expected, data.data(), 24);
  EXPECT_EQ(std::memcmp(&c[0].x, &expected[0], 4), 0);
  EXPECT_EQ(std::memcmp(&c[1].z, &expected[5], 4), 0);
  std::string error;
  EXPECT_FALSE(checkPcdHeader(file, error));
  EXPECT_EQ(
      error,
      "binary data begins with the header keyword 'FIELDS' (PCL would read it as a header line)");
}

/// 2,000 points with a "_" padding field between z and intensity, as planes with or without it.
std::string paddedCompressedPcd(bool planes_include_padding, std::vector<float>& xyz) {
  const std::size_t n = 2000;
  std::mt19937 rng(15);
  std::uniform_real_distribution<float> u(-20.0f, 20.0f);
  xyz.resize(3 * n);
  for (float& v : xyz) v = u(rng);
  std::string planes;
  for (int axis = 0; axis < 3; ++axis)
    for (std::size_t i = 0; i < n; ++i)
      planes.append(reinterpret_cast<const char*>(&xyz[3 * i + axis]), 4);
  if (planes_include_padding) planes.append(4 * n, '\x55');
  for (std::size_t i = 0; i < n; ++i) {
    const float intensity = static_cast<float>(i);
    planes.append(reinterpret_cast<const char*>(&intensity), 4);
  }
  return header("x y z _ intensity", "4 4 4 4 4", "F F F F F", n, "binary_compressed") +
         compressedBlock(planes);
}

TEST_F(PcdReader, CompressedPaddingFieldKeepsTheStride) {
  // PCL 1.13 scrambles 1,999 of these 2,000 points (it packs them at the unpadded stride).
  for (const bool with_padding : {false, true}) {
    SCOPED_TRACE(with_padding ? "planes include _" : "planes without _ (PCL's writers)");
    std::vector<float> xyz;
    const Cloud c = success(write("pad.pcd", paddedCompressedPcd(with_padding, xyz)));
    ASSERT_EQ(c.size(), 2000u);
    std::size_t wrong = 0;
    for (std::size_t i = 0; i < c.size(); ++i)
      wrong += c[i].x != xyz[3 * i] || c[i].y != xyz[3 * i + 1] || c[i].z != xyz[3 * i + 2];
    EXPECT_EQ(wrong, 0u);
  }
}

TEST_F(PcdReader, CompressedBlockMustFitTheDecodeBudget) {
  // Issue 30: a 49 MB sparse compressed PCD took 8.3 GB. 8 M points of zeros compress to about
  // 1 MB; decoding them would hold 96 + 128 MB of points and cloud, beyond max(192 MiB, 3.5 x
  // file).
  const std::size_t points = 8000000;
  const std::string block = compressedBlock(std::string(points * 12, '\0'));
  const std::string file = header("x y z", "4 4 4", "F F F", points, "binary_compressed") + block;
  ASSERT_LT(file.size(), 2000000u);  // LZF's best case: within its 88x, far beyond the budget
  const std::string why = failure(write("balloon.pcd", file));
  EXPECT_THAT(why, HasSubstr("expands to 96000000 bytes: decoding would take 213 MiB, more than "
                             "the limit of 192 MiB (max(192 MiB, 3.5x the file size))"));
  // Half as many points fit the floor and load.
  const std::size_t half = points / 2;
  const Cloud c =
      success(write("fits.pcd", header("x y z", "4 4 4", "F F F", half, "binary_compressed") +
                                    compressedBlock(std::string(half * 12, '\0'))));
  EXPECT_EQ(c.size(), half);
}

TEST_F(PcdReader, CompressedBlockMayNotClaimMoreThanLzfCanExpand) {
  // 100 bytes of block claiming 2 GiB: refused from the size words, before any allocation.
  const std::size_t points = 178956970;  // * 12 bytes = 2,147,483,640
  std::uint32_t words[2] = {92, static_cast<std::uint32_t>(points * 12)};
  const std::string body =
      std::string(reinterpret_cast<const char*>(words), 8) + std::string(92, '\x1f');
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(
      failure(write("claim.pcd",
                    header("x y z", "4 4 4", "F F F", points, "binary_compressed") + body)),
      "corrupt: 92 compressed bytes cannot expand to 2147483640 bytes (LZF expands at most 88x)");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 0.5);
  // LZF's best case, a cloud of zeros, is within that bound and loads.
  Cloud zeros(50000, 1);
  for (auto& p : zeros) p.x = p.y = p.z = 0.0f;
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(path("zeros.pcd"), zeros), 0);
  EXPECT_EQ(success(path("zeros.pcd")).size(), 50000u);
}

TEST_F(PcdReader, MalformedLzfStreamsAreNamed) {
  const std::string h = header("x y z", "4 4 4", "F F F", 2, "binary_compressed");
  const auto block = [](const std::string& lzf, std::uint32_t out) {
    std::uint32_t words[2] = {static_cast<std::uint32_t>(lzf.size()), out};
    return std::string(reinterpret_cast<const char*>(words), 8) + lzf;
  };
  // A back-reference (length 3, distance 6) with nothing written yet.
  EXPECT_EQ(failure(write("ref.pcd", h + block(std::string("\x20\x05", 2), 24))),
            "corrupt compressed data: LZF back-reference before the start of the data");
  // A literal run of 32 bytes with 3 present.
  EXPECT_EQ(failure(write("lit.pcd", h + block(std::string("\x1f"
                                                           "abc",
                                                           4),
                                               24))),
            "corrupt compressed data: LZF stream ends inside a literal run");
  // 4 literal bytes where 24 were promised.
  EXPECT_EQ(failure(write("short.pcd", h + block(std::string("\x03"
                                                             "abcd",
                                                             5),
                                                 24))),
            "corrupt compressed data: LZF stream yields 4 bytes, the block says 24");
  // A run that would write past the 24 bytes.
  EXPECT_EQ(failure(write("long.pcd", h + block(std::string("\x1f") + std::string(32, 'a'), 24))),
            "corrupt compressed data: LZF stream expands beyond 24 bytes");
}

TEST_F(PcdReader, CompressedRoundTripOfRandomAndRepetitiveClouds) {
  // Random values take LZF's literal path, repeated rows its back-references.
  std::mt19937 rng(7);
  std::normal_distribution<float> g(0.0f, 10.0f);
  Cloud c(640, 48);
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (i % 640 < 320)
      c[i].getVector3fMap() = Eigen::Vector3f(g(rng), g(rng), g(rng));
    else
      c[i].getVector3fMap() = Eigen::Vector3f(1.0f, 2.0f, static_cast<float>(i / 640));
  }
  c.sensor_origin_ = Eigen::Vector4f(1.0f, -2.0f, 0.5f, 0.0f);
  c.sensor_orientation_ = Eigen::Quaternionf(Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitZ()));
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(path("rt.pcd"), c), 0);
  const Cloud back = success(path("rt.pcd"));
  ASSERT_EQ(back.size(), c.size());
  EXPECT_EQ(back.width, 640u);
  EXPECT_EQ(back.height, 48u);
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < c.size(); ++i)
    wrong += back[i].getVector3fMap() != c[i].getVector3fMap();
  EXPECT_EQ(wrong, 0u);
  EXPECT_TRUE(back.sensor_origin_.isApprox(c.sensor_origin_));
  EXPECT_TRUE(back.sensor_orientation_.isApprox(c.sensor_orientation_, 1e-6f));
}

TEST_F(PcdReader, AsciiValuesMustBeNumbersOfTheirType) {
  const std::string h3 = header("x y z", "4 4 4", "F F F", 2, "ascii");
  EXPECT_EQ(failure(write("words.pcd", h3 + "1 2 3\nfour five six\n")),
            "corrupt: ascii row 2, field 'x': 'four' is not a number");
  EXPECT_EQ(failure(write("more.pcd", h3 + "1 2 3\n4 5 6\n7 8 9\n")),
            "corrupt: the ascii data has more rows than the header's 2 points");
  EXPECT_EQ(failure(write("fewer.pcd", h3 + "1.0 2.0 3.0\n4.0 5.0\n")),
            "corrupt: ascii row 2 has 2 values, the header says 3");
  EXPECT_EQ(failure(write("rows.pcd",
                          header("x y z", "4 4 4", "F F F", 3, "ascii") + "1.000 2.000 3.000\n")),
            "truncated: the ascii data has 1 rows, the header promises 3 points");
  const std::string hl = header("x y z label", "4 4 4 1", "F F F U", 1, "ascii");
  EXPECT_EQ(failure(write("range.pcd", hl + "1 2 3 300\n")),
            "corrupt: ascii row 1, field 'label': '300' is not a whole number in range");
  EXPECT_EQ(failure(write("sign.pcd", hl + "1 2 3 -1\n")),
            "corrupt: ascii row 1, field 'label': '-1' is not a whole number in range");
  // No-returns as PCL writes them, blank lines, a '+' sign and exponents are fine.
  const Cloud c = success(write("ok.pcd", h3 + "nan nan nan\n\n+1.5e1 -2 3E-1\n"));
  ASSERT_EQ(c.size(), 2u);
  EXPECT_TRUE(std::isnan(c[0].x));
  EXPECT_FALSE(c.is_dense);
  EXPECT_FLOAT_EQ(c[1].x, 15.0f);
  EXPECT_FLOAT_EQ(c[1].z, 0.3f);
}

TEST_F(PcdReader, ViewpointMustBeSevenFiniteNumbers) {
  const std::string body = "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2 3\n";
  const std::string fields = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n";
  for (const char* vp :
       {"VIEWPOINT 0 0 0 1 0 0\n", "VIEWPOINT 0 0 0 1 0 0 nan\n", "VIEWPOINT a b c d e f g\n"}) {
    SCOPED_TRACE(vp);
    EXPECT_EQ(failure(write("vp.pcd", fields + vp + body)),
              "bad header: VIEWPOINT needs 7 finite numbers (tx ty tz qw qx qy qz)");
  }
}

}  // namespace
