#include "image_check.h"

#include <zlib.h>

#include <cstring>
#include <vector>

namespace pcl_terrain::texton::detail {
namespace {

std::uint32_t be32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         p[3];
}

/// Samples per pixel of a PNG colour type, 0 for an unknown type.
int channelsOf(int colour_type) {
  switch (colour_type) {
    case 0:
      return 1;  // gray
    case 2:
      return 3;  // RGB
    case 3:
      return 1;  // palette index
    case 4:
      return 2;  // gray + alpha
    case 6:
      return 4;  // RGBA
    default:
      return 0;
  }
}

/// The bit depths the PNG spec (table 11.1) allows for a colour type.
bool depthAllowed(int colour_type, int depth) {
  switch (colour_type) {
    case 0:
      return depth == 1 || depth == 2 || depth == 4 || depth == 8 || depth == 16;
    case 3:
      return depth == 1 || depth == 2 || depth == 4 || depth == 8;
    case 2:
    case 4:
    case 6:
      return depth == 8 || depth == 16;
    default:
      return false;
  }
}

/// Bytes of filtered image data the header implies (a filter byte per row, Adam7 passes if
/// interlaced).
std::uint64_t inflatedSize(const ImageInfo& info, bool interlaced) {
  const std::uint64_t bpp =
      static_cast<std::uint64_t>(channelsOf(info.colour_type)) * info.bit_depth;
  auto rows = [bpp](std::uint64_t w, std::uint64_t h) { return h * (1 + (w * bpp + 7) / 8); };
  if (!interlaced) return rows(info.width, info.height);
  static const int pass[7][4] = {{0, 0, 8, 8}, {4, 0, 8, 8}, {0, 4, 4, 8}, {2, 0, 4, 4},
                                 {0, 2, 2, 4}, {1, 0, 2, 2}, {0, 1, 1, 2}};
  std::uint64_t total = 0;
  for (const auto& p : pass) {
    const std::uint64_t w =
        info.width > std::uint64_t(p[0]) ? (info.width - p[0] + p[2] - 1) / p[2] : 0;
    const std::uint64_t h =
        info.height > std::uint64_t(p[1]) ? (info.height - p[1] + p[3] - 1) / p[3] : 0;
    if (w && h) total += rows(w, h);
  }
  return total;
}

std::string checkHeader(const unsigned char* d, ImageInfo& info, bool& interlaced) {
  info.width = be32(d);
  info.height = be32(d + 4);
  info.bit_depth = d[8];
  info.colour_type = d[9];
  // The spec limits each side to 2^31 - 1.
  if (info.width == 0 || info.height == 0 || info.width > 0x7fffffffu || info.height > 0x7fffffffu)
    return "corrupt PNG (IHDR size " + std::to_string(info.width) + " x " +
           std::to_string(info.height) + ")";
  if (channelsOf(info.colour_type) == 0)
    return "corrupt PNG (unknown colour type " + std::to_string(info.colour_type) + ")";
  if (!depthAllowed(info.colour_type, info.bit_depth))
    return "corrupt PNG (bit depth " + std::to_string(info.bit_depth) +
           " is not allowed for colour type " + std::to_string(info.colour_type) + ")";
  if (d[10] != 0 || d[11] != 0 || d[12] > 1)
    return "corrupt PNG (unknown compression, filter or interlace method)";
  interlaced = d[12] == 1;
  if (std::uint64_t{info.width} * info.height > kMaxImagePixels)
    return "image too large (" + std::to_string(info.width) + " x " + std::to_string(info.height) +
           " px; the limit is " + std::to_string(kMaxImagePixels / 1000000) + " Mpx)";
  return {};
}

/// Refuses a large image from a file too small to honestly hold it (kMaxPngExpansion), before any
/// byte is inflated.
std::string checkExpansion(const ImageInfo& info, bool interlaced, std::size_t file_bytes) {
  if (std::uint64_t{info.width} * info.height <= kPngFreePixels) return {};
  const std::uint64_t inflated = inflatedSize(info, interlaced);
  if (inflated <= kMaxPngExpansion * file_bytes) return {};
  return "image too large for its file (" + std::to_string(info.width) + " x " +
         std::to_string(info.height) + " px inflate to " + std::to_string(inflated) +
         " bytes from a file of " + std::to_string(file_bytes) + "; above " +
         std::to_string(kPngFreePixels / 1000000) + " Mpx a PNG may inflate to at most " +
         std::to_string(kMaxPngExpansion) + " times its size)";
}

/// Inflates the IDAT stream, stopping once \a expected bytes came out (a zip bomb costs nothing).
std::string inflateAtLeast(const std::vector<unsigned char>& idat, std::uint64_t expected) {
  z_stream zs{};
  if (inflateInit(&zs) != Z_OK) return "zlib initialisation failed";
  zs.next_in = const_cast<unsigned char*>(idat.data());
  zs.avail_in = static_cast<uInt>(idat.size());
  std::vector<unsigned char> scratch(1 << 16);
  std::uint64_t produced = 0;
  int rc = Z_OK;
  while (rc == Z_OK && produced < expected) {
    zs.next_out = scratch.data();
    zs.avail_out = static_cast<uInt>(scratch.size());
    rc = inflate(&zs, Z_NO_FLUSH);
    produced += scratch.size() - zs.avail_out;
    if (rc == Z_BUF_ERROR && zs.avail_in == 0) break;
  }
  inflateEnd(&zs);
  if (produced >= expected) return {};
  if (rc == Z_STREAM_END || rc == Z_BUF_ERROR)
    return "truncated PNG (image data ends early: " + std::to_string(produced) + " of " +
           std::to_string(expected) + " bytes)";
  return "corrupt PNG (image data does not inflate)";
}

}  // namespace

