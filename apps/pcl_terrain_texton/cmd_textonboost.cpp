// train / classify / eval -m with a TextonBoost model (--method textonboost).
#include "commands.h"
#include "eval_report.h"
#include "sample_sets.h"

#include <pcl_terrain/texton/textonboost_io.h>
#include <pcl_terrain/texton/texton_map.h>

#include <pcl_terrain/common/cloud_io.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>

namespace pcl_terrain::texton::app {
namespace {

// The photos of INPUTS (files or directories) as samples: grouped into views as the model was trained.
std::vector<ImageSet> loadInputs(const std::vector<std::string>& inputs, const InputOptions& in, int& failures) {
  std::vector<ImageEntry> entries;
  for (const auto& input : inputs) {
    try {
      const auto list = listImages(input);
      if (list.empty()) {
        std::cerr << "error: " << input << ": no PNG/JPEG image in directory\n";
        ++failures;
      }
      for (const auto& f : list) {
        const std::filesystem::path p(f);
        std::string stem = p.stem().string();
        const auto us = stem.find_last_of('_');
        if (in.views && us != std::string::npos && us > 0) stem = stem.substr(0, us);
        entries.push_back({f, p.parent_path().string(), (p.parent_path() / stem).string()});
      }
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << '\n';
      ++failures;
    }
  }
  return loadImageSets(entries, in, failures);
}

// Writes one PNG atomically; false (named on stderr) when it fails.
bool writeMap(const std::filesystem::path& out, const std::vector<int>& map, int w, int h) {
  std::string error;
  if (io::writeFileAtomically(out.string(), [&](const std::string& tmp) { writeTextonMapPng(tmp, map, w, h); return true; },
                              error))
    return true;
  std::cerr << "error: " << out.string() << ": " << error << '\n';
  return false;
}

}  // namespace

int runTrainBoost(const TrainArgs& a) {
  const double t0 = nowMs();
  const TextonBoostParams params = resolveBoostParams(a.boost);
  int failures = 0;
  std::vector<std::string> empty;
  const auto entries = scanClassDirectory(a.dir, a.input.views, &empty);
  for (const auto& e : empty) {
    std::cerr << "error: " << e << ": class folder has no PNG/JPEG image\n";
    ++failures;
  }
  const auto sets = tileImageSets(loadImageSets(entries, a.input, failures), a.input, 1.0);
  if (sets.empty()) {
    std::cerr << "error: " << a.dir << ": no readable training image\n";
    return 1;
  }
  std::vector<TextonBoostSample> samples;
  for (const auto& s : sets)
    for (const auto& v : s.views) samples.push_back({s.label, v, {}});
  TextonBoostClassifier tb(params);
  if (!tb.train(samples)) {
    std::cerr << "error: training failed\n";
    return 1;
  }
  saveTextonBoost(tb, a.model, toJson(a.input));
  std::printf("[done, %.1f ms : %zu files, %zu photos, textonboost %d textons, %zu learners over %zu features] -> %s\n",
              nowMs() - t0, entries.size(), samples.size(), tb.dictionary().size(), tb.learners().size(),
              tb.features().size(), a.model.c_str());
  return failures > 0 ? 1 : 0;
}

int runClassifyBoost(const ClassifyArgs& a) {
  if (!a.distance.empty()) throw std::invalid_argument("--distance does not apply to a TextonBoost model");
  nlohmann::json tool;
  const TextonBoostClassifier tb = loadTextonBoost(a.model, &tool);
  const InputOptions in = inputFromJson(tool);
  int failures = 0;
  for (const auto& set : loadInputs(a.inputs, in, failures)) {
    const double t0 = nowMs();
    const TextonResult r = tb.classify(set.views);
    if (!r.ok) {
      ++failures;
      std::cerr << "error: " << set.name << ": could not be classified\n";
      continue;
    }
    // Per-pixel class maps (colour = class index, as in the texton maps) and texton maps, per view.
    for (std::size_t v = 0; v < set.views.size(); ++v) {
      const std::string stem = std::filesystem::path(set.name).stem().string() +
                               (set.views.size() > 1 ? "_" + std::to_string(v) : std::string());
      if (!a.label_maps.empty()) {
        const PixelLabels p = tb.labelPixels(set.views[v]);
        failures += !writeMap(std::filesystem::path(a.label_maps) / (stem + ".labels.png"), p.label, p.width, p.height);
      }
      if (!a.texton_maps.empty()) {
        int w = 0, h = 0;
        const auto map = tb.textonMap(set.views[v], &w, &h);
        failures += !writeMap(std::filesystem::path(a.texton_maps) / (stem + ".textons.png"), map, w, h);
      }
    }
    const double ms = nowMs() - t0;
    if (a.json) {
      nlohmann::json j{{in.views ? "sample" : "file", set.name}, {"label", r.label},   {"best_distance", r.best_distance},
                       {"second_label", r.second_label},          {"second_distance", r.second_distance},
                       {"distance", "1-pixel share"},             {"ms", ms}};
      if (in.views) j["views"] = set.views.size();
      std::cout << j.dump() << '\n';
    } else {
      std::printf("%s: %s (1-pixel share %.4f; next %s %.4f) [done, %.1f ms : %zu view(s)]\n", set.name.c_str(),
                  r.label.c_str(), r.best_distance, r.second_label.empty() ? "-" : r.second_label.c_str(),
                  r.second_distance, ms, set.views.size());
    }
  }
  return failures > 0 ? 1 : 0;
}

int evalBoostModel(const EvalArgs& a) {
  nlohmann::json tool;
  const TextonBoostClassifier tb = loadTextonBoost(a.model, &tool);
  const InputOptions in = inputFromJson(tool);
  int failures = 0;
  std::vector<std::string> empty;
  const auto entries = scanClassDirectory(a.dir, in.views, &empty);
  for (const auto& e : empty) {
    std::cerr << "error: " << e << ": class folder has no PNG/JPEG image\n";
    ++failures;
  }
  const auto sets = tileImageSets(loadImageSets(entries, in, failures), in, 1.0);
  if (sets.empty()) {
    std::cerr << "error: " << a.dir << ": no readable image\n";
    return 1;
  }
  SplitOutcome o;
  o.ok = true;
  const double t0 = nowMs();
  for (const auto& s : sets) {
    o.cm.add(s.label, tb.classify(s.views).label);
    ++o.test_samples;
  }
  o.test_ms = nowMs() - t0;
  const int code = report(a, "textonboost model " + a.model + " on " + a.dir, {"all images"}, {o}, "");
  return std::max(code, failures > 0 ? 1 : 0);
}

}  // namespace pcl_terrain::texton::app
