#include "test_files.h"

#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace pcl_terrain::test {

std::string sharedDataPath(const std::string& relative) {
  const char* src = std::getenv("PCL_TERRAIN_SOURCE_DIR");
  return std::string(src ? src : PCL_TERRAIN_SOURCE_DIR) + "/../shared/data/" + relative;
}

std::string makeTempDir(const std::string& tag) {
  // The process id and a counter: two test runs at once (two builds, ctest -j) never share one.
  static std::atomic<unsigned> counter{0};
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("pcl_terrain_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeTruncatedCopy(const std::string& src, const std::string& dst, double fraction) {
  const std::string bytes = readBytes(src);
  writeBytes(dst, bytes.substr(0, static_cast<std::size_t>(bytes.size() * fraction)));
}

}  // namespace pcl_terrain::test
