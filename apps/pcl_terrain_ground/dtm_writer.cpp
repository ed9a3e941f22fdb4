#include "dtm_writer.h"

#include "ground_outputs_las.h"

#include <pcl_terrain/common/geotiff_writer.h>
#include <pcl_terrain/common/las_file.h>
#include <pcl_terrain/ground/dtm_raster.h>

#include <limits>
#include <vector>

namespace pcl_terrain::apps {

bool writeDtm(const std::string& crs, const std::string& output,
              const pcl::PointCloud<pcl::PointXYZ>& cloud, const Eigen::Vector3d& offset,
              const pcl::Indices& ground, double resolution, std::string& error) {
  std::vector<Eigen::Vector3d> points;
  points.reserve(ground.size());
  for (const auto i : ground) {
    const pcl::PointXYZ& p = cloud[static_cast<std::size_t>(i)];
    // World coordinates in double: the loader's whole-metre offset added back exactly.
    points.push_back(p.getVector3fMap().cast<double>() + offset);
  }
  DtmSettings settings;
  settings.cell_size = resolution;
  DtmRaster dtm;
  if (!buildDtm(points, settings, dtm, error)) return false;
  double gt[6];
  dtm.geotransform(gt);
  return io::writeGeoTiff(output, {io::GeoTiffBand{"ground_height", dtm.heights.data()}}, dtm.width,
                          dtm.height, gt, crs, std::numeric_limits<double>::quiet_NaN(), error);
}

}  // namespace pcl_terrain::apps
