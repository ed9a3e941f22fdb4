/// \file pcd_body_reader.cpp
/// \brief Reads the data section of a PCD file ourselves instead of through pcl::PCDReader.
///
/// PCL 1.13 keeps reading header lines after DATA (a binary body starting with "FIELDS\n"
/// empties the field list and crashes pcl::getFieldsList), reads compressed clouds that have a
/// "_" padding field with the wrong stride, and parses ascii words as zeros. Here the header
/// ends at DATA, the layout comes from parsePcdHeader() alone, and every value is checked.

#include "io_detail.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <type_traits>

namespace pcl_terrain {
namespace io {
namespace detail {
namespace {

std::uint8_t pclDatatype(const PcdField& f) {
  using F = pcl::PCLPointField;
  switch (f.type) {
    case 'F':
      return f.size == 8 ? F::FLOAT64 : F::FLOAT32;
    case 'I':
      return f.size == 1 ? F::INT8 : f.size == 2 ? F::INT16 : f.size == 4 ? F::INT32 : F::INT64;
    default:
      return f.size == 1 ? F::UINT8 : f.size == 2 ? F::UINT16 : f.size == 4 ? F::UINT32 : F::UINT64;
  }
}

bool readBytes(std::ifstream& in, std::uint64_t at, std::uint8_t* out, std::uint64_t count,
               std::string& error) {
  in.seekg(static_cast<std::streamoff>(at));
  in.read(reinterpret_cast<char*>(out), static_cast<std::streamsize>(count));
  if (static_cast<std::uint64_t>(in.gcount()) != count) {
    error = "truncated: the file ended while reading its data";
    return false;
  }
  return true;
}

/// Undoes PCL's plane layout (all x, then all y, ...) into interleaved points.
bool readCompressed(std::ifstream& in, const PcdHeader& h, pcl::PCLPointCloud2& blob,
                    std::string& error) {
  std::uint8_t words[8];
  if (!readBytes(in, h.data_offset, words, 8, error)) return false;
  std::uint32_t compressed = 0, uncompressed = 0;
  std::memcpy(&compressed, words, 4);
  std::memcpy(&uncompressed, words + 4, 4);  // both checked against the file by parsePcdHeader
  std::vector<std::uint8_t> packed(compressed);
  if (!readBytes(in, h.data_offset + 8, packed.data(), compressed, error)) return false;
  std::vector<std::uint8_t> planes(uncompressed);
  std::string reason;
  if (!lzfDecompress(packed.data(), packed.size(), planes.data(), planes.size(), reason)) {
    error = "corrupt compressed data: " + reason;
    return false;
  }
  // Freed before the points are allocated: the decode budget (kCompressedDecodeFloor) counts the
  // expanded block and the points, not the packed block as well.
  std::vector<std::uint8_t>().swap(packed);
  blob.data.assign(h.points * h.point_size, 0);
  // Planes for every field, or (PCL's writers) for every field but the "_" padding.
  const bool with_padding = uncompressed == h.points * h.point_size;
  std::size_t plane_start = 0;
  for (const PcdField& f : h.layout) {
    if (f.name == "_" && !with_padding) continue;
    const std::size_t width = std::size_t{f.size} * f.count;
    for (std::size_t i = 0; i < h.points; ++i)
      std::memcpy(&blob.data[i * h.point_size + f.offset], &planes[plane_start + i * width], width);
    plane_start += width * h.points;
  }
  return true;
}

template <typename T>
bool parseInteger(const std::string& word, std::uint8_t* out) {
  T v{};
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
  if (ec != std::errc() || end != word.data() + word.size()) return false;
  std::memcpy(out, &v, sizeof(T));
  return true;
}

// A signed ('I') or unsigned ('U') field of size bytes (1, 2, 4, else 8).
template <bool kSigned>
bool parseIntegerOfSize(std::size_t size, const std::string& word, std::uint8_t* out) {
  using I8 = std::conditional_t<kSigned, std::int8_t, std::uint8_t>;
  using I16 = std::conditional_t<kSigned, std::int16_t, std::uint16_t>;
  using I32 = std::conditional_t<kSigned, std::int32_t, std::uint32_t>;
  using I64 = std::conditional_t<kSigned, std::int64_t, std::uint64_t>;
  if (size == 1) return parseInteger<I8>(word, out);
  if (size == 2) return parseInteger<I16>(word, out);
  if (size == 4) return parseInteger<I32>(word, out);
  return parseInteger<I64>(word, out);
}

bool parseValue(const PcdField& f, const std::string& word, std::uint8_t* out) {
  if (f.type == 'F') {
    double v = 0;
    const char* first = word.data() + (word.size() > 1 && word[0] == '+' ? 1 : 0);
    const auto [end, ec] = std::from_chars(first, word.data() + word.size(), v);
    // Out of range ("1e999") is reported by from_chars; PCL's writer spells no-returns "nan".
    if (ec != std::errc() || end != word.data() + word.size()) return false;
    if (f.size == 8) {
      std::memcpy(out, &v, 8);
    } else {
      const float x = static_cast<float>(v);
      std::memcpy(out, &x, 4);
    }
    return true;
  }
  return f.type == 'I' ? parseIntegerOfSize<true>(f.size, word, out)
                       : parseIntegerOfSize<false>(f.size, word, out);
}

bool readAscii(std::ifstream& in, const PcdHeader& h, pcl::PCLPointCloud2& blob,
               std::string& error) {
  in.seekg(static_cast<std::streamoff>(h.data_offset));
  std::string line;
  std::uint64_t row = 0;
  while (std::getline(in, line)) {
    const std::vector<std::string> words = splitWords(line);
    if (words.empty()) continue;
    if (row == h.points) {
      error = "corrupt: the ascii data has more rows than the header's " +
              std::to_string(h.points) + " points";
      return false;
    }
    if (words.size() != h.values_per_point) {
      error = "corrupt: ascii row " + std::to_string(row + 1) + " has " +
              std::to_string(words.size()) + " values, the header says " +
              std::to_string(h.values_per_point);
      return false;
    }
    std::size_t w = 0;
    std::uint8_t* point = &blob.data[row * h.point_size];
    for (const PcdField& f : h.layout) {
      for (std::uint32_t c = 0; c < f.count; ++c, ++w) {
        if (!parseValue(f, words[w], point + f.offset + c * f.size)) {
          error = "corrupt: ascii row " + std::to_string(row + 1) + ", field '" + f.name + "': '" +
                  words[w].substr(0, 32) + "' is not a " +
                  (f.type == 'F' ? "number" : "whole number in range");
          return false;
        }
      }
    }
    ++row;
  }
  if (row != h.points) {
    error = "truncated: the ascii data has " + std::to_string(row) + " rows, the header promises " +
            std::to_string(h.points) + " points";
    return false;
  }
  return true;
}

}  // namespace

bool readPcdBody(const std::string& path, const PcdHeader& h, pcl::PCLPointCloud2& blob,
                 std::string& error) {
  blob = pcl::PCLPointCloud2();
  blob.width = static_cast<std::uint32_t>(h.width);
  blob.height = static_cast<std::uint32_t>(h.height);
  blob.point_step = static_cast<std::uint32_t>(h.point_size);
  blob.row_step = static_cast<std::uint32_t>(h.point_size * h.width);
  blob.is_bigendian = false;
  for (const PcdField& f : h.layout) {
    pcl::PCLPointField field;
    field.name = f.name;
    field.offset = f.offset;
    field.datatype = pclDatatype(f);
    field.count = f.count;
    blob.fields.push_back(field);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot open file";
    return false;
  }
  // Bounded before this allocation: binary by the file size, ascii by 2 bytes per value, compressed
  // by the LZF expansion limit (parsePcdHeader).
  if (h.data == "binary_compressed") return readCompressed(in, h, blob, error);
  blob.data.assign(h.points * h.point_size, 0);
  if (h.data == "binary")
    return readBytes(in, h.data_offset, blob.data.data(), blob.data.size(), error);
  return readAscii(in, h, blob, error);
}

}  // namespace detail
}  // namespace io
}  // namespace pcl_terrain
