#include <pcl_terrain/texton/linear_svm.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

namespace pcl_terrain::texton {

void LinearSvmSettings::validate() const {
  if (!(c > 0.0) || !std::isfinite(c)) throw std::invalid_argument("svm c must be finite and > 0");
  if (max_epochs < 1) throw std::invalid_argument("svm max_epochs must be >= 1");
  if (!(tolerance > 0.0)) throw std::invalid_argument("svm tolerance must be > 0");
}

bool LinearSvm::train(const std::vector<std::vector<float>>& x, const std::vector<int>& y,
                      int classes, const LinearSvmSettings& params) {
  params.validate();
  weights_.clear();
  if (x.empty() || x.size() != y.size() || classes < 1) return false;
  const std::size_t n = x.size(), d = x[0].size() + 1;  // + bias
  std::vector<int> per_class(classes, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (x[i].size() + 1 != d || y[i] < 0 || y[i] >= classes) return false;
    ++per_class[y[i]];
  }
  if (std::count(per_class.begin(), per_class.end(), 0) > 0) return false;

  // Squared hinge loss: the dual has no upper bound on alpha and a diagonal 1 / (2 C) (Hsieh et
  // al., algorithm 1). Chosen over the plain hinge because it converged in fewer passes here.
  const double diag = 0.5 / params.c;
  std::vector<double> qii(n);
  for (std::size_t i = 0; i < n; ++i)
    qii[i] = 1.0 + diag + std::inner_product(x[i].begin(), x[i].end(), x[i].begin(), 0.0);
  std::vector<std::size_t> order(n);
  for (int c = 0; c < classes; ++c) {
    std::mt19937 rng(params.seed + static_cast<std::uint32_t>(c));
    std::vector<double> w(d, 0.0), alpha(n, 0.0);
    std::iota(order.begin(), order.end(), std::size_t{0});
    for (int epoch = 0; epoch < params.max_epochs; ++epoch) {
      // Fisher-Yates with the raw engine: std::shuffle's draws are implementation-defined.
      for (std::size_t i = n; i > 1; --i) std::swap(order[i - 1], order[rng() % i]);
      double worst = 0.0;
      for (std::size_t i : order) {
        const double yi = y[i] == c ? 1.0 : -1.0;
        double wx = w[d - 1];
        for (std::size_t k = 0; k + 1 < d; ++k) wx += w[k] * x[i][k];
        const double g = yi * wx - 1.0 + diag * alpha[i];
        const double pg = alpha[i] == 0.0 ? std::min(g, 0.0) : g;
        worst = std::max(worst, std::fabs(pg));
        if (pg == 0.0) continue;
        const double old = alpha[i];
        alpha[i] = std::max(0.0, alpha[i] - g / qii[i]);
        const double step = (alpha[i] - old) * yi;
        for (std::size_t k = 0; k + 1 < d; ++k) w[k] += step * x[i][k];
        w[d - 1] += step;
      }
      if (worst < params.tolerance) break;
    }
    weights_.emplace_back(w.begin(), w.end());
  }
  return true;
}

std::vector<double> LinearSvm::scores(const std::vector<float>& x) const {
  if (weights_.empty() || x.size() + 1 != weights_[0].size()) return {};
  std::vector<double> s;
  for (const auto& w : weights_) {
    double v = w.back();
    for (std::size_t k = 0; k < x.size(); ++k) v += static_cast<double>(w[k]) * x[k];
    s.push_back(v);
  }
  return s;
}

void LinearSvm::setWeights(std::vector<std::vector<float>> weights) {
  for (const auto& w : weights)
    if (w.size() != weights.front().size() || w.size() < 2)
      throw std::invalid_argument("svm weight vectors differ in length or are empty");
  weights_ = std::move(weights);
}

}  // namespace pcl_terrain::texton
