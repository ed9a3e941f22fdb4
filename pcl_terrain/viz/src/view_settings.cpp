#include <pcl_terrain/viz/view_settings.h>

namespace pcl_terrain::viz {

DecisionSummary summarize(const TerrainClassification& r, const DecisionThresholds& t) {
  DecisionSummary s;
  s.status = r.status;
  s.terrain_class = toString(r.terrain_class);
  s.passable = r.passable;
  const double n = r.points > 0 ? static_cast<double>(r.points) : 1.0;
  s.floor_fraction = r.floor_hits / n;
  s.t_h = t.t_h;
  s.peak_bins = r.peak_bins;
  s.t_n = t.t_n;
  s.max_fraction = r.max_hits / n;
  s.t_p = t.t_p;
  s.points = r.points;
  return s;
}

HoughBin floorBinOf(const PlaneHoughSpace& space, double sensor_height) {
  HoughBin b{space.rhoXIndex(0.0), space.rhoYIndex(0.0),
             space.distanceBin(static_cast<float>(-sensor_height))};
  return b.valid() ? b : HoughBin{};
}

}  // namespace pcl_terrain::viz
