#pragma once
/// \file cloud_io.h
/// \brief Reading and writing point clouds for the command-line tools, safe on any input file.
///
/// PCL 1.13 crashes on random bytes or empty .pcd files, allocates ~11 GB for a header that
/// claims 1e9 points, silently accepts clouds without x/y/z
/// (../shared/reference/pcl-io-pitfalls.md), takes binary data starting with "FIELDS" for header
/// lines (segfault), reads compressed clouds with a "_" padding field at the wrong stride and ascii
/// words as zeros. So PCD files are read here by our own header check and body reader; everything
/// validates the file itself, never throws, bounds every allocation by the file's size, and reports
/// a short readable reason
/// ("truncated: ...", "no x/y/z fields (fields: a b c)") that the caller prefixes with the file
/// name.

#include <pcl_terrain/common/atomic_write.h>
#include <pcl_terrain/common/coordinate_range.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace pcl_terrain {
namespace io {

class LasFile;

/// \brief Largest point count any loader accepts (a header claiming more is rejected before
/// allocation).
constexpr std::uint64_t kMaxPoints = 200000000ULL;

/// \brief Largest headerless sweep file (KITTI .bin, nuScenes .pcd.bin) loadCloud() reads [points]
/// (10 M, 160 MB of KITTI records): one sensor sweep, and the largest spinning lidars give about
/// 0.3 M points a sweep. Checked by the file size before anything is allocated, so 3 GB of zeros is
/// refused rather than read as 187 M points at the origin (issue 30).
constexpr std::uint64_t kMaxSweepPoints = 10000000ULL;

/// \brief Decode budget of a binary_compressed PCD, floor [bytes] (192 MiB). What decoding holds at
/// once (the expanded block plus the interleaved points, or those plus the cloud at 16 bytes a
/// point) may not exceed max(kCompressedDecodeFloor, kCompressedDecodeRatio x the file's size), so
/// a tool's peak RSS (with its ~40-60 MB of libraries) stays under max(256 MB, 4x the input).
/// Refused before anything is allocated.
constexpr std::uint64_t kCompressedDecodeFloor = std::uint64_t{192} << 20;
/// \brief Decode budget of a binary_compressed PCD relative to its file size (see above).
constexpr double kCompressedDecodeRatio = 3.5;

/// \brief Largest PLY file loadCloud() reads [bytes] (4 GiB): a PLY is read whole into memory once
/// and header and body are parsed from that one copy, so the file cannot change between the check
/// and the read.
constexpr std::size_t kMaxPlyFileBytes = std::size_t{4} << 30;

/// \brief The name endings loadCloud() takes, for directory searches (".bin" also covers
/// nuScenes' ".pcd.bin"). ".laz" is among them so that a directory of LAZ tiles is reported file
/// by file with the reason (loadCloud refuses them) rather than skipped in silence.
inline const std::vector<std::string>& cloudExtensions() {
  static const std::vector<std::string> extensions{".pcd", ".ply", ".bin", ".npy", ".las", ".laz"};
  return extensions;
}

/// \brief The formats loadCloud() reads, as help texts name them.
constexpr const char* kCloudFormatsHelp =
    "PCD, PLY, KITTI .bin, nuScenes .pcd.bin, NumPy .npy or LAS 1.0-1.4 .las";

/// \brief Loads x, y, z of a cloud, choosing the reader by the (case-insensitive) file extension.
///
/// - `.pcd`: ascii, binary, binary_compressed; any fields as long as x, y, z (float32 or float64)
///   exist; width/height and the sensor pose are kept, so organised clouds stay organised.
/// - `.ply`: ascii, binary_little_endian or binary_big_endian, read by our own reader (PCL's
///   PLYReader is not used); the vertex element's x, y, z of any PLY scalar type in any property
///   order; other properties (colours, normals, lists) and other elements before the vertices
///   (camera, ...) skipped by their declared types, those after them not read; "comment" and
///   "obj_info" lines ignored (the cloud is never organised by obj_info); the vertex count checked
///   against the bytes left before anything is allocated; ascii: one record per line, every value a
///   number of its type, messages name the line.
/// - `.bin`: KITTI Velodyne, little-endian float32 x, y, z, intensity (16 bytes per point).
/// - `.pcd.bin`: nuScenes sweep, little-endian float32 x, y, z, intensity, ring (20 bytes per
/// point).
/// - `.npy`: NumPy v1/v2/v3, little-endian float32 or float64, C order, shape (N, >=3): columns
/// 0-2.
/// - `.las`: LAS 1.0-1.4, point formats 0-10, scale and offset applied in double (las_file.h for
///   every field); `.laz` and LAS with the compression bit are refused with kLazRefusal. \param[in]
///   path file to read \param[out] cloud the points [m]; cleared on failure
/// \param[out] error the reason on failure, empty on success
/// \return true on success; an empty cloud (0 points) is a success, the caller decides what it
/// means \note NaN points are kept (organised no-returns); is_dense says whether there are any.
/// \note A headerless `.bin` of other records (e.g. SUN RGB-D's 6 floats) whose size happens to be
///       a multiple of 16 cannot be told from KITTI and is read as x, y, z, intensity.
/// \note A binary_compressed block may claim at most 88 times its compressed size (LZF's own
///       limit), and its decoding must fit the decode budget (kCompressedDecodeFloor,
///       kCompressedDecodeRatio), so a small file cannot reserve gigabytes; ascii values must be
///       numbers that fit their field's type, and the row count must equal POINTS.
bool loadCloud(const std::string& path, pcl::PointCloud<pcl::PointXYZ>& cloud, std::string& error);

/// \brief loadCloud() that re-centres georeferenced clouds: if a finite coordinate exceeds
/// kLargeCoordinate (UTM, ECEF-like offsets), the bounding-box centre is subtracted in double
/// precision before the values become float32 (coordinate_range.h). offset receives what was
/// subtracted (zero if nothing was); world coordinates are cloud + offset.
bool loadCloud(const std::string& path, pcl::PointCloud<pcl::PointXYZ>& cloud, std::string& error,
               Eigen::Vector3d* offset);

/// \brief The load every tool does: loadCloud() with re-centring, then false with a reason for an
/// empty cloud or an infinite or absurd (beyond kAbsurdCoordinate, in world coordinates)
/// coordinate. A cloud without a finite point is returned: degenerate clouds are insufficient data
/// (degenerate_cloud.h), not bad files.
bool loadCheckedCloud(const std::string& path, pcl::PointCloud<pcl::PointXYZ>& cloud,
                      Eigen::Vector3d& offset, std::string& error);

/// \brief loadCheckedCloud() that hands back, for a LAS input, the file it read (records, VLRs,
/// CRS) in \a las, so that outputs made from it (a classified copy, a raster's CRS) do not read the
/// file again; \a las is left empty for other formats.
bool loadCheckedCloud(const std::string& path, pcl::PointCloud<pcl::PointXYZ>& cloud,
                      Eigen::Vector3d& offset, std::string& error, LasFile& las);

/// \brief The load of the frame-by-frame tools (stepfield, map): loadCloud() without re-centring,
/// then false with "absurd coordinates: ..." for a coordinate beyond kAbsurdCoordinate. A frame
/// with no finite point is accepted: a blinded sensor gives a frame without data, not a bad file.
bool loadFrameCloud(const std::string& path, pcl::PointCloud<pcl::PointXYZ>& cloud,
                    std::string& error);

/// \brief Loads a NumPy int32 array of shape (N), (N, 1) or (1, N), e.g. SemanticKITTI per-point
/// labels. \param[out] values the N values in file order; cleared on failure \return false with a
/// reason in \a error for anything but little-endian int32 ('<i4') C-order data
bool loadNpyInt32(const std::string& path, std::vector<std::int32_t>& values, std::string& error);

/// \brief Loads a NumPy 2-D float array (a height grid, DEM) of shape (rows, cols), C order.
/// \param[in] max_dim largest rows or cols accepted [count], checked before anything is allocated
/// \param[out] values rows * cols values, row-major as in the file (float32 widened to double);
/// cleared on failure \return false with a reason in \a error for anything but little-endian
/// float32 ('<f4') or float64 ('<f8') C-order 2-D data within max_dim, or a truncated file
bool loadNpyGrid(const std::string& path, std::uint64_t max_dim, std::uint64_t& rows,
                 std::uint64_t& cols, std::vector<double>& values, std::string& error);

/// \brief Validates a PCD file's header against the file without reading the data, so it is safe
///        to hand the file to pcl::io::loadPCDFile afterwards.
///
/// Checks: magic/keys, FIELDS/SIZE/TYPE/COUNT consistency, fields x, y, z present,
/// WIDTH*HEIGHT == POINTS, POINTS <= kMaxPoints, and that the data section is large enough
/// (binary: POINTS * point size; binary_compressed: the two size words and at most 88x
/// expansion; ascii: 2 bytes per value), and that binary data does not begin with a header
/// keyword (PCL would crash on it). It does not parse the values: loadCloud() does.
/// \return true if the header is consistent; otherwise false with the reason in \a error
bool checkPcdHeader(const std::string& path, std::string& error);

/// \brief Finds a finite coordinate with magnitude above \a limit_m, or an infinite one.
/// \param[in] limit_m largest plausible |x|, |y|, |z| [m], e.g. 1e6
/// \param[out] reason e.g. "point 17 has |z| = 3.2e+07 m (limit 1e+06 m)" when true, empty
/// otherwise \return true if some point is absurd; NaN points are ignored (they mean "no return")
bool hasAbsurdCoordinates(const pcl::PointCloud<pcl::PointXYZ>& cloud, double limit_m,
                          std::string& reason);

}  // namespace io
}  // namespace pcl_terrain
