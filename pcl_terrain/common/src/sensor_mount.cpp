#include "pcl_terrain/common/sensor_mount.h"

#include "pcl_terrain/common/angles.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pcl_terrain {

namespace {
void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("sensor mount: " + what);
}
Eigen::Matrix3d pitchRoll(double pitch, double roll) {
  return (Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}
}  // namespace

SensorMount SensorMount::fromTransform(const Eigen::Isometry3d& robot_from_sensor) {
  SensorMount m;
  m.transform = robot_from_sensor;
  m.height = robot_from_sensor.translation().z();
  m.forward = robot_from_sensor.translation().x();
  return m;
}

Eigen::Matrix3d SensorMount::levellingRotation() const {
  if (transform) return transform->rotation();
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
         pitchRoll(pitch, roll);
}

Eigen::Vector3d SensorMount::sensorPosition() const {
  if (transform) return transform->translation();
  return {forward, 0.0, height};
}

Eigen::Isometry3d SensorMount::robotFromSensor() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = levellingRotation();
  t.translation() = sensorPosition();
  return t;
}

Eigen::Isometry3d SensorMount::robotFromInput(CloudFrame frame) const {
  return frame == CloudFrame::Sensor ? robotFromSensor() : Eigen::Isometry3d::Identity();
}

bool SensorMount::isLevel(double tolerance) const {
  return (levellingRotation() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= tolerance;
}

SensorMount SensorMount::tilted(double pitch_delta, double roll_delta) const {
  SensorMount m = *this;
  if (transform) {
    Eigen::Isometry3d t = *transform;
    t.linear() = pitchRoll(pitch_delta, roll_delta) * t.linear();
    m.transform = t;
  } else {
    m.pitch += pitch_delta;
    m.roll += roll_delta;
  }
  return m;
}

void SensorMount::validate() const {
  // A mount beyond a kilometre is a typing mistake (1e308 made empty snapshots, exit 0).
  constexpr double kMaxOffset = 1000.0;  // [m]
  require(std::isfinite(height) && std::abs(height) <= kMaxOffset,
          "height must be finite and within +-1000 m");
  require(std::isfinite(forward) && std::abs(forward) <= kMaxOffset,
          "forward offset must be finite and within +-1000 m");
  require(std::isfinite(pitch) && std::abs(pitch) < deg2rad(90.0),
          "pitch must be in (-90, 90) deg");
  require(std::isfinite(roll) && std::abs(roll) < deg2rad(90.0), "roll must be in (-90, 90) deg");
  require(std::isfinite(yaw) && std::abs(yaw) <= deg2rad(360.0), "yaw must be in [-360, 360] deg");
  if (transform) {
    require(transform->matrix().allFinite(), "transform must be finite");
    const Eigen::Matrix3d r = transform->linear();
    require((r * r.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-6 &&
                r.determinant() > 0.0,
            "transform rotation must be orthonormal and right-handed");
  }
}

}  // namespace pcl_terrain
