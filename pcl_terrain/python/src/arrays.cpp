#include "arrays.h"

#include <pcl_terrain/common/coordinate_range.h>

#include <cmath>
#include <cstring>
#include <type_traits>
#include <sstream>

namespace pcl_terrain::python {

namespace {
std::string shapeText(const py::array& a) {
  std::ostringstream s;
  s << "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s << (i ? ", " : "") << a.shape(i);
  s << (a.ndim() == 1 ? ",)" : ")");
  return s.str();
}

// Copies x, y, z of every point (rows of the last axis) into the cloud and counts the finite ones.
// The common layouts get straight loops: C-contiguous float32 with 4 columns is PointXYZ's own
// layout (x, y, z, padding) and is one memcpy.
template <typename T>
std::size_t copyPoints(const py::array& a, pcl::PointCloud<pcl::PointXYZ>& cloud,
                       const Eigen::Vector3d& offset) {
  const std::size_t n = cloud.size();
  const std::size_t columns = static_cast<std::size_t>(a.shape(a.ndim() - 1));
  const bool contiguous = (a.flags() & py::array::c_style) != 0;
  pcl::PointXYZ* out = cloud.data();
  // x + y + z is finite exactly when all three are (inf - inf and NaN propagate): one test a point.
  const auto isFinite = [](const pcl::PointXYZ& p) {
    return std::isfinite(p.x + p.y + p.z) ? 1u : 0u;
  };
  std::size_t finite = 0;
  // Subtracted in T (double for float64) before the cast: the re-centring of a georeferenced array.
  const T ox = static_cast<T>(offset.x()), oy = static_cast<T>(offset.y()),
          oz = static_cast<T>(offset.z());
  if (contiguous && std::is_same_v<T, float> && columns == 4 && offset.isZero()) {
    std::memcpy(static_cast<void*>(out), a.data(), n * sizeof(pcl::PointXYZ));
    for (std::size_t i = 0; i < n; ++i) finite += isFinite(out[i]);
    return finite;
  }
  if (contiguous) {
    const T* in = static_cast<const T*>(a.data());
    for (std::size_t i = 0; i < n; ++i, in += columns) {
      out[i].x = static_cast<float>(in[0] - ox);
      out[i].y = static_cast<float>(in[1] - oy);
      out[i].z = static_cast<float>(in[2] - oz);
      finite += isFinite(out[i]);
    }
    return finite;
  }
  {
    // Any strides: walk rows (and image rows) by their byte strides.
    const auto* base = static_cast<const char*>(a.data());
    const py::ssize_t rows = a.ndim() == 3 ? a.shape(0) : 1,
                      width = a.ndim() == 3 ? a.shape(1) : a.shape(0);
    const py::ssize_t s_row = a.ndim() == 3 ? a.strides(0) : 0, s_point = a.strides(a.ndim() - 2),
                      s_col = a.strides(a.ndim() - 1);
    std::size_t i = 0;
    for (py::ssize_t r = 0; r < rows; ++r)
      for (py::ssize_t c = 0; c < width; ++c, ++i) {
        const char* p = base + r * s_row + c * s_point;
        out[i].x = static_cast<float>(*reinterpret_cast<const T*>(p) - ox);
        out[i].y = static_cast<float>(*reinterpret_cast<const T*>(p + s_col) - oy);
        out[i].z = static_cast<float>(*reinterpret_cast<const T*>(p + 2 * s_col) - oz);
      }
  }
  for (std::size_t i = 0; i < n; ++i) finite += isFinite(out[i]);
  return finite;
}

// The re-centring offset of a float64 array (io::loadCheckedCloud's rule, coordinate_range.h).
Eigen::Vector3d recentringOffset(const py::array& a) {
  const auto rows = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  const std::size_t columns = static_cast<std::size_t>(a.shape(a.ndim() - 1));
  const std::size_t n = static_cast<std::size_t>(rows.size()) / columns;
  const double* in = rows.data();
  CoordinateRange range;
  for (std::size_t i = 0; i < n; ++i, in += columns) range.add(i, in[0], in[1], in[2]);
  return range.recentringOffset();
}
}  // namespace

py::array asArray(const py::handle& value, const std::string& what) {
  if (py::isinstance<py::array>(value)) return py::reinterpret_borrow<py::array>(value);
  py::array converted = py::array::ensure(value);
  if (!converted) {
    PyErr_Clear();
    throw py::type_error(what + " must be an array or a nested list of numbers, not " +
                         std::string(py::str(py::type::of(value).attr("__name__"))));
  }
  return converted;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr toCloud(const py::array& a, const std::string& what,
                                            Eigen::Vector3d* offset) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  fillCloud(a, *cloud, what, offset);
  return cloud;
}

void fillCloud(const py::array& a, pcl::PointCloud<pcl::PointXYZ>& cloud, const std::string& what,
               Eigen::Vector3d* offset) {
  const bool flat = a.ndim() == 2 && (a.shape(1) == 3 || a.shape(1) == 4);
  const bool organised = a.ndim() == 3 && (a.shape(2) == 3 || a.shape(2) == 4);
  if (!flat && !organised)
    throw py::value_error(
        what + ": expected an (N, 3) or (N, 4) array or an organised (H, W, 3) one, got shape " +
        shapeText(a));
  const bool f32 = py::isinstance<py::array_t<float>>(a),
             f64 = py::isinstance<py::array_t<double>>(a);
  if (!f32 && !f64)
    throw py::value_error(what + ": expected float32 or float64 values, got dtype " +
                          std::string(py::str(a.dtype())));
  const std::size_t n = flat ? static_cast<std::size_t>(a.shape(0))
                             : static_cast<std::size_t>(a.shape(0) * a.shape(1));
  if (n == 0) throw py::value_error(what + ": empty (0 points)");
  if (organised)
    cloud.resize(static_cast<std::uint32_t>(a.shape(1)), static_cast<std::uint32_t>(a.shape(0)));
  else
    cloud.resize(n);
  // float32 values are what they are (the library re-centres them itself); float64 ones are
  // re-centred here, in double, where the caller takes the offset back.
  const Eigen::Vector3d shift =
      offset && f64 ? recentringOffset(a) : Eigen::Vector3d::Zero().eval();
  if (offset) *offset = shift;
  const std::size_t finite =
      f32 ? copyPoints<float>(a, cloud, shift) : copyPoints<double>(a, cloud, shift);
  if (finite == 0)
    throw py::value_error(what + ": no finite point (all " + std::to_string(n) + " are NaN/inf)");
  cloud.is_dense = finite == n;
}

py::array_t<float> fromCloud(const pcl::PointCloud<pcl::PointXYZ>& cloud) {
  std::vector<float> xyz(cloud.size() * 3);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    xyz[3 * i] = cloud[i].x;
    xyz[3 * i + 1] = cloud[i].y;
    xyz[3 * i + 2] = cloud[i].z;
  }
  if (cloud.isOrganized())
    return ownedArray(std::move(xyz), {static_cast<py::ssize_t>(cloud.height),
                                       static_cast<py::ssize_t>(cloud.width), 3});
  return ownedArray(std::move(xyz), {static_cast<py::ssize_t>(cloud.size()), 3});
}

py::object toPython(const nlohmann::json& v) {
  switch (v.type()) {
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (auto it = v.begin(); it != v.end(); ++it) d[py::str(it.key())] = toPython(it.value());
      return std::move(d);
    }
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& e : v) l.append(toPython(e));
      return std::move(l);
    }
    case nlohmann::json::value_t::string:
      return py::str(v.get<std::string>());
    case nlohmann::json::value_t::boolean:
      return py::bool_(v.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(v.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(v.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(v.get<double>());
    default:
      return py::none();
  }
}

}  // namespace pcl_terrain::python
