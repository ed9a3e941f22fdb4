#include "pcl_terrain/common/text_file.h"

#include "io_detail.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace pcl_terrain::io {

bool readTextFile(const std::string& path, std::string& text, std::string& error,
                  std::size_t max_bytes) {
  text.clear();
  std::uint64_t size = 0;
  // By path first, for the messages (and so that a FIFO is never opened at all).
  if (!detail::regularFileSize(path, size, error)) return false;
  if (size > max_bytes) {
    error = "larger than " + std::to_string(max_bytes) + " bytes";
    return false;
  }
  // Then one descriptor for everything: the file may be replaced by rename or rewritten between
  // the check above and the read (issue 30), so what is read is what the descriptor says, up to
  // max_bytes, never a size taken from another file. O_NONBLOCK: a FIFO swapped in cannot block.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    error = std::string("cannot read: ") + std::strerror(errno);
    return false;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    error = "not a regular file";
    return false;
  }
  text.resize(std::min<std::uint64_t>(static_cast<std::uint64_t>(st.st_size), max_bytes) + 1);
  std::size_t got = 0;
  while (true) {
    if (got == text.size()) {
      if (got > max_bytes) break;  // grew past the limit while being read
      text.resize(std::min(max_bytes + 1, text.size() * 2));
    }
    const ssize_t n = ::read(fd, text.data() + got, text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      error = std::string("cannot read: ") + std::strerror(errno);
      ::close(fd);
      text.clear();
      return false;
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  if (got > max_bytes) {
    text.clear();
    error = "larger than " + std::to_string(max_bytes) + " bytes";
    return false;
  }
  text.resize(got);
  return true;
}

}  // namespace pcl_terrain::io
