#include <pcl_terrain/driving/condition_text.h>

#include <pcl_terrain/common/number_text.h>

#include <regex>
#include <stdexcept>

namespace pcl_terrain {

RdrCondition parseCondition(const std::string& text) {
  static const std::regex feature(R"(^\s*(not\s+|!\s*)?([a-z0-9_]+)\s*$)");
  static const std::regex number(R"(^\s*([a-z0-9_]+)\s*(<=|>=|<|>)\s*(\S+)\s*$)");
  std::smatch m;
  if (std::regex_match(text, m, feature))
    return m[1].matched ? RdrCondition::absent(m[2].str()) : RdrCondition::present(m[2].str());
  if (std::regex_match(text, m, number)) {
    const std::optional<double> v = parseFiniteNumber(m[3].str());
    if (!v)
      throw std::invalid_argument("condition '" + text + "': '" + m[3].str() +
                                  "' is not a finite number");
    return RdrCondition::number(m[1].str(), rdrOpFromSymbol(m[2].str()), *v);
  }
  throw std::invalid_argument(
      "condition '" + text +
      "' is not 'feature', 'not feature' or 'number <|<=|>|>= value' (names: a-z, 0-9, _)");
}

}  // namespace pcl_terrain
