/// \file las_writer.cpp
/// \brief writeLas() (a file from points and a header) and writeClassifiedLas() (a read file again
/// with only the classes changed), both through writeFileAtomically().

#include "las_detail.h"
#include "pcl_terrain/common/atomic_write.h"

#include <fstream>
#include <limits>

namespace pcl_terrain {
namespace io {
namespace {

using std::to_string;

bool writeBytesTo(const std::string& tmp, const std::string& bytes) {
  std::ofstream out(tmp, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return static_cast<bool>(out.flush());
}

/// The header fields writeLas() derives: sizes, offsets, counts; false for a header it cannot
/// write.
bool deriveLayout(LasHeader& h, const std::vector<LasVlr>& vlrs, std::size_t points,
                  std::string& error) {
  const int minor = h.version_minor;
  const std::uint16_t standard = lasStandardRecordLength(h.point_format);
  if (h.version_major != 1 || minor > 4) {
    error = "cannot write LAS version " + to_string(h.version_major) + "." + to_string(minor);
    return false;
  }
  if (standard == 0) {
    error = "no point data record format " + to_string(h.point_format);
    return false;
  }
  // Formats 4-5 came with LAS 1.3, 6-10 with 1.4: an older reader would misread them.
  const int needs = h.point_format >= 6 ? 4 : h.point_format >= 4 ? 3 : 0;
  if (minor < needs) {
    error = "format " + to_string(h.point_format) + " needs LAS 1." + to_string(needs);
    return false;
  }
  h.point_record_length = std::max(h.point_record_length, standard);
  h.header_size = static_cast<std::uint16_t>(detail::lasHeaderSize(minor));
  std::uint64_t offset = h.header_size;
  h.number_of_vlrs = 0;
  h.number_of_evlrs = 0;
  for (const LasVlr& v : vlrs) {
    if (v.extended && minor < 4) {
      error = "EVLR " + v.user_id + " " + to_string(v.record_id) + " needs LAS 1.4";
      return false;
    }
    if (!v.extended && v.data.size() > std::numeric_limits<std::uint16_t>::max()) {
      error = "VLR " + v.user_id + " " + to_string(v.record_id) + " holds more than 65535 bytes";
      return false;
    }
    if (v.extended) {
      ++h.number_of_evlrs;
    } else {
      ++h.number_of_vlrs;
      offset += detail::kVlrHeaderSize + v.data.size();
    }
  }
  const bool fits32 = points <= std::numeric_limits<std::uint32_t>::max();
  if (offset > std::numeric_limits<std::uint32_t>::max() || (minor < 4 && !fits32)) {
    error = "too many VLR bytes or points for LAS 1." + to_string(minor);
    return false;
  }
  h.offset_to_point_data = static_cast<std::uint32_t>(offset);
  h.point_count = points;
  // 1.4: formats 6-10 (and counts beyond 32 bits) leave the legacy fields 0.
  const bool legacy = minor < 4 || (!lasIsExtendedFormat(h.point_format) && fits32);
  h.legacy_point_count = legacy ? static_cast<std::uint32_t>(points) : 0;
  h.start_of_first_evlr =
      h.number_of_evlrs ? offset + std::uint64_t{points} * h.point_record_length : 0;
  return true;
}

void appendVlrs(const std::vector<LasVlr>& vlrs, bool extended, std::string& out) {
  detail::ByteEncoder enc(out);
  for (const LasVlr& v : vlrs) {
    if (v.extended != extended) continue;
    if (extended) {
      const std::uint64_t len = v.data.size();
      detail::transferVlrHeader(enc, v, len);
    } else {
      const auto len = static_cast<std::uint16_t>(v.data.size());
      detail::transferVlrHeader(enc, v, len);
    }
    out.append(v.data.begin(), v.data.end());
  }
}

}  // namespace

bool writeLas(const std::string& path, const LasHeader& header, const std::vector<LasVlr>& vlrs,
              const std::vector<LasPoint>& points, std::string& error) {
  error.clear();
  LasHeader h = header;
  if (!deriveLayout(h, vlrs, points.size(), error)) return false;
  // Records first: their quantised coordinates give the bounds, their returns the counts.
  const std::size_t len = h.point_record_length;
  std::string records(points.size() * len, '\0');
  auto* rec = reinterpret_cast<std::uint8_t*>(&records[0]);
  h.legacy_points_by_return.fill(0);
  h.points_by_return.fill(0);
  for (int a = 0; a < 3; ++a) h.min[a] = h.max[a] = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i, rec += len) {
    if (!detail::encodeLasRecord(points[i], h, rec, error)) {
      error = "point " + to_string(i) + ": " + error;
      return false;
    }
    const LasPoint q = detail::decodeLasRecord(rec, h);
    const double v[3] = {q.x, q.y, q.z};
    for (int a = 0; a < 3; ++a) {
      h.min[a] = i == 0 ? v[a] : std::min(h.min[a], v[a]);
      h.max[a] = i == 0 ? v[a] : std::max(h.max[a], v[a]);
    }
    const unsigned r = points[i].return_number;
    if (r >= 1 && r <= 15) ++h.points_by_return[r - 1];
    if (r >= 1 && r <= 5 && h.legacy_point_count) ++h.legacy_points_by_return[r - 1];
  }
  std::string bytes = "LASF";
  detail::ByteEncoder enc(bytes);
  detail::transferHeader(enc, static_cast<const LasHeader&>(h), h.version_minor);
  appendVlrs(vlrs, false, bytes);
  bytes += records;
  appendVlrs(vlrs, true, bytes);
  return writeFileAtomically(
      path, [&bytes](const std::string& tmp) { return writeBytesTo(tmp, bytes); }, error);
}

bool writeClassifiedLas(const std::string& path, const LasFile& las,
                        const std::vector<std::uint8_t>& classes, std::string& error) {
  error.clear();
  if (classes.size() != las.size()) {
    error = to_string(classes.size()) + " classes for " + to_string(las.size()) + " points";
    return false;
  }
  const LasHeader& h = las.header();
  const bool extended = lasIsExtendedFormat(h.point_format);
  for (std::size_t i = 0; !extended && i < classes.size(); ++i) {
    if (classes[i] > 31) {
      error = "class " + to_string(classes[i]) + " of point " + to_string(i) +
              " does not fit format " + to_string(h.point_format) + " (0-31)";
      return false;
    }
  }
  // The file as read, with only the class bits of each record replaced; formats 0-5 keep the
  // synthetic, key-point and withheld flags (bits 5-7) of their class byte. Written in blocks so
  // a large tile is not held twice.
  const auto writer = [&](const std::string& tmp) {
    const std::vector<std::uint8_t>& in = las.bytes();
    const std::size_t len = h.point_record_length, at = las.classificationByte();
    const std::size_t begin = h.offset_to_point_data, end = begin + las.size() * len;
    std::ofstream out(tmp, std::ios::binary);
    const auto put = [&out](const std::uint8_t* p, std::size_t n) {
      out.write(reinterpret_cast<const char*>(p), static_cast<std::streamsize>(n));
    };
    put(in.data(), begin);
    constexpr std::size_t kBlock = 65536;  // records per block
    std::vector<std::uint8_t> block;
    for (std::size_t first = 0; first < las.size(); first += kBlock) {
      const std::size_t n = std::min(kBlock, las.size() - first);
      block.assign(las.record(first), las.record(first) + n * len);
      for (std::size_t k = 0; k < n; ++k) {
        std::uint8_t& b = block[k * len + at];
        const std::uint8_t c = classes[first + k];
        b = extended ? c : static_cast<std::uint8_t>((b & 0xE0u) | c);
      }
      put(block.data(), block.size());
    }
    put(in.data() + end, in.size() - end);
    return static_cast<bool>(out.flush());
  };
  return writeFileAtomically(path, writer, error);
}

}  // namespace io
}  // namespace pcl_terrain
