// pcl_terrain.extract_blocks and DrivingSession: the stepfield model, the block map and the rules.
#include "arrays.h"
#include "gil.h"
#include "keywords.h"
#include "paths.h"

#include <pcl_terrain/options/stepfield_options.h>
#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/driving/condition_text.h>
#include <pcl_terrain/driving/driving_data.h>
#include <pcl_terrain/driving/driving_session.h>
#include <pcl_terrain/driving/map_record.h>
#include <pcl_terrain/stepfield/block_terrain_extractor.h>
#include <pcl_terrain/stepfield/stepfield_record.h>

#include <chrono>

#include <pybind11/stl.h>

namespace pcl_terrain::python {

namespace {

BlockExtractionSettings extractionFrom(const py::kwargs& kwargs) {
  try {
    return options::blockExtractionSettingsFromKeywords(keywordPairs(kwargs));
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
}

// The blocks as the stepfield/1 record lists them.
py::list blocksList(const std::vector<Block>& blocks, const HeightLevels& levels) {
  py::list out;
  for (const Block& b : blocks) out.append(toPython(toBlockRecord(b, levels)));
  return out;
}

// extract_blocks(points, **options): the stepfield/1 record of the array, and its heightfield.
py::dict extractBlocksOfArray(const py::object& points_arg, const py::kwargs& kwargs) {
  const py::array points = asArray(points_arg);
  options::StepfieldSettings settings;
  try {
    settings = options::stepfieldSettingsFromKeywords(keywordPairs(kwargs));
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
  const auto cloud = toCloud(points);
  StepfieldFrameInfo frame;
  frame.points = cloud->size();
  frame.organised = cloud->isOrganized();
  const BlockExtraction ex = withoutGil([&] {
    const auto t0 = std::chrono::steady_clock::now();
    BlockTerrainExtractor extractor(settings.extraction);
    extractor.setKeepMaps(true);
    BlockExtraction out = extractor.extract(cloud);
    frame.time_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return out;
  });
  py::dict out = toPython(toStepfieldRecord("<array>", ex, settings.levels, frame));
  if (ex.heightfield) {
    const Heightfield& f = *ex.heightfield;
    std::vector<float> h = f.heights(CellStatistic::Max);
    out["heightfield"] = ownedArray(std::move(h), {f.rows(), f.cols()});
    out["heightfield_origin_m"] = py::make_tuple(f.originX(), f.originY());
    out["heightfield_cell_m"] = f.getResolution();
  }
  return out;
}

}  // namespace

void bindStepfield(py::module_& m) {
  m.def(
      "extract_blocks", &extractBlocksOfArray, py::arg("points"),
      "The stepfield model of one frame, as pcl_terrain_stepfield (the same options): status, "
      "grids, blocks (robot "
      "frame [m]) and the heightfield (rows y, columns x, max height [m], NaN unobserved) with its "
      "origin and cell.");

  py::class_<DrivingSession>(
      m, "DrivingSession",
      "A drive frame by frame (seed 003): block map, features, the rules' action, training.")
      .def(py::init([](const PathArg& detectors_arg, const PathArg& rules_arg,
                       const py::kwargs& kwargs) {
             const std::string detectors = detectors_arg.string(), rules = rules_arg.string();
             DrivingSessionSettings s;
             s.extraction = extractionFrom(kwargs);
             try {
               DetectorSet d = DetectorSet::load(
                   detectors.empty() ? drivingDataPath("detectors.json") : detectors);
               RippleDownRules r = RippleDownRules::load(
                   rules.empty() ? drivingDataPath("rules_seed_example.json") : rules,
                   d.vocabulary());
               return std::make_unique<DrivingSession>(s, std::move(d), std::move(r));
             } catch (const std::exception& e) {
               throw py::value_error(e.what());
             }
           }),
           py::arg("detectors") = "", py::arg("rules") = "",
           "Detector and rule files (default: the shipped set and the seed's example rules); "
           "block-extraction "
           "options as pcl_terrain_map takes them (sensor_height=0.75, sensor_pitch=40, ...).")
      .def(
          "process",
          [](DrivingSession& s, const py::object& points_arg, double roll_deg, double pitch_deg) {
            const py::array points = asArray(points_arg);
            const auto cloud = toCloud(points);
            const DrivingFrame f = withoutGil([&] {
              return s.process(cloud, RobotAttitude{deg2rad(roll_deg), deg2rad(pitch_deg)});
            });
            return toPython(toMapRecord("<array>", f, s.settings().map));
          },
          py::arg("points"), py::arg("roll_deg") = 0.0, py::arg("pitch_deg") = 0.0,
          "Runs one frame: its map/1 record as pcl_terrain_map --json prints it (\"file\" is "
          "\"<array>\"): action, rule_path, features, blocks, map_blocks, motion {status, quality, "
          "dx, dy [m], dyaw_deg}, pose, ...")
      .def_property_readonly(
          "map_blocks",
          [](const DrivingSession& s) {
            std::vector<Block> blocks;
            for (const MapBlock& b : s.map().blocksInMapFrame()) blocks.push_back(b.block);
            return blocksList(blocks, HeightLevels());
          },
          "The map's blocks in the map frame.")
      .def(
          "rules_text", [](const DrivingSession& s) { return s.rules().toText(); },
          "The rules in the seed's layout.");
}

}  // namespace pcl_terrain::python
