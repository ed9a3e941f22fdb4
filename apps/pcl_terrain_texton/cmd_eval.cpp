#include "commands.h"
#include "eval_methods.h"
#include "eval_report.h"
#include "eval_sweep.h"
#include "sample_sets.h"

#include <pcl_terrain/texton/model_io.h>
#include <pcl_terrain/texton/textonboost_io.h>

#include <cstdio>
#include <stdexcept>

namespace pcl_terrain::texton::app {
namespace {

constexpr const char* kSamePhotoWarning =
    "--split half trains on the right half and tests on the left half of the same photos: the rate "
    "is inflated "
    "(about 30 points on deep_pavements_dev) and not a photo-disjoint figure";

// Every image of DIR classified by a trained model.
int evalModel(ToolShell& shell, const EvalArgs& a) {
  nlohmann::json tool;
  const TextonClassifier model = loadModel(a.model, &tool);  // ModelError: main names the model
  const InputOptions in = inputFromJson(tool);
  return reportWholeDirectory(
      shell, a, "model", loadClassDirectory(shell, a.dir, in),
      [&](const std::vector<ImageSet>& sets) { return mapSets(model, sets, in); },
      [&](const MapSet& s) { return model.classifyMaps(s.views).label; });
}

}  // namespace

int runEval(ToolShell& shell, const EvalArgs& a) {
  parseGroups(a.groups);  // a malformed --group is a usage error before any work
  if (a.sweep && shell.json())
    throw std::invalid_argument("--sweep prints Markdown tables; it has no --json record");
  if (!outputsWritable(shell, a)) return 1;
  if (!a.model.empty())
    return modelFormat(a.model) == kTextonBoostModelFormat ? evalBoostModel(shell, a)
                                                           : evalModel(shell, a);
  auto sets = loadClassDirectory(shell, a.dir, a.input);
  if (sets.empty()) {
    shell.reportFailure(a.dir, "no readable image");
    return 1;
  }
  Protocol pr = a.split == "half" ? splitHalves(sets)
                : a.split == "alternate"
                    ? splitAlternate(std::move(sets))
                    : splitRandom(std::move(sets), a.train_per_class,
                                  static_cast<std::uint32_t>(a.split_seed), a.repeats);
  const std::string warning = pr.photo_disjoint ? "" : kSamePhotoWarning;
  if (!warning.empty() && !shell.quiet()) shell.note("warning: " + warning);
  if (a.sweep) return std::max(runSweep(shell, a, pr), shell.exitCode());

  const double t0 = nowMs();
  const auto runner = makeRunner(a, pr);
  if (!shell.quiet())
    std::fprintf(stderr, "[done, %.0f ms : %zu samples prepared for %s]\n", nowMs() - t0,
                 pr.samples.size(), a.method.c_str());
  std::vector<SplitOutcome> outcomes;
  std::vector<std::string> names;
  for (const auto& sp : pr.splits) {
    outcomes.push_back(runner->run(sp));
    names.push_back(sp.name);
    if (!shell.quiet())
      std::fprintf(stderr, "[done, %.0f ms train + %.0f ms test : %s, %.1f %%]\n",
                   outcomes.back().train_ms, outcomes.back().test_ms, sp.name.c_str(),
                   100.0 * outcomes.back().cm.rate());
  }
  std::string title =
      "method " + a.method + ", split " + a.split +
      (pr.photo_disjoint ? " (photo-disjoint" : " (SAME PHOTOS in train and test") +
      (a.split == "random"
           ? ", class-balanced, " + std::to_string(pr.splits.size()) + " splits, seeds " +
                 std::to_string(a.split_seed) + "-" +
                 std::to_string(a.split_seed + static_cast<long long>(pr.splits.size()) - 1)
           : std::string()) +
      ") on " + a.dir;
  report(shell, a, title, names, outcomes, warning);
  return shell.exitCode();
}

}  // namespace pcl_terrain::texton::app
