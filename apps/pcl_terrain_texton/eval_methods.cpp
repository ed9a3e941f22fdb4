#include "eval_methods.h"

#include <pcl_terrain/texton/lbp.h>
#include <pcl_terrain/texton/textonboost.h>

namespace pcl_terrain::texton::app {
namespace {

// Trains on the tiles of the split's training samples, then classifies the tiles of its test
// samples: train(vector of tiles) -> bool, classify(tile) -> label.
template <typename Tile, typename Train, typename Classify>
SplitOutcome runSplit(const std::vector<std::vector<Tile>>& tiles, const Split& sp, Train train,
                      Classify classify) {
  SplitOutcome o;
  const double t0 = nowMs();
  std::vector<const Tile*> tr;
  for (std::size_t i : sp.train)
    for (const auto& t : tiles[i]) tr.push_back(&t);
  o.train_samples = tr.size();
  o.status = train(tr) ? Status::Ok : Status::Error;
  o.train_ms = nowMs() - t0;
  if (o.status != Status::Ok) return o;
  const double t1 = nowMs();
  for (std::size_t i : sp.test)
    for (const auto& t : tiles[i]) {
      o.cm.add(t.label, classify(t));
      ++o.test_samples;
    }
  o.test_ms = nowMs() - t1;
  return o;
}

class TextonRunner : public MethodRunner {
 public:
  TextonRunner(const TextonSettings& p, const InputOptions& in, const Protocol& pr)
      : settings_(p), clf_(p) {
    for (const auto& s : pr.samples) tiles_.push_back(mapSets(clf_, {s}, in));
  }
  SplitOutcome run(const Split& sp) override {
    TextonClassifier clf(settings_);
    return runSplit(
        tiles_, sp,
        [&](const std::vector<const MapSet*>& train) {
          std::vector<std::vector<FeatureMaps>> views;
          std::vector<std::string> labels;
          for (const MapSet* t : train) {
            views.push_back(t->views);
            labels.push_back(t->label);
          }
          return clf.trainMaps(views, labels);
        },
        [&](const MapSet& t) { return clf.classifyMaps(t.views).label; });
  }
  std::string describe() const override { return "texton " + nlohmann::json(settings_).dump(); }

 private:
  TextonSettings settings_;
  TextonClassifier clf_;  // its maps() prepares the samples (the dictionaries are learnt per split)
  std::vector<std::vector<MapSet>> tiles_;  // per sample: its tiles (or itself)
};

// Rotation-invariant uniform LBP, radii 1-3, chi-squared 1-NN: the classical baseline.
class LbpRunner : public MethodRunner {
 public:
  LbpRunner(const InputOptions& in, double downsample, const Protocol& pr)
      : downsample_(downsample) {
    // Tiles are cut after the shrink, as the texton maps are (--tile is in px after --downsample).
    for (const auto& s : pr.samples) tiles_.push_back(tileImageSets({s}, in, downsample));
  }
  SplitOutcome run(const Split& sp) override {
    LbpClassifier lbp({1, 2, 3}, 1.0);  // the tiles are already shrunk
    return runSplit(
        tiles_, sp,
        [&](const std::vector<const ImageSet*>& train) {
          std::vector<TextonSample> samples;
          for (const ImageSet* t : train) samples.push_back({t->label, t->views});
          return lbp.train(samples);
        },
        [&](const ImageSet& t) { return lbp.classify(t.views).label; });
  }
  std::string describe() const override {
    return "lbp riu2 radii 1,2,3, chi2 1-NN, downsample " + std::to_string(downsample_);
  }

 private:
  double downsample_;
  std::vector<std::vector<ImageSet>> tiles_;
};

// TextonBoost per pixel, a photo labelled by its pixels' vote (several views: their shares summed).
class TextonBoostRunner : public MethodRunner {
 public:
  TextonBoostRunner(const TextonBoostSettings& p, const InputOptions& in, const Protocol& pr)
      : settings_(p) {
    for (const auto& s : pr.samples) tiles_.push_back(tileImageSets({s}, in, 1.0));
  }
  SplitOutcome run(const Split& sp) override {
    TextonBoostClassifier tb(settings_);
    return runSplit(
        tiles_, sp,
        [&](const std::vector<const ImageSet*>& train) {
          std::vector<TextonBoostSample> samples;
          for (const ImageSet* t : train)
            for (const auto& v : t->views) samples.push_back({t->label, v, {}});
          return tb.train(samples);
        },
        [&](const ImageSet& t) { return tb.classify(t.views).label; });
  }
  std::string describe() const override {
    return "textonboost " + nlohmann::json(settings_).dump();
  }

 private:
  TextonBoostSettings settings_;
  std::vector<std::vector<ImageSet>> tiles_;
};

}  // namespace

std::unique_ptr<MethodRunner> makeRunner(const EvalArgs& a, const Protocol& protocol) {
  if (a.method == "textonboost")
    return std::make_unique<TextonBoostRunner>(resolveBoostParams(a.boost), a.input, protocol);
  const TextonSettings p = resolveParams(a.pipeline);
  if (a.method == "lbp") return std::make_unique<LbpRunner>(a.input, p.downsample, protocol);
  return std::make_unique<TextonRunner>(p, a.input, protocol);
}

}  // namespace pcl_terrain::texton::app
