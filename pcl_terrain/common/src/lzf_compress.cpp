/// \file lzf_compress.cpp
/// \brief An LZF encoder for binary_compressed PCD data (the format lzf_decompress.cpp reads).
///
/// Greedy matching through a hash of the next three bytes, as liblzf does: any valid LZF stream
/// is a valid PCD body, so the exact choice of matches only changes the file size.

#include "io_detail.h"

#include <algorithm>
#include <array>

namespace pcl_terrain {
namespace io {
namespace detail {

namespace {
constexpr std::size_t kMaxLiteralRun = 32;      // a literal control byte holds run - 1 < 32
constexpr std::size_t kMaxDistance = 8192;      // 13 bits of distance - 1
constexpr std::size_t kMinMatch = 3;            // length - 2 must be >= 1 to tell it from a literal
constexpr std::size_t kMaxMatch = 7 + 255 + 2;  // 3 length bits, one extension byte, plus 2
constexpr int kHashBits = 14;

std::uint32_t hash3(const std::uint8_t* p) {
  const std::uint32_t v = (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | p[2];
  return (v * 2654435761u) >> (32 - kHashBits);
}
}  // namespace

std::vector<std::uint8_t> lzfCompress(const std::uint8_t* in, std::size_t in_size) {
  std::vector<std::uint8_t> out;
  out.reserve(in_size + in_size / kMaxLiteralRun + 16);
  std::vector<std::int64_t> last_seen(std::size_t{1} << kHashBits, -1);
  std::size_t literal_start = 0;  // first byte of the pending literal run
  auto flushLiterals = [&](std::size_t end) {
    while (literal_start < end) {
      const std::size_t run = std::min(kMaxLiteralRun, end - literal_start);
      out.push_back(static_cast<std::uint8_t>(run - 1));
      out.insert(out.end(), in + literal_start, in + literal_start + run);
      literal_start += run;
    }
  };
  std::size_t ip = 0;
  while (ip + kMinMatch <= in_size) {
    const std::uint32_t h = hash3(in + ip);
    const std::int64_t candidate = last_seen[h];
    last_seen[h] = static_cast<std::int64_t>(ip);
    if (candidate >= 0 && ip - static_cast<std::size_t>(candidate) <= kMaxDistance) {
      const std::size_t ref = static_cast<std::size_t>(candidate);
      const std::size_t limit = std::min(kMaxMatch, in_size - ip);
      std::size_t length = 0;
      while (length < limit && in[ref + length] == in[ip + length]) ++length;
      if (length >= kMinMatch) {
        flushLiterals(ip);
        const std::size_t distance = ip - ref - 1;
        const std::size_t code = length - 2;
        if (code < 7) {
          out.push_back(static_cast<std::uint8_t>((code << 5) | (distance >> 8)));
        } else {
          out.push_back(static_cast<std::uint8_t>((7u << 5) | (distance >> 8)));
          out.push_back(static_cast<std::uint8_t>(code - 7));
        }
        out.push_back(static_cast<std::uint8_t>(distance & 0xff));
        // Remember the positions inside the match too: the next field's values repeat them.
        for (std::size_t k = 1; k < length && ip + k + kMinMatch <= in_size; ++k)
          last_seen[hash3(in + ip + k)] = static_cast<std::int64_t>(ip + k);
        ip += length;
        literal_start = ip;
        continue;
      }
    }
    ++ip;
  }
  flushLiterals(in_size);
  return out;
}

}  // namespace detail
}  // namespace io
}  // namespace pcl_terrain
