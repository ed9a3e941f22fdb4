#pragma once
// Per-point ground scores for tests and benchmarks: SemanticKITTI's two protocols, ISPRS errors.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace pcl_terrain::test {

/// Counts of one per-point comparison and the scores they give.
struct GroundScore {
  std::size_t tp = 0, fp = 0, fn = 0, tn = 0;
  double precision() const { return tp + fp ? double(tp) / double(tp + fp) : 0.0; }
  double recall() const { return tp + fn ? double(tp) / double(tp + fn) : 0.0; }
  double f1() const {
    const double p = precision(), r = recall();
    return p + r > 0 ? 2 * p * r / (p + r) : 0.0;
  }
  std::string text() const;  // "P 0.991 R 0.985 F1 0.988"
};

/// SemanticKITTI scoring protocols (../shared/reference/lidar-ground.md), learning-map ids.
enum class KittiProtocol {
  PaperA,  ///< Patchwork++'s paper protocol: vegetation (15) and unlabeled (0) not scored
  StrictB  ///< vegetation is non-ground; only unlabeled (0) not scored
};

/// Ground classes road 9, parking 10, sidewalk 11, other-ground 12, terrain 17 (lane marking is in
/// road).
bool isKittiGround(std::int32_t label);

/// Scores predicted (1 = ground) against SemanticKITTI learning-map labels.
GroundScore scoreKitti(const std::vector<std::int32_t>& truth,
                       const std::vector<std::uint8_t>& predicted, KittiProtocol protocol);

/// ISPRS filter-test errors: type I (ground called object), type II (object called ground), total
/// [fraction].
struct IsprsErrors {
  double type1 = 0, type2 = 0, total = 0;
};
/// truth and predicted: 1 = ground.
IsprsErrors isprsErrors(const std::vector<std::uint8_t>& truth,
                        const std::vector<std::uint8_t>& predicted);

}  // namespace pcl_terrain::test
