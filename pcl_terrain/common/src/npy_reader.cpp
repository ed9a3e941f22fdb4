/// \file npy_reader.cpp
/// \brief NumPy .npy reader (format v1/v2/v3) for float clouds, int32 label arrays and 2-D float
/// grids.

#include "io_detail.h"
#include "pcl_terrain/common/cloud_io.h"

#include <cmath>
#include <cstring>
#include <fstream>

namespace pcl_terrain {
namespace io {
namespace detail {
namespace {

// The cast-free reads below assume a little-endian host, as .npy '<' data is.
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "npy reader assumes a little-endian host");

/// Longest header dictionary we accept [bytes]; NumPy pads it to 64 or so.
constexpr std::size_t kMaxNpyHeader = 1 << 16;

struct NpyArray {
  std::string descr;                 ///< dtype, e.g. "<f4"
  std::vector<std::uint64_t> shape;  ///< dimensions, empty for a scalar
  std::uint64_t data_offset = 0;     ///< first data byte [bytes from file start]
  std::uint64_t data_bytes = 0;      ///< bytes after the header
};

/// Value of 'key' in the header dict: the text after "'key':", spaces skipped.
bool findValue(const std::string& dict, const std::string& key, std::size_t& at) {
  for (const char q : {'\'', '"'}) {
    const std::string needle = std::string(1, q) + key + q;
    std::size_t p = dict.find(needle);
    if (p == std::string::npos) continue;
    p = dict.find(':', p + needle.size());
    if (p == std::string::npos) return false;
    ++p;
    while (p < dict.size() && dict[p] == ' ') ++p;
    at = p;
    return true;
  }
  return false;
}

bool parseDict(const std::string& dict, NpyArray& a, std::string& error) {
  std::size_t at = 0;
  if (!findValue(dict, "descr", at) || at >= dict.size() || (dict[at] != '\'' && dict[at] != '"')) {
    error = "bad .npy header: no 'descr'";
    return false;
  }
  const std::size_t end = dict.find(dict[at], at + 1);
  if (end == std::string::npos) {
    error = "bad .npy header: unterminated 'descr'";
    return false;
  }
  a.descr = dict.substr(at + 1, end - at - 1);
  if (!findValue(dict, "fortran_order", at)) {
    error = "bad .npy header: no 'fortran_order'";
    return false;
  }
  if (dict.compare(at, 4, "True") == 0) {
    error = "Fortran-order .npy arrays are not supported (save with C order)";
    return false;
  }
  if (!findValue(dict, "shape", at) || at >= dict.size() || dict[at] != '(') {
    error = "bad .npy header: no 'shape'";
    return false;
  }
  const std::size_t close = dict.find(')', at);
  if (close == std::string::npos) {
    error = "bad .npy header: unterminated 'shape'";
    return false;
  }
  std::string dims = dict.substr(at + 1, close - at - 1);
  for (char& c : dims)
    if (c == ',') c = ' ';
  for (const std::string& w : splitWords(dims)) {
    std::uint64_t v = 0;
    if (!parseUnsigned(w, v) || v > kMaxPoints * 64) {
      error = "bad .npy header: shape entry '" + w.substr(0, 24) + "'";
      return false;
    }
    a.shape.push_back(v);
  }
  return true;
}

bool readNpyHeader(const std::string& path, NpyArray& a, std::string& error) {
  std::uint64_t file_size = 0;
  std::string prefix;
  if (!readHeaderPrefix(path, 12 + kMaxNpyHeader, file_size, prefix, error)) return false;
  if (prefix.size() < 10 || prefix.compare(0, 6, "\x93NUMPY") != 0) {
    error = "not a .npy file (bad magic)";
    return false;
  }
  const auto byte = [&](std::size_t i) {
    return static_cast<std::uint64_t>(static_cast<unsigned char>(prefix[i]));
  };
  const std::uint64_t major = byte(6);
  std::uint64_t header_len = 0, header_start = 0;
  if (major == 1) {
    header_len = byte(8) | (byte(9) << 8);
    header_start = 10;
  } else if ((major == 2 || major == 3) && prefix.size() >= 12) {
    header_len = byte(8) | (byte(9) << 8) | (byte(10) << 16) | (byte(11) << 24);
    header_start = 12;
  } else {
    error = "unsupported .npy version " + std::to_string(major);
    return false;
  }
  if (header_len > kMaxNpyHeader || header_start + header_len > prefix.size()) {
    error =
        "truncated: .npy header of " + std::to_string(header_len) + " bytes does not fit the file";
    return false;
  }
  if (!parseDict(prefix.substr(header_start, header_len), a, error)) return false;
  a.data_offset = header_start + header_len;
  a.data_bytes = file_size - a.data_offset;
  return true;
}

std::string shapeText(const std::vector<std::uint64_t>& shape) {
  std::string s = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + (shape.size() == 1 ? ",)" : ")");
}

/// Checks that the file holds \a bytes of data, before anything that size is allocated.
bool checkDataBytes(const NpyArray& a, std::uint64_t bytes, std::string& error) {
  if (a.data_bytes < bytes) {
    error = "truncated: .npy header promises " + shapeText(a.shape) + " " + a.descr + " (" +
            std::to_string(bytes) + " bytes), file has " + std::to_string(a.data_bytes) +
            " data bytes";
    return false;
  }
  return true;
}

/// Reads \a bytes data bytes after the header into \a out.
bool readData(const std::string& path, const NpyArray& a, std::uint64_t bytes, void* out,
              std::string& error) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(a.data_offset));
  in.read(static_cast<char*>(out), static_cast<std::streamsize>(bytes));
  if (!in || static_cast<std::uint64_t>(in.gcount()) != bytes) {
    error = "read error in .npy data";
    return false;
  }
  return true;
}

}  // namespace

