/// \file rdr_case.cpp
/// \brief Conditions over a case, their readable form and the vocabulary check.

#include <pcl_terrain/driving/driving_errors.h>
#include <pcl_terrain/driving/rdr_case.h>

#include <pcl_terrain/common/enum_names.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace pcl_terrain {

bool RdrCase::has(const std::string& feature) const {
  const auto it = features.find(feature);
  return it != features.end() && it->second;
}

bool RdrCondition::holds(const RdrCase& c) const {
  switch (op) {
    case RdrOp::Present:
      return c.has(name);
    case RdrOp::Absent:
      return !c.has(name);
    default:
      break;
  }
  const auto it = c.numbers.find(name);
  // A number the case lacks is unknown: no test on it may hold (NaN compares false as well).
  if (it == c.numbers.end()) return false;
  const double v = it->second;
  switch (op) {
    case RdrOp::Less:
      return v < threshold;
    case RdrOp::LessEqual:
      return v <= threshold;
    case RdrOp::Greater:
      return v > threshold;
    case RdrOp::GreaterEqual:
      return v >= threshold;
    default:
      return false;
  }
}

namespace {
// Only the number tests have symbols; Present and Absent are written as "x" and "not x".
constexpr EnumName<RdrOp> kOpSymbols[] = {{RdrOp::Less, "<"},
                                          {RdrOp::LessEqual, "<="},
                                          {RdrOp::Greater, ">"},
                                          {RdrOp::GreaterEqual, ">="}};
}  // namespace

std::string rdrOpSymbol(RdrOp op) {
  if (const char* symbol = enumName(kOpSymbols, op, nullptr)) return symbol;
  throw std::invalid_argument("feature tests have no operator symbol");
}

RdrOp rdrOpFromSymbol(const std::string& symbol) {
  if (const std::optional<RdrOp> op = enumFromName(kOpSymbols, symbol)) return *op;
  throw std::invalid_argument("unknown operator '" + symbol + "' (use <, <=, > or >=)");
}

std::string RdrCondition::toString() const {
  if (op == RdrOp::Present) return name;
  if (op == RdrOp::Absent) return "not " + name;
  std::ostringstream s;
  s.precision(15);  // readable, and enough to tell thresholds apart
  s << name << ' ' << rdrOpSymbol(op) << ' ' << threshold;
  return s.str();
}

std::string conditionsToString(const std::vector<RdrCondition>& conditions) {
  if (conditions.empty()) return "true";
  std::string s;
  for (const RdrCondition& c : conditions) s += (s.empty() ? "" : " AND ") + c.toString();
  return s;
}

namespace {

std::string joinNames(const std::set<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}

}  // namespace

void RdrVocabulary::check(const RdrCondition& condition, const std::string& where) const {
  if (empty()) return;
  if (condition.isFeatureTest()) {
    if (!features.count(condition.name))
      throw UnknownFeatureError(where + "unknown feature '" + condition.name +
                                "' (known: " + joinNames(features) + ")");
  } else if (!numbers.count(condition.name)) {
    throw UnknownFeatureError(where + "unknown number '" + condition.name +
                              "' (known: " + joinNames(numbers) + ")");
  }
}

}  // namespace pcl_terrain
