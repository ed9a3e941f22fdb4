#pragma once
/// \file sensor_mount.h
/// \brief Where the sensor sits on the robot, and the two frames every module uses.
///
/// Frames (REP-103 axes everywhere: x forward, y left, z up, metres; docs/ARCHITECTURE.md):
/// - **sensor frame**: the cloud as the sensor delivers it, origin at the sensor's optical centre.
/// - **robot frame**: levelled (z against gravity), x along the robot's heading, origin on the
///   robot's floor under its reference point (REP-105's base_footprint): the ground the robot
///   stands on is z = 0 and the sensor sits at sensorPosition() = (forward, 0, height). p_robot =
///   levellingRotation() * p_sensor + sensorPosition().
/// The Hough classifier votes with the origin at the sensor (the seed's plane distance d is
/// measured from the sensor), i.e. on p_robot - sensorPosition(); that offset is internal to its
/// Hough space.

#include <Eigen/Geometry>

#include <optional>

namespace pcl_terrain {

/// \brief The frame an input cloud is given in (see the file comment).
enum class CloudFrame {
  Sensor,  ///< as the sensor delivers it: the mount levels and places it
  Robot  ///< already levelled, the robot's floor at z = 0: the mount only says where the sensor is
};

/// \brief Pose of the sensor on the robot: height, forward offset, pitch, roll and yaw, or a full
/// robot-from-sensor transform.
struct SensorMount {
  double height = 0.5;   ///< \brief sensor above the robot's floor [m]
  double forward = 0.0;  ///< \brief sensor ahead of the robot's reference point [m]
  double pitch = 0.0;    ///< \brief REP-103 pitch, positive = looking down [rad]
  double roll = 0.0;     ///< \brief REP-103 roll, positive = left side up [rad]
  double yaw = 0.0;      ///< \brief REP-103 yaw, positive = looking left [rad]
  /// \brief Full robot_from_sensor transform; when set it replaces the five values above.
  std::optional<Eigen::Isometry3d> transform;

  /// \brief A mount from a full robot_from_sensor transform (rotation and translation) [m].
  static SensorMount fromTransform(const Eigen::Isometry3d& robot_from_sensor);

  /// \brief Rotation from the sensor's axes into the robot frame's: Rz(yaw) Ry(pitch) Rx(roll).
  Eigen::Matrix3d levellingRotation() const;
  /// \brief Origin of the sensor in the robot frame [m]: (forward, 0, height) or the transform's.
  Eigen::Vector3d sensorPosition() const;
  /// \brief p_robot = robotFromSensor() * p_sensor.
  Eigen::Isometry3d robotFromSensor() const;
  /// \brief robotFromSensor() for a sensor-frame cloud, the identity for a robot-frame one.
  Eigen::Isometry3d robotFromInput(CloudFrame frame) const;
  /// \brief Height of the sensor above the robot's floor [m] (sensorPosition().z()).
  double sensorHeight() const { return sensorPosition().z(); }
  /// \brief True if the levelling rotation is the identity within tolerance [rad].
  bool isLevel(double tolerance = 1e-9) const;
  /// \brief The same mount on a robot body tilted by pitch and roll [rad] (an IMU's attitude): the
  /// angles add to the mount's; a full transform is pre-multiplied by Ry(pitch) Rx(roll).
  SensorMount tilted(double pitch, double roll) const;

  /// \brief Throws std::invalid_argument naming the value: non-finite values, |height| or
  /// |forward| beyond 1000 m, |pitch| or |roll| at or beyond 90 deg, |yaw| beyond 360 deg, a
  /// transform whose rotation is not orthonormal.
  void validate() const;
};

}  // namespace pcl_terrain
