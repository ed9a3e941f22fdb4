#include "png_check.h"

#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

namespace pcl_terrain::texton::detail {
namespace {

std::uint32_t be32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

}  // namespace

std::string checkPng(const std::string& path, PngInfo& info) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<unsigned char> b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() < 8 || std::memcmp(b.data(), sig, 8) != 0) return "bad PNG signature";
  std::size_t pos = 8;
  bool first = true, end = false;
  std::vector<unsigned char> idat;
  while (pos < b.size()) {
    if (b.size() - pos < 12) return "truncated PNG (partial chunk header)";
    const std::uint32_t len = be32(&b[pos]);
    if (len > b.size() - pos - 12) return "truncated PNG (chunk runs past the end of the file)";
    const unsigned char* type = &b[pos + 4];
    const unsigned char* data = &b[pos + 8];
    const std::uint32_t crc = static_cast<std::uint32_t>(crc32(crc32(0L, Z_NULL, 0), type, len + 4));
    if (crc != be32(&b[pos + 8 + len])) return "corrupt PNG (chunk CRC mismatch)";
    const std::string t(reinterpret_cast<const char*>(type), 4);
    if (first && (t != "IHDR" || len < 13)) return "corrupt PNG (IHDR is not the first chunk)";
    if (t == "IHDR") {
      info.width = static_cast<int>(be32(data));
      info.height = static_cast<int>(be32(data + 4));
      info.bit_depth = data[8];
      info.colour_type = data[9];
    } else if (t == "IDAT") {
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
  // Inflate into a scratch buffer only to prove the stream is complete and valid.
  z_stream zs{};
  if (inflateInit(&zs) != Z_OK) return "zlib initialisation failed";
  zs.next_in = idat.data();
  zs.avail_in = static_cast<uInt>(idat.size());
  std::vector<unsigned char> scratch(1 << 16);
  int rc = Z_OK;
  while (rc == Z_OK) {
    zs.next_out = scratch.data();
    zs.avail_out = static_cast<uInt>(scratch.size());
    rc = inflate(&zs, Z_NO_FLUSH);
    if (rc == Z_BUF_ERROR && zs.avail_in == 0) break;
  }
  inflateEnd(&zs);
  if (rc != Z_STREAM_END) return "corrupt PNG (image data does not inflate)";
  return {};
}

}  // namespace pcl_terrain::texton::detail
