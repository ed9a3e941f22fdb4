#pragma once
/// \file rdr_test_cases.h
/// \brief The seed's example (seed 003, III C) as cases and as a tree built by knowledge
/// acquisition.

#include <pcl_terrain/driving/ripple_down_rules.h>

#include <cstdlib>
#include <string>

namespace pcl_terrain {
namespace rdr_test {

/// A case of the seed's three features (absent ones listed as false) and level attitude.
inline RdrCase seedCase(bool obstacle_front, bool obstacle_left, bool hole_front,
                        double pitch_deg = 0.0) {
  RdrCase c;
  c.features = {{"obstacle_front", obstacle_front},
                {"obstacle_left", obstacle_left},
                {"hole_front", hole_front}};
  c.numbers = {{"pitch_deg", pitch_deg}, {"roll_deg", 0.0}};
  return c;
}

/// The seed's tree, taught in the order the seed tells it: obstacle -> left, obstacle and
/// obstacle at left -> right, hole (no obstacle) -> reverse. Rule ids 1, 2, 3 in that order.
inline RippleDownRules seedTree() {
  RippleDownRules t("go forward");
  t.addRule(seedCase(true, false, false), "go left", {RdrCondition::present("obstacle_front")});
  t.addRule(seedCase(true, true, false), "go right", {RdrCondition::present("obstacle_left")});
  t.addRule(seedCase(false, false, true), "reverse", {RdrCondition::present("hole_front")});
  return t;
}

/// The source tree (ctest sets PCL_TERRAIN_SOURCE_DIR; tests also run from it).
inline std::string sourceDir() {
  const char* d = std::getenv("PCL_TERRAIN_SOURCE_DIR");
  return d ? d : ".";
}

}  // namespace rdr_test
}  // namespace pcl_terrain
