/// \file las_point.cpp
/// \brief The point record formats 0-10: standard lengths and the record codec. The record is
/// first moved between bytes and RawRecord by one field list (transferRecord), so the decoder and
/// the encoder cannot disagree about the layout; only the bit packing is written twice.

#include "las_detail.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace pcl_terrain {
namespace io {

std::uint16_t lasStandardRecordLength(int format) {
  static const std::uint16_t kLength[kLasMaxPointFormat + 1] = {20, 28, 26, 34, 57, 63,
                                                                30, 36, 38, 59, 67};
  return format >= 0 && format <= kLasMaxPointFormat ? kLength[format] : 0;
}

namespace detail {
namespace {

/// A record's fields as stored, before the bits are unpacked and the coordinates scaled.
struct RawRecord {
  std::array<std::int32_t, 3> xyz{};
  std::uint16_t intensity = 0;
  std::uint8_t returns = 0;  // byte 14: return number and number of returns (+ 0-5: scan flags)
  std::uint8_t flags = 0;    // byte 15: 0-5 class + flags; 6-10 flags, channel, scan flags
  std::uint8_t cls = 0;      // byte 16 of 6-10
  std::int8_t scan_rank = 0;
  std::uint8_t user_data = 0;
  std::int16_t scan_angle = 0;
  std::uint16_t source = 0;
  double gps = 0.0;
  std::array<std::uint16_t, 3> rgb{};
  std::uint16_t nir = 0;
  LasWavePacket wave;
};

/// The record fields in file order for format f (see LAS 1.4 R15, tables 7-17).
template <typename Io, typename R>
void transferRecord(Io& io, R& r, int f) {
  io(r.xyz);
  io(r.intensity);
  io(r.returns);
  io(r.flags);
  if (!lasIsExtendedFormat(f)) {
    io(r.scan_rank);
    io(r.user_data);
    io(r.source);
  } else {
    io(r.cls);
    io(r.user_data);
    io(r.scan_angle);
    io(r.source);
  }
  if (lasHasGpsTime(f)) io(r.gps);
  if (lasHasRgb(f)) io(r.rgb);
  if (lasHasNir(f)) io(r.nir);
  if (lasHasWavePacket(f)) {
    io(r.wave.descriptor_index);
    io(r.wave.byte_offset);
    io(r.wave.size);
    io(r.wave.return_location);
    io(r.wave.dx);
    io(r.wave.dy);
    io(r.wave.dz);
  }
}

bool bit(std::uint8_t byte, int k) {
  return (byte >> k) & 1u;
}

bool quantise(double v, double scale, double offset, const char* axis, std::int32_t& q,
              std::string& error) {
  const double units = std::round((v - offset) / scale);
  if (units >= std::numeric_limits<std::int32_t>::min() &&
      units <= std::numeric_limits<std::int32_t>::max()) {
    q = static_cast<std::int32_t>(units);
    return true;
  }
  char buf[160];
  std::snprintf(buf, sizeof(buf), "%s = %.17g does not fit int32 at scale %g and offset %.17g",
                axis, v, scale, offset);
  error = buf;
  return false;
}

/// Range checks of the fields whose width depends on the format.
bool fitsFormat(const LasPoint& p, int f, std::string& error) {
  const bool ext = lasIsExtendedFormat(f);
  const unsigned max_return = ext ? 15 : 7;
  const std::string fmt = "format " + std::to_string(f);
  if (p.return_number > max_return || p.number_of_returns > max_return)
    error = "return number/count above " + std::to_string(max_return) + " in " + fmt;
  else if (!ext && p.classification > 31)
    error = "class " + std::to_string(p.classification) + " does not fit " + fmt + " (0-31)";
  else if (!ext && (p.scan_angle < -128 || p.scan_angle > 127))
    error = "scan angle rank " + std::to_string(p.scan_angle) + " does not fit int8";
  else if (p.scanner_channel > 3)
    error = "scanner channel " + std::to_string(p.scanner_channel) + " above 3";
  return error.empty();
}

}  // namespace

LasPoint decodeLasRecord(const std::uint8_t* record, const LasHeader& h) {
  const int f = h.point_format;
  RawRecord r;
  ByteDecoder in(record, lasStandardRecordLength(f));
  transferRecord(in, r, f);
  LasPoint p;
  p.x = r.xyz[0] * h.scale[0] + h.offset[0];
  p.y = r.xyz[1] * h.scale[1] + h.offset[1];
  p.z = r.xyz[2] * h.scale[2] + h.offset[2];
  p.intensity = r.intensity;
  if (!lasIsExtendedFormat(f)) {
    p.return_number = r.returns & 7u;
    p.number_of_returns = (r.returns >> 3) & 7u;
    p.scan_direction = bit(r.returns, 6);
    p.edge_of_flight_line = bit(r.returns, 7);
    p.classification = r.flags & 31u;
    p.synthetic = bit(r.flags, 5);
    p.key_point = bit(r.flags, 6);
    p.withheld = bit(r.flags, 7);
    p.scan_angle = r.scan_rank;
  } else {
    p.return_number = r.returns & 15u;
    p.number_of_returns = r.returns >> 4;
    p.synthetic = bit(r.flags, 0);
    p.key_point = bit(r.flags, 1);
    p.withheld = bit(r.flags, 2);
    p.overlap = bit(r.flags, 3);
    p.scanner_channel = (r.flags >> 4) & 3u;
    p.scan_direction = bit(r.flags, 6);
    p.edge_of_flight_line = bit(r.flags, 7);
    p.classification = r.cls;
    p.scan_angle = r.scan_angle;
  }
  p.user_data = r.user_data;
  p.point_source_id = r.source;
  p.gps_time = r.gps;
  p.red = r.rgb[0];
  p.green = r.rgb[1];
  p.blue = r.rgb[2];
  p.nir = r.nir;
  p.wave = r.wave;
  return p;
}

bool encodeLasRecord(const LasPoint& p, const LasHeader& h, std::uint8_t* out, std::string& error) {
  const int f = h.point_format;
  error.clear();
  RawRecord r;
  const double v[3] = {p.x, p.y, p.z};
  const char* axes[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a)
    if (!quantise(v[a], h.scale[a], h.offset[a], axes[a], r.xyz[a], error)) return false;
  if (!fitsFormat(p, f, error)) return false;
  const auto b = [](bool on, int k) { return static_cast<std::uint8_t>(on ? 1u << k : 0u); };
  r.intensity = p.intensity;
  if (!lasIsExtendedFormat(f)) {
    r.returns = static_cast<std::uint8_t>(p.return_number | p.number_of_returns << 3 |
                                          b(p.scan_direction, 6) | b(p.edge_of_flight_line, 7));
    r.flags = static_cast<std::uint8_t>(p.classification | b(p.synthetic, 5) | b(p.key_point, 6) |
                                        b(p.withheld, 7));
    r.scan_rank = static_cast<std::int8_t>(p.scan_angle);
  } else {
    r.returns = static_cast<std::uint8_t>(p.return_number | p.number_of_returns << 4);
    r.flags = static_cast<std::uint8_t>(b(p.synthetic, 0) | b(p.key_point, 1) | b(p.withheld, 2) |
                                        b(p.overlap, 3) | p.scanner_channel << 4 |
                                        b(p.scan_direction, 6) | b(p.edge_of_flight_line, 7));
    r.cls = p.classification;
    r.scan_angle = p.scan_angle;
  }
  r.user_data = p.user_data;
  r.source = p.point_source_id;
  r.gps = p.gps_time;
  r.rgb = {p.red, p.green, p.blue};
  r.nir = p.nir;
  r.wave = p.wave;
  std::string bytes;
  ByteEncoder enc(bytes);
  transferRecord(enc, static_cast<const RawRecord&>(r), f);
  std::memcpy(out, bytes.data(), bytes.size());
  std::memset(out + bytes.size(), 0, h.point_record_length - bytes.size());
  return true;
}

}  // namespace detail
}  // namespace io
}  // namespace pcl_terrain
