#pragma once
// Synthetic DEMs for the DEM tests: a plane, a step and a ramp of known angle, built from a height
// function sampled at the nodes.
#include <pcl_terrain/sim/height_field.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <string>

namespace pcl_terrain::sim::test {

/// A grid of nx x ny nodes at `res` [m] with node (0, 0) at (x0, y0), heights h(x, y) [m].
inline std::shared_ptr<HeightField> makeDem(int nx, int ny, double res, double x0, double y0,
                                            const std::function<double(double, double)>& h) {
  auto f = std::make_shared<HeightField>();
  f->nx = nx;
  f->ny = ny;
  f->resolution = res;
  f->origin = {x0, y0};
  f->heights.resize(static_cast<std::size_t>(nx) * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Eigen::Vector2d p = f->node(i, j);
      f->heights[static_cast<std::size_t>(j) * nx + i] = static_cast<float>(h(p.x(), p.y()));
    }
  std::string error;
  EXPECT_TRUE(f->finalize(error)) << error;
  return f;
}

/// 12 m x 12 m around the origin at 0.05 m: the robot at (0, 0) looks along +x.
inline std::shared_ptr<HeightField> makeDem(const std::function<double(double, double)>& h,
                                            double res = 0.05) {
  const int n = static_cast<int>(std::lround(12.0 / res)) + 1;
  return makeDem(n, n, res, -6.0, -6.0, h);
}

/// Flat at z = 0 up to x = x_edge, then `height` higher (a step up; negative: down).
inline std::function<double(double, double)> stepAt(double x_edge, double height) {
  return [=](double x, double) { return x < x_edge ? 0.0 : height; };
}

/// Flat up to x = x_start, then rising at angle_deg along +x.
inline std::function<double(double, double)> rampFrom(double x_start, double angle_deg) {
  return [=](double x, double) {
    return x < x_start ? 0.0 : (x - x_start) * std::tan(angle_deg * M_PI / 180.0);
  };
}

}  // namespace pcl_terrain::sim::test
