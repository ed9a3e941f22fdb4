#include <pcl_terrain/texton/feature_classifier.h>

#include <algorithm>
#include <map>
#include <stdexcept>

namespace pcl_terrain::texton {

TextonResult resultFromClassDistances(const std::vector<std::string>& classes,
                                      const std::vector<double>& distances) {
  TextonResult res;
  if (classes.empty() || classes.size() != distances.size()) return res;
  for (std::size_t i = 0; i < classes.size(); ++i) {
    const double d = distances[i];
    if (d < res.best_distance || res.label.empty()) {
      res.second_label = res.label;
      res.second_distance = res.best_distance;
      res.label = classes[i];
      res.best_distance = d;
    } else if (d < res.second_distance || res.second_label.empty()) {
      res.second_label = classes[i];
      res.second_distance = d;
    }
  }
  res.status = Status::Ok;
  return res;
}

TextonResult nearestClasses(const std::vector<float>& h,
                            const std::vector<std::vector<float>>& histograms,
                            const std::vector<std::string>& labels, DistanceType distance) {
  if (histograms.empty()) return {};
  std::map<std::string, double> best;  // sorted class order
  for (std::size_t i = 0; i < histograms.size(); ++i) {
    const double d = histogramDistance(h, histograms[i], distance);
    auto it = best.find(labels[i]);
    if (it == best.end() || d < it->second) best[labels[i]] = d;
  }
  std::vector<std::string> classes;
  std::vector<double> dists;
  for (const auto& [label, d] : best) {
    classes.push_back(label);
    dists.push_back(d);
  }
  return resultFromClassDistances(classes, dists);
}

bool FeatureClassifier::train(const std::vector<std::vector<float>>& features,
                              const std::vector<std::string>& labels, int histogram_dims,
                              const FeatureClassifierSettings& settings) {
  settings_ = settings;
  classes_.clear();
  references_.clear();
  reference_labels_.clear();
  svm_ = LinearSvm();
  if (features.empty() || features.size() != labels.size()) return false;
  const std::size_t dims = features[0].size();
  if (dims == 0 || histogram_dims < 0 || static_cast<std::size_t>(histogram_dims) > dims)
    return false;
  if (settings.type != ClassifierType::Svm && static_cast<std::size_t>(histogram_dims) != dims)
    return false;
  for (const auto& f : features)
    if (f.size() != dims) return false;
  std::vector<std::string> classes(labels.begin(), labels.end());
  std::sort(classes.begin(), classes.end());
  classes.erase(std::unique(classes.begin(), classes.end()), classes.end());
  feature_dims_ = static_cast<int>(dims);
  histogram_dims_ = histogram_dims;
  auto classIndex = [&](const std::string& l) {
    return static_cast<int>(std::lower_bound(classes.begin(), classes.end(), l) - classes.begin());
  };
  switch (settings.type) {
    case ClassifierType::NearestNeighbour:
      references_ = features;
      reference_labels_ = labels;
      break;
    case ClassifierType::NearestClassMean: {
      std::vector<std::vector<double>> sum(classes.size(), std::vector<double>(dims, 0.0));
      std::vector<int> count(classes.size(), 0);
      for (std::size_t i = 0; i < features.size(); ++i) {
        const int c = classIndex(labels[i]);
        ++count[c];
        for (std::size_t k = 0; k < dims; ++k) sum[c][k] += features[i][k];
      }
      for (std::size_t c = 0; c < classes.size(); ++c) {
        std::vector<float> m(dims);
        for (std::size_t k = 0; k < dims; ++k) m[k] = static_cast<float>(sum[c][k] / count[c]);
        references_.push_back(std::move(m));
        reference_labels_.push_back(classes[c]);
      }
      break;
    }
    case ClassifierType::Svm: {
      std::vector<std::vector<float>> x;
      std::vector<int> y;
      for (std::size_t i = 0; i < features.size(); ++i) {
        x.push_back(embed(features[i]));
        y.push_back(classIndex(labels[i]));
      }
      if (!svm_.train(x, y, static_cast<int>(classes.size()), settings.svm)) return false;
      break;
    }
  }
  classes_ = std::move(classes);
  return true;
}

std::vector<float> FeatureClassifier::embed(const std::vector<float>& f) const {
  std::vector<float> out;
  out.reserve(static_cast<std::size_t>(histogram_dims_) * (2 * kKernelMapOrder + 1) + f.size() -
              histogram_dims_);
  appendKernelMap(f.data(), histogram_dims_, settings_.kernel, out);
  out.insert(out.end(), f.begin() + histogram_dims_, f.end());
  return out;
}

std::vector<double> FeatureClassifier::classDistances(const std::vector<float>& f) const {
  if (!trained() || f.size() != static_cast<std::size_t>(feature_dims_)) return {};
  if (settings_.type == ClassifierType::Svm) {
    std::vector<double> s = svm_.scores(embed(f));
    for (double& v : s) v = -v;
    return s;
  }
  std::vector<double> best(classes_.size(), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < references_.size(); ++i) {
    const auto c =
        std::lower_bound(classes_.begin(), classes_.end(), reference_labels_[i]) - classes_.begin();
    best[c] = std::min(best[c], histogramDistance(f, references_[i], settings_.distance));
  }
  return best;
}

TextonResult FeatureClassifier::classify(const std::vector<float>& f) const {
  return resultFromClassDistances(classes_, classDistances(f));
}

void FeatureClassifier::setModel(const FeatureClassifierSettings& settings, int feature_dims,
                                 int histogram_dims, std::vector<std::string> classes,
                                 std::vector<std::vector<float>> references,
                                 std::vector<std::string> reference_labels,
                                 std::vector<std::vector<float>> svm_weights) {
  if (classes.empty() || !std::is_sorted(classes.begin(), classes.end()))
    throw std::invalid_argument("classifier classes are empty or not sorted");
  if (feature_dims < 1 || histogram_dims < 0 || histogram_dims > feature_dims)
    throw std::invalid_argument("classifier feature sizes are inconsistent");
  if (references.size() != reference_labels.size())
    throw std::invalid_argument("reference and label counts differ");
  for (std::size_t i = 0; i < references.size(); ++i) {
    if (references[i].size() != static_cast<std::size_t>(feature_dims))
      throw std::invalid_argument("a reference feature does not have " +
                                  std::to_string(feature_dims) + " entries");
    if (!std::binary_search(classes.begin(), classes.end(), reference_labels[i]))
      throw std::invalid_argument("reference label '" + reference_labels[i] + "' is not a class");
  }
  settings_ = settings;
  feature_dims_ = feature_dims;
  histogram_dims_ = histogram_dims;
  svm_ = LinearSvm();
  if (settings.type == ClassifierType::Svm) {
    const std::size_t embedded =
        static_cast<std::size_t>(histogram_dims) * (2 * kKernelMapOrder + 1) +
        (feature_dims - histogram_dims) + 1;
    if (svm_weights.size() != classes.size())
      throw std::invalid_argument("one SVM per class expected");
    for (const auto& w : svm_weights)
      if (w.size() != embedded)
        throw std::invalid_argument("SVM weight vector has the wrong length");
    svm_.setWeights(std::move(svm_weights));
  } else if (references.empty()) {
    throw std::invalid_argument("nn/ncm model without reference features");
  }
  classes_ = std::move(classes);
  references_ = std::move(references);
  reference_labels_ = std::move(reference_labels);
}

}  // namespace pcl_terrain::texton
