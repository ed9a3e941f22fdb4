// KITTI / TUM pose files and calibrations: good files parse to the right poses, bad ones are
// refused naming the file and the line.
#include <pcl_terrain/common/pose_file.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {

using namespace pcl_terrain::io;

std::string writeFile(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "pcl_terrain_test_pose_file";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

constexpr const char* kKitti =
    "1 0 0 0 0 1 0 0 0 0 1 0\n"
    "0 -1 0 2.5 1 0 0 -1 0 0 1 0.25\n";

TEST(PoseFile, KittiPosesParse) {
  Trajectory t;
  std::string error;
  ASSERT_TRUE(readPoseFile(writeFile("ok.txt", kKitti), PoseFormat::Kitti, t, error)) << error;
  ASSERT_EQ(t.poses.size(), 2u);
  EXPECT_TRUE(t.poses[0].isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_NEAR(t.poses[1].translation().x(), 2.5, 1e-12);
  EXPECT_NEAR(t.poses[1].translation().z(), 0.25, 1e-12);
  // A 90 deg yaw: x goes to y.
  EXPECT_TRUE((t.poses[1].linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_EQ(t.lines[1], 2u);
  EXPECT_TRUE(requirePoses(t, 2, "ok.txt", error));
  EXPECT_FALSE(requirePoses(t, 3, "ok.txt", error));
  EXPECT_EQ(error, "ok.txt:3: the file ends after 2 poses; the sequence has 3 scans");
}

TEST(PoseFile, TumPosesParseWithComments) {
  const std::string path = writeFile("tum.txt",
                                     "# timestamp tx ty tz qx qy qz qw\n"
                                     "100.5 1 2 3 0 0 0 1\n"
                                     "\n"
                                     "100.6 1 2 3 0 0 0.7071068 0.7071068  # 90 deg yaw\n");
  Trajectory t;
  std::string error;
  ASSERT_TRUE(readPoseFile(path, PoseFormat::Tum, t, error)) << error;
  ASSERT_EQ(t.poses.size(), 2u);
  EXPECT_DOUBLE_EQ(t.times[1], 100.6);
  EXPECT_EQ(t.lines[1], 4u);
  EXPECT_TRUE(
      (t.poses[1].linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-6));
}

struct BadFile {
  const char* name;
  PoseFormat format;
  const char* text;
  const char* expected;  // the error's start after the path
};

TEST(PoseFile, BadFilesNameTheLine) {
  const BadFile bad[] = {
      {"cols.txt", PoseFormat::Kitti, "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 0 0 1\n",
       ":2: 11 columns, a KITTI pose has 12"},
      {"nan.txt", PoseFormat::Kitti, "1 0 0 0 0 1 0 0 0 0 1 0\n\n1 0 0 nan 0 1 0 0 0 0 1 0\n",
       ":3: 'nan' is not finite"},
      {"rot.txt", PoseFormat::Kitti, "2 0 0 0 0 1 0 0 0 0 1 0\n", ":1: not a rotation"},
      {"mirror.txt", PoseFormat::Kitti, "-1 0 0 0 0 1 0 0 0 0 1 0\n", ":1: not a rotation"},
      {"word.txt", PoseFormat::Tum, "1 2 3 4 0 0 0 one\n", ":1: 'one' is not a number"},
      {"tumcols.txt", PoseFormat::Tum, "# header\n1 2 3 4 0 0 1\n", ":2: 7 columns"},
      {"quat.txt", PoseFormat::Tum, "1 2 3 4 0 0 0 2\n", ":1: quaternion length"},
  };
  for (const BadFile& b : bad) {
    const std::string path = writeFile(b.name, b.text);
    Trajectory t;
    std::string error;
    EXPECT_FALSE(readPoseFile(path, b.format, t, error)) << b.name;
    EXPECT_EQ(error.rfind(path + b.expected, 0), 0u) << error;
  }
  Trajectory t;
  std::string error;
  EXPECT_FALSE(readPoseFile(writeFile("empty.txt", "# nothing\n"), PoseFormat::Tum, t, error));
  EXPECT_NE(error.find("no pose"), std::string::npos) << error;
}

TEST(PoseFile, CalibrationFromMatrixOrKittiCalib) {
  Eigen::Isometry3d T;
  std::string error;
  ASSERT_TRUE(readCalibration(writeFile("c34.txt", "1 0 0 0.5\n0 1 0 0\n0 0 1 1.7\n"), T, error))
      << error;
  EXPECT_NEAR(T.translation().z(), 1.7, 1e-12);
  ASSERT_TRUE(
      readCalibration(writeFile("c44.txt", "1 0 0 0.5 0 1 0 0 0 0 1 1.7 0 0 0 1\n"), T, error))
      << error;
  EXPECT_NEAR(T.translation().x(), 0.5, 1e-12);
  ASSERT_TRUE(readCalibration(writeFile("calib.txt",
                                        "P0: 1 0 0 0 0 1 0 0 0 0 1 0\n"
                                        "Tr: 0 -1 0 -0.01 0 0 -1 -0.08 1 0 0 -0.27\n"),
                              T, error))
      << error;
  EXPECT_NEAR(T.translation().z(), -0.27, 1e-12);
  EXPECT_FALSE(readCalibration(writeFile("c10.txt", "1 0 0 0 1 0 0 0 1 0\n"), T, error));
  EXPECT_NE(error.find("10 numbers"), std::string::npos) << error;
  EXPECT_FALSE(
      readCalibration(writeFile("cbad.txt", "P0: 1\nTr: 3 0 0 0 0 1 0 0 0 0 1 0\n"), T, error));
  EXPECT_NE(error.find("cbad.txt:2: not a rotation"), std::string::npos) << error;
}

}  // namespace
