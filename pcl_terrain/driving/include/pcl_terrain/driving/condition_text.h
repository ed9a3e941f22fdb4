#pragma once
/// \file condition_text.h
/// \brief Rule conditions as an operator types them: "obstacle_front", "not hole_front" (or
/// "!hole_front"), "pitch_deg > 10" (operators <, <=, >, >=). The inverse of
/// RdrCondition::toString().

#include <pcl_terrain/driving/rdr_case.h>

#include <string>

namespace pcl_terrain {

/// \brief Parses one condition; throws std::invalid_argument quoting the text and saying what is
/// wrong.
RdrCondition parseCondition(const std::string& text);

}  // namespace pcl_terrain
