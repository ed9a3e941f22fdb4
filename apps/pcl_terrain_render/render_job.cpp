// The drawing half of pcl_terrain_render, built into its picture plugin
// (libpcl_terrain_render_pictures.so); the tool calls it through render_pictures.cpp.
#include "render_job.h"

#include <pcl_terrain/viz/display.h>

#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/hough/hough_plane_classifier.h>
#include <pcl_terrain/hough/hough_terrain_pipeline.h>
#include <pcl_terrain/viz/accumulator_export.h>
#include <pcl_terrain/viz/cloud_view.h>
#include <pcl_terrain/viz/histogram_view.h>
#include <pcl_terrain/viz/image_io.h>
#include <pcl_terrain/viz/sorted_bins_view.h>
#include <pcl_terrain/viz/volume_view.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

namespace pcl_terrain::apps {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

// The cloud with label 1 (viz::kLabelPlane) on the classifier's refined plane (within half a
// distance bin), in the sensor frame as loaded: the cloud view looks from the sensor.
pcl::PointCloud<pcl::PointXYZL> labelled(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                         HoughPlaneClassifier<pcl::PointXYZ>& classifier,
                                         const TerrainClassification& result, double d_resolution) {
  static_assert(viz::kLabelPlane == 1 && viz::kLabelOther == 0,
                "labelCloud writes 1 on the plane, 0 elsewhere");
  pcl::Indices inliers;
  classifier.planeInliers(result, std::max(0.02, 0.5 * d_resolution), inliers);
  return HoughTerrainPipeline<pcl::PointXYZ>::labelCloud(cloud, inliers);
}

JobReport renderWithViz(const std::string& path, const std::string& stem, const RenderRequest& r,
                        bool volume_allowed) {
  JobReport rep;
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  Eigen::Vector3d offset;  // re-centring of georeferenced input
  if (!io::loadCheckedCloud(path, *cloud, offset, rep.error)) return rep;

  const auto t0 = Clock::now();
  HoughPlaneClassifier<pcl::PointXYZ> classifier(r.parameters);
  classifier.setInputFrame(r.input_frame);
  classifier.setInputCloud(cloud);
  TerrainClassification result;
  classifier.classify(result);
  rep.classify_ms = msSince(t0);
  rep.points = result.points;
  if (!result.space) {
    rep.error = "nothing to draw: " +
                (result.error.empty() ? std::string(toString(result.status)) : result.error);
    return rep;
  }
  if (result.status == Status::Ok) rep.terrain_class = toString(result.terrain_class);
  rep.passable = result.passable;
  rep.summary = result.status == Status::Ok ? std::string(toString(result.terrain_class)) +
                                                  (result.passable ? " passable" : " not passable")
                                            : std::string(toString(result.status));

  const auto t1 = Clock::now();
  viz::ViewSettings o;
  o.width = r.width;
  o.height = r.height;
  o.title = std::filesystem::path(path).filename().string();
  o.thresholds = r.parameters.thresholds;
  o.floor_bin = result.floor_bin;
  if (r.classify) o.decision = viz::summarize(result, r.parameters.thresholds);
  const PlaneHoughSpace& space = *result.space;
  const std::string base = (std::filesystem::path(r.out_dir) / stem).string();
  std::vector<std::string> failures;
  auto stage = Clock::now();
  const auto keep = [&](bool ok, const std::string& file, const std::string& why) {
    rep.stage_ms.emplace_back(std::filesystem::path(file).filename().string(), msSince(stage));
    stage = Clock::now();
    if (ok)
      rep.written.push_back(file);
    else
      failures.push_back(file + ": " + why);
  };
  std::string why;
  try {
    if (r.histogram) {
      const std::string f = base + "_histogram.png";
      keep(viz::writePng(viz::renderHistogram(space, o).image(), f, &why), f, why);
    }
    if (r.sorted) {
      const std::string f = base + "_sorted.png";
      keep(viz::writePng(viz::renderSortedBins(space, o).image(), f, &why), f, why);
    }
    if (r.cloud) {
      const std::string f = base + "_cloud.png";
      const auto lab = labelled(*cloud, classifier, result, r.parameters.space.d_resolution);
      keep(viz::writePng(viz::renderCloudView(lab, o, result.passable).image(), f, &why), f, why);
    }
    if (r.volume && volume_allowed) {
      const std::string f = base + "_volume.png";
      vtkSmartPointer<vtkImageData> img = viz::renderVolume(space, o, &why);
      keep(img && viz::writePng(img, f, &why), f, why);
    }
    if (r.export_vti) {
      const std::string f = base + "_hough.vti";
      keep(viz::writeAccumulatorVti(space, f, &why), f, why);
    }
    if (r.export_csv) {
      const std::string f = base + "_hough.csv";
      keep(viz::writeAccumulatorCsv(space, f, &why), f, why);
    }
  } catch (const std::exception& e) {
    failures.push_back(e.what());
  }
  rep.render_ms = msSince(t1);
  rep.status = failures.empty() ? Status::Ok : Status::Error;
  if (rep.status != Status::Ok)
    rep.error =
        failures.front() +
        (failures.size() > 1 ? " (and " + std::to_string(failures.size() - 1) + " more)" : "");
  return rep;
}

}  // namespace

}  // namespace pcl_terrain::apps

// The plugin's entry points (render_pictures.cpp).
extern "C" void pcl_terrain_render_one(const std::string& path, const std::string& stem,
                                       const pcl_terrain::apps::RenderRequest& request,
                                       bool volume_allowed, pcl_terrain::apps::JobReport& report) {
  report = pcl_terrain::apps::renderWithViz(path, stem, request, volume_allowed);
}

extern "C" bool pcl_terrain_render_display_available(std::string& message) {
  if (pcl_terrain::viz::openGlAvailable()) return true;
  message = pcl_terrain::viz::kNoDisplayMessage;
  return false;
}
