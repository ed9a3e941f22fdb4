#include "commands.h"
#include "sample_sets.h"

#include <pcl_terrain/texton/dataset.h>
#include <pcl_terrain/texton/image_io.h>
#include <pcl_terrain/texton/model_io.h>
#include <pcl_terrain/texton/preprocess.h>
#include <pcl_terrain/texton/texton_map.h>
#include <pcl_terrain/texton/textonboost_io.h>

#include <pcl_terrain/common/cloud_io.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace pcl_terrain::texton::app {
namespace {

nlohmann::json finiteOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// What best_distance measures: the nn/ncm histogram distance, or minus the SVM decision value.
std::string scoreName(const TextonParams& p) {
  return p.classifier == ClassifierType::Svm ? "svm" : toString(p.distance);
}

}  // namespace

int runClassify(const ClassifyArgs& a) {
  const bool boost = modelFormat(a.model) == kTextonBoostModelFormat;
  if (!a.method.empty() && (a.method == "textonboost") != boost)
    throw std::invalid_argument(a.model + " is a " + (boost ? "textonboost" : "texton") + " model, not --method " + a.method);
  if (boost) return runClassifyBoost(a);
  if (!a.label_maps.empty()) throw std::invalid_argument("--label-map needs a TextonBoost model (per-pixel labels)");
  nlohmann::json tool;
  TextonClassifier clf = loadModel(a.model, &tool);
  if (!a.distance.empty()) clf.setDistance(distanceTypeFromString(a.distance));
  const InputOptions in = inputFromJson(tool);
  int failures = 0;
  std::vector<std::string> files;
  for (const auto& input : a.inputs) {
    try {
      const auto list = listImages(input);
      if (list.empty()) {
        std::cerr << "error: " << input << ": no PNG/JPEG image in directory\n";
        ++failures;
      }
      files.insert(files.end(), list.begin(), list.end());
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << '\n';
      ++failures;
    }
  }
  if (in.views) {
    // The model was trained on view sets: group <dir>/<sample>_<view>.* the same way and classify
    // each group as one fused sample.
    std::vector<ImageEntry> entries;
    for (const auto& f : files) {
      const std::filesystem::path p(f);
      std::string stem = p.stem().string();
      const auto us = stem.find_last_of('_');
      if (us != std::string::npos && us > 0) stem = stem.substr(0, us);
      entries.push_back({f, p.parent_path().string(), (p.parent_path() / stem).string()});
    }
    for (const auto& set : loadImageSets(entries, in, failures)) {
      const TextonResult r = clf.classify(set.views);
      if (!r.ok) {
        ++failures;
        std::cerr << "error: " << set.name << ": could not be classified\n";
        continue;
      }
      if (a.json)
        std::cout << nlohmann::json{{"sample", set.name}, {"views", set.views.size()}, {"label", r.label},
                                    {"best_distance", finiteOrNull(r.best_distance)}, {"second_label", r.second_label},
                                    {"second_distance", finiteOrNull(r.second_distance)},
                                    {"distance", scoreName(clf.params())}}.dump()
                  << '\n';
      else
        std::printf("%s (%zu views): %s (%s %.4f; next %s %.4f)\n", set.name.c_str(), set.views.size(), r.label.c_str(),
                    scoreName(clf.params()).c_str(), r.best_distance,
                    r.second_label.empty() ? "-" : r.second_label.c_str(), r.second_distance);
    }
    return failures > 0 ? 1 : 0;
  }
  for (const auto& f : files) {
    const double t0 = nowMs();
    ColourImage img;
    try {
      img = loadColourImage(f);
    } catch (const ImageError& e) {
      ++failures;
      if (a.json) std::cout << nlohmann::json{{"file", f}, {"status", "error"}, {"error", e.what()}}.dump() << '\n';
      else std::cerr << "error: " << e.what() << '\n';
      continue;
    }
    const int longest = std::max(img.width(), img.height());
    if (in.max_side > 0 && longest > in.max_side)
      for (auto& plane : img.rgb) plane = downsample(plane, static_cast<double>(longest) / in.max_side);
    const TextonResult r = clf.classify({img});
    if (!r.ok) {
      ++failures;
      std::cerr << "error: " << f << ": could not be classified\n";
      continue;
    }
    if (!a.texton_maps.empty()) {
      int w = 0, h = 0;
      const auto map = clf.textonMap(img, &w, &h);
      const auto out = std::filesystem::path(a.texton_maps) / (std::filesystem::path(f).stem().string() + ".textons.png");
      std::string error;
      if (!io::writeFileAtomically(out.string(), [&](const std::string& tmp) { writeTextonMapPng(tmp, map, w, h); return true; },
                                   error)) {
        std::cerr << "error: " << out.string() << ": " << error << '\n';
        ++failures;
      }
    }
    if (a.json) {
      std::cout << nlohmann::json{{"file", f},
                                  {"label", r.label},
                                  {"best_distance", finiteOrNull(r.best_distance)},
                                  {"second_label", r.second_label},
                                  {"second_distance", finiteOrNull(r.second_distance)},
                                  {"distance", scoreName(clf.params())},
                                  {"ms", nowMs() - t0}}
                       .dump()
                << '\n';
    } else {
      std::printf("%s: %s (%s %.4f; next %s %.4f) [done, %.1f ms : %dx%d px]\n", f.c_str(), r.label.c_str(),
                  scoreName(clf.params()).c_str(), r.best_distance,
                  r.second_label.empty() ? "-" : r.second_label.c_str(), r.second_distance, nowMs() - t0, img.width(),
                  img.height());
    }
  }
  return failures > 0 ? 1 : 0;
}

}  // namespace pcl_terrain::texton::app
