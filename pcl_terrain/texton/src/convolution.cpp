#include <pcl_terrain/texton/convolution.h>

#include "mirror_index.h"

#include <Eigen/SVD>

#include "simd_kernels.h"

#include <cmath>

namespace pcl_terrain::texton {
namespace {

using detail::reflect;

// The image with mirrored margins so that the inner loops run without branches (and vectorise).
void pad(const GrayImage& in, int rx, int ry, int& pw, std::vector<float>& p) {
  pw = in.width + 2 * rx;
  const int ph = in.height + 2 * ry;
  p.resize(static_cast<std::size_t>(pw) * ph);
  for (int y = 0; y < ph; ++y) {
    const float* src =
        in.data.data() + static_cast<std::size_t>(reflect(y - ry, in.height)) * in.width;
    float* dst = p.data() + static_cast<std::size_t>(y) * pw;
    for (int x = 0; x < rx; ++x) dst[x] = src[reflect(x - rx, in.width)];
    std::copy(src, src + in.width, dst + rx);
    for (int x = rx + in.width; x < pw; ++x) dst[x] = src[reflect(x - rx, in.width)];
  }
}

}  // namespace

GrayImage correlateDirect(const GrayImage& image, const Kernel& kernel) {
  GrayImage out(image.width, image.height);
  const int rx = kernel.width / 2, ry = kernel.height / 2;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      double s = 0.0;
      for (int dy = -ry; dy <= ry; ++dy)
        for (int dx = -rx; dx <= rx; ++dx)
          s += static_cast<double>(kernel.at(dx, dy)) *
               image.at(reflect(x + dx, image.width), reflect(y + dy, image.height));
      out.at(x, y) = static_cast<float>(s);
    }
  return out;
}

ConvolutionPlan::ConvolutionPlan(const Kernel& kernel, double crop_tolerance,
                                 double rank_tolerance) {
  Eigen::MatrixXd k(kernel.height, kernel.width);
  for (int r = 0; r < kernel.height; ++r)
    for (int c = 0; c < kernel.width; ++c)
      k(r, c) = kernel.w[static_cast<std::size_t>(r) * kernel.width + c];
  const double l1 = k.cwiseAbs().sum();

  // (1) Symmetric crop: the bank's filters are even or odd about the centre, so dropping matching
  // pairs keeps the centre where it was.
  double budget = crop_tolerance * l1;
  int top = 0, left = 0, h = kernel.height, w = kernel.width;
  bool shrunk = true;
  while (shrunk) {
    shrunk = false;
    if (h > 1) {
      const double m = k.row(top).cwiseAbs().sum() + k.row(top + h - 1).cwiseAbs().sum();
      if (m <= budget) {
        budget -= m;
        ++top;
        h -= 2;
        shrunk = true;
      }
    }
    if (w > 1) {
      const double m = k.block(top, left, h, 1).cwiseAbs().sum() +
                       k.block(top, left + w - 1, h, 1).cwiseAbs().sum();
      if (m <= budget) {
        budget -= m;
        ++left;
        w -= 2;
        shrunk = true;
      }
    }
  }
  const Eigen::MatrixXd kc = k.block(top, left, h, w);
  width_ = w;
  height_ = h;
  dense_.resize(static_cast<std::size_t>(w) * h);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c)
      dense_[static_cast<std::size_t>(r) * w + c] = static_cast<float>(kc(r, c));

  // (2) Fewest separable terms meeting the rank tolerance.
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(kc, Eigen::ComputeThinU | Eigen::ComputeThinV);
  Eigen::MatrixXd approx = Eigen::MatrixXd::Zero(h, w);
  const int max_terms = static_cast<int>(svd.singularValues().size());
  for (int i = 0; i < max_terms; ++i) {
    if ((kc - approx).cwiseAbs().sum() <= rank_tolerance * l1) break;
    // (3) Stop as soon as the terms cost more than the direct 2-D loop.
    if ((i + 1) * (w + h) >= w * h) {
      rows_.clear();
      cols_.clear();
      break;
    }
    const double s = svd.singularValues()(i);
    approx += s * svd.matrixU().col(i) * svd.matrixV().col(i).transpose();
    std::vector<float> col(h), row(w);
    for (int r = 0; r < h; ++r) col[r] = static_cast<float>(s * svd.matrixU()(r, i));
    for (int c = 0; c < w; ++c) row[c] = static_cast<float>(svd.matrixV()(c, i));
    cols_.push_back(std::move(col));
    rows_.push_back(std::move(row));
  }
  separable_ = !cols_.empty() && (kc - approx).cwiseAbs().sum() <= rank_tolerance * l1;
  if (!separable_) {
    rows_.clear();
    cols_.clear();
  }
}

