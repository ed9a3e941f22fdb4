/// \file rdr_text.cpp
/// \brief The seed's IF / EXCEPT / ELSE rendering of a rule tree.

#include <pcl_terrain/driving/ripple_down_rules.h>

namespace pcl_terrain {

namespace {

void render(const std::vector<RdrRule>& rules, int id, int indent, std::string& out) {
  // if-not chains are walked in a loop (each ELSE nests two deeper, as in the seed's layout),
  // except branches by recursion: depth is bounded by the tree's except depth.
  while (id >= 0) {
    const RdrRule& r = rules[id];
    const std::string pad(indent, ' ');
    out += pad + "IF " + conditionsToString(r.conditions) + " THEN " + r.conclusion + "  [rule " +
           std::to_string(r.id) + "]\n";
    if (r.except_child >= 0) {
      out += pad + "EXCEPT\n";
      render(rules, r.except_child, indent + 2, out);
    }
    if (r.if_not_child >= 0) out += pad + "ELSE\n";
    id = r.if_not_child;
    indent += 2;
  }
}

}  // namespace

std::string RippleDownRules::toText() const {
  std::string out;
  render(rules_, 0, 0, out);
  return out;
}

}  // namespace pcl_terrain