bool loadNpyCloud(const std::string& path, pcl::PointCloud<pcl::PointXYZ>& cloud,
                  std::string& error, Eigen::Vector3d* offset) {
  NpyArray a;
  if (!readNpyHeader(path, a, error)) return false;
  if (a.descr != "<f4" && a.descr != "<f8") {
    error = "unsupported .npy dtype '" + a.descr.substr(0, 16) +
            "' (need little-endian float32 '<f4' or float64 '<f8')";
    return false;
  }
  if (a.shape.size() != 2 || a.shape[1] < 3) {
    error = "unsupported .npy shape " + shapeText(a.shape) + " (need (N, 3) or (N, >=3))";
    return false;
  }
  const std::uint64_t n = a.shape[0], cols = a.shape[1];
  if (n > kMaxPoints || cols > 1024) {
    error = ".npy shape " + shapeText(a.shape) + " exceeds the limit of " +
            std::to_string(kMaxPoints) + " points x 1024 columns";
    return false;
  }
  const std::uint64_t item = a.descr == "<f4" ? 4 : 8;
  if (!checkDataBytes(a, n * cols * item, error)) return false;
  std::vector<unsigned char> raw(static_cast<std::size_t>(n * cols * item));
  if (!readData(path, a, raw.size(), raw.data(), error)) return false;

  const auto get = [&](std::size_t i, double* v) {
    for (int c = 0; c < 3; ++c) {
      const unsigned char* p = raw.data() + (i * cols + c) * item;
      if (item == 4) {
        float f;
        std::memcpy(&f, p, 4);
        v[c] = f;
      } else {
        std::memcpy(&v[c], p, 8);
      }
    }
  };
  storeXYZ(static_cast<std::size_t>(n), get, cloud, offset);
  cloud.width = static_cast<std::uint32_t>(n);
  cloud.height = 1;
  return true;
}

}  // namespace detail

bool loadNpyInt32(const std::string& path, std::vector<std::int32_t>& values, std::string& error) {
  values.clear();
  error.clear();
  detail::NpyArray a;
  if (!detail::readNpyHeader(path, a, error)) return false;
  if (a.descr != "<i4") {
    error =
        "unsupported .npy dtype '" + a.descr.substr(0, 16) + "' (need little-endian int32 '<i4')";
    return false;
  }
  std::uint64_t n = 0;
  if (a.shape.size() == 1) {
    n = a.shape[0];
  } else if (a.shape.size() == 2 && (a.shape[1] == 1 || a.shape[0] == 1)) {
    n = a.shape[0] * a.shape[1];
  } else {
    error = "unsupported .npy shape " + detail::shapeText(a.shape) + " (need (N,) or (N, 1))";
    return false;
  }
  if (n > kMaxPoints) {
    error = ".npy array of " + std::to_string(n) + " values exceeds the limit of " +
            std::to_string(kMaxPoints);
    return false;
  }
  if (!detail::checkDataBytes(a, n * 4, error)) return false;
  std::vector<std::int32_t> tmp(static_cast<std::size_t>(n));
  if (!detail::readData(path, a, n * 4, tmp.data(), error)) return false;
  values.swap(tmp);
  return true;
}

bool loadNpyGrid(const std::string& path, std::uint64_t max_dim, std::uint64_t& rows,
                 std::uint64_t& cols, std::vector<double>& values, std::string& error) {
  values.clear();
  error.clear();
  rows = cols = 0;
  detail::NpyArray a;
  if (!detail::readNpyHeader(path, a, error)) return false;
  if (a.descr != "<f4" && a.descr != "<f8") {
    error = "unsupported .npy dtype '" + a.descr.substr(0, 16) +
            "' (need little-endian float32 '<f4' or float64 '<f8')";
    return false;
  }
  if (a.shape.size() != 2) {
    error =
        "unsupported .npy shape " + detail::shapeText(a.shape) + " (need a 2-D grid (rows, cols))";
    return false;
  }
  if (a.shape[0] > max_dim || a.shape[1] > max_dim) {
    error = ".npy grid " + detail::shapeText(a.shape) + " exceeds the limit of " +
            std::to_string(max_dim) + " per axis";
    return false;
  }
  const std::uint64_t n = a.shape[0] * a.shape[1], item = a.descr == "<f4" ? 4 : 8;
  if (!detail::checkDataBytes(a, n * item, error)) return false;
  std::vector<unsigned char> raw(static_cast<std::size_t>(n * item));
  if (!detail::readData(path, a, raw.size(), raw.data(), error)) return false;
  std::vector<double> tmp(static_cast<std::size_t>(n));
  for (std::size_t k = 0; k < tmp.size(); ++k) {
    if (item == 4) {
      float f;
      std::memcpy(&f, raw.data() + 4 * k, 4);
      tmp[k] = f;
    } else {
      std::memcpy(&tmp[k], raw.data() + 8 * k, 8);
    }
  }
  rows = a.shape[0];
  cols = a.shape[1];
  values.swap(tmp);
  return true;
}

}  // namespace io
}  // namespace pcl_terrain
