#pragma once
// Image files made byte by byte, for the checks that must refuse a bad header before decoding it:
// PNGs with any header and valid CRCs, and JPEG marker sequences up to the first scan; and JPEGs
// encoded by libjpeg from pixels the test chose, for the decoder's expected values.
#include <cstdint>
#include <functional>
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

/// \brief The same PNG with \a idat (already compressed) as its image data: for streams zlib would
/// never write (a wrong Adler-32).
std::string handMadePngFromIdat(std::uint32_t width, std::uint32_t height, int depth, int colour,
                                const std::string& idat, const std::string& extra_chunks = "",
                                int interlace = 0);

/// \brief Filtered PNG rows of a non-interlaced image: each of the height rows is the filter byte
/// then row_bytes bytes sample(x_byte, y).
std::string pngRows(int row_bytes, int height, const std::function<int(int, int)>& sample,
                    char filter = 0);

/// \brief A JPEG encoded by libjpeg at quality 100 without chroma subsampling (so flat 8 x 8
/// blocks come back within a few levels): components 1 (gray) or 3 (RGB), pixels row-major
/// interleaved, baseline or progressive.
std::string encodeJpeg(int width, int height, int components, const std::string& pixels,
                       bool progressive);

/// \brief Issue 30's four PNGs that pass the structural checks (valid CRCs, complete data) and that
/// libpng refuses while decoding; through VTK's reader each was a SIGSEGV. All 16 x 16 8-bit gray.
/// \{
std::string pngWithBadAdler32();            ///< the zlib stream's Adler-32 checksum is wrong
std::string pngWithUnknownCriticalChunk();  ///< a chunk "CRIT" before the image data
std::string pngWithSecondIhdr();            ///< IHDR twice
std::string pngWithFilterByte5();           ///< every row's filter byte is 5 (0 to 4 exist)
/// \}

/// \brief A JPEG's markers up to its first scan like jpegHeader(), with another start-of-frame
/// marker (0xC2: progressive).
std::string jpegHeaderWithFrame(int frame_marker, int depth, std::uint32_t height,
                                std::uint32_t width, int components);

/// \brief A baseline JPEG's markers up to its first scan (SOI, SOF0, SOS; no entropy data):
/// sample depth [bits], height and width [px], colour components.
std::string jpegHeader(int depth, std::uint32_t height, std::uint32_t width, int components);

}  // namespace pcl_terrain::test