GrayImage ConvolutionPlan::apply(const GrayImage& image) const {
  GrayImage out(image.width, image.height);
  if (!image.empty()) applyPlain(image, out.data.data());
  return out;
}

void ConvolutionPlan::applyTo(const GrayImage& image, float* out, TextonKernel kernel) const {
  if (image.empty()) return;
  const int rx = width_ / 2, ry = height_ / 2;
  thread_local std::vector<float> p, tmp;  // see applyPlain
  int pw = 0;
  pad(image, rx, ry, pw, p);
  if (separable_) tmp.resize(static_cast<std::size_t>(image.height + 2 * ry) * image.width);
  detail::PlanTaps taps;
  taps.width = width_;
  taps.height = height_;
  taps.separable = separable_;
  taps.dense = dense_.data();
  // Pointers made per call, not stored: a copied plan would point into the original's terms.
  std::vector<const float*> row_ptrs, col_ptrs;
  for (std::size_t t = 0; t < rows_.size(); ++t) {
    row_ptrs.push_back(rows_[t].data());
    col_ptrs.push_back(cols_[t].data());
  }
  taps.terms = static_cast<int>(rows_.size());
  taps.rows = row_ptrs.data();
  taps.cols = col_ptrs.data();
  if (resolveTextonKernel(kernel) == TextonKernel::Avx2)
    detail::convolveAvx2(taps, p.data(), pw, image.width, image.height, tmp.data(), out);
  else
    detail::convolvePortable(taps, p.data(), pw, image.width, image.height, tmp.data(), out);
}

void ConvolutionPlan::applyPlain(const GrayImage& image, float* o) const {
  if (image.empty()) return;
  const int rx = width_ / 2, ry = height_ / 2, W = image.width, H = image.height;
  std::fill(o, o + image.size(), 0.0f);
  // Per-thread scratch: a bank applies 8-48 plans per image, and fresh multi-megabyte buffers
  // each time cost page faults and zeroing (measured about a tenth of MR8's filter time).
  thread_local std::vector<float> p, tmp;
  int pw = 0;
  pad(image, rx, ry, pw, p);
  if (!separable_) {
    for (int ky = 0; ky < height_; ++ky)
      for (int kx = 0; kx < width_; ++kx) {
        const float kv = dense_[static_cast<std::size_t>(ky) * width_ + kx];
        if (kv == 0.0f) continue;
        for (int y = 0; y < H; ++y) {
          const float* src = p.data() + static_cast<std::size_t>(y + ky) * pw + kx;
          float* dst = o + static_cast<std::size_t>(y) * W;
          for (int x = 0; x < W; ++x) dst[x] += kv * src[x];
        }
      }
    return;
  }
  const int ph = H + 2 * ry;
  tmp.resize(static_cast<std::size_t>(ph) * W);
  for (std::size_t t = 0; t < rows_.size(); ++t) {
    std::fill(tmp.begin(), tmp.end(), 0.0f);
    for (int kx = 0; kx < width_; ++kx) {
      const float kv = rows_[t][kx];
      for (int y = 0; y < ph; ++y) {
        const float* src = p.data() + static_cast<std::size_t>(y) * pw + kx;
        float* dst = tmp.data() + static_cast<std::size_t>(y) * W;
        for (int x = 0; x < W; ++x) dst[x] += kv * src[x];
      }
    }
    for (int ky = 0; ky < height_; ++ky) {
      const float kv = cols_[t][ky];
      for (int y = 0; y < H; ++y) {
        const float* src = tmp.data() + static_cast<std::size_t>(y + ky) * W;
        float* dst = o + static_cast<std::size_t>(y) * W;
        for (int x = 0; x < W; ++x) dst[x] += kv * src[x];
      }
    }
  }
}

}  // namespace pcl_terrain::texton
