/// \file detector_set.cpp
/// \brief Running a detector set over blocks and turning its features into a rule case.

#include <pcl_terrain/driving/detector_set.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pcl_terrain {

namespace {

bool isFeatureName(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

}  // namespace

void DetectorSet::addDetector(const BlockFeatureDetector& detector) {
  if (!isFeatureName(detector.name))
    throw std::invalid_argument("detector name '" + detector.name +
                                "' must be non-empty and use only a-z, 0-9 and _");
  const bool taken =
      std::any_of(detectors_.begin(), detectors_.end(),
                  [&](const BlockFeatureDetector& d) { return d.name == detector.name; });
  if (taken) throw std::invalid_argument("detector name '" + detector.name + "' is used twice");
  detectors_.push_back(detector);
}

void DetectorSet::setFootprint(const RobotFootprint& footprint) {
  if (!(footprint.length_cells > 0.0) || !(footprint.width_cells > 0.0) ||
      !std::isfinite(footprint.length_cells) || !std::isfinite(footprint.width_cells) ||
      !std::isfinite(footprint.centre_forward_cells))
    throw std::invalid_argument("the robot footprint needs a finite length and width > 0 [cells]");
  footprint_ = footprint;
}

void DetectorSet::setMinConfidence(double c) {
  // Block confidence is in [0, 1] (MapBlockPoint::confidence): any other threshold is a mistake.
  if (!(c >= 0.0 && c <= 1.0)) throw std::invalid_argument("min_confidence must be in [0, 1]");
  min_confidence_ = c;
}

std::vector<BlockFeature> DetectorSet::detect(const std::vector<Block>& blocks, double cell,
                                              const std::vector<double>* confidence) const {
  if (!(cell > 0.0) || !std::isfinite(cell))
    throw std::invalid_argument("DetectorSet::detect: cell must be > 0 [m]");
  if (confidence && confidence->size() != blocks.size())
    throw std::invalid_argument("DetectorSet::detect: " + std::to_string(confidence->size()) +
                                " confidences for " + std::to_string(blocks.size()) + " blocks");
  std::vector<bool> use(blocks.size(), true);
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const Block& b = blocks[i];
    // NaN confidence fails the comparison and hides the block, as do non-finite positions or
    // heights.
    const bool confident = !confidence || (*confidence)[i] >= min_confidence_;
    use[i] = confident && std::isfinite(b.centre.x()) && std::isfinite(b.centre.y()) &&
             std::isfinite(b.height);
  }
  std::vector<BlockFeature> out;
  out.reserve(detectors_.size());
  for (const BlockFeatureDetector& d : detectors_)
    out.push_back(d.detect(blocks, use, cell, footprint_));
  return out;
}

RdrCase DetectorSet::toCase(const std::vector<BlockFeature>& features,
                            const std::map<std::string, double>& numbers) {
  RdrCase c;
  for (const BlockFeature& f : features) c.features[f.name] = f.present;
  c.numbers = numbers;
  return c;
}

RdrVocabulary DetectorSet::vocabulary() const {
  RdrVocabulary v;
  for (const BlockFeatureDetector& d : detectors_) v.features.insert(d.name);
  v.numbers.insert(numbers_.begin(), numbers_.end());
  return v;
}

}  // namespace pcl_terrain
