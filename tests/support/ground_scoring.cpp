#include "support/ground_scoring.h"

#include <cstdio>

namespace pcl_terrain::test {

std::string GroundScore::text() const {
  char buf[96];
  std::snprintf(buf, sizeof(buf), "P %.4f R %.4f F1 %.4f", precision(), recall(), f1());
  return buf;
}

bool isKittiGround(std::int32_t label) {
  return label == 9 || label == 10 || label == 11 || label == 12 || label == 17;
}

GroundScore scoreKitti(const std::vector<std::int32_t>& truth,
                       const std::vector<std::uint8_t>& predicted, KittiProtocol protocol) {
  GroundScore s;
  for (std::size_t i = 0; i < truth.size() && i < predicted.size(); ++i) {
    const std::int32_t t = truth[i];
    if (t == 0) continue;
    if (protocol == KittiProtocol::PaperA && t == 15) continue;
    const bool g = isKittiGround(t), p = predicted[i] != 0;
    s.tp += g && p;
    s.fp += !g && p;
    s.fn += g && !p;
    s.tn += !g && !p;
  }
  return s;
}

IsprsErrors isprsErrors(const std::vector<std::uint8_t>& truth,
                        const std::vector<std::uint8_t>& predicted) {
  std::size_t ground = 0, object = 0, e1 = 0, e2 = 0;
  for (std::size_t i = 0; i < truth.size() && i < predicted.size(); ++i) {
    if (truth[i]) {
      ++ground;
      e1 += !predicted[i];
    } else {
      ++object;
      e2 += predicted[i] != 0;
    }
  }
  IsprsErrors e;
  e.type1 = ground ? double(e1) / ground : 0.0;
  e.type2 = object ? double(e2) / object : 0.0;
  e.total = ground + object ? double(e1 + e2) / (ground + object) : 0.0;
  return e;
}

}  // namespace pcl_terrain::test
