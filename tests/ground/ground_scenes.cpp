#include "ground_scenes.h"

#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/sim/label.h>
#include <pcl_terrain/sim/random.h>
#include <pcl_terrain/sim/simulator.h>

#include <cmath>

namespace pcl_terrain::test {

namespace {
using V3 = Eigen::Vector3f;
using sim::SurfaceKind;

sim::Primitive ground(float z = 0.f, float roughness = 0.01f) {
  sim::Primitive g = sim::makeGround(z);
  g.roughness = roughness;
  return g;
}

void addBuilding(sim::Scene& s, V3 centre, V3 dims, float yaw = 0.f) {
  sim::Primitive b = sim::makeBox(centre, dims, yaw, SurfaceKind::Wall);
  b.walkable = false;
  s.add(b);
}

// A ring of buildings around the scene at about `radius`, so that most beams return as on a street.
void addSurroundings(sim::Scene& s, float radius) {
  for (int k = 0; k < 8; ++k) {
    const float a = k * static_cast<float>(M_PI) / 4.f;
    addBuilding(s, V3(radius * std::cos(a), radius * std::sin(a), 6.f), V3(14.f, 14.f, 12.f), a);
  }
}

void addCar(sim::Scene& s, float x, float y, float yaw) {
  const V3 c(x, y, 0.f);
  const Eigen::Matrix3f R = sim::rotZ(yaw);
  auto part = [&](V3 off, V3 dims) {
    sim::Primitive b = sim::makeBox(c + R * off, dims, yaw, SurfaceKind::Vehicle);
    b.walkable = false;
    s.add(b);
  };
  part(V3(0, 0, 0.7f), V3(4.2f, 1.8f, 0.8f));       // body, 0.3 m clearance
  part(V3(-0.2f, 0, 1.35f), V3(2.2f, 1.6f, 0.5f));  // cabin
  for (float dx : {-1.3f, 1.3f})
    for (float dy : {-0.75f, 0.75f}) part(V3(dx, dy, 0.32f), V3(0.64f, 0.25f, 0.64f));  // wheels
}

void addTree(sim::Scene& s, float x, float y, float ground_z = 0.f) {
  s.add(sim::makeCylinder(x, y, ground_z, 0.2f, 3.f, SurfaceKind::Trunk));
  s.add(sim::makeScatter(V3(x, y, ground_z + 4.f), V3(2.2f, 2.2f, 1.6f), 0.35f));
}

void addBush(sim::Scene& s, float x, float y, float r) {
  s.add(sim::makeScatter(V3(x, y, 0.7f * r), V3(r, r, 0.8f * r), 0.15f));
}

// An inclined slab rising at angle [rad] from x = start, `length` long (along the slope), `width`
// wide.
sim::Primitive incline(float start, float angle, float length, float width, float thick) {
  const V3 n_top(-std::sin(angle), 0.f, std::cos(angle));
  const V3 top_centre(start + 0.5f * length * std::cos(angle), 0.f,
                      0.5f * length * std::sin(angle));
  return sim::makeBox(top_centre - 0.5f * thick * n_top, V3(length, width, thick), 0.f,
                      SurfaceKind::Ramp, -angle);
}

// Road crowned by `crown` over half width w: an ellipsoid's cap above the ground plane z = 0.
void addCrownedRoad(sim::Scene& s, float w, float crown) {
  const float ry = 3.f * w;
  const float rz = crown / (1.f - std::sqrt(1.f - (w / ry) * (w / ry)));
  s.add(sim::makeEllipsoid(V3(0.f, 0.f, crown - rz), V3(400.f, ry, rz), SurfaceKind::Ground));
}

void addSidewalks(sim::Scene& s, float y0, float y1, float height, float length) {
  for (float side : {-1.f, 1.f}) {
    sim::Primitive p = sim::makeBox(V3(0.f, side * 0.5f * (y0 + y1), 0.5f * height - 0.25f),
                                    V3(length, y1 - y0, height + 0.5f), 0.f, SurfaceKind::Platform);
    p.step = height;
    s.add(p);
  }
}
}  // namespace

sim::Scene makeGroundScene(GroundScene kind, std::uint64_t seed) {
  sim::Scene s;
  sim::Rng rng(seed, 0x6A0u + static_cast<std::uint64_t>(kind));
  auto uniform = [&](double lo, double hi) { return static_cast<float>(rng.uniform(lo, hi)); };
  switch (kind) {
    case GroundScene::Flat:
      s.add(ground());
      addSurroundings(s, 45.f);
      break;
    case GroundScene::Slope: {
      s.add(ground());
      sim::Primitive hill = incline(12.f, deg2rad(8.f), 40.f, 60.f, 2.f);
      hill.roughness = 0.01f;
      s.add(hill);
      addSurroundings(s, 55.f);
      break;
    }
    case GroundScene::CrownedRoad:
    case GroundScene::Street: {
      s.add(ground());
      addCrownedRoad(s, 4.f, 0.12f);
      addSidewalks(s, 4.f, 7.f, 0.15f, 160.f);
      for (float side : {-1.f, 1.f})
        for (float x = -60.f; x <= 60.f; x += 20.f)
          addBuilding(s, V3(x, side * 17.f, 6.f), V3(16.f, 8.f, 12.f));
      if (kind == GroundScene::CrownedRoad) break;
      for (int k = 0; k < 10; ++k)
        addCar(s, uniform(-40, 40), (k % 2 ? 1.f : -1.f) * 2.6f, uniform(-0.05, 0.05));
      for (int k = 0; k < 12; ++k)
        addTree(s, uniform(-50, 50), (k % 2 ? 1.f : -1.f) * uniform(8.5, 11.5));
      for (int k = 0; k < 10; ++k)
        addBush(s, uniform(-50, 50), (k % 2 ? 1.f : -1.f) * uniform(9.f, 12.f), uniform(0.5, 1.0));
      break;
    }
    case GroundScene::Ramp: {
      s.add(ground());
      const float a = deg2rad(10.f), length = 5.f;
      s.add(incline(10.f, a, length, 10.f, 1.f));
      const float ztop = length * std::sin(a), xend = 10.f + length * std::cos(a);
      sim::Primitive top = sim::makeBox(V3(xend + 10.f, 0.f, 0.5f * ztop), V3(20.f, 10.f, ztop),
                                        0.f, SurfaceKind::Platform);
      top.step = 0.f;  // reached by the ramp
      s.add(top);
      addSurroundings(s, 50.f);
      break;
    }
    case GroundScene::Walls:
      s.add(ground());
      addBuilding(s, V3(0.f, 8.5f, 3.f), V3(60.f, 1.f, 6.f));
      addBuilding(s, V3(0.f, -8.5f, 3.f), V3(60.f, 1.f, 6.f));
      addBuilding(s, V3(30.5f, 0.f, 3.f), V3(1.f, 16.f, 6.f));
      break;
    case GroundScene::Cars:
      s.add(ground());
      for (int k = 0; k < 14; ++k) {
        const float r = uniform(6, 30), a = uniform(-M_PI, M_PI);
        addCar(s, r * std::cos(a), r * std::sin(a), uniform(-M_PI, M_PI));
      }
      addSurroundings(s, 45.f);
      break;
    case GroundScene::Vegetation:
      s.add(ground(0.f, 0.03f));
      for (int k = 0; k < 24; ++k) {
        const float r = uniform(5, 30), a = uniform(-M_PI, M_PI);
        addBush(s, r * std::cos(a), r * std::sin(a), uniform(0.4, 1.2));
      }
      for (int k = 0; k < 10; ++k) {
        const float r = uniform(6, 35), a = uniform(-M_PI, M_PI);
        addTree(s, r * std::cos(a), r * std::sin(a));
      }
      addSurroundings(s, 50.f);
      break;
    case GroundScene::NegativeStep: {
      s.add(ground(-0.5f));
      sim::Primitive upper =
          sim::makeBox(V3(-35.f, 0.f, -25.f), V3(100.f, 200.f, 50.f), 0.f, SurfaceKind::Platform);
      upper.step = 0.f;
      upper.roughness = 0.01f;
      s.add(upper);
      addSurroundings(s, 50.f);
      break;
    }
  }
  return s;
}

bool isGroundKind(std::uint32_t label) {
  const sim::SurfaceKind k = sim::labelKind(label);
  return k == SurfaceKind::Ground || k == SurfaceKind::Ramp || k == SurfaceKind::Platform;
}

sim::SensorModel lidar64(int columns) {
  sim::SensorModel s = sim::makeSensor("lidar64");
  s.width = columns;
  return s;
}

LabelledScan renderScan(const sim::Scene& scene, const sim::SensorModel& sensor, double height,
                        double pitch_deg, double roll_deg, std::uint64_t seed) {
  SensorMount mount;
  mount.height = height;
  mount.pitch = deg2rad(pitch_deg);
  mount.roll = deg2rad(roll_deg);
  const sim::Snapshot shot = sim::Simulator(sensor).render(scene, mount, sim::RobotPose{}, seed);
  LabelledScan out;
  out.cloud.reset(new pcl::PointCloud<pcl::PointXYZ>);
  const auto& src = shot.sensor_cloud;
  out.cloud->resize(src.size());
  out.cloud->width = src.width;
  out.cloud->height = src.height;
  out.cloud->is_dense = src.is_dense;
  out.truth.resize(src.size());
  out.labels.resize(src.size());
  for (std::size_t i = 0; i < src.size(); ++i) {
    (*out.cloud)[i].x = src[i].x;
    (*out.cloud)[i].y = src[i].y;
    (*out.cloud)[i].z = src[i].z;
    out.labels[i] = src[i].label;
    out.truth[i] = !std::isfinite(src[i].x) ? 255 : (isGroundKind(src[i].label) ? 1 : 0);
  }
  return out;
}

}  // namespace pcl_terrain::test
