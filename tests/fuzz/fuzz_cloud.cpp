// A cloud file (extension FUZZ_EXTENSION) through what pcl_terrain_classify and
// pcl_terrain_stepfield do with it: the checked reader, then the Hough pipeline and the block
// extraction on what it gives. For LAS (FUZZ_WITH_LAS_FILE) also what a survey tool reads and
// writes besides x, y, z: every field, the CRS records, and the classified copy.
//
// Speed (issue 30: these harnesses ran at 98-1,650 exec/s): the readers, which parse the hostile
// bytes, see every input whole; the compute after them sees a bounded copy. A profile of fuzz_pcd
// put half of the time in the block extraction's 6 mm heightfield, whose size follows the cloud's
// extent (up to 4 M cells for a cloud a few metres wide), not its point count. So:
//  - at most kMaxComputePoints points go on (every k-th point; an organised cloud keeps every
//    k-th row and column and stays organised), chosen deterministically;
//  - the block extraction sees only the points inside a cube of kCropHalfSide around their mean
//    (the others become NaN, a no-return, so an organised cloud stays organised and still goes
//    through the range image clean-up): its heightfield is then at most about 230 x 230 cells at
//    the tool's own settings, whatever the input's extent.
// Both stages run with the tools' default settings, so every branch they have stays reachable; the
// LAS path writes its classified copy to one fixed path in /dev/shm (reused for every input).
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

#include <cmath>

namespace {

constexpr std::size_t kMaxComputePoints = 4096;
constexpr double kCropHalfSide = 0.4;  // [m]

// Every k-th point (every k-th row and column of an organised cloud), at most kMaxComputePoints.
pcl::PointCloud<pcl::PointXYZ>::Ptr bounded(const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud) {
  if (cloud->size() <= kMaxComputePoints) return cloud;
  auto out = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  if (cloud->isOrganized()) {
    const std::size_t w = cloud->width, h = cloud->height;
    std::size_t k = 1;
    while (((w + k - 1) / k) * ((h + k - 1) / k) > kMaxComputePoints) ++k;
    for (std::size_t r = 0; r < h; r += k)
      for (std::size_t c = 0; c < w; c += k) out->push_back(cloud->at(c, r));
    out->width = static_cast<std::uint32_t>((w + k - 1) / k);
    out->height = static_cast<std::uint32_t>((h + k - 1) / k);
  } else {
    const std::size_t k = (cloud->size() + kMaxComputePoints - 1) / kMaxComputePoints;
    for (std::size_t i = 0; i < cloud->size(); i += k) out->push_back((*cloud)[i]);
  }
  out->is_dense = cloud->is_dense;
  return out;
}

#ifdef FUZZ_WITH_STEPFIELD
// The points inside the cube of kCropHalfSide around the finite points' mean; the rest NaN.
pcl::PointCloud<pcl::PointXYZ>::Ptr cropped(const pcl::PointCloud<pcl::PointXYZ>& cloud) {
  double sum[3] = {0, 0, 0};
  std::size_t n = 0;
  for (const auto& p : cloud)
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) {
      sum[0] += p.x, sum[1] += p.y, sum[2] += p.z;
      ++n;
    }
  auto out = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>(cloud);
  const double mean[3] = {sum[0] / double(n), sum[1] / double(n), sum[2] / double(n)};
  for (auto& p : *out) {
    const double d[3] = {p.x - mean[0], p.y - mean[1], p.z - mean[2]};
    if (!(std::abs(d[0]) <= kCropHalfSide && std::abs(d[1]) <= kCropHalfSide &&
          std::abs(d[2]) <= kCropHalfSide)) {
      p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
      out->is_dense = false;
    }
  }
  return out;
}
#endif

}  // namespace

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
  const auto compute = bounded(cloud);
  static pcl_terrain::HoughTerrainPipeline<pcl::PointXYZ> pipeline;
  pipeline.process(compute);
#ifdef FUZZ_WITH_STEPFIELD
  static const pcl_terrain::BlockTerrainExtractor extractor;
  extractor.extract(cropped(*compute));
#endif
  return 0;
}
