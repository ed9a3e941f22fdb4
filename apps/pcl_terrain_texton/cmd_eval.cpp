#include "commands.h"
#include "sample_sets.h"

#include <pcl_terrain/texton/confusion_matrix.h>
#include <pcl_terrain/texton/lbp.h>
#include <pcl_terrain/texton/model_io.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <fstream>
#include <iostream>
#include <sstream>

namespace pcl_terrain::texton::app {
namespace {

ConfusionMatrix evaluate(const TextonClassifier& clf, const std::vector<ResponseSet>& test) {
  ConfusionMatrix cm;
  for (const auto& s : test) cm.add(s.label, clf.classifyHistogram(clf.histogramOfResponses(s.views)).label);
  return cm;
}

bool trainOn(TextonClassifier& clf, const std::vector<ResponseSet>& train) {
  std::vector<std::vector<ResponseImage>> v;
  std::vector<std::string> l;
  for (const auto& s : train) {
    v.push_back(s.views);
    l.push_back(s.label);
  }
  return clf.trainResponses(v, l);
}

// Every view as its own sample: the single-view counterpart of a multi-view protocol.
template <typename Set>
std::vector<Set> explode(const std::vector<Set>& sets) {
  std::vector<Set> out;
  for (const auto& s : sets)
    for (const auto& v : s.views) out.push_back({s.label, s.name, {v}});
  return out;
}

std::string pct(double r) {
  char b[16];
  std::snprintf(b, sizeof b, "%.1f %%", 100.0 * r);
  return b;
}

void report(const ConfusionMatrix& cm, const EvalArgs& a, const std::string& what) {
  if (a.json) {
    nlohmann::json j{{"what", what}, {"rate", cm.rate()}, {"samples", cm.total()}};
    for (const auto& c : cm.classes()) j["class_rates"][c] = cm.classRate(c);
    std::cout << j.dump() << '\n';
  } else {
    std::printf("%s\nrecognition rate: %s (%d samples)\n", what.c_str(), pct(cm.rate()).c_str(), cm.total());
    for (const auto& c : cm.classes()) std::printf("  %-16s %s\n", c.c_str(), pct(cm.classRate(c)).c_str());
    std::printf("\n%s\n", cm.markdown().c_str());
  }
  if (!a.csv.empty()) std::ofstream(a.csv) << cm.csv();
  if (!a.markdown.empty()) std::ofstream(a.markdown) << "# " << what << "\n\nrecognition rate: " << pct(cm.rate()) << "\n\n" << cm.markdown();
}

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string t; std::getline(ss, t, ',');) if (!t.empty()) out.push_back(t);
  return out;
}

// One row of the sweep table: the three distances for one trained model.
std::string sweepRow(TextonClassifier& clf, const std::vector<ResponseSet>& test, const std::string& label) {
  std::string row = "| " + label + " |";
  for (DistanceType d : {DistanceType::Euclidean, DistanceType::Intersection, DistanceType::ChiSquared}) {
    clf.setDistance(d);
    row += " " + pct(evaluate(clf, test).rate()) + " |";
  }
  return row;
}

