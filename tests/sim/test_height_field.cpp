// The DEM surface: bilinear heights, the exact ray cast, every sensor on it, labels per point.
#include "dem_test_util.h"
#include "sim_test_util.h"

#include <pcl_terrain/sim/dem_truth.h>
#include <pcl_terrain/sim/height_field.h>
#include <pcl_terrain/sim/label.h>
#include <pcl_terrain/sim/random.h>
#include <pcl_terrain/sim/simulator.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using namespace pcl_terrain;
using namespace pcl_terrain::sim;
using namespace pcl_terrain::sim::test;

// Reference: first sign change of z(t) - h(x(t), y(t)) on a fine march, refined by bisection.
double marchedHit(const HeightField& f, const Ray& r, double t_max) {
  const auto g = [&](double t) {
    const Eigen::Vector3d p = (r.origin + static_cast<float>(t) * r.dir).cast<double>();
    return p.z() - f.heightAt(p.x(), p.y());
  };
  double prev = 0.0;
  for (double t = 1e-3; t < t_max; t += 1e-3) {
    const double v = g(t);
    if (std::isfinite(v) && v <= 0.0) {
      double a = prev, b = t;
      for (int k = 0; k < 40; ++k) (g(0.5 * (a + b)) > 0.0 ? a : b) = 0.5 * (a + b);
      return 0.5 * (a + b);
    }
    if (std::isfinite(v)) prev = t;
  }
  return -1.0;
}

TEST(HeightField, BilinearHeightsAreExactOnABilinearSurface) {
  const auto h = [](double x, double y) { return 0.3 + 0.1 * x - 0.05 * y + 0.02 * x * y; };
  const auto f = makeDem(h, 0.25);
  Rng rng(11, 1);
  for (int k = 0; k < 200; ++k) {
    const double x = rng.uniform(-5.9, 5.9), y = rng.uniform(-5.9, 5.9);
    EXPECT_NEAR(f->heightAt(x, y), h(x, y), 1e-5) << "at " << x << ", " << y;
  }
  EXPECT_TRUE(std::isnan(f->heightAt(6.5, 0.0)));  // off the grid
}

