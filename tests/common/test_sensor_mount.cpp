// SensorMount: the one frame convention (REP-103: x forward, y left, z up). Each angle's sign is
// pinned by where a sensor axis lands in the robot frame (issue 26: the roll sign was documented
// both ways; the code raises the left side, as REP-103 does).
#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/common/sensor_mount.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

using namespace pcl_terrain;

namespace {
constexpr double kTol = 1e-12;
const Eigen::Vector3d kForward(1, 0, 0), kLeft(0, 1, 0), kUp(0, 0, 1);
}  // namespace

TEST(SensorMountSigns, PositiveRollRaisesTheLeftSide) {
  SensorMount m;
  m.roll = deg2rad(10.0);
  const Eigen::Vector3d left = m.levellingRotation() * kLeft;
  EXPECT_NEAR(left.z(), std::sin(deg2rad(10.0)), kTol);
  EXPECT_NEAR(left.y(), std::cos(deg2rad(10.0)), kTol);
  // A point 1 m to the sensor's left is higher above the floor than the sensor itself.
  const Eigen::Vector3d p = m.robotFromSensor() * kLeft;
  EXPECT_NEAR(p.z(), m.height + std::sin(deg2rad(10.0)), kTol);
  // Roll leaves the forward axis alone.
  EXPECT_NEAR((m.levellingRotation() * kForward - kForward).norm(), 0.0, kTol);
}

TEST(SensorMountSigns, PositivePitchLooksDown) {
  SensorMount m;
  m.pitch = deg2rad(20.0);
  const Eigen::Vector3d forward = m.levellingRotation() * kForward;
  EXPECT_NEAR(forward.z(), -std::sin(deg2rad(20.0)), kTol);
  EXPECT_NEAR(forward.x(), std::cos(deg2rad(20.0)), kTol);
}

TEST(SensorMountSigns, PositiveYawLooksLeft) {
  SensorMount m;
  m.yaw = deg2rad(30.0);
  const Eigen::Vector3d forward = m.levellingRotation() * kForward;
  EXPECT_NEAR(forward.y(), std::sin(deg2rad(30.0)), kTol);
  EXPECT_NEAR(forward.z(), 0.0, kTol);
}

TEST(SensorMountSigns, AnglesComposeAsRzRyRx) {
  SensorMount m;
  m.roll = 0.1;
  m.pitch = 0.2;
  m.yaw = 0.3;
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(0.3, kUp) * Eigen::AngleAxisd(0.2, kLeft) *
                                    Eigen::AngleAxisd(0.1, kForward))
                                       .toRotationMatrix();
  EXPECT_NEAR((m.levellingRotation() - expected).norm(), 0.0, kTol);
}

TEST(SensorMountFrames, SensorSitsAtForwardAndHeight) {
  SensorMount m;
  m.height = 0.75;
  m.forward = 0.2;
  EXPECT_NEAR((m.sensorPosition() - Eigen::Vector3d(0.2, 0, 0.75)).norm(), 0.0, kTol);
  EXPECT_NEAR((m.robotFromSensor() * Eigen::Vector3d::Zero() - m.sensorPosition()).norm(), 0, kTol);
  EXPECT_TRUE(m.robotFromInput(CloudFrame::Robot).isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_DOUBLE_EQ(m.sensorHeight(), 0.75);
}

TEST(SensorMountFrames, TiltedAddsTheBodysRollWithTheSameSign) {
  // A robot body rolled left side up by 5 deg carries a sensor rolled by 10 deg on it: 15 deg.
  SensorMount m;
  m.roll = deg2rad(10.0);
  const SensorMount t = m.tilted(0.0, deg2rad(5.0));
  EXPECT_NEAR((t.levellingRotation() * kLeft).z(), std::sin(deg2rad(15.0)), kTol);
  // The same through a full transform: the body's roll is applied after the mount's.
  const SensorMount full =
      SensorMount::fromTransform(m.robotFromSensor()).tilted(0.0, deg2rad(5.0));
  EXPECT_NEAR((full.levellingRotation() * kLeft).z(), std::sin(deg2rad(15.0)), kTol);
  EXPECT_NEAR(full.sensorHeight(), m.height, kTol);
}

TEST(SensorMountFrames, FromTransformRoundTrips) {
  SensorMount m;
  m.height = 1.73;
  m.forward = -0.27;
  m.pitch = deg2rad(3.0);
  m.roll = deg2rad(-2.0);
  const SensorMount t = SensorMount::fromTransform(m.robotFromSensor());
  EXPECT_TRUE(t.robotFromSensor().isApprox(m.robotFromSensor(), 1e-12));
  EXPECT_FALSE(t.isLevel());
  EXPECT_TRUE(SensorMount{}.isLevel());
}

namespace {
/// What validate() says of \a m ("" when it takes it).
std::string message(const SensorMount& m) {
  try {
    m.validate();
  } catch (const std::invalid_argument& e) {
    return std::string(e.what());
  }
  return std::string();
}
}  // namespace

TEST(SensorMountValidate, NamesTheBadValue) {
  SensorMount m;
  EXPECT_EQ(message(m), "");
  m.roll = deg2rad(90.0);
  EXPECT_NE(message(m).find("roll"), std::string::npos) << message(m);
  m.roll = 0.0;
  m.height = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message(m).find("height"), std::string::npos) << message(m);
}

// Issue 30: a mount 1e308 m high was taken and made empty snapshots with exit 0.
TEST(SensorMountValidate, AbsurdOffsetsAndYawAreRefused) {
  SensorMount m;
  m.height = 1e308;
  EXPECT_EQ(message(m), "sensor mount: height must be finite and within +-1000 m");
  m.height = -1000.0;  // the bound itself is taken
  EXPECT_EQ(message(m), "");
  m.forward = 1000.5;
  EXPECT_EQ(message(m), "sensor mount: forward offset must be finite and within +-1000 m");
  m.forward = 0.0;
  m.yaw = deg2rad(360.0);
  EXPECT_EQ(message(m), "");
  m.yaw = deg2rad(361.0);
  EXPECT_EQ(message(m), "sensor mount: yaw must be in [-360, 360] deg");
}
