#include "hand_made_images.h"

#include <zlib.h>

namespace pcl_terrain::test {

std::string bigEndian32(std::uint32_t v) {
  return {char(v >> 24), char((v >> 16) & 0xff), char((v >> 8) & 0xff), char(v & 0xff)};
}

std::string pngChunk(const std::string& type, const std::string& data) {
  const std::string body = type + data;
  const auto crc = static_cast<std::uint32_t>(crc32(crc32(0L, Z_NULL, 0),
                                                    reinterpret_cast<const Bytef*>(body.data()),
                                                    static_cast<uInt>(body.size())));
  return bigEndian32(static_cast<std::uint32_t>(data.size())) + body + bigEndian32(crc);
}

std::string deflateBytes(const std::string& raw) {
  uLongf n = compressBound(static_cast<uLong>(raw.size()));
  std::string out(n, '\0');
  compress(reinterpret_cast<Bytef*>(out.data()), &n, reinterpret_cast<const Bytef*>(raw.data()),
           static_cast<uLong>(raw.size()));
  out.resize(n);
  return out;
}

std::string handMadePng(std::uint32_t width, std::uint32_t height, int depth, int colour,
                        const std::string& raw, const std::string& extra_chunks, int interlace) {
  // IHDR: width, height, bit depth, colour type, compression 0, filter 0, interlace.
  const std::string ihdr = bigEndian32(width) + bigEndian32(height) + char(depth) + char(colour) +
                           '\0' + '\0' + char(interlace);
  return std::string("\x89PNG\r\n\x1a\n", 8) + pngChunk("IHDR", ihdr) + extra_chunks +
         pngChunk("IDAT", deflateBytes(raw)) + pngChunk("IEND", "");
}

std::string jpegHeader(int depth, std::uint32_t height, std::uint32_t width, int components) {
  std::string sof = {char(0xFF), char(0xC0)};
  const int length = 8 + 3 * components;
  sof += {char(length >> 8),   char(length & 0xff), char(depth),        char(height >> 8),
          char(height & 0xff), char(width >> 8),    char(width & 0xff), char(components)};
  for (int c = 0; c < components; ++c) sof += {char(c + 1), char(0x11), char(0)};
  return std::string{char(0xFF), char(0xD8)} + sof +
         std::string{char(0xFF), char(0xDA), 0, 8, 1, 1, 0, 0, 63, 0};
}

}  // namespace pcl_terrain::test
