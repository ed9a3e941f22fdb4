#pragma once
/// \file stepfield_record.h
/// \brief The JSON record of one frame's stepfield model ("stepfield/1"), written by
/// pcl_terrain_stepfield --json and returned by Python's extract_blocks. Defined once, here, beside
/// the extraction it describes.
///
/// Keys: schema, file, status (ok | insufficient_data | error), error (when not ok: why), points,
/// organised, grids [{theta_deg, offset_x_m, offset_y_m, cell_m, support, region_cells}], blocks
/// [{x, y [m, robot frame], height_m, level_m (nearest level), support, spread_m, grid (index into
/// grids), a, b (the block's cell on its grid)}], time_ms [ms]. An error record stops after error.

#include <pcl_terrain/stepfield/block_terrain_extractor.h>
#include <pcl_terrain/stepfield/height_levels.h>

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>

namespace pcl_terrain {

/// \brief Name and version of the record.
constexpr const char* kStepfieldSchema = "stepfield/1";

/// \brief One grid hypothesis as the records write it (angles in degrees, lengths in metres).
nlohmann::json toGridRecord(const GridHypothesis& grid);

/// \brief One block as the records write it, with the level of `levels` nearest to its height.
nlohmann::json toBlockRecord(const Block& block, const HeightLevels& levels);

/// \brief What a frame was, beside its extraction: the record's points, organised and time_ms.
struct StepfieldFrameInfo {
  std::size_t points = 0;  ///< \brief points read (finite or not)
  bool organised = false;  ///< \brief the cloud was organised (a range image)
  double time_ms = 0.0;    ///< \brief [ms] reading and extraction
};

/// \brief The stepfield/1 record of one frame; extraction.reason is the record's error.
nlohmann::json toStepfieldRecord(const std::string& file, const BlockExtraction& extraction,
                                 const HeightLevels& levels, const StepfieldFrameInfo& frame);

}  // namespace pcl_terrain
