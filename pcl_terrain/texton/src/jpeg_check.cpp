#include "image_check.h"

namespace pcl_terrain::texton::detail {
namespace {

unsigned be16(const unsigned char* p) {
  return (unsigned{p[0]} << 8) | p[1];
}

/// Start-of-frame markers (ITU T.81 table B.1): C0-CF except DHT (C4), JPG (C8) and DAC (CC).
bool isFrameMarker(unsigned char m) {
  return m >= 0xC0 && m <= 0xCF && m != 0xC4 && m != 0xC8 && m != 0xCC;
}

}  // namespace

std::string checkJpeg(const std::string& bytes, ImageInfo& info) {
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t size = bytes.size();
  if (size < 4 || b[0] != 0xFF || b[1] != 0xD8) return "bad JPEG signature";
  bool frame = false;
  std::size_t pos = 2;
  while (true) {
    while (pos < size && b[pos] == 0xFF && pos + 1 < size && b[pos + 1] == 0xFF)
      ++pos;  // fill bytes
    if (size - pos < 4) return "truncated JPEG (ends before its first scan)";
    if (b[pos] != 0xFF) return "corrupt JPEG (no marker where one belongs)";
    const unsigned char marker = b[pos + 1];
    if (marker == 0xD9) return "truncated JPEG (ends before its first scan)";
    if ((marker >= 0xD0 && marker <= 0xD7) || marker == 0x01 || marker == 0xD8) {  // no length
      pos += 2;
      continue;
    }
    const unsigned len = be16(b + pos + 2);
    if (len < 2) return "corrupt JPEG (segment length " + std::to_string(len) + ")";
    if (len > size - pos - 2) return "truncated JPEG (a segment runs past the end of the file)";
    const unsigned char* d = b + pos + 4;
    if (isFrameMarker(marker)) {
      if (frame) return "corrupt JPEG (two frame headers)";
      if (len < 8) return "corrupt JPEG (short frame header)";
      frame = true;
      info.bit_depth = d[0];
      info.height = be16(d + 1);
      info.width = be16(d + 3);
      info.colour_type = d[5];
      if (marker == 0xC3 || marker == 0xC7 || marker == 0xCB || marker == 0xCF)
        return "unsupported JPEG (lossless coding)";
      if (info.bit_depth != 8)
        return "only 8-bit images are supported (this JPEG has " + std::to_string(info.bit_depth) +
               "-bit samples)";
      if (info.width == 0 || info.height == 0)
        return "corrupt JPEG (frame size " + std::to_string(info.width) + " x " +
               std::to_string(info.height) + ")";
      if (info.colour_type != 1 && info.colour_type != 3)
        return "unsupported JPEG (" + std::to_string(info.colour_type) +
               " colour components; 1 or 3 are read)";
      if (len != 8u + 3u * info.colour_type)
        return "corrupt JPEG (frame header length does not match its components)";
      if (std::uint64_t{info.width} * info.height > kMaxImagePixels)
        return "image too large (" + std::to_string(info.width) + " x " +
               std::to_string(info.height) + " px; the limit is " +
               std::to_string(kMaxImagePixels / 1000000) + " Mpx)";
    } else if (marker == 0xDA) {  // start of scan: the header part is over
      return frame ? std::string() : "corrupt JPEG (a scan before any frame header)";
    }
    pos += 2 + len;
  }
}

}  // namespace pcl_terrain::texton::detail
