#include <pcl_terrain/texton/texton_features.h>

#include <pcl_terrain/texton/colour_space.h>
#include <pcl_terrain/texton/kmeans.h>
#include <pcl_terrain/texton/preprocess.h>
#include <pcl_terrain/texton/texton_histogram.h>
#include <pcl_terrain/texton/view_fusion.h>
#include <pcl_terrain/texton/vlad.h>

#include <pcl/console/print.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <stdexcept>

namespace pcl_terrain::texton {
namespace {

// Training holds every view's maps in memory (pixels x dims floats per scale): that is what lets
// one filtered photo serve many patches and tiles without filtering it again.

// Interleaves three planes into one response image of 3 values per pixel.
ResponseImage interleave(const GrayImage& a, const GrayImage& b, const GrayImage& c, float wa) {
  ResponseImage r;
  r.width = a.width;
  r.height = a.height;
  r.dims = 3;
  r.data.resize(r.pixels() * 3);
  for (std::size_t p = 0; p < r.pixels(); ++p) {
    r.data[3 * p] = wa * a.data[p];
    r.data[3 * p + 1] = b.data[p];
    r.data[3 * p + 2] = c.data[p];
  }
  return r;
}

// Hard histogram from precomputed nearest textons, L1-normalised, scaled to sum weight.
void appendCounts(const std::vector<int>& nearest, int k, float weight, std::vector<float>& out) {
  std::vector<double> h(k, 0.0);
  for (int t : nearest) h[t] += 1.0;
  const double n = static_cast<double>(nearest.size());
  for (double v : h) out.push_back(static_cast<float>(weight * (v / n)));
}

}  // namespace

FeatureMaps cropMaps(const FeatureMaps& maps, int x0, int y0, int w, int h) {
  FeatureMaps out;
  const int xa = std::clamp(x0, 0, maps.width), ya = std::clamp(y0, 0, maps.height);
  const int xb = std::clamp(x0 + w, xa, maps.width), yb = std::clamp(y0 + h, ya, maps.height);
  out.width = xb - xa;
  out.height = yb - ya;
  out.scales = maps.scales;
  for (std::size_t i = 0; i < maps.texture.size(); ++i) {
    const ResponseImage& r = maps.texture[i];
    const double s = i < maps.scales.size() ? maps.scales[i] : 1.0;
    // At least one pixel of every map, so a small crop still has a texture at every scale.
    const int sx = std::min(static_cast<int>(std::floor(xa / s)), std::max(0, r.width - 1));
    const int sy = std::min(static_cast<int>(std::floor(ya / s)), std::max(0, r.height - 1));
    const int ex = std::max(sx + 1, std::min(r.width, static_cast<int>(std::ceil(xb / s))));
    const int ey = std::max(sy + 1, std::min(r.height, static_cast<int>(std::ceil(yb / s))));
    out.texture.push_back(cropResponses(r, sx, sy, ex - sx, ey - sy));
  }
  if (maps.colour.pixels() > 0)
    out.colour = cropResponses(maps.colour, xa, ya, out.width, out.height);
  return out;
}

TextonFeatures::TextonFeatures(const TextonSettings& params)
    : settings_(params), bank_((params.validate(), params.bank), params.mr8_abs_edge) {}

FeatureMaps TextonFeatures::mapsOfGray(const GrayImage& gray) const {
  FeatureMaps m;
  m.width = gray.width;
  m.height = gray.height;
  m.scales = settings_.scales;
  for (double s : settings_.scales) {
    GrayImage g = s > 1.0 ? downsample(gray, s) : gray;
    if (settings_.normalise_contrast) g = normaliseContrast(g);
    m.texture.push_back(bank_.apply(g, settings_.weber));
  }
  return m;
}

FeatureMaps TextonFeatures::maps(const GrayImage& photo) const {
  if (photo.empty()) return {};
  const GrayImage gray = downsample(photo, settings_.downsample);
  FeatureMaps m = mapsOfGray(gray);
  if (settings_.usesColour()) {
    // A gray photo in a colour model: intensity as the colour space defines it, zero chroma
    // (blurring zero planes changes nothing, so only the intensity is blurred).
    std::vector<GrayImage> planes = convertColour(ColourImage(gray), settings_.colour);
    planes[0] = gaussianBlur(planes[0], settings_.colour_sigma);
    m.colour = interleave(planes[0], planes[1], planes[2],
                          static_cast<float>(settings_.colour_intensity_weight));
  }
  return m;
}

FeatureMaps TextonFeatures::maps(const ColourImage& photo) const {
  if (photo.empty()) return {};
  if (!settings_.usesColour()) return maps(toGray(photo));
  ColourImage small;
  for (int c = 0; c < 3; ++c) small.rgb[c] = downsample(photo.rgb[c], settings_.downsample);
  FeatureMaps m = mapsOfGray(toGray(small));
  std::vector<GrayImage> planes = convertColour(small, settings_.colour);
  for (auto& p : planes) p = gaussianBlur(p, settings_.colour_sigma);
  m.colour = interleave(planes[0], planes[1], planes[2],
                        static_cast<float>(settings_.colour_intensity_weight));
  return m;
}

bool TextonFeatures::learn(const std::vector<const FeatureMaps*>& maps,
                           const std::vector<std::string>& labels) {
  texture_.clear();
  colour_ = TextonDictionary();
  if (maps.empty() || maps.size() != labels.size()) {
    PCL_ERROR("[pcl_terrain::%s::learn] no training maps (or labels and maps differ in count)\n",
              getClassName().c_str());
    return false;
  }
  const std::size_t scales = settings_.scales.size();
  const int dims = bank_.responseCount();
  for (std::size_t i = 0; i < maps.size(); ++i) {
    const FeatureMaps* m = maps[i];
    bool ok = m && !m->empty() && m->texture.size() == scales && !labels[i].empty();
    for (std::size_t s = 0; ok && s < scales; ++s)
      ok = m->texture[s].pixels() > 0 && m->texture[s].dims == dims;
    if (ok && settings_.usesColour()) ok = m->colour.pixels() > 0 && m->colour.dims == 3;
    if (!ok) {
      PCL_ERROR("[pcl_terrain::%s::learn] sample %zu has empty or foreign maps, or no label\n",
                getClassName().c_str(), i);
      return false;
    }
  }
  KMeansSettings km;
  km.max_iterations = settings_.kmeans_iterations;
  km.seed = settings_.seed;
  // Pass 1: sample responses per class (the split matters only for per-class dictionaries); the
  // draws are those of the single-scale pipeline of issue 7, so its dictionaries are unchanged.
  for (std::size_t s = 0; s < scales; ++s) {
    std::map<std::string, std::vector<float>> pool;
    std::mt19937 rng(settings_.seed + static_cast<std::uint32_t>(s));
    for (std::size_t i = 0; i < maps.size(); ++i) {
      const ResponseImage& r = maps[i]->texture[s];
      auto& dst = pool[labels[i]];
      for (int k = 0; k < settings_.samples_per_image; ++k) {
        const std::size_t p = rng() % r.pixels();
        dst.insert(dst.end(), r.pixel(p), r.pixel(p) + dims);
      }
    }
    std::vector<float> centres;
    if (settings_.textons_per_class > 0) {
      km.k = settings_.textons_per_class;
      for (const auto& [label, data] : pool) {
        const std::vector<float> c = kmeans(data, dims, km);
        centres.insert(centres.end(), c.begin(), c.end());
      }
    } else {
      std::vector<float> all;
      for (const auto& [label, data] : pool) all.insert(all.end(), data.begin(), data.end());
      km.k = settings_.textons;
      centres = kmeans(all, dims, km);
    }
    texture_.emplace_back();
    texture_.back().setCentres(std::move(centres), dims);
  }
  if (settings_.usesColour()) {
    // One shared colour dictionary: colour classes overlap (gray asphalt, gray concrete), and a
    // shared vocabulary keeps the histogram comparable across them.
    std::mt19937 rng(settings_.seed + 1000u);
    std::vector<float> pool;
    for (const FeatureMaps* m : maps)
      for (int k = 0; k < settings_.samples_per_image; ++k) {
        const std::size_t p = rng() % m->colour.pixels();
        pool.insert(pool.end(), m->colour.pixel(p), m->colour.pixel(p) + 3);
      }
    km.k = settings_.colour_textons;
    colour_.setCentres(kmeans(pool, 3, km), 3);
  }
  return true;
}

int TextonFeatures::histogramDims() const {
  int n = settings_.usesColour() ? colour_.size() : 0;
  for (const auto& d : texture_) n += d.size();
  return n;
}

int TextonFeatures::featureDims() const {
  int n = histogramDims();
  if (settings_.vlad)
    for (const auto& d : texture_) n += d.size() * d.dims();
  return n;
}

std::vector<float> TextonFeatures::feature(const FeatureMaps& m) const {
  if (!trained() || m.texture.size() != texture_.size()) return {};
  if (settings_.usesColour() && (m.colour.pixels() == 0 || m.colour.dims != 3)) return {};
  std::vector<float> f;
  f.reserve(featureDims());
  std::vector<int> idx;
  std::vector<float> d2;
  if (settings_.usesColour()) {
    colour_.nearest(m.colour, 1, idx, d2);
    appendCounts(idx, colour_.size(), static_cast<float>(settings_.colour_weight), f);
  }
  // Each scale's histogram sums to 1 / scales, so the texture part weighs 1 whatever the scales.
  const float w = 1.0f / static_cast<float>(texture_.size());
  std::vector<std::vector<int>> nearest(texture_.size());
  for (std::size_t s = 0; s < texture_.size(); ++s) {
    const ResponseImage& r = m.texture[s];
    if (r.pixels() == 0 || r.dims != texture_[s].dims()) return {};
    if (settings_.bins == BinMode::Hard) {
      texture_[s].nearest(r, 1, nearest[s], d2);
      appendCounts(nearest[s], texture_[s].size(), w, f);
    } else {
      for (float v : textonHistogram(texture_[s], r, settings_.bins, settings_.soft_neighbours))
        f.push_back(w * v);
      if (settings_.vlad) texture_[s].nearest(r, 1, nearest[s], d2);
    }
  }
  if (settings_.vlad) {
    const float vw =
        1.0f / std::sqrt(static_cast<float>(texture_.size()));  // the VLAD part has unit norm
    for (std::size_t s = 0; s < texture_.size(); ++s)
      for (float v : vladEncode(texture_[s], m.texture[s], nearest[s])) f.push_back(vw * v);
  }
  return f;
}

std::vector<float> TextonFeatures::fuse(const std::vector<std::vector<float>>& views) const {
  if (views.empty()) return {};
  if (views.size() == 1) return views[0];
  const std::size_t dims = static_cast<std::size_t>(featureDims());
  for (const auto& v : views)
    if (v.size() != dims) return {};
  // Block boundaries: colour histogram, one histogram per scale, then the VLAD part.
  std::vector<std::pair<std::size_t, std::size_t>> hist_blocks;
  std::size_t at = 0;
  auto block = [&](int size) {
    hist_blocks.emplace_back(at, at + size);
    at += size;
  };
  if (settings_.usesColour()) block(colour_.size());
  for (const auto& d : texture_) block(d.size());
  std::vector<float> out(dims, 0.0f);
  for (const auto& [b, e] : hist_blocks) {
    std::vector<std::vector<float>> parts;
    double weight = 0.0;
    for (const auto& v : views) {
      parts.emplace_back(v.begin() + b, v.begin() + e);
      for (std::size_t i = b; i < e; ++i) weight += v[i];
    }
    weight /= views.size();  // the block's sum (its weight), restored after fuseViews renormalises
    std::vector<float> fused = fuseViews(parts, settings_.fusion);
    double sum = 0.0;
    for (float x : fused) sum += x;
    for (std::size_t i = 0; i < fused.size(); ++i)
      out[b + i] = sum > 0.0 ? static_cast<float>(fused[i] * weight / sum) : 0.0f;
  }
  for (std::size_t i = at; i < dims; ++i) {
    double s = 0.0;
    for (const auto& v : views) s += v[i];
    out[i] = static_cast<float>(s / views.size());
  }
  return out;
}

void TextonFeatures::setDictionaries(std::vector<TextonDictionary> texture,
                                     TextonDictionary colour) {
  if (texture.size() != settings_.scales.size())
    throw std::invalid_argument("model has " + std::to_string(texture.size()) +
                                " texton dictionaries for " +
                                std::to_string(settings_.scales.size()) + " scales");
  for (const auto& d : texture)
    if (d.size() == 0 || d.dims() != bank_.responseCount())
      throw std::invalid_argument("texton dimension " + std::to_string(d.dims()) +
                                  " does not match the bank's " +
                                  std::to_string(bank_.responseCount()));
  if (settings_.usesColour() != (colour.size() > 0) || (colour.size() > 0 && colour.dims() != 3))
    throw std::invalid_argument("colour textons do not match the settings' colour features");
  texture_ = std::move(texture);
  colour_ = std::move(colour);
}

}  // namespace pcl_terrain::texton
