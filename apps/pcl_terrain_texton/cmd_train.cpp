#include "commands.h"
#include "sample_sets.h"

#include <pcl_terrain/texton/model_io.h>

#include <chrono>
#include <cstdio>
#include <iostream>

namespace pcl_terrain::texton::app {

double nowMs() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int runTrain(const TrainArgs& a) {
  if (a.method == "textonboost") return runTrainBoost(a);
  const double t0 = nowMs();
  const TextonParams params = resolveParams(a.pipeline);
  int failures = 0;
  std::vector<std::string> empty;
  const auto entries = scanClassDirectory(a.dir, a.input.views, &empty);
  for (const auto& e : empty) {
    std::cerr << "error: " << e << ": class folder has no PNG/JPEG image\n";
    ++failures;
  }
  const auto sets = loadImageSets(entries, a.input, failures);
  if (sets.empty()) {
    std::cerr << "error: " << a.dir << ": no readable training image\n";
    return 1;
  }
  TextonClassifier clf(params);
  const auto rs = mapSets(clf, sets, a.input);
  std::vector<std::vector<FeatureMaps>> views;
  std::vector<std::string> labels;
  for (const auto& s : rs) {
    views.push_back(s.views);
    labels.push_back(s.label);
  }
  if (!clf.trainMaps(views, labels)) {
    std::cerr << "error: training failed\n";
    return 1;
  }
  saveModel(clf, a.model, toJson(a.input));  // atomic: a failed write leaves no half model
  std::printf("[done, %.1f ms : %zu files, %zu samples, %d textons x %d responses, %s] -> %s\n", nowMs() - t0,
              entries.size(), rs.size(), clf.dictionary().size(), clf.dictionary().dims(),
              toString(clf.params().classifier).c_str(), a.model.c_str());
  return failures > 0 ? 1 : 0;
}

}  // namespace pcl_terrain::texton::app
