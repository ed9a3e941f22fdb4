/// \file pose_file.cpp
/// \brief KITTI and TUM trajectories and calibration files, checked line by line.

#include "pcl_terrain/common/pose_file.h"

#include "pcl_terrain/common/text_file.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace pcl_terrain::io {

namespace {

// Splits a line into numbers; false with a reason if a token is not a finite number.
bool numbers(const std::string& line, std::vector<double>& out, std::string& why) {
  out.clear();
  std::istringstream in(line);
  std::string token;
  while (in >> token) {
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0') {
      why = "'" + token + "' is not a number";
      return false;
    }
    if (!std::isfinite(v)) {
      why = "'" + token + "' is not finite";
      return false;
    }
    out.push_back(v);
  }
  return true;
}

// A 3x4 row-major [R | t]; false with a reason if R is not a rotation.
bool fromRows(const double* v, Eigen::Isometry3d& T, std::string& why) {
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R(r, c) = v[4 * r + c];
    t(r) = v[4 * r + 3];
  }
  const double orth = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orth > 1e-3 || R.determinant() < 0.0) {
    std::ostringstream s;
    s << "not a rotation (|R^T R - I| = " << orth << ", det = " << R.determinant() << ")";
    why = s.str();
    return false;
  }
  // Re-orthonormalise what six printed digits left, so composed poses stay rigid.
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  T = Eigen::Isometry3d::Identity();
  T.linear() = svd.matrixU() * svd.matrixV().transpose();
  T.translation() = t;
  return true;
}

// readTextFile with the path in front of its reason, as every message here starts.
bool readNamedTextFile(const std::string& path, std::string& text, std::string& error) {
  if (readTextFile(path, text, error)) return true;
  error = path + ": " + error;
  return false;
}

std::string where(const std::string& path, std::size_t line) {
  return path + ":" + std::to_string(line) + ": ";
}

bool parseTum(const std::vector<double>& v, Eigen::Isometry3d& T, std::string& why) {
  const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);  // file order qx qy qz qw
  const double n = q.norm();
  if (n < 0.9 || n > 1.1) {
    why = "quaternion length " + std::to_string(n) + " is not 1";
    return false;
  }
  T = Eigen::Isometry3d::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
  return true;
}

}  // namespace

bool readPoseFile(const std::string& path, PoseFormat format, Trajectory& trajectory,
                  std::string& error) {
  trajectory = Trajectory();
  std::string text;
  if (!readNamedTextFile(path, text, error)) return false;
  std::istringstream in(text);
  std::string line, why;
  std::vector<double> v;
  const std::size_t columns = format == PoseFormat::Kitti ? 12 : 8;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const std::size_t hash = line.find('#');
    if (format == PoseFormat::Tum && hash != std::string::npos) line.erase(hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (!numbers(line, v, why)) {
      error = where(path, number) + why;
      return false;
    }
    if (v.size() != columns) {
      error = where(path, number) + std::to_string(v.size()) + " columns, a " +
              (format == PoseFormat::Kitti ? "KITTI" : "TUM") + " pose has " +
              std::to_string(columns);
      return false;
    }
    Eigen::Isometry3d T;
    if (!(format == PoseFormat::Kitti ? fromRows(v.data(), T, why) : parseTum(v, T, why))) {
      error = where(path, number) + why;
      return false;
    }
    trajectory.times.push_back(
        format == PoseFormat::Tum ? v[0] : static_cast<double>(trajectory.poses.size()));
    trajectory.poses.push_back(T);
    trajectory.lines.push_back(number);
  }
  trajectory.file_lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n') +
                                                   (!text.empty() && text.back() != '\n'));
  if (trajectory.poses.empty()) {
    error = path + ": no pose in the file";
    return false;
  }
  return true;
}

bool readCalibration(const std::string& path, Eigen::Isometry3d& vehicle_from_sensor,
                     std::string& error) {
  std::string text;
  if (!readNamedTextFile(path, text, error)) return false;
  std::istringstream in(text);
  std::string line, why;
  std::vector<double> all, v;
  std::size_t tr_line = 0, number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.rfind("Tr:", 0) == 0) {  // KITTI calib.txt: only this line matters
      if (!numbers(line.substr(3), all, why) || all.size() != 12) {
        error = where(path, number) + (why.empty() ? "Tr: needs 12 numbers" : why);
        return false;
      }
      tr_line = number;
      break;
    }
    if (line.find(':') != std::string::npos) continue;  // other calib.txt lines (P0: ...)
    if (!numbers(line, v, why)) {
      error = where(path, number) + why;
      return false;
    }
    all.insert(all.end(), v.begin(), v.end());
  }
  if (all.size() == 16) {
    const double* last = all.data() + 12;
    if (std::abs(last[0]) + std::abs(last[1]) + std::abs(last[2]) > 1e-9 ||
        std::abs(last[3] - 1.0) > 1e-9) {
      error = path + ": the 4x4 matrix's last row is not 0 0 0 1";
      return false;
    }
  } else if (all.size() != 12) {
    error = path + ": " + std::to_string(all.size()) +
            " numbers; a calibration is a 3x4 or 4x4 matrix (12 or 16) or a KITTI Tr: line";
    return false;
  }
  if (!fromRows(all.data(), vehicle_from_sensor, why)) {
    error = (tr_line ? where(path, tr_line) : path + ": ") + why;
    return false;
  }
  return true;
}

bool requirePoses(const Trajectory& trajectory, std::size_t scans, const std::string& path,
                  std::string& error) {
  if (trajectory.poses.size() >= scans) return true;
  error = where(path, trajectory.file_lines + 1) + "the file ends after " +
          std::to_string(trajectory.poses.size()) + " poses; the sequence has " +
          std::to_string(scans) + " scans";
  return false;
}

std::vector<Eigen::Isometry3d> sensorPoses(const Trajectory& trajectory,
                                           const Eigen::Isometry3d& vehicle_from_sensor) {
  std::vector<Eigen::Isometry3d> out;
  out.reserve(trajectory.poses.size());
  for (const Eigen::Isometry3d& T : trajectory.poses) out.push_back(T * vehicle_from_sensor);
  return out;
}

PoseFormat parsePoseFormat(const std::string& name) {
  if (name == "kitti") return PoseFormat::Kitti;
  if (name == "tum") return PoseFormat::Tum;
  throw std::invalid_argument("pose format '" + name + "' is not kitti or tum");
}

}  // namespace pcl_terrain::io
