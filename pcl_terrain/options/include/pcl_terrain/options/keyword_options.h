#pragma once
/// \file keyword_options.h
/// \brief A tool's options from (name, value) pairs, as a script gives them: the Python module's
/// way to the same names, defaults and checks as the command line.

#include <pcl_terrain/options/cli_fwd.h>

#include <string>
#include <utility>
#include <vector>

namespace pcl_terrain::options {

/// \brief Parses the pairs into app's options: names are the long options without "--" and with '-'
/// as '_' (sensor_height, rho_x_range), values as typed on a command line ("0.5", "-45,18",
/// "true"); a flag is set by "true" and left out by "false". Throws std::invalid_argument with
/// CLI11's message (an unknown name, a bad value).
void parseKeywords(CLI::App& app, const std::vector<std::pair<std::string, std::string>>& keywords);

}  // namespace pcl_terrain::options
