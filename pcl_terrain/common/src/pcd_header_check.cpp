/// \file pcd_header_check.cpp
/// \brief Validates a PCD header against the file itself, because PCL 1.13 trusts it blindly
///        (segfault on an empty header, ~11 GB allocation for POINTS 1e9, header lines read
///        from binary data after DATA); the header stops at the DATA line.

#include "io_detail.h"
#include "pcl_terrain/common/cloud_io.h"
#include "pcl_terrain/common/number_text.h"

#include <algorithm>
#include <cstring>
#include <map>

namespace pcl_terrain {
namespace io {
namespace detail {
namespace {

/// Longest header we accept [bytes]; real ones are a few hundred bytes.
constexpr std::size_t kMaxHeaderBytes = 64 * 1024;
/// Largest COUNT of one field and size of one point [bytes]: far above any real sensor format,
/// small enough that POINTS * point_size cannot overflow 64 bits.
constexpr std::uint64_t kMaxFieldCount = 1 << 20;
constexpr std::uint64_t kMaxPointSize = 1 << 20;

const char* const kKeys[] = {"VERSION", "FIELDS", "COLUMNS",   "SIZE",   "TYPE", "COUNT",
                             "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};

}  // namespace

bool isKey(const std::string& word) {
  return std::find_if(std::begin(kKeys), std::end(kKeys),
                      [&](const char* k) { return word == k; }) != std::end(kKeys);
}

namespace {

std::string joined(const std::vector<std::string>& words) {
  std::string s;
  for (const auto& w : words) s += (s.empty() ? "" : " ") + w;
  return s;
}

std::uint32_t readLe32(const std::string& bytes, std::size_t at) {
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + at);
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

/// Checks SIZE/TYPE/COUNT against FIELDS and computes the point size and the value count.
bool checkFieldLayout(const std::map<std::string, std::vector<std::string>>& keys, PcdHeader& h,
                      std::uint64_t& values_per_point, std::string& error) {
  const auto& sizes = keys.at("SIZE");
  const auto& types = keys.at("TYPE");
  std::vector<std::string> counts(h.fields.size(), "1");  // COUNT is optional, PCL defaults to 1
  if (keys.count("COUNT")) counts = keys.at("COUNT");
  if (sizes.size() != h.fields.size() || types.size() != h.fields.size() ||
      counts.size() != h.fields.size()) {
    error = "bad header: " + std::to_string(h.fields.size()) + " FIELDS but " +
            std::to_string(sizes.size()) + " SIZE, " + std::to_string(types.size()) + " TYPE, " +
            std::to_string(counts.size()) + " COUNT entries";
    return false;
  }
  h.point_size = 0;
  values_per_point = 0;
  for (std::size_t i = 0; i < h.fields.size(); ++i) {
    std::uint64_t size = 0, count = 0;
    const std::string& type = types[i];
    if (!parseUnsigned(sizes[i], size) || (size != 1 && size != 2 && size != 4 && size != 8) ||
        (type != "F" && type != "I" && type != "U") || (type == "F" && size != 4 && size != 8)) {
      error = "bad header: field '" + h.fields[i] + "' has SIZE " + sizes[i] + " TYPE " + type;
      return false;
    }
    if (!parseUnsigned(counts[i], count) || count == 0 || count > kMaxFieldCount) {
      error = "bad header: field '" + h.fields[i] + "' has COUNT " + counts[i];
      return false;
    }
    PcdField field;
    field.name = h.fields[i];
    field.size = static_cast<std::uint32_t>(size);
    field.type = type[0];
    field.count = static_cast<std::uint32_t>(count);
    field.offset = static_cast<std::uint32_t>(h.point_size);
    h.layout.push_back(field);
    h.point_size += size * count;
    values_per_point += count;
    if (h.point_size > kMaxPointSize) {
      error = "bad header: point size above " + std::to_string(kMaxPointSize) + " bytes";
      return false;
    }
  }
  return true;
}

/// Checks that the data section can hold what the header promises.
bool checkDataSize(const PcdHeader& h, const std::string& prefix, std::size_t data_offset,
                   std::uint64_t file_size, std::uint64_t values_per_point, std::string& error) {
  const std::uint64_t have = file_size - data_offset;
  const std::uint64_t need = h.points * h.point_size;
  if (h.points == 0) return true;
  if (h.data == "binary") {
    if (have < need) {
      error = "truncated: header promises " + std::to_string(h.points) + " points of " +
              std::to_string(h.point_size) + " bytes, file has " + std::to_string(have) +
              " data bytes";
      return false;
    }
  } else if (h.data == "binary_compressed") {
    // Layout: uint32 compressed size, uint32 uncompressed size, then the LZF block.
    if (have < 8 || prefix.size() < data_offset + 8) {
      error = "truncated: binary_compressed data has no size words";
      return false;
    }
    const std::uint64_t compressed = readLe32(prefix, data_offset);
    const std::uint64_t uncompressed = readLe32(prefix, data_offset + 4);
    // PCL's writers leave "_" padding out of the compressed planes; a block holding them too is
    // accepted as well (readPcdBody tells the two apart by this size).
    std::uint64_t unpadded = 0;
    for (const PcdField& f : h.layout)
      if (f.name != "_") unpadded += std::uint64_t{f.size} * f.count;
    if (uncompressed != need && uncompressed != h.points * unpadded) {
      error = "corrupt: header promises " + std::to_string(h.points) + " points of " +
              std::to_string(h.point_size) + " bytes (" + std::to_string(need) +
              " bytes), compressed block says " + std::to_string(uncompressed);
      return false;
    }
    if (compressed == 0 || compressed > have - 8) {
      error = "truncated: compressed block of " + std::to_string(compressed) + " bytes, file has " +
              std::to_string(have - 8) + " bytes after the size words";
      return false;
    }
    // The memory budget before any allocation: no LZF stream expands more than this, so a
    // 100-byte file cannot make us reserve gigabytes.
    if (uncompressed > compressed * kMaxLzfExpansion + 264) {
      error = "corrupt: " + std::to_string(compressed) + " compressed bytes cannot expand to " +
              std::to_string(uncompressed) + " bytes (LZF expands at most " +
              std::to_string(kMaxLzfExpansion) + "x)";
      return false;
    }
    // The decode budget (issue 30: a 49 MB sparse compressed PCD took 8.3 GB): what decoding holds
    // at once -- the expanded block and the interleaved points, then the points and the cloud at 16
    // bytes a point -- stays within max(kCompressedDecodeFloor, kCompressedDecodeRatio x file).
    const std::uint64_t peak = need + std::max<std::uint64_t>(uncompressed, 16 * h.points);
    const std::uint64_t budget = std::max<std::uint64_t>(
        kCompressedDecodeFloor, static_cast<std::uint64_t>(kCompressedDecodeRatio * file_size));
    if (peak > budget) {
      error = "compressed block of " + std::to_string(compressed) + " bytes expands to " +
              std::to_string(uncompressed) + " bytes: decoding would take " +
              std::to_string(peak >> 20) + " MiB, more than the limit of " +
              std::to_string(budget >> 20) + " MiB (max(" +
              std::to_string(kCompressedDecodeFloor >> 20) + " MiB, " +
              std::to_string(kCompressedDecodeRatio).substr(0, 3) + "x the file size))";
      return false;
    }
  } else {
    // ascii: every value takes at least one character and one separator (the last one may lack
    // its newline), so this bound never rejects a valid file and stops PCL pre-allocating
    // POINTS * point_size for a short body.
    if (h.points * values_per_point * 2 > have + 1) {
      error = "truncated: header promises " + std::to_string(h.points) + " points of " +
              std::to_string(values_per_point) + " values, the ascii body has only " +
              std::to_string(have) + " bytes";
      return false;
    }
  }
  return true;
}

/// VIEWPOINT tx ty tz qw qx qy qz: seven finite numbers.
bool parseViewpoint(const std::vector<std::string>& words, double* viewpoint, std::string& error) {
  bool ok = words.size() == 7;
  for (std::size_t i = 0; ok && i < 7; ++i) {
    const std::optional<double> v = parseFiniteNumber(words[i]);
    ok = v.has_value();
    if (ok) viewpoint[i] = *v;
  }
  if (!ok) error = "bad header: VIEWPOINT needs 7 finite numbers (tx ty tz qw qx qy qz)";
  return ok;
}

}  // namespace

bool parsePcdHeader(const std::string& path, PcdHeader& h, std::string& error) {
  h = PcdHeader();
  std::uint64_t file_size = 0;
  std::string prefix;
  if (!readHeaderPrefix(path, kMaxHeaderBytes, file_size, prefix, error)) return false;

  std::map<std::string, std::vector<std::string>> keys;
  std::size_t pos = 0;
  std::size_t data_offset = 0;
  while (data_offset == 0) {
    std::size_t eol = prefix.find('\n', pos);
    // The whole file was read and its last line has no newline: still a line (an empty
    // cloud written by PCL can end right after "DATA binary").
    if (eol == std::string::npos && pos < prefix.size() && prefix.size() == file_size)
      eol = prefix.size();
    if (eol == std::string::npos || pos >= prefix.size()) {
      error = keys.empty() ? "not a PCD file (bad header)" : "bad header: no DATA line";
      return false;
    }
    const std::string line = prefix.substr(pos, eol - pos);
    pos = std::min(eol + 1, prefix.size());
    // A NUL in the header text means binary junk, not a PCD.
    if (line.find('\0') != std::string::npos) {
      error = "not a PCD file (bad header)";
      return false;
    }
    const std::vector<std::string> words = splitWords(line);
    if (words.empty() || words[0][0] == '#') continue;
    if (!isKey(words[0])) {
      error = keys.empty() ? "not a PCD file (bad header)"
                           : "bad header: unknown key '" + words[0].substr(0, 32) + "'";
      return false;
    }
    const std::string key = words[0] == "COLUMNS" ? "FIELDS" : words[0];
    if (keys.count(key)) {
      error = "bad header: duplicate " + key;
      return false;
    }
    keys[key].assign(words.begin() + 1, words.end());
    if (key == "DATA") data_offset = pos;
  }

  for (const char* required : {"FIELDS", "SIZE", "TYPE", "DATA"}) {
    if (!keys.count(required)) {
      error = std::string("bad header: no ") + required + " line";
      return false;
    }
  }
  h.fields = keys["FIELDS"];
  if (h.fields.empty()) {
    error = "bad header: no fields";
    return false;
  }
  std::uint64_t values_per_point = 0;
  if (!checkFieldLayout(keys, h, values_per_point, error)) return false;

  const auto has = [&](const char* name) {
    return std::find(h.fields.begin(), h.fields.end(), name) != h.fields.end();
  };
  if (!has("x") || !has("y") || !has("z")) {
    error = "no x/y/z fields (fields: " + joined(h.fields) + ")";
    return false;
  }

  const auto single = [&](const char* key, std::uint64_t& value, bool& present) {
    present = keys.count(key) != 0;
    if (!present) return true;
    if (keys[key].size() != 1 || !parseUnsigned(keys[key][0], value)) {
      error = std::string("bad header: ") + key + " '" + joined(keys[key]).substr(0, 32) + "'";
      return false;
    }
    return true;
  };
  bool has_width = false, has_height = false, has_points = false;
  if (!single("WIDTH", h.width, has_width) || !single("HEIGHT", h.height, has_height) ||
      !single("POINTS", h.points, has_points))
    return false;
  if (!has_points && !has_width) {
    error = "bad header: neither POINTS nor WIDTH";
    return false;
  }
  // Same defaults as PCL: old files give only POINTS, some omit HEIGHT.
  if (!has_width) h.width = h.points;
  if (!has_height) h.height = 1;
  if (h.width > kMaxPoints || h.height > kMaxPoints || h.points > kMaxPoints) {
    error = "header claims " + std::to_string(std::max({h.width, h.height, h.points})) +
            " points, more than the limit of " + std::to_string(kMaxPoints);
    return false;
  }
  if (!has_points) h.points = h.width * h.height;
  if (h.width * h.height != h.points) {
    error = "bad header: WIDTH " + std::to_string(h.width) + " x HEIGHT " +
            std::to_string(h.height) + " != POINTS " + std::to_string(h.points);
    return false;
  }

  const auto& data = keys["DATA"];
  if (data.size() != 1 ||
      (data[0] != "ascii" && data[0] != "binary" && data[0] != "binary_compressed")) {
    error = "bad header: DATA '" + joined(data).substr(0, 32) +
            "' (need ascii, binary or binary_compressed)";
    return false;
  }
  h.data = data[0];
  if (keys.count("VIEWPOINT") && !parseViewpoint(keys["VIEWPOINT"], h.viewpoint, error))
    return false;
  h.data_offset = data_offset;
  h.file_size = file_size;
  h.values_per_point = values_per_point;
  return checkDataSize(h, prefix, data_offset, file_size, values_per_point, error);
}

}  // namespace detail

bool checkPcdHeader(const std::string& path, std::string& error) {
  detail::PcdHeader header;
  error.clear();
  if (!detail::parsePcdHeader(path, header, error)) return false;
  // PCL 1.13's reader keeps taking lines after DATA for header lines, so binary data that
  // begins with a header keyword crashes it (an empty field list); loadCloud() reads such a
  // file correctly, pcl::io::loadPCDFile() does not.
  std::string first;
  if (header.points == 0 || header.data == "ascii" ||
      !detail::readPrefix(path, static_cast<std::size_t>(header.data_offset) + 32, first, error))
    return error.empty();
  const std::vector<std::string> words =
      detail::splitWords(first.substr(static_cast<std::size_t>(header.data_offset)));
  if (!words.empty() && detail::isKey(words[0])) {
    error = "binary data begins with the header keyword '" + words[0] +
            "' (PCL would read it as a header line)";
    return false;
  }
  return true;
}

}  // namespace io
}  // namespace pcl_terrain
