#pragma once
// One input file through pcl_terrain::HoughGroundSegmentation: load (re-centring georeferenced
// clouds), segment, and write the label, split and grid files asked for.
#include <pcl_terrain/common/las_file.h>
#include <pcl_terrain/ground/hough_ground_segmentation.h>

#include <string>
#include <vector>

namespace pcl_terrain::apps {

/// Settings shared by every file of a batch.
struct GroundJob {
  GroundSegmentationSettings settings;  // library settings (mount, zones, decision)
  std::string labels_dir;               // empty: no DIR/<name>.labels.pcd
  std::string split_dir;                // empty: no DIR/<name>.ground.pcd and .nonground.pcd
  std::string grid_dir;                 // empty: no DIR/<name>.grid.{pcd,csv,png}
  std::string classified_dir;           // empty: no DIR/<name>.las (LAS inputs only)
  int nonground_class = -1;             // class of the other points there; -1 keeps theirs
  std::string dtm_dir;                  // empty: no DIR/<name>.dtm.tif
  double dtm_resolution = 1.0;          // the DTM's cell size [m]
  bool grid_png = false;                // the grid's PNG too (needs the viz module)
  bool sequence = false;                // one segmentation for all files, priors carried over
};

/// What happened to one file.
struct GroundOutcome {
  std::string file;
  GroundSegmentationResult result;   // status Error with result.error set when the file failed
  std::vector<std::string> written;  // output files, in the order written
};

/// Writes the outputs the job asks for of one segmented scan (labels, split, classified LAS, DTM,
/// grid and its picture), each named by stem and listed in o.written; on the first failure o
/// becomes that failure ("cannot write labels: <why>") and the result is false. las: the input
/// as io::loadCheckedCloud read it when it is a LAS (the classified copy's records, the DTM's CRS),
/// empty otherwise.
bool writeScanOutputs(const io::LasFile& las, const std::string& stem, const GroundJob& job,
                      const pcl::PointCloud<pcl::PointXYZ>& cloud, const Eigen::Vector3d& offset,
                      const pcl::Indices& ground, const TraversabilityGrid& grid, GroundOutcome& o);

/// One file; never throws: every failure becomes status Error with a reason. output_stem names the
/// output files (unique within the batch). Each thread keeps its own segmentation between files, so
/// a batch allocates once per thread; with job.sequence the caller must use one thread.
GroundOutcome segmentFile(const std::string& path, const std::string& output_stem,
                          const GroundJob& job);

}  // namespace pcl_terrain::apps
