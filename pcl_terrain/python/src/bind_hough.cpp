// pcl_terrain.classify / classify_file / HoughClassifier: the Hough classifier and its pipeline.
#include "arrays.h"
#include "gil.h"
#include "keywords.h"
#include "paths.h"

#include <pcl_terrain/options/terrain_options.h>
#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/common/json_lines.h>
#include <pcl_terrain/hough/classification_record.h>
#include <pcl_terrain/hough/hough_plane_classifier.h>
#include <pcl_terrain/hough/hough_terrain_pipeline.h>

#include <pybind11/stl.h>

#include <map>

namespace pcl_terrain::python {

namespace {

using Pairs = std::vector<std::pair<std::string, std::string>>;

// The pipeline settings of a call, and the keyword pairs they came from (the caches' key).
struct CallSettings {
  Pairs key;
  HoughTerrainSettings settings;
};

CallSettings settingsFrom(const py::kwargs& kwargs) {
  // Parsing the options through the tool's parser costs milliseconds (a CLI11 app of 40 options);
  // a script classifies thousands of frames with the same few option sets: keep the last ones.
  // Called with the GIL held, so the cache needs no lock of its own.
  static std::map<Pairs, HoughTerrainSettings> cache;
  CallSettings call{keywordPairs(kwargs), {}};
  if (const auto it = cache.find(call.key); it != cache.end()) {
    call.settings = it->second;
    return call;
  }
  try {
    call.settings = options::terrainSettingsFromKeywords(call.key);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
  if (cache.size() >= 64) cache.clear();
  cache.emplace(call.key, call.settings);
  return call;
}

// One pipeline per thread and option set, kept: a fresh one allocates its point buffers and Hough
// space anew, and those page faults cost more than the classification itself (measured: 2.3 ms vs
// 0.5 ms a frame). Thread-local, as the GIL is released while it runs.
HoughTerrainPipeline<pcl::PointXYZ>& pipelineFor(const CallSettings& call) {
  thread_local std::map<Pairs, std::unique_ptr<HoughTerrainPipeline<pcl::PointXYZ>>> pipelines;
  auto it = pipelines.find(call.key);
  if (it == pipelines.end()) {
    if (pipelines.size() >= 16) pipelines.clear();
    it =
        pipelines
            .emplace(call.key, std::make_unique<HoughTerrainPipeline<pcl::PointXYZ>>(call.settings))
            .first;
  }
  return *it->second;
}

// The classify/1 record of one cloud, computed without the GIL.
nlohmann::json classifyRecord(const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud,
                              const CallSettings& call, const std::string& file) {
  const HoughTerrainResult r = withoutGil([&] { return pipelineFor(call).process(cloud); });
  const long drivable =
      r.classification.status == Status::Ok ? static_cast<long>(r.drivable.size()) : -1;
  return toClassifyRecord(file, r.classification, call.settings.classifier.mount, drivable);
}

// What pcl_terrain_classify --json prints for one file: the same line, the same checks.
std::string classifyFileLine(const PathArg& path_arg, const py::kwargs& kwargs) {
  const std::string path = path_arg.string();
  const CallSettings settings = settingsFrom(kwargs);
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::string error;
  const bool loaded = withoutGil([&] { return io::loadCloud(path, *cloud, error); });
  if (!loaded) return io::toJsonLine(io::failureRecord(kClassifySchema, path, error));
  return io::toJsonLine(classifyRecord(cloud, settings, path));
}

// classify(points, **options): the classify/1 record of the array.
py::object classifyArray(const py::object& points_arg, const py::kwargs& kwargs) {
  const py::array points = asArray(points_arg);
  const CallSettings call = settingsFrom(kwargs);
  // The input copy reuses this thread's buffer (the pipeline only reads it during the call).
  thread_local auto scratch = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  fillCloud(points, *scratch);
  return toPython(classifyRecord(scratch, call, "<array>"));
}

}  // namespace

void bindHough(py::module_& m) {
  m.def("classify", &classifyArray, py::arg("points"),
        R"doc(Classify the terrain in front of the robot, as pcl_terrain_classify --json does.

points: (N, 3) / (N, 4) or organised (H, W, 3) float32/float64 array in the sensor frame [m].
Keyword options are the tool's long options with '-' as '_' and the same units (degrees for
angles): sensor_height=0.5, sensor_pitch=20, angle_resolution=9, preset="extended", roi=(0, 3, -1, 1)...
Returns the classify/1 record as a dict (keys and values as the tool's JSON; "file" is "<array>").
Raises ValueError for a bad array or option, with the tool's message.)doc");
  m.def("classify_file", &classifyFileLine, py::arg("path"),
        "The exact JSON line pcl_terrain_classify --json prints for one file (the same options), "
        "failures included.");

  py::class_<HoughPlaneClassifier<pcl::PointXYZ>>(
      m, "HoughClassifier", "The plane Hough classifier (seed 000) with its Hough space.")
      .def(py::init([](const py::kwargs& kwargs) {
             const HoughTerrainSettings s = settingsFrom(kwargs).settings;
             auto c = std::make_unique<HoughPlaneClassifier<pcl::PointXYZ>>(s.classifier);
             c->setInputFrame(s.input_frame);
             c->setRegionOfInterest(s.region);
             c->setVoteKernel(s.kernel);
             return c;
           }),
           "Options as pcl_terrain.classify (the tool's long options).")
      .def(
          "classify",
          [](HoughPlaneClassifier<pcl::PointXYZ>& c, const py::object& points_arg) {
            const py::array points = asArray(points_arg);
            const auto cloud = toCloud(points);
            TerrainClassification r;
            withoutGil([&] {
              c.setInputCloud(cloud);
              c.classify(r);
            });
            py::dict out = toPython(toClassifyRecord("<array>", r, c.getSensorMount()));
            if (r.space) {
              // The accumulator without a copy: a (rho_y, rho_x, d) view that keeps the space
              // alive.
              const auto space = std::const_pointer_cast<PlaneHoughSpace>(r.space);
              auto* keep = new PlaneHoughSpace::ConstPtr(r.space);
              py::capsule owner(keep,
                                [](void* p) { delete static_cast<PlaneHoughSpace::ConstPtr*>(p); });
              const std::vector<py::ssize_t> shape{space->numRhoY(), space->numRhoX(),
                                                   space->numDistanceBins()};
              out["accumulator"] = py::array_t<std::uint32_t>(shape, space->counts().data(), owner);
              std::vector<double> rx, ry, d;
              for (int i = 0; i < space->numRhoX(); ++i) rx.push_back(rad2deg(space->rhoX(i)));
              for (int i = 0; i < space->numRhoY(); ++i) ry.push_back(rad2deg(space->rhoY(i)));
              for (int i = 0; i < space->numDistanceBins(); ++i)
                d.push_back(space->distanceBinCenter(i));
              out["rho_x_deg_axis"] = ownedArray(std::move(rx), {space->numRhoX()});
              out["rho_y_deg_axis"] = ownedArray(std::move(ry), {space->numRhoY()});
              out["d_m_axis"] = ownedArray(std::move(d), {space->numDistanceBins()});
            }
            return out;
          },
          py::arg("points"),
          "The classify/1 record of one cloud plus 'accumulator' (uint32, shape (rho_y, rho_x, d), "
          "a view of the "
          "Hough space, no copy) and its axes 'rho_x_deg_axis', 'rho_y_deg_axis' [deg], 'd_m_axis' "
          "[m].")
      .def(
          "plane_inliers",
          [](HoughPlaneClassifier<pcl::PointXYZ>& c, const py::object& points_arg,
             double max_distance) {
            const py::array points = asArray(points_arg);
            const auto cloud = toCloud(points);
            pcl::Indices inliers;
            withoutGil([&] {
              c.setInputCloud(cloud);
              TerrainClassification r;
              if (c.classify(r)) c.planeInliers(r, max_distance, inliers);
            });
            std::vector<std::int64_t> idx(inliers.begin(), inliers.end());
            const auto n = static_cast<py::ssize_t>(idx.size());
            return ownedArray(std::move(idx), {n});
          },
          py::arg("points"), py::arg("max_distance") = 0.1,
          "Indices of the points within max_distance [m] of the refined winning plane (int64 "
          "array).");
}

}  // namespace pcl_terrain::python
