#pragma once
/// \file number_text.h
/// \brief Reading one number from text the way every option and file of the toolkit does.

#include <optional>
#include <string>

namespace pcl_terrain {

/// \brief `text` as a finite number if all of it is one number ("0.09", "-2e-3", " 4"; leading
/// white space is allowed, as std::stod allows it); nullopt for empty text, trailing characters,
/// "nan", "inf" or a value out of double's range.
std::optional<double> parseFiniteNumber(const std::string& text);

}  // namespace pcl_terrain
