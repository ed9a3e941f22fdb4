#include "map_output.h"

#include "dtm_writer.h"
#include "ground_format.h"
#include "map_png.h"

#include <pcl_terrain/apps/printable_text.h>
#include <pcl_terrain/apps/file_job.h>
#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/common/geotiff_writer.h>
#include <pcl_terrain/common/number_text.h>
#include <pcl_terrain/common/pose_file.h>
#include <pcl_terrain/ground/map_writers.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace pcl_terrain::apps {

void addMapOptions(CLI::App& app, MapOptions& o) {
  app.add_option(
         "--map", o.dir,
         std::string("Fuse the inputs (one drive, in input order, as --sequence; each scan's "
                     "--labels/--split/--grid still written) into a traversability map and write "
                     "DIR/map.pgm + map.yaml (ROS map_server), DIR/map_cells.pcd") +
             (io::geoTiffWriterAvailable() ? ", DIR/map.tif (one band per layer)"
                                           : " (no GDAL in this build: no map.tif)") +
             (mapPngAvailable() ? ", DIR/map.png" : " (no viz module: no map.png)"))
      ->type_name("DIR");
  app.add_option("--poses", o.poses,
                 "With --map: one pose per input (map_from_vehicle); without, each scan is put in "
                 "its levelled frame (the ground under the sensor at z = 0), and a georeferenced "
                 "survey tile in its own coordinates, extent and CRS")
      ->type_name("FILE");
  app.add_option("--pose-format", o.pose_format,
                 "Pose file format: kitti (12 numbers a line, 3x4 row-major) or tum "
                 "(t x y z qx qy qz qw)")
      ->check(CLI::IsMember({"kitti", "tum"}))
      ->capture_default_str();
  app.add_option(
         "--calibration", o.calibration,
         "vehicle_from_sensor: a 3x4 or 4x4 matrix file, or KITTI's calib.txt (its Tr line); "
         "default: identity")
      ->type_name("FILE");
  app.add_option("--map-resolution", o.resolution, "Map cell side [m]")->capture_default_str();
  app.add_option("--map-size", o.size,
                 "Side of a square window that rolls with the robot [m] (cells it leaves are "
                 "forgotten); default: a fixed extent")
      ->type_name("M");
  app.add_option("--map-extent", o.extent,
                 "Fixed map extent in the map frame [m]; default: the path's bounding box grown by "
                 "50 m")
      ->type_name("MINX,MINY,MAXX,MAXY");
}

