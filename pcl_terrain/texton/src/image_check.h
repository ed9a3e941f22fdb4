#pragma once
// Structural PNG and JPEG validation on the file's bytes before the decoder sees the same bytes.
// Why, now that the decoders' errors are caught (image_decode.h): a decoder allocates whatever
// the header claims (a 69-byte JPEG header saying 40000 x 40000 cost 1.7 GB through VTK), and
// these checks give a precise reason (which chunk, which rule) where libpng has a terse one.
// Checking the header against the spec and the pixel budgets of image_io.h, the chunk CRCs and
// the inflated size here turns those files into an ImageError naming the file.
#include <pcl_terrain/texton/image_io.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace pcl_terrain::texton::detail {

/// Header facts read while validating.
struct ImageInfo {
  std::uint32_t width = 0, height = 0;
  int bit_depth = 0;    ///< bits per sample
  int colour_type = 0;  ///< PNG colour type; for a JPEG, the number of components
};

/// Empty string when the PNG bytes are sound (signature, a valid IHDR first, known bit depth and
/// colour type pair, PLTE before IDAT for palette images, every chunk's CRC, IEND, image data that
/// inflates to at least the size the header implies, within kMaxImagePixels, and above
/// kPngFreePixels within kMaxPngExpansion times the file's size), else the reason.
std::string checkPng(const std::string& bytes, ImageInfo& info);

/// Empty string when the JPEG bytes have a sound marker sequence up to the first scan, with one
/// 8-bit frame header of 1 or 3 components within kMaxImagePixels, else the reason.
std::string checkJpeg(const std::string& bytes, ImageInfo& info);

}  // namespace pcl_terrain::texton::detail
