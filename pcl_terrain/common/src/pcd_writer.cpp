/// \file pcd_writer.cpp
/// \brief PCD v0.7 writing as pcl::PCDWriter's templated writers do it, without pcl_io.

#include <pcl_terrain/common/pcd_writer.h>

#include <pcl_terrain/common/atomic_write.h>

#include "io_detail.h"

#include <pcl/common/io.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <locale>
#include <sstream>

namespace pcl_terrain {
namespace io {

namespace {

/// \brief A field's values per point (PCL writes a count of 0, from old converters, as 1).
std::uint32_t valuesPerPoint(const pcl::PCLPointField& field) {
  return std::max<std::uint32_t>(field.count, 1);
}

std::vector<pcl::PCLPointField> namedFields(const std::vector<pcl::PCLPointField>& fields) {
  std::vector<pcl::PCLPointField> named;
  for (const auto& field : fields)
    if (field.name != "_") named.push_back(field);
  return named;
}

}  // namespace

std::string pcdHeader(const std::vector<pcl::PCLPointField>& fields, std::uint32_t width,
                      std::uint32_t height, const Eigen::Vector4f& origin,
                      const Eigen::Quaternionf& orientation, PcdData data) {
  std::ostringstream names, sizes, types, counts;
  for (const auto& field : namedFields(fields)) {
    names << ' ' << field.name;
    sizes << ' ' << pcl::getFieldSize(field.datatype);
    // PCL's templated writer declares packed colour as unsigned, whatever the struct says.
    types << ' ' << (field.name == "rgb" ? 'U' : pcl::getFieldType(field.datatype));
    counts << ' ' << valuesPerPoint(field);
  }
  std::ostringstream header;
  header.imbue(std::locale::classic());
  header << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS" << names.str()
         << "\nSIZE" << sizes.str() << "\nTYPE" << types.str() << "\nCOUNT" << counts.str()
         << "\nWIDTH " << width << "\nHEIGHT " << height << "\nVIEWPOINT " << origin[0] << ' '
         << origin[1] << ' ' << origin[2] << ' ' << orientation.w() << ' ' << orientation.x() << ' '
         << orientation.y() << ' ' << orientation.z() << "\nPOINTS "
         << std::uint64_t{width} * height << "\nDATA "
         << (data == PcdData::Binary ? "binary" : "binary_compressed") << '\n';
  return header.str();
}

bool pcdBytes(const pcl::PCLPointCloud2& cloud, const Eigen::Vector4f& origin,
              const Eigen::Quaternionf& orientation, PcdData data, std::string& bytes,
              std::string& error) {
  const std::vector<pcl::PCLPointField> fields = namedFields(cloud.fields);
  const std::size_t n = std::size_t{cloud.width} * cloud.height;
  std::vector<std::size_t> field_bytes;
  std::size_t point_bytes = 0;
  for (const auto& field : fields) {
    const std::size_t size = std::size_t{valuesPerPoint(field)} * pcl::getFieldSize(field.datatype);
    if (size == 0 || field.offset + size > cloud.point_step) {
      error = "field '" + field.name + "' does not fit in a point of " +
              std::to_string(cloud.point_step) + " bytes";
      return false;
    }
    field_bytes.push_back(size);
    point_bytes += size;
  }
  if (cloud.data.size() < n * cloud.point_step) {
    error = "the cloud holds " + std::to_string(cloud.data.size()) + " bytes for " +
            std::to_string(n) + " points of " + std::to_string(cloud.point_step);
    return false;
  }
  const std::size_t data_size = n * point_bytes;
  bytes = pcdHeader(fields, cloud.width, cloud.height, origin, orientation, data);
  const std::uint8_t* points = cloud.data.data();
  if (data == PcdData::Binary) {
    const std::size_t start = bytes.size();
    bytes.resize(start + data_size);
    char* out = bytes.data() + start;
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint8_t* point = points + i * cloud.point_step;
      for (std::size_t f = 0; f < fields.size(); ++f) {
        std::memcpy(out, point + fields[f].offset, field_bytes[f]);
        out += field_bytes[f];
      }
    }
    return true;
  }
  // binary_compressed: two 32-bit sizes, then the LZF stream of every field's values in turn
  // (x x x ... y y y ...), which compresses far better than whole points.
  if (data_size > std::numeric_limits<std::uint32_t>::max() / 3 * 2) {
    error = std::to_string(data_size) + " bytes of points exceed binary_compressed's 32-bit sizes";
    return false;
  }
  std::vector<std::uint8_t> planar(data_size);
  std::size_t plane = 0;
  for (std::size_t f = 0; f < fields.size(); ++f) {
    std::uint8_t* out = planar.data() + plane;
    for (std::size_t i = 0; i < n; ++i)
      std::memcpy(out + i * field_bytes[f], points + i * cloud.point_step + fields[f].offset,
                  field_bytes[f]);
    plane += n * field_bytes[f];
  }
  const std::vector<std::uint8_t> packed = detail::lzfCompress(planar.data(), planar.size());
  const std::uint32_t sizes[2] = {static_cast<std::uint32_t>(packed.size()),
                                  static_cast<std::uint32_t>(data_size)};
  bytes.append(reinterpret_cast<const char*>(sizes), sizeof(sizes));
  bytes.append(reinterpret_cast<const char*>(packed.data()), packed.size());
  return true;
}

bool savePcdAtomically(const std::string& path, const pcl::PCLPointCloud2& cloud,
                       const Eigen::Vector4f& origin, const Eigen::Quaternionf& orientation,
                       PcdData data, std::string& error) {
  std::string bytes;
  if (!pcdBytes(cloud, origin, orientation, data, bytes, error)) {
    error = "cannot write '" + path + "': " + error;
    return false;
  }
  return writeTextAtomically(path, bytes, error);
}

}  // namespace io
}  // namespace pcl_terrain