TEST(HeightField, RaysHitTheBilinearSurfaceWhereAFineMarchDoes) {
  const auto h = [](double x, double y) { return 0.2 * std::sin(1.3 * x) * std::cos(0.7 * y); };
  const auto f = makeDem(h, 0.1);
  Rng rng(12, 2);
  int hits = 0;
  for (int k = 0; k < 300; ++k) {
    Ray r;
    r.origin = Eigen::Vector3f(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(0.3, 2.0));
    // From steep to grazing: a grazing ray crosses many cells before it lands.
    const double el = -rng.uniform(0.02, 1.5), az = rng.uniform(-M_PI, M_PI);
    r.dir = Eigen::Vector3f(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    Hit hit;
    const double ref = marchedHit(*f, r, 20.0);
    const bool got = intersectHeightField(*f, r, 1e-4f, 20.f, hit);
    ASSERT_EQ(got, ref > 0.0) << "ray " << k << " seed 12";
    if (!got) continue;
    ++hits;
    EXPECT_NEAR(hit.t, ref, 2e-3) << "ray " << k;
    const Eigen::Vector3f p = r.origin + hit.t * r.dir;
    EXPECT_NEAR(p.z(), f->heightAt(p.x(), p.y()), 1e-4) << "ray " << k;
  }
  EXPECT_GT(hits, 250);
}

TEST(HeightField, NormalAtTheHitIsTheRampsNormal) {
  const auto f = makeDem(rampFrom(-10.0, 20.0));  // a 20 deg plane rising along +x everywhere
  Ray r;
  r.origin = Eigen::Vector3f(0.f, 0.f, f->heightAt(0.0, 0.0) + 3.f);  // 3 m above the ramp
  r.dir = Eigen::Vector3f(0.3f, 0.1f, -1.f).normalized();
  Hit hit;
  ASSERT_TRUE(intersectHeightField(*f, r, 0.f, 50.f, hit));
  const float s = std::sin(20.f * M_PI / 180), c = std::cos(20.f * M_PI / 180);
  EXPECT_NEAR(hit.normal.x(), -s, 1e-4);
  EXPECT_NEAR(hit.normal.y(), 0.f, 1e-4);
  EXPECT_NEAR(hit.normal.z(), c, 1e-4);
}

TEST(HeightField, RaysPassThroughNodata) {
  auto f = makeDem([](double, double) { return 0.0; }, 0.1);
  // A nodata hole 1 m across around (2, 0): a ray aimed at its middle finds nothing there.
  for (int j = 0; j < f->ny; ++j)
    for (int i = 0; i < f->nx; ++i)
      if ((f->node(i, j) - Eigen::Vector2d(2.0, 0.0)).norm() < 0.5)
        f->heights[static_cast<std::size_t>(j) * f->nx + i] =
            std::numeric_limits<float>::quiet_NaN();
  Ray down;
  down.origin = Eigen::Vector3f(2.f, 0.f, 1.f);
  down.dir = -Eigen::Vector3f::UnitZ();
  Hit hit;
  EXPECT_FALSE(intersectHeightField(*f, down, 0.f, 10.f, hit));
  down.origin.x() = 3.f;  // outside the hole: the ground 1 m below
  ASSERT_TRUE(intersectHeightField(*f, down, 0.f, 10.f, hit));
  EXPECT_NEAR(hit.t, 1.f, 1e-5);
}

// Range residual of every clean point: measured range minus the exact range to the surface along
// the same ray, against the sensor's noise sigma at that range.
struct Residuals {
  std::size_t points = 0, outside = 0;
  double sum_sq_z = 0.0;  // sum of (residual / sigma)^2
};

Residuals residuals(const HeightField& f, const SensorModel& s, const SensorMount& m,
                    const Snapshot& snap) {
  Residuals out;
  const Eigen::Vector3f o = m.sensorPosition().cast<float>();
  for (const auto& q : snap.robot_cloud.points) {
    if (!std::isfinite(q.x) || labelMixed(q.label) || labelCorrupted(q.label)) continue;
    const Eigen::Vector3f p(q.x, q.y, q.z);
    Ray r{o, (p - o).normalized()};
    Hit hit;
    if (!intersectHeightField(f, r, 1e-4f, 1e3f, hit)) {
      ++out.outside;
      continue;
    }
    const double t = hit.t;
    // Stereo's noise is on depth (along the optical axis), the others' on range.
    const double ds_x = (m.levellingRotation().transpose() * r.dir.cast<double>()).x();
    const double z = s.range_is_depth ? t * ds_x : t;
    double sigma = s.noise_base + s.noise_linear * z + s.noise_quadratic * z * z;
    if (s.min_amplitude > 0.0) sigma *= std::sqrt(0.6 / 0.35);  // the DEM's dark regolith
    if (s.range_is_depth) sigma /= ds_x;                        // back to range along the ray
    const double res = (p - o).norm() - t;
    ++out.points;
    if (sigma <= 0.0) {
      out.outside += std::abs(res) > 1e-3 ? 1 : 0;
      continue;
    }
    out.outside += std::abs(res) > 6.0 * sigma + 1e-4 ? 1 : 0;
    out.sum_sq_z += (res / sigma) * (res / sigma);
  }
  return out;
}

TEST(HeightField, EverySensorSeesPlaneStepAndRampWithinItsNoise) {
  const std::pair<const char*, std::function<double(double, double)>> dems[] = {
      {"plane", [](double, double) { return 0.0; }},
      {"step", stepAt(2.0, 0.3)},
      {"ramp", rampFrom(1.5, 20.0)}};
  for (const auto& [dem_name, h] : dems) {
    const auto f = makeDem(h);
    Scene scene;
    scene.add(makeHeightField(f));
    for (const std::string& name : sensorNames()) {
      SensorModel sensor = makeSensor(name);
      sensor.mixed_pixel_probability = 0.0;  // flying pixels lie on no surface by design
      const SensorMount m = name == "lidar64" ? mount(1.7, 0.0) : mount(0.8, 20.0);
      const Snapshot snap = Simulator(sensor).render(scene, m, RobotPose{}, 5);
      const Residuals r = residuals(*f, sensor, m, snap);
      SCOPED_TRACE(std::string(dem_name) + " / " + name + ", seed 5");
      EXPECT_GT(r.points, sensor.size() / 20);
      EXPECT_EQ(r.outside, 0u);
      // The noise is there, and of the model's size: RMS of residual / sigma near 1.
      const double rms_z = std::sqrt(r.sum_sq_z / static_cast<double>(r.points));
      EXPECT_GT(rms_z, 0.6);
      EXPECT_LT(rms_z, 1.4);
    }
  }
}

TEST(HeightField, CleanSensorsHitTheSurfaceExactly) {
  const auto f = makeDem(stepAt(2.0, 0.3));
  Scene scene;
  scene.add(makeHeightField(f));
  for (const std::string& name : sensorNames()) {
    const SensorModel s = cleanSensor(name);
    const SensorMount m = name == "lidar64" ? mount(1.7, 0.0) : mount(0.8, 20.0);
    const Residuals r = residuals(*f, s, m, Simulator(s).render(scene, m, RobotPose{}, 3));
    EXPECT_GT(r.points, 100u) << name;
    EXPECT_EQ(r.outside, 0u) << name;
  }
}

TEST(HeightField, LabelsComeFromTheSurfaceAtTheHit) {
  const RobotLimits lim;  // 0.2 m, 35 deg
  const auto step = makeDem(stepAt(2.0, 0.3));
  EXPECT_EQ(labelKind(0), SurfaceKind::None);
  bool drivable = true;
  EXPECT_EQ(classifySurface(surfaceAt(*step, 2.0, 0.0), lim, drivable), SurfaceKind::Rock);
  EXPECT_FALSE(drivable);
  EXPECT_NEAR(surfaceAt(*step, 2.0, 0.0).step, 0.3, 1e-6);
  EXPECT_EQ(classifySurface(surfaceAt(*step, 1.0, 0.0), lim, drivable), SurfaceKind::Regolith);
  EXPECT_TRUE(drivable);
  const auto ramp20 = makeDem(rampFrom(-10.0, 20.0)), ramp45 = makeDem(rampFrom(-10.0, 45.0));
  EXPECT_NEAR(surfaceAt(*ramp20, 1.0, 0.3).slope, 20.0 * M_PI / 180, 1e-4);
  EXPECT_NEAR(surfaceAt(*ramp20, 1.0, 0.3).roughness, 0.0, 1e-5);
  EXPECT_EQ(classifySurface(surfaceAt(*ramp20, 1.0, 0.3), lim, drivable), SurfaceKind::Ramp);
  EXPECT_TRUE(drivable);
  EXPECT_EQ(classifySurface(surfaceAt(*ramp45, 1.0, 0.3), lim, drivable), SurfaceKind::CraterRim);
  EXPECT_FALSE(drivable);

  // And in the rendered cloud: on the step DEM, the points on the riser are rock, not drivable;
  // those on the flat near ground regolith, drivable.
  Scene scene;
  scene.add(makeHeightField(step));
  const Snapshot snap =
      Simulator(cleanSensor("sr3000")).render(scene, mount(0.8, 20.0), RobotPose{}, 1);
  std::size_t riser = 0, flat = 0;
  for (const auto& q : snap.robot_cloud.points) {
    if (!std::isfinite(q.x)) continue;
    EXPECT_EQ(labelInstance(q.label), 1u);
    if (std::abs(q.x - 2.0f) < 0.02f && q.z > 0.05f && q.z < 0.25f) {
      ++riser;
      EXPECT_EQ(labelKind(q.label), SurfaceKind::Rock);
      EXPECT_FALSE(labelDrivable(q.label));
    } else if (q.x > 0.8f && q.x < 1.8f) {
      ++flat;
      EXPECT_EQ(labelKind(q.label), SurfaceKind::Regolith);
      EXPECT_TRUE(labelDrivable(q.label));
    }
  }
  EXPECT_GT(riser, 10u);
  EXPECT_GT(flat, 1000u);
}

TEST(HeightField, FlyingPixelsOnlyAtOcclusionEdges) {
  // Every pixel hits another cell; only where the chord between two hits leaves the surface (the
  // ground behind a block) may a ToF pixel fly. A grazing plane changes range fast between rows
  // but is one surface.
  SensorModel sr = makeSensor("sr3000");
  sr.mixed_pixel_probability = 1.0;
  const auto count = [&](const std::shared_ptr<HeightField>& f) {
    Scene scene;
    scene.add(makeHeightField(f));
    const Snapshot snap = Simulator(sr).render(scene, mount(0.45, 2.0), RobotPose{}, 4);
    std::size_t mixed = 0;
    for (const auto& q : snap.robot_cloud.points) mixed += labelMixed(q.label) ? 1 : 0;
    return mixed;
  };
  EXPECT_EQ(count(makeDem([](double, double) { return 0.0; })), 0u);
  EXPECT_GT(count(makeDem([](double x, double y) {
              return std::abs(x - 2.5) < 0.3 && std::abs(y) < 0.5 ? 0.6 : 0.0;
            })),
            10u);
}

TEST(HeightField, RenderIsDeterministicForASeed) {
  const auto f = makeDem(rampFrom(1.5, 15.0));
  Scene scene;
  scene.add(makeHeightField(f));
  const Simulator sim(makeSensor("sr3000"));
  const RobotPose pose{0.3f, -0.2f, 0.f, 0.4f};
  const Snapshot a = sim.render(scene, mount(0.45, 2.0), pose, 99);
  const Snapshot b = sim.render(scene, mount(0.45, 2.0), pose, 99);
  const Snapshot c = sim.render(scene, mount(0.45, 2.0), pose, 100);
  std::size_t differ = 0;
  for (std::size_t k = 0; k < a.robot_cloud.size(); ++k) {
    const auto &p = a.robot_cloud[k], &q = b.robot_cloud[k], &r = c.robot_cloud[k];
    if (std::isfinite(p.x)) {
      EXPECT_EQ(p.x, q.x);
      EXPECT_EQ(p.z, q.z);
      EXPECT_EQ(p.label, q.label);
      differ += std::isfinite(r.x) && r.x != p.x ? 1 : 0;
    } else {
      EXPECT_FALSE(std::isfinite(q.x));
    }
  }
  EXPECT_GT(differ, 1000u);  // another seed, other noise
}

TEST(HeightField, FinalizeRefusesImpossibleGrids) {
  std::string error;
  HeightField f = *makeDem(3, 3, 0.1, 0, 0, [](double, double) { return 0.0; });
  f.heights.assign(9, std::numeric_limits<float>::quiet_NaN());
  EXPECT_FALSE(f.finalize(error));
  EXPECT_NE(error.find("nodata everywhere"), std::string::npos) << error;
  f.heights.assign(9, 0.f);
  f.heights[4] = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(f.finalize(error));
  EXPECT_NE(error.find("infinite"), std::string::npos) << error;
  f.heights[4] = 0.f;
  for (const double res : {0.0, -1.0, 100.5, std::nan("")}) {
    f.resolution = res;
    EXPECT_FALSE(f.finalize(error)) << res;
    EXPECT_NE(error.find("resolution"), std::string::npos) << error;
  }
  f.resolution = 0.1;
  f.nx = 1;
  EXPECT_FALSE(f.finalize(error));
  EXPECT_NE(error.find("size"), std::string::npos) << error;
}

}  // namespace
