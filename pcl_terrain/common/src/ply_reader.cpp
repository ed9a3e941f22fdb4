/// \file ply_reader.cpp
/// \brief PLY loading by our own reader from one in-memory copy of the file (issue 30): the header
///        check and the parser look at the same bytes, and PCL's PLYReader (which asserted, let
///        colour properties overwrite x and read "obj_info" as the cloud's size) is not used.

#include "io_detail.h"
#include "ply_detail.h"

#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/common/text_file.h>

#include <charconv>
#include <cmath>
#include <cstring>

namespace pcl_terrain {
namespace io {
namespace detail {
namespace {

using Format = PlyHeader::Format;

bool hostIsLittleEndian() {
  const std::uint16_t one = 1;
  std::uint8_t first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

/// The number that the bytes at p (already in host order) are as type t.
double scalarValue(const PlyScalar& t, const std::uint8_t* p) {
  if (t.is_float) {
    if (t.size == 4) {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
    double d;
    std::memcpy(&d, p, 8);
    return d;
  }
  std::uint64_t u = 0;
  std::memcpy(&u, p, t.size);  // little-endian host: the low bytes
  if (!t.is_signed) return static_cast<double>(u);
  const int shift = 64 - 8 * t.size;
  return static_cast<double>(static_cast<std::int64_t>(u << shift) >> shift);
}

/// Binary records, bounds-checked: every read either fits in the buffer or fails with a reason.
class BinaryWalker {
 public:
  BinaryWalker(const std::string& bytes, std::size_t pos, bool big_endian)
      : data_(reinterpret_cast<const std::uint8_t*>(bytes.data())),
        size_(bytes.size()),
        pos_(pos),
        swap_(big_endian == hostIsLittleEndian()) {}

  std::size_t pos() const { return pos_; }
  std::size_t left() const { return size_ - pos_; }

  /// Reads (or with out == nullptr, skips) one scalar.
  bool scalar(const PlyScalar& t, double* out) {
    if (left() < t.size) return false;
    if (out) {
      std::uint8_t b[8];
      std::memcpy(b, data_ + pos_, t.size);
      if (swap_)
        for (int i = 0; i < t.size / 2; ++i) std::swap(b[i], b[t.size - 1 - i]);
      *out = scalarValue(t, b);
    }
    pos_ += t.size;
    return true;
  }

  /// Walks one record of e, storing the vertex axes' values in v when axes is given.
  bool record(const PlyElement& e, const std::size_t* axes, double* v, std::string& error) {
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
      const PlyProperty& p = e.properties[k];
      if (!p.is_list) {
        double* out = nullptr;
        for (int a = 0; axes && a < 3; ++a)
          if (axes[a] == k) out = &v[a];
        if (!scalar(p.value, out)) return ended(error);
        continue;
      }
      double n = 0;
      if (!scalar(p.length, &n)) return ended(error);
      if (n < 0) {
        error = "corrupt: list '" + p.name.substr(0, 32) + "' of element " + e.name.substr(0, 32) +
                " has a negative length";
        return false;
      }
      if (n * p.value.size > static_cast<double>(left())) return ended(error);
      pos_ += static_cast<std::size_t>(n) * p.value.size;
    }
    return true;
  }

  /// Skips all records of e (elements before the vertices), by size if they have no list.
  bool skip(const PlyElement& e, std::string& error) {
    if (!e.has_list) {
      if (e.count * e.fixed_bytes > left()) return ended(error);
      pos_ += e.count * e.fixed_bytes;
      return true;
    }
    for (std::uint64_t i = 0; i < e.count; ++i)
      if (!record(e, nullptr, nullptr, error)) return false;
    return true;
  }

 private:
  bool ended(std::string& error) const {
    error = "truncated: the PLY data ends inside a record (at byte " + std::to_string(pos_) + ")";
    return false;
  }
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_;
  bool swap_;
};

/// Ascii records: one per line, values separated by blanks, every value a number of its type.
class AsciiWalker {
 public:
  AsciiWalker(const std::string& bytes, std::size_t pos, std::size_t line)
      : s_(bytes), pos_(pos), line_(line) {}

  std::size_t left() const { return s_.size() - pos_; }

  bool record(const PlyElement& e, const std::size_t* axes, double* v, std::string& error) {
    // Blank lines between records are allowed.
    while (pos_ < s_.size() && isSpace(s_[pos_])) {
      if (s_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ == s_.size()) {
      error = "truncated: the ascii PLY data ends before the last record of element " +
              e.name.substr(0, 32);
      return false;
    }
    std::size_t values = 0;
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
      const PlyProperty& p = e.properties[k];
      double x = 0;
      if (!value(p.is_list ? p.length : p.value, p.name, values, x, error)) return false;
      for (int a = 0; axes && a < 3; ++a)
        if (axes[a] == k) v[a] = x;
      if (!p.is_list) continue;
      if (x < 0) {
        error = at() + "list '" + p.name.substr(0, 32) + "' has a negative length";
        return false;
      }
      // Every item takes at least two bytes: a bound before a loop of claimed length.
      if (x > static_cast<double>(left())) {
        error = at() + "list '" + p.name.substr(0, 32) + "' claims more items than the file holds";
        return false;
      }
      const std::size_t items = static_cast<std::size_t>(x);
      double item = 0;
      for (std::size_t j = 0; j < items; ++j)
        if (!value(p.value, p.name, values, item, error)) return false;
    }
    skipBlanks();
    if (pos_ < s_.size() && s_[pos_] != '\n') {
      error = at() + "more values than element " + e.name.substr(0, 32) + " declares (" +
              std::to_string(values) + ")";
      return false;
    }
    return true;
  }

  bool skip(const PlyElement& e, std::string& error) {
    for (std::uint64_t i = 0; i < e.count; ++i)
      if (!record(e, nullptr, nullptr, error)) return false;
    return true;
  }

 private:
  static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
  std::string at() const { return "corrupt: line " + std::to_string(line_) + ": "; }
  void skipBlanks() {
    while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\r')) ++pos_;
  }

  /// The next value on this line, as type t (integers must be whole and in range).
  bool value(const PlyScalar& t, const std::string& name, std::size_t& values, double& out,
             std::string& error) {
    skipBlanks();
    std::size_t end = pos_;
    while (end < s_.size() && !isSpace(s_[end])) ++end;
    if (end == pos_) {
      error = at() + "ends after " + std::to_string(values) + " values (property '" +
              name.substr(0, 32) + "' missing)";
      return false;
    }
    const char* first = s_.data() + pos_ + (s_[pos_] == '+' ? 1 : 0);
    const auto [stop, ec] = std::from_chars(first, s_.data() + end, out);
    const std::string word = s_.substr(pos_, std::min<std::size_t>(end - pos_, 32));
    if (ec != std::errc() || stop != s_.data() + end) {
      error = at() + "'" + word + "' (property '" + name.substr(0, 32) + "') is not a number";
      return false;
    }
    if (!t.is_float) {
      const double hi = std::ldexp(1.0, 8 * t.size - (t.is_signed ? 1 : 0));
      const double lo = t.is_signed ? -hi : 0.0;
      if (!(out >= lo && out < hi) || std::floor(out) != out) {
        error = at() + "'" + word + "' (property '" + name.substr(0, 32) +
                "') is not a whole number in range of its type";
        return false;
      }
    }
    pos_ = end;
    ++values;
    return true;
  }

  const std::string& s_;
  std::size_t pos_;
  std::size_t line_;
};

/// Skips the elements before the vertices, checks the vertex count against the bytes left (before
/// anything is allocated), then stores the vertices (storeWalkedXYZ).
template <class Walker>
bool readVertices(Walker walker, const PlyHeader& h, std::size_t min_bytes_per_vertex,
                  pcl::PointCloud<pcl::PointXYZ>& cloud, std::string& error,
                  Eigen::Vector3d* offset) {
  for (std::size_t e = 0; e < h.vertex; ++e)
    if (!walker.skip(h.elements[e], error)) return false;
  const PlyElement& v = h.elements[h.vertex];
  if (v.count * min_bytes_per_vertex > walker.left() + 1) {
    error = "truncated: PLY header promises " + std::to_string(v.count) + " vertices, file has " +
            std::to_string(walker.left()) + " bytes for them";
    return false;
  }
  const auto walk = [&](auto&& use) {  // `walker` stays at the first vertex: each walk copies it
    Walker w = walker;
    double xyz[3] = {0, 0, 0};
    for (std::uint64_t i = 0; i < v.count; ++i) {
      if (!w.record(v, h.axes, xyz, error)) {
        error += " (vertex " + std::to_string(i) + ")";
        return false;
      }
      use(static_cast<std::size_t>(i), xyz);
    }
    return true;
  };
  return storeWalkedXYZ(static_cast<std::size_t>(v.count), walk, cloud, offset);
}

}  // namespace

bool loadPlyCloud(const std::string& path, pcl::PointCloud<pcl::PointXYZ>& cloud,
                  std::string& error, Eigen::Vector3d* offset) {
  std::string bytes;
  if (!readTextFile(path, bytes, error, kMaxPlyFileBytes)) return false;
  if (bytes.empty()) {
    error = "empty file";
    return false;
  }
  PlyHeader h;
  if (!parsePlyHeader(bytes, h, error)) return false;
  const PlyElement& v = h.elements[h.vertex];
  if (h.format == Format::kAscii)
    return readVertices(AsciiWalker(bytes, h.body, h.body_line), h, 2 * v.properties.size(), cloud,
                        error, offset);
  return readVertices(BinaryWalker(bytes, h.body, h.format == Format::kBinaryBigEndian), h,
                      v.fixed_bytes, cloud, error, offset);
}

}  // namespace detail
}  // namespace io
}  // namespace pcl_terrain
