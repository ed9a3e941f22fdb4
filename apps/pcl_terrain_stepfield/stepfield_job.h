#pragma once
// One input file through the stepfield pipeline: load, then BlockTerrainExtractor (level,
// preprocess, segment, blocks).
#include <pcl_terrain/common/status.h>
#include <pcl_terrain/stepfield/block_terrain_extractor.h>
#include <pcl_terrain/stepfield/height_levels.h>
#include <pcl_terrain/stepfield/stepfield_record.h>

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

namespace pcl_terrain::apps {

/// Settings shared by every file of a run (units as in the option help): the extraction settings
/// (a base, so the options bind to its fields directly), the levels and whether to keep the maps.
struct StepfieldJob : BlockExtractionSettings {
  HeightLevels levels;
  bool keep_maps = false;  // keep heightfield, edges and accumulator for --png
};

/// What one file gave: the extraction (status Ok, InsufficientData (well-formed, no grid; reason
/// says why) or Error, with the maps when keep_maps), the frame's counts and the pictures written.
struct StepfieldOutcome {
  std::string file;
  BlockExtraction extraction;
  StepfieldFrameInfo frame;
  std::vector<std::string> pngs;         // written pictures, in view order
  std::map<std::string, double> png_ms;  // [ms] per view, drawing and writing
  /// The outcome failed: `why` is the record's error.
  void fail(std::string why) {
    extraction.status = Status::Error;
    extraction.reason = std::move(why);
  }
  bool failed() const { return extraction.status == Status::Error; }
};

/// Loads one file and extracts its blocks; never throws.
StepfieldOutcome runStepfield(const std::string& file, const StepfieldJob& job);
/// The stepfield/1 record of an outcome (the library's), with the pictures written.
nlohmann::json toRecord(const StepfieldOutcome& o, const StepfieldJob& job);
/// One readable line.
std::string toLine(const StepfieldOutcome& o, const StepfieldJob& job);

}  // namespace pcl_terrain::apps
