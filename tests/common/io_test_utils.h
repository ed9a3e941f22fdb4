#pragma once
/// \file io_test_utils.h
/// \brief A per-test temporary directory and byte-exact file writers for the io tests.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/temp_dir_test.h"

#include <pcl_terrain/common/cloud_io.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl_terrain_test {

/// \brief Fixture: a fresh empty directory per test, removed afterwards (tests/support).
using pcl_terrain::test::TempDirTest;

/// \brief Fixture: TempDirTest plus loadCloud expectations for the reader tests.
class CloudLoadTest : public TempDirTest {
 protected:
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;
  /// \brief Loads \a file expecting failure (empty cloud, non-empty reason); returns the reason.
  std::string failure(const std::string& file) {
    Cloud cloud;
    std::string error;
    EXPECT_FALSE(pcl_terrain::io::loadCloud(file, cloud, error)) << file;
    EXPECT_TRUE(cloud.empty());
    EXPECT_FALSE(error.empty());
    return error;
  }
  /// \brief Loads \a file expecting success with no reason; returns the cloud.
  Cloud success(const std::string& file) {
    Cloud cloud;
    std::string error;
    EXPECT_TRUE(pcl_terrain::io::loadCloud(file, cloud, error)) << file << ": " << error;
    EXPECT_TRUE(error.empty()) << error;
    return cloud;
  }
};

/// \brief Raw bytes of a vector of trivially copyable values (little-endian host).
template <typename T>
std::string bytesOf(const std::vector<T>& v) {
  return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

/// \brief A NumPy file: magic, version, padded header dict as NumPy writes it, then \a data.
inline std::string npyFile(const std::string& descr, const std::string& shape,
                           const std::string& data, int major = 1, bool fortran = false) {
  std::string dict = "{'descr': '" + descr + "', 'fortran_order': " + (fortran ? "True" : "False") +
                     ", 'shape': " + shape + ", }";
  const std::size_t prelude = major == 1 ? 10 : 12;
  while ((prelude + dict.size() + 1) % 64 != 0) dict += ' ';
  dict += '\n';
  std::string f = "\x93NUMPY";
  f += static_cast<char>(major);
  f += '\0';
  const std::uint32_t len = static_cast<std::uint32_t>(dict.size());
  f += static_cast<char>(len & 0xff);
  f += static_cast<char>((len >> 8) & 0xff);
  if (major != 1) {
    f += static_cast<char>((len >> 16) & 0xff);
    f += static_cast<char>((len >> 24) & 0xff);
  }
  return f + dict + data;
}

}  // namespace pcl_terrain_test
