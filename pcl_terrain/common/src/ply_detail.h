#pragma once
/// \file ply_detail.h
/// \brief The PLY header as ply_header.cpp parses it and ply_reader.cpp reads by; not installed.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace pcl_terrain {
namespace io {
namespace detail {

/// \brief A PLY scalar type: its size and how its bytes are a number.
struct PlyScalar {
  std::uint8_t size = 0;   ///< bytes: 1, 2, 4 or 8; 0 for an unknown type name
  bool is_float = false;   ///< float32/float64 rather than an integer
  bool is_signed = false;  ///< signed integer (floats are signed too)
};

/// \brief One property of a PLY element: a scalar, or a list of scalars after a length.
struct PlyProperty {
  std::string name;      ///< property name ("x", "red", "vertex_indices")
  PlyScalar value;       ///< the scalar, or the list's item type
  bool is_list = false;  ///< "property list <length type> <item type> name"
  PlyScalar length;      ///< the list's length type (an integer type), when is_list
};

/// \brief One "element" of a PLY header and its properties in declaration order.
struct PlyElement {
  std::string name;                     ///< "vertex", "face", "camera", ...
  std::uint64_t count = 0;              ///< records, <= kMaxPoints
  std::vector<PlyProperty> properties;  ///< in file order
  std::uint64_t fixed_bytes = 0;  ///< binary record size without lists' items (lists: the length)
  bool has_list = false;          ///< any list property: records differ in size
};

/// \brief What parsePlyHeader() learnt from a header.
struct PlyHeader {
  enum class Format { kAscii, kBinaryLittleEndian, kBinaryBigEndian };
  Format format = Format::kAscii;    ///< the body's encoding
  std::vector<PlyElement> elements;  ///< in file order: the body holds them in this order
  std::size_t vertex = 0;            ///< index of the "vertex" element
  std::size_t axes[3] = {0, 0, 0};   ///< indices of x, y, z among the vertex's properties
  std::size_t body = 0;              ///< byte offset of the body (after "end_header\n")
  std::size_t body_line = 0;         ///< line number of the body's first line (ascii messages)
};

/// \brief Largest PLY header read [bytes].
constexpr std::size_t kMaxPlyHeader = 64 * 1024;

/// \brief Parses and checks the header at the start of \a bytes (a whole PLY file): magic, format,
///        elements (counts <= kMaxPoints, one "vertex"), properties (PLY's scalar types, list
///        lengths of integer type, no repeated name), "comment" and "obj_info" lines ignored, and
///        scalar x, y, z in the vertex. \return false with the reason (and header line) in \a error
bool parsePlyHeader(const std::string& bytes, PlyHeader& header, std::string& error);

}  // namespace detail
}  // namespace io
}  // namespace pcl_terrain
