#include <pcl_terrain/options/keyword_options.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <stdexcept>

namespace pcl_terrain::options {

void parseKeywords(CLI::App& app,
                   const std::vector<std::pair<std::string, std::string>>& keywords) {
  std::vector<std::string> args;
  for (const auto& [name, value] : keywords) {
    std::string option = "--" + name;
    std::replace(option.begin(), option.end(), '_', '-');
    const CLI::Option* o = app.get_option_no_throw(option);
    if (!o) throw std::invalid_argument("unknown option '" + name + "'");
    if (o->get_expected_min() == 0) {  // a flag: on for true, absent for false
      if (value == "true")
        args.push_back(option);
      else if (value != "false")
        throw std::invalid_argument(name + ": a flag takes true or false, got '" + value + "'");
      continue;
    }
    args.push_back(option);
    args.push_back(value);
  }
  std::reverse(args.begin(), args.end());  // CLI11 takes the vector form last-first
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    throw std::invalid_argument(e.what());
  }
}

}  // namespace pcl_terrain::options
