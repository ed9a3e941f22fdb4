// TraversabilityMap accuracy on a real terrain surface nobody here tuned on (issue 27): the ERC
// 2021 Mars-analogue yard's DEM (../shared/data, 500 x 500 nodes at 0.094 m; skipped when absent).
// A rover carrying the lidar64 (1024 columns) 0.8 m up drives a straight line across the yard, a
// scan every 1.5 m, its height and attitude the DEM's footprint plane (placeRobot, as simulate
// --dem does; placements too steep to drive are skipped), poses exact. Labels: every return ground
// (the map alone) or GroundSegmenter's (the whole chain, attitude estimated, priors carried).
// Truth: the DEM's bilinear height at each cell centre; blocked cells: surfaceAt() steeper than 35
// deg or a step above 0.2 m (the seed's rover limits). Map thresholds: the library's defaults (a
// car: 20 deg, 0.2 m steps, 0.25 m obstacles) or the rover's own limits and footprint. Counters
// over the cells within 20 m of the path.
//   bench_map --benchmark_filter=MarsYard
#include <pcl_terrain/ground/ground_segmenter.h>
#include <pcl_terrain/ground/traversability_map.h>
#include <pcl_terrain/sim/dem_io.h>
#include <pcl_terrain/sim/dem_truth.h>
#include <pcl_terrain/sim/height_field.h>

#include "ground/ground_scenes.h"
#include "ground/map_drive.h"
#include "support/test_files.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>

using namespace pcl_terrain;

namespace {

constexpr double kSensorHeight = 0.8;  // [m] above the rover's ground
constexpr double kReach = 20.0;        // cells scored within this of the path [m]

std::shared_ptr<const sim::HeightField> marsYard(std::string& error) {
  const std::string path =
      test::sharedDataPath("terrain/erc_marsyard2021_dem/marsyard_terrain_hm.tif");
  auto field = std::make_shared<sim::HeightField>();
  if (!sim::demGeoTiffSupported()) {
    error = "built without GDAL";
    return nullptr;
  }
  if (!sim::loadDem(path, 0.0, *field, error)) return nullptr;
  return field;
}

void BM_MapMarsYardAccuracy(benchmark::State& state) {
  const bool segmented = state.range(0) != 0, rover_limits = state.range(1) != 0;
  std::string error;
  const std::shared_ptr<const sim::HeightField> field = marsYard(error);
  if (!field) return state.SkipWithError(("Mars yard DEM not read: " + error).c_str());
  sim::Scene scene;
  scene.name = "marsyard";
  scene.add(sim::makeHeightField(field));
  const double x0 = field->origin.x(), y0 = field->origin.y();
  const double x1 = x0 + (field->nx - 1) * field->resolution,
               y1 = y0 + (field->ny - 1) * field->resolution;
  const double path_y = 0.5 * (y0 + y1), path_x0 = x0 + 3.0, path_x1 = x1 - 3.0;
  const sim::DemRobot robot;
  const sim::SensorModel sensor = test::lidar64(1024);
  for (auto _ : state) {
    TraversabilityMapSettings s;
    s.min_x = x0;
    s.max_x = x1;
    s.min_y = y0;
    s.max_y = y1;
    s.min_range = 1.0;
    if (rover_limits) {  // what a user sets for this rover: its own limits and footprint
      s.max_slope = robot.limits.max_incline * 180.0 / M_PI;
      s.max_step = robot.limits.max_step;
      s.obstacle_height = robot.limits.max_step;
      s.footprint_length = robot.footprint_length;
      s.footprint_width = robot.footprint_width;
    }
    TraversabilityMap map(s);
    GroundSegmentationSettings gs;
    gs.mount.height = kSensorHeight;
    gs.use_priors = true;
    GroundSegmenter seg(gs);
    int scans = 0, skipped = 0;
    for (double px = path_x0; px <= path_x1; px += 1.5) {
      const sim::DemPlacement place = sim::placeRobot(*field, px, path_y, 0.0, robot);
      if (!place.valid) {
        ++skipped;
        continue;
      }
      SensorMount base;
      base.height = kSensorHeight;
      test::DriveScan scan = test::renderAt(scene, sensor, place.pose,
                                            base.tilted(place.pitch, place.roll), 100 + scans);
      scan.labels = segmented ? test::segmentedLabels(seg, scan.cloud)
                              : std::vector<std::uint8_t>(scan.cloud.size(), kGroundLabel);
      map.integrate(scan.cloud, scan.labels, scan.map_from_sensor, 0.1 * scans);
      ++scans;
    }
    std::vector<float> err;
    std::size_t cells = 0, covered = 0, blocked = 0, blocked_seen = 0, blocked_found = 0,
                map_blocked = 0, false_blocked = 0;
    for (int row = 0; row < map.rows(); ++row)
      for (int col = 0; col < map.cols(); ++col) {
        const Eigen::Vector2d c = map.cellCentre(col, row);
        const double dx = std::max({0.0, path_x0 - c.x(), c.x() - path_x1});
        if (std::hypot(dx, c.y() - path_y) > kReach) continue;
        const float truth = field->heightAt(c.x(), c.y());
        if (std::isnan(truth)) continue;
        ++cells;
        const long i = map.storageIndex(col, row);
        const float e = map.layer(MapLayer::Elevation)[i];
        bool drivable = true;
        sim::classifySurface(sim::surfaceAt(*field, c.x(), c.y()), robot.limits, drivable);
        const bool is_blocked = map.layer(MapLayer::Cost)[i] == 1.f;
        if (!std::isnan(e)) {
          ++covered;
          err.push_back(std::abs(e - truth));
        }
        if (!drivable) {
          ++blocked;
          blocked_seen += !std::isnan(map.layer(MapLayer::LastSeen)[i]);
          blocked_found += is_blocked;
        }
        if (is_blocked) {
          ++map_blocked;
          false_blocked += drivable;
        }
      }
    state.counters["scans"] = scans;
    state.counters["placements_too_steep"] = skipped;
    state.counters["elev_err_median_m"] = test::quantile(err, 0.5);
    state.counters["elev_err_p95_m"] = test::quantile(err, 0.95);
    state.counters["coverage"] = static_cast<double>(covered) / std::max<std::size_t>(1, cells);
    state.counters["blocked_cells_true"] = static_cast<double>(blocked);
    state.counters["blocked_found"] =
        static_cast<double>(blocked_found) / std::max<std::size_t>(1, blocked);
    state.counters["blocked_found_of_seen"] =
        static_cast<double>(blocked_found) / std::max<std::size_t>(1, blocked_seen);
    state.counters["blocked_cells_map"] = static_cast<double>(map_blocked);
    state.counters["false_blocked_share"] =
        static_cast<double>(false_blocked) / std::max<std::size_t>(1, map_blocked);
  }
}
BENCHMARK(BM_MapMarsYardAccuracy)
    ->ArgNames({"segmented", "rover_limits"})
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace
