#include "commands.h"
#include "eval_methods.h"
#include "eval_report.h"
#include "eval_sweep.h"
#include "sample_sets.h"

#include <pcl_terrain/texton/model_io.h>
#include <pcl_terrain/texton/textonboost_io.h>

#include <cstdio>
#include <iostream>

namespace pcl_terrain::texton::app {
namespace {

constexpr const char* kSamePhotoWarning =
    "--split half trains on the right half and tests on the left half of the same photos: the rate is inflated "
    "(about 30 points on deep_pavements_dev) and not a photo-disjoint figure";

// Every image of DIR classified by a trained model.
int evalModel(const EvalArgs& a) {
  nlohmann::json tool;
  const TextonClassifier model = loadModel(a.model, &tool);
  const InputOptions in = inputFromJson(tool);
  int failures = 0;
  std::vector<std::string> empty;
  const auto entries = scanClassDirectory(a.dir, in.views, &empty);
  for (const auto& e : empty) {
    std::cerr << "error: " << e << ": class folder has no PNG/JPEG image\n";
    ++failures;
  }
  const auto sets = loadImageSets(entries, in, failures);
  if (sets.empty()) {
    std::cerr << "error: " << a.dir << ": no readable image\n";
    return 1;
  }
  SplitOutcome o;
  o.ok = true;
  const double t0 = nowMs();
  for (const auto& s : mapSets(model, sets, in)) {
    o.cm.add(s.label, model.classifyMaps(s.views).label);
    ++o.test_samples;
  }
  o.test_ms = nowMs() - t0;
  const int code = report(a, "model " + a.model + " on " + a.dir, {"all images"}, {o}, "");
  return std::max(code, failures > 0 ? 1 : 0);
}

}  // namespace

int runEval(const EvalArgs& a) {
  parseGroups(a.groups);  // a malformed --group is a usage error before any work
  if (!outputsWritable(a)) return 1;
  if (!a.model.empty()) return modelFormat(a.model) == kTextonBoostModelFormat ? evalBoostModel(a) : evalModel(a);
  int failures = 0;
  std::vector<std::string> empty;
  const auto entries = scanClassDirectory(a.dir, a.input.views, &empty);
  for (const auto& e : empty) {
    std::cerr << "error: " << e << ": class folder has no PNG/JPEG image\n";
    ++failures;
  }
  auto sets = loadImageSets(entries, a.input, failures);
  if (sets.empty()) {
    std::cerr << "error: " << a.dir << ": no readable image\n";
    return 1;
  }
  Protocol pr = a.split == "half"        ? splitHalves(sets)
                : a.split == "alternate" ? splitAlternate(std::move(sets))
                                         : splitRandom(std::move(sets), a.train_per_class,
                                                       static_cast<std::uint32_t>(a.split_seed), a.repeats);
  const std::string warning = pr.photo_disjoint ? "" : kSamePhotoWarning;
  if (!warning.empty()) std::cerr << "warning: " << warning << '\n';
  if (a.sweep) return std::max(runSweep(a, pr), failures > 0 ? 1 : 0);

  const double t0 = nowMs();
  const auto runner = makeRunner(a, pr);
  std::fprintf(stderr, "[done, %.0f ms : %zu samples prepared for %s]\n", nowMs() - t0, pr.samples.size(), a.method.c_str());
  std::vector<SplitOutcome> outcomes;
  std::vector<std::string> names;
  for (const auto& sp : pr.splits) {
    outcomes.push_back(runner->run(sp));
    names.push_back(sp.name);
    std::fprintf(stderr, "[done, %.0f ms train + %.0f ms test : %s, %.1f %%]\n", outcomes.back().train_ms,
                 outcomes.back().test_ms, sp.name.c_str(), 100.0 * outcomes.back().cm.rate());
  }
  std::string title = "method " + a.method + ", split " + a.split +
                      (pr.photo_disjoint ? " (photo-disjoint" : " (SAME PHOTOS in train and test") +
                      (a.split == "random" ? ", class-balanced, " + std::to_string(pr.splits.size()) + " splits, seeds " +
                                                 std::to_string(a.split_seed) + "-" +
                                                 std::to_string(a.split_seed + static_cast<long long>(pr.splits.size()) - 1)
                                           : std::string()) +
                      ") on " + a.dir;
  return std::max(report(a, title, names, outcomes, warning), failures > 0 ? 1 : 0);
}

}  // namespace pcl_terrain::texton::app
