#pragma once
/// \file las_file.h
/// \brief ASPRS LAS 1.0-1.4 files (uncompressed): the public header block, the (extended) variable
/// length records, the points with scale and offset applied in double precision, and a classified
/// copy that differs from its input only in the classification bits.
///
/// Survey tiles carry UTM or national grid coordinates as scaled int32 with a double offset
/// (0.01 or 0.001 m): float32 holds them only to 0.5 m, so everything here stays double and the
/// caller decides when to re-centre (loadCloud does, like its other readers). A file is read once
/// and kept byte for byte, so writeClassifiedLas() can give survey users their own file back with
/// only the classes changed. LAZ is refused: Debian 12 has no LASzip, and decoding it ourselves
/// would be a second, unreviewed decompressor.

#include <pcl_terrain/common/las_point.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace pcl_terrain {
namespace io {

/// \brief What readLas() and loadCloud() say for a LAZ file or a LAS with the compression bit.
constexpr const char* kLazRefusal =
    "compressed LAS (LAZ) is not read; convert it with laszip or PDAL first";

/// \brief The public header block, every field of LAS 1.4 in file order (1.3 and 1.4 fields are
/// zero in older versions).
struct LasHeader {
  std::uint16_t file_source_id = 0;           ///< flight line or source id of the file
  std::uint16_t global_encoding = 0;          ///< bit 0 GPS time type, bit 4 WKT CRS (1.4)
  std::array<std::uint8_t, 16> project_id{};  ///< project GUID, the 16 bytes as stored
  std::uint8_t version_major = 1;             ///< 1
  std::uint8_t version_minor = 4;             ///< 0-4
  std::string system_identifier;              ///< at most 32 characters
  std::string generating_software;            ///< at most 32 characters
  std::uint16_t creation_day = 0;             ///< day of the year, 1-366
  std::uint16_t creation_year = 0;            ///< four digits
  std::uint16_t header_size = 0;              ///< [bytes]: 227 (1.0-1.2), 235 (1.3), 375 (1.4)
  std::uint32_t offset_to_point_data = 0;     ///< first point record [bytes from file start]
  std::uint32_t number_of_vlrs = 0;           ///< variable length records after the header
  std::uint8_t point_format = 0;              ///< 0-10, the compression bits removed
  std::uint16_t point_record_length = 0;      ///< [bytes], >= the format's standard length
  std::uint32_t legacy_point_count = 0;       ///< 32-bit count (0 in 1.4 for formats 6-10)
  std::array<std::uint32_t, 5> legacy_points_by_return{};  ///< 32-bit counts of returns 1-5
  std::array<double, 3> scale{{0.01, 0.01, 0.01}};         ///< x, y, z scale [m per unit]
  std::array<double, 3> offset{};                          ///< x, y, z offset [m]
  std::array<double, 3> max{};                             ///< largest x, y, z [m]
  std::array<double, 3> min{};                             ///< smallest x, y, z [m]
  std::uint64_t start_of_waveform_data = 0;                ///< 1.3+: internal waveform data [bytes]
  std::uint64_t start_of_first_evlr = 0;             ///< 1.4: first EVLR [bytes from file start]
  std::uint32_t number_of_evlrs = 0;                 ///< 1.4: extended VLRs after the point data
  std::uint64_t point_count = 0;                     ///< points (1.4's 64-bit count; older: legacy)
  std::array<std::uint64_t, 15> points_by_return{};  ///< 64-bit counts of returns 1-15
};

/// \brief One variable length record (after the header) or extended one (1.4, after the points).
struct LasVlr {
  std::uint16_t reserved = 0;      ///< 0
  std::string user_id;             ///< at most 16 characters, e.g. "LASF_Projection"
  std::uint16_t record_id = 0;     ///< e.g. 2112 OGC WKT, 34735 GeoKeyDirectory
  std::string description;         ///< at most 32 characters
  std::vector<std::uint8_t> data;  ///< the payload (a VLR holds at most 65535 bytes)
  bool extended = false;           ///< an EVLR (60-byte header, 64-bit length)
};

/// \brief A LAS file as read by readLas(): decoded header and records plus all its bytes.
class LasFile {
 public:
  /// \brief The public header block as decoded.
  const LasHeader& header() const { return header_; }
  /// \brief The VLRs in file order, then the EVLRs (extended = true).
  const std::vector<LasVlr>& vlrs() const { return vlrs_; }
  /// \brief Number of points.
  std::size_t size() const { return size_; }
  /// \brief World x of point i: integer * scale + offset in double [m]; i < size().
  double x(std::size_t i) const { return coordinate(i, 0); }
  /// \brief World y of point i [m].
  double y(std::size_t i) const { return coordinate(i, 1); }
  /// \brief World z of point i [m].
  double z(std::size_t i) const { return coordinate(i, 2); }
  /// \brief ASPRS class of point i: 0-31 (formats 0-5, flag bits removed) or 0-255 (6-10).
  std::uint8_t classification(std::size_t i) const;
  /// \brief Return number of point i (1-7 or 1-15).
  std::uint8_t returnNumber(std::size_t i) const;
  /// \brief Number of returns of point i's pulse.
  std::uint8_t numberOfReturns(std::size_t i) const;
  /// \brief Intensity of point i [sensor units].
  std::uint16_t intensity(std::size_t i) const;
  /// \brief True if the point format has a GPS time.
  bool hasGpsTime() const { return lasHasGpsTime(header_.point_format); }
  /// \brief GPS time of point i [s]; 0 for formats without one.
  double gpsTime(std::size_t i) const;
  /// \brief True if the point format has red, green, blue.
  bool hasRgb() const { return lasHasRgb(header_.point_format); }
  /// \brief Red, green, blue of point i [0-65535]; zeros for formats without colour.
  std::array<std::uint16_t, 3> rgb(std::size_t i) const;
  /// \brief Every field of point i.
  LasPoint point(std::size_t i) const;

