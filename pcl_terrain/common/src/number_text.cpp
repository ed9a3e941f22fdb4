#include "pcl_terrain/common/number_text.h"

#include <cmath>
#include <stdexcept>

namespace pcl_terrain {

std::optional<double> parseFiniteNumber(const std::string& text) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {  // no number at all, or out of range
    return std::nullopt;
  }
  if (used != text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace pcl_terrain
