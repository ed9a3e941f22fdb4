#include "hand_made_images.h"

#include <zlib.h>

#include <cstdio>  // jpeglib.h uses FILE and size_t without including them
#include <cstdlib>

#include <jpeglib.h>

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
  return handMadePngFromIdat(width, height, depth, colour, deflateBytes(raw), extra_chunks,
                             interlace);
}

std::string handMadePngFromIdat(std::uint32_t width, std::uint32_t height, int depth, int colour,
                                const std::string& idat, const std::string& extra_chunks,
                                int interlace) {
  // IHDR: width, height, bit depth, colour type, compression 0, filter 0, interlace.
  const std::string ihdr = bigEndian32(width) + bigEndian32(height) + char(depth) + char(colour) +
                           '\0' + '\0' + char(interlace);
  return std::string("\x89PNG\r\n\x1a\n", 8) + pngChunk("IHDR", ihdr) + extra_chunks +
         pngChunk("IDAT", idat) + pngChunk("IEND", "");
}

std::string pngRows(int row_bytes, int height, const std::function<int(int, int)>& sample,
                    char filter) {
  std::string r;
  for (int y = 0; y < height; ++y) {
    r += filter;
    for (int x = 0; x < row_bytes; ++x) r += static_cast<char>(sample(x, y));
  }
  return r;
}

std::string encodeJpeg(int width, int height, int components, const std::string& pixels,
                       bool progressive) {
  jpeg_compress_struct cinfo{};
  jpeg_error_mgr err{};
  cinfo.err = jpeg_std_error(&err);  // a test's own valid input: the default exit() is fine
  jpeg_create_compress(&cinfo);
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&cinfo, &buffer, &size);
  cinfo.image_width = static_cast<JDIMENSION>(width);
  cinfo.image_height = static_cast<JDIMENSION>(height);
  cinfo.input_components = components;
  cinfo.in_color_space = components == 1 ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_set_defaults(&cinfo);
  jpeg_set_quality(&cinfo, 100, TRUE);
  for (int c = 0; c < cinfo.num_components; ++c)
    cinfo.comp_info[c].h_samp_factor = cinfo.comp_info[c].v_samp_factor = 1;
  if (progressive) jpeg_simple_progression(&cinfo);
  jpeg_start_compress(&cinfo, TRUE);
  const std::size_t row_bytes = static_cast<std::size_t>(width) * components;
  while (cinfo.next_scanline < cinfo.image_height) {
    auto* row = reinterpret_cast<JSAMPROW>(
        const_cast<char*>(pixels.data() + cinfo.next_scanline * row_bytes));
    jpeg_write_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_compress(&cinfo);
  jpeg_destroy_compress(&cinfo);
  std::string out(reinterpret_cast<const char*>(buffer), size);
  std::free(buffer);
  return out;
}

namespace {

/// 16 x 16 gray, sample x + 16 y, filter byte \a filter on every row.
std::string gradientRows(char filter = 0) {
  return pngRows(
      16, 16, [](int x, int y) { return x + 16 * y; }, filter);
}

std::string grayIhdr16() {
  return bigEndian32(16) + bigEndian32(16) + std::string{8, 0, 0, 0, 0};
}

}  // namespace

std::string pngWithBadAdler32() {
  std::string idat = deflateBytes(gradientRows());
  idat.back() = static_cast<char>(idat.back() ^ 0x5A);  // the last byte of the Adler-32
  return handMadePngFromIdat(16, 16, 8, 0, idat);
}

std::string pngWithUnknownCriticalChunk() {
  // Upper-case first letter: critical, so a decoder that does not know it must stop.
  return handMadePng(16, 16, 8, 0, gradientRows(), pngChunk("CRIT", "abc"));
}

std::string pngWithSecondIhdr() {
  return handMadePng(16, 16, 8, 0, gradientRows(), pngChunk("IHDR", grayIhdr16()));
}

std::string pngWithFilterByte5() {
  return handMadePng(16, 16, 8, 0, gradientRows(5));
}

std::string jpegHeader(int depth, std::uint32_t height, std::uint32_t width, int components) {
  return jpegHeaderWithFrame(0xC0, depth, height, width, components);
}

std::string jpegHeaderWithFrame(int frame_marker, int depth, std::uint32_t height,
                                std::uint32_t width, int components) {
  std::string sof = {char(0xFF), char(frame_marker)};
  const int length = 8 + 3 * components;
  sof += {char(length >> 8),   char(length & 0xff), char(depth),        char(height >> 8),
          char(height & 0xff), char(width >> 8),    char(width & 0xff), char(components)};
  for (int c = 0; c < components; ++c) sof += {char(c + 1), char(0x11), char(0)};
  return std::string{char(0xFF), char(0xD8)} + sof +
         std::string{char(0xFF), char(0xDA), 0, 8, 1, 1, 0, 0, 63, 0};
}

}  // namespace pcl_terrain::test
