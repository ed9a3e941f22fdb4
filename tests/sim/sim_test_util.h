#pragma once
// Helpers shared by the sim tests.
#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/sim/scene_library.h>
#include <pcl_terrain/sim/simulator.h>

#include <cmath>
#include <map>
#include <string>

namespace pcl_terrain::sim::test {

/// The named sensor without any noise or failure, so geometry can be checked exactly.
inline SensorModel cleanSensor(const std::string& name) {
  SensorModel s = makeSensor(name);
  s.noise_base = s.noise_linear = s.noise_quadratic = 0.0;
  s.mixed_pixel_probability = 0.0;
  s.dropout = 0.0;
  s.min_amplitude = 0.0;
  s.needs_texture = false;
  return s;
}

inline SensorMount mount(double height, double pitch_deg, double roll_deg = 0.0) {
  SensorMount m;
  m.height = height;
  m.pitch = deg2rad(pitch_deg);
  m.roll = deg2rad(roll_deg);
  return m;
}

inline Snapshot render(const std::string& scene, const std::map<std::string, std::string>& params,
                       const SensorModel& sensor, const SensorMount& m, std::uint64_t seed,
                       RobotPose pose = {}) {
  return Simulator(sensor).render(makeScene(scene, params, seed), m, pose, seed);
}

}  // namespace pcl_terrain::sim::test
