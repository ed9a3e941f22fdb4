#pragma once
/// \file las_test_utils.h
/// \brief LAS test inputs: a header with every settable field given a value, points with every
/// field of a format drawn from a fixed seed, a field-by-field comparison, and byte patching for
/// lying headers.

#include <gtest/gtest.h>

#include <pcl_terrain/common/las_file.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace pcl_terrain_test {

using pcl_terrain::io::LasHeader;
using pcl_terrain::io::LasPoint;
using pcl_terrain::io::LasVlr;

/// \brief A header of LAS 1.\a minor and \a format with every field writeLas() keeps set to a
/// value other than its default; UTM-like offsets and three different scales [m].
inline LasHeader knownHeader(int minor, int format) {
  LasHeader h;
  h.file_source_id = 31;
  h.global_encoding = minor >= 4 ? 0x11 : 0x01;  // adjusted GPS time (+ WKT CRS in 1.4)
  for (std::size_t k = 0; k < h.project_id.size(); ++k) h.project_id[k] = std::uint8_t(k + 1);
  h.version_minor = static_cast<std::uint8_t>(minor);
  h.system_identifier = "pcl_terrain test";
  h.generating_software = "test_las_io";
  h.creation_day = 359;
  h.creation_year = 2026;
  h.point_format = static_cast<std::uint8_t>(format);
  h.point_record_length = pcl_terrain::io::lasStandardRecordLength(format) + format % 3;
  h.scale = {0.01, 0.001, 0.0025};
  h.offset = {500000.0, 5400000.0, 100.0};
  return h;
}

/// \brief A named VLR with \a text as payload.
inline LasVlr textVlr(const std::string& user, std::uint16_t id, const std::string& text,
                      bool extended = false) {
  LasVlr v;
  v.user_id = user;
  v.record_id = id;
  v.description = "test record " + std::to_string(id);
  v.data.assign(text.begin(), text.end());
  v.extended = extended;
  return v;
}

/// \brief n points of \a h's format, each field drawn from its format's range (seeded);
/// coordinates on the scale grid within +-2 km of the offset, so they round-trip exactly.
inline std::vector<LasPoint> randomPoints(std::size_t n, const LasHeader& h, unsigned seed) {
  std::mt19937 rng(seed);
  const auto pick = [&rng](int lo, int hi) {
    return std::uniform_int_distribution<int>(lo, hi)(rng);
  };
  const int f = h.point_format;
  const bool ext = pcl_terrain::io::lasIsExtendedFormat(f);
  std::vector<LasPoint> points(n);
  for (LasPoint& p : points) {
    double* xyz[3] = {&p.x, &p.y, &p.z};
    for (int a = 0; a < 3; ++a) *xyz[a] = pick(-200000, 200000) * h.scale[a] + h.offset[a];
    p.intensity = static_cast<std::uint16_t>(pick(0, 65535));
    p.number_of_returns = static_cast<std::uint8_t>(pick(1, ext ? 15 : 7));
    p.return_number = static_cast<std::uint8_t>(pick(1, p.number_of_returns));
    p.scan_direction = pick(0, 1);
    p.edge_of_flight_line = pick(0, 1);
    p.classification = static_cast<std::uint8_t>(pick(0, ext ? 255 : 31));
    p.synthetic = pick(0, 1);
    p.key_point = pick(0, 1);
    p.withheld = pick(0, 1);
    if (ext) {
      p.overlap = pick(0, 1);
      p.scanner_channel = static_cast<std::uint8_t>(pick(0, 3));
    }
    p.scan_angle = static_cast<std::int16_t>(ext ? pick(-15000, 15000) : pick(-90, 90));
    p.user_data = static_cast<std::uint8_t>(pick(0, 255));
    p.point_source_id = static_cast<std::uint16_t>(pick(0, 65535));
    if (pcl_terrain::io::lasHasGpsTime(f)) p.gps_time = 4.0e8 + pick(0, 1000000) * 1e-6;
    if (pcl_terrain::io::lasHasRgb(f)) {
      p.red = static_cast<std::uint16_t>(pick(0, 65535));
      p.green = static_cast<std::uint16_t>(pick(0, 65535));
      p.blue = static_cast<std::uint16_t>(pick(0, 65535));
    }
    if (pcl_terrain::io::lasHasNir(f)) p.nir = static_cast<std::uint16_t>(pick(0, 65535));
    if (pcl_terrain::io::lasHasWavePacket(f)) {
      p.wave.descriptor_index = static_cast<std::uint8_t>(pick(1, 255));
      p.wave.byte_offset = 60 + static_cast<std::uint64_t>(pick(0, 1 << 30)) * 8;
      p.wave.size = static_cast<std::uint32_t>(pick(0, 1 << 20));
      p.wave.return_location = pick(0, 100000) * 0.5f;
      p.wave.dx = pick(-1000, 1000) * 1e-6f;
      p.wave.dy = pick(-1000, 1000) * 1e-6f;
      p.wave.dz = pick(-1000, 1000) * 1e-6f;
    }
  }
  return points;
}

/// \brief Every field of a and b equal (coordinates exactly: both are integer * scale + offset).
inline void expectSamePoint(const LasPoint& a, const LasPoint& b) {
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.z, b.z);
  EXPECT_EQ(a.intensity, b.intensity);
  EXPECT_EQ(a.return_number, b.return_number);
  EXPECT_EQ(a.number_of_returns, b.number_of_returns);
  EXPECT_EQ(a.scan_direction, b.scan_direction);
  EXPECT_EQ(a.edge_of_flight_line, b.edge_of_flight_line);
  EXPECT_EQ(a.classification, b.classification);
  EXPECT_EQ(a.synthetic, b.synthetic);
  EXPECT_EQ(a.key_point, b.key_point);
  EXPECT_EQ(a.withheld, b.withheld);
  EXPECT_EQ(a.overlap, b.overlap);
  EXPECT_EQ(a.scanner_channel, b.scanner_channel);
  EXPECT_EQ(a.scan_angle, b.scan_angle);
  EXPECT_EQ(a.user_data, b.user_data);
  EXPECT_EQ(a.point_source_id, b.point_source_id);
  EXPECT_EQ(a.gps_time, b.gps_time);
  EXPECT_EQ(a.red, b.red);
  EXPECT_EQ(a.green, b.green);
  EXPECT_EQ(a.blue, b.blue);
  EXPECT_EQ(a.nir, b.nir);
  EXPECT_EQ(a.wave.descriptor_index, b.wave.descriptor_index);
  EXPECT_EQ(a.wave.byte_offset, b.wave.byte_offset);
  EXPECT_EQ(a.wave.size, b.wave.size);
  EXPECT_EQ(a.wave.return_location, b.wave.return_location);
  EXPECT_EQ(a.wave.dx, b.wave.dx);
  EXPECT_EQ(a.wave.dy, b.wave.dy);
  EXPECT_EQ(a.wave.dz, b.wave.dz);
}

/// \brief Overwrites sizeof(T) bytes of \a bytes at \a at with \a v (little-endian host).
template <typename T>
void patch(std::string& bytes, std::size_t at, T v) {
  ASSERT_LE(at + sizeof(T), bytes.size());
  std::memcpy(&bytes[at], &v, sizeof(T));
}

}  // namespace pcl_terrain_test
