#pragma once
// pcl_terrain_ground --map DIR: the inputs as one drive fused into a TraversabilityMap (poses from
// a KITTI or TUM file, or the one scan's levelled frame), written as GeoTIFF, map_server PGM/YAML,
// a PCD of cells and a picture.
#include "ground_job.h"

#include <pcl_terrain/apps/tool_shell.h>
#include <pcl_terrain/ground/traversability_map_settings.h>

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace pcl_terrain::apps {

/// The --map options as given.
struct MapOptions {
  std::string dir;                    // empty: no map
  std::string poses;                  // pose file; empty: the levelled frame of each scan
  std::string pose_format = "kitti";  // kitti | tum
  std::string calibration;            // vehicle_from_sensor file; empty: identity
  double resolution = 0.2;            // [m]
  double size = 0.0;                  // rolling window side [m]; 0: a fixed extent
  std::string extent;                 // "MINX,MINY,MAXX,MAXY" [m]; empty: the path's box + margin
  double margin = 50.0;               // default extent around the path [m]
};

/// Adds --map, --poses, --pose-format, --calibration, --map-resolution, --map-size, --map-extent.
void addMapOptions(CLI::App& app, MapOptions& options);

/// Runs the whole drive (inputs in order, one segmentation carrying priors) into the map and writes
/// DIR/map.{tif,pgm,yaml,png} and DIR/map_cells.pcd. Prints one line (or record) per input and one
/// for the map. Returns the exit code: 2 for bad map options, 1 for a bad pose file (naming the
/// line) or a failed input or output, else 0. Each scan's own outputs (--labels, --split, --grid,
/// --classified, --dtm) are written as without --map, named by stems (one per file).
int runMap(const std::vector<std::string>& files, const std::vector<std::string>& stems,
           const GroundJob& job, const MapOptions& options, ToolShell& shell);

}  // namespace pcl_terrain::apps
