#pragma once
/// \file driving_errors.h
/// \brief Typed exceptions of the driving module, so a tool can tell an operator's mistake from a
/// bad file.

#include <stdexcept>
#include <string>

namespace pcl_terrain {

/// \brief A detector or rule file that cannot be read, does not parse or breaks the format;
/// the message names the file and the line, detector or rule.
class DrivingFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// \brief A condition or rule names a feature or number the detector set does not define;
/// the message names it (and the rule, when there is one).
class UnknownFeatureError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// \brief A new rule fails the cornerstone check (or is otherwise impossible); the message says
/// which condition fails for the new case, or that the conditions hold for the cornerstone of
/// the named rule.
class RuleRejectedError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace pcl_terrain
