#pragma once
// One input file through the stepfield pipeline: load, level, preprocess, segment, blocks.
#include <pcl_terrain/stepfield/block_terrain_model.h>
#include <pcl_terrain/stepfield/grid_radon_segmenter.h>
#include <pcl_terrain/stepfield/height_levels.h>
#include <pcl_terrain/stepfield/range_image_preprocessor.h>

#include <nlohmann/json.hpp>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace pcl_terrain::apps {

/// Settings shared by every file of a run (units as in the option help).
struct StepfieldJob {
  double sensor_height = 0.0;              // [m] added to z after levelling
  double pitch = 0.0, roll = 0.0;          // [rad] sensor attitude, pitch positive looking down
  bool preprocess = true;                  // mask / mixed pixels / smoothing on organised clouds
  std::vector<PixelRect> masks;
  int smoothing = 3;                       // [px]
  double heightfield_cell = 0.006, grid_cell = 0.09, theta_step = M_PI / 180.0;  // [m, m, rad]
  double edge_threshold = 0.025;           // [m]
  int max_grids = 3;
  std::size_t min_block_support = 40;      // heightfield cells
  double max_spread = 0.03;                // [m]
  HeightLevels levels;
  bool keep_maps = false;                  // keep heightfield, edges and accumulator for --png
};

/// What one file gave; status "ok", "no_grid" (well-formed, empty) or "error".
struct StepfieldOutcome {
  std::string file, status, error;
  std::size_t points = 0;
  bool organised = false;
  std::vector<GridHypothesis> grids;
  std::vector<Block> blocks;
  double ms = 0.0;
  // With keep_maps: what the pictures are drawn from (null when the pipeline stopped before them).
  std::shared_ptr<const Heightfield> heightfield;
  std::shared_ptr<const EdgeImage> edges;
  GridRadonTransform::ConstPtr transform;
  std::vector<std::string> pngs;           // written pictures, in view order
  std::map<std::string, double> png_ms;    // [ms] per view, drawing and writing
};

StepfieldOutcome runStepfield(const std::string& file, const StepfieldJob& job);
nlohmann::json toJson(const StepfieldOutcome& o, const StepfieldJob& job);
std::string toLine(const StepfieldOutcome& o, const StepfieldJob& job);

}  // namespace pcl_terrain::apps
