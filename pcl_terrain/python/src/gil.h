#pragma once
// The library's long calls run without the GIL, so Python threads (and Dask's threaded workers)
// run in parallel with them; the library never calls back into Python.
#include <pybind11/pybind11.h>

#include <utility>

namespace pcl_terrain::python {

/// Calls f() with the GIL released and returns what it returns; an exception leaves f with the GIL
/// held again.
template <typename F>
decltype(auto) withoutGil(F&& f) {
  pybind11::gil_scoped_release release;
  return std::forward<F>(f)();
}

}  // namespace pcl_terrain::python
