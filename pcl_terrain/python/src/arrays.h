#pragma once
// NumPy arrays <-> PCL clouds, and JSON records -> Python objects, for the bindings.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

namespace pcl_terrain::python {

namespace py = pybind11;

/// A point cloud from an (N, 3) / (N, 4) array (x, y, z first) or an organised (H, W, 3) / (H, W,
/// 4) array, float32 or float64 (other dtypes, other shapes, no points or no finite point:
/// ValueError naming `what`). The one copy the library needs, into the cloud's own layout (x, y, z
/// plus padding, 16 bytes a point): a memcpy for C-contiguous float32 (N, 4) / (H, W, 4), a
/// straight loop for other contiguous arrays, a strided walk otherwise (float64 is converted on the
/// way). With \a offset, a float64 array beyond kLargeCoordinate (UTM) is re-centred in double
/// before the cast, as io::loadCheckedCloud does for files: *offset receives what was subtracted
/// [m] (zero otherwise; float32 arrays are never shifted here).
pcl::PointCloud<pcl::PointXYZ>::Ptr toCloud(const py::array& points,
                                            const std::string& what = "points",
                                            Eigen::Vector3d* offset = nullptr);

/// As toCloud, into an existing cloud whose memory is reused (a per-thread buffer: a fresh 400 KB
/// allocation per frame costs its page faults, ~10 % of a classification).
void fillCloud(const py::array& points, pcl::PointCloud<pcl::PointXYZ>& cloud,
               const std::string& what = "points", Eigen::Vector3d* offset = nullptr);

/// Any array-like argument (an ndarray as it is; a list of lists or anything NumPy's asarray takes
/// becomes one), as NumPy functions take their arguments; TypeError naming `what` otherwise.
py::array asArray(const py::handle& value, const std::string& what = "points");

/// The cloud's x, y, z as a new (N, 3) float32 array, or (H, W, 3) when the cloud is organised.
py::array_t<float> fromCloud(const pcl::PointCloud<pcl::PointXYZ>& cloud);

/// A JSON value as the equal Python value (objects -> dict, arrays -> list, numbers, strings,
/// None).
py::object toPython(const nlohmann::json& value);

/// A vector moved into a NumPy array that owns it (no copy of the data).
template <typename T>
py::array_t<T> ownedArray(std::vector<T>&& data, std::vector<py::ssize_t> shape) {
  auto* owner = new std::vector<T>(std::move(data));
  py::capsule free_when_done(owner, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(shape, owner->data(), free_when_done);
}

}  // namespace pcl_terrain::python
