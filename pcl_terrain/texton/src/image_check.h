#pragma once
// Structural PNG and JPEG validation on the file's bytes before VTK sees the file. Why: VTK 9.1's
// vtkPNGReader installs no libpng error handler on every path, so a PNG with a bad bit depth or
// colour type, a palette image without PLTE, or image data that ends early makes libpng abort()
// the whole process; and both readers allocate whatever the header claims (a 69-byte JPEG header
// saying 40000 x 40000 cost 1.7 GB). Checking the header against the spec and a pixel budget, the
// chunk CRCs and the inflated size here turns those files into an ImageError naming the file.
#include <cstddef>
#include <cstdint>
#include <string>

namespace pcl_terrain::texton::detail {

/// Largest image the loaders decode [pixels]: 64 Mpx, an 8000 x 8000 photo.
constexpr std::uint64_t kMaxImagePixels = 64'000'000;

/// Header facts read while validating.
struct ImageInfo {
  std::uint32_t width = 0, height = 0;
  int bit_depth = 0;    ///< bits per sample
  int colour_type = 0;  ///< PNG colour type; for a JPEG, the number of components
};

/// Empty string when the PNG bytes are sound (signature, a valid IHDR first, known bit depth and
/// colour type pair, PLTE before IDAT for palette images, every chunk's CRC, IEND, image data that
/// inflates to at least the size the header implies, within kMaxImagePixels), else the reason.
std::string checkPng(const std::string& bytes, ImageInfo& info);

/// Empty string when the JPEG bytes have a sound marker sequence up to the first scan, with one
/// 8-bit frame header of 1 or 3 components within kMaxImagePixels, else the reason.
std::string checkJpeg(const std::string& bytes, ImageInfo& info);

}  // namespace pcl_terrain::texton::detail
