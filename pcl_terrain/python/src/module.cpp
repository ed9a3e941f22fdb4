// The pcl_terrain Python module: the library's pipelines on NumPy arrays (package pcl_terrain, this
// extension is pcl_terrain._pcl_terrain).
#include <pcl_terrain/common/version.h>

#include <pcl/console/print.h>
#include <pybind11/pybind11.h>

namespace pcl_terrain::python {
void bindIo(pybind11::module_& m);
void bindHough(pybind11::module_& m);
void bindStepfield(pybind11::module_& m);
void bindGround(pybind11::module_& m);
void bindMap(pybind11::module_& m);
void bindTexton(pybind11::module_& m);
}  // namespace pcl_terrain::python

PYBIND11_MODULE(_pcl_terrain, m) {
  m.doc() =
      "Terrain classification for PCL on NumPy arrays: Hough classifier, stepfield blocks, block "
      "map and rules, texton ground materials.";
  m.attr("__version__") = PCL_TERRAIN_VERSION;
  // Results carry the reasons; PCL's own console chatter would repeat them on stderr.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  pcl_terrain::python::bindIo(m);
  pcl_terrain::python::bindHough(m);
  pcl_terrain::python::bindStepfield(m);
  pcl_terrain::python::bindGround(m);
  pcl_terrain::python::bindMap(m);
  pcl_terrain::python::bindTexton(m);
}
