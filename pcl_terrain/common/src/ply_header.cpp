/// \file ply_header.cpp
/// \brief PLY header grammar: everything the body reader needs to walk records it never trusts.
///
/// PCL's PLYReader asserted on colour properties after x/y/z, let "blue" without "red" overwrite x,
/// let a "camera" element shrink the cloud and took "obj_info num_cols/num_rows" as the cloud's
/// organisation (10^8 points from 178 bytes; issue 30). Here obj_info is a comment, every element
/// is walked by its own declared properties and only the vertex element's x, y, z are read.

#include "io_detail.h"
#include "ply_detail.h"

#include <pcl_terrain/common/cloud_io.h>

#include <map>

namespace pcl_terrain {
namespace io {
namespace detail {
namespace {

PlyScalar plyScalar(const std::string& t) {
  static const std::map<std::string, PlyScalar> types = {
      {"char", {1, false, true}},    {"int8", {1, false, true}},    {"uchar", {1, false, false}},
      {"uint8", {1, false, false}},  {"short", {2, false, true}},   {"int16", {2, false, true}},
      {"ushort", {2, false, false}}, {"uint16", {2, false, false}}, {"int", {4, false, true}},
      {"int32", {4, false, true}},   {"uint", {4, false, false}},   {"uint32", {4, false, false}},
      {"float", {4, true, true}},    {"float32", {4, true, true}},  {"double", {8, true, true}},
      {"float64", {8, true, true}}};
  const auto it = types.find(t);
  return it == types.end() ? PlyScalar{} : it->second;
}

std::string clip(const std::string& s) {
  return s.substr(0, 32);
}

}  // namespace

bool parsePlyHeader(const std::string& bytes, PlyHeader& header, std::string& error) {
  header = PlyHeader();
  if (bytes.compare(0, 4, "ply\n") != 0 && bytes.compare(0, 5, "ply\r\n") != 0) {
    error = "not a PLY file (bad magic)";
    return false;
  }
  std::string format;
  std::size_t pos = 0, line = 0;
  bool have_vertex = false;
  while (true) {
    const std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string::npos || eol >= kMaxPlyHeader) {
      error = eol == std::string::npos ? "bad PLY header: no end_header"
                                       : "bad PLY header: no end_header in the first " +
                                             std::to_string(kMaxPlyHeader) + " bytes";
      return false;
    }
    const std::vector<std::string> w = splitWords(bytes.substr(pos, eol - pos));
    pos = eol + 1;
    ++line;
    const std::string at = "bad PLY header, line " + std::to_string(line) + ": ";
    if (line == 1 || w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") break;
    if (w[0] == "format" && w.size() == 3 && format.empty()) {
      format = w[1];
    } else if (w[0] == "element" && w.size() == 3) {
      PlyElement e;
      e.name = w[1];
      if (!parseUnsigned(w[2], e.count) || e.count > kMaxPoints) {
        error = at + "element " + clip(w[1]) + " count '" + w[2].substr(0, 24) + "' (limit " +
                std::to_string(kMaxPoints) + ")";
        return false;
      }
      if (e.name == "vertex") {
        if (have_vertex) {
          error = at + "a second vertex element";
          return false;
        }
        have_vertex = true;
        header.vertex = header.elements.size();
      }
      header.elements.push_back(e);
    } else if (w[0] == "property" && !header.elements.empty() && (w.size() == 3 || w.size() == 5)) {
      PlyElement& e = header.elements.back();
      PlyProperty p;
      p.name = w.back();
      p.is_list = w.size() == 5;
      if (p.is_list && w[1] != "list") {
        error = at + "property '" + clip(w[1]) + "' (need 'list' before two types)";
        return false;
      }
      p.value = plyScalar(p.is_list ? w[3] : w[1]);
      if (p.is_list) p.length = plyScalar(w[2]);
      if (p.value.size == 0 || (p.is_list && (p.length.size == 0 || p.length.is_float))) {
        error = at + "property type '" + clip(p.is_list ? w[2] + " " + w[3] : w[1]) +
                "' (need char, uchar, short, ushort, int, uint, float, double or their sized " +
                "names; list lengths of an integer type)";
        return false;
      }
      for (const PlyProperty& q : e.properties)
        if (q.name == p.name) {
          error = at + "property '" + clip(p.name) + "' appears twice in element " + clip(e.name);
          return false;
        }
      e.fixed_bytes += p.is_list ? p.length.size : p.value.size;
      e.has_list = e.has_list || p.is_list;
      e.properties.push_back(p);
    } else {
      error = at + "'" + clip(w[0]) + "' line" +
              (w[0] == "property" ? " (a property needs an element before it)" : "");
      return false;
    }
  }
  header.body = pos;
  header.body_line = line + 1;
  if (format == "ascii") {
    header.format = PlyHeader::Format::kAscii;
  } else if (format == "binary_little_endian") {
    header.format = PlyHeader::Format::kBinaryLittleEndian;
  } else if (format == "binary_big_endian") {
    header.format = PlyHeader::Format::kBinaryBigEndian;
  } else {
    error = "bad PLY header: format '" + clip(format) + "'";
    return false;
  }
  if (!have_vertex) {
    error = "PLY file has no vertex element";
    return false;
  }
  const PlyElement& v = header.elements[header.vertex];
  const char* names[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    std::size_t i = 0;
    while (i < v.properties.size() && v.properties[i].name != names[a]) ++i;
    if (i == v.properties.size() || v.properties[i].is_list) {
      std::string list;
      for (const auto& p : v.properties) list += (list.empty() ? "" : " ") + clip(p.name);
      error = i == v.properties.size() ? "no x/y/z fields (fields: " + list + ")"
                                       : std::string("vertex property ") + names[a] + " is a list";
      return false;
    }
    header.axes[a] = i;
  }
  return true;
}

}  // namespace detail
}  // namespace io
}  // namespace pcl_terrain
