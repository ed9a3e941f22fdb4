// pcl_terrain.TraversabilityMap: the library's map on NumPy arrays, each layer a read-only view of
// the map's own memory (no copy) that stays valid as long as the map lives.
#include "arrays.h"
#include "gil.h"

#include <pcl_terrain/ground/map_writers.h>
#include <pcl_terrain/ground/traversability_map.h>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <map>
#include <memory>

namespace pcl_terrain::python {

namespace {

// TraversabilityMap(**settings): the keywords are TraversabilityMapSettings' field names.
TraversabilityMapSettings settingsFromKwargs(const py::kwargs& kwargs) {
  TraversabilityMapSettings s;
  const std::map<std::string, double*> numbers = {{"resolution", &s.resolution},
                                                  {"window_size", &s.window_size},
                                                  {"min_x", &s.min_x},
                                                  {"min_y", &s.min_y},
                                                  {"max_x", &s.max_x},
                                                  {"max_y", &s.max_y},
                                                  {"min_range", &s.min_range},
                                                  {"max_range", &s.max_range},
                                                  {"noise_base", &s.noise_base},
                                                  {"noise_angle", &s.noise_angle},
                                                  {"min_variance", &s.min_variance},
                                                  {"obstacle_height", &s.obstacle_height},
                                                  {"clearance", &s.clearance},
                                                  {"hit_log_odds", &s.hit_log_odds},
                                                  {"free_log_odds", &s.free_log_odds},
                                                  {"min_log_odds", &s.min_log_odds},
                                                  {"max_log_odds", &s.max_log_odds},
                                                  {"footprint_length", &s.footprint_length},
                                                  {"footprint_width", &s.footprint_width},
                                                  {"max_slope", &s.max_slope},
                                                  {"ramp_slope", &s.ramp_slope},
                                                  {"max_step", &s.max_step},
                                                  {"max_roughness", &s.max_roughness}};
  for (const auto& [key, value] : kwargs) {
    const std::string name = py::str(key);
    if (name == "rolling") {
      s.rolling = value.cast<bool>();
    } else if (name == "min_obstacle_points") {
      s.min_obstacle_points = value.cast<int>();
    } else if (auto it = numbers.find(name); it != numbers.end()) {
      *it->second = value.cast<double>();
    } else {
      throw py::value_error("TraversabilityMap: unknown setting '" + name + "'");
    }
  }
  return s;
}

// A read-only (rows, cols) float32 view of a layer; base keeps the map alive.
py::array layerView(TraversabilityMap& map, MapLayer layer, py::handle base) {
  const py::ssize_t cols = map.cols(), rows = map.rows();
  py::array_t<float> view({rows, cols},
                          {cols * py::ssize_t(sizeof(float)), py::ssize_t(sizeof(float))},
                          map.mutableLayer(layer), base);
  py::detail::array_proxy(view.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return std::move(view);
}

py::dict integrate(
    TraversabilityMap& map, const py::object& points,
    const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>& labels,
    const std::optional<Eigen::Matrix4d>& pose, std::optional<double> time) {
  const auto cloud = toCloud(asArray(points));
  if (static_cast<std::size_t>(labels.size()) != cloud->size())
    throw py::value_error("integrate: " + std::to_string(labels.size()) + " labels for " +
                          std::to_string(cloud->size()) + " points");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (pose) {
    T.matrix() = *pose;
    const Eigen::Matrix3d R = T.linear();
    if (!pose->allFinite() || (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-3)
      throw py::value_error(
          "integrate: pose must be a finite 4x4 rigid transform (map_from_sensor)");
  }
  const std::vector<std::uint8_t> l(labels.data(), labels.data() + labels.size());
  const double t = time ? *time : static_cast<double>(map.path().size());
  MapIntegration r;
  withoutGil([&] { r = map.integrate(*cloud, l, T, t); });
  py::dict out;
  out["points"] = r.points;
  out["ground_points"] = r.ground_points;
  out["cells"] = r.cells;
  out["time_ms"] = r.time_ms;
  return out;
}

void check(bool ok, const std::string& error) {
  if (!ok) throw py::value_error(error);
}

}  // namespace

void bindMap(py::module_& m) {
  auto cls = py::class_<TraversabilityMap>(m, "TraversabilityMap", R"doc(
Elevation / obstacle / cost layers fused over a drive (docs/MAP.md). Keywords: the fields of
TraversabilityMapSettings (resolution=0.2 [m], rolling=False, window_size=100 [m], min_x=-50, ...).
Layers are read-only float32 (rows, cols) views of the map's memory, row 0 = the lowest y, NaN
unknown; with rolling=True they are in ring-buffer order (start_index) until unroll_window().)doc");
  cls.def(py::init([](const py::kwargs& kwargs) {
       try {
         return std::make_unique<TraversabilityMap>(settingsFromKwargs(kwargs));
       } catch (const std::invalid_argument& e) {
         throw py::value_error(e.what());
       }
     }))
      .def("integrate", &integrate, py::arg("points"), py::arg("labels"),
           py::arg("pose") = py::none(), py::arg("time") = py::none(),
           "Fuse one scan: points (N, 3) sensor frame [m], labels (N,) uint8 (1 ground), pose 4x4 "
           "map_from_sensor (None: identity), time [s] (None: the scan's index).")
      .def("unroll_window", &TraversabilityMap::unrollWindow)
      .def("write_map_server",
           [](const TraversabilityMap& map, const std::string& pgm, const std::string& yaml) {
             std::string error;
             check(writeMapServer(map, pgm, yaml, OccupancyExport(), error), error);
           })
      .def(
          "write_geotiff",
          [](const TraversabilityMap& map, const std::string& path, const std::string& crs) {
            std::string error;
            check(writeMapGeoTiff(map, path, crs, error), error);
          },
          py::arg("path"), py::arg("crs_wkt") = "")
      .def("write_cells_pcd",
           [](const TraversabilityMap& map, const std::string& path) {
             std::string error;
             check(writeMapCellsPcd(map, path, error), error);
           })
      .def_property_readonly("resolution", &TraversabilityMap::resolution)
      .def_property_readonly(
          "shape",
          [](const TraversabilityMap& map) { return py::make_tuple(map.rows(), map.cols()); })
      .def_property_readonly(
          "origin",
          [](const TraversabilityMap& map) { return py::make_tuple(map.originX(), map.originY()); })
      .def_property_readonly("start_index",
                             [](const TraversabilityMap& map) {
                               return py::make_tuple(map.startRow(), map.startCol());
                             })
      .def_property_readonly("layer_names", [](const TraversabilityMap&) {
        py::list names;
        for (const char* n : kMapLayerNames) names.append(n);
        return names;
      });
  for (std::size_t l = 0; l < kMapLayerCount; ++l) {
    const MapLayer layer = static_cast<MapLayer>(l);
    // "class" is a Python keyword: that layer is the attribute cell_class.
    const char* name = layer == MapLayer::Class ? "cell_class" : kMapLayerNames[l];
    cls.def_property_readonly(name, [layer](py::object self) {
      return layerView(self.cast<TraversabilityMap&>(), layer, self);
    });
  }
}

}  // namespace pcl_terrain::python
