#include <pcl_terrain/texton/joint_boost.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace pcl_terrain::texton {
namespace {

// Weighted least-squares fit of a learner to per-class sums above (A+, W+) and below (A-, W-)
// the threshold, where A = sum w z and W = sum w: for a fixed sharing set N the best constants are
// ratios of sums, and the error is sum w - gain with
//   gain = (sum_N A+)^2 / sum_N W+ + (sum_N A-)^2 / sum_N W- + sum_{c not in N} A_c^2 / W_c.
double ratioSquare(double a, double w) {
  return w > 0.0 ? a * a / w : 0.0;
}

struct Fit {
  double gain = -1.0;
  int threshold = 0;
  std::vector<std::uint8_t> shared;
};

// Greedy forward selection of the sharing set at one threshold; updates best when it improves.
void fitThreshold(const std::vector<double>& ap, const std::vector<double>& wp,
                  const std::vector<double>& at, const std::vector<double>& wt, int threshold,
                  Fit& best) {
  const int classes = static_cast<int>(at.size());
  std::vector<std::uint8_t> in(classes, 0);
  double sap = 0.0, swp = 0.0, sam = 0.0, swm = 0.0, rest = 0.0;
  for (int c = 0; c < classes; ++c) rest += ratioSquare(at[c], wt[c]);
  for (int step = 0; step < classes; ++step) {
    int pick = -1;
    double pick_gain = -1.0;
    for (int c = 0; c < classes; ++c) {
      if (in[c]) continue;
      const double g = ratioSquare(sap + ap[c], swp + wp[c]) +
                       ratioSquare(sam + at[c] - ap[c], swm + wt[c] - wp[c]) + rest -
                       ratioSquare(at[c], wt[c]);
      if (g > pick_gain) {
        pick_gain = g;
        pick = c;
      }
    }
    in[pick] = 1;
    sap += ap[pick];
    swp += wp[pick];
    sam += at[pick] - ap[pick];
    swm += wt[pick] - wp[pick];
    rest -= ratioSquare(at[pick], wt[pick]);
    if (pick_gain > best.gain) {
      best.gain = pick_gain;
      best.threshold = threshold;
      best.shared = in;
    }
  }
}

}  // namespace

std::vector<WeakLearner> trainJointBoost(const std::vector<std::uint8_t>& values, int features,
                                         int levels, const std::vector<int>& labels, int classes,
                                         const JointBoostSettings& params) {
  const std::size_t n = labels.size();
  if (features < 1 || levels < 2 || classes < 2 || n == 0 || values.size() != n * features)
    return {};
  for (int y : labels)
    if (y < 0 || y >= classes) return {};
  // Per sample and class: the weight w and w z, class-contiguous so that a sample's update and
  // histogram accumulation touch one cache line.
  std::vector<double> w(n * classes, 1.0), wz(n * classes);
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < classes; ++c) wz[i * classes + c] = labels[i] == c ? 1.0 : -1.0;
  std::mt19937 rng(params.seed);
  std::vector<WeakLearner> learners;
  std::vector<double> A(static_cast<std::size_t>(levels) * classes), W(A.size());
  std::vector<double> ap(classes), wp(classes), at(classes), wt(classes);
  for (int round = 0; round < params.rounds; ++round) {
    Fit best;
    int best_feature = -1;
    for (int k = 0; k < params.candidates; ++k) {
      const int f = static_cast<int>(rng() % static_cast<unsigned>(features));
      std::fill(A.begin(), A.end(), 0.0);
      std::fill(W.begin(), W.end(), 0.0);
      const std::uint8_t* q = values.data() + static_cast<std::size_t>(f) * n;
      for (std::size_t i = 0; i < n; ++i) {
        double* a = A.data() + static_cast<std::size_t>(q[i]) * classes;
        double* ww = W.data() + static_cast<std::size_t>(q[i]) * classes;
        const double* src_z = wz.data() + i * classes;
        const double* src_w = w.data() + i * classes;
        for (int c = 0; c < classes; ++c) {
          a[c] += src_z[c];
          ww[c] += src_w[c];
        }
      }
      std::fill(at.begin(), at.end(), 0.0);
      std::fill(wt.begin(), wt.end(), 0.0);
      for (int l = 0; l < levels; ++l)
        for (int c = 0; c < classes; ++c) {
          at[c] += A[l * classes + c];
          wt[c] += W[l * classes + c];
        }
      // Sums above threshold t (q > t), t from the top level down.
      std::fill(ap.begin(), ap.end(), 0.0);
      std::fill(wp.begin(), wp.end(), 0.0);
      const double before = best.gain;
      for (int t = levels - 2; t >= 0; --t) {
        for (int c = 0; c < classes; ++c) {
          ap[c] += A[(t + 1) * classes + c];
          wp[c] += W[(t + 1) * classes + c];
        }
        fitThreshold(ap, wp, at, wt, t, best);
      }
      if (best.gain > before) best_feature = f;
    }
    // The constants of the winner, from its feature's sums again (cheaper than keeping them all).
    WeakLearner h;
    h.feature = best_feature;
    h.threshold = best.threshold;
    h.shared = best.shared;
    h.k.assign(classes, 0.0f);
    const std::uint8_t* q = values.data() + static_cast<std::size_t>(best_feature) * n;
    double sap = 0.0, swp = 0.0, sam = 0.0, swm = 0.0;
    std::vector<double> ac(classes, 0.0), wc(classes, 0.0);
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < classes; ++c) {
        const double zw = wz[i * classes + c], ww = w[i * classes + c];
        if (h.shared[c]) {
          if (q[i] > h.threshold) {
            sap += zw;
            swp += ww;
          } else {
            sam += zw;
            swm += ww;
          }
        } else {
          ac[c] += zw;
          wc[c] += ww;
        }
      }
    h.a = static_cast<float>(swp > 0.0 ? sap / swp : 0.0);
    h.b = static_cast<float>(swm > 0.0 ? sam / swm : 0.0);
    for (int c = 0; c < classes; ++c)
      if (!h.shared[c]) h.k[c] = static_cast<float>(wc[c] > 0.0 ? ac[c] / wc[c] : 0.0);
    // w <- w exp(-z h), then rescaled to mean 1 (the fit depends only on ratios; this keeps the
    // weights of long runs finite).
    double total = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < classes; ++c) {
        const double z = labels[i] == c ? 1.0 : -1.0;
        double& ww = w[i * classes + c];
        ww *= std::exp(-z * h.vote(c, q[i]));
        total += ww;
      }
    const double scale = static_cast<double>(n * classes) / total;
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < classes; ++c) {
        w[i * classes + c] *= scale;
        wz[i * classes + c] = (labels[i] == c ? 1.0 : -1.0) * w[i * classes + c];
      }
    learners.push_back(std::move(h));
  }
  return learners;
}

}  // namespace pcl_terrain::texton
