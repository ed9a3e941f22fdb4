// The stepfield tool's picture plugin (libpcl_terrain_stepfield_pictures.so, linked with the viz
// module); the tool loads it only when --png is given (stepfield_pictures.cpp).
#include "stepfield_png.h"

#include <pcl_terrain/viz/image_io.h>
#include <pcl_terrain/viz/stepfield_views.h>

#include <chrono>
#include <filesystem>
#include <functional>

namespace pcl_terrain::apps {

namespace {
bool drawStepfieldPngs(StepfieldOutcome& o, const StepfieldJob& job, const std::string& dir,
                       const std::string& name, std::string& error) {
  // No finite point in the heightfield: a well-formed empty result ("no_grid"), nothing to draw.
  // Not an error, so --png never changes the exit code of an input that has no pictures.
  const BlockExtraction& ex = o.extraction;
  if (!ex.heightfield) return true;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  viz::ViewSettings opt;
  opt.title = std::filesystem::path(o.file).filename().string();
  const viz::ViewSettings map_opt = viz::sizedForField(opt, *ex.heightfield);
  viz::ViewSettings acc_opt = opt;
  acc_opt.width = 1280;  // 90 slices of 15 x 15 at 4 px per entry, 15 slices per row
  acc_opt.height = 580;
  const auto emit = [&](const std::string& view, const std::function<viz::Canvas()>& draw) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::string path = (std::filesystem::path(dir) / (name + "." + view + ".png")).string();
    try {
      const viz::Canvas canvas = draw();
      o.png_ms[view + "_draw"] =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      if (!viz::writePng(canvas.image(), path, &error)) return false;
    } catch (const std::exception& e) {
      error = view + " view: " + e.what();
      return false;
    }
    o.pngs.push_back(path);
    o.png_ms[view] =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return true;
  };
  const Heightfield& f = *ex.heightfield;
  if (!emit("heightfield", [&] { return viz::renderHeightfield(f, map_opt); })) return false;
  if (ex.edges &&
      !emit("edges", [&] { return viz::renderEdges(f, *ex.edges, job.edge_threshold, map_opt); }))
    return false;
  if (ex.transform &&
      !emit("accumulator", [&] { return viz::renderAccumulator(*ex.transform, acc_opt); }))
    return false;
  return emit("blocks", [&] { return viz::renderBlocks(f, ex.blocks, job.levels, map_opt); });
}

}  // namespace

}  // namespace pcl_terrain::apps

extern "C" bool pcl_terrain_stepfield_pngs(pcl_terrain::apps::StepfieldOutcome& o,
                                           const pcl_terrain::apps::StepfieldJob& job,
                                           const std::string& dir, const std::string& name,
                                           std::string& error) {
  return pcl_terrain::apps::drawStepfieldPngs(o, job, dir, name, error);
}
