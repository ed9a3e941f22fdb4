#pragma once
// One input file through the stepfield pipeline: load, then BlockTerrainExtractor (level,
// preprocess, segment, blocks).
#include <pcl_terrain/common/status.h>
#include <pcl_terrain/stepfield/block_terrain_extractor.h>
#include <pcl_terrain/stepfield/height_levels.h>

#include <nlohmann/json.hpp>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace pcl_terrain::apps {

/// Settings shared by every file of a run (units as in the option help): the extraction settings
/// (a base, so the options bind to its fields directly), the levels and whether to keep the maps.
struct StepfieldJob : BlockExtractionSettings {
  HeightLevels levels;
  bool keep_maps = false;  // keep heightfield, edges and accumulator for --png
};

/// What one file gave; status Ok, InsufficientData (well-formed, no grid; error says why) or Error.
struct StepfieldOutcome {
  std::string file, error;
  Status status = Status::Error;
  std::size_t points = 0;
  bool organised = false;
  std::vector<GridHypothesis> grids;
  std::vector<Block> blocks;
  double ms = 0.0;
  // With keep_maps: what the pictures are drawn from (null when the pipeline stopped before them).
  std::shared_ptr<const Heightfield> heightfield;
  std::shared_ptr<const EdgeImage> edges;
  GridRadonTransform::ConstPtr transform;
  std::vector<std::string> pngs;         // written pictures, in view order
  std::map<std::string, double> png_ms;  // [ms] per view, drawing and writing
};

/// Loads one file and extracts its blocks; never throws.
StepfieldOutcome runStepfield(const std::string& file, const StepfieldJob& job);
/// The stepfield/1 record of an outcome into `record` (which holds the schema).
void fillJson(nlohmann::json& record, const StepfieldOutcome& o, const StepfieldJob& job);
/// One readable line.
std::string toLine(const StepfieldOutcome& o, const StepfieldJob& job);

}  // namespace pcl_terrain::apps
