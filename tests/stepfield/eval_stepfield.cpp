// Table I and grid-recovery evaluation of the stepfield pipeline on simulated SR-3000-class
// frames of random stepfields (tests/stepfield/stepfield_scene.h). Prints one Table I row per
// frame ("set"), the sum, the grid-recovery rate and the time per stage.
//   eval_stepfield [frames=40] [seed=1] [attitude_error_deg=0.2] [noise=0.005] [pcd_dir]
// With pcd_dir, each raw frame (organised, sensor frame) is also written there as set_NNN.pcd
// with the robot level (sensor pitch 45 deg, roll 0, 0.75 m up) for trying pcl_terrain_stepfield.
#include "stepfield_scene.h"
#include "table1_report.h"

#include <pcl_terrain/stepfield/block_terrain_model.h>
#include <pcl_terrain/stepfield/grid_radon_segmenter.h>
#include <pcl_terrain/stepfield/height_levels.h>
#include <pcl_terrain/common/range_image_preprocessor.h>

#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>

using namespace pcl_terrain;
using namespace pcl_terrain::stepfield_test;

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 40;
  const std::uint32_t seed = argc > 2 ? static_cast<std::uint32_t>(std::atoi(argv[2])) : 1u;
  const double att_err = (argc > 3 ? std::atof(argv[3]) : 0.2) * M_PI / 180.0;
  const double noise = argc > 4 ? std::atof(argv[4]) : 0.005;
  const std::string pcd_dir = argc > 5 ? argv[5] : "";
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  constexpr double kDeg = M_PI / 180.0;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  // Attitude errors from their own stream, so every setting sees the same scenes.
  std::mt19937 att_rng(static_cast<std::uint32_t>(seed) + 17u);
  const HeightLevels levels;
  LevelScore total;
  int recovered = 0, found = 0;
  double t_pre = 0, t_seg = 0, t_blk = 0;
  table1::printHeader();
  for (int f = 0; f < frames; ++f) {
    const double theta = u01(rng) * 0.5 * M_PI, ox = u01(rng) * 0.09, oy = u01(rng) * 0.09;
    const Scene scene = onePatchScene(GridPose{theta, ox, oy, 0.09}, seed * 1000 + f);
    const Patch& patch = scene.patches[0];
    SensorSetup ss;
    ss.noise_sigma = noise;
    // Robot attitude on the field: a few degrees of pitch and roll, measured with an error.
    double robot_pitch = (u01(rng) - 0.5) * 10.0, robot_roll = (u01(rng) - 0.5) * 10.0;
    if (!pcd_dir.empty()) robot_pitch = robot_roll = 0.0;
    ss.pitch_deg = 45.0 + robot_pitch;
    ss.roll_deg = robot_roll;
    auto raw = renderSensorView(scene, ss, seed * 7919 + f).makeShared();
    if (!pcd_dir.empty()) {
      char name[64];
      std::snprintf(name, sizeof name, "/set_%03d.pcd", f + 1);
      pcl::io::savePCDFileBinary(pcd_dir + name, *raw);
      std::printf("wrote %s%s: theta %.2f deg, offsets %.1f %.1f mm\n", pcd_dir.c_str(), name,
                  patch.grid.theta / kDeg, patch.grid.offset_x * 1000, patch.grid.offset_y * 1000);
    }

    const auto t0 = std::chrono::steady_clock::now();
    RangeImagePreprocessor<pcl::PointXYZ> pre;
    pre.setInputCloud(raw);
    SensorMount mount;
    mount.height = ss.sensor_height;
    mount.roll = ss.roll_deg * kDeg + att_err * gauss(att_rng);
    mount.pitch = ss.pitch_deg * kDeg + att_err * gauss(att_rng);
    pre.setSensorMount(mount);  // robot frame: ground at z = 0
    auto level = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    pre.filter(*level);
    const auto t1 = std::chrono::steady_clock::now();
    GridRadonSegmenter<pcl::PointXYZ> seg;
    seg.setInputCloud(level);
    std::vector<pcl::PointIndices> regions;
    const bool ok = seg.segment(regions);
    const auto t2 = std::chrono::steady_clock::now();
    std::vector<Block> blocks;
    BlockTerrainModel model;
    for (std::size_t g = 0; ok && g < seg.getGrids().size(); ++g)
      model.compute(seg.getHeightfield(), seg.getGrids()[g].pose, &seg.getCellLabels(), int(g),
                    blocks);
    const auto t3 = std::chrono::steady_clock::now();
    t_pre += std::chrono::duration<double, std::milli>(t1 - t0).count();
    t_seg += std::chrono::duration<double, std::milli>(t2 - t1).count();
    t_blk += std::chrono::duration<double, std::milli>(t3 - t2).count();

    double theta_err = NAN, off_err = NAN;
    if (ok) {
      ++found;
      // Compare where the data is: the centroid of the levelled points.
      const Eigen::Vector2d c = table1::dataCentroid(*level);
      const GridPoseError e = compareGrids(seg.getGrids()[0].pose, patch.grid, c);
      theta_err = e.theta / kDeg;
      off_err = e.offset * 1000.0;
      recovered += e.theta <= 1.0 * kDeg && e.offset <= 0.006;
    }
    std::vector<double> est, truth;
    for (const Block& b : blocks) {
      est.push_back(b.height);
      truth.push_back(scene.heightAt(b.centre.x(), b.centre.y()));
    }
    const LevelScore s = scoreLevels(levels, est, truth);
    total += s;
    table1::printRow(f + 1, s, theta_err, off_err);
  }
  table1::printSummary(total, found, recovered, frames);
  std::printf(
      "time per frame [ms]: preprocess %.2f, heightfield+edges+radon+regions %.2f, blocks %.2f, "
      "total %.2f\n",
      t_pre / frames, t_seg / frames, t_blk / frames, (t_pre + t_seg + t_blk) / frames);
  return 0;
}
