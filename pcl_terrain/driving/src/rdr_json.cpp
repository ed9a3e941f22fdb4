/// \file rdr_json.cpp
/// \brief The rule file: RippleDownRules to and from JSON, saved atomically, validated on load.

#include "json_file.h"

#include <pcl_terrain/driving/ripple_down_rules.h>

#include <cmath>

namespace pcl_terrain {

namespace {

using nlohmann::json;
constexpr const char* kFormat = "pcl_terrain.rdr";

json caseToJson(const RdrCase& c) {
  json features = json::object(), numbers = json::object();
  for (const auto& [name, on] : c.features) features[name] = on;
  // Not-finite numbers are unknown, exactly as missing ones (RdrCondition::holds), and JSON has no
  // literal for them: leave them out rather than write a null that load() refuses.
  for (const auto& [name, v] : c.numbers)
    if (std::isfinite(v)) numbers[name] = v;
  return {{"features", features}, {"numbers", numbers}};
}

json conditionToJson(const RdrCondition& k) {
  if (k.isFeatureTest()) return {{"feature", k.name}, {"present", k.op == RdrOp::Present}};
  return {{"number", k.name}, {"op", rdrOpSymbol(k.op)}, {"value", k.threshold}};
}

RdrCase caseFromJson(const json& j, const std::string& where) {
  if (!j.is_object()) throw DrivingFileError(where + ": 'cornerstone' must be an object or null");
  driving_detail::checkKeys(j, {"features", "numbers"}, where + ": cornerstone");
  RdrCase c;
  if (j.contains("features")) {
    if (!j["features"].is_object())
      throw DrivingFileError(where + ": cornerstone 'features' must be an object");
    for (auto it = j["features"].begin(); it != j["features"].end(); ++it) {
      if (!it->is_boolean())
        throw DrivingFileError(where + ": cornerstone feature '" + it.key() +
                               "' must be true or false");
      c.features[it.key()] = it->get<bool>();
    }
  }
  if (j.contains("numbers")) {
    if (!j["numbers"].is_object())
      throw DrivingFileError(where + ": cornerstone 'numbers' must be an object");
    for (auto it = j["numbers"].begin(); it != j["numbers"].end(); ++it) {
      if (!it->is_number())
        throw DrivingFileError(where + ": cornerstone number '" + it.key() + "' must be a number");
      c.numbers[it.key()] = it->get<double>();
    }
  }
  return c;
}

RdrCondition conditionFromJson(const json& j, const std::string& where) {
  if (!j.is_object()) throw DrivingFileError(where + ": must be an object");
  if (j.contains("feature")) {
    driving_detail::checkKeys(j, {"feature", "present"}, where);
    if (!j["feature"].is_string() || j["feature"].get<std::string>().empty())
      throw DrivingFileError(where + ": 'feature' must be a non-empty string");
    if (!j.contains("present") || !j["present"].is_boolean())
      throw DrivingFileError(where + ": 'present' must be true or false");
    const std::string name = j["feature"].get<std::string>();
    return j["present"].get<bool>() ? RdrCondition::present(name) : RdrCondition::absent(name);
  }
  if (j.contains("number")) {
    driving_detail::checkKeys(j, {"number", "op", "value"}, where);
    if (!j["number"].is_string() || j["number"].get<std::string>().empty())
      throw DrivingFileError(where + ": 'number' must be a non-empty string");
    if (!j.contains("op") || !j["op"].is_string())
      throw DrivingFileError(where + ": 'op' must be a string");
    if (!j.contains("value") || !j["value"].is_number() || !std::isfinite(j["value"].get<double>()))
      throw DrivingFileError(where + ": 'value' must be a finite number");
    try {
      return RdrCondition::number(j["number"].get<std::string>(),
                                  rdrOpFromSymbol(j["op"].get<std::string>()),
                                  j["value"].get<double>());
    } catch (const std::invalid_argument& e) {
      throw DrivingFileError(where + ": " + e.what());
    }
  }
  throw DrivingFileError(where + ": needs a 'feature' or a 'number' key");
}

int childFromJson(const json& r, const char* key, int n, int id, const std::string& where) {
  if (!r.contains(key) || r[key].is_null()) return -1;
  if (!r[key].is_number_integer())
    throw DrivingFileError(where + ": '" + key + "' must be a rule id or null");
  const long long child = driving_detail::saturatedInteger(r[key]);
  if (child <= 0 || child >= n || child == id)
    throw DrivingFileError(where + ": '" + key + "' names rule " + r[key].dump() +
                           ", which is not another rule of the file (ids 1.." +
                           std::to_string(n - 1) + ")");
  return static_cast<int>(child);
}

}  // namespace

json RippleDownRules::toJson() const {
  json rules = json::array();
  for (const RdrRule& r : rules_) {
    json conditions = json::array();
    for (const RdrCondition& k : r.conditions) conditions.push_back(conditionToJson(k));
    rules.push_back({{"id", r.id},
                     {"conditions", conditions},
                     {"conclusion", r.conclusion},
                     {"cornerstone", r.cornerstone ? caseToJson(*r.cornerstone) : json(nullptr)},
                     {"except", r.except_child >= 0 ? json(r.except_child) : json(nullptr)},
                     {"if_not", r.if_not_child >= 0 ? json(r.if_not_child) : json(nullptr)}});
  }
  return {{"format", kFormat}, {"version", kFormatVersion}, {"rules", rules}};
}

RippleDownRules RippleDownRules::fromJson(const json& j, const std::string& source,
                                          const RdrVocabulary& vocabulary) {
  driving_detail::checkFormat(j, kFormat, kFormatVersion, source);
  driving_detail::checkKeys(j, {"format", "version", "rules"}, source);
  if (!j.contains("rules") || !j["rules"].is_array() || j["rules"].empty())
    throw DrivingFileError(source +
                           ": 'rules' must be a non-empty array (rule 0 is the default rule)");
  const int n = static_cast<int>(j["rules"].size());
  std::vector<RdrRule> rules(n);
  for (int i = 0; i < n; ++i) {
    const json& r = j["rules"][i];
    const std::string where = source + ": rule " + std::to_string(i);
    if (!r.is_object()) throw DrivingFileError(where + ": must be an object");
    driving_detail::checkKeys(
        r, {"id", "conditions", "conclusion", "cornerstone", "except", "if_not"}, where);
    if (!r.contains("id")) throw DrivingFileError(where + ": 'id' is missing");
    if (!r["id"].is_number_integer()) throw DrivingFileError(where + ": 'id' must be an integer");
    const long long id = driving_detail::saturatedInteger(r["id"]);
    // Name a repeated id as such: it is the usual result of copying a rule by hand.
    if (id >= 0 && id < i)
      throw DrivingFileError(where + ": duplicate id " + std::to_string(id) + " (rule " +
                             std::to_string(id) + " already has it; ids are the rules' positions)");
    if (id != i)
      throw DrivingFileError(where + ": 'id' is " + r["id"].dump() + ", must be " +
                             std::to_string(i) + " (ids are the rules' positions)");
    RdrRule& rule = rules[i];
    rule.id = i;
    if (!r.contains("conclusion")) throw DrivingFileError(where + ": 'conclusion' is missing");
    if (!r["conclusion"].is_string() || r["conclusion"].get<std::string>().empty())
      throw DrivingFileError(where + ": 'conclusion' must be a non-empty string");
    rule.conclusion = r["conclusion"].get<std::string>();
    if (!r.contains("conditions")) throw DrivingFileError(where + ": 'conditions' is missing");
    if (!r["conditions"].is_array())
      throw DrivingFileError(where + ": 'conditions' must be an array");
    for (std::size_t k = 0; k < r["conditions"].size(); ++k)
      rule.conditions.push_back(
          conditionFromJson(r["conditions"][k], where + ": condition " + std::to_string(k)));
    if (i == 0 && !rule.conditions.empty())
      throw DrivingFileError(where +
                             ": the default rule must have no conditions (it always holds)");
    if (i > 0 && rule.conditions.empty())
      throw DrivingFileError(where + ": a rule needs at least one condition");
    if (r.contains("cornerstone") && !r["cornerstone"].is_null())
      rule.cornerstone = caseFromJson(r["cornerstone"], where);
    if (i > 0 && !rule.cornerstone)
      throw DrivingFileError(
          where + ": 'cornerstone' is missing (every rule but the default stores its case)");
    if (rule.cornerstone)
      for (const RdrCondition& k : rule.conditions)
        if (!k.holds(*rule.cornerstone))
          throw DrivingFileError(where + ": contradicts its cornerstone: condition '" +
                                 k.toString() + "' does not hold for it");
    for (const RdrCondition& k : rule.conditions) vocabulary.check(k, where + ": ");
    rule.except_child = childFromJson(r, "except", n, i, where);
    rule.if_not_child = childFromJson(r, "if_not", n, i, where);
  }
  // A tree: every rule but the root hangs on exactly one branch, and all hang from the root.
  for (const RdrRule& r : rules)
    for (const int child : {r.except_child, r.if_not_child}) {
      if (child < 0) continue;
      if (rules[child].parent >= 0)
        throw DrivingFileError(
            source + ": rule " + std::to_string(child) + " hangs on two branches (rules " +
            std::to_string(rules[child].parent) + " and " + std::to_string(r.id) + ")");
      rules[child].parent = r.id;
    }
  std::vector<bool> reached(n, false);
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const int id = stack.back();
    stack.pop_back();
    reached[id] = true;
    for (const int child : {rules[id].except_child, rules[id].if_not_child})
      if (child >= 0) stack.push_back(child);
  }
  for (int i = 0; i < n; ++i)
    if (!reached[i])
      throw DrivingFileError(source + ": rule " + std::to_string(i) +
                             " is not reachable from rule 0");
  RippleDownRules tree(rules[0].conclusion);
  tree.rules_ = std::move(rules);
  tree.vocabulary_ = vocabulary;
  // Acquisition keeps every cornerstone decided by its own rule; a hand-edited file that breaks
  // this would silently change the answers the operator taught.
  for (const RdrRule& r : tree.rules_) {
    if (!r.cornerstone) continue;
    const int by = tree.infer(*r.cornerstone).concluding_rule;
    if (by != r.id)
      throw DrivingFileError(source + ": rule " + std::to_string(r.id) +
                             ": its cornerstone case is decided by rule " + std::to_string(by) +
                             " ('" + tree.rules_[by].conclusion + "'), not by rule " +
                             std::to_string(r.id) + " ('" + r.conclusion + "')");
  }
  return tree;
}

void RippleDownRules::save(const std::string& path) const {
  driving_detail::writeJsonFile(path, toJson());
}

RippleDownRules RippleDownRules::load(const std::string& path, const RdrVocabulary& vocabulary) {
  return fromJson(driving_detail::readJsonFile(path), path, vocabulary);
}

}  // namespace pcl_terrain
