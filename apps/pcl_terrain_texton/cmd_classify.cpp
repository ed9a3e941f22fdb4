#include "commands.h"
#include "sample_sets.h"
#include <pcl_terrain/apps/printable_text.h>

#include <pcl_terrain/texton/dataset.h>
#include <pcl_terrain/texton/image_io.h>
#include <pcl_terrain/texton/model_io.h>
#include <pcl_terrain/texton/texton_map.h>
#include <pcl_terrain/texton/textonboost_io.h>

#include <pcl_terrain/common/cloud_io.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>

namespace pcl_terrain::texton::app {
namespace {

// What best_distance measures: the nn/ncm histogram distance, or minus the SVM decision value.
std::string scoreName(const TextonSettings& p) {
  return p.classifier == ClassifierType::Svm ? "svm" : toString(p.distance);
}

}  // namespace

int runClassify(ToolShell& shell, const ClassifyArgs& a) {
  const bool boost =
      modelFormat(a.model) == kTextonBoostModelFormat;  // ModelError: main names the model
  if (!a.method.empty() && (a.method == "textonboost") != boost)
    throw std::invalid_argument(a.model + " is a " + (boost ? "textonboost" : "texton") +
                                " model, not --method " + a.method);
  if (boost) return runClassifyBoost(shell, a);
  if (!a.label_maps.empty())
    throw std::invalid_argument("--label-map needs a TextonBoost model (per-pixel labels)");
  nlohmann::json tool;
  TextonClassifier clf = loadModel(a.model, &tool);
  if (!a.distance.empty()) clf.setDistance(fromStringOrThrow<DistanceType>(a.distance));
  const InputOptions in = inputFromJson(tool);
  if (in.views) {
    // The model was trained on view sets: group <dir>/<sample>_<view>.* the same way and classify
    // each group as one fused sample.
    const auto sets = loadInputs(shell, a.inputs, in);
    const auto progress = shell.progress(sets.size());
    for (std::size_t i = 0; i < sets.size(); ++i) {
      const ImageSet& set = sets[i];
      const TextonResult r = clf.classify(set.views);
      progress->clear();
      if (r.status != Status::Ok) {
        shell.reportFailure(set.name, "could not be classified");
      } else if (shell.json()) {
        nlohmann::json j = shell.record();
        j.update({{"sample", set.name}, {"views", set.views.size()}});
        j.update(textonResultFields(r, clf.settings()));
        shell.emit(j);
      } else {
        std::printf("%s (%zu views): %s (%s %.4f; next %s %.4f)\n",
                    apps::printableLine(set.name).c_str(), set.views.size(), r.label.c_str(),
                    scoreName(clf.settings()).c_str(), r.best_distance,
                    r.second_label.empty() ? "-" : r.second_label.c_str(), r.second_distance);
      }
      std::fflush(stdout);
      progress->update(i + 1);
    }
    return shell.exitCode();
  }
  const std::vector<std::string> files = listInputs(shell, a.inputs);
  const auto progress = shell.progress(files.size());
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::string& f = files[i];
    progress->update(i);
    const double t0 = nowMs();
    ColourImage img;
    try {
      img = loadColourImage(f);
    } catch (const ImageError& e) {
      progress->clear();
      reportError(shell, f, e);
      continue;
    }
    applyMaxSide(in, img);
    const TextonResult r = clf.classify({img});
    progress->clear();
    if (r.status != Status::Ok) {
      shell.reportFailure(f, "could not be classified");
      continue;
    }
    if (!a.texton_maps.empty()) {
      int w = 0, h = 0;
      const auto map = clf.textonMap(img, &w, &h);
      writeMapPng(shell,
                  std::filesystem::path(a.texton_maps) /
                      (std::filesystem::path(f).stem().string() + ".textons.png"),
                  map, w, h);
    }
    if (shell.json()) {
      nlohmann::json j = shell.record();
      j["file"] = f;
      j.update(textonResultFields(r, clf.settings()));
      j["time_ms"] = nowMs() - t0;
      shell.emit(j);
    } else {
      std::printf("%s: %s (%s %.4f; next %s %.4f) [done, %.1f ms : %dx%d px]\n",
                  apps::printableLine(f).c_str(), r.label.c_str(),
                  scoreName(clf.settings()).c_str(), r.best_distance,
                  r.second_label.empty() ? "-" : r.second_label.c_str(), r.second_distance,
                  nowMs() - t0, img.width(), img.height());
    }
    std::fflush(stdout);
  }
  return shell.exitCode();
}

bool writeMapPng(ToolShell& shell, const std::filesystem::path& out, const std::vector<int>& map,
                 int w, int h) {
  std::string error;
  if (io::writeFileAtomically(
          out.string(),
          [&](const std::string& tmp) {
            writeTextonMapPng(tmp, map, w, h);
            return true;
          },
          error))
    return true;
  shell.reportFailure(out.string(), error);
  return false;
}

}  // namespace pcl_terrain::texton::app
