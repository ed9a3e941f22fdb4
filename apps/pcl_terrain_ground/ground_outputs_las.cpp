#include "ground_outputs_las.h"

#include <pcl_terrain/common/las_file.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace pcl_terrain::apps {

namespace {
// ASPRS class of bare earth.
constexpr std::uint8_t kGroundClass = 2;
}  // namespace

int parseNongroundClass(const std::string& text) {
  if (text == "keep") return kKeepClass;
  std::size_t used = 0;
  int value = -1;
  try {
    value = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || value < 0 || value > 31)
    throw std::invalid_argument("--nonground-class: expected 'keep' or an ASPRS class 0-31, got '" +
                                text + "'");
  return value;
}

bool writeClassifiedCopy(const io::LasFile& las, const std::string& output,
                         const pcl::Indices& ground, int nonground_class, std::string& error) {
  if (las.bytes().empty()) {
    // Only a LAS has records to give back byte for byte; a PCD or PLY has no classes to keep (the
    // loader hands a LAS input back, and leaves las empty for every other format).
    error = "--classified needs a LAS input (this is not a .las file)";
    return false;
  }
  std::vector<std::uint8_t> classes(las.size());
  for (std::size_t i = 0; i < las.size(); ++i)
    classes[i] =
        nonground_class == kKeepClass ? las.classification(i) : std::uint8_t(nonground_class);
  for (const auto i : ground) {
    if (i < 0 || static_cast<std::size_t>(i) >= classes.size()) {
      error = "ground index " + std::to_string(i) + " beyond the file's " +
              std::to_string(classes.size()) + " points";
      return false;
    }
    classes[static_cast<std::size_t>(i)] = kGroundClass;
  }
  return io::writeClassifiedLas(output, las, classes, error);
}

}  // namespace pcl_terrain::apps
