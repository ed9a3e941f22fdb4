#include <pcl_terrain/sim/random.h>
#include <pcl_terrain/sim/scene.h>

#include <cmath>

namespace pcl_terrain::sim {

std::size_t Scene::add(Primitive p) {
  p.finalize();
  primitives.push_back(p);
  return primitives.size() - 1;
}

std::size_t Scene::addStepfield(const Stepfield& field, SurfaceKind kind) {
  stepfields.push_back(field);
  Primitive p;
  p.shape = Shape::PostGrid;
  p.kind = kind;
  p.post_grid = static_cast<int>(stepfields.size()) - 1;
  p.walkable = true;  // post tops are judged one by one by their neighbour steps
  return add(p);
}

RobotPose samplePose(const PoseRange& range, std::uint64_t seed, std::uint64_t index) {
  Rng rng(seed, 0x9053u, index);
  RobotPose p;
  p.x = static_cast<float>(rng.uniform(range.x_min, range.x_max));
  p.y = static_cast<float>(rng.uniform(range.y_min, range.y_max));
  p.yaw = static_cast<float>(rng.uniform(range.yaw_min, range.yaw_max));
  p.z = range.z;
  return p;
}

Stepfield stepfieldInRobotFrame(const Stepfield& field, const RobotPose& pose) {
  Stepfield f = field;
  const float c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  const float dx = field.origin.x() - pose.x, dy = field.origin.y() - pose.y;
  f.origin = Eigen::Vector2f(c * dx + s * dy, -s * dx + c * dy);
  f.yaw = field.yaw - pose.yaw;
  f.base_z = field.base_z - pose.z;
  return f;
}

Primitive makeGround(float height, SurfaceKind kind) {
  Primitive p;
  p.shape = Shape::Plane;
  p.kind = kind;
  p.centre = Eigen::Vector3f(0, 0, height);
  return p;
}

Primitive makeBox(const Eigen::Vector3f& centre, const Eigen::Vector3f& dims, float yaw,
                  SurfaceKind kind, float pitch) {
  Primitive p;
  p.shape = Shape::Box;
  p.kind = kind;
  p.centre = centre;
  p.axes = rotZ(yaw) * rotY(pitch);
  p.size = 0.5f * dims;
  // Boxes and debris are obstacles even where their tops are flat: only slabs meant as terrain are
  // walkable.
  p.walkable =
      kind == SurfaceKind::Ramp || kind == SurfaceKind::Platform || kind == SurfaceKind::CraterRim;
  p.step = centre.z() + 0.5f * dims.z();  // top above z = 0; scenes override where ground differs
  return p;
}

Primitive makeCylinder(float x, float y, float base_z, float radius, float height,
                       SurfaceKind kind) {
  Primitive p;
  p.shape = Shape::Cylinder;
  p.kind = kind;
  p.centre = Eigen::Vector3f(x, y, base_z);
  p.size = Eigen::Vector3f(radius, radius, height);
  p.walkable = false;
  p.step = height;
  return p;
}

Primitive makeEllipsoid(const Eigen::Vector3f& centre, const Eigen::Vector3f& radii,
                        SurfaceKind kind) {
  Primitive p;
  p.shape = Shape::Ellipsoid;
  p.kind = kind;
  p.centre = centre;
  p.size = radii;
  p.walkable = false;
  p.step = centre.z() + radii.z();
  return p;
}

Primitive makeScatter(const Eigen::Vector3f& centre, const Eigen::Vector3f& radii,
                      float free_path) {
  Primitive p;
  p.shape = Shape::Scatter;
  p.kind = SurfaceKind::Vegetation;
  p.centre = centre;
  p.size = radii;
  p.free_path = free_path;
  p.walkable = false;
  p.reflectivity = 0.4f;
  p.texture = 0.9f;
  return p;
}

}  // namespace pcl_terrain::sim
