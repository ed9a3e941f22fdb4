#pragma once
/// \file las_point.h
/// \brief The point data record formats 0-10 of ASPRS LAS 1.4 (R15): which fields each has, its
/// standard record length, and one decoded point with every field.
///
/// A record may be longer than its format's standard length (the extra bytes of a file's "extra
/// bytes" VLR); the fields below are those of the standard part, at the offsets of the spec.

#include <cstdint>

namespace pcl_terrain {
namespace io {

/// \brief Highest point data record format of LAS 1.4.
constexpr int kLasMaxPointFormat = 10;

/// \brief Standard record length of a point data record format [bytes]: 20, 28, 26, 34, 57, 63,
/// 30, 36, 38, 59, 67 for formats 0-10; 0 for any other format.
std::uint16_t lasStandardRecordLength(int format);

/// \brief True for the formats with a GPS time (1 and 3-10).
inline bool lasHasGpsTime(int format) {
  return format == 1 || (format >= 3 && format <= 10);
}
/// \brief True for the formats with red, green, blue (2, 3, 5, 7, 8, 10).
inline bool lasHasRgb(int format) {
  return format == 2 || format == 3 || format == 5 || format == 7 || format == 8 || format == 10;
}
/// \brief True for the formats with a near-infrared channel (8, 10).
inline bool lasHasNir(int format) {
  return format == 8 || format == 10;
}
/// \brief True for the formats with a waveform packet (4, 5, 9, 10).
inline bool lasHasWavePacket(int format) {
  return format == 4 || format == 5 || format == 9 || format == 10;
}
/// \brief True for the 1.4 formats 6-10 (4-bit returns, 8-bit class at byte 16, 16-bit angle).
inline bool lasIsExtendedFormat(int format) {
  return format >= 6 && format <= 10;
}

/// \brief The waveform packet of formats 4, 5, 9 and 10.
struct LasWavePacket {
  std::uint8_t descriptor_index = 0;  ///< wave packet descriptor (VLR 100 + index); 0 = none
  std::uint64_t byte_offset = 0;      ///< offset of the waveform data [bytes]
  std::uint32_t size = 0;             ///< size of the waveform data [bytes]
  float return_location = 0.0f;       ///< return point on the waveform [ps]
  float dx = 0.0f;                    ///< x(t) of the parametric line [m / ps]
  float dy = 0.0f;                    ///< y(t) [m / ps]
  float dz = 0.0f;                    ///< z(t) [m / ps]
};

/// \brief One point with every field of the formats 0-10; fields a format lacks stay at their
/// defaults when read and are ignored when written.
struct LasPoint {
  double x = 0.0;  ///< world x: record integer * scale + offset, in double [m or the CRS's unit]
  double y = 0.0;  ///< world y [m or the CRS's unit]
  double z = 0.0;  ///< world z [m or the CRS's unit]
  std::uint16_t intensity = 0;         ///< pulse return magnitude [sensor units]
  std::uint8_t return_number = 1;      ///< 1-7 (formats 0-5) or 1-15 (formats 6-10)
  std::uint8_t number_of_returns = 1;  ///< returns of the pulse: 1-7 or 1-15 as above
  bool scan_direction = false;         ///< scan direction flag (1 = positive)
  bool edge_of_flight_line = false;    ///< last point of a scan line
  std::uint8_t classification = 0;     ///< ASPRS class: 0-31 (formats 0-5) or 0-255 (6-10)
  bool synthetic = false;              ///< classification flag: made by other means than lidar
  bool key_point = false;              ///< classification flag: model key point
  bool withheld = false;               ///< classification flag: to be left out
  bool overlap = false;                ///< classification flag of formats 6-10: in an overlap
  std::uint8_t scanner_channel = 0;    ///< formats 6-10: channel of a multi-channel scanner, 0-3
  std::int16_t scan_angle = 0;         ///< formats 0-5: rank, -90..90 [deg]; 6-10: [0.006 deg]
  std::uint8_t user_data = 0;          ///< free for the producer
  std::uint16_t point_source_id = 0;   ///< flight line or source file id
  double gps_time = 0.0;               ///< formats with GPS time [s, in the encoding's time base]
  std::uint16_t red = 0;               ///< formats with RGB [0-65535]
  std::uint16_t green = 0;             ///< formats with RGB [0-65535]
  std::uint16_t blue = 0;              ///< formats with RGB [0-65535]
  std::uint16_t nir = 0;               ///< formats 8 and 10: near infrared [0-65535]
  LasWavePacket wave;                  ///< formats 4, 5, 9, 10
};

}  // namespace io
}  // namespace pcl_terrain
