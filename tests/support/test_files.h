#pragma once
// The files a test makes: a fresh directory of its own, and files written byte for byte (corrupt
// and truncated inputs).
#include <string>

namespace pcl_terrain::test {

/// \brief A fresh empty directory under the system temp dir, unique per process and call; tag
/// names it for a person looking at /tmp.
std::string makeTempDir(const std::string& tag);

/// \brief Writes bytes to path as they are.
void writeBytes(const std::string& path, const std::string& bytes);

/// \brief The whole file as bytes ("" when it cannot be read).
std::string readBytes(const std::string& path);

/// \brief Where a file of ../shared/data is, read in place (never copied into the repository):
/// PCL_TERRAIN_SOURCE_DIR (ctest sets it), else the source tree this was built from, then
/// "/../shared/data/" and relative. The caller checks that it exists and skips when it does not.
std::string sharedDataPath(const std::string& relative);

/// \brief Writes the first `fraction` (0 to 1) of src's bytes to dst: a file cut off in transit.
void writeTruncatedCopy(const std::string& src, const std::string& dst, double fraction);

}  // namespace pcl_terrain::test
