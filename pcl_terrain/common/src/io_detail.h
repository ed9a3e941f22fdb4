#pragma once
/// \file io_detail.h
/// \brief Helpers shared by the reader files of cloud_io; not installed, not part of the API.

#include <pcl_terrain/common/coordinate_range.h>
#include <pcl_terrain/common/las_file.h>

#include <pcl/PCLPointCloud2.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <system_error>
#include <vector>

namespace pcl_terrain {
namespace io {
namespace detail {

/// \brief One FIELDS entry of a PCD header with its place in a binary point.
struct PcdField {
  std::string name;          ///< field name; "_" is padding
  std::uint32_t size = 0;    ///< bytes per value: 1, 2, 4 or 8
  char type = 'F';           ///< 'F' float, 'I' signed, 'U' unsigned integer
  std::uint32_t count = 1;   ///< values per point
  std::uint32_t offset = 0;  ///< byte offset inside a binary point
};

/// \brief What checkPcdHeader() learnt from a PCD header.
struct PcdHeader {
  std::vector<std::string> fields;     ///< field names in file order
  std::vector<PcdField> layout;        ///< the fields with sizes, types, counts and offsets
  std::uint64_t width = 0;             ///< points per row
  std::uint64_t height = 0;            ///< rows (1 = unorganised)
  std::uint64_t points = 0;            ///< WIDTH * HEIGHT
  std::uint64_t point_size = 0;        ///< bytes per point in binary data
  std::string data;                    ///< "ascii", "binary" or "binary_compressed"
  std::uint64_t data_offset = 0;       ///< byte offset of the data section in the file
  std::uint64_t file_size = 0;         ///< bytes
  std::uint64_t values_per_point = 0;  ///< sum of COUNT over the fields
  double viewpoint[7] = {0, 0, 0, 1, 0, 0, 0};  ///< VIEWPOINT tx ty tz qw qx qy qz
};

/// \brief Reads the data section of a PCD whose header parsePcdHeader() accepted into a blob
///        (fields in file order, point_step = header.point_size), never trusting the data:
///        ascii values are parsed strictly, LZF blocks are bounds-checked.
bool readPcdBody(const std::string& path, const PcdHeader& header, pcl::PCLPointCloud2& blob,
                 std::string& error);

/// \brief Most bytes one LZF byte can expand to (a 3-byte back-reference copies 264 bytes).
constexpr std::uint64_t kMaxLzfExpansion = 88;

/// \brief Decompresses an LZF block into exactly \a out_size bytes.
/// \return false with the reason ("back-reference before the start", "ends inside a literal",
///         "expands beyond ...", "yields N bytes") on any malformed stream
bool lzfDecompress(const std::uint8_t* in, std::size_t in_size, std::uint8_t* out,
                   std::size_t out_size, std::string& error);

/// \brief LZF-compresses \a in_size bytes (lzf_compress.cpp); lzfDecompress() restores them.
std::vector<std::uint8_t> lzfCompress(const std::uint8_t* in, std::size_t in_size);

/// \brief Parses and validates a PCD header against the file size (see checkPcdHeader()).
bool parsePcdHeader(const std::string& path, PcdHeader& header, std::string& error);

/// \brief Size of a regular file [bytes]; false with "file not found", "not a regular file"
/// otherwise.
bool regularFileSize(const std::string& path, std::uint64_t& size, std::string& error);

/// \brief True for the errors that mean "no such file" (ENOENT, ENOTDIR); every other error of a
/// path (ENAMETOOLONG, ELOOP, EACCES) is reported with the OS's own words (ec.message()).
bool isNotFound(const std::error_code& ec);

/// \brief Reads up to \a max_bytes from the start of a file.
bool readPrefix(const std::string& path, std::size_t max_bytes, std::string& bytes,
                std::string& error);

/// \brief The first step of every reader: a regular, non-empty file; its size and first \a
/// max_bytes.
bool readHeaderPrefix(const std::string& path, std::size_t max_bytes, std::uint64_t& file_size,
                      std::string& prefix, std::string& error);

/// \brief Stores n points into cloud (resized; width and height are the caller's), for readers that
/// can only walk their points in order: walk(use) calls use(i, xyz) for i = 0 .. n-1 with the
/// point in double precision and returns false (leaving its reason) if the data is bad; it is
/// called twice when re-centring. With offset given, large coordinates are re-centred before the
/// cast to float (CoordinateRange::recentringOffset(), written to *offset); without, they are
/// stored as read. \return what the walks returned
template <class Walk>
bool storeWalkedXYZ(std::size_t n, const Walk& walk, pcl::PointCloud<pcl::PointXYZ>& cloud,
                    Eigen::Vector3d* offset) {
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  if (offset) {
    CoordinateRange range;
    if (!walk([&](std::size_t i, const double* v) { range.add(i, v[0], v[1], v[2]); }))
      return false;
    shift = range.recentringOffset();
    *offset = shift;
  }
  cloud.resize(n);
  bool dense = true;
  const bool ok = walk([&](std::size_t i, const double* v) {
    pcl::PointXYZ& p = cloud[i];
    p.x = static_cast<float>(v[0] - shift.x());
    p.y = static_cast<float>(v[1] - shift.y());
    p.z = static_cast<float>(v[2] - shift.z());
    dense = dense && std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  });
  cloud.is_dense = dense;
  return ok;
}

/// \brief storeWalkedXYZ() for readers with random access: get(i, xyz) reads point i.
template <class Get>
void storeXYZ(std::size_t n, const Get& get, pcl::PointCloud<pcl::PointXYZ>& cloud,
              Eigen::Vector3d* offset) {
  storeWalkedXYZ(
      n,
      [&](auto&& use) {
        double v[3];
        for (std::size_t i = 0; i < n; ++i) {
          get(i, v);
          use(i, v);
        }
        return true;
      },
      cloud, offset);
}

/// \brief Copies x, y, z (float32 or float64) out of a PCL blob, keeping width and height (offset:
/// see storeXYZ).
bool blobToXYZ(const pcl::PCLPointCloud2& blob, pcl::PointCloud<pcl::PointXYZ>& cloud,
               std::string& error, Eigen::Vector3d* offset = nullptr);

/// \brief Reads a file of little-endian float32 records of \a floats_per_point values, x y z first.
bool loadFloatRecords(const std::string& path, std::size_t floats_per_point,
                      const char* format_name, pcl::PointCloud<pcl::PointXYZ>& cloud,
                      std::string& error, Eigen::Vector3d* offset = nullptr);

/// \brief Loads a NumPy float32/float64 (N, >=3) array as a cloud.
bool loadNpyCloud(const std::string& path, pcl::PointCloud<pcl::PointXYZ>& cloud,
                  std::string& error, Eigen::Vector3d* offset = nullptr);

/// \brief Reads a PLY file once into memory and loads its vertices with our own reader
/// (ply_reader.cpp).
bool loadPlyCloud(const std::string& path, pcl::PointCloud<pcl::PointXYZ>& cloud,
                  std::string& error, Eigen::Vector3d* offset = nullptr);

/// \brief Loads an uncompressed LAS file as a cloud (readLas(), scale and offset in double, then
/// storeXYZ()); with \a kept, the file read stays there (its records, VLRs and CRS).
bool loadLasCloud(const std::string& path, pcl::PointCloud<pcl::PointXYZ>& cloud,
                  std::string& error, Eigen::Vector3d* offset = nullptr, LasFile* kept = nullptr);

/// \brief Parses a whole string as an unsigned decimal integer; false on sign, junk or overflow.
bool parseUnsigned(const std::string& text, std::uint64_t& value);

/// \brief True for the PCD header keywords (VERSION, FIELDS, ..., DATA).
bool isKey(const std::string& word);

/// \brief Splits on spaces, tabs and carriage returns, dropping empty tokens.
std::vector<std::string> splitWords(const std::string& line);

}  // namespace detail
}  // namespace io
}  // namespace pcl_terrain
