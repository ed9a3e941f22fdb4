#pragma once
/// \file rdr_case.h
/// \brief What Ripple-Down Rules decide on: a case (named features and numbers) and conditions over
/// it.

#include <map>
#include <set>
#include <string>
#include <vector>

namespace pcl_terrain {

/// \brief One situation: the block features that are present or absent plus named numbers
/// (attitude such as roll_deg, pitch_deg [deg]). A feature the case does not list is absent.
struct RdrCase {
  std::map<std::string, bool> features;  ///< \brief feature name -> present
  std::map<std::string, double>
      numbers;  ///< \brief number name -> value (units in the name, e.g. _deg)

  /// \brief True if the feature is listed as present.
  bool has(const std::string& feature) const;
  bool operator==(const RdrCase& other) const {
    return features == other.features && numbers == other.numbers;
  }
};

/// \brief Test a condition applies.
enum class RdrOp {
  Present,       ///< \brief the feature is present
  Absent,        ///< \brief the feature is absent (or not listed)
  Less,          ///< \brief number < threshold
  LessEqual,     ///< \brief number <= threshold
  Greater,       ///< \brief number > threshold
  GreaterEqual,  ///< \brief number >= threshold
};

/// \brief One test on a case. A number test on a number the case lacks (or that is NaN) fails.
struct RdrCondition {
  std::string name;           ///< \brief feature or number name
  RdrOp op = RdrOp::Present;  ///< \brief the test
  double threshold = 0.0;     ///< \brief for number tests only

  /// \brief Feature present.
  static RdrCondition present(const std::string& feature) { return {feature, RdrOp::Present, 0.0}; }
  /// \brief Feature absent.
  static RdrCondition absent(const std::string& feature) { return {feature, RdrOp::Absent, 0.0}; }
  /// \brief Number test, e.g. number("pitch_deg", RdrOp::Greater, 20).
  static RdrCondition number(const std::string& name, RdrOp op, double threshold) {
    return {name, op, threshold};
  }

  /// \brief True for Present and Absent.
  bool isFeatureTest() const { return op == RdrOp::Present || op == RdrOp::Absent; }
  /// \brief Whether the condition holds for the case.
  bool holds(const RdrCase& c) const;
  /// \brief Readable form: "obstacle_front", "not obstacle_left", "pitch_deg > 20".
  std::string toString() const;
  bool operator==(const RdrCondition& o) const {
    return name == o.name && op == o.op && (isFeatureTest() || threshold == o.threshold);
  }
};

/// \brief The operator symbol of a number test ("<", "<=", ">", ">="); throws for feature tests.
std::string rdrOpSymbol(RdrOp op);
/// \brief The number test for a symbol; throws std::invalid_argument naming an unknown symbol.
RdrOp rdrOpFromSymbol(const std::string& symbol);
/// \brief "a AND b AND c", or "true" for no conditions.
std::string conditionsToString(const std::vector<RdrCondition>& conditions);

/// \brief The names rules may use: the detector set's features and the numbers it announces.
/// Empty sets mean "no check" (a tree built without a detector set).
struct RdrVocabulary {
  std::set<std::string> features;  ///< \brief boolean feature names (the detectors' names)
  std::set<std::string> numbers;   ///< \brief number names (roll_deg, pitch_deg, ...)

  /// \brief True if neither set has a name (nothing is checked).
  bool empty() const { return features.empty() && numbers.empty(); }
  /// \brief Throws UnknownFeatureError "<where>unknown feature 'x' (known: a, b)" for a condition
  /// naming a feature not in features, or a number not in numbers; nothing if empty().
  void check(const RdrCondition& condition, const std::string& where = "") const;
};

}  // namespace pcl_terrain
