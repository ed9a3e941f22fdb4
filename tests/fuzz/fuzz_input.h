#pragma once
// The fuzz input as a file: the toolkit's readers take paths, as the tools give them.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace pcl_terrain::fuzz {

/// Writes the input to a per-process file ending in extension (in /dev/shm when there is one) and
/// returns its path; the same path is reused for every input of the run with that extension.
inline std::string inputFile(const std::uint8_t* data, std::size_t size,
                             const std::string& extension) {
  static const std::string base = std::string(access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp") +
                                  "/pcl_terrain_fuzz_" + std::to_string(getpid());
  const std::string path = base + extension;
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    if (size > 0) std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  return path;
}

}  // namespace pcl_terrain::fuzz