  /// \brief The OGC WKT of the "LASF_Projection" 2112 (E)VLR; empty if the file has none.
  std::string crsWkt() const;
  /// \brief The GeoKeyDirectory (34735) as its unsigned shorts; empty if the file has none.
  const std::vector<std::uint16_t>& geoKeys() const { return geo_keys_; }
  /// \brief EPSG code of ProjectedCSTypeGeoKey (3072), else GeographicTypeGeoKey (2048), from
  /// the GeoKeyDirectory; 0 if neither is there or it is user-defined (32767).
  int epsg() const;
  /// \brief The file's CRS as GDAL takes it: crsWkt(), else "EPSG:<epsg()>", else "" (none).
  std::string crs() const;

  /// \brief All bytes of the file as read: header, VLRs, points, then whatever follows them.
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  /// \brief Record i's bytes (point_record_length of them) inside bytes().
  const std::uint8_t* record(std::size_t i) const {
    return bytes_.data() + header_.offset_to_point_data + i * header_.point_record_length;
  }
  /// \brief Byte of the class inside a record: 15 (formats 0-5, low 5 bits) or 16 (6-10).
  std::size_t classificationByte() const {
    return lasIsExtendedFormat(header_.point_format) ? 16 : 15;
  }

 private:
  friend bool readLas(const std::string& path, LasFile& las, std::string& error);
  double coordinate(std::size_t i, int axis) const;

  LasHeader header_;
  std::vector<LasVlr> vlrs_;
  std::vector<std::uint16_t> geo_keys_;
  std::vector<std::uint8_t> bytes_;
  std::size_t size_ = 0;
};

/// \brief Reads an uncompressed LAS 1.0-1.4 file into \a las, checking the header against the
/// file before anything is allocated: its size against the version's, the point data offset
/// inside the file and after the header, format 0-10, the record length against the format's, the
/// 1.4 count against the legacy one, at most kMaxPoints points, all records inside the file,
/// scales finite and non-zero, (E)VLRs inside their part of the file.
/// \return false with a short reason in \a error ("truncated: header says 1000 points of 34
/// bytes, file holds 17 bytes of point data"; kLazRefusal for `.laz` or the compression bit);
/// \a las is then empty
bool readLas(const std::string& path, LasFile& las, std::string& error);

/// \brief Writes a LAS file of \a points in \a header's version and point format (atomically).
/// Taken from \a header: ids, GUID, version, strings, dates, global encoding, point format, record
/// length (raised to the standard one; extra bytes are written as zeros), scale and offset.
/// Derived from the data: header size, offset to point data, (E)VLR counts and positions, point
/// counts (legacy and 64-bit, as the version and format require), returns counts, bounds.
/// \param[in] vlrs written after the header; those with extended = true after the points (1.4)
/// \return false with the reason (a coordinate that does not fit int32 at the scale, a field out
/// of its format's range, an EVLR before 1.4, an I/O error); \a path is then left as it was
bool writeLas(const std::string& path, const LasHeader& header, const std::vector<LasVlr>& vlrs,
              const std::vector<LasPoint>& points, std::string& error);

/// \brief Writes \a las again byte for byte (atomically) except each point's class: formats 0-5
/// the low 5 bits of byte 15 (the synthetic / key-point / withheld bits 5-7 kept), formats 6-10
/// byte 16.
/// \param[in] classes one ASPRS class per point: 0-31 for formats 0-5, 0-255 for 6-10
/// \return false with the reason (count mismatch, a class the format cannot hold, an I/O error)
bool writeClassifiedLas(const std::string& path, const LasFile& las,
                        const std::vector<std::uint8_t>& classes, std::string& error);

}  // namespace io
}  // namespace pcl_terrain
