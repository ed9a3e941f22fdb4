#pragma once
/// \file detector_set.h
/// \brief The detectors of a robot, loaded from a JSON file; they give the feature vocabulary of
/// the rules.

#include <pcl_terrain/driving/block_feature_detector.h>
#include <pcl_terrain/driving/driving_errors.h>
#include <pcl_terrain/driving/rdr_case.h>

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

namespace pcl_terrain {

/// \brief A detector file: robot footprint, confidence threshold, announced numbers, detectors.
/// Format in docs/DRIVING.md (format "pcl_terrain.detectors", version 1).
class DetectorSet {
 public:
  /// \brief Current detector file format version; fromJson() refuses others.
  static constexpr int kFormatVersion = 1;

  /// \brief Parses detector file content. Throws DrivingFileError naming `source`, the detector
  /// (index and name) and the bad key or value: unknown or missing keys, wrong types, unknown
  /// pattern, empty or inverted region, thresholds out of range, duplicate or malformed names.
  static DetectorSet fromJson(const nlohmann::json& j, const std::string& source = "detectors");
  /// \brief Reads a detector file; throws DrivingFileError naming the file (and line:column of a
  /// parse error), or as fromJson().
  static DetectorSet load(const std::string& path);

  /// \brief Runs every detector, in file order. `confidence` (optional, one per block) hides
  /// blocks below getMinConfidence(); `cell` [m] must be > 0 (throws std::invalid_argument),
  /// as must confidence's size match blocks'.
  std::vector<BlockFeature> detect(const std::vector<Block>& blocks, double cell,
                                   const std::vector<double>* confidence = nullptr) const;
  /// \brief The rule case for detected features plus numbers (e.g. {"pitch_deg", 4.0}).
  static RdrCase toCase(const std::vector<BlockFeature>& features,
                        const std::map<std::string, double>& numbers = {});

  /// \brief Detector names as features, getNumbers() as numbers.
  RdrVocabulary vocabulary() const;
  /// \brief The detectors, in file order.
  const std::vector<BlockFeatureDetector>& detectors() const { return detectors_; }
  /// \brief Adds a detector (name must be new and [a-z0-9_]+, else std::invalid_argument).
  void addDetector(const BlockFeatureDetector& detector);
  /// \brief The robot's footprint [cells].
  const RobotFootprint& getFootprint() const { return footprint_; }
  /// \brief Sets the robot's footprint [cells]; throws std::invalid_argument unless length and
  /// width > 0.
  void setFootprint(const RobotFootprint& footprint);
  /// \brief Blocks with confidence below this are ignored (default 0: none).
  double getMinConfidence() const { return min_confidence_; }
  /// \brief Sets the confidence threshold, in [0, 1] (else std::invalid_argument).
  void setMinConfidence(double c);
  /// \brief Number names rules may test (attitude: roll_deg, pitch_deg, ...).
  const std::vector<std::string>& getNumbers() const { return numbers_; }
  /// \brief Sets the number names.
  void setNumbers(const std::vector<std::string>& numbers) { numbers_ = numbers; }

 private:
  std::vector<BlockFeatureDetector> detectors_;
  RobotFootprint footprint_;
  double min_confidence_ = 0.0;
  std::vector<std::string> numbers_;
};

}  // namespace pcl_terrain
