// A pose or calibration file through what pcl_terrain_map --poses / --calib reads: readPoseFile()
// as KITTI and as TUM, readCalibration(), and, when they succeed, requirePoses() and sensorPoses()
// on what they give (the same bytes are tried every way: a real file's format is the user's word).
#include "fuzz_input.h"

#include <pcl_terrain/common/pose_file.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pcl_terrain::io;
  const std::string path = pcl_terrain::fuzz::inputFile(data, size, ".txt");
  static volatile double sink = 0.0;
  std::string error;
  Eigen::Isometry3d calib = Eigen::Isometry3d::Identity();
  if (readCalibration(path, calib, error)) sink = calib.translation().sum();
  for (const PoseFormat format : {PoseFormat::Kitti, PoseFormat::Tum}) {
    Trajectory trajectory;
    if (!readPoseFile(path, format, trajectory, error)) continue;
    requirePoses(trajectory, trajectory.poses.size() + 1, path, error);
    const std::vector<Eigen::Isometry3d> sensor = sensorPoses(trajectory, calib);
    sink = sensor.back().translation().sum() + trajectory.times.back() +
           static_cast<double>(trajectory.lines.back() + trajectory.file_lines);
  }
  return 0;
}
