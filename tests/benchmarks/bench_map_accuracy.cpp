// TraversabilityMap accuracy on a simulated drive (issue 27, docs/MAP.md): the lidar64 driven along
// the Street scene's road, x = -30 .. 30 m every 2 m (31 scans, poses exact), with the ground
// labels of the scene's truth (the map alone) or of GroundSegmenter (the whole chain). Counters:
// elevation error against the scene's exact heights (median, p95), coverage and obstacle scores
// over the cells within 30 m of the path. Run once: --benchmark_filter=Accuracy
#include <pcl_terrain/ground/ground_segmenter.h>
#include <pcl_terrain/ground/traversability_map.h>
#include <pcl_terrain/sim/primitive.h>

#include "ground/ground_scenes.h"
#include "ground/map_drive.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

using namespace pcl_terrain;

namespace {

// Inside a vegetation scatter's footprint (bushes, canopies): neither a true nor a false obstacle.
bool underVegetation(const sim::Scene& scene, double x, double y) {
  for (const sim::Primitive& p : scene.primitives) {
    if (p.shape != sim::Shape::Scatter) continue;
    const double u = (x - p.centre.x()) / p.size.x(), v = (y - p.centre.y()) / p.size.y();
    if (u * u + v * v <= 1.0) return true;
  }
  return false;
}

void BM_MapDriveAccuracy(benchmark::State& state) {
  const bool segmented = state.range(0) != 0;
  const sim::Scene scene = test::makeGroundScene(test::GroundScene::Street, 7);
  for (auto _ : state) {
    TraversabilityMapSettings s;
    s.min_x = -70.0;
    s.max_x = 70.0;
    s.min_y = -40.0;
    s.max_y = 40.0;
    TraversabilityMap map(s);
    GroundSegmentationSettings gs;
    gs.mount.height = 1.73;
    gs.use_priors = true;
    GroundSegmenter seg(gs);
    for (int k = 0; k <= 30; ++k) {
      const sim::RobotPose pose{-30.f + 2.f * k, 0.f, 0.f, 0.f};
      test::DriveScan scan = test::renderAt(scene, test::lidar64(1984), pose, 1.73, 7 + k);
      if (segmented) scan.labels = test::segmentedLabels(seg, scan.cloud);
      map.integrate(scan.cloud, scan.labels, scan.map_from_sensor, 0.1 * k);
    }
    std::vector<float> err;
    std::size_t street_cells = 0, street_covered = 0;  // between the building fronts, |y| < 13 m
    std::size_t free_cells = 0, covered = 0, true_obst = 0, seen_obst = 0, found = 0;
    std::size_t map_obst = 0, false_obst = 0;
    for (int row = 0; row < map.rows(); ++row)
      for (int col = 0; col < map.cols(); ++col) {
        const Eigen::Vector2d c = map.cellCentre(col, row);
        // Within 30 m of the path (the segment y = 0, x in [-30, 30]).
        const double dx = std::max(0.0, std::abs(c.x()) - 30.0);
        if (std::hypot(dx, c.y()) > 30.0) continue;
        const float fx = static_cast<float>(c.x()), fy = static_cast<float>(c.y());
        const float ground = test::truthGround(scene, fx, fy);
        const float obstacle = test::truthObstacle(scene, fx, fy);
        const bool veg = underVegetation(scene, c.x(), c.y());
        const long i = map.storageIndex(col, row);
        const float e = map.layer(MapLayer::Elevation)[i];
        const bool is_obst =
            map.layer(MapLayer::Cost)[i] == 1.f && map.layer(MapLayer::ObstacleEvidence)[i] > 0.f;
        const bool true_o = !std::isnan(obstacle) && obstacle >= s.obstacle_height;
        if (!true_o && !veg) {
          ++free_cells;
          const bool street = std::abs(c.y()) < 13.0;
          street_cells += street;
          if (!std::isnan(e)) {
            ++covered;
            street_covered += street;
            err.push_back(std::abs(e - ground));
          }
        }
        if (true_o) {
          ++true_obst;
          seen_obst += !std::isnan(map.layer(MapLayer::LastSeen)[i]);
          found += is_obst;
        }
        if (is_obst && !veg) {
          ++map_obst;
          // False: no true obstacle in the cell nor its 8 neighbours (edges are shared).
          bool near = false;
          for (int dr = -1; dr <= 1 && !near; ++dr)
            for (int dc = -1; dc <= 1 && !near; ++dc) {
              const float o =
                  test::truthObstacle(scene, fx + dc * s.resolution, fy + dr * s.resolution);
              near = !std::isnan(o) && o >= s.obstacle_height;
            }
          false_obst += !near;
        }
      }
    state.counters["elev_err_median_m"] = test::quantile(err, 0.5);
    state.counters["elev_err_p95_m"] = test::quantile(err, 0.95);
    state.counters["coverage"] =
        static_cast<double>(covered) / std::max<std::size_t>(1, free_cells);
    state.counters["coverage_street"] =
        static_cast<double>(street_covered) / std::max<std::size_t>(1, street_cells);
    state.counters["obstacle_cells_true"] = static_cast<double>(true_obst);
    state.counters["obstacle_found"] =
        static_cast<double>(found) / std::max<std::size_t>(1, true_obst);
    state.counters["obstacle_found_of_seen"] =
        static_cast<double>(found) / std::max<std::size_t>(1, seen_obst);
    state.counters["obstacle_cells_map"] = static_cast<double>(map_obst);
    state.counters["false_obstacle_share"] =
        static_cast<double>(false_obst) / std::max<std::size_t>(1, map_obst);
  }
}
BENCHMARK(BM_MapDriveAccuracy)
    ->ArgName("segmented")
    ->Arg(0)
    ->Arg(1)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace
