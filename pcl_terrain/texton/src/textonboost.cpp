#include <pcl_terrain/texton/textonboost.h>

#include <pcl_terrain/texton/kmeans.h>
#include <pcl_terrain/texton/preprocess.h>
#include <pcl_terrain/texton/texton_histogram.h>
#include <pcl_terrain/texton/winn_bank.h>

#include <pcl/console/print.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>

namespace pcl_terrain::texton {
namespace {

// Grid of pixel positions stride apart, offset by half a stride so that the grid is centred.
std::vector<std::pair<int, int>> grid(int w, int h, int stride) {
  std::vector<std::pair<int, int>> g;
  for (int y = std::min(stride / 2, h - 1); y < h; y += stride)
    for (int x = std::min(stride / 2, w - 1); x < w; x += stride) g.push_back({x, y});
  return g;
}

// Nearest-neighbour resampling of a label map to w x h.
std::vector<int> resampleLabels(const LabelMap& m, int w, int h) {
  std::vector<int> out(static_cast<std::size_t>(w) * h, -1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int sx = std::min(m.width - 1, static_cast<int>((x + 0.5) * m.width / w));
      const int sy = std::min(m.height - 1, static_cast<int>((y + 0.5) * m.height / h));
      out[static_cast<std::size_t>(y) * w + x] =
          m.index[static_cast<std::size_t>(sy) * m.width + sx];
    }
  return out;
}

}  // namespace

TextonBoostClassifier::TextonBoostClassifier(const TextonBoostSettings& params)
    : settings_(params) {
  settings_.validate();
}

ColourImage TextonBoostClassifier::workingSize(const ColourImage& photo) const {
  const int longest = std::max(photo.width(), photo.height());
  if (longest <= settings_.max_side) return photo;
  const double f = static_cast<double>(longest) / settings_.max_side;
  ColourImage out;
  for (int c = 0; c < 3; ++c) out.rgb[c] = downsample(photo.rgb[c], f);
  return out;
}

ResponseImage TextonBoostClassifier::whitened(const ColourImage& small) const {
  ResponseImage r = winnResponses(small);
  for (std::size_t p = 0; p < r.pixels(); ++p)
    for (int d = 0; d < r.dims; ++d) {
      float& v = r.data[p * r.dims + d];
      v = (v - mean_[d]) * scale_[d];
    }
  return r;
}

bool TextonBoostClassifier::train(const std::vector<TextonBoostSample>& samples) {
  const auto t0 = std::chrono::steady_clock::now();
  learners_.clear();
  classes_.clear();
  if (samples.empty()) {
    PCL_ERROR("[pcl_terrain::%s::train] no training samples\n", getClassName().c_str());
    return false;
  }
  // Classes: every whole-photo label and every name used in a label map.
  std::vector<std::string> classes;
  for (std::size_t s = 0; s < samples.size(); ++s) {
    const auto& smp = samples[s];
    if (smp.image.empty()) {
      PCL_ERROR("[pcl_terrain::%s::train] sample %zu has an empty photo\n", getClassName().c_str(),
                s);
      return false;
    }
    if (smp.pixels.index.empty()) {
      if (smp.label.empty()) {
        PCL_ERROR("[pcl_terrain::%s::train] sample %zu has neither a label nor a label map\n",
                  getClassName().c_str(), s);
        return false;
      }
      classes.push_back(smp.label);
    } else {
      if (smp.pixels.width != smp.image.width() || smp.pixels.height != smp.image.height() ||
          smp.pixels.index.size() !=
              static_cast<std::size_t>(smp.pixels.width) * smp.pixels.height) {
        PCL_ERROR("[pcl_terrain::%s::train] sample %zu: label map size differs from the photo's\n",
                  getClassName().c_str(), s);
        return false;
      }
      classes.insert(classes.end(), smp.pixels.names.begin(), smp.pixels.names.end());
    }
  }
  std::sort(classes.begin(), classes.end());
  classes.erase(std::unique(classes.begin(), classes.end()), classes.end());
  classes.erase(std::remove(classes.begin(), classes.end(), std::string()), classes.end());
  if (classes.size() < 2) {
    PCL_ERROR("[pcl_terrain::%s::train] need at least two classes\n", getClassName().c_str());
    return false;
  }

  // 1. Responses at the working size; whitening statistics and k-means from sampled pixels.
  std::vector<ResponseImage> responses;
  for (const auto& smp : samples) responses.push_back(winnResponses(workingSize(smp.image)));
  std::mt19937 rng(settings_.seed);
  std::vector<float> pool;
  for (const auto& r : responses)
    for (int k = 0; k < settings_.samples_per_image; ++k) {
      const std::size_t p = rng() % r.pixels();
      pool.insert(pool.end(), r.pixel(p), r.pixel(p) + kWinnDims);
    }
  const std::size_t n_pool = pool.size() / kWinnDims;
  std::vector<double> m(kWinnDims, 0.0), v(kWinnDims, 0.0);
  for (std::size_t i = 0; i < n_pool; ++i)
    for (int d = 0; d < kWinnDims; ++d) m[d] += pool[i * kWinnDims + d] / n_pool;
  for (std::size_t i = 0; i < n_pool; ++i)
    for (int d = 0; d < kWinnDims; ++d)
      v[d] += (pool[i * kWinnDims + d] - m[d]) * (pool[i * kWinnDims + d] - m[d]) / n_pool;
  mean_.assign(kWinnDims, 0.0f);
  scale_.assign(kWinnDims, 1.0f);
  for (int d = 0; d < kWinnDims; ++d) {
    // Whitening per dimension: the a, b planes vary ten times less than L and would otherwise
    // hardly count in the k-means distances.
    mean_[d] = static_cast<float>(m[d]);
    scale_[d] = v[d] > 1e-12 ? static_cast<float>(1.0 / std::sqrt(v[d])) : 1.0f;
  }
  for (std::size_t i = 0; i < n_pool; ++i)
    for (int d = 0; d < kWinnDims; ++d)
      pool[i * kWinnDims + d] = (pool[i * kWinnDims + d] - mean_[d]) * scale_[d];
  KMeansSettings km;
  km.k = settings_.textons;
  km.max_iterations = settings_.kmeans_iterations;
  km.seed = settings_.seed;
  dictionary_.setCentres(kmeans(pool, kWinnDims, km), kWinnDims);
  const int textons = dictionary_.size();

  // 2. A pool of random texture-layout features and their quantised values at the training pixels.
  std::vector<TextureLayoutFeature> pool_features;
  std::mt19937 frng(settings_.seed + 1u);
  for (int f = 0; f < settings_.pool; ++f)
    pool_features.push_back(randomFeature(textons, settings_.box, frng));
  std::vector<int> labels;                           // class of each training pixel
  std::vector<std::vector<std::uint8_t>> per_image;  // per image: pool x its pixels
  std::vector<std::size_t> image_pixels;
  for (std::size_t s = 0; s < samples.size(); ++s) {
    ResponseImage& r = responses[s];
    for (std::size_t p = 0; p < r.pixels(); ++p)
      for (int d = 0; d < kWinnDims; ++d)
        r.data[p * kWinnDims + d] = (r.data[p * kWinnDims + d] - mean_[d]) * scale_[d];
    const std::vector<int> map = texton::textonMap(dictionary_, r);
    const TextonIntegral integral(map, r.width, r.height, textons);
    std::vector<int> pixel_class;
    if (!samples[s].pixels.index.empty()) {
      const LabelMap& lm = samples[s].pixels;
      const std::vector<int> idx = resampleLabels(lm, r.width, r.height);
      for (int i : idx) {
        if (i < 0 || i >= static_cast<int>(lm.names.size()) || lm.names[i].empty())
          pixel_class.push_back(-1);
        else
          pixel_class.push_back(static_cast<int>(
              std::lower_bound(classes.begin(), classes.end(), lm.names[i]) - classes.begin()));
      }
    }
    const int whole =
        samples[s].pixels.index.empty()
            ? static_cast<int>(std::lower_bound(classes.begin(), classes.end(), samples[s].label) -
                               classes.begin())
            : -1;
    std::vector<std::pair<int, int>> pts;
    for (const auto& [x, y] : grid(r.width, r.height, settings_.train_stride)) {
      const int c = whole >= 0 ? whole : pixel_class[static_cast<std::size_t>(y) * r.width + x];
      if (c < 0) continue;
      pts.push_back({x, y});
      labels.push_back(c);
    }
    std::vector<std::uint8_t> vals(pool_features.size() * pts.size());
    for (std::size_t f = 0; f < pool_features.size(); ++f)
      for (std::size_t i = 0; i < pts.size(); ++i)
        vals[f * pts.size() + i] = static_cast<std::uint8_t>(quantiseShare(
            integral.value(pool_features[f], pts[i].first, pts[i].second), settings_.levels));
    per_image.push_back(std::move(vals));
    image_pixels.push_back(pts.size());
    r = ResponseImage();  // the responses are no longer needed
  }
  // Feature-major over all training pixels, as trainJointBoost wants it.
  const std::size_t n = labels.size();
  std::vector<std::uint8_t> values(pool_features.size() * n);
  std::size_t at = 0;
  for (std::size_t s = 0; s < per_image.size(); ++s) {
    for (std::size_t f = 0; f < pool_features.size(); ++f)
      std::copy_n(per_image[s].data() + f * image_pixels[s], image_pixels[s],
                  values.data() + f * n + at);
    at += image_pixels[s];
    per_image[s].clear();
    per_image[s].shrink_to_fit();
  }

  // 3. JointBoost; keep only the features that the learners use.
  JointBoostSettings jb;
  jb.rounds = settings_.rounds;
  jb.candidates = settings_.candidates;
  jb.seed = settings_.seed + 2u;
  std::vector<WeakLearner> learners =
      trainJointBoost(values, static_cast<int>(pool_features.size()), settings_.levels, labels,
                      static_cast<int>(classes.size()), jb);
  if (learners.empty()) {
    PCL_ERROR("[pcl_terrain::%s::train] boosting failed (%zu training pixels)\n",
              getClassName().c_str(), n);
    return false;
  }
  std::map<int, int> used;
  features_.clear();
  for (auto& h : learners) {
    auto it = used.find(h.feature);
    if (it == used.end()) {
      it = used.emplace(h.feature, static_cast<int>(features_.size())).first;
      features_.push_back(pool_features[h.feature]);
    }
    h.feature = it->second;
  }
  learners_ = std::move(learners);
  classes_ = std::move(classes);
  training_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return true;
}

std::vector<int> TextonBoostClassifier::textonMap(const ColourImage& photo, int* width,
                                                  int* height) const {
  if (!trained() || photo.empty()) return {};
  const ResponseImage r = whitened(workingSize(photo));
  if (width) *width = r.width;
  if (height) *height = r.height;
  return texton::textonMap(dictionary_, r);
}

PixelLabels TextonBoostClassifier::labelPixels(const ColourImage& photo) const {
  PixelLabels out;
  int w = 0, h = 0;
  const std::vector<int> map = textonMap(photo, &w, &h);
  if (map.empty()) return out;
  const TextonIntegral integral(map, w, h, dictionary_.size());
  const int classes = static_cast<int>(classes_.size());
  out.width = w;
  out.height = h;
  out.classes = classes_;
  out.shares.assign(classes, 0.0);
  out.label.assign(static_cast<std::size_t>(w) * h, 0);
  // Classified grid: stride s; every pixel takes the label of the grid pixel of its cell.
  const int s = settings_.test_stride;
  const int gw = (w + s - 1) / s, gh = (h + s - 1) / s;
  std::vector<int> cell(static_cast<std::size_t>(gw) * gh, 0);
  std::vector<double> H(classes);
  for (int gy = 0; gy < gh; ++gy)
    for (int gx = 0; gx < gw; ++gx) {
      const int x = std::min(gx * s + s / 2, w - 1), y = std::min(gy * s + s / 2, h - 1);
      std::fill(H.begin(), H.end(), 0.0);
      for (const auto& l : learners_) {
        const int q = quantiseShare(integral.value(features_[l.feature], x, y), settings_.levels);
        for (int c = 0; c < classes; ++c) H[c] += l.vote(c, q);
      }
      const int best = static_cast<int>(std::max_element(H.begin(), H.end()) - H.begin());
      cell[static_cast<std::size_t>(gy) * gw + gx] = best;
      out.shares[best] += 1.0;
    }
  for (double& v : out.shares) v /= static_cast<double>(cell.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      out.label[static_cast<std::size_t>(y) * w + x] =
          cell[static_cast<std::size_t>(y / s) * gw + x / s];
  return out;
}

TextonResult TextonBoostClassifier::classify(const ColourImage& photo) const {
  return classify(std::vector<ColourImage>{photo});
}

TextonResult TextonBoostClassifier::classify(const std::vector<ColourImage>& views) const {
  std::vector<double> sum(classes_.size(), 0.0);
  for (const auto& v : views) {
    const PixelLabels p = labelPixels(v);
    if (p.label.empty()) {
      PCL_ERROR("[pcl_terrain::%s::classify] not trained or empty photo\n", getClassName().c_str());
      return {};
    }
    for (std::size_t c = 0; c < sum.size(); ++c) sum[c] += p.shares[c];
  }
  if (views.empty()) return {};
  std::vector<double> d;
  for (double share : sum) d.push_back(1.0 - share / static_cast<double>(views.size()));
  return resultFromClassDistances(classes_, d);
}

void TextonBoostClassifier::setModel(std::vector<std::string> classes, std::vector<float> mean,
                                     std::vector<float> scale, TextonDictionary dictionary,
                                     std::vector<TextureLayoutFeature> features,
                                     std::vector<WeakLearner> learners) {
  if (classes.size() < 2 || !std::is_sorted(classes.begin(), classes.end()))
    throw std::invalid_argument("textonboost classes: need two or more, sorted");
  if (mean.size() != kWinnDims || scale.size() != kWinnDims)
    throw std::invalid_argument("whitening needs 17 values");
  if (dictionary.dims() != kWinnDims || dictionary.size() < 1)
    throw std::invalid_argument("textons are not 17-D");
  if (learners.empty()) throw std::invalid_argument("no weak learners");
  for (const auto& f : features)
    if (f.texton < 0 || f.texton >= dictionary.size() || f.x1 <= f.x0 || f.y1 <= f.y0)
      throw std::invalid_argument("texture-layout feature out of range");
  for (const auto& l : learners)
    if (l.feature < 0 || l.feature >= static_cast<int>(features.size()) ||
        l.shared.size() != classes.size() || l.k.size() != classes.size() || l.threshold < 0 ||
        l.threshold >= settings_.levels)
      throw std::invalid_argument("weak learner does not fit the classes, features or levels");
  classes_ = std::move(classes);
  mean_ = std::move(mean);
  scale_ = std::move(scale);
  dictionary_ = std::move(dictionary);
  features_ = std::move(features);
  learners_ = std::move(learners);
}

}  // namespace pcl_terrain::texton
