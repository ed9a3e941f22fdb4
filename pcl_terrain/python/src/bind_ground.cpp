// pcl_terrain.ground: HoughGroundSegmentation on an array, as pcl_terrain_ground does per file.
#include "arrays.h"
#include "gil.h"
#include "keywords.h"

#include <pcl_terrain/options/ground_options.h>
#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/ground/ground_record.h>
#include <pcl_terrain/ground/hough_ground_segmentation.h>

#include <map>

namespace pcl_terrain::python {

namespace {

using Pairs = std::vector<std::pair<std::string, std::string>>;

// One segmentation per thread and option set, kept between calls: its buffers are sized by the
// first scan, and a sequence of scans of one sensor could carry priors (not used here: each call
// is one scan on its own, as pcl_terrain_ground without --sequence).
HoughGroundSegmentation<pcl::PointXYZ>& segmentationFor(const Pairs& key) {
  thread_local std::map<Pairs, std::unique_ptr<HoughGroundSegmentation<pcl::PointXYZ>>> cache;
  auto it = cache.find(key);
  if (it == cache.end()) {
    GroundSegmentationSettings settings;
    try {
      settings = options::groundSettingsFromKeywords(key);
    } catch (const std::invalid_argument& e) {
      throw py::value_error(e.what());
    }
    if (cache.size() >= 16) cache.clear();
    it = cache.emplace(key, std::make_unique<HoughGroundSegmentation<pcl::PointXYZ>>(settings))
             .first;
  }
  return *it->second;
}

// The grid's cells that hold points as columns of arrays (degrees; x, y, z [m] in the robot frame,
// float64 in the input's coordinates where it was re-centred: TraversabilityGrid::worldOf).
py::dict gridColumns(const TraversabilityGrid& grid, const Eigen::Vector3d& input_offset) {
  const Eigen::Vector3d offset = grid.origin_offset + input_offset;
  std::vector<double> x, y, z;
  std::vector<float> step, incline, roughness;
  std::vector<std::uint8_t> cls, passable;
  std::vector<std::uint32_t> points, ground_points;
  for (std::uint32_t i = 0; i < grid.cells.size(); ++i) {
    const GroundCell& c = grid.cells[i];
    if (c.points == 0) continue;
    const Eigen::Vector3d centre =
        offset.isZero() ? grid.cellCentre(i) : grid.worldOf(grid.cellCentre(i), input_offset);
    x.push_back(centre.x());
    y.push_back(centre.y());
    z.push_back(centre.z());
    step.push_back(static_cast<float>(c.step));
    incline.push_back(static_cast<float>(rad2deg(c.incline)));
    roughness.push_back(static_cast<float>(c.roughness));
    cls.push_back(static_cast<std::uint8_t>(c.cell_class));
    passable.push_back(c.passable ? 1 : 0);
    points.push_back(c.points);
    ground_points.push_back(c.ground_points);
  }
  const py::ssize_t n = static_cast<py::ssize_t>(x.size());
  py::dict out;
  if (offset.isZero()) {
    // Not georeferenced: float32 as the cloud itself.
    out["x"] = py::array(ownedArray(std::move(x), {n})).attr("astype")("float32");
    out["y"] = py::array(ownedArray(std::move(y), {n})).attr("astype")("float32");
    out["z"] = py::array(ownedArray(std::move(z), {n})).attr("astype")("float32");
  } else {
    out["x"] = ownedArray(std::move(x), {n});
    out["y"] = ownedArray(std::move(y), {n});
    out["z"] = ownedArray(std::move(z), {n});
  }
  out["class"] = ownedArray(std::move(cls), {n});
  out["passable"] = ownedArray(std::move(passable), {n});
  out["step"] = ownedArray(std::move(step), {n});
  out["incline_deg"] = ownedArray(std::move(incline), {n});
  out["roughness"] = ownedArray(std::move(roughness), {n});
  out["points"] = ownedArray(std::move(points), {n});
  out["ground_points"] = ownedArray(std::move(ground_points), {n});
  py::list names;
  for (const std::string& name : enumNames<GroundCellClass>()) names.append(name);
  out["class_names"] = names;
  return out;
}

// ground(points, **options): this thread's segmentation for the options, the record, labels and
// grid.
py::dict groundOfArray(const py::object& points_arg, const py::kwargs& kwargs) {
  const py::array points = asArray(points_arg);
  const Pairs key = keywordPairs(kwargs);
  HoughGroundSegmentation<pcl::PointXYZ>& seg = segmentationFor(key);
  // A float64 array keeps its precision: re-centred in double here, before the float32 the
  // segmentation works in (issue 31: casting UTM to float32 first cost samp11 1 point of error).
  Eigen::Vector3d offset;
  const auto cloud = toCloud(points, "points", &offset);
  pcl::PointCloud<pcl::PointXYZL> labels;
  GroundSegmentationResult r;
  withoutGil([&] {
    seg.setInputCloud(cloud);
    seg.segment(labels, r);
  });
  if (!offset.isZero()) r.origin_offset = offset;
  py::dict out = toPython(toGroundRecord("<array>", r));
  std::vector<std::uint8_t> l(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) l[i] = static_cast<std::uint8_t>(labels[i].label);
  std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(l.size())};
  if (cloud->isOrganized())
    shape = {static_cast<py::ssize_t>(cloud->height), static_cast<py::ssize_t>(cloud->width)};
  out["labels"] = ownedArray(std::move(l), shape);
  if (r.status != Status::Error) out["grid"] = gridColumns(seg.getGrid(), offset);
  return out;
}

}  // namespace

void bindGround(py::module_& m) {
  m.def("ground", &groundOfArray, py::arg("points"),
        R"doc(Segment the ground of a whole scan, as pcl_terrain_ground --json does per file.

points: (N, 3) / (N, 4) or organised (H, W, 3) float32/float64 array in the sensor frame [m].
Keyword options are pcl_terrain_ground's long options with '-' as '_' and the same units:
preset="lidar", sensor_height=1.73, min_range=2.7, max_range=80, cell_size=2, attitude="auto"...
Returns the ground/1 record as a dict ("file" is "<array>") plus "labels" (uint8, 1 ground, in the
input's order and shape) and "grid" (the cells holding points: x, y, z [m, robot frame; for a
georeferenced input float64 in the input's own coordinates], class
(index into class_names), passable, step [m], incline_deg, roughness [m], points, ground_points).
Raises ValueError for a bad array or option, with the tool's message.)doc");
}

}  // namespace pcl_terrain::python
