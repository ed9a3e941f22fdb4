// Texton classifier speed (issue 7 targets: one 500x500 image to its histogram in at most 50 ms
// with MR8 on one core; training on 200 images under a minute). Single-threaded throughout.
// Kernels: TextonKernel::Auto (AVX2+FMA on this machine) except imageToHistogramPortable.
//
// Inputs are synthetic and fixed-seed: a 500x500 mix of low-pass noise and oriented stripes
// (so every filter of every bank responds), and 200 training images of 128x128 px in 4 classes.
// The model (100 shared textons) is trained before the timed loops. "legacy" rows time the path
// before the speed work (FilterBank::applyLegacy: one kernel transform per FFT pair, 38 output
// images kept; texton assignment by FLANN's exact k-d tree) in the same run as the baseline.
#include <pcl_terrain/texton/colour_space.h>
#include <pcl_terrain/texton/filter_bank.h>
#include <pcl_terrain/texton/preprocess.h>
#include <pcl_terrain/texton/texton_classifier.h>
#include <pcl_terrain/texton/texton_histogram.h>
#include <pcl_terrain/texton/textonboost.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <random>

namespace {

using namespace pcl_terrain::texton;

// Low-pass noise plus stripes across direction theta [rad] with period [px]; values about [0, 1].
GrayImage texture(int size, double theta, double period, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> n(0.0f, 1.0f);
  GrayImage white(size, size);
  for (float& v : white.data) v = n(rng);
  const GrayImage smooth = gaussianBlur(white, 1.5);
  GrayImage out(size, size);
  const double c = std::cos(theta), s = std::sin(theta);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      out.at(x, y) = static_cast<float>(
          0.5 + 0.2 * std::sin(2.0 * M_PI * (c * x + s * y) / period) + 0.3 * smooth.at(x, y));
  return out;
}

const GrayImage& image500() {
  static const GrayImage img = texture(500, 0.4, 7.0, 42);
  return img;
}

std::vector<TextonSample> trainingSet(int count, int size) {
  std::vector<TextonSample> s;
  const double thetas[4] = {0.0, 0.5, 1.2, 2.0}, periods[4] = {4.0, 6.0, 9.0, 14.0};
  for (int i = 0; i < count; ++i)
    s.push_back(
        {"c" + std::to_string(i % 4), {texture(size, thetas[i % 4], periods[i % 4], 1000 + i)}});
  return s;
}

// One trained classifier per bank (100 shared textons, default pipeline otherwise), built once.
const TextonClassifier& model(BankType bank) {
  static std::map<BankType, std::unique_ptr<TextonClassifier>> cache;
  auto& c = cache[bank];
  if (!c) {
    TextonSettings p = TextonSettings::grayHistogram();
    p.bank = bank;
    c = std::make_unique<TextonClassifier>(p);
    c->train(trainingSet(16, 128));
  }
  return *c;
}

BankType bankArg(const benchmark::State& state) {
  return static_cast<BankType>(state.range(0));
}

// The measure: image -> histogram (contrast normalisation, filters, Weber, assignment,
// counts). The FFT kernel spectra are cached per image size: one untimed call fills the cache for
// 500x500 (filtersColdCache times that first call). The photo is a ColourImage made before the
// loop, as a loaded photo is: converting the GrayImage inside the loop adds three 1 MB planes per
// call, after which glibc trims the heap and every call page-faults its 8 MB of responses again (76
// ms instead of 33 ms on 2026-12-18; docs/TEXTON.md).
void imageToHistogram(benchmark::State& state) {
  const TextonClassifier& c = model(bankArg(state));
  const std::vector<ColourImage> views{ColourImage(image500())};
  benchmark::DoNotOptimize(c.feature(views).data());
  for (auto _ : state) {
    std::vector<float> h = c.feature(views);
    benchmark::DoNotOptimize(h.data());
  }
  state.SetLabel(toString(bankArg(state)));
}

// The same through the pre-speed-work path, as the baseline.
void imageToHistogramLegacy(benchmark::State& state) {
  const TextonClassifier& c = model(bankArg(state));
  const FilterBank bank(bankArg(state));
  for (auto _ : state) {
    const ResponseImage r = bank.applyLegacy(normaliseContrast(image500()), true);
    std::vector<int> idx;
    std::vector<float> d2;
    c.dictionary().nearestFlann(r, 1, idx, d2);
    std::vector<float> h(c.dictionary().size(), 0.0f);
    for (int i : idx) h[i] += 1.0f / static_cast<float>(idx.size());
    benchmark::DoNotOptimize(h.data());
  }
  state.SetLabel(std::string(toString(bankArg(state))) + " legacy");
}

// The fast path with the portable kernels forced (what a CPU without AVX2/FMA runs).
void imageToHistogramPortable(benchmark::State& state) {
  const TextonClassifier& c = model(bankArg(state));
  const FilterBank bank(bankArg(state));
  benchmark::DoNotOptimize(
      bank.apply(normaliseContrast(image500()), true).data.data());  // fills the spectrum cache
  for (auto _ : state) {
    const ResponseImage r = bank.apply(normaliseContrast(image500()), true, TextonKernel::Portable);
    std::vector<int> idx;
    std::vector<float> d2;
    c.dictionary().nearest(r, 1, idx, d2, TextonKernel::Portable);
    std::vector<float> h(c.dictionary().size(), 0.0f);
    for (int i : idx) h[i] += 1.0f / static_cast<float>(idx.size());
    benchmark::DoNotOptimize(h.data());
  }
  state.SetLabel(std::string(toString(bankArg(state))) + " portable kernels");
}

// Filter bank alone (with Weber), fast and legacy.
void filters(benchmark::State& state) {
  const FilterBank bank(bankArg(state));
  const GrayImage img = normaliseContrast(image500());
  const bool legacy = state.range(1) != 0;
  benchmark::DoNotOptimize(bank.apply(img, true).data.data());  // fills the spectrum cache
  for (auto _ : state) {
    ResponseImage r = legacy ? bank.applyLegacy(img, true) : bank.apply(img, true);
    benchmark::DoNotOptimize(r.data.data());
  }
  state.SetLabel(std::string(toString(bankArg(state))) + (legacy ? " legacy" : ""));
}

// First apply() on a new image size: includes transforming the FFT kernels (a fresh bank each
// time).
void filtersColdCache(benchmark::State& state) {
  const GrayImage img = normaliseContrast(image500());
  for (auto _ : state) {
    const FilterBank bank(bankArg(state));
    ResponseImage r = bank.apply(img, true);
    benchmark::DoNotOptimize(r.data.data());
  }
  state.SetLabel(std::string(toString(bankArg(state))) + " first call");
}

// Texton assignment alone (nearest of 100 textons for 250,000 pixels), fast and FLANN.
void assignment(benchmark::State& state) {
  const TextonClassifier& c = model(bankArg(state));
  const ResponseImage r = c.maps(image500()).texture[0];
  const bool flann = state.range(1) != 0;
  std::vector<int> idx;
  std::vector<float> d2;
  for (auto _ : state) {
    if (flann)
      c.dictionary().nearestFlann(r, 1, idx, d2);
    else
      c.dictionary().nearest(r, 1, idx, d2);
    benchmark::DoNotOptimize(idx.data());
  }
  state.SetLabel(std::string(toString(bankArg(state))) + (flann ? " flann" : ""));
}

// Training on 200 images of size x size px, 1000 pixels each, k-means to 100 textons (30
// iterations), then one histogram per image.
void trainOn200Images(benchmark::State& state, int size) {
  const std::vector<TextonSample> set = trainingSet(200, size);
  TextonSettings p = TextonSettings::grayHistogram();
  p.bank = bankArg(state);
  for (auto _ : state) {
    TextonClassifier c(p);
    benchmark::DoNotOptimize(c.train(set));
  }
  const std::string side = std::to_string(size);
  state.SetLabel(std::string(toString(bankArg(state))) + ", 200 x " + side + "x" + side);
}

// 128x128 px images.
void train200(benchmark::State& state) {
  trainOn200Images(state, 128);
}

// The seed's working size, 500x500 px (MR8: 1.6 GB of responses held during training).
void train200Large(benchmark::State& state) {
  trainOn200Images(state, 500);
}

// A colour photo: three textures of different directions and periods as its R, G, B planes.
ColourImage colourTexture(int size, int k, std::uint32_t seed) {
  const double thetas[4] = {0.0, 0.5, 1.2, 2.0}, periods[4] = {4.0, 6.0, 9.0, 14.0};
  ColourImage img;
  for (int c = 0; c < 3; ++c)
    img.rgb[c] = texture(size, thetas[(k + c) % 4], periods[(k + c) % 4], seed + 7 * c);
  return img;
}

std::vector<TextonSample> colourSet(int count, int size) {
  std::vector<TextonSample> s;
  for (int i = 0; i < count; ++i)
    s.push_back({"c" + std::to_string(i % 4), {colourTexture(size, i % 4, 2000 + i)}});
  return s;
}

// The default pipeline (TextonSettings(): Lab colour textons + gray seed15 textons, histograms,
// VLAD, chi2 kernel map) on one 500x500 colour photo: photo -> the SVM's input feature.
void defaultImageToFeature(benchmark::State& state) {
  static const TextonClassifier c = [] {
    TextonClassifier m{TextonSettings()};
    m.train(colourSet(16, 128));
    return m;
  }();
  const ColourImage img = colourTexture(500, 1, 42);
  benchmark::DoNotOptimize(c.feature({img}).data());
  for (auto _ : state) {
    std::vector<float> f = c.feature({img});
    benchmark::DoNotOptimize(f.data());
  }
  state.SetLabel("default preset, 500x500 RGB");
}

// sRGB -> Lab of one 500x500 colour photo (the default preset's colour planes): the fast path
// (convertColour) beside the std::pow / std::cbrt definition it replaced (convertColourReference).
void colourLab(benchmark::State& state) {
  const ColourImage img = colourTexture(500, 1, 42);
  const bool reference = state.range(0) != 0;
  for (auto _ : state) {
    const auto planes = reference ? convertColourReference(img, ColourSpace::Lab)
                                  : convertColour(img, ColourSpace::Lab);
    benchmark::DoNotOptimize(planes[0].data.data());
  }
  state.SetLabel(reference ? "std::pow/std::cbrt reference" : "fast");
}

// TextonBoost (default settings: shrunk to 160 px, 300 rounds) labelling one 500x500 colour photo.
void textonBoostImage(benchmark::State& state) {
  static const TextonBoostClassifier tb = [] {
    std::vector<TextonBoostSample> train;
    for (const auto& s : colourSet(16, 128)) train.push_back({s.label, s.views[0], {}});
    TextonBoostClassifier m;
    m.train(train);
    return m;
  }();
  const ColourImage img = colourTexture(500, 1, 42);
  for (auto _ : state) benchmark::DoNotOptimize(tb.classify(img).label.data());
  state.SetLabel("textonboost defaults, 500x500 RGB");
}

constexpr int kSeed15 = static_cast<int>(BankType::Seed15), kMr8 = static_cast<int>(BankType::MR8);

BENCHMARK(imageToHistogram)->Arg(kMr8)->Arg(kSeed15)->Unit(benchmark::kMillisecond);
BENCHMARK(imageToHistogramLegacy)->Arg(kMr8)->Arg(kSeed15)->Unit(benchmark::kMillisecond);
BENCHMARK(imageToHistogramPortable)->Arg(kMr8)->Arg(kSeed15)->Unit(benchmark::kMillisecond);
BENCHMARK(filters)
    ->Args({kMr8, 0})
    ->Args({kMr8, 1})
    ->Args({kSeed15, 0})
    ->Args({kSeed15, 1})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(filtersColdCache)->Arg(kMr8)->Arg(kSeed15)->Unit(benchmark::kMillisecond);
BENCHMARK(assignment)
    ->Args({kMr8, 0})
    ->Args({kMr8, 1})
    ->Args({kSeed15, 0})
    ->Args({kSeed15, 1})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(defaultImageToFeature)->Unit(benchmark::kMillisecond);
BENCHMARK(colourLab)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(textonBoostImage)->Unit(benchmark::kMillisecond);
BENCHMARK(train200)->Arg(kMr8)->Arg(kSeed15)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(train200Large)->Arg(kMr8)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
