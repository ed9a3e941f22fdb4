#include <pcl_terrain/texton/image_io.h>

#include <pcl_terrain/texton/colour_space.h>

#include "image_check.h"
#include "image_decode.h"

#include <pcl_terrain/common/atomic_write.h>
#include <pcl_terrain/common/text_file.h>

#include <png.h>

#include <algorithm>
#include <cctype>
#include <new>

namespace pcl_terrain::texton {
namespace {

// libpng writes the encoded file into memory; writeTextAtomically puts it in place.
void appendPngBytes(png_structp png, png_bytep data, png_size_t size) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), size);
}
void flushNothing(png_structp) {}

/// \brief An 8-bit RGB PNG of the rows in order; false when libpng failed. No C++ object with a
/// destructor lives between setjmp and libpng's longjmp.
bool encodeRgbPng(int width, int height, const std::uint8_t* rgb, std::string& bytes) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, &bytes, appendPngBytes, flushNothing);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y)
    png_write_row(png, const_cast<png_bytep>(rgb + static_cast<std::size_t>(y) * width * 3));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

std::string lowerExtension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos) return {};
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

bool hasImageExtension(const std::string& path) {
  const std::string ext = lowerExtension(path);
  return ext == "png" || ext == "jpg" || ext == "jpeg";
}

ColourImage decodeColourImage(const std::string& bytes, const std::string& name, int max_side) {
  // The format is chosen from the magic bytes, not the name: a renamed file still reads, and a
  // non-image with an image name is refused before any decoder sees it. The checks and the
  // decoder look at the same bytes: nothing is read from the disk again.
  if (bytes.empty()) throw ImageError(name, "empty file (0 bytes)");
  const auto* magic = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t got = bytes.size();
  detail::ImageInfo info;
  detail::DecodedImage decoded;
  std::string problem;
  try {
    if (got >= 8 && magic[0] == 0x89 && magic[1] == 'P' && magic[2] == 'N' && magic[3] == 'G') {
      problem = detail::checkPng(bytes, info);
      if (problem.empty()) detail::decodePng(bytes, decoded, problem);
    } else if (got >= 3 && magic[0] == 0xFF && magic[1] == 0xD8 && magic[2] == 0xFF) {
      problem = detail::checkJpeg(bytes, info);
      if (problem.empty())
        detail::decodeJpeg(bytes, max_side, kMaxJpegPixels, kMaxJpegDecoderBytes, kMaxJpegScans,
                           decoded, problem);
    } else {
      problem = "not a PNG or JPEG file (unknown magic bytes)";
    }
  } catch (const std::bad_alloc&) {
    problem = "out of memory while decoding";
  }
  if (!problem.empty()) throw ImageError(name, problem);

  const int w = decoded.width, h = decoded.height;
  if (w < kMinImageSide || h < kMinImageSide)
    throw ImageError(name, "image too small (" + std::to_string(w) + "x" + std::to_string(h) +
                               " px, need at least " + std::to_string(kMinImageSide) +
                               " px per side)");
  // Gray+alpha and RGBA: the alpha channel is not intensity and is ignored; gray fills all three
  // planes.
  const bool colour = decoded.channels >= 3;
  ColourImage out(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) out.rgb[c].at(x, y) = decoded.at(x, y, colour ? c : 0);
  return out;
}

ColourImage loadColourImage(const std::string& path, int max_side) {
  // One read of the whole file (regular files only: a FIFO would block), bounded before anything
  // is decoded; a file swapped or rewritten afterwards cannot change what is decoded.
  std::string bytes, error;
  if (!io::readTextFile(path, bytes, error, kMaxImageFileBytes)) throw ImageError(path, error);
  return decodeColourImage(bytes, path, max_side);
}

GrayImage loadGrayImage(const std::string& path, int max_side) {
  return toGray(loadColourImage(path, max_side));
}

void writeRgbPng(const std::string& path, int width, int height,
                 const std::vector<std::uint8_t>& rgb) {
  if (width <= 0 || height <= 0 || rgb.size() != static_cast<std::size_t>(width) * height * 3)
    throw ImageError(path, "invalid image buffer for PNG writing");
  std::string bytes;
  if (!encodeRgbPng(width, height, rgb.data(), bytes)) throw ImageError(path, "cannot encode PNG");
  std::string error;
  if (!io::writeTextAtomically(path, bytes, error)) throw ImageError(path, error);
}

}  // namespace pcl_terrain::texton
