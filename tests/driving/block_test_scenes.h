#pragma once
/// \file block_test_scenes.h
/// \brief Hand-built block sets: an aligned grid whose block (a, b) is centred at (a, b) cells.

#include <pcl_terrain/driving/block_feature_detector.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace pcl_terrain {
namespace block_test {

constexpr double kCell = 0.09;  ///< [m]

/// Flat ground (height 0) over a in [a0, a1], b in [b0, b1]; block (a, b) centred at (a, b) cells.
inline std::vector<Block> flatField(int a0 = -3, int a1 = 8, int b0 = -4, int b1 = 4,
                                    double theta = 0.0) {
  std::vector<Block> blocks;
  for (int a = a0; a <= a1; ++a)
    for (int b = b0; b <= b1; ++b) {
      Block k;
      k.centre = {a * kCell, b * kCell};
      k.cell = kCell;
      k.theta = theta;
      k.a = a;
      k.b = b;
      k.support = 225;
      blocks.push_back(k);
    }
  return blocks;
}

/// Index of block (a, b); -1 if there is none.
inline long indexOf(const std::vector<Block>& blocks, int a, int b) {
  for (std::size_t i = 0; i < blocks.size(); ++i)
    if (blocks[i].a == a && blocks[i].b == b) return static_cast<long>(i);
  return -1;
}

inline void setHeight(std::vector<Block>& blocks, int a, int b, double h) {
  blocks[indexOf(blocks, a, b)].height = h;
}

inline void removeBlock(std::vector<Block>& blocks, int a, int b) {
  blocks.erase(blocks.begin() + indexOf(blocks, a, b));
}

/// Sorted indices of the listed (a, b) blocks.
inline std::vector<std::size_t> indicesOf(const std::vector<Block>& blocks,
                                          const std::vector<std::pair<int, int>>& ab) {
  std::vector<std::size_t> out;
  for (const auto& [a, b] : ab) out.push_back(static_cast<std::size_t>(indexOf(blocks, a, b)));
  std::sort(out.begin(), out.end());
  return out;
}

/// A detector over a region (in cells) with the given pattern and default thresholds.
inline BlockFeatureDetector detectorFor(BlockPattern p, double f0, double f1, double l0,
                                        double l1) {
  BlockFeatureDetector d;
  d.name = "test";
  d.pattern = p;
  d.region = {f0, f1, l0, l1};
  return d;
}

/// Runs one detector with every block usable and the default footprint.
inline BlockFeature runDetector(const BlockFeatureDetector& d, const std::vector<Block>& blocks) {
  return d.detect(blocks, std::vector<bool>(blocks.size(), true), kCell, RobotFootprint{});
}

}  // namespace block_test
}  // namespace pcl_terrain
