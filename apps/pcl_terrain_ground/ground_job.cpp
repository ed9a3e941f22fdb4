#include "ground_job.h"

#include "ground_png.h"

#include <pcl_terrain/apps/file_job.h>
#include <pcl_terrain/common/atomic_write.h>
#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/hough/label_cloud.h>

#include <pcl/io/pcd_io.h>

#include <cmath>
#include <exception>
#include <filesystem>
#include <memory>

namespace pcl_terrain::apps {

namespace {
HoughGroundSegmentation<pcl::PointXYZ>& segmentation(const GroundJob& job) {
  return perThread(
      job, [&] { return std::make_unique<HoughGroundSegmentation<pcl::PointXYZ>>(job.settings); });
}

// The cloud's points (in the file's coordinates: the offset added back) at the given indices.
pcl::PointCloud<pcl::PointXYZ> subset(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                      const pcl::Indices& indices, const Eigen::Vector3d& offset) {
  pcl::PointCloud<pcl::PointXYZ> out;
  out.reserve(indices.size());
  for (const auto i : indices) {
    const auto& p = cloud[i];
    out.push_back(pcl::PointXYZ(static_cast<float>(p.x + offset.x()),
                                static_cast<float>(p.y + offset.y()),
                                static_cast<float>(p.z + offset.z())));
  }
  return out;
}

bool savePcd(const std::string& path, const pcl::PointCloud<pcl::PointXYZ>& cloud,
             std::string& error) {
  return io::writeFileAtomically(
      path, [&](const std::string& tmp) { return pcl::io::savePCDFileBinary(tmp, cloud) == 0; },
      error);
}
}  // namespace

GroundOutcome segmentFile(const std::string& path, const std::string& stem, const GroundJob& job) {
  GroundOutcome o;
  o.file = path;
  try {
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    std::string error;
    Eigen::Vector3d offset;
    if (!io::loadCheckedCloud(path, *cloud, offset, error)) return failed(o, error);
    HoughGroundSegmentation<pcl::PointXYZ>& seg = segmentation(job);
    if (!job.sequence) seg.resetPriors();
    seg.setInputCloud(cloud);
    pcl::Indices ground;
    seg.filter(ground);
    o.result = seg.getResult();
    o.result.origin_offset =
        offset;  // the loader re-centred; the segmentation saw small coordinates
    if (o.result.status == Status::Error) return o;
    const std::filesystem::path base(stem);
    auto outPath = [&](const std::string& dir, const std::string& suffix) {
      return (std::filesystem::path(dir) / (stem + suffix)).string();
    };
    if (!job.labels_dir.empty()) {
      // The input's order and layout; the file's own coordinates.
      pcl::PointCloud<pcl::PointXYZL> labels = labelCloud(*cloud, ground);
      for (auto& p : labels) {
        p.x = static_cast<float>(p.x + offset.x());
        p.y = static_cast<float>(p.y + offset.y());
        p.z = static_cast<float>(p.z + offset.z());
      }
      const std::string file = outPath(job.labels_dir, ".labels.pcd");
      if (!io::savePcdAtomically(file, labels, error))
        return failed(o, "cannot write labels: " + error);
      o.written.push_back(file);
    }
    if (!job.split_dir.empty()) {
      pcl::Indices rest;
      rest.reserve(cloud->size() - ground.size());
      std::size_t g = 0;
      for (int i = 0; i < static_cast<int>(cloud->size()); ++i) {
        if (g < ground.size() && ground[g] == i)
          ++g;
        else if (std::isfinite((*cloud)[i].x))
          rest.push_back(i);
      }
      for (const auto& [suffix, indices] :
           {std::pair{".ground.pcd", &ground}, {".nonground.pcd", &rest}}) {
        const std::string file = outPath(job.split_dir, suffix);
        if (!savePcd(file, subset(*cloud, *indices, offset), error))
          return failed(o, "cannot write split: " + error);
        o.written.push_back(file);
      }
    }
    if (!job.grid_dir.empty()) {
      const TraversabilityGrid& grid = seg.getGrid();
      const std::string pcd = outPath(job.grid_dir, ".grid.pcd"),
                        csv = outPath(job.grid_dir, ".grid.csv");
      const pcl::PCLPointCloud2 cells = gridToCloud(grid);
      if (!io::writeFileAtomically(
              pcd,
              [&](const std::string& tmp) {
                return pcl::PCDWriter().writeBinary(tmp, cells, Eigen::Vector4f::Zero(),
                                                    Eigen::Quaternionf::Identity()) == 0;
              },
              error))
        return failed(o, "cannot write grid: " + error);
      o.written.push_back(pcd);
      if (!io::writeTextAtomically(csv, gridToCsv(grid), error))
        return failed(o, "cannot write grid: " + error);
      o.written.push_back(csv);
      if (job.grid_png) {
        const std::string png = outPath(job.grid_dir, ".grid.png");
        if (!writeGridPng(grid, o, png, error))
          return failed(o, "cannot write grid picture: " + error);
        o.written.push_back(png);
      }
    }
  } catch (const std::exception& e) {
    return failed(o, std::string("internal error: ") + e.what());
  }
  return o;
}

}  // namespace pcl_terrain::apps
