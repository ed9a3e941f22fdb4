#pragma once
/// \file height_levels.h
/// \brief Block heights to discrete stepfield levels, and the seed's Table I scoring.

#include <cstddef>
#include <vector>

namespace pcl_terrain {

/// \brief Nearest-level classifier over a sorted set of block heights.
class HeightLevels {
 public:
  /// \brief Default levels: the seed's Red Stepfield 0.05, 0.1, 0.2, 0.3, 0.4 m.
  HeightLevels();
  /// \brief Levels [m]; throws std::invalid_argument if empty or not finite. Stored sorted.
  explicit HeightLevels(std::vector<double> levels);
  /// \brief The levels [m], ascending.
  const std::vector<double>& levels() const { return levels_; }
  /// \brief Index of the level nearest to height [m] (the lower one on a tie); -1 if not finite.
  int classify(double height) const;
  /// \brief Level nearest to height [m]; NaN if height is not finite.
  double level(double height) const;

 private:
  std::vector<double> levels_;
};

/// \brief The seed's Table I row: counts of blocks by outcome.
struct LevelScore {
  std::size_t blocks = 0;   ///< \brief blocks scored
  std::size_t correct = 0;  ///< \brief estimated level == true level
  /// \brief true lowest level (50 mm) classified as the next (100 mm)
  std::size_t lowest_as_next = 0;
  std::size_t other = 0;  ///< \brief every other error
  /// \brief Add another row's counts.
  LevelScore& operator+=(const LevelScore& o);
  /// \brief Fraction correct (0 if no blocks).
  double correctRate() const { return blocks ? double(correct) / blocks : 0.0; }
};

/// \brief Score estimated block heights against true heights [m], both classified by levels.
/// A true height that is not within half the smallest level gap of a level counts as "other".
LevelScore scoreLevels(const HeightLevels& levels, const std::vector<double>& estimated,
                       const std::vector<double>& truth);

}  // namespace pcl_terrain