namespace {

bool parseExtent(const std::string& text, double v[4]) {
  std::stringstream in(text);
  std::string part;
  int k = 0;
  while (std::getline(in, part, ',')) {
    const auto value = parseFiniteNumber(part);
    if (!value || k >= 4) return false;
    v[k++] = *value;
  }
  return k == 4;
}

// Settings from the options and the path (for the default extent); throws std::invalid_argument.
TraversabilityMapSettings mapSettings(const MapOptions& o,
                                      const std::vector<Eigen::Isometry3d>& poses) {
  TraversabilityMapSettings s;
  s.resolution = o.resolution;
  if (o.size > 0.0 && !o.extent.empty())
    throw std::invalid_argument("--map-size and --map-extent exclude each other");
  if (o.size != 0.0) {
    s.rolling = true;
    s.window_size = o.size;
  } else if (!o.extent.empty()) {
    double v[4];
    if (!parseExtent(o.extent, v))
      throw std::invalid_argument("--map-extent wants MINX,MINY,MAXX,MAXY in metres, not '" +
                                  o.extent + "'");
    s.min_x = v[0];
    s.min_y = v[1];
    s.max_x = v[2];
    s.max_y = v[3];
  } else {
    Eigen::Vector2d lo(0, 0), hi(0, 0);
    for (std::size_t k = 0; k < poses.size(); ++k) {
      const Eigen::Vector2d p = poses[k].translation().head<2>();
      lo = k ? lo.cwiseMin(p) : p;
      hi = k ? hi.cwiseMax(p) : p;
    }
    s.min_x = lo.x() - o.margin;
    s.min_y = lo.y() - o.margin;
    s.max_x = hi.x() + o.margin;
    s.max_y = hi.y() + o.margin;
  }
  s.validate();
  return s;
}

// A survey tile's map: its bounding box in its own coordinates (the re-centred cloud plus the
// loader's offset, in double), snapped outwards to whole cells, every point in range of the
// "sensor" (the offset's origin: survey data has no sensor position).
TraversabilityMapSettings surveyTileSettings(const MapOptions& o,
                                             const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                             const Eigen::Vector3d& offset) {
  TraversabilityMapSettings s;
  s.resolution = o.resolution;
  Eigen::Vector2d lo(std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  double reach = 0.0;
  for (const pcl::PointXYZ& p : cloud) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    const Eigen::Vector2d w = Eigen::Vector2d(p.x, p.y) + offset.head<2>();
    lo = lo.cwiseMin(w);
    hi = hi.cwiseMax(w);
    reach = std::max(reach, static_cast<double>(p.getVector3fMap().norm()));
  }
  s.min_x = std::floor(lo.x() / s.resolution) * s.resolution;
  s.min_y = std::floor(lo.y() / s.resolution) * s.resolution;
  s.max_x = std::max(std::ceil(hi.x() / s.resolution), std::floor(lo.x() / s.resolution) + 1) *
            s.resolution;
  s.max_y = std::max(std::ceil(hi.y() / s.resolution), std::floor(lo.y() / s.resolution) + 1) *
            s.resolution;
  s.min_range = 0.0;
  s.max_range = reach + 1.0;
  s.validate();
  return s;
}

// map_from_sensor per input from the pose file, or an empty list (levelled frames).
bool loadPoses(const MapOptions& o, std::size_t scans, std::vector<Eigen::Isometry3d>& out,
               std::vector<double>& times, std::string& error) {
  if (o.poses.empty()) return true;
  io::Trajectory trajectory;
  Eigen::Isometry3d calibration = Eigen::Isometry3d::Identity();
  if (!io::readPoseFile(o.poses, io::parsePoseFormat(o.pose_format), trajectory, error) ||
      !io::requirePoses(trajectory, scans, o.poses, error))
    return false;
  if (!o.calibration.empty() && !io::readCalibration(o.calibration, calibration, error))
    return false;
  out = io::sensorPoses(trajectory, calibration);
  times = trajectory.times;
  return true;
}

bool writeOutputs(const TraversabilityMap& map, const std::string& dir, const std::string& crs,
                  std::vector<std::string>& written, std::string& error) {
  const auto at = [&](const char* name) { return (std::filesystem::path(dir) / name).string(); };
  if (io::geoTiffWriterAvailable()) {
    if (!writeMapGeoTiff(map, at("map.tif"), crs, error)) return false;
    written.push_back(at("map.tif"));
  }
  if (!writeMapServer(map, at("map.pgm"), at("map.yaml"), OccupancyExport(), error)) return false;
  written.push_back(at("map.pgm"));
  written.push_back(at("map.yaml"));
  if (!writeMapCellsPcd(map, at("map_cells.pcd"), error)) return false;
  written.push_back(at("map_cells.pcd"));
  if (mapPngAvailable()) {
    if (!writeMapPng(map, at("map.png"), error)) return false;
    written.push_back(at("map.png"));
  }
  return true;
}

}  // namespace

