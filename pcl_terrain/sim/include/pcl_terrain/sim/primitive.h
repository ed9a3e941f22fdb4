#pragma once
/// \file primitive.h
/// \brief Scene primitives and their analytic ray intersection (no ray marching).
///
/// All coordinates are in the world frame: metres, z up, the ground usually at z = 0.

#include <pcl_terrain/sim/label.h>

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <vector>

namespace pcl_terrain::sim {

struct HeightField;

/// \brief A ray origin + t * dir, dir of unit length.
struct Ray {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();  ///< \brief start [m]
  Eigen::Vector3f dir = Eigen::Vector3f::UnitX();    ///< \brief unit direction
};

/// \brief The nearest intersection of a ray with a primitive.
struct Hit {
  float t = 0.f;                                      ///< \brief distance along the ray [m]
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ();  ///< \brief outward unit normal, world frame
  /// \brief planar face id within the primitive (box: 0..5, post grid: cell*6+face)
  std::uint32_t face = 0;
  bool planar = true;  ///< \brief the face is a plane (false: cylinder side, ellipsoid, scatter)
};

/// \brief Geometric shape of a primitive.
enum class Shape : std::uint8_t {
  Plane,  ///< infinite plane through `centre` with normal `axes.col(2)` (hit from the front only)
  Box,    ///< oriented box: centre, rotation `axes` (columns = box axes), half extents `size`
  Cylinder,     ///< vertical cylinder: centre of the base, radius size.x, height size.z
  Ellipsoid,    ///< axis-aligned ellipsoid: centre, radii `size`
  Scatter,      ///< volumetric scatter inside an axis-aligned ellipsoid: mean free path `free_path`
  PostGrid,     ///< grid of square posts: see Stepfield (a Scene owns the heights)
  HeightField,  ///< bilinear DEM surface: see HeightField (shared through `height_field`)
};

/// \brief One surface of a scene with its ground truth and its sensor-relevant material.
struct Primitive {
  Shape shape = Shape::Plane;                        ///< \brief geometry type
  SurfaceKind kind = SurfaceKind::Ground;            ///< \brief what it is (goes into the label)
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();  ///< \brief reference point [m] (see Shape)
  /// \brief orientation, columns are local x, y, z
  Eigen::Matrix3f axes = Eigen::Matrix3f::Identity();
  /// \brief half extents / radii / radius+height [m]
  Eigen::Vector3f size = Eigen::Vector3f::Ones();
  float free_path = 0.2f;  ///< \brief Scatter: mean free path of a ray inside the volume [m]
  float roughness = 0.f;   ///< \brief random surface relief (grass blades, gravel) [m]
  /// \brief ToF amplitude factor [0, 1]: dark surfaces return less and noisier
  float reflectivity = 0.6f;
  float texture = 1.f;  ///< \brief stereo: probability that a pixel on it finds a disparity [0, 1]
  /// \brief the robot may drive on its upward faces (incline/step still apply)
  bool walkable = true;
  float step = 0.f;    ///< \brief height of its upward faces above the surrounding ground [m]
  int post_grid = -1;  ///< \brief PostGrid: index into Scene::stepfields
  /// \brief HeightField: the grid, shared (a DEM is large and scenes are copied)
  std::shared_ptr<const sim::HeightField> height_field;
  /// \brief bounding-sphere radius for culling [m] (0 = infinite), set by finalize()
  float bound_radius = 0.f;
  Eigen::Vector3f bound_centre = Eigen::Vector3f::Zero();  ///< \brief bounding-sphere centre [m]

  /// \brief Computes the bounding sphere; call after changing the geometry.
  void finalize();
};

struct Stepfield;

/// \brief Nearest hit of the ray with the primitive in (t_min, t_max); rng_key makes Scatter
/// deterministic per ray. Returns false if there is none.
bool intersect(const Primitive& p, const Ray& ray, float t_min, float t_max, std::uint64_t rng_key,
               const std::vector<Stepfield>& stepfields, Hit& hit);

/// \brief Rotation matrix about z by yaw [rad].
Eigen::Matrix3f rotZ(float yaw);
/// \brief Rotation matrix about y by pitch [rad] (REP-103: positive tips +x down).
Eigen::Matrix3f rotY(float pitch);
/// \brief Rotation matrix about x by roll [rad].
Eigen::Matrix3f rotX(float roll);

}  // namespace pcl_terrain::sim
