#pragma once
/// \file las_detail.h
/// \brief The byte layout of LAS shared by its reader and writer: one list of the header fields
/// (transferHeader) walked by a decoder and an encoder, and the point record codec. Not installed.

#include "pcl_terrain/common/las_file.h"

#include <algorithm>
#include <cstring>
#include <string>

namespace pcl_terrain {
namespace io {
namespace detail {

// LAS is little-endian; the memcpy below takes its values as they are.
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "LAS codec assumes a little-endian host");

constexpr std::size_t kLasHeaderSize10 = 227;  ///< header of LAS 1.0-1.2 [bytes]
constexpr std::size_t kLasHeaderSize13 = 235;  ///< LAS 1.3 adds the waveform start [bytes]
constexpr std::size_t kLasHeaderSize14 = 375;  ///< LAS 1.4 adds EVLRs and 64-bit counts [bytes]
constexpr std::size_t kVlrHeaderSize = 54;     ///< VLR header: 16-bit length [bytes]
constexpr std::size_t kEvlrHeaderSize = 60;    ///< EVLR header: 64-bit length [bytes]
constexpr std::size_t kPointFormatByte = 104;  ///< where the point format sits in the header
constexpr std::uint8_t kLazBits = 0xC0;        ///< LASzip marks its files in the format byte

/// \brief Header size a version needs [bytes].
inline std::size_t lasHeaderSize(int minor) {
  return minor >= 4 ? kLasHeaderSize14 : minor == 3 ? kLasHeaderSize13 : kLasHeaderSize10;
}

/// \brief Decodes little-endian values from a buffer in order; reads past its end give zeros.
class ByteDecoder {
 public:
  ByteDecoder(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  template <typename T>
  void operator()(T& v) {
    std::uint8_t b[sizeof(T)] = {};
    for (std::size_t k = 0; k < sizeof(T); ++k, ++at_) b[k] = at_ < size_ ? data_[at_] : 0;
    std::memcpy(&v, b, sizeof(T));
  }
  template <typename T, std::size_t N>
  void operator()(std::array<T, N>& a) {
    for (T& v : a) (*this)(v);
  }
  /// Fixed-width text: the bytes up to the first NUL.
  void text(std::string& s, std::size_t width) {
    s.clear();
    bool end = false;
    for (std::size_t k = 0; k < width; ++k, ++at_) {
      const char c = at_ < size_ ? static_cast<char>(data_[at_]) : '\0';
      end = end || c == '\0';
      if (!end) s.push_back(c);
    }
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

/// \brief Appends little-endian values to a byte string.
class ByteEncoder {
 public:
  explicit ByteEncoder(std::string& out) : out_(out) {}
  template <typename T>
  void operator()(const T& v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    out_.append(b, sizeof(T));
  }
  template <typename T, std::size_t N>
  void operator()(const std::array<T, N>& a) {
    for (const T& v : a) (*this)(v);
  }
  /// Fixed-width text, NUL-padded (longer text is cut).
  void text(const std::string& s, std::size_t width) {
    const std::size_t n = std::min(s.size(), width);
    out_.append(s, 0, n);
    out_.append(width - n, '\0');
  }

 private:
  std::string& out_;
};

/// \brief The header fields in file order after "LASF", for a ByteDecoder (H = LasHeader) or a
/// ByteEncoder (H = const LasHeader): the one place that knows the layout. Fields of 1.3 and
/// 1.4 are transferred when \a minor has them.
template <typename Io, typename H>
void transferHeader(Io& io, H& h, int minor) {
  io(h.file_source_id);
  io(h.global_encoding);
  io(h.project_id);
  io(h.version_major);
  io(h.version_minor);
  io.text(h.system_identifier, 32);
  io.text(h.generating_software, 32);
  io(h.creation_day);
  io(h.creation_year);
  io(h.header_size);
  io(h.offset_to_point_data);
  io(h.number_of_vlrs);
  io(h.point_format);
  io(h.point_record_length);
  io(h.legacy_point_count);
  io(h.legacy_points_by_return);
  io(h.scale);
  io(h.offset);
  for (int a = 0; a < 3; ++a) {  // the spec's order: max x, min x, max y, min y, max z, min z
    io(h.max[a]);
    io(h.min[a]);
  }
  if (minor >= 3) io(h.start_of_waveform_data);
  if (minor >= 4) {
    io(h.start_of_first_evlr);
    io(h.number_of_evlrs);
    io(h.point_count);
    io(h.points_by_return);
  }
}

/// \brief The fields of a VLR header (L = std::uint16_t) or EVLR header (L = std::uint64_t), with
/// the payload length \a len, in file order.
template <typename Io, typename V, typename L>
void transferVlrHeader(Io& io, V& v, L& len) {
  io(v.reserved);
  io.text(v.user_id, 16);
  io(v.record_id);
  io(len);
  io.text(v.description, 32);
}

/// \brief Decodes a record of \a format (standard part) with \a h's scale and offset.
LasPoint decodeLasRecord(const std::uint8_t* record, const LasHeader& h);

/// \brief Encodes \a p as a record of \a h's format into \a out (h.point_record_length bytes;
/// bytes past the standard length are zeros).
/// \return false with the reason for a coordinate or field that the format cannot hold
bool encodeLasRecord(const LasPoint& p, const LasHeader& h, std::uint8_t* out, std::string& error);

/// \brief Checks a decoded header against the file size and the limits (see readLas()).
bool checkLasHeader(const LasHeader& h, std::uint64_t file_size, std::string& error);

/// \brief Reads the VLRs (after the header) and EVLRs (1.4) of a file whose header passed
/// checkLasHeader(), checking that each stays inside its part of the file.
bool readLasVlrs(const std::vector<std::uint8_t>& bytes, const LasHeader& h,
                 std::vector<LasVlr>& vlrs, std::string& error);

}  // namespace detail
}  // namespace io
}  // namespace pcl_terrain
