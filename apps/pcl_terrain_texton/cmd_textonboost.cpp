// train / classify / eval -m with a TextonBoost model (--method textonboost).
#include "commands.h"
#include "eval_report.h"
#include "sample_sets.h"
#include <pcl_terrain/apps/printable_text.h>

#include <pcl_terrain/texton/textonboost_io.h>
#include <pcl_terrain/texton/texton_map.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>

namespace pcl_terrain::texton::app {

int runTrainBoost(ToolShell& shell, const TrainArgs& a) {
  const double t0 = nowMs();
  const TextonBoostSettings params = resolveBoostParams(a.boost);
  std::size_t files = 0;
  const auto sets = tileImageSets(loadClassDirectory(shell, a.dir, a.input, &files), a.input, 1.0);
  if (sets.empty()) {
    shell.reportFailure(a.dir, "no readable training image");
    return 1;
  }
  std::vector<TextonBoostSample> samples;
  for (const auto& s : sets)
    for (const auto& v : s.views) samples.push_back({s.label, v, {}});
  TextonBoostClassifier tb(params);
  if (!tb.train(samples)) {
    shell.reportFailure(a.dir, "training failed");
    return 1;
  }
  saveTextonBoost(tb, a.model, toJson(a.input));  // ModelError: main names the model
  const double ms = nowMs() - t0;
  if (shell.json()) {
    nlohmann::json j = shell.record();
    j.update({{"model", a.model},
              {"method", "textonboost"},
              {"files", files},
              {"samples", samples.size()},
              {"textons", tb.dictionary().size()},
              {"learners", tb.learners().size()},
              {"features", tb.features().size()},
              {"status", "ok"},
              {"time_ms", ms}});
    shell.emit(j);
  } else {
    std::printf(
        "[done, %.1f ms : %zu files, %zu photos, textonboost %d textons, %zu learners over %zu "
        "features] -> %s\n",
        ms, files, samples.size(), tb.dictionary().size(), tb.learners().size(),
        tb.features().size(), a.model.c_str());
  }
  return shell.exitCode();
}

int runClassifyBoost(ToolShell& shell, const ClassifyArgs& a) {
  if (!a.distance.empty())
    throw std::invalid_argument("--distance does not apply to a TextonBoost model");
  nlohmann::json tool;
  const TextonBoostClassifier tb = loadTextonBoost(a.model, &tool);
  const InputOptions in = inputFromJson(tool);
  const auto sets = loadInputs(shell, a.inputs, in);
  const auto progress = shell.progress(sets.size());
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const ImageSet& set = sets[i];
    progress->update(i);
    const double t0 = nowMs();
    const TextonResult r = tb.classify(set.views);
    progress->clear();
    if (r.status != Status::Ok) {
      shell.reportFailure(set.name, "could not be classified");
      continue;
    }
    // Per-pixel class maps (colour = class index, as in the texton maps) and texton maps, per view.
    for (std::size_t v = 0; v < set.views.size(); ++v) {
      const std::string stem = std::filesystem::path(set.name).stem().string() +
                               (set.views.size() > 1 ? "_" + std::to_string(v) : std::string());
      if (!a.label_maps.empty()) {
        const PixelLabels p = tb.labelPixels(set.views[v]);
        writeMapPng(shell, std::filesystem::path(a.label_maps) / (stem + ".labels.png"), p.label,
                    p.width, p.height);
      }
      if (!a.texton_maps.empty()) {
        int w = 0, h = 0;
        const auto map = tb.textonMap(set.views[v], &w, &h);
        writeMapPng(shell, std::filesystem::path(a.texton_maps) / (stem + ".textons.png"), map, w,
                    h);
      }
    }
    const double ms = nowMs() - t0;
    if (shell.json()) {
      nlohmann::json j = shell.record();
      j.update({{in.views ? "sample" : "file", set.name},
                {"label", r.label},
                {"best_distance", r.best_distance},
                {"second_label", r.second_label},
                {"second_distance", r.second_distance},
                {"distance", "1-pixel share"},
                {"status", "ok"},
                {"time_ms", ms}});
      if (in.views) j["views"] = set.views.size();
      shell.emit(j);
    } else {
      std::printf("%s: %s (1-pixel share %.4f; next %s %.4f) [done, %.1f ms : %zu view(s)]\n",
                  apps::printableLine(set.name).c_str(), r.label.c_str(), r.best_distance,
                  r.second_label.empty() ? "-" : r.second_label.c_str(), r.second_distance, ms,
                  set.views.size());
    }
  }
  return shell.exitCode();
}

int evalBoostModel(ToolShell& shell, const EvalArgs& a) {
  nlohmann::json tool;
  const TextonBoostClassifier tb = loadTextonBoost(a.model, &tool);
  const InputOptions in = inputFromJson(tool);
  return reportWholeDirectory(
      shell, a, "textonboost model", tileImageSets(loadClassDirectory(shell, a.dir, in), in, 1.0),
      [](const std::vector<ImageSet>& sets) -> const std::vector<ImageSet>& { return sets; },
      [&](const ImageSet& s) { return tb.classify(s.views).label; });
}

}  // namespace pcl_terrain::texton::app
