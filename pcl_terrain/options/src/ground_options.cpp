#include <pcl_terrain/options/ground_options.h>

#include <pcl_terrain/options/keyword_options.h>
#include <pcl_terrain/options/terrain_options.h>
#include <pcl_terrain/common/angles.h>

#include <CLI/CLI.hpp>

#include <Eigen/Geometry>

#include <stdexcept>

namespace pcl_terrain::options {

namespace {
// A camera's optical frame (x right, y down, z forward) seen from the REP-103 sensor frame.
SensorMount cameraMount(const SensorMount& mount) {
  Eigen::Matrix3d sensor_from_optical;
  sensor_from_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d t = mount.robotFromSensor();
  t.linear() = t.linear() * sensor_from_optical;
  return SensorMount::fromTransform(t);
}
}  // namespace

void addGroundOptions(CLI::App& app, GroundOptions& o) {
  addMountOptions(app, o.mount);
  app.add_option("--preset", o.preset,
                 "Defaults for the kind of data: lidar (a spinning LiDAR on a vehicle), survey "
                 "(georeferenced "
                 "airborne/mapping clouds: levelled, height searched, uniform 5 m cells, range to "
                 "the cloud's extent, points relabelled by a 5 m grid of ground heights), "
                 "indoor (room scans, RGB-D: 0.5 m cells, 20 m, height searched)")
      ->capture_default_str()
      ->check(CLI::IsMember(enumNames<GroundPreset>()));
  app.add_option("--attitude", o.attitude,
                 "auto: level the scan by the ground around the sensor unless --sensor-pitch or "
                 "--sensor-roll is "
                 "given; mount: trust the mount's pitch and roll; scan: estimate it from the scan "
                 "in any case")
      ->capture_default_str();
  app.add_flag("--estimate-height", o.estimate_height,
               "Search the ground's height under the sensor instead of expecting it at "
               "--sensor-height (+-1.6 m)");
  app.add_flag("--camera-frame", o.camera_frame,
               "Inputs are in a camera's optical frame: x right, y down, z forward");
  app.add_option("--min-range", o.min_range,
                 "Points horizontally nearer to the sensor never vote (vehicle body; no-returns at "
                 "the origin never do) [m] (lidar: " +
                     std::to_string(GroundSegmentationSettings().zones.min_range).substr(0, 4) +
                     ")");
  app.add_option("--max-range", o.max_range,
                 "Points farther never vote and are non-ground [m] (lidar: 80)");
  app.add_option("--cell-size", o.cell_size,
                 "Cells near the sensor are this long and wide [m] (lidar: 2)");
  app.add_option("--cell-growth", o.cell_growth,
                 "Cells widen to this fraction of their range [fraction] (lidar: 0.1)");
  app.add_option("--max-step", o.max_step, "Largest passable step between cells [m] (0.2)");
  app.add_option("--max-incline", o.max_incline_deg, "Largest passable incline [deg] (35)");
  app.add_option("--kernel", o.kernel, kernelOptionHelp())->capture_default_str();
}

GroundSegmentationSettings GroundOptions::toSettings(const CLI::App& app) const {
  GroundSegmentationSettings s = GroundSegmentationSettings::preset(preset);
  const bool attitude_given = app.count("--sensor-pitch") > 0 || app.count("--sensor-roll") > 0;
  if (attitude != "auto" && attitude != "mount" && attitude != "scan")
    throw std::invalid_argument("--attitude: '" + attitude + "' is not auto, mount or scan");
  if (attitude == "mount" || (attitude == "auto" && attitude_given))
    s.seed.estimate_attitude = false;
  if (attitude == "scan") s.seed.estimate_attitude = true;
  s.mount = mount.toMount();
  if (camera_frame) s.mount = cameraMount(s.mount);
  if (estimate_height) s.seed.estimate_height = true;
  if (min_range) s.zones.min_range = *min_range;
  if (max_range) s.zones.max_range = *max_range;
  if (cell_size) s.zones.cell_size = *cell_size;
  if (cell_growth) s.zones.growth = *cell_growth;
  if (max_step) s.decision.limits.max_step = *max_step;
  if (max_incline_deg) s.decision.limits.max_incline = deg2rad(*max_incline_deg);
  s.vote.kernel = parseKernelOption(kernel);
  if (max_range || cell_size) s.zones.fit_to_cloud = false;  // the user's layout, not the cloud's
  s.validate();  // the library's one check, naming the field
  return s;
}

GroundSegmentationSettings groundSettingsFromKeywords(
    const std::vector<std::pair<std::string, std::string>>& keywords) {
  CLI::App app;
  GroundOptions options;
  addGroundOptions(app, options);
  parseKeywords(app, keywords);
  return options.toSettings(app);
}

}  // namespace pcl_terrain::options
