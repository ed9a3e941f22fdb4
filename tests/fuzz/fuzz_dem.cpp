// A DEM file through what pcl_terrain_simulate does with --dem: loadDem() and
// HeightField::finalize(), then a few height and surface look-ups on what it gives. The input is
// written as .npy (the NumPy reader) and, when this build has GDAL and the input starts like a TIFF
// ("II" or "MM", which is all GDAL's GTiff driver looks at first), also as .tif (GDAL's GeoTIFF
// reader and our checks on its size, geotransform and nodata). Seeds: both formats
// (tests/fuzz/make_seed_corpus.py).
#include "fuzz_input.h"

#include <pcl_terrain/sim/dem_io.h>

#include <cstdio>
#include <cstdlib>
#include <stdlib.h>

namespace {

void look(const pcl_terrain::sim::HeightField& f) {
  static volatile float sink = 0.f;
  float s = f.z_min + f.z_max + f.at(0, 0) + f.at(f.nx - 1, f.ny - 1) + f.at(f.nx / 2, f.ny / 2);
  const Eigen::Vector2d mid = f.node(f.nx / 2, f.ny / 2) + Eigen::Vector2d(0.3, 0.7) * f.resolution;
  const pcl_terrain::sim::SurfaceAt at = pcl_terrain::sim::surfaceAt(f, mid.x(), mid.y());
  s += static_cast<float>(at.valid);
  sink = s;
}

// FUZZ_VERBOSE=1 prints why each input was refused (to check that the seeds load).
void load(const std::string& path) {
  static const bool verbose = std::getenv("FUZZ_VERBOSE") != nullptr;
  pcl_terrain::sim::HeightField field;
  std::string error;
  if (pcl_terrain::sim::loadDem(path, 0.5, field, error))
    look(field);
  else if (verbose)
    std::fprintf(stderr, "fuzz_dem: %s\n", error.c_str());
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // GDAL would list the input's folder for side-car files (.aux.xml, .ovr, .tfw) on every open and
  // write a .aux.xml beside it: neither is the input, both cost time.
  setenv("GDAL_DISABLE_READDIR_ON_OPEN", "TRUE", 1);
  setenv("GDAL_PAM_ENABLED", "NO", 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  load(pcl_terrain::fuzz::inputFile(data, size, ".npy"));
  static const bool tiff = pcl_terrain::sim::demGeoTiffSupported();
  if (tiff && size >= 2 && (data[0] == 'I' || data[0] == 'M') && data[1] == data[0]) {
    load(pcl_terrain::fuzz::inputFile(data, size, ".tif"));
  }
  return 0;
}
