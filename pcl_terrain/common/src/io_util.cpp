/// \file io_util.cpp
/// \brief Small file and text helpers shared by the readers of cloud_io.

#include "io_detail.h"

#include <filesystem>
#include <fstream>
#include <limits>

namespace pcl_terrain {
namespace io {
namespace detail {

namespace fs = std::filesystem;

bool isNotFound(const std::error_code& ec) {
  return ec == std::errc::no_such_file_or_directory || ec == std::errc::not_a_directory;
}

bool regularFileSize(const std::string& path, std::uint64_t& size, std::string& error) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec && !isNotFound(ec)) {
    error = ec.message();  // "File name too long", "Too many levels of symbolic links", ...
    return false;
  }
  if (ec || !fs::exists(st)) {
    error = "file not found";
    return false;
  }
  if (fs::is_directory(st)) {
    error = "is a directory";
    return false;
  }
  if (!fs::is_regular_file(st)) {
    error = "not a regular file";
    return false;
  }
  size = fs::file_size(path, ec);
  if (ec) {
    error = "cannot read file size: " + ec.message();
    return false;
  }
  return true;
}

bool readHeaderPrefix(const std::string& path, std::size_t max_bytes, std::uint64_t& file_size,
                      std::string& prefix, std::string& error) {
  if (!regularFileSize(path, file_size, error)) return false;
  if (file_size == 0) {
    error = "empty file";
    return false;
  }
  return readPrefix(path, max_bytes, prefix, error);
}

bool readPrefix(const std::string& path, std::size_t max_bytes, std::string& bytes,
                std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot open file";
    return false;
  }
  bytes.assign(max_bytes, '\0');
  in.read(&bytes[0], static_cast<std::streamsize>(max_bytes));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  return true;
}

bool parseUnsigned(const std::string& text, std::uint64_t& value) {
  if (text.empty() || text.size() > 20) return false;
  std::uint64_t v = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
    const std::uint64_t digit = static_cast<std::uint64_t>(c - '0');
    if (v > (std::numeric_limits<std::uint64_t>::max() - digit) / 10) return false;
    v = v * 10 + digit;
  }
  value = v;
  return true;
}

std::vector<std::string> splitWords(const std::string& line) {
  std::vector<std::string> words;
  std::string word;
  for (char c : line) {
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
      if (!word.empty()) words.push_back(word);
      word.clear();
    } else {
      word.push_back(c);
    }
  }
  if (!word.empty()) words.push_back(word);
  return words;
}

}  // namespace detail
}  // namespace io
}  // namespace pcl_terrain
