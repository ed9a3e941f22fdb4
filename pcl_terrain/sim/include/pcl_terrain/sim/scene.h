#pragma once
/// \file scene.h
/// \brief A scene: primitives in the world frame, ground truth extras, and where a robot may stand.

#include <pcl_terrain/sim/primitive.h>
#include <pcl_terrain/sim/stepfield.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace pcl_terrain::sim {

/// \brief Where the robot base is: on the ground at (x, y, z) heading yaw. World frame.
struct RobotPose {
  float x = 0.f;    ///< \brief [m]
  float y = 0.f;    ///< \brief [m]
  float z = 0.f;    ///< \brief height of the ground the robot stands on [m]
  float yaw = 0.f;  ///< \brief heading from world x [rad]
};

/// \brief Box of poses a robot "driving around" the scene is drawn from (uniformly).
struct PoseRange {
  float x_min = 0.f, x_max = 0.f;      ///< \brief [m]
  float y_min = 0.f, y_max = 0.f;      ///< \brief [m]
  float yaw_min = 0.f, yaw_max = 0.f;  ///< \brief [rad]
  float z = 0.f;                       ///< \brief ground height at those poses [m]
};

/// \brief Everything that can be seen, with its truth.
struct Scene {
  std::string name;                      ///< \brief scene kind ("ramp", "stepfield", ...)
  std::map<std::string, double> params;  ///< \brief the numeric parameters it was built with
  std::vector<Primitive> primitives;     ///< \brief surfaces; label instance = index + 1
  std::vector<Stepfield> stepfields;     ///< \brief post grids referenced by PostGrid primitives
  RobotPose nominal_pose;                ///< \brief the pose --scene renders from
  PoseRange pose_range;                  ///< \brief poses for --dataset

  /// \brief Appends a primitive (calls finalize()) and returns its index.
  std::size_t add(Primitive p);
  /// \brief Appends a stepfield and a PostGrid primitive for it; returns the primitive index.
  std::size_t addStepfield(const Stepfield& field, SurfaceKind kind = SurfaceKind::Post);
};

/// \brief A pose drawn uniformly from the range, deterministic for (seed, index).
RobotPose samplePose(const PoseRange& range, std::uint64_t seed, std::uint64_t index);

/// \brief The stepfield as seen from a robot at `pose`: origin and yaw in the robot base frame
/// (x forward, y left, origin at the robot's reference point on its ground, z = 0 there).
Stepfield stepfieldInRobotFrame(const Stepfield& field, const RobotPose& pose);

/// \brief Ground plane z = height, horizontal.
Primitive makeGround(float height, SurfaceKind kind = SurfaceKind::Ground);
/// \brief Oriented box from its centre, yaw/pitch [rad] and full dimensions (length x, width y,
/// height z) [m].
Primitive makeBox(const Eigen::Vector3f& centre, const Eigen::Vector3f& dims, float yaw,
                  SurfaceKind kind, float pitch = 0.f);
/// \brief Vertical cylinder standing at (x, y) on base_z [m].
Primitive makeCylinder(float x, float y, float base_z, float radius, float height,
                       SurfaceKind kind);
/// \brief Axis-aligned ellipsoid [m].
Primitive makeEllipsoid(const Eigen::Vector3f& centre, const Eigen::Vector3f& radii,
                        SurfaceKind kind);
/// \brief Volumetric scatter (bush, canopy) inside an ellipsoid with a mean free path [m].
Primitive makeScatter(const Eigen::Vector3f& centre, const Eigen::Vector3f& radii, float free_path);

}  // namespace pcl_terrain::sim