int runMap(const std::vector<std::string>& files, const std::vector<std::string>& stems,
           const GroundJob& job, const MapOptions& o, ToolShell& shell) {
  std::vector<Eigen::Isometry3d> poses;
  std::vector<double> times;
  std::string error;
  try {
    if (!loadPoses(o, files.size(), poses, times, error)) {
      shell.reportFailure(o.poses, error);
      return 1;
    }
  } catch (const std::invalid_argument& e) {
    return shell.usageError(e.what());
  }
  std::unique_ptr<TraversabilityMap> map;
  try {
    map = std::make_unique<TraversabilityMap>(mapSettings(o, poses));
  } catch (const std::invalid_argument& e) {
    return shell.usageError(e.what());
  }
  GroundSegmentationSettings settings = job.settings;
  settings.use_priors = true;  // one drive
  HoughGroundSegmentation<pcl::PointXYZ> seg(settings);
  double map_ms = 0.0;
  std::string crs;  // a survey tile's, for map.tif
  bool georeferenced = false;
  for (std::size_t i = 0; i < files.size(); ++i) {
    GroundOutcome outcome;
    outcome.file = files[i];
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    Eigen::Vector3d offset;
    io::LasFile las;
    if (!io::loadCheckedCloud(files[i], *cloud, offset, error, las)) {
      outcome = failed(outcome, error);
    } else {
      seg.setInputCloud(cloud);
      pcl::Indices ground;
      seg.filter(ground);
      outcome.result = seg.getResult();
      outcome.result.origin_offset = offset;
      // Without poses, a georeferenced input (the loader re-centred its coordinates) is a survey
      // tile: mapped in its own coordinates and CRS, over its own extent unless one was given.
      if (poses.empty() && !offset.isZero() && !georeferenced) {
        georeferenced = true;
        crs = las.crs();
        if (o.extent.empty() && o.size == 0.0) {
          try {
            map = std::make_unique<TraversabilityMap>(surveyTileSettings(o, *cloud, offset));
          } catch (const std::invalid_argument& e) {  // e.g. a 1 cm map of a whole city
            shell.reportFailure(files[i], std::string("the survey tile's map: ") + e.what() +
                                              " (choose --map-resolution or --map-extent)");
            return 1;
          }
        }
      }
      if (outcome.result.status != Status::Error)
        writeScanOutputs(las, stems[i], job, *cloud, offset, ground, seg.getGrid(), outcome);
      if (outcome.result.status == Status::Ok) {
        const Eigen::Isometry3d pose = !poses.empty()  ? poses[i]
                                       : georeferenced ? Eigen::Isometry3d::Identity()
                                                       : levelledFromSensor(outcome.result);
        map_ms += map->integrate(*cloud, ground, outcome.result, pose,
                                 times.empty() ? double(i) : times[i])
                      .time_ms;
      }
    }
    if (outcome.result.status == Status::Error) {
      shell.reportFailure(files[i], outcome.result.error);
    } else if (shell.json()) {
      shell.emit(toJson(outcome));
    } else if (!shell.quiet()) {
      std::cout << printableLine(toLine(outcome)) << "\n";
    }
  }
  std::vector<std::string> written;
  if (!writeOutputs(*map, o.dir, crs, written, error)) {
    shell.reportFailure(o.dir, error);
    return 1;
  }
  if (shell.json()) {
    // The map's own record after the scans' (the text mode's "map:" line): what was built and
    // where it went, so a --json caller learns the files written without listing DIR.
    nlohmann::json record = shell.record();
    record["file"] = o.dir;
    record["status"] = "ok";
    record["map"] = {{"cols", map->cols()},
                     {"rows", map->rows()},
                     {"resolution_m", map->resolution()},
                     {"known_cells", map->knownCells()},
                     {"scans", map->path().size()}};
    record["outputs"] = written;
    record["time_ms"] = map_ms;
    shell.emit(record);
  } else {
    char line[256];
    std::snprintf(line, sizeof(line),
                  "map: %d x %d cells of %g m, %zu with ground, %zu scans [map %.1f ms in all]",
                  map->cols(), map->rows(), map->resolution(), map->knownCells(),
                  map->path().size(), map_ms);
    std::cout << line << "\n";
    for (const std::string& f : written) std::cout << "  wrote " << printableLine(f) << "\n";
  }
  return shell.exitCode();
}

}  // namespace pcl_terrain::apps
