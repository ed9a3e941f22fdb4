#include "pcl_terrain/common/text_file.h"

#include "io_detail.h"

#include <cerrno>
#include <cstring>
#include <fstream>

namespace pcl_terrain::io {

bool readTextFile(const std::string& path, std::string& text, std::string& error,
                  std::size_t max_bytes) {
  text.clear();
  std::uint64_t size = 0;
  if (!detail::regularFileSize(path, size, error)) return false;
  if (size > max_bytes) {
    error = "larger than " + std::to_string(max_bytes) + " bytes";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = std::string("cannot read: ") + std::strerror(errno);
    return false;
  }
  text.resize(static_cast<std::size_t>(size));
  in.read(text.data(), static_cast<std::streamsize>(size));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return true;
}

}  // namespace pcl_terrain::io
