/// \file lzf_decompress.cpp
/// \brief A bounds-checked LZF decoder for binary_compressed PCD data.
///
/// Our own rather than pcl::lzfDecompress so that every malformed stream gets a reason and the
/// output size is fixed by the caller's budget, not by the stream.

#include "io_detail.h"

#include <string>

namespace pcl_terrain {
namespace io {
namespace detail {

bool lzfDecompress(const std::uint8_t* in, std::size_t in_size, std::uint8_t* out,
                   std::size_t out_size, std::string& error) {
  std::size_t ip = 0;
  std::size_t op = 0;
  while (ip < in_size) {
    const unsigned ctrl = in[ip++];
    if (ctrl < 32) {  // a run of ctrl + 1 literal bytes
      const std::size_t run = ctrl + 1;
      if (ip + run > in_size) {
        error = "LZF stream ends inside a literal run";
        return false;
      }
      if (op + run > out_size) {
        error = "LZF stream expands beyond " + std::to_string(out_size) + " bytes";
        return false;
      }
      for (std::size_t k = 0; k < run; ++k) out[op++] = in[ip++];
      continue;
    }
    // A back-reference: length (ctrl >> 5) + 2, distance from the high 5 bits and the next byte.
    std::size_t length = ctrl >> 5;
    if (length == 7) {
      if (ip >= in_size) {
        error = "LZF stream ends inside a back-reference";
        return false;
      }
      length += in[ip++];
    }
    if (ip >= in_size) {
      error = "LZF stream ends inside a back-reference";
      return false;
    }
    const std::size_t distance = ((static_cast<std::size_t>(ctrl & 0x1f) << 8) | in[ip++]) + 1;
    length += 2;
    if (distance > op) {
      error = "LZF back-reference before the start of the data";
      return false;
    }
    if (op + length > out_size) {
      error = "LZF stream expands beyond " + std::to_string(out_size) + " bytes";
      return false;
    }
    // Byte by byte: the source may overlap what is being written (runs of one repeated value).
    for (std::size_t k = 0; k < length; ++k, ++op) out[op] = out[op - distance];
  }
  if (op != out_size) {
    error = "LZF stream yields " + std::to_string(op) + " bytes, the block says " +
            std::to_string(out_size);
    return false;
  }
  return true;
}

}  // namespace detail
}  // namespace io
}  // namespace pcl_terrain
