/// \file las_header_check.cpp
/// \brief The guards of the LAS reader: every size, offset and count of the header checked against
/// the file before anything of that size is allocated, and the (E)VLRs walked inside their part
/// of the file. A lying header is refused with the numbers that disagree.

#include "las_detail.h"
#include "pcl_terrain/common/cloud_io.h"

#include <cmath>
#include <cstdio>

namespace pcl_terrain {
namespace io {
namespace detail {
namespace {

using std::to_string;

bool checkScaleAndOffset(const LasHeader& h, std::string& error) {
  const char* axes[3] = {"x", "y", "z"};
  char buf[128];
  for (int a = 0; a < 3; ++a) {
    if (!std::isfinite(h.scale[a]) || h.scale[a] == 0.0)
      std::snprintf(buf, sizeof(buf), "%s scale %g is not a finite non-zero number", axes[a],
                    h.scale[a]);
    else if (!std::isfinite(h.offset[a]))
      std::snprintf(buf, sizeof(buf), "%s offset %g is not finite", axes[a], h.offset[a]);
    else
      continue;
    error = buf;
    return false;
  }
  return true;
}

/// The header of the (E)VLR at p; len receives its payload length [bytes].
LasVlr decodeVlrHeader(const std::uint8_t* p, bool extended, std::uint64_t& len) {
  LasVlr v;
  v.extended = extended;
  ByteDecoder in(p, extended ? kEvlrHeaderSize : kVlrHeaderSize);
  if (extended) {
    transferVlrHeader(in, v, len);
  } else {
    std::uint16_t len16 = 0;
    transferVlrHeader(in, v, len16);
    len = len16;
  }
  return v;
}

/// Reads count (E)VLRs from at on, each to end at most at limit; where names the limit.
bool readRecords(const std::vector<std::uint8_t>& bytes, std::uint64_t at, std::uint64_t count,
                 bool extended, std::uint64_t limit, const std::string& where,
                 std::vector<LasVlr>& vlrs, std::string& error) {
  const char* kind = extended ? "EVLR " : "VLR ";
  const std::uint64_t head = extended ? kEvlrHeaderSize : kVlrHeaderSize;
  for (std::uint64_t k = 0; k < count; ++k) {
    if (at > limit || limit - at < head) {
      error = kind + to_string(k) + " header runs past " + where;
      return false;
    }
    std::uint64_t len = 0;
    LasVlr v = decodeVlrHeader(bytes.data() + at, extended, len);
    if (limit - at - head < len) {
      error = kind + to_string(k) + " (" + v.user_id + " " + to_string(v.record_id) + ", " +
              to_string(len) + " bytes) runs past " + where;
      return false;
    }
    const auto* data = bytes.data() + at + head;
    v.data.assign(data, data + len);
    vlrs.push_back(std::move(v));
    at += head + len;
  }
  return true;
}

}  // namespace

bool checkLasHeader(const LasHeader& h, std::uint64_t file_size, std::string& error) {
  const int minor = h.version_minor;
  const std::size_t need = lasHeaderSize(minor);
  const std::uint16_t standard = lasStandardRecordLength(h.point_format);
  if (h.version_major != 1 || minor > 4) {
    error = "unsupported LAS version " + to_string(h.version_major) + "." + to_string(minor) +
            " (reads 1.0-1.4)";
  } else if (h.header_size < need) {
    error = "header size " + to_string(h.header_size) + " is below the " + to_string(need) +
            " bytes of LAS 1." + to_string(minor);
  } else if (h.header_size > file_size) {
    error = "truncated: header size " + to_string(h.header_size) + ", file holds " +
            to_string(file_size) + " bytes";
  } else if (h.offset_to_point_data < h.header_size) {
    error = "offset to point data " + to_string(h.offset_to_point_data) + " lies inside the " +
            to_string(h.header_size) + "-byte header";
  } else if (h.offset_to_point_data > file_size) {
    error = "offset to point data " + to_string(h.offset_to_point_data) +
            " lies beyond the end of the file (" + to_string(file_size) + " bytes)";
  } else if (standard == 0) {
    error = "point data record format " + to_string(h.point_format) + " is not one of LAS's 0-" +
            to_string(kLasMaxPointFormat);
  } else if (h.point_record_length < standard) {
    error = "point record length " + to_string(h.point_record_length) + " is below the " +
            to_string(standard) + " bytes of format " + to_string(h.point_format);
  } else if (minor >= 4 && h.legacy_point_count != 0 && h.legacy_point_count != h.point_count) {
    // A 1.4 writer puts the count in both fields or 0 in the legacy one (formats 6-10, or more
    // than 2^32 points); anything else is a count that wrapped or a header that lies.
    error = "legacy point count " + to_string(h.legacy_point_count) +
            " disagrees with the 1.4 point count " + to_string(h.point_count);
  } else if (h.point_count > kMaxPoints) {
    error = "header says " + to_string(h.point_count) + " points, above the limit of " +
            to_string(kMaxPoints);
  } else if (h.point_count * h.point_record_length > file_size - h.offset_to_point_data) {
    // No overflow: point_count <= 2e8 and the record length < 2^16.
    error = "truncated: header says " + to_string(h.point_count) + " points of " +
            to_string(h.point_record_length) + " bytes, file holds " +
            to_string(file_size - h.offset_to_point_data) + " bytes of point data";
  } else {
    return checkScaleAndOffset(h, error);
  }
  return false;
}

bool readLasVlrs(const std::vector<std::uint8_t>& bytes, const LasHeader& h,
                 std::vector<LasVlr>& vlrs, std::string& error) {
  vlrs.clear();
  const std::string before_points = "the point data offset " + to_string(h.offset_to_point_data);
  if (!readRecords(bytes, h.header_size, h.number_of_vlrs, false, h.offset_to_point_data,
                   before_points, vlrs, error))
    return false;
  if (h.version_minor < 4 || h.number_of_evlrs == 0) return true;
  const std::uint64_t points_end =
      h.offset_to_point_data + h.point_count * std::uint64_t{h.point_record_length};
  if (h.start_of_first_evlr < points_end) {
    error = "EVLRs start at " + to_string(h.start_of_first_evlr) +
            ", before the end of the point data (" + to_string(points_end) + ")";
    return false;
  }
  return readRecords(bytes, h.start_of_first_evlr, h.number_of_evlrs, true, bytes.size(),
                     "the end of the file (" + to_string(bytes.size()) + " bytes)", vlrs, error);
}

}  // namespace detail
}  // namespace io
}  // namespace pcl_terrain
