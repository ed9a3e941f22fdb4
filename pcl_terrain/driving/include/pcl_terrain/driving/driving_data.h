#pragma once
/// \file driving_data.h
/// \brief Where the shipped detector and rule files are (data/detectors.json,
/// data/rules_seed_example.json).

#include <string>

namespace pcl_terrain {

/// \brief Path of a shipped driving data file: the first that exists of
/// $PCL_TERRAIN_DRIVING_DATA/<file>, <install prefix>/share/pcl_terrain/driving/<file> and
/// <source tree>/pcl_terrain/driving/data/<file>; the installed path if none exists (so the
/// caller's "cannot open" error names where it looked first).
std::string drivingDataPath(const std::string& file);

}  // namespace pcl_terrain
