#include "image_decode.h"

#include <algorithm>
#include <csetjmp>
#include <new>
#include <cstdio>  // jpeglib.h uses FILE and size_t without including them

#include <jerror.h>
#include <jpeglib.h>

namespace pcl_terrain::texton::detail {
namespace {

// libjpeg's default error_exit calls exit(): ours longjmps to the setjmp of the stage that called
// libjpeg. Only libjpeg's C frames lie between, and the stages hold no object with a destructor;
// jpeg_destroy_decompress() then frees all that libjpeg allocated (its memory is pooled).
struct JpegContext {
  jpeg_error_mgr err{};  ///< first member: libjpeg hands us back this pointer
  jpeg_progress_mgr progress{};
  std::jmp_buf jump{};
  char message[JMSG_LENGTH_MAX] = {};
  int code = 0;       ///< libjpeg's message code, or -1 for our own scan limit
  int max_scans = 0;  ///< more scans than this is refused (a CPU bomb: each rescans the image)
};

[[noreturn]] void fail(j_common_ptr cinfo) {
  auto* ctx = reinterpret_cast<JpegContext*>(cinfo->err);
  ctx->code = cinfo->err->msg_code;
  cinfo->err->format_message(cinfo, ctx->message);
  std::longjmp(ctx->jump, 1);
}

// A warning (level -1) means corrupt or missing entropy data that libjpeg would paper over with
// gray: refused like an error, as VTK's reader did. Trace messages (level >= 0) are ignored.
void onMessage(j_common_ptr cinfo, int level) {
  if (level < 0) fail(cinfo);
}

void onProgress(j_common_ptr cinfo) {
  auto* ctx = reinterpret_cast<JpegContext*>(cinfo->err);
  const auto* dinfo = reinterpret_cast<j_decompress_ptr>(cinfo);
  if (dinfo->input_scan_number <= ctx->max_scans) return;
  ctx->code = -1;
  std::snprintf(ctx->message, sizeof ctx->message, "more than %d scans", ctx->max_scans);
  std::longjmp(ctx->jump, 1);
}

/// Reads the header and chooses the output: RGB or gray, at DCT scale num / 8. False on an error.
bool readHeader(jpeg_decompress_struct& cinfo, JpegContext& ctx, int max_side,
                std::uint64_t max_pixels, bool& too_large) {
  if (setjmp(ctx.jump)) return false;
  jpeg_read_header(&cinfo, TRUE);
  cinfo.out_color_space = cinfo.num_components == 1 ? JCS_GRAYSCALE : JCS_RGB;
  const int num = jpegScaleNumerator(cinfo.image_width, cinfo.image_height, max_side, max_pixels);
  too_large = num == 0;
  cinfo.scale_num = too_large ? 1 : static_cast<unsigned>(num);
  cinfo.scale_denom = 8;
  jpeg_calc_output_dimensions(&cinfo);
  return true;
}

/// Starts decompressing: allocates libjpeg's buffers (all coefficients of a progressive image,
/// within max_memory_to_use) and, for a multi-scan file, reads every scan. False on an error.
bool start(jpeg_decompress_struct& cinfo, JpegContext& ctx) {
  if (setjmp(ctx.jump)) return false;
  jpeg_start_decompress(&cinfo);
  return true;
}

/// Decodes every scanline into rows of width * components bytes. False on an error.
bool readRows(jpeg_decompress_struct& cinfo, JpegContext& ctx, std::uint8_t* samples) {
  if (setjmp(ctx.jump)) return false;
  const std::size_t row_bytes =
      static_cast<std::size_t>(cinfo.output_width) * cinfo.output_components;
  while (cinfo.output_scanline < cinfo.output_height) {
    JSAMPROW row = samples + cinfo.output_scanline * row_bytes;
    jpeg_read_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_decompress(&cinfo);
  return true;
}

std::string failureReason(const JpegContext& ctx, std::size_t max_memory) {
  const std::string text = ctx.message;
  if (ctx.code == JWRN_JPEG_EOF) return "truncated JPEG (libjpeg: " + text + ")";
  if (ctx.code == JERR_NO_BACKING_STORE)
    return "image too large to decode (the decoder would need more than " +
           std::to_string(max_memory >> 20) + " MiB; libjpeg: " + text + ")";
  if (ctx.code == -1) return "unsupported JPEG (" + text + ")";
  return "corrupt JPEG (libjpeg: " + text + ")";
}

}  // namespace

int jpegScaleNumerator(std::uint32_t width, std::uint32_t height, int max_side,
                       std::uint64_t max_pixels) {
  const std::uint64_t longest = std::max(width, height), shortest = std::min(width, height);
  // libjpeg rounds scaled sides up: ceil(side * num / 8).
  auto scaled = [](std::uint64_t side, int num) { return (side * num + 7) / 8; };
  auto fits = [&](int num) { return scaled(width, num) * scaled(height, num) <= max_pixels; };
  // Halving is free while the caller still gets max_side on the longer side, and the shorter
  // side stays a usable texture (kMinSide): the caller's own anti-aliased shrink does the rest.
  constexpr std::uint64_t kMinSide = 8;
  auto enough = [&](int num) {
    return max_side > 0 && scaled(longest, num) >= static_cast<std::uint64_t>(max_side) &&
           scaled(shortest, num) >= kMinSide;
  };
  int num = 8;
  while (num > 1 && (!fits(num) || enough(num / 2))) num /= 2;
  return fits(num) ? num : 0;
}

bool decodeJpeg(const std::string& bytes, int max_side, std::uint64_t max_pixels,
                std::size_t max_memory, int max_scans, DecodedImage& out, std::string& reason) {
  out = DecodedImage{};
  jpeg_decompress_struct cinfo{};
  JpegContext ctx;
  ctx.max_scans = max_scans;
  cinfo.err = jpeg_std_error(&ctx.err);
  ctx.err.error_exit = fail;
  ctx.err.emit_message = onMessage;
  jpeg_create_decompress(&cinfo);
  // Without a backing store (Debian's libjpeg has none), a progressive image whose coefficients
  // need more than this stops with JERR_NO_BACKING_STORE instead of allocating them.
  cinfo.mem->max_memory_to_use = static_cast<long>(max_memory);
  ctx.progress.progress_monitor = onProgress;
  cinfo.progress = &ctx.progress;
  jpeg_mem_src(&cinfo, reinterpret_cast<const unsigned char*>(bytes.data()),
               static_cast<unsigned long>(bytes.size()));
  bool too_large = false;
  bool ok =
      readHeader(cinfo, ctx, max_side, max_pixels, too_large) && !too_large && start(cinfo, ctx);
  if (ok) {
    // Allocated only once the scans are read: a small file claiming a large image stops before.
    // Within max_pixels (jpegScaleNumerator), so bounded; bad_alloc is caught below.
    try {
      out.samples.resize(static_cast<std::size_t>(cinfo.output_width) * cinfo.output_height *
                         cinfo.output_components);
    } catch (const std::bad_alloc&) {
      jpeg_destroy_decompress(&cinfo);
      throw;
    }
    ok = readRows(cinfo, ctx, out.samples.data());
  }
  if (ok) {
    out.width = static_cast<int>(cinfo.output_width);
    out.height = static_cast<int>(cinfo.output_height);
    out.channels = cinfo.output_components;
  }
  jpeg_destroy_decompress(&cinfo);
  if (ok) return true;
  out = DecodedImage{};
  reason = too_large ? "image too large (" + std::to_string(cinfo.image_width) + " x " +
                           std::to_string(cinfo.image_height) + " px even at 1/8 scale)"
                     : failureReason(ctx, max_memory);
  return false;
}

}  // namespace pcl_terrain::texton::detail
