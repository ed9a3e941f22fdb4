#include "keywords.h"

namespace pcl_terrain::python {

namespace py = pybind11;

namespace {
std::string valueText(const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    std::string s;
    for (const py::handle& e : v) s += (s.empty() ? "" : ",") + valueText(e);
    return s;
  }
  return py::repr(v).cast<std::string>();  // int, float, numpy scalars: exact round trip
}
}  // namespace

std::vector<std::pair<std::string, std::string>> keywordPairs(const py::kwargs& kwargs) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [key, value] : kwargs)
    out.emplace_back(key.cast<std::string>(), valueText(value));
  return out;
}

}  // namespace pcl_terrain::python
