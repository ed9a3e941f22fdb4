/// \file atomic_write.cpp
/// \brief Write-to-temporary-then-rename, so an interrupted or failed tool never leaves half a
/// file.

#include "pcl_terrain/common/atomic_write.h"

#include "pcl_terrain/common/pcd_writer.h"

#include <atomic>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <mutex>
#include <algorithm>
#include <fstream>
#include <signal.h>
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace pcl_terrain {
namespace io {

namespace fs = std::filesystem;

namespace {
// A writer killed mid-write (kill -9, a crash) leaves its ".NAME.PID.N.tmp" behind: the first
// write of a process into a directory removes every such temporary there whose process no longer
// exists, so no partial file outlives a later run. Once per directory, not once per write: a scan
// per write made --labels into one directory quadratic (issue 30: 10,000 files in 24 s).
bool firstWriteInto(const fs::path& dir) {
  static std::mutex mutex;
  static std::set<std::string> scanned;
  std::error_code ec;
  const fs::path key = fs::absolute(dir, ec).lexically_normal();
  const std::lock_guard<std::mutex> lock(mutex);
  return scanned.insert(ec ? dir.string() : key.string()).second;
}

// The PID of ".NAME.PID.N.tmp", or 0 if f is not such a name.
long temporaryPid(const std::string& f) {
  const auto digits = [](const std::string& s) {
    return !s.empty() && s.size() < 12 &&
           std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  if (f.size() < 10 || f[0] != '.' || f.compare(f.size() - 4, 4, ".tmp") != 0) return 0;
  const std::string rest = f.substr(0, f.size() - 4);  // ".NAME.PID.N"
  const auto n_dot = rest.rfind('.');
  if (n_dot == std::string::npos || n_dot == 0 || !digits(rest.substr(n_dot + 1))) return 0;
  const auto pid_dot = rest.rfind('.', n_dot - 1);
  if (pid_dot == std::string::npos || pid_dot < 2) return 0;  // ".X." at least
  const std::string pid = rest.substr(pid_dot + 1, n_dot - pid_dot - 1);
  return digits(pid) ? std::strtol(pid.c_str(), nullptr, 10) : 0;
}

void removeStaleTemporaries(const fs::path& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const long pid = temporaryPid(entry.path().filename().string());
    if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) == -1 && errno == ESRCH)
      fs::remove(entry.path(), ec);
  }
}
}  // namespace

bool checkOutputFile(const std::string& path, std::string& error) {
  error.clear();
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    // A path through a file is the OS's ENOTDIR, not a missing folder.
    error =
        "output directory '" + dir.string() + "' " +
        (fs::exists(dir, ec) ? "is not a directory (" + std::string(std::strerror(ENOTDIR)) + ")"
                             : std::string("does not exist"));
    return false;
  }
  if (fs::is_directory(target, ec)) {
    error = "output path is a directory";
    return false;
  }
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    error = "output directory '" + dir.string() + "' is not writable: " + std::strerror(errno);
    return false;
  }
  return true;
}

bool writeFileAtomically(const std::string& path,
                         const std::function<bool(const std::string& tmp_path)>& writer,
                         std::string& error) {
  error.clear();
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!checkOutputFile(path, error)) return false;
  if (firstWriteInto(dir)) removeStaleTemporaries(dir);
  // Same directory so rename() is atomic (same file system); pid + counter keep threads and
  // concurrent processes apart; the leading dot and ".tmp" keep input scans from picking it up.
  static std::atomic<unsigned> counter{0};
  const fs::path tmp = dir / ("." + target.filename().string() + "." + std::to_string(::getpid()) +
                              "." + std::to_string(counter++) + ".tmp");
  bool ok = false;
  try {
    ok = writer(tmp.string());
    if (!ok) error = "writing failed";
  } catch (const std::exception& e) {
    error = std::string("writing failed: ") + e.what();
  } catch (...) {
    error = "writing failed";
  }
  if (ok) {
    fs::rename(tmp, target, ec);
    if (ec) {
      error = "cannot rename into place: " + ec.message();
      ok = false;
    }
  }
  if (!ok) fs::remove(tmp, ec);
  return ok;
}

bool writeTextAtomically(const std::string& path, const std::string& text, std::string& error) {
  // POSIX calls, not a stream: a failure keeps the OS's reason (issue 30: "No space left on
  // device", not "writing failed"), which writeFileAtomically reports as "writing failed: ...".
  return writeFileAtomically(
      path,
      [&text](const std::string& tmp) {
        const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
        if (fd < 0) throw std::runtime_error(std::strerror(errno));
        const char* at = text.data();
        std::size_t left = text.size();
        while (left > 0) {
          const ssize_t n = ::write(fd, at, left);
          if (n < 0 && errno == EINTR) continue;
          if (n <= 0) {
            const int why = n < 0 ? errno : ENOSPC;
            ::close(fd);
            throw std::runtime_error(std::strerror(why));
          }
          at += n;
          left -= static_cast<std::size_t>(n);
        }
        // close() reports what a delayed write-back found (NFS, quotas).
        if (::close(fd) != 0) throw std::runtime_error(std::strerror(errno));
        return true;
      },
      error);
}

bool savePcdAtomically(const std::string& path, const pcl::PointCloud<pcl::PointXYZL>& cloud,
                       std::string& error) {
  return savePcdAtomically(path, cloud, PcdData::Binary, error);
}

bool savePcdAtomically(const std::string& path, const pcl::PointCloud<pcl::PointXYZ>& cloud,
                       std::string& error) {
  return savePcdAtomically(path, cloud, PcdData::Binary, error);
}

}  // namespace io
}  // namespace pcl_terrain
