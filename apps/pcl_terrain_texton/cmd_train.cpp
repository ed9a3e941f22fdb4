#include "commands.h"
#include "sample_sets.h"

#include <pcl_terrain/texton/model_io.h>

#include <chrono>
#include <cstdio>
#include <iostream>

namespace pcl_terrain::texton::app {

double nowMs() {
  return std::chrono::duration<double, std::milli>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

int runTrain(ToolShell& shell, const TrainArgs& a) {
  if (a.method == "textonboost") return runTrainBoost(shell, a);
  const double t0 = nowMs();
  const TextonSettings params = resolveParams(a.pipeline);
  std::size_t files = 0;
  const auto sets = loadClassDirectory(shell, a.dir, a.input, &files);
  if (sets.empty()) {
    shell.reportFailure(a.dir, "no readable training image");
    return 1;
  }
  TextonClassifier clf(params);
  std::vector<MapSet> rs;
  {
    const auto progress = shell.progress(sets.size());  // filtering is most of the time
    for (std::size_t i = 0; i < sets.size(); ++i) {
      for (auto& m : mapSets(clf, {sets[i]}, a.input)) rs.push_back(std::move(m));
      progress->update(i + 1);
    }
  }
  std::vector<std::vector<FeatureMaps>> views;
  std::vector<std::string> labels;
  for (const auto& s : rs) {
    views.push_back(s.views);
    labels.push_back(s.label);
  }
  if (!clf.trainMaps(views, labels)) {
    shell.reportFailure(a.dir, "training failed");
    return 1;
  }
  saveModel(
      clf, a.model,
      toJson(a.input));  // atomic: a failed write leaves no half model; ModelError: main names it
  const double ms = nowMs() - t0;
  if (shell.json()) {
    nlohmann::json j = shell.record();
    j.update({{"model", a.model},
              {"method", "texton"},
              {"files", files},
              {"samples", rs.size()},
              {"textons", clf.dictionary().size()},
              {"dims", clf.dictionary().dims()},
              {"classifier", toString(clf.settings().classifier)},
              {"status", "ok"},
              {"time_ms", ms}});
    shell.emit(j);
  } else {
    std::printf("[done, %.1f ms : %zu files, %zu samples, %d textons x %d responses, %s] -> %s\n",
                ms, files, rs.size(), clf.dictionary().size(), clf.dictionary().dims(),
                toString(clf.settings().classifier), a.model.c_str());
  }
  return shell.exitCode();
}

}  // namespace pcl_terrain::texton::app
