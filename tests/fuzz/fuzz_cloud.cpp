// A cloud file (extension FUZZ_EXTENSION) through what pcl_terrain_classify and
// pcl_terrain_stepfield do with it: the checked reader, then the Hough pipeline and the block
// extraction on what it gives.
#include "fuzz_input.h"

#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/hough/hough_terrain_pipeline.h>
#ifdef FUZZ_WITH_STEPFIELD
#include <pcl_terrain/stepfield/block_terrain_extractor.h>
#endif

#include <pcl/console/print.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  const std::string path = pcl_terrain::fuzz::inputFile(data, size, FUZZ_EXTENSION);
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
