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
#include <pcl_terrain/stepfield/block_terrain_extractor.h>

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

py::list blocksList(const std::vector<Block>& blocks) {
  py::list out;
  for (const Block& b : blocks)
    out.append(py::dict(py::arg("x") = b.centre.x(), py::arg("y") = b.centre.y(),
                        py::arg("height_m") = b.height, py::arg("support") = b.support,
                        py::arg("spread_m") = b.spread, py::arg("grid") = b.grid,
                        py::arg("a") = b.a, py::arg("b") = b.b));
  return out;
}

py::list gridsList(const std::vector<GridHypothesis>& grids) {
  py::list out;
  for (const GridHypothesis& g : grids)
    out.append(py::dict(py::arg("theta_deg") = rad2deg(g.pose.theta),
                        py::arg("offset_x_m") = g.pose.offset_x,
                        py::arg("offset_y_m") = g.pose.offset_y, py::arg("cell_m") = g.pose.cell,
                        py::arg("support") = g.support));
  return out;
}

// extract_blocks(points, **options): grids, blocks and maps of the array.
py::dict extractBlocksOfArray(const py::object& points_arg, const py::kwargs& kwargs) {
  const py::array points = asArray(points_arg);
  const BlockExtractionSettings settings = extractionFrom(kwargs);
  const auto cloud = toCloud(points);
  const BlockExtraction ex = withoutGil([&] {
    BlockTerrainExtractor extractor(settings);
    extractor.setKeepMaps(true);
    return extractor.extract(cloud);
  });
  py::dict out(py::arg("status") = toString(ex.status), py::arg("error") = ex.reason,
               py::arg("grids") = gridsList(ex.grids), py::arg("blocks") = blocksList(ex.blocks));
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
            py::list features;
            for (const BlockFeature& b : f.features)
              if (b.present) features.append(b.name);
            return py::dict(
                py::arg("status") = toString(f.status), py::arg("action") = f.inference.conclusion,
                py::arg("rule_path") = f.inference.fired, py::arg("features") = features,
                py::arg("blocks") = f.frame_blocks, py::arg("map_blocks") = f.map_blocks,
                py::arg("motion") = py::make_tuple(f.update.motion.x, f.update.motion.y,
                                                   rad2deg(f.update.motion.yaw)),
                py::arg("motion_status") = toString(f.update.status));
          },
          py::arg("points"), py::arg("roll_deg") = 0.0, py::arg("pitch_deg") = 0.0,
          "Runs one frame: action, rule_path, features present, blocks, map_blocks, motion (dx, dy "
          "[m], dyaw [deg]).")
      .def_property_readonly(
          "map_blocks",
          [](const DrivingSession& s) {
            std::vector<Block> blocks;
            for (const MapBlock& b : s.map().blocksInMapFrame()) blocks.push_back(b.block);
            return blocksList(blocks);
          },
          "The map's blocks in the map frame.")
      .def(
          "rules_text", [](const DrivingSession& s) { return s.rules().toText(); },
          "The rules in the seed's layout.");
}

}  // namespace pcl_terrain::python
