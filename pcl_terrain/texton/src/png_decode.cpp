#include "image_decode.h"

#include <pcl_terrain/texton/image_io.h>

#include <png.h>

#include <cstdio>
#include <cstring>
#include <new>

namespace pcl_terrain::texton::detail {
namespace {

// libpng reports errors by calling our error function, which must not return: it longjmps to the
// setjmp in the stage that called libpng. Only C frames (libpng's) lie between the two, and the
// stages below hold no object with a destructor, so nothing is skipped that needed cleaning up.
struct PngContext {
  const unsigned char* data = nullptr;
  std::size_t size = 0;
  std::size_t pos = 0;
  char message[256] = {};  ///< libpng's error text (fixed size: nothing to free after a longjmp)
};

void onPngError(png_structp png, png_const_charp message) {
  auto* ctx = static_cast<PngContext*>(png_get_error_ptr(png));
  std::snprintf(ctx->message, sizeof ctx->message, "%s", message ? message : "unknown error");
  png_longjmp(png, 1);
}

// Warnings (an ancillary chunk libpng skips, a benign error) leave the pixels sound: not reported.
void onPngWarning(png_structp, png_const_charp) {}

void readFromMemory(png_structp png, png_bytep out, png_size_t length) {
  auto* ctx = static_cast<PngContext*>(png_get_io_ptr(png));
  if (length > ctx->size - ctx->pos) png_error(png, "file ends early");
  std::memcpy(out, ctx->data + ctx->pos, length);
  ctx->pos += length;
}

struct PngLayout {
  png_uint_32 width = 0, height = 0;
  int channels = 0, bits = 0;
};

/// Reads the header and sets the transforms: palette to RGB, low-depth gray to 8 bits, the
/// interlace passes combined. False on a libpng error.
bool readHeader(png_structp png, png_infop info, PngLayout& layout) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  const int colour = png_get_color_type(png, info);
  const int depth = png_get_bit_depth(png, info);
  if (colour == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (colour == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  layout.width = png_get_image_width(png, info);
  layout.height = png_get_image_height(png, info);
  layout.channels = png_get_channels(png, info);
  layout.bits = png_get_bit_depth(png, info);
  return true;
}

/// Decodes every row (all passes) and reads on to IEND. False on a libpng error.
bool readRows(png_structp png, png_infop info, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  return true;
}

}  // namespace

bool decodePng(const std::string& bytes, DecodedImage& out, std::string& reason) {
  out = DecodedImage{};
  PngContext ctx;
  ctx.data = reinterpret_cast<const unsigned char*>(bytes.data());
  ctx.size = bytes.size();
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &ctx, onPngError, onPngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    reason = "out of memory (libpng)";
    return false;
  }
  png_set_read_fn(png, &ctx, readFromMemory);
  // Ancillary chunks (text, ICC profiles) are decompressed by libpng into memory of their own:
  // bound them, since the pixel budget says nothing about them [bytes].
  png_set_chunk_malloc_max(png, 8u << 20);
  PngLayout layout;
  bool ok = readHeader(png, info, layout);
  if (ok &&
      (layout.channels < 1 || layout.channels > 4 || (layout.bits != 8 && layout.bits != 16))) {
    std::snprintf(ctx.message, sizeof ctx.message, "unexpected layout after expansion");
    ok = false;
  }
  // png_check.cpp refuses this first; repeated so that the allocation below is bounded here too.
  if (ok && std::uint64_t{layout.width} * layout.height > kMaxImagePixels) {
    std::snprintf(ctx.message, sizeof ctx.message, "more than %llu pixels",
                  static_cast<unsigned long long>(kMaxImagePixels));
    ok = false;
  }
  if (ok) {
    const std::size_t row_bytes =
        static_cast<std::size_t>(layout.width) * layout.channels * layout.bits / 8;
    std::vector<png_bytep> rows;
    try {
      out.samples.resize(row_bytes * layout.height);
      rows.resize(layout.height);
    } catch (const std::bad_alloc&) {
      png_destroy_read_struct(&png, &info, nullptr);
      throw;
    }
    for (png_uint_32 y = 0; y < layout.height; ++y) rows[y] = out.samples.data() + y * row_bytes;
    ok = readRows(png, info, rows.data());
  }
  png_destroy_read_struct(&png, &info, nullptr);
  if (!ok) {
    out = DecodedImage{};
    reason = std::string("corrupt PNG (libpng: ") + ctx.message + ")";
    return false;
  }
  out.width = static_cast<int>(layout.width);
  out.height = static_cast<int>(layout.height);
  out.channels = layout.channels;
  out.bits = layout.bits;
  return true;
}

}  // namespace pcl_terrain::texton::detail
