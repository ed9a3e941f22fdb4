#include <pcl_terrain/texton/texton_classifier.h>

#include <pcl_terrain/texton/histogram_distance.h>
#include <pcl_terrain/texton/kmeans.h>
#include <pcl_terrain/texton/preprocess.h>
#include <pcl_terrain/texton/texton_histogram.h>
#include <pcl_terrain/texton/view_fusion.h>

#include <pcl/console/print.h>

#include <map>
#include <random>
#include <stdexcept>

namespace pcl_terrain::texton {
// Training holds every view's responses in memory (pixels x dims floats): that is what lets one
// filtered photo serve many tiles without filtering it again.

TextonClassifier::TextonClassifier(const TextonParams& params)
    : params_(params), bank_((params.validate(), params.bank), params.mr8_abs_edge) {}

ResponseImage TextonClassifier::responses(const GrayImage& image) const {
  GrayImage img = downsample(image, params_.downsample);
  if (params_.normalise_contrast) img = normaliseContrast(img);
  return bank_.apply(img, params_.weber);
}

bool TextonClassifier::train(const std::vector<TextonSample>& samples) {
  std::vector<std::vector<ResponseImage>> rs(samples.size());
  std::vector<std::string> labels;
  for (std::size_t s = 0; s < samples.size(); ++s) {
    for (const auto& view : samples[s].views) {
      if (view.empty()) {
        PCL_ERROR("[pcl_terrain::%s::train] sample %zu has an empty view\n", getClassName().c_str(), s);
        dictionary_ = TextonDictionary();
        histograms_.clear();
        labels_.clear();
        return false;
      }
      rs[s].push_back(responses(view));
    }
    labels.push_back(samples[s].label);
  }
  return trainResponses(rs, labels);
}

bool TextonClassifier::trainResponses(const std::vector<std::vector<ResponseImage>>& samples,
                                      const std::vector<std::string>& labels) {
  dictionary_ = TextonDictionary();
  histograms_.clear();
  labels_.clear();
  if (samples.empty() || samples.size() != labels.size()) {
    PCL_ERROR("[pcl_terrain::%s::train] no training samples (or labels and samples differ in count)\n",
              getClassName().c_str());
    return false;
  }
  // Pass 1: sample responses per class (the class split matters only for per-class dictionaries).
  std::map<std::string, std::vector<float>> pool;
  std::mt19937 rng(params_.seed);
  const int dims = bank_.responseCount();
  for (std::size_t s = 0; s < samples.size(); ++s) {
    if (samples[s].empty() || labels[s].empty()) {
      PCL_ERROR("[pcl_terrain::%s::train] sample %zu has no view or no label\n", getClassName().c_str(), s);
      return false;
    }
    auto& dst = pool[labels[s]];
    for (const auto& r : samples[s]) {
      if (r.pixels() == 0 || r.dims != dims) {
        PCL_ERROR("[pcl_terrain::%s::train] sample %zu has an empty or foreign view\n", getClassName().c_str(), s);
        return false;
      }
      const std::size_t n = r.pixels();
      for (int i = 0; i < params_.samples_per_image; ++i) {
        const std::size_t p = rng() % n;
        dst.insert(dst.end(), r.pixel(p), r.pixel(p) + dims);
      }
    }
  }
  // k-means: one shared dictionary, or one per class concatenated (sorted class order: std::map).
  std::vector<float> centres;
  KMeansParams km;
  km.max_iterations = params_.kmeans_iterations;
  km.seed = params_.seed;
  if (params_.textons_per_class > 0) {
    km.k = params_.textons_per_class;
    for (const auto& [label, data] : pool) {
      const std::vector<float> c = kmeans(data, dims, km);
      centres.insert(centres.end(), c.begin(), c.end());
    }
  } else {
    std::vector<float> all;
    for (const auto& [label, data] : pool) all.insert(all.end(), data.begin(), data.end());
    km.k = params_.textons;
    centres = kmeans(all, dims, km);
  }
  dictionary_.setCentres(std::move(centres), dims);

  // Pass 2: one fused histogram per sample.
  for (std::size_t s = 0; s < samples.size(); ++s) {
    histograms_.push_back(histogramOfResponses(samples[s]));
    labels_.push_back(labels[s]);
  }
  return true;
}

std::vector<float> TextonClassifier::histogramOfResponses(const std::vector<ResponseImage>& views) const {
  if (dictionary_.size() == 0 || views.empty()) return {};
  std::vector<std::vector<float>> hs;
  for (const auto& r : views) {
    hs.push_back(textonHistogram(dictionary_, r, params_.bins, params_.soft_neighbours));
    if (hs.back().empty()) return {};
  }
  return fuseViews(hs, params_.fusion);
}

std::vector<float> TextonClassifier::histogram(const std::vector<GrayImage>& views) const {
  if (dictionary_.size() == 0 || views.empty()) return {};
  std::vector<ResponseImage> rs;
  for (const auto& v : views) {
    if (v.empty()) return {};
    rs.push_back(responses(v));
  }
  return histogramOfResponses(rs);
}

TextonResult nearestClasses(const std::vector<float>& h, const std::vector<std::vector<float>>& histograms,
                            const std::vector<std::string>& labels, DistanceType distance) {
  TextonResult res;
  if (histograms.empty()) return res;
  std::map<std::string, double> best;
  for (std::size_t i = 0; i < histograms.size(); ++i) {
    const double d = histogramDistance(h, histograms[i], distance);
    auto it = best.find(labels[i]);
    if (it == best.end() || d < it->second) best[labels[i]] = d;
  }
  for (const auto& [label, d] : best) {
    if (d < res.best_distance) {
      res.second_label = res.label;
      res.second_distance = res.best_distance;
      res.label = label;
      res.best_distance = d;
    } else if (d < res.second_distance) {
      res.second_label = label;
      res.second_distance = d;
    }
  }
  res.ok = true;
  return res;
}

TextonResult TextonClassifier::classifyHistogram(const std::vector<float>& h) const {
  TextonResult res;
  if (!trained() || h.size() != static_cast<std::size_t>(dictionary_.size())) {
    PCL_ERROR("[pcl_terrain::%s::classify] not trained or histogram size mismatch\n", getClassName().c_str());
    return res;
  }
  return nearestClasses(h, histograms_, labels_, params_.distance);
}

TextonResult TextonClassifier::classify(const std::vector<GrayImage>& views) const {
  const std::vector<float> h = histogram(views);
  if (h.empty()) {
    PCL_ERROR("[pcl_terrain::%s::classify] no usable view\n", getClassName().c_str());
    return {};
  }
  return classifyHistogram(h);
}

std::vector<int> TextonClassifier::textonMap(const GrayImage& image, int* width, int* height) const {
  const ResponseImage r = responses(image);
  if (width) *width = r.width;
  if (height) *height = r.height;
  return texton::textonMap(dictionary_, r);
}

void TextonClassifier::setModel(std::vector<float> textons, int dims, std::vector<std::vector<float>> histograms,
                                std::vector<std::string> labels) {
  if (dims != bank_.responseCount())
    throw std::invalid_argument("texton dimension " + std::to_string(dims) + " does not match the bank's " +
                                std::to_string(bank_.responseCount()));
  if (histograms.size() != labels.size()) throw std::invalid_argument("histogram and label counts differ");
  const std::size_t k = dims > 0 ? textons.size() / dims : 0;
  if (k == 0 || textons.size() % dims != 0) throw std::invalid_argument("texton array size is not k * dims");
  for (const auto& h : histograms)
    if (h.size() != k) throw std::invalid_argument("a training histogram does not have one bin per texton");
  dictionary_.setCentres(std::move(textons), dims);
  histograms_ = std::move(histograms);
  labels_ = std::move(labels);
}

}  // namespace pcl_terrain::texton
