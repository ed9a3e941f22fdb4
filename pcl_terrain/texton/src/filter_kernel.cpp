#include <pcl_terrain/texton/filter_kernel.h>

#include <cmath>
#include <cstdio>
#include <functional>

namespace pcl_terrain::texton {
namespace {

Kernel sampled(int support, const std::string& name,
               const std::function<double(double, double)>& f) {
  Kernel k;
  k.name = name;
  k.width = k.height = support;
  k.w.resize(static_cast<std::size_t>(support) * support);
  const int h = support / 2;
  for (int y = -h; y <= h; ++y)
    for (int x = -h; x <= h; ++x)
      k.w[static_cast<std::size_t>(y + h) * support + x + h] = static_cast<float>(f(x, y));
  normaliseKernel(k);
  return k;
}

template <typename... Args>
std::string fmt(const char* pattern, Args... args) {
  char buf[64];
  std::snprintf(buf, sizeof buf, pattern, args...);
  return buf;
}

}  // namespace

double gauss1d(double sigma, double x, int order) {
  const double var = sigma * sigma;
  const double g = std::exp(-x * x / (2.0 * var)) / std::sqrt(2.0 * M_PI * var);
  if (order == 1) return -g * x / var;
  if (order == 2) return g * (x * x - var) / (var * var);
  return g;
}

void normaliseKernel(Kernel& k) {
  // Accumulate in double: 49x49 sums of tiny tails lose the zero mean in float.
  double mean = 0.0;
  for (float v : k.w) mean += v;
  mean /= static_cast<double>(k.w.size());
  double l1 = 0.0;
  for (float v : k.w) l1 += std::fabs(v - mean);
  for (auto& v : k.w) v = static_cast<float>(l1 > 0.0 ? (v - mean) / l1 : 0.0);
}

Kernel orientedKernel(int support, double sigma, int order, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  return sampled(
      support,
      fmt(order == 1 ? "edge s=%.3g th=%.0f" : "bar s=%.3g th=%.0f", sigma, theta * 180.0 / M_PI),
      [&](double x, double y) {
        const double rx = c * x - s * y, ry = s * x + c * y;
        return gauss1d(3.0 * sigma, rx, 0) * gauss1d(sigma, ry, order);
      });
}

Kernel gaussianKernel(int support, double sigma) {
  return sampled(support, fmt("gauss s=%.3g", sigma), [&](double x, double y) {
    return std::exp(-(x * x + y * y) / (2.0 * sigma * sigma));
  });
}

Kernel logKernel(int support, double sigma) {
  const double v = sigma * sigma;
  return sampled(support, fmt("log s=%.3g", sigma), [&](double x, double y) {
    const double r2 = x * x + y * y;
    return (r2 - 2.0 * v) / (v * v) * std::exp(-r2 / (2.0 * v));
  });
}

Kernel schmidKernel(int support, double sigma, double tau) {
  return sampled(support, fmt("schmid s=%.3g t=%.3g", sigma, tau), [&](double x, double y) {
    const double r = std::sqrt(x * x + y * y);
    return std::cos(M_PI * tau * r / sigma) * std::exp(-r * r / (2.0 * sigma * sigma));
  });
}

}  // namespace pcl_terrain::texton
