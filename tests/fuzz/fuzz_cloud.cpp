// A cloud file (extension FUZZ_EXTENSION) through what pcl_terrain_classify and
// pcl_terrain_stepfield do with it: the checked reader, then the Hough pipeline and the block
// extraction on what it gives. For LAS (FUZZ_WITH_LAS_FILE) also what a survey tool reads and
// writes besides x, y, z: every field, the CRS records, and the classified copy.
#include "fuzz_input.h"

#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/hough/hough_terrain_pipeline.h>
#ifdef FUZZ_WITH_STEPFIELD
#include <pcl_terrain/stepfield/block_terrain_extractor.h>
#endif
#ifdef FUZZ_WITH_LAS_FILE
#include <pcl_terrain/common/las_file.h>
#endif

#include <pcl/console/print.h>

#ifdef FUZZ_WITH_LAS_FILE
static void fuzzLasFile(const std::string& path) {
  pcl_terrain::io::LasFile las;
  std::string error;
  if (!pcl_terrain::io::readLas(path, las, error)) return;
  // Classes from every accessor, so none of them can be optimised away.
  std::vector<std::uint8_t> classes(las.size());
  for (std::size_t i = 0; i < las.size(); ++i) {
    const pcl_terrain::io::LasPoint p = las.point(i);
    const unsigned mix = p.classification + las.returnNumber(i) + las.numberOfReturns(i) +
                         las.intensity(i) + las.rgb(i)[0] + (las.gpsTime(i) > 0.0) +
                         (las.x(i) > las.y(i)) + (p.wave.size & 1u);
    classes[i] = static_cast<std::uint8_t>(mix % 32);
  }
  static volatile std::size_t sink = 0;
  sink = las.crsWkt().size() + static_cast<std::size_t>(las.epsg()) + las.geoKeys().size();
  static const std::string out = path + ".classified.las";
  pcl_terrain::io::writeClassifiedLas(out, las, classes, error);
}
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  const std::string path = pcl_terrain::fuzz::inputFile(data, size, FUZZ_EXTENSION);
#ifdef FUZZ_WITH_LAS_FILE
  fuzzLasFile(path);
#endif
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::string error;
  if (!pcl_terrain::io::loadCloud(path, *cloud, error) || cloud->empty() || cloud->size() > 200000)
    return 0;
  static pcl_terrain::HoughTerrainPipeline<pcl::PointXYZ> pipeline;
  pipeline.process(cloud);
#ifdef FUZZ_WITH_STEPFIELD
  pcl_terrain::BlockTerrainExtractor().extract(cloud);
#endif
  return 0;
}
