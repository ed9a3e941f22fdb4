#pragma once
/// \file pose_file.h
/// \brief Trajectories as the public datasets ship them: KITTI odometry pose files (a 3x4
/// row-major matrix per line) and TUM RGB-D trajectories (t x y z qx qy qz qw), with an optional
/// sensor-to-vehicle calibration. Bad files are refused naming the file and the line.

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace pcl_terrain::io {

/// \brief The pose file formats.
enum class PoseFormat {
  Kitti,  ///< 12 numbers per line: the 3x4 [R | t] of map_from_pose, row-major
  Tum     ///< `t x y z qx qy qz qw` per line, '#' comments: map_from_pose and its time [s]
};

/// \brief A trajectory: one pose per scan, in file order.
struct Trajectory {
  std::vector<Eigen::Isometry3d> poses;  ///< \brief map_from_pose (pose = vehicle or sensor) [m]
  std::vector<double> times;       ///< \brief time per pose [s] (TUM: the file's; KITTI: the index)
  std::vector<std::size_t> lines;  ///< \brief the file's line of each pose (1-based)
  std::size_t file_lines = 0;      ///< \brief lines in the file [count]
};

/// \brief Reads a pose file. Refuses (false, error "FILE:LINE: why") lines with the wrong number
/// of columns, non-finite numbers, KITTI rotations that are not rotations (|R^T R - I| > 1e-3 or
/// det R < 0; KITTI's files hold about six digits), TUM quaternions far from unit length (|q| not
/// in [0.9, 1.1]; normalised otherwise) and files with no pose.
bool readPoseFile(const std::string& path, PoseFormat format, Trajectory& trajectory,
                  std::string& error);

/// \brief Reads a sensor-to-vehicle calibration (vehicle_from_sensor): a file holding a 3x4 or 4x4
/// matrix (12 or 16 numbers, whitespace or line separated), or KITTI's calib.txt, whose `Tr:` line
/// (velodyne to camera 0) is the calibration of KITTI's pose files (they are camera-0 poses).
/// \return false with "FILE[:LINE]: why" for a missing file, a wrong count, NaN or a non-rotation
bool readCalibration(const std::string& path, Eigen::Isometry3d& vehicle_from_sensor,
                     std::string& error);

/// \brief Checks that a trajectory read from \a path has a pose for each of \a scans scans.
/// \return false with "FILE:LINE: the file ends after N poses; the sequence has M scans" (LINE the
///         first line a missing pose would be on)
bool requirePoses(const Trajectory& trajectory, std::size_t scans, const std::string& path,
                  std::string& error);

/// \brief map_from_sensor of every pose: pose * vehicle_from_sensor.
std::vector<Eigen::Isometry3d> sensorPoses(const Trajectory& trajectory,
                                           const Eigen::Isometry3d& vehicle_from_sensor);

/// \brief Parses "kitti" or "tum"; throws std::invalid_argument for anything else.
PoseFormat parsePoseFormat(const std::string& name);

}  // namespace pcl_terrain::io
