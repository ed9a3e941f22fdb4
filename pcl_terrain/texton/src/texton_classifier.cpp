#include <pcl_terrain/texton/texton_classifier.h>

#include <pcl_terrain/texton/texton_histogram.h>

#include <pcl/console/print.h>

#include <algorithm>
#include <random>
#include <stdexcept>

namespace pcl_terrain::texton {

std::vector<std::pair<int, int>> tileGrid(int w, int h, int tile, int stride) {
  std::vector<std::pair<int, int>> out;
  if (w <= 0 || h <= 0 || tile <= 0 || stride <= 0) return out;
  const int tw = std::min(tile, w), th = std::min(tile, h);
  for (int y = 0; y + th <= h; y += stride)
    for (int x = 0; x + tw <= w; x += stride) out.push_back({x, y});
  return out;
}

TextonClassifier::TextonClassifier(const TextonSettings& params)
    : settings_(params), features_(params) {}

FeatureClassifierSettings classifierSettings(const TextonSettings& params) {
  FeatureClassifierSettings s;
  s.type = params.classifier;
  s.distance = params.distance;
  s.kernel = params.svm_kernel;
  s.svm.c = params.svm_c;
  s.svm.seed = params.seed;
  return s;
}

void TextonClassifier::setDistance(DistanceType d) {
  settings_.distance = d;
  classifier_.setDistance(d);
}

const TextonDictionary& TextonClassifier::dictionary() const {
  static const TextonDictionary empty;
  return features_.textureDictionaries().empty() ? empty : features_.textureDictionaries()[0];
}

bool TextonClassifier::train(const std::vector<TextonSample>& samples) {
  std::vector<std::vector<FeatureMaps>> maps(samples.size());
  std::vector<std::string> labels;
  for (std::size_t s = 0; s < samples.size(); ++s) {
    for (const auto& view : samples[s].views) {
      if (view.empty()) {
        PCL_ERROR("[pcl_terrain::%s::train] sample %zu has an empty view\n", getClassName().c_str(),
                  s);
        classifier_ = FeatureClassifier();
        return false;
      }
      maps[s].push_back(features_.maps(view));
    }
    labels.push_back(samples[s].label);
  }
  return trainMaps(maps, labels);
}

bool TextonClassifier::trainMaps(const std::vector<std::vector<FeatureMaps>>& samples,
                                 const std::vector<std::string>& labels) {
  classifier_ = FeatureClassifier();
  if (samples.empty() || samples.size() != labels.size()) {
    PCL_ERROR(
        "[pcl_terrain::%s::train] no training samples (or labels and samples differ in count)\n",
        getClassName().c_str());
    return false;
  }
  std::vector<const FeatureMaps*> all;
  std::vector<std::string> all_labels;
  for (std::size_t s = 0; s < samples.size(); ++s) {
    if (samples[s].empty()) {
      PCL_ERROR("[pcl_terrain::%s::train] sample %zu has no view\n", getClassName().c_str(), s);
      return false;
    }
    for (const auto& m : samples[s]) {
      all.push_back(&m);
      all_labels.push_back(labels[s]);
    }
  }
  if (!features_.learn(all, all_labels)) return false;

  // One feature per sample, or random patches of each single-view sample.
  std::vector<std::vector<float>> x;
  std::vector<std::string> y;
  std::mt19937 rng(settings_.seed + 2000u);
  for (std::size_t s = 0; s < samples.size(); ++s) {
    const auto& views = samples[s];
    if (settings_.patch > 0 && views.size() == 1) {
      const FeatureMaps& m = views[0];
      const int pw = std::min(settings_.patch, m.width), ph = std::min(settings_.patch, m.height);
      for (int k = 0; k < settings_.patches_per_image; ++k) {
        const int px = static_cast<int>(rng() % static_cast<unsigned>(m.width - pw + 1));
        const int py = static_cast<int>(rng() % static_cast<unsigned>(m.height - ph + 1));
        x.push_back(features_.feature(cropMaps(m, px, py, pw, ph)));
        y.push_back(labels[s]);
      }
      continue;
    }
    x.push_back(featureOfMaps(views));
    y.push_back(labels[s]);
  }
  for (const auto& f : x)
    if (f.empty()) {
      PCL_ERROR("[pcl_terrain::%s::train] a training sample has no feature\n",
                getClassName().c_str());
      return false;
    }
  if (!classifier_.train(x, y, features_.histogramDims(), classifierSettings(settings_))) {
    PCL_ERROR("[pcl_terrain::%s::train] the %s classifier could not be trained\n",
              getClassName().c_str(), toString(settings_.classifier));
    return false;
  }
  return true;
}

std::vector<float> TextonClassifier::featureOfMaps(const std::vector<FeatureMaps>& views) const {
  if (!features_.trained() || views.empty()) return {};
  std::vector<std::vector<float>> fs;
  for (const auto& m : views) {
    fs.push_back(features_.feature(m));
    if (fs.back().empty()) return {};
  }
  return features_.fuse(fs);
}

std::vector<float> TextonClassifier::feature(const std::vector<ColourImage>& views) const {
  if (!features_.trained() || views.empty()) return {};
  std::vector<FeatureMaps> ms;
  for (const auto& v : views) {
    if (v.empty()) return {};
    ms.push_back(features_.maps(v));
  }
  return featureOfMaps(ms);
}

TextonResult TextonClassifier::classifyFeature(const std::vector<float>& f) const {
  if (!trained() || f.size() != static_cast<std::size_t>(classifier_.featureDims())) {
    PCL_ERROR("[pcl_terrain::%s::classify] not trained or feature size mismatch\n",
              getClassName().c_str());
    return {};
  }
  return classifier_.classify(f);
}

TextonResult TextonClassifier::classifyMaps(const std::vector<FeatureMaps>& views) const {
  if (views.empty() || views[0].empty()) {
    PCL_ERROR("[pcl_terrain::%s::classify] no usable view\n", getClassName().c_str());
    return {};
  }
  if (settings_.patch <= 0 || views.size() > 1) return classifyFeature(featureOfMaps(views));
  // Tile vote: the class with the smallest summed class distance over the tiles (for the SVM the
  // largest summed decision value); reported distances are means over the tiles.
  const FeatureMaps& m = views[0];
  const auto grid = tileGrid(m.width, m.height, settings_.patch, std::max(1, settings_.patch / 2));
  std::vector<double> sum;
  for (const auto& [x, y] : grid) {
    const std::vector<double> d = classifier_.classDistances(
        features_.feature(cropMaps(m, x, y, settings_.patch, settings_.patch)));
    if (d.empty()) return {};
    if (sum.empty()) sum.assign(d.size(), 0.0);
    for (std::size_t c = 0; c < d.size(); ++c) sum[c] += d[c] / grid.size();
  }
  return resultFromClassDistances(classifier_.classes(), sum);
}

TextonResult TextonClassifier::classify(const std::vector<ColourImage>& views) const {
  std::vector<FeatureMaps> ms;
  for (const auto& v : views) {
    if (v.empty()) {
      PCL_ERROR("[pcl_terrain::%s::classify] empty view\n", getClassName().c_str());
      return {};
    }
    ms.push_back(features_.maps(v));
  }
  return classifyMaps(ms);
}

std::vector<int> TextonClassifier::textonMap(const ColourImage& photo, int* width,
                                             int* height) const {
  const FeatureMaps m = features_.maps(photo);
  if (m.empty() || !features_.trained()) return {};
  if (width) *width = m.texture[0].width;
  if (height) *height = m.texture[0].height;
  return texton::textonMap(dictionary(), m.texture[0]);
}

void TextonClassifier::setModel(std::vector<TextonDictionary> texture, TextonDictionary colour,
                                FeatureClassifier classifier) {
  TextonFeatures f(settings_);
  f.setDictionaries(std::move(texture), std::move(colour));
  if (classifier.featureDims() != f.featureDims() ||
      classifier.histogramDims() != f.histogramDims())
    throw std::invalid_argument(
        "classifier expects features of " + std::to_string(classifier.featureDims()) +
        " values, the dictionaries give " + std::to_string(f.featureDims()));
  features_ = std::move(f);
  classifier_ = std::move(classifier);
}

}  // namespace pcl_terrain::texton
