#include <pcl_terrain/stepfield/height_levels.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pcl_terrain {

HeightLevels::HeightLevels() : levels_{0.05, 0.1, 0.2, 0.3, 0.4} {}

HeightLevels::HeightLevels(std::vector<double> levels) : levels_(std::move(levels)) {
  if (levels_.empty())
    throw std::invalid_argument("HeightLevels: at least one level is needed [m]");
  for (double l : levels_)
    if (!std::isfinite(l)) throw std::invalid_argument("HeightLevels: levels must be finite [m]");
  std::sort(levels_.begin(), levels_.end());
}

int HeightLevels::classify(double height) const {
  if (!std::isfinite(height)) return -1;
  int best = 0;
  for (int i = 1; i < static_cast<int>(levels_.size()); ++i)
    if (std::abs(height - levels_[i]) < std::abs(height - levels_[best])) best = i;
  return best;
}

double HeightLevels::level(double height) const {
  const int i = classify(height);
  return i < 0 ? std::nan("") : levels_[i];
}

LevelScore& LevelScore::operator+=(const LevelScore& o) {
  blocks += o.blocks;
  correct += o.correct;
  lowest_as_next += o.lowest_as_next;
  other += o.other;
  return *this;
}

LevelScore scoreLevels(const HeightLevels& levels, const std::vector<double>& estimated,
                       const std::vector<double>& truth) {
  LevelScore s;
  const std::size_t n = std::min(estimated.size(), truth.size());
  const std::vector<double>& l = levels.levels();
  double tol = l.size() > 1 ? 1e300 : 0.5 * std::abs(l[0]) + 1e-9;
  for (std::size_t i = 1; i < l.size(); ++i) tol = std::min(tol, 0.5 * (l[i] - l[i - 1]));
  for (std::size_t k = 0; k < n; ++k) {
    ++s.blocks;
    const int e = levels.classify(estimated[k]), t = levels.classify(truth[k]);
    const bool truth_on_level = t >= 0 && std::abs(truth[k] - l[t]) <= tol;
    if (!truth_on_level)
      ++s.other;
    else if (e >= 0 && e == t)
      ++s.correct;
    else if (t == 0 && e == 1)
      ++s.lowest_as_next;
    else
      ++s.other;
  }
  return s;
}

}  // namespace pcl_terrain
