// Table I and grid recovery on the sim module's stepfield scene seen by its SR-3000 model
// (pcl_terrain/sim, public headers only): random grid angle and lateral offset per frame,
// robot poses drawn from the scene's pose range, sensor 0.75 m up pitched 40 deg down.
//   eval_sim_stepfield [frames=40] [seed=1] [attitude_error_deg=0] [noise_scale=1]
// attitude_error_deg: Gaussian error of the pitch and roll handed to the levelling;
// noise_scale multiplies the SR-3000 model's range noise. Environment: EVAL_VERBOSE=1 prints every
// misclassified block and frames without a grid; EVAL_BIAS=1 prints each frame's signed grid shift
// (x, y) [mm] against the truth; EVAL_EDGE_STAT=x|e|n|m finds edges on Max|Mean|Min|MidRange.
#include "table1_report.h"
#include <pcl_terrain/sim/scene_library.h>
#include <pcl_terrain/sim/simulator.h>
#include <pcl_terrain/stepfield/block_terrain_model.h>
#include <pcl_terrain/stepfield/grid_radon_segmenter.h>
#include <pcl_terrain/stepfield/height_levels.h>
#include <pcl_terrain/common/range_image_preprocessor.h>

#include <pcl/common/io.h>
#include <pcl/console/print.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <random>

