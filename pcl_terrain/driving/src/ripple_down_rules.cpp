/// \file ripple_down_rules.cpp
/// \brief Canonical SCRDR inference and knowledge acquisition with the cornerstone check.

#include <pcl_terrain/driving/ripple_down_rules.h>

#include <cmath>
#include <iterator>
#include <stdexcept>

namespace pcl_terrain {

namespace {

bool allHold(const std::vector<RdrCondition>& conditions, const RdrCase& c) {
  for (const RdrCondition& k : conditions)
    if (!k.holds(c)) return false;
  return true;
}

std::string ruleLabel(const RdrRule& r) {
  return "rule " + std::to_string(r.id) + " ('" + r.conclusion + "')";
}

}  // namespace

RippleDownRules::RippleDownRules(const std::string& default_conclusion,
                                 std::optional<RdrCase> default_cornerstone) {
  if (default_conclusion.empty())
    throw std::invalid_argument("RippleDownRules: the default conclusion is empty");
  RdrRule root;
  root.conclusion = default_conclusion;
  root.cornerstone = std::move(default_cornerstone);
  rules_.push_back(std::move(root));
}

void RippleDownRules::setVocabulary(const RdrVocabulary& vocabulary) {
  for (const RdrRule& r : rules_)
    for (const RdrCondition& k : r.conditions) vocabulary.check(k, ruleLabel(r) + ": ");
  vocabulary_ = vocabulary;
}

const RdrRule& RippleDownRules::rule(int id) const {
  if (id < 0 || id >= static_cast<int>(rules_.size()))
    throw std::out_of_range("RippleDownRules: no rule " + std::to_string(id));
  return rules_[id];
}

RdrInference RippleDownRules::infer(const RdrCase& c) const {
  RdrInference out;
  int node = 0;
  while (node >= 0) {
    const RdrRule& r = rules_[node];
    out.evaluated.push_back(node);
    out.stopped_at = node;
    if (allHold(r.conditions, c)) {
      out.fired.push_back(node);
      out.stopped_branch = RdrBranch::Except;
      node = r.except_child;
    } else {
      out.stopped_branch = RdrBranch::IfNot;
      node = r.if_not_child;
    }
  }
  out.concluding_rule = out.fired.back();  // the root's `true` always fires
  out.conclusion = rules_[out.concluding_rule].conclusion;
  return out;
}

int RippleDownRules::addRule(const RdrCase& c, const std::string& conclusion,
                             const std::vector<RdrCondition>& conditions) {
  if (conclusion.empty()) throw RuleRejectedError("the new rule has no conclusion");
  if (conditions.empty())
    throw RuleRejectedError("the new rule has no conditions (pick some from the difference list)");
  for (const RdrCondition& k : conditions) vocabulary_.check(k, "new rule: ");
  const RdrInference inference = infer(c);
  const RdrRule& last = rules_[inference.concluding_rule];
  if (inference.conclusion == conclusion)
    throw RuleRejectedError("the tree already concludes '" + conclusion + "' for this case (" +
                            ruleLabel(last) + ")");
  for (const RdrCondition& k : conditions)
    if (!k.holds(c))
      throw RuleRejectedError("condition '" + k.toString() + "' does not hold for the new case");
  if (last.cornerstone && allHold(conditions, *last.cornerstone))
    throw RuleRejectedError("conditions '" + conditionsToString(conditions) +
                            "' all hold for the cornerstone case of " + ruleLabel(last) +
                            ": add one that fails for it (see the difference list)");
  RdrRule r;
  r.id = static_cast<int>(rules_.size());
  r.conditions = conditions;
  r.conclusion = conclusion;
  // A number that is not finite is unknown (no test on it holds, as for a missing one); JSON
  // cannot hold it, so the cornerstone keeps only the known numbers and saves as it behaves.
  RdrCase stored = c;
  for (auto it = stored.numbers.begin(); it != stored.numbers.end();)
    it = std::isfinite(it->second) ? std::next(it) : stored.numbers.erase(it);
  r.cornerstone = std::move(stored);
  r.parent = inference.stopped_at;
  RdrRule& at = rules_[inference.stopped_at];
  (inference.stopped_branch == RdrBranch::Except ? at.except_child : at.if_not_child) = r.id;
  rules_.push_back(std::move(r));
  return rules_.back().id;
}

std::vector<RdrCondition> RippleDownRules::differenceList(const RdrCase& c,
                                                          const RdrCase& cornerstone) {
  std::vector<RdrCondition> present, absent, numbers;
  for (const auto& [name, on] : c.features)
    if (on && !cornerstone.has(name)) present.push_back(RdrCondition::present(name));
  for (const auto& [name, on] : cornerstone.features)
    if (on && !c.has(name)) absent.push_back(RdrCondition::absent(name));
  for (const auto& [name, v] : c.numbers) {
    const auto it = cornerstone.numbers.find(name);
    if (it == cornerstone.numbers.end() || !std::isfinite(v) || !std::isfinite(it->second) ||
        v == it->second)
      continue;
    const double w = it->second;
    // The midpoint generalises best; for neighbouring doubles it may equal one of them, then
    // the cornerstone's own value still separates the two.
    double m = w + 0.5 * (v - w);
    if (m == v || m == w) m = w;
    numbers.push_back(RdrCondition::number(name, v > w ? RdrOp::Greater : RdrOp::Less, m));
  }
  present.insert(present.end(), absent.begin(), absent.end());
  present.insert(present.end(), numbers.begin(), numbers.end());
  return present;
}

std::vector<RdrCondition> RippleDownRules::candidateConditions(const RdrCase& c) const {
  const RdrRule& last = rules_[infer(c).concluding_rule];
  if (last.cornerstone) return differenceList(c, *last.cornerstone);
  // No cornerstone to tell apart (the default root): whatever holds for the case. Numbers are
  // offered as "at least this far from 0" (attitude is 0 when level), the operator may edit them.
  std::vector<RdrCondition> out = differenceList(c, RdrCase{});
  for (const auto& [name, on] : c.features)
    if (!on) out.push_back(RdrCondition::absent(name));
  for (const auto& [name, v] : c.numbers)
    if (std::isfinite(v))
      out.push_back(
          RdrCondition::number(name, v >= 0.0 ? RdrOp::GreaterEqual : RdrOp::LessEqual, v));
  return out;
}

}  // namespace pcl_terrain
