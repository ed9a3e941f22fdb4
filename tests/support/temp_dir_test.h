#pragma once
// A GoogleTest fixture with a fresh directory of its own, removed after the test.
#include "test_files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace pcl_terrain::test {

/// \brief Test fixture: dir_ is a fresh directory named after the test suite, removed afterwards.
class TempDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tag = ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name();
    for (char& c : tag)
      if (c == '/') c = '_';  // a parametrised suite is named "Instance/Suite"
    dir_ = makeTempDir(tag);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  /// \brief name inside the test's directory.
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  /// \brief Writes bytes exactly to name (its folders made first) and returns its path.
  std::string write(const std::string& name, const std::string& bytes) const {
    const std::string p = path(name);
    std::filesystem::create_directories(std::filesystem::path(p).parent_path());
    writeBytes(p, bytes);
    return p;
  }
  std::string dir_;  ///< the test's directory
};

}  // namespace pcl_terrain::test