int runSweep(const EvalArgs& a, const std::vector<ImageSet>& train, const std::vector<ImageSet>& test) {
  const TextonParams base = resolveParams(a.pipeline);
  const bool multi = a.input.pair_tiles || a.input.views;
  std::printf("| pipeline | euclidean | intersection | chi2 |\n|---|---|---|---|\n");
  std::fflush(stdout);
  auto run = [&](TextonParams p, const std::string& label, const std::vector<ResponseSet>* tr = nullptr,
                 const std::vector<ResponseSet>* te = nullptr) {
    const double t0 = nowMs();
    TextonClassifier clf(p);
    std::vector<ResponseSet> trs, tes;
    if (!tr) {
      trs = filterSets(clf, train, a.input);
      tes = filterSets(clf, test, a.input);
      tr = &trs;
      te = &tes;
    }
    if (multi) {
      const auto st = explode(*tr), se = explode(*te);
      if (trainOn(clf, st)) std::printf("%s\n", sweepRow(clf, se, label + ", single view").c_str());
      for (Fusion f : {Fusion::Average, Fusion::Minimum, Fusion::Subtraction}) {
        TextonParams q = p;
        q.fusion = f;
        TextonClassifier m(q);
        if (trainOn(m, *tr)) std::printf("%s\n", sweepRow(m, *te, label + ", 2 views " + toString(f)).c_str());
      }
    } else if (trainOn(clf, *tr)) {
      std::printf("%s\n", sweepRow(clf, *te, label).c_str());
    }
    std::fprintf(stderr, "[done, %.0f ms : %s]\n", nowMs() - t0, label.c_str());
    std::fflush(stdout);
  };
  for (const auto& b : splitList(a.banks)) {
    TextonParams p = base;
    p.bank = bankTypeFromString(b);
    TextonClassifier filt(p);
    const auto tr = filterSets(filt, train, a.input), te = filterSets(filt, test, a.input);
    for (BinMode m : {BinMode::Hard, BinMode::Soft}) {
      p.bins = m;
      run(p, b + ", " + toString(m), &tr, &te);
    }
    if (p.bank == BankType::MR8) {
      p.bins = base.bins;
      p.mr8_abs_edge = false;
      run(p, "mr8 VGG (no abs), " + toString(p.bins));
    }
  }
  // Ablations of the default towards the seed's recipe, one change at a time.
  TextonParams p = base;
  p.weber = false;
  run(p, toString(p.bank) + ", no Weber");
  p = base;
  p.textons_per_class = 10;  // VZ's per-class dictionaries instead of one shared
  for (BinMode m : {BinMode::Hard, BinMode::Soft}) {
    p.bins = m;
    run(p, toString(p.bank) + ", 10 textons per class, " + toString(m));
  }
  p = TextonParams::seedRecipe();
  p.downsample = base.downsample;  // --max-side / --downsample already fix the scale
  run(p, "seed recipe (no normalisation, 100 shared, soft)");
  if (a.lbp) {
    const double t0 = nowMs();
    const auto lt = tileImageSets(train, a.input, base.downsample), le = tileImageSets(test, a.input, base.downsample);
    auto lbpRate = [](const std::vector<ImageSet>& tr, const std::vector<ImageSet>& te) {
      std::vector<TextonSample> s;
      for (const auto& x : tr) s.push_back({x.label, x.views});
      LbpClassifier lbp;
      lbp.train(s);
      ConfusionMatrix cm;
      for (const auto& x : te) cm.add(x.label, lbp.classify(x.views).label);
      return cm.rate();
    };
    if (multi) {
      std::printf("| LBP riu2 r=1,2,3, single view | - | - | %s |\n", pct(lbpRate(explode(lt), explode(le))).c_str());
      std::printf("| LBP riu2 r=1,2,3, 2 views average | - | - | %s |\n", pct(lbpRate(lt, le)).c_str());
    } else {
      std::printf("| LBP riu2 r=1,2,3 | - | - | %s |\n", pct(lbpRate(lt, le)).c_str());
    }
    std::fprintf(stderr, "[done, %.0f ms : lbp]\n", nowMs() - t0);
  }
  return 0;
}

}  // namespace

int runEval(const EvalArgs& a) {
  int failures = 0;
  nlohmann::json tool;
  std::unique_ptr<TextonClassifier> model;
  InputOptions in = a.input;
  if (!a.model.empty()) {
    model = std::make_unique<TextonClassifier>(loadModel(a.model, &tool));
    in = inputFromJson(tool);
  }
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
  if (model) {
    report(evaluate(*model, filterSets(*model, sets, in)), a, "model " + a.model + " on " + a.dir);
    return failures > 0 ? 1 : 0;
  }
  std::vector<ImageSet> train, test;
  if (a.split == "half") splitHalves(sets, train, test);
  else splitAlternate(sets, train, test);
  if (a.sweep) return std::max(runSweep(a, train, test), failures > 0 ? 1 : 0);
  TextonClassifier clf(resolveParams(a.pipeline));
  const double t0 = nowMs();
  const auto tr = filterSets(clf, train, in), te = filterSets(clf, test, in);
  if (!trainOn(clf, tr)) return 1;
  report(evaluate(clf, te), a,
         "split " + a.split + ": " + std::to_string(tr.size()) + " training / " + std::to_string(te.size()) + " test samples");
  std::fprintf(stderr, "[done, %.0f ms]\n", nowMs() - t0);
  return failures > 0 ? 1 : 0;
}

}  // namespace pcl_terrain::texton::app
