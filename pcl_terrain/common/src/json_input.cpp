#include "pcl_terrain/common/json_input.h"

#include <algorithm>
#include <set>
#include <vector>

namespace pcl_terrain::io {

namespace {
// Line and column (1-based) of a byte offset.
std::string where(const std::string& text, std::size_t byte) {
  const std::size_t at = std::min(byte, text.size());
  const auto line =
      1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
  const std::size_t start = at == 0 ? std::string::npos : text.rfind('\n', at - 1);
  const std::size_t column = at - (start == std::string::npos ? 0 : start + 1) + 1;
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}
}  // namespace

nlohmann::json parseJson(const std::string& text) {
  // Per open object, its keys so far; the parser's callback sees every key before its value.
  std::vector<std::set<std::string>> keys;
  std::string problem;
  const nlohmann::json::parser_callback_t check =
      [&](int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
        using E = nlohmann::json::parse_event_t;
        if ((event == E::object_start || event == E::array_start) && depth >= kMaxJsonDepth &&
            problem.empty())
          problem = "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels";
        if (event == E::object_start) keys.emplace_back();
        if (event == E::object_end && !keys.empty()) keys.pop_back();
        if (event == E::key && !keys.empty() &&
            !keys.back().insert(parsed.get<std::string>()).second && problem.empty())
          problem = "key \"" + parsed.get<std::string>() + "\" appears twice in one object";
        // Once a problem is known, keep nothing more: the value is thrown away below anyway.
        return problem.empty();
      };
  nlohmann::json value;
  try {
    value =
        nlohmann::json::parse(text, check, /*allow_exceptions=*/true, /*ignore_comments=*/false);
  } catch (const nlohmann::json::parse_error& e) {
    std::string reason = e.what();
    const std::size_t colon = reason.find(": ", reason.find("parse error"));
    if (colon != std::string::npos) reason = reason.substr(colon + 2);
    throw JsonInputError(where(text, e.byte == 0 ? 0 : e.byte - 1) + ": not valid JSON (" + reason +
                         ")");
  } catch (const nlohmann::json::out_of_range& e) {
    // "number overflow parsing '1e999'" carries no position: find the number in the text.
    std::string number = e.what();
    const std::size_t open = number.find('\''), close = number.rfind('\'');
    number = open != std::string::npos && close > open ? number.substr(open + 1, close - open - 1)
                                                       : std::string();
    const std::size_t at = number.empty() ? std::string::npos : text.find(number);
    throw JsonInputError((at == std::string::npos ? std::string("") : where(text, at) + ": ") +
                         "number " + (number.empty() ? "" : "'" + number.substr(0, 40) + "' ") +
                         "is out of range (beyond +-1.8e308)");
  }
  if (!problem.empty()) throw JsonInputError(problem);
  return value;
}

}  // namespace pcl_terrain::io
