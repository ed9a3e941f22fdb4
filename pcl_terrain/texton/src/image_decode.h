#pragma once
// PNG and JPEG decoding from bytes already in memory, through libpng and libjpeg directly. Why not
// VTK's readers: they take a path (so the file is read a second time after our checks, and a file
// swapped in between is decoded unchecked), and a libpng error longjmps into their cleanup
// (SIGSEGV on a wrong Adler-32, an unknown critical chunk, a second IHDR, a bad row filter:
// issue 30). Here every library error ends in our own setjmp frame and becomes false + a reason.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace pcl_terrain::texton::detail {

/// Interleaved samples as the decoder gave them, row 0 at the top.
struct DecodedImage {
  int width = 0;                      ///< [px]
  int height = 0;                     ///< [px]
  int channels = 0;                   ///< 1 gray, 2 gray + alpha, 3 RGB, 4 RGBA
  int bits = 8;                       ///< 8, or 16 (each sample two bytes, most significant first)
  std::vector<std::uint8_t> samples;  ///< width * height * channels * bits / 8 bytes

  /// Sample c of pixel (x, y) in [0, 1].
  float at(int x, int y, int c) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * channels + c;
    if (bits == 8) return samples[i] / 255.0f;
    return ((samples[2 * i] << 8) | samples[2 * i + 1]) / 65535.0f;
  }
};

/// Decodes a PNG (every colour type and bit depth; palette expanded to RGB, 1/2/4-bit gray to 8,
/// interlaced or not; 16-bit kept at full precision). \return false with the reason (libpng's own
/// message for corrupt data) and \a out left empty.
bool decodePng(const std::string& bytes, DecodedImage& out, std::string& reason);

/// The DCT scale a JPEG of width x height [px] is decoded at: the smallest of 1, 1/2, 1/4, 1/8
/// whose longer side is still >= max_side (0: full size) and whose pixel count is within
/// max_pixels. \return the numerator over 8 (8, 4, 2 or 1); 0 when even 1/8 is over max_pixels.
int jpegScaleNumerator(std::uint32_t width, std::uint32_t height, int max_side,
                       std::uint64_t max_pixels);

/// Decodes an 8-bit gray or YCbCr/RGB JPEG (baseline or progressive) at the scale that
/// jpegScaleNumerator() picks, to 1 or 3 channels, with libjpeg's working memory bounded by
/// max_memory [bytes] and at most max_scans scans. Warnings (data that ends early, corrupt entropy
/// data) count as errors. \return false with the reason and \a out left empty.
bool decodeJpeg(const std::string& bytes, int max_side, std::uint64_t max_pixels,
                std::size_t max_memory, int max_scans, DecodedImage& out, std::string& reason);

}  // namespace pcl_terrain::texton::detail