using namespace pcl_terrain;

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 40;
  const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1u;
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  constexpr double kDeg = M_PI / 180.0;
  std::mt19937 rng(static_cast<std::uint32_t>(seed));
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double att_err = (argc > 3 ? std::atof(argv[3]) : 0.0) * M_PI / 180.0;
  const double noise_scale = argc > 4 ? std::atof(argv[4]) : 1.0;
  std::normal_distribution<double> gauss(0.0, 1.0);
  // Attitude errors from their own stream, so every setting sees the same scenes.
  std::mt19937 att_rng(static_cast<std::uint32_t>(seed) + 17u);
  sim::SensorModel sensor = sim::makeSensor("sr3000");
  sensor.noise_base *= noise_scale;
  sensor.noise_linear *= noise_scale;
  const sim::Simulator simulator(sensor);
  SensorMount mount;
  mount.height = 0.75;
  mount.pitch = 40.0 * kDeg;
  const HeightLevels levels;
  LevelScore total;
  int recovered = 0, found = 0;
  std::size_t off_field = 0, off_field_floor = 0;
  double t_total = 0;
  table1::printHeader();
  for (int f = 0; f < frames; ++f) {
    char angle[32], offset[32];
    std::snprintf(angle, sizeof angle, "%.3f", u01(rng) * 90.0);
    std::snprintf(offset, sizeof offset, "%.4f", u01(rng) * 0.09);
    const sim::Scene scene = sim::makeScene(
        "stepfield", {{"grid_angle", angle}, {"offset", offset}, {"distance", "0.3"}},
        seed * 1000 + f);
    const sim::RobotPose pose = sim::samplePose(scene.pose_range, seed, f);
    const sim::Snapshot snap = simulator.render(scene, mount, pose, seed * 7919 + f);
    const sim::Stepfield truth = sim::stepfieldInRobotFrame(scene.stepfields.at(0), pose);

    auto raw = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    pcl::copyPointCloud(snap.sensor_cloud, *raw);
    const auto t0 = std::chrono::steady_clock::now();
    RangeImagePreprocessor<pcl::PointXYZ> pre;
    pre.setInputCloud(raw);
    const double roll_error = att_err * gauss(att_rng);
    pre.setSensorMount(
        mount.tilted(att_err * gauss(att_rng), roll_error));  // robot frame, floor at z = 0
    auto level = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    pre.filter(*level);
    for (auto& p : *level) p.z -= truth.base_z;  // heights above the field's base
    GridRadonSegmenter<pcl::PointXYZ> seg;
    seg.setInputCloud(level);
    if (const char* st = std::getenv("EVAL_EDGE_STAT"))
      seg.setEdgeStatistic(st[0] == 'n'   ? CellStatistic::Min
                           : st[0] == 'm' ? CellStatistic::MidRange
                           : st[0] == 'e' ? CellStatistic::Mean
                                          : CellStatistic::Max);
    std::vector<pcl::PointIndices> regions;
    if (std::getenv("EVAL_VERBOSE")) pcl::console::setVerbosityLevel(pcl::console::L_ERROR);
    const bool ok = seg.segment(regions);
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    std::vector<Block> blocks;
    BlockTerrainModel model;
    for (std::size_t g = 0; ok && g < seg.getGrids().size(); ++g)
      model.compute(seg.getHeightfield(), seg.getGrids()[g].pose, &seg.getCellLabels(), int(g),
                    blocks);
    t_total +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

    // The sim's grid: local x = R(-yaw)(p - origin) has lines at whole cells.
    GridPose tg;
    tg.theta = truth.yaw;
    tg.cell = truth.cell;
    const Eigen::Vector2d o =
        GridPose{truth.yaw, 0, 0, truth.cell}.toGrid(truth.origin.cast<double>());
    tg.offset_x = o.x();
    tg.offset_y = o.y();
    if (!ok && std::getenv("EVAL_VERBOSE")) {
      int n = 0, on = 0;
      for (const auto& p : *level)
        if (std::isfinite(p.x)) {
          ++n;
          on += truth.cellAt(p.x, p.y).has_value();
        }
      std::printf("  frame %d: %d valid points, %d on the field, pose %.2f %.2f yaw %.1f deg\n",
                  f + 1, n, on, pose.x, pose.y, pose.yaw / kDeg);
    }
    double theta_err = NAN, off_err = NAN;
    if (ok) {
      ++found;
      // Compare where the data is: the centroid of the levelled points.
      const Eigen::Vector2d c = table1::dataCentroid(*level);
      const GridPoseError e = compareGrids(seg.getGrids()[0].pose, tg, c);
      if (std::getenv("EVAL_BIAS")) {
        // Signed shift of the found lines from the true ones near c, as an (x, y) translation.
        GridPose fg = seg.getGrids()[0].pose;
        double best = 1e9;
        Eigen::Vector2d shift(0, 0);
        for (int q = 0; q < 4; ++q) {
          const GridPose t = GridPose{tg.theta + q * 0.5 * M_PI, tg.offset_x, tg.offset_y, tg.cell};
          GridPose tq = t;  // re-express truth at angle theta + q*90 with the same lines
          for (int k = 0; k < q; ++k) {
            const double ox = tq.offset_x;
            tq.offset_x = tq.offset_y;
            tq.offset_y = -ox;
          }
          tq.theta = tg.theta + q * 0.5 * M_PI;
          const GridPose a = fg.shiftedOrigin(c), b = tq.shiftedOrigin(c);
          const double dth = std::remainder(a.theta - b.theta, 2 * M_PI);
          if (std::abs(dth) > 0.1) continue;
          auto sw = [&](double d) { return std::remainder(d, a.cell); };
          const double du = sw(a.offset_x - b.offset_x), dv = sw(a.offset_y - b.offset_y);
          if (std::abs(dth) < best) {
            best = std::abs(dth);
            shift = a.fromGrid({du, dv});
          }
        }
        std::printf("  shift %.1f %.1f mm\n", shift.x() * 1000, shift.y() * 1000);
      }
      theta_err = e.theta / kDeg;
      off_err = e.offset * 1000.0;
      recovered += e.theta <= 1.0 * kDeg && e.offset <= 0.006;
    }
    // Table I scores actual stepfield blocks: blocks centred off the field (on the floor around
    // it) are counted apart, with how many of them were measured at floor height (< 25 mm).
    std::vector<double> est, tru;
    std::vector<Block> on_field;
    for (const Block& b : blocks) {
      const auto cell =
          truth.cellAt(static_cast<float>(b.centre.x()), static_cast<float>(b.centre.y()));
      if (!cell) {
        ++off_field;
        off_field_floor += std::abs(b.height) < 0.025;
        continue;
      }
      on_field.push_back(b);
      est.push_back(b.height);
      tru.push_back(truth.height(cell->first, cell->second));
    }
    blocks = on_field;
    if (std::getenv("EVAL_VERBOSE"))
      for (std::size_t k = 0; k < est.size(); ++k)
        if (levels.classify(est[k]) != levels.classify(tru[k])) {
          std::printf("  miss: block at %.3f %.3f est %.3f truth %.3f spread %.3f support %zu\n",
                      blocks[k].centre.x(), blocks[k].centre.y(), est[k], tru[k], blocks[k].spread,
                      blocks[k].support);
          const GridPose& gp = seg.getGrids()[blocks[k].grid].pose;
          std::vector<float> zs;
          for (const auto& p : *level)
            if (std::isfinite(p.x)) {
              const Eigen::Vector2i ab = gp.cellOf({p.x, p.y});
              if (ab.x() == blocks[k].a && ab.y() == blocks[k].b) zs.push_back(p.z);
            }
          std::sort(zs.begin(), zs.end());
          if (!zs.empty())
            std::printf("    %zu pts z q10 %.3f q50 %.3f q90 %.3f\n", zs.size(), zs[zs.size() / 10],
                        zs[zs.size() / 2], zs[zs.size() * 9 / 10]);
          const auto c = truth.cellAt(float(blocks[k].centre.x()), float(blocks[k].centre.y()));
          if (c)
            std::printf(
                "    true neighbours: %.2f %.2f %.2f %.2f\n", truth.height(c->first - 1, c->second),
                truth.height(c->first + 1, c->second), truth.height(c->first, c->second - 1),
                truth.height(c->first, c->second + 1));
        }
    const LevelScore s = scoreLevels(levels, est, tru);
    total += s;
    table1::printRow(f + 1, s, theta_err, off_err);
  }
  table1::printSummary(total, found, recovered, frames);
  std::printf("blocks off the field (floor, not in Table I): %zu, of which at floor height: %zu\n",
              off_field, off_field_floor);
  std::printf("pipeline time per frame (preprocess..blocks) %.2f ms\n", t_total / frames);
  return 0;
}
