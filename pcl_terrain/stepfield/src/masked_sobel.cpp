#include <pcl_terrain/stepfield/masked_sobel.h>

#include <pcl/console/print.h>

#include <cmath>
#include <stdexcept>

namespace pcl_terrain {

void MaskedSobel::setThreshold(double threshold) {
  if (!std::isfinite(threshold) || threshold < 0.0)
    throw std::invalid_argument("MaskedSobel: threshold must be finite and >= 0 [m]");
  threshold_ = threshold;
}

namespace {

// The response of one observed cell c = (ix, iy). Inside: every neighbour is in the grid (all but
// the border rows and columns), so the bounds tests are left out; the sums are the same.
template <bool kInside>
void sobelCell(const Heightfield& field, const std::vector<float>& h, int ix, int iy, float thr,
               EdgeImage& edges) {
  const int cols = field.cols(), rows = field.rows();
  const std::size_t c = field.index(ix, iy);
  const float hc = h[c];
  // d(dx, dy): height difference to a neighbour, 0 if it is outside or unobserved.
  auto d = [&](int dx, int dy) -> float {
    const int x = ix + dx, y = iy + dy;
    if (!kInside && (x < 0 || y < 0 || x >= cols || y >= rows)) return 0.f;
    const std::size_t n = field.index(x, y);
    return field.observed(n) ? h[n] - hc : 0.f;
  };
  const float d_mm = d(-1, -1), d_0m = d(0, -1), d_pm = d(1, -1);
  const float d_m0 = d(-1, 0), d_p0 = d(1, 0);
  const float d_mp = d(-1, 1), d_0p = d(0, 1), d_pp = d(1, 1);
  const float gx = (d_pm + 2.f * d_p0 + d_pp) - (d_mm + 2.f * d_m0 + d_mp);
  const float gy = (d_mp + 2.f * d_0p + d_pp) - (d_mm + 2.f * d_0m + d_pm);
  const float s = 0.25f * std::sqrt(gx * gx + gy * gy);
  edges.strength[c] = s;
  if (s > 0.f) edges.direction[c] = std::atan2(gy, gx);
  if (s >= thr && s > 0.f) {
    edges.edge[c] = 1;
    edges.edge_cells.push_back(static_cast<int>(c));
  }
}

}  // namespace

bool MaskedSobel::compute(const Heightfield& field, EdgeImage& edges) const {
  edges = EdgeImage();
  if (field.empty()) {
    PCL_ERROR("[pcl_terrain::MaskedSobel::compute] empty heightfield\n");
    return false;
  }
  const int cols = field.cols(), rows = field.rows();
  const std::vector<float>& h = field.heights(statistic_);
  edges.cols = cols;
  edges.rows = rows;
  edges.strength.assign(h.size(), 0.f);
  edges.direction.assign(h.size(), 0.f);
  edges.edge.assign(h.size(), 0);
  const float thr = static_cast<float>(threshold_);
  for (int iy = 0; iy < rows; ++iy) {
    const bool inside_row = iy > 0 && iy + 1 < rows;
    for (int ix = 0; ix < cols; ++ix) {
      if (!field.observed(field.index(ix, iy))) continue;
      if (inside_row && ix > 0 && ix + 1 < cols)
        sobelCell<true>(field, h, ix, iy, thr, edges);
      else
        sobelCell<false>(field, h, ix, iy, thr, edges);
    }
  }
  return true;
}

}  // namespace pcl_terrain
