#pragma once
// The border rule of every texton filter: mirror without repeating the edge pixel (…cb|abc|ba…).
namespace pcl_terrain::texton::detail {

/// Index i in [0, n) after mirroring at both edges; loops for kernels wider than the image.
inline int reflect(int i, int n) {
  if (n == 1) return 0;
  while (i < 0 || i >= n) i = (i < 0) ? -i : 2 * n - 2 - i;
  return i;
}

}  // namespace pcl_terrain::texton::detail
