#pragma once
/// \file image_io.h
/// \brief PNG/JPEG reading (libpng and libjpeg, from one read of the file) to colour or gray, and
/// PNG writing through VTK (no display needed).
///
/// Limits, each a constant below: the file (kMaxImageFileBytes) is read once and the checks and
/// the decoder see the same bytes; no image claims more than kMaxImagePixels; a PNG over
/// kPngFreePixels must hold at least 1/kMaxPngExpansion of its pixel data (a zlib bomb cannot
/// make a small file decode to a large image); a JPEG over kMaxJpegPixels, or larger than the
/// caller's max_side needs, is decoded at a reduced DCT scale (1/2, 1/4 or 1/8), with libjpeg's
/// working memory within kMaxJpegDecoderBytes and at most kMaxJpegScans scans.

#include <pcl_terrain/texton/colour_image.h>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace pcl_terrain::texton {

/// \brief An image file that cannot be used; what() names the file and the reason.
class ImageError : public std::runtime_error {
 public:
  /// \brief Error for file path with a human-readable reason.
  ImageError(const std::string& path, const std::string& reason)
      : std::runtime_error(path + ": " + reason) {}
};

/// \brief Smallest accepted image side [px]; smaller images carry no texture to classify.
constexpr int kMinImageSide = 8;

/// \brief Largest image file the loaders read [bytes] (256 MiB).
constexpr std::size_t kMaxImageFileBytes = std::size_t{256} << 20;

/// \brief Largest image a header may claim [pixels]: 64 Mpx, an 8000 x 8000 photo.
constexpr std::uint64_t kMaxImagePixels = 64'000'000;

/// \brief A PNG up to this size [pixels] (2048 x 2048, 48 MB as float planes) is decoded however
/// well it compresses: flat and synthetic images legitimately compress 100:1 and more.
constexpr std::uint64_t kPngFreePixels = std::uint64_t{2048} * 2048;

/// \brief Above kPngFreePixels, a PNG's image data may inflate to at most this many times the
/// file's size [ratio]. Photos and renders compress 1.5:1 to 10:1; 16:1 and more above 4 Mpx is
/// mostly flat (no texture to classify) or a zlib bomb (a 72 KB file that decoded to 4.4 GB).
constexpr std::uint64_t kMaxPngExpansion = 16;

/// \brief Largest JPEG decode output [pixels] (16 Mpx, 4608 x 3456): a larger JPEG is decoded
/// at the largest DCT scale (1/2, 1/4, 1/8) that fits. 16 Mpx is far beyond what the pipeline
/// works at (TextonBoost's max_side is 160 px, the seed shrinks photos 4x).
constexpr std::uint64_t kMaxJpegPixels = 16'000'000;

/// \brief libjpeg's working memory per decode [bytes] (256 MiB): a progressive JPEG keeps every
/// DCT coefficient (2 bytes per sample at full size); one needing more is refused.
constexpr std::size_t kMaxJpegDecoderBytes = std::size_t{256} << 20;

/// \brief Most scans a JPEG may have (TurboJPEG's own scan limit); encoders write at most about
/// 10, and each scan costs a pass over the coefficients.
constexpr int kMaxJpegScans = 500;

/// \brief Reads a PNG (any colour type and bit depth, 16-bit at full precision, palette,
/// interlaced) or an 8-bit JPEG (gray or colour, baseline or progressive) as R, G, B planes in
/// [0, 1]; a gray file fills all three planes, alpha is ignored. The file is read once (see the
/// limits above).
///
/// \param max_side [px] the longer side the caller shrinks the image to afterwards (0: full
/// size); a JPEG at least twice as large is decoded at the smallest DCT scale that keeps its
/// longer side at or above max_side. A PNG always decodes at full size.
///
/// \throws ImageError for a missing, unreadable, corrupt, too large or too small
/// (< kMinImageSide) file.
ColourImage loadColourImage(const std::string& path, int max_side = 0);

/// \brief Decodes a PNG or JPEG file's bytes already in memory, as loadColourImage() does;
/// name is the file's name for the messages. \throws ImageError naming it.
ColourImage decodeColourImage(const std::string& bytes, const std::string& name, int max_side = 0);

/// \brief Reads the same files and averages the colour channels to gray in [0, 1], as the seed
/// does (section 5.1). \throws ImageError as loadColourImage().
GrayImage loadGrayImage(const std::string& path, int max_side = 0);

/// \brief True when the file name ends in .png, .jpg or .jpeg (any case).
bool hasImageExtension(const std::string& path);

/// \brief Writes an 8-bit RGB PNG; rgb holds width * height * 3 bytes, row 0 is the top row.
/// \throws ImageError when the file cannot be written.
void writeRgbPng(const std::string& path, int width, int height,
                 const std::vector<std::uint8_t>& rgb);

}  // namespace pcl_terrain::texton
