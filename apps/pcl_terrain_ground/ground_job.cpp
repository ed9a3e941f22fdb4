#include "ground_job.h"

#include "dtm_writer.h"
#include "ground_outputs_las.h"
#include "ground_png.h"

#include <pcl_terrain/apps/cloud_outputs.h>
#include <pcl_terrain/apps/file_job.h>
#include <pcl_terrain/common/atomic_write.h>
#include <pcl_terrain/common/cloud_io.h>

#include <exception>
#include <filesystem>
#include <memory>

namespace pcl_terrain::apps {

namespace {
HoughGroundSegmentation<pcl::PointXYZ>& segmentation(const GroundJob& job) {
  return perThread(
      job, [&] { return std::make_unique<HoughGroundSegmentation<pcl::PointXYZ>>(job.settings); });
}

}  // namespace

bool writeScanOutputs(const io::LasFile& las, const std::string& stem, const GroundJob& job,
                      const pcl::PointCloud<pcl::PointXYZ>& cloud, const Eigen::Vector3d& offset,
                      const pcl::Indices& ground, const TraversabilityGrid& grid,
                      GroundOutcome& o) {
  std::string error;
  const auto fail = [&](const std::string& why) {
    o = failed(o, why);
    return false;
  };
  auto outPath = [&](const std::string& dir, const std::string& suffix) {
    return (std::filesystem::path(dir) / (stem + suffix)).string();
  };
  if (!job.labels_dir.empty()) {
    // The input's order and layout; the file's own coordinates (cloud_outputs.h).
    const std::string file = outPath(job.labels_dir, ".labels.pcd");
    if (!saveLabelCloud(file, cloud, offset, ground, error))
      return fail("cannot write labels: " + error);
    o.written.push_back(file);
  }
  if (!job.split_dir.empty()) {
    const std::string ground_file = outPath(job.split_dir, ".ground.pcd"),
                      nonground_file = outPath(job.split_dir, ".nonground.pcd");
    if (!saveSplitClouds(ground_file, nonground_file, cloud, offset, ground, error))
      return fail("cannot write split: " + error);
    o.written.push_back(ground_file);
    o.written.push_back(nonground_file);
  }
  if (!job.classified_dir.empty()) {
    const std::string file = outPath(job.classified_dir, ".las");
    if (!writeClassifiedCopy(las, file, ground, job.nonground_class, error))
      return fail("cannot write classified LAS: " + error);
    o.written.push_back(file);
  }
  if (!job.dtm_dir.empty()) {
    const std::string file = outPath(job.dtm_dir, ".dtm.tif");
    if (!writeDtm(las.crs(), file, cloud, offset, ground, job.dtm_resolution, error))
      return fail("cannot write DTM: " + error);
    o.written.push_back(file);
  }
  if (!job.grid_dir.empty()) {
    const std::string pcd = outPath(job.grid_dir, ".grid.pcd"),
                      csv = outPath(job.grid_dir, ".grid.csv");
    const pcl::PCLPointCloud2 cells = gridToCloud(grid, offset);
    if (!saveBlobAtomically(pcd, cells, error)) return fail("cannot write grid: " + error);
    o.written.push_back(pcd);
    if (!io::writeTextAtomically(csv, gridToCsv(grid, offset), error))
      return fail("cannot write grid: " + error);
    o.written.push_back(csv);
    if (job.grid_png) {
      const std::string png = outPath(job.grid_dir, ".grid.png");
      if (!writeGridPng(grid, o, png, error)) return fail("cannot write grid picture: " + error);
      o.written.push_back(png);
    }
  }
  return true;
}

GroundOutcome segmentFile(const std::string& path, const std::string& stem, const GroundJob& job) {
  GroundOutcome o;
  o.file = path;
  try {
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    std::string error;
    Eigen::Vector3d offset;
    io::LasFile las;  // a LAS input as read: --classified copies it, --dtm takes its CRS
    if (!io::loadCheckedCloud(path, *cloud, offset, error, las)) return failed(o, error);
    HoughGroundSegmentation<pcl::PointXYZ>& seg = segmentation(job);
    if (!job.sequence) seg.resetPriors();
    seg.setInputCloud(cloud);
    pcl::Indices ground;
    seg.filter(ground);
    o.result = seg.getResult();
    o.result.origin_offset =
        offset;  // the loader re-centred; the segmentation saw small coordinates
    if (o.result.status == Status::Error) return o;
    writeScanOutputs(las, stem, job, *cloud, offset, ground, seg.getGrid(), o);
  } catch (const std::exception& e) {
    return failed(o, std::string("internal error: ") + e.what());
  }
  return o;
}

}  // namespace pcl_terrain::apps
