#include "eval_sweep.h"

#include <pcl_terrain/texton/confusion_matrix.h>
#include <pcl_terrain/texton/lbp.h>

#include <array>
#include <cstdio>
#include <sstream>

namespace pcl_terrain::texton::app {
namespace {

constexpr std::array<DistanceType, 3> kDistances{
    DistanceType::Euclidean, DistanceType::Intersection, DistanceType::ChiSquared};

std::string pct(double r) {
  char b[16];
  std::snprintf(b, sizeof b, "%.1f %%", 100.0 * r);
  return b;
}

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string t; std::getline(ss, t, ',');)
    if (!t.empty()) out.push_back(t);
  return out;
}

// Every view as its own sample: the single-view counterpart of a multi-view protocol.
template <typename Set>
std::vector<Set> explode(const std::vector<Set>& sets) {
  std::vector<Set> out;
  for (const auto& s : sets)
    for (const auto& v : s.views) out.push_back({s.label, s.name, {v}});
  return out;
}

// The samples' maps (per sample: its tiles), optionally with every view its own sample.
using Tiles = std::vector<std::vector<MapSet>>;

Tiles prepare(const TextonSettings& p, const InputOptions& in, const Protocol& pr) {
  const TextonClassifier clf(p);
  Tiles t;
  for (const auto& s : pr.samples) t.push_back(mapSets(clf, {s}, in));
  return t;
}

// Mean rate over the splits for each distance of one 1-NN pipeline.
std::array<double, 3> rowRates(const TextonSettings& p, const Tiles& tiles, const Protocol& pr,
                               bool single_views) {
  std::array<double, 3> mean{0.0, 0.0, 0.0};
  for (const auto& sp : pr.splits) {
    std::vector<std::vector<FeatureMaps>> views;
    std::vector<std::string> labels;
    for (std::size_t i : sp.train)
      for (const auto& t : single_views ? explode(tiles[i]) : tiles[i]) {
        views.push_back(t.views);
        labels.push_back(t.label);
      }
    TextonClassifier clf(p);
    if (!clf.trainMaps(views, labels)) continue;
    for (std::size_t d = 0; d < kDistances.size(); ++d) {
      clf.setDistance(kDistances[d]);
      ConfusionMatrix cm;
      for (std::size_t i : sp.test)
        for (const auto& t : single_views ? explode(tiles[i]) : tiles[i])
          cm.add(t.label, clf.classifyMaps(t.views).label);
      mean[d] += cm.rate() / pr.splits.size();
    }
  }
  return mean;
}

void printRow(const std::string& label, const std::array<double, 3>& r) {
  std::printf("| %s | %s | %s | %s |\n", label.c_str(), pct(r[0]).c_str(), pct(r[1]).c_str(),
              pct(r[2]).c_str());
  std::fflush(stdout);
}

}  // namespace

int runSweep(const ToolShell& shell, const EvalArgs& a, const Protocol& pr) {
  // Distances only matter to 1-NN: the sweep varies the chosen preset as a 1-NN pipeline.
  TextonSettings base = resolveParams(a.pipeline);
  base.classifier = ClassifierType::NearestNeighbour;
  base.vlad = false;
  const bool multi = a.input.pair_tiles || a.input.views;
  std::printf(
      "| pipeline (1-NN; mean of %zu split%s) | euclidean | intersection | chi2 "
      "|\n|---|---|---|---|\n",
      pr.splits.size(), pr.splits.size() == 1 ? "" : "s");
  auto run = [&](const TextonSettings& p, const std::string& label, const Tiles* given = nullptr) {
    const double t0 = nowMs();
    Tiles own;
    if (!given) own = prepare(p, a.input, pr);
    const Tiles& tiles = given ? *given : own;
    if (multi) {
      printRow(label + ", single view", rowRates(p, tiles, pr, true));
      for (Fusion f : {Fusion::Average, Fusion::Minimum, Fusion::Subtraction}) {
        TextonSettings q = p;
        q.fusion = f;
        printRow(label + ", 2 views " + toString(f), rowRates(q, tiles, pr, false));
      }
    } else {
      printRow(label, rowRates(p, tiles, pr, false));
    }
    if (!shell.quiet()) std::fprintf(stderr, "[done, %.0f ms : %s]\n", nowMs() - t0, label.c_str());
  };
  for (const auto& b : splitList(a.banks)) {
    TextonSettings p = base;
    p.bank = fromStringOrThrow<BankType>(b);
    const Tiles tiles = prepare(p, a.input, pr);  // hard and soft share the filtering
    for (BinMode m : {BinMode::Hard, BinMode::Soft}) {
      p.bins = m;
      run(p, b + ", " + toString(m), &tiles);
    }
    if (p.bank == BankType::MR8) {
      p.bins = base.bins;
      p.mr8_abs_edge = false;
      run(p, std::string("mr8 VGG (no abs), ") + toString(p.bins));
    }
  }
  // Ablations of the base towards the seed's recipe, one change at a time.
  TextonSettings p = base;
  p.weber = false;
  run(p, std::string(toString(p.bank)) + ", no Weber");
  p = base;
  p.textons_per_class = 10;  // VZ's per-class dictionaries instead of one shared
  for (BinMode m : {BinMode::Hard, BinMode::Soft}) {
    p.bins = m;
    run(p, std::string(toString(p.bank)) + ", 10 textons per class, " + toString(m));
  }
  p = TextonSettings::seedRecipe();
  p.downsample = base.downsample;  // --max-side / --downsample already fix the scale
  run(p, "seed recipe (no normalisation, 100 shared, soft)");
  if (a.lbp) {
    const double t0 = nowMs();
    auto lbpRate = [&](bool single_views) {
      double mean = 0.0;
      for (const auto& sp : pr.splits) {
        std::vector<ImageSet> tr, te;
        for (std::size_t i : sp.train) tr.push_back(pr.samples[i]);
        for (std::size_t i : sp.test) te.push_back(pr.samples[i]);
        auto lt = tileImageSets(tr, a.input, base.downsample),
             le = tileImageSets(te, a.input, base.downsample);
        if (single_views) {
          lt = explode(lt);
          le = explode(le);
        }
        std::vector<TextonSample> s;
        for (const auto& x : lt) s.push_back({x.label, x.views});
        LbpClassifier lbp;
        if (!lbp.train(s)) continue;
        ConfusionMatrix cm;
        for (const auto& x : le) cm.add(x.label, lbp.classify(x.views).label);
        mean += cm.rate() / pr.splits.size();
      }
      return mean;
    };
    if (multi) {
      std::printf("| LBP riu2 r=1,2,3, single view | - | - | %s |\n", pct(lbpRate(true)).c_str());
      std::printf("| LBP riu2 r=1,2,3, 2 views average | - | - | %s |\n",
                  pct(lbpRate(false)).c_str());
    } else {
      std::printf("| LBP riu2 r=1,2,3 | - | - | %s |\n", pct(lbpRate(false)).c_str());
    }
    if (!shell.quiet()) std::fprintf(stderr, "[done, %.0f ms : lbp]\n", nowMs() - t0);
  }
  return 0;
}

}  // namespace pcl_terrain::texton::app
