/// \file las_reader.cpp
/// \brief readLas(): the header checked first (las_header_check.cpp), then the whole file read
/// once and kept; the LasFile accessors; the CRS of the projection VLRs; and the loadCloud() path.

#include "io_detail.h"
#include "las_detail.h"
#include "pcl_terrain/common/cloud_io.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

namespace pcl_terrain {
namespace io {
namespace {

constexpr const char* kProjectionUser = "LASF_Projection";
constexpr std::uint16_t kWktRecord = 2112;
constexpr std::uint16_t kGeoKeyRecord = 34735;

bool hasLazName(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".laz";
}

template <typename T>
T valueAt(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

/// Decodes the header from the file's first bytes; false with the reason for what can be told
/// before the decoded fields are checked: the signature, the size of the fixed part, LAZ.
bool decodeHeader(const std::string& prefix, std::uint64_t file_size, LasHeader& h,
                  std::string& error) {
  if (prefix.size() < 4 || prefix.compare(0, 4, "LASF") != 0) {
    error = "not a LAS file (no LASF signature)";
    return false;
  }
  // The prefix too: a file that shrank since its size was taken must not be read past its end.
  if (file_size < detail::kLasHeaderSize10 || prefix.size() < detail::kLasHeaderSize10) {
    error = "truncated: file of " + std::to_string(file_size) + " bytes is smaller than the " +
            std::to_string(detail::kLasHeaderSize10) + "-byte LAS header";
    return false;
  }
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(prefix.data());
  if (bytes[detail::kPointFormatByte] & detail::kLazBits) {
    error = kLazRefusal;
    return false;
  }
  detail::ByteDecoder in(bytes + 4, prefix.size() - 4);
  const int minor = bytes[25];
  detail::transferHeader(in, h, minor);
  if (minor < 4) {  // one count for every version from here on
    h.point_count = h.legacy_point_count;
    std::copy(h.legacy_points_by_return.begin(), h.legacy_points_by_return.end(),
              h.points_by_return.begin());
  }
  return true;
}

}  // namespace

bool readLas(const std::string& path, LasFile& las, std::string& error) {
  las = LasFile();
  error.clear();
  try {
    std::uint64_t size = 0;
    std::string prefix;
    if (!detail::readHeaderPrefix(path, detail::kLasHeaderSize14, size, prefix, error))
      return false;
    if (hasLazName(path)) {
      error = kLazRefusal;
      return false;
    }
    LasFile f;
    if (!decodeHeader(prefix, size, f.header_, error) ||
        !detail::checkLasHeader(f.header_, size, error))
      return false;
    // Every size in the header now fits the file, so the file's size bounds what is allocated.
    f.bytes_.resize(static_cast<std::size_t>(size));
    std::ifstream in(path, std::ios::binary);
    in.read(reinterpret_cast<char*>(f.bytes_.data()), static_cast<std::streamsize>(size));
    if (!in || static_cast<std::uint64_t>(in.gcount()) != size) {
      error = "read error";
      return false;
    }
    if (!detail::readLasVlrs(f.bytes_, f.header_, f.vlrs_, error)) return false;
    for (const LasVlr& v : f.vlrs_) {
      if (v.user_id != kProjectionUser || v.record_id != kGeoKeyRecord) continue;
      f.geo_keys_.resize(v.data.size() / 2);
      std::memcpy(f.geo_keys_.data(), v.data.data(), f.geo_keys_.size() * 2);
      break;
    }
    f.size_ = static_cast<std::size_t>(f.header_.point_count);
    las = std::move(f);
    return true;
  } catch (const std::bad_alloc&) {
    error = "out of memory";
  } catch (const std::exception& e) {
    error = std::string("read failed: ") + e.what();
  }
  return false;
}

double LasFile::coordinate(std::size_t i, int axis) const {
  // X, Y, Z are the first three int32 of every format.
  return valueAt<std::int32_t>(record(i) + 4 * axis) * header_.scale[axis] + header_.offset[axis];
}

std::uint8_t LasFile::classification(std::size_t i) const {
  const std::uint8_t b = record(i)[classificationByte()];
  return lasIsExtendedFormat(header_.point_format) ? b : b & 31u;
}

std::uint8_t LasFile::returnNumber(std::size_t i) const {
  return record(i)[14] & (lasIsExtendedFormat(header_.point_format) ? 15u : 7u);
}

std::uint8_t LasFile::numberOfReturns(std::size_t i) const {
  const std::uint8_t b = record(i)[14];
  return lasIsExtendedFormat(header_.point_format) ? b >> 4 : (b >> 3) & 7u;
}

std::uint16_t LasFile::intensity(std::size_t i) const {
  return valueAt<std::uint16_t>(record(i) + 12);
}

// GPS time and colour move with the format: the codec's one layout finds them.
double LasFile::gpsTime(std::size_t i) const {
  return point(i).gps_time;
}

std::array<std::uint16_t, 3> LasFile::rgb(std::size_t i) const {
  const LasPoint p = point(i);
  return {p.red, p.green, p.blue};
}

LasPoint LasFile::point(std::size_t i) const {
  return detail::decodeLasRecord(record(i), header_);
}

std::string LasFile::crsWkt() const {
  for (const LasVlr& v : vlrs_) {
    if (v.user_id != kProjectionUser || v.record_id != kWktRecord) continue;
    // The WKT is NUL-terminated; writers pad it.
    const auto end = std::find(v.data.begin(), v.data.end(), std::uint8_t{0});
    return std::string(v.data.begin(), end);
  }
  return "";
}

std::string LasFile::crs() const {
  const std::string wkt = crsWkt();
  if (!wkt.empty()) return wkt;
  return epsg() > 0 ? "EPSG:" + std::to_string(epsg()) : std::string();
}

int LasFile::epsg() const {
  // GeoKeyDirectory: version, revision, minor, key count, then (id, location, count, value).
  // Location 0 means the value is the short itself, as it is for EPSG codes.
  int projected = 0, geographic = 0;
  const std::size_t keys = geo_keys_.size() >= 4 ? geo_keys_[3] : 0;
  for (std::size_t k = 0; k < keys && 4 + 4 * k + 3 < geo_keys_.size(); ++k) {
    const std::uint16_t* key = &geo_keys_[4 + 4 * k];
    if (key[1] != 0) continue;
    if (key[0] == 3072) projected = key[3];
    if (key[0] == 2048) geographic = key[3];
  }
  const auto code = [](int c) { return c == 32767 ? 0 : c; };  // 32767: user-defined
  return code(projected) ? code(projected) : code(geographic);
}

namespace detail {

bool loadLasCloud(const std::string& path, pcl::PointCloud<pcl::PointXYZ>& cloud,
                  std::string& error, Eigen::Vector3d* offset, LasFile* kept) {
  LasFile own;
  LasFile& las = kept ? *kept : own;
  if (!readLas(path, las, error)) return false;
  const auto get = [&las](std::size_t i, double* v) {
    v[0] = las.x(i);
    v[1] = las.y(i);
    v[2] = las.z(i);
  };
  storeXYZ(las.size(), get, cloud, offset);
  cloud.width = static_cast<std::uint32_t>(las.size());
  cloud.height = 1;
  return true;
}

}  // namespace detail
}  // namespace io
}  // namespace pcl_terrain
