/// \file atomic_write.cpp
/// \brief Write-to-temporary-then-rename, so an interrupted or failed tool never leaves half a
/// file.

#include "pcl_terrain/common/atomic_write.h"

#include <pcl/io/pcd_io.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>

namespace pcl_terrain {
namespace io {

namespace fs = std::filesystem;

namespace {
// A writer killed mid-write (kill -9, a crash) leaves its ".NAME.PID.N.tmp" behind: the next write
// of NAME removes those whose process no longer exists, so no partial file outlives a later run.
void removeStaleTemporaries(const fs::path& dir, const std::string& name) {
  const std::string prefix = "." + name + ".";
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string f = entry.path().filename().string();
    if (f.size() <= prefix.size() + 4 || f.compare(0, prefix.size(), prefix) != 0 ||
        f.compare(f.size() - 4, 4, ".tmp") != 0)
      continue;
    const std::string rest = f.substr(prefix.size(), f.size() - prefix.size() - 4);  // "PID.N"
    const auto dot = rest.find('.');
    if (dot == std::string::npos || dot == 0) continue;
    char* end = nullptr;
    const long pid = std::strtol(rest.c_str(), &end, 10);
    if (end != rest.c_str() + dot || pid <= 0) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == -1 && errno == ESRCH) fs::remove(entry.path(), ec);
  }
}
}  // namespace

bool writeFileAtomically(const std::string& path,
                         const std::function<bool(const std::string& tmp_path)>& writer,
                         std::string& error) {
  error.clear();
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    error = "output directory '" + dir.string() + "' does not exist";
    return false;
  }
  if (fs::is_directory(target, ec)) {
    error = "output path is a directory";
    return false;
  }
  removeStaleTemporaries(dir, target.filename().string());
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
  return writeFileAtomically(
      path,
      [&text](const std::string& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        return static_cast<bool>(out.flush());
      },
      error);
}

namespace {
template <typename PointT>
bool saveBinaryPcd(const std::string& path, const pcl::PointCloud<PointT>& cloud,
                   std::string& error) {
  return writeFileAtomically(
      path,
      [&cloud](const std::string& tmp) {
        pcl::PCDWriter writer;
        return writer.writeBinary(tmp, cloud) == 0;
      },
      error);
}
}  // namespace

bool savePcdAtomically(const std::string& path, const pcl::PointCloud<pcl::PointXYZL>& cloud,
                       std::string& error) {
  return saveBinaryPcd(path, cloud, error);
}

bool savePcdAtomically(const std::string& path, const pcl::PointCloud<pcl::PointXYZ>& cloud,
                       std::string& error) {
  return saveBinaryPcd(path, cloud, error);
}

}  // namespace io
}  // namespace pcl_terrain
