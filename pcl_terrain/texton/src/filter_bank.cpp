#include <pcl_terrain/texton/filter_bank.h>

#include <pcl_terrain/texton/fft_correlation.h>
#include "spectral_pairs.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>

namespace pcl_terrain::texton {
namespace {

constexpr int kOrientations = 6;  // theta = k pi / 6, k = 0..5

// Oriented edges then bars for each scale: index = scale * 12 + {0..5 edges, 6..11 bars}.
void addOriented(std::vector<Kernel>& out, int support, const std::vector<double>& sigmas) {
  for (double s : sigmas) {
    for (int o = 0; o < kOrientations; ++o)
      out.push_back(orientedKernel(support, s, 1, M_PI * o / kOrientations));
    for (int o = 0; o < kOrientations; ++o)
      out.push_back(orientedKernel(support, s, 2, M_PI * o / kOrientations));
  }
}

std::vector<Kernel> makeBank(BankType type) {
  std::vector<Kernel> k;
  const double r2 = std::sqrt(2.0);
  switch (type) {
    case BankType::Seed15:
      // The seed names only "a 19x19 filter bank" with 15 responses. This is the RFS/LM design
      // shrunk to fit 19 px: the one scale whose 3-sigma elongated axis (3 * 3 sigma = 9 px) fits
      // the half-support, plus three isotropic blob/smoothing filters.
      addOriented(k, 19, {1.0});
      k.push_back(gaussianKernel(19, 2.0));
      k.push_back(logKernel(19, 1.0));
      k.push_back(logKernel(19, 2.0));
      break;
    case BankType::LM:
      addOriented(k, 49, {r2, 2.0, 2.0 * r2});
      for (double s : {r2, 2.0, 2.0 * r2, 4.0}) {
        k.push_back(logKernel(49, s));
        k.push_back(logKernel(49, 3.0 * s));
      }
      for (double s : {r2, 2.0, 2.0 * r2, 4.0}) k.push_back(gaussianKernel(49, s));
      break;
    case BankType::Schmid: {
      const double st[13][2] = {{2, 1}, {4, 1}, {4, 2},  {6, 1},  {6, 2},  {6, 3}, {8, 1},
                                {8, 2}, {8, 3}, {10, 1}, {10, 2}, {10, 3}, {10, 4}};
      for (const auto& p : st) k.push_back(schmidKernel(49, p[0], p[1]));
      break;
    }
    case BankType::MR8:
      addOriented(k, 49, {1.0, 2.0, 4.0});
      k.push_back(gaussianKernel(49, 10.0));
      k.push_back(logKernel(49, 10.0));
      break;
  }
  return k;
}

// weberNormalise's factor log(1 + L / 0.03) / L (L = |f|, d values) in float, for the fast path:
// the double version's log1p per pixel was a tenth of MR8's filter time. 1 for L = 0 (and NaN).
// Differs from the double formula by float rounding only (about 1e-6 relative).
float weberScaleFloat(const float* f, int d) {
  float l2 = 0.0f;
  for (int i = 0; i < d; ++i) l2 += f[i] * f[i];
  if (!(l2 > 0.0f)) return 1.0f;
  if (l2 < 1e30f) {
    // log(1 + u) rather than log1p: glibc's float log1p is several times slower than its log,
    // and the absolute error of log(1 + u) in float (about 6e-8) is what matters here.
    const float L = std::sqrt(l2);
    return std::log(1.0f + L / 0.03f) / L;
  }
  double dl2 = 0.0;  // a float square sum could overflow: the double formula
  for (int i = 0; i < d; ++i) dl2 += static_cast<double>(f[i]) * f[i];
  const double L = std::sqrt(dl2);
  return static_cast<float>(std::log1p(L / 0.03) / L);
}

}  // namespace

// Most recently used first; a miss costs one forward transform per kernel pair, i.e. what
// FftCorrelator pays for every image, so alternating between many sizes is no slower than before.
struct FilterBank::SpectrumCache {
  std::mutex mutex;
  std::vector<std::shared_ptr<const SpectralPairs>> entries;
};

FilterBank::FilterBank(BankType type, bool mr8_abs_edge)
    : type_(type),
      mr8_abs_edge_(mr8_abs_edge),
      kernels_(makeBank(type)),
      cache_(std::make_shared<SpectrumCache>()) {
  plans_.reserve(kernels_.size());
  for (const auto& k : kernels_) plans_.emplace_back(k);
}

int FilterBank::responseCount() const {
  return type_ == BankType::MR8 ? 8 : static_cast<int>(kernels_.size());
}

int FilterBank::support() const {
  int s = 0;
  for (const auto& k : kernels_) s = std::max({s, k.width, k.height});
  return s;
}

std::vector<GrayImage> FilterBank::filterAll(const GrayImage& image) const {
  std::vector<GrayImage> out(kernels_.size());
  std::vector<std::size_t> fft;
  int radius = 0;
  for (std::size_t f = 0; f < plans_.size(); ++f) {
    if (plans_[f].costPerPixel() > kFftThreshold) {
      fft.push_back(f);
      radius = std::max({radius, kernels_[f].width / 2, kernels_[f].height / 2});
    } else {
      out[f] = plans_[f].apply(image);
    }
  }
  if (!fft.empty() && !image.empty()) {
    const FftCorrelator corr(image, radius);
    for (std::size_t i = 0; i < fft.size(); i += 2) {
      const bool two = i + 1 < fft.size();
      corr.correlatePair(kernels_[fft[i]], two ? &kernels_[fft[i + 1]] : nullptr, out[fft[i]],
                         two ? &out[fft[i + 1]] : nullptr);
    }
  }
  return out;
}

ResponseImage FilterBank::apply(const GrayImage& image, bool weber, TextonKernel kernel) const {
  ResponseImage r;
  r.width = image.width;
  r.height = image.height;
  r.dims = responseCount();
  const std::size_t n = r.pixels();
  r.data.assign(n * r.dims, 0.0f);
  if (n == 0) return r;
  const bool mr8 = type_ == BankType::MR8;
  // Every response is first made as a plane of n floats (planes[d], d < dims), then one blocked
  // pass interleaves the planes into the pixel-major response vectors and applies Weber, instead
  // of one strided pass over the whole interleaved image per filter. (Measured on 2026-12-25: no
  // speed change beyond the shared machine's noise, slightly more instructions; kept because it
  // is bit-identical and puts the MR8 and non-MR8 outputs through one path.)
  // MR8: planes 0-5 are six running maxima (3 edge scales, 3 bar scales), as in applyLegacy but
  // without keeping the 36 oriented outputs. Each maximum starts as a copy of its first output (no
  // -inf fill) and the two outputs of an FFT pair, which always share a maximum, are folded in one
  // pass; planes 6 and 7 are the Gaussian and the LoG.
  thread_local std::vector<float> planes;
  planes.resize(static_cast<std::size_t>(r.dims) * n);
  auto plane = [&](int d) { return planes.data() + static_cast<std::size_t>(d) * n; };
  float* const best = planes.data();
  bool started[6] = {false, false, false, false, false, false};
  auto slot = [&](std::size_t f) {
    return static_cast<int>(f % 12) / 6 * 3 + static_cast<int>(f) / 12;
  };
  // The plane that filter f's output is copied to, or -1 (MR8's oriented filters: reduced by max).
  auto direct = [&](std::size_t f) {
    if (!mr8) return static_cast<int>(f);
    return f >= 36 ? static_cast<int>(f) - 30 : -1;  // MR8: 36, 37 -> 6, 7
  };
  auto consume = [&](std::size_t f, const float* out) {
    if (direct(f) >= 0) {
      float* dst = plane(direct(f));
      if (dst != out) std::copy(out, out + n, dst);
      return;
    }
    const int s = slot(f);
    float* b = best + static_cast<std::size_t>(s) * n;
    const bool use_abs = s < 3 && mr8_abs_edge_, first = !started[s];
    started[s] = true;
    if (use_abs && first)
      for (std::size_t p = 0; p < n; ++p) b[p] = std::fabs(out[p]);
    else if (use_abs)
      for (std::size_t p = 0; p < n; ++p) b[p] = std::max(b[p], std::fabs(out[p]));
    else if (first)
      std::copy(out, out + n, b);
    else
      for (std::size_t p = 0; p < n; ++p) b[p] = std::max(b[p], out[p]);
  };
  auto consumePair = [&](std::size_t fa, const float* a, std::size_t fb, const float* b2) {
    if (direct(fa) >= 0 || direct(fb) >= 0 || slot(fa) != slot(fb) || !started[slot(fa)]) {
      consume(fa, a);
      consume(fb, b2);
      return;
    }
    float* b = best + static_cast<std::size_t>(slot(fa)) * n;
    if (slot(fa) < 3 && mr8_abs_edge_)
      for (std::size_t p = 0; p < n; ++p)
        b[p] = std::max(b[p], std::max(std::fabs(a[p]), std::fabs(b2[p])));
    else
      for (std::size_t p = 0; p < n; ++p) b[p] = std::max(b[p], std::max(a[p], b2[p]));
  };

  thread_local std::vector<float> plan_out;  // reused: see ConvolutionPlan::applyTo
  plan_out.resize(n);
  std::vector<SpectralPairs::Pair> pairs;
  std::vector<std::size_t> fft;
  int radius = 0;
  for (std::size_t f = 0; f < plans_.size(); ++f)
    if (plans_[f].costPerPixel() > kFftThreshold) fft.push_back(f);
  // An odd FFT count leaves the imaginary half of the last pair's transform unused: the costliest
  // direct filter takes it for free (MR8: the sigma-10 Gaussian joins the LoG).
  if (fft.size() % 2 == 1) {
    std::size_t extra = plans_.size();
    for (std::size_t f = 0; f < plans_.size(); ++f)
      if (plans_[f].costPerPixel() <= kFftThreshold &&
          (extra == plans_.size() || plans_[f].costPerPixel() > plans_[extra].costPerPixel()))
        extra = f;
    if (extra < plans_.size()) fft.push_back(extra);
  }
  for (std::size_t f = 0; f < plans_.size(); ++f) {
    if (std::find(fft.begin(), fft.end(), f) != fft.end()) {
      radius = std::max({radius, kernels_[f].width / 2, kernels_[f].height / 2});
    } else {
      float* out = direct(f) >= 0 ? plane(direct(f)) : plan_out.data();
      plans_[f].applyTo(image, out, kernel);
      consume(f, out);
    }
  }
  if (!fft.empty()) {
    std::shared_ptr<const SpectralPairs> sp;
    {
      std::lock_guard<std::mutex> lock(cache_->mutex);
      auto& e = cache_->entries;
      auto it = std::find_if(e.begin(), e.end(), [&](const auto& c) {
        return c->width() == image.width && c->height() == image.height;
      });
      if (it != e.end()) {
        sp = *it;
        e.erase(it);
      }
    }
    if (!sp) {  // built outside the lock: a few forward transforms
      for (std::size_t i = 0; i < fft.size(); i += 2)
        pairs.emplace_back(&kernels_[fft[i]], i + 1 < fft.size() ? &kernels_[fft[i + 1]] : nullptr);
      sp = std::make_shared<const SpectralPairs>(image.width, image.height, radius, pairs);
    }
    {
      std::lock_guard<std::mutex> lock(cache_->mutex);
      auto& e = cache_->entries;
      e.insert(e.begin(), sp);
      if (e.size() > static_cast<std::size_t>(kCachedSizes)) e.pop_back();
    }
    sp->apply(
        image,
        [&](std::size_t i, const float* a, const float* b) {
          if (b)
            consumePair(fft[2 * i], a, fft[2 * i + 1], b);
          else
            consume(fft[2 * i], a);
        },
        kernel);
  }
  // The planes into the response vectors, kBlock pixels at a time (the block's vectors stay in
  // L1 for Weber), with Weber in the same pass.
  constexpr std::size_t kBlock = 512;
  const int dims = r.dims;
  for (std::size_t p0 = 0; p0 < n; p0 += kBlock) {
    const std::size_t p1 = std::min(n, p0 + kBlock);
    float* block = r.data.data() + p0 * dims;
    for (int d = 0; d < dims; ++d) {
      const float* src = plane(d);
      for (std::size_t p = p0; p < p1; ++p) block[(p - p0) * dims + d] = src[p];
    }
    if (weber)
      for (std::size_t p = p0; p < p1; ++p) {
        float* f = r.data.data() + p * dims;
        const float scale = weberScaleFloat(f, dims);
        for (int d = 0; d < dims; ++d) f[d] *= scale;
      }
  }
  return r;
}

ResponseImage FilterBank::applyLegacy(const GrayImage& image, bool weber) const {
  ResponseImage r;
  r.width = image.width;
  r.height = image.height;
  r.dims = responseCount();
  r.data.assign(r.pixels() * r.dims, 0.0f);
  const std::size_t n = r.pixels();
  const std::vector<GrayImage> outs = filterAll(image);
  if (type_ != BankType::MR8) {
    for (std::size_t f = 0; f < outs.size(); ++f)
      for (std::size_t p = 0; p < n; ++p) r.data[p * r.dims + f] = outs[f].data[p];
  } else {
    // MR8: per scale, max over the 6 orientations of edge and of bar; then Gaussian and LoG.
    // Bars are even in theta + pi, so only the edge's polarity needs the absolute value.
    std::vector<float> best(n);
    for (int scale = 0; scale < 3; ++scale)
      for (int kind = 0; kind < 2; ++kind) {
        std::fill(best.begin(), best.end(), -std::numeric_limits<float>::infinity());
        const bool use_abs = kind == 0 && mr8_abs_edge_;
        for (int o = 0; o < kOrientations; ++o) {
          const GrayImage& out = outs[scale * 12 + kind * 6 + o];
          for (std::size_t p = 0; p < n; ++p)
            best[p] = std::max(best[p], use_abs ? std::fabs(out.data[p]) : out.data[p]);
        }
        const int d = kind * 3 + scale;  // 3 edges, then 3 bars
        for (std::size_t p = 0; p < n; ++p) r.data[p * 8 + d] = best[p];
      }
    for (int f = 0; f < 2; ++f)
      for (std::size_t p = 0; p < n; ++p) r.data[p * 8 + 6 + f] = outs[36 + f].data[p];
  }
  if (weber) weberNormalise(r);
  return r;
}

void weberNormalise(ResponseImage& responses) {
  const std::size_t n = responses.pixels();
  const int d = responses.dims;
  for (std::size_t p = 0; p < n; ++p) {
    float* f = responses.data.data() + p * d;
    double l2 = 0.0;
    for (int i = 0; i < d; ++i) l2 += static_cast<double>(f[i]) * f[i];
    const double L = std::sqrt(l2);
    if (L <= 0.0) continue;
    const float scale = static_cast<float>(std::log1p(L / 0.03) / L);
    for (int i = 0; i < d; ++i) f[i] *= scale;
  }
}

}  // namespace pcl_terrain::texton
