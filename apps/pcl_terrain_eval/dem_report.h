#pragma once
// The DEM dataset's tables (issue 29, docs/DEM.md): drivability against the DEM truth per method,
// resolution and preset with a confidence interval, and seed 001's Table 1 layout per terrain kind.
#include "manifest.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace pcl_terrain::apps {

/// The presets every DEM snapshot is classified with, besides the run's own.
const std::vector<std::string>& demPresets();

/// The prediction key of the Hough classifier at `method` ("hough@9") with `preset` on a DEM
/// snapshot ("hough@9 planetary").
std::string demMethodKey(const std::string& method, const std::string& preset);

/// Whether the snapshot comes from pcl_terrain_simulate --dem.
inline bool isDemRecord(const Record& r) {
  return r.truth.scene == "dem";
}

/// 95 % Wilson score interval of k successes in n trials, as [low, high]; [0, 1] for n = 0.
std::pair<double, double> wilsonInterval(std::size_t k, std::size_t n);

/// The report's `dem` list: one entry per Hough method (each resolution x demPresets()) and the
/// RANSAC baseline (if in methods): method, preset, snapshots, evaluated, drivability_accuracy,
/// ci95, class_accuracy, whole_view (snapshots judged on the whole view by --corridor-fallback),
/// all_drivable (the drivability accuracy of calling every evaluated snapshot drivable),
/// per_kind {floor, ramp, step, obstacle: evaluated, success, ci95, median_ms, median_points}.
/// Empty if there is no DEM snapshot. A non-empty tag ("+corridor": the run voted only inside
/// --corridor) is appended to every entry's preset, the baseline's too; plane adds the corridor
/// plane check's entry (method "plane", methods.h) last.
nlohmann::json demReport(const std::vector<Record>& records,
                         const std::vector<std::string>& hough_methods, bool baseline,
                         const std::string& tag = "", bool plane = false);

/// Markdown of demReport(): the drivability table, and Table 1's layout per kind for the entries of
/// fine_method ("hough@9") and the baseline.
std::string demMarkdown(const nlohmann::json& dem, const std::string& fine_method);

}  // namespace pcl_terrain::apps
