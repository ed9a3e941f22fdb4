#pragma once
// File arguments of the bindings: str or any os.PathLike (pathlib.Path), as Python's own open()
// takes them. pybind11's std::filesystem::path caster does the os.fspath(); the library takes the
// path's text.
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <string>
#include <vector>

namespace pcl_terrain::python {

/// \brief A file argument: str, bytes or os.PathLike.
using PathArg = std::filesystem::path;

/// \brief Several file arguments (any iterable of str / os.PathLike) as the library's strings.
inline std::vector<std::string> pathTexts(const std::vector<PathArg>& paths) {
  std::vector<std::string> out;
  out.reserve(paths.size());
  for (const PathArg& p : paths) out.push_back(p.string());
  return out;
}

}  // namespace pcl_terrain::python
