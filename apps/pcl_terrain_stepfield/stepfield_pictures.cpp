// The stepfield tool's side of --png: the pictures are drawn by its plugin (stepfield_png.cpp),
// loaded on first use, so a run without --png never loads VTK.
#include "stepfield_png.h"

#include <pcl_terrain/apps/tool_plugin.h>

namespace pcl_terrain::apps {

bool writeStepfieldPngs(StepfieldOutcome& o, const StepfieldJob& job, const std::string& dir,
                        const std::string& name, std::string& error) {
  using Draw = bool (*)(StepfieldOutcome&, const StepfieldJob&, const std::string&,
                        const std::string&, std::string&);
  const Draw draw = toolPluginFunction<Draw>("pcl_terrain_stepfield_pictures",
                                             "pcl_terrain_stepfield_pngs", error);
  return draw && draw(o, job, dir, name, error);
}

}  // namespace pcl_terrain::apps
