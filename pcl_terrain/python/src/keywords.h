#pragma once
// Python keyword arguments as the (name, value-as-typed) pairs the tools' option parsers take.
#include <pybind11/pybind11.h>

#include <string>
#include <utility>
#include <vector>

namespace pcl_terrain::python {

/// kwargs -> ("sensor_height", "0.5"), ("rho_x_range", "-45,18"), ("floor_must_lead", "true"), ...
/// Numbers as Python prints them (repr round-trips), booleans as true/false, lists and tuples
/// joined with commas, strings as they are.
std::vector<std::pair<std::string, std::string>> keywordPairs(const pybind11::kwargs& kwargs);

}  // namespace pcl_terrain::python