std::string checkPng(const std::string& bytes, ImageInfo& info) {
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t size = bytes.size();
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (size < 8 || std::memcmp(b, sig, 8) != 0) return "bad PNG signature";
  std::size_t pos = 8;
  bool first = true, end = false, interlaced = false, palette = false;
  std::vector<unsigned char> idat;
  while (pos < size) {
    if (size - pos < 12) return "truncated PNG (partial chunk header)";
    const std::uint32_t len = be32(b + pos);
    if (len > size - pos - 12) return "truncated PNG (chunk runs past the end of the file)";
    const unsigned char* type = b + pos + 4;
    const unsigned char* data = b + pos + 8;
    const std::uint32_t crc =
        static_cast<std::uint32_t>(crc32(crc32(0L, Z_NULL, 0), type, len + 4));
    if (crc != be32(b + pos + 8 + len)) return "corrupt PNG (chunk CRC mismatch)";
    const std::string t(reinterpret_cast<const char*>(type), 4);
    if (first) {
      if (t != "IHDR" || len != 13) return "corrupt PNG (IHDR is not the first chunk)";
      if (std::string e = checkHeader(data, info, interlaced); !e.empty()) return e;
      if (std::string e = checkExpansion(info, interlaced, size); !e.empty()) return e;
    } else if (t == "PLTE") {
      palette = len > 0 && len % 3 == 0 && len / 3 <= 256;
      if (!palette) return "corrupt PNG (PLTE of " + std::to_string(len) + " bytes)";
    } else if (t == "IDAT") {
      if (info.colour_type == 3 && !palette)
        return "corrupt PNG (palette image without PLTE before its data)";
      idat.insert(idat.end(), data, data + len);
    } else if (t == "IEND") {
      end = true;
      break;
    }
    first = false;
    pos += 12 + len;
  }
  if (!end) return "truncated PNG (no IEND chunk)";
  if (idat.empty()) return "corrupt PNG (no image data)";
  return inflateAtLeast(idat, inflatedSize(info, interlaced));
}

}  // namespace pcl_terrain::texton::detail
