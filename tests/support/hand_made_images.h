#pragma once
// Image files made byte by byte, for the checks that must refuse a bad header before decoding it:
// PNGs with any header and valid CRCs, and JPEG marker sequences up to the first scan.
#include <cstdint>
#include <string>

namespace pcl_terrain::test {

/// \brief v as four bytes, most significant first (PNG's integers).
std::string bigEndian32(std::uint32_t v);

/// \brief One PNG chunk: length, type, data and the CRC over type and data.
std::string pngChunk(const std::string& type, const std::string& data);

/// \brief raw compressed with zlib (what a PNG's IDAT holds).
std::string deflateBytes(const std::string& raw);

/// \brief A PNG with this header (width, height [px], bit depth, colour type, interlace method)
/// whose image data is raw (filtered rows) deflated; extra_chunks go between IHDR and IDAT.
std::string handMadePng(std::uint32_t width, std::uint32_t height, int depth, int colour,
                        const std::string& raw, const std::string& extra_chunks = "",
                        int interlace = 0);

/// \brief A baseline JPEG's markers up to its first scan (SOI, SOF0, SOS; no entropy data):
/// sample depth [bits], height and width [px], colour components.
std::string jpegHeader(int depth, std::uint32_t height, std::uint32_t width, int components);

}  // namespace pcl_terrain::test
