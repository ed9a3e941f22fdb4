// The render tool's side of its pictures: every view is drawn by its plugin (render_job.cpp, built
// into libpcl_terrain_render_pictures.so), loaded for the first input, so that --help, --version
// and a usage error load no VTK (issue 28: 72 libraries and 30,000 relocations at start-up).
#include "render_job.h"

#include <pcl_terrain/apps/tool_plugin.h>

namespace pcl_terrain::apps {

namespace {
constexpr const char* kPlugin = "pcl_terrain_render_pictures";
}  // namespace

JobReport renderOne(const std::string& path, const std::string& stem, const RenderRequest& request,
                    bool volume_allowed) {
  JobReport rep;
  using Render =
      void (*)(const std::string&, const std::string&, const RenderRequest&, bool, JobReport&);
  const Render render = toolPluginFunction<Render>(kPlugin, "pcl_terrain_render_one", rep.error);
  if (render) render(path, stem, request, volume_allowed, rep);
  return rep;
}

bool volumeDisplayAvailable(std::string& message) {
  using Probe = bool (*)(std::string&);
  const Probe probe =
      toolPluginFunction<Probe>(kPlugin, "pcl_terrain_render_display_available", message);
  return probe && probe(message);
}

}  // namespace pcl_terrain::apps
