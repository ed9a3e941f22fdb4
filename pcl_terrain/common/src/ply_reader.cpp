/// \file ply_reader.cpp
/// \brief PLY loading: the header is checked first because PCL sizes its buffer from
///        "element vertex N" before it reads a single vertex.

#include "io_detail.h"
#include "pcl_terrain/common/cloud_io.h"

#include <pcl/io/ply_io.h>

#include <algorithm>
#include <map>

namespace pcl_terrain {
namespace io {
namespace detail {
namespace {

constexpr std::size_t kMaxPlyHeader = 64 * 1024;

/// Bytes of a PLY scalar type, 0 if unknown.
std::uint64_t plyTypeSize(const std::string& t) {
  static const std::map<std::string, std::uint64_t> sizes = {
      {"char", 1},   {"int8", 1},    {"uchar", 1},  {"uint8", 1},  {"short", 2}, {"int16", 2},
      {"ushort", 2}, {"uint16", 2},  {"int", 4},    {"int32", 4},  {"uint", 4},  {"uint32", 4},
      {"float", 4},  {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto it = sizes.find(t);
  return it == sizes.end() ? 0 : it->second;
}

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::uint64_t min_bytes =
      0;  ///< smallest binary record: list properties count their length field only
  std::uint64_t values = 0;  ///< smallest number of ascii values per record
  std::vector<std::string> properties;
};

bool checkPlyHeader(const std::string& path, std::uint64_t& vertices, std::string& error) {
  std::uint64_t file_size = 0;
  std::string prefix;
  if (!readHeaderPrefix(path, kMaxPlyHeader, file_size, prefix, error)) return false;
  if (prefix.compare(0, 4, "ply\n") != 0 && prefix.compare(0, 5, "ply\r\n") != 0) {
    error = "not a PLY file (bad magic)";
    return false;
  }
  std::vector<PlyElement> elements;
  std::string format;
  std::size_t pos = 0, body = 0;
  while (body == 0) {
    const std::size_t eol = prefix.find('\n', pos);
    if (eol == std::string::npos) {
      error = "bad PLY header: no end_header";
      return false;
    }
    const std::vector<std::string> w = splitWords(prefix.substr(pos, eol - pos));
    pos = eol + 1;
    if (w.empty() || w[0] == "ply" || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") {
      body = pos;
    } else if (w[0] == "format" && w.size() >= 2) {
      format = w[1];
    } else if (w[0] == "element" && w.size() == 3) {
      PlyElement e;
      e.name = w[1];
      if (!parseUnsigned(w[2], e.count) || e.count > kMaxPoints) {
        error = "bad PLY header: element " + w[1] + " count '" + w[2].substr(0, 24) + "' (limit " +
                std::to_string(kMaxPoints) + ")";
        return false;
      }
      elements.push_back(e);
    } else if (w[0] == "property" && !elements.empty() &&
               ((w.size() == 3 && plyTypeSize(w[1])) ||
                (w.size() == 5 && w[1] == "list" && plyTypeSize(w[2]) && plyTypeSize(w[3])))) {
      PlyElement& e = elements.back();
      e.min_bytes += plyTypeSize(w.size() == 3 ? w[1] : w[2]);
      e.values += 1;
      e.properties.push_back(w.back());
    } else {
      error = "bad PLY header: '" + w[0].substr(0, 32) + "' line";
      return false;
    }
  }
  if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian") {
    error = "bad PLY header: format '" + format.substr(0, 32) + "'";
    return false;
  }
  const auto vertex = std::find_if(elements.begin(), elements.end(),
                                   [](const PlyElement& e) { return e.name == "vertex"; });
  if (vertex == elements.end()) {
    error = "PLY file has no vertex element";
    return false;
  }
  for (const char* axis : {"x", "y", "z"}) {
    if (std::find(vertex->properties.begin(), vertex->properties.end(), axis) ==
        vertex->properties.end()) {
      std::string names;
      for (const auto& p : vertex->properties) names += (names.empty() ? "" : " ") + p;
      error = "no x/y/z fields (fields: " + names + ")";
      return false;
    }
  }
  // Same reasoning as for PCD: the body must at least hold what the header promises.
  const std::uint64_t have = file_size - body;
  std::uint64_t need = 0;
  for (const auto& e : elements) need += e.count * (format == "ascii" ? 2 * e.values : e.min_bytes);
  if (need > have + (format == "ascii" ? 1 : 0)) {
    error = "truncated: PLY header promises " + std::to_string(vertex->count) +
            " vertices, file has " + std::to_string(have) + " bytes after the header";
    return false;
  }
  vertices = vertex->count;
  return true;
}

}  // namespace

bool loadPlyCloud(const std::string& path, pcl::PointCloud<pcl::PointXYZ>& cloud,
                  std::string& error, Eigen::Vector3d* offset) {
  std::uint64_t vertices = 0;
  if (!checkPlyHeader(path, vertices, error)) return false;
  if (vertices == 0) {
    cloud.clear();
    return true;
  }
  pcl::PCLPointCloud2 blob;
  if (pcl::io::loadPLYFile(path, blob) < 0) {
    error = "PCL could not parse the PLY data";
    return false;
  }
  return blobToXYZ(blob, cloud, error, offset);
}

}  // namespace detail
}  // namespace io
}  // namespace pcl_terrain
