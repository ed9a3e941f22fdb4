// The tool's side of the baselines plugin (ransac_baseline.h).
#include "ransac_baseline.h"

#include <pcl_terrain/apps/tool_plugin.h>

namespace pcl_terrain::apps {

FitRansacPlaneFn ransacPlaneFitter(std::string& error) {
  return toolPluginFunction<FitRansacPlaneFn>("pcl_terrain_eval_baselines",
                                              "pcl_terrain_eval_ransac_plane", error);
}

}  // namespace pcl_terrain::apps
