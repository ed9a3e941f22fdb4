#pragma once
/// \file filter_indices_contract.h
/// \brief The behaviour of pcl::FilterIndices that a pipeline relies on, as one set of assertions
/// run on PCL's own filters (PassThrough: the oracle) and on ours side by side (issue 26). What is
/// pinned, as PCL 1.13's PassThrough does it:
/// - kept and removed partition the indices the filter was given (each index once);
/// - a non-finite point is never kept, in either mode: it is removed both ways;
/// - setNegative(true) keeps exactly the finite points the positive mode removed;
/// - with setIndices(subset) both lists stay inside the subset;
/// - filter(cloud) gives the kept points in order; with setKeepOrganized(true) the cloud keeps its
///   size and shape, the kept points unchanged and every other point's x, y, z set to the user
///   filter value.

#include <pcl/filters/filter_indices.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace pcl_terrain::test {

/// \brief What one filter(indices) call returned, sorted.
struct FilterSplit {
  pcl::Indices kept;
  pcl::Indices removed;
};

inline FilterSplit runFilter(pcl::FilterIndices<pcl::PointXYZ>& filter, bool negative) {
  filter.setNegative(negative);
  FilterSplit split;
  filter.filter(split.kept);
  split.removed = *filter.getRemovedIndices();
  std::sort(split.kept.begin(), split.kept.end());
  std::sort(split.removed.begin(), split.removed.end());
  return split;
}

inline bool isFinitePoint(const pcl::PointXYZ& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

/// \brief Asserts the contract above on \a filter (built with extract_removed_indices = true),
/// whose input cloud has been set. \a subset: a strict subset of the cloud's indices for the
/// setIndices() check. \a name labels the failures (the filter's class).
inline void expectFilterIndicesContract(pcl::FilterIndices<pcl::PointXYZ>& filter,
                                        const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                        const pcl::Indices& subset, const std::string& name) {
  SCOPED_TRACE(name);
  pcl::Indices all(cloud.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<pcl::index_t>(i);
  std::size_t non_finite = 0;
  for (const auto& p : cloud) non_finite += !isFinitePoint(p);
  ASSERT_GT(non_finite, 0u) << "the contract needs a cloud with no-return points";

  const FilterSplit pos = runFilter(filter, false);
  const FilterSplit neg = runFilter(filter, true);
  ASSERT_FALSE(pos.kept.empty());
  ASSERT_FALSE(neg.kept.empty());
  for (const FilterSplit* s : {&pos, &neg}) {
    pcl::Indices both;
    std::merge(s->kept.begin(), s->kept.end(), s->removed.begin(), s->removed.end(),
               std::back_inserter(both));
    EXPECT_EQ(both, all) << "kept and removed must partition the input, each index once";
    for (const auto i : s->kept) EXPECT_TRUE(isFinitePoint(cloud[i])) << "kept non-finite " << i;
  }
  pcl::Indices finite_removed;
  for (const auto i : pos.removed)
    if (isFinitePoint(cloud[i])) finite_removed.push_back(i);
  EXPECT_EQ(neg.kept, finite_removed) << "negative mode keeps the finite points removed otherwise";

  // An index subset: both lists inside it, together exactly it.
  pcl::IndicesPtr given(new pcl::Indices(subset));
  filter.setIndices(given);
  const FilterSplit sub = runFilter(filter, false);
  pcl::Indices sorted_subset = subset, both;
  std::sort(sorted_subset.begin(), sorted_subset.end());
  std::merge(sub.kept.begin(), sub.kept.end(), sub.removed.begin(), sub.removed.end(),
             std::back_inserter(both));
  EXPECT_EQ(both, sorted_subset);
  filter.setIndices(pcl::IndicesPtr());  // back to the whole cloud, as before the subset

  // filter(cloud): the kept points in order; organised: same shape, the rest at the user value.
  pcl::PointCloud<pcl::PointXYZ> out;
  filter.setNegative(false);
  filter.setKeepOrganized(false);
  filter.filter(out);
  ASSERT_EQ(out.size(), pos.kept.size());
  for (std::size_t j = 0; j < out.size(); ++j) EXPECT_EQ(out[j].x, cloud[pos.kept[j]].x);

  constexpr float kUserValue = -7.5f;
  filter.setKeepOrganized(true);
  filter.setUserFilterValue(kUserValue);
  filter.filter(out);
  ASSERT_EQ(out.size(), cloud.size());
  EXPECT_EQ(out.width, cloud.width);
  EXPECT_EQ(out.height, cloud.height);
  std::vector<bool> kept(cloud.size(), false);
  for (const auto i : pos.kept) kept[i] = true;
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const pcl::PointXYZ& p = out[i];
    if (kept[i])
      wrong += !(p.x == cloud[i].x && p.y == cloud[i].y && p.z == cloud[i].z);
    else
      wrong += !(p.x == kUserValue && p.y == kUserValue && p.z == kUserValue);
  }
  EXPECT_EQ(wrong, 0u) << "organised output: kept points as read, the rest at the user value";
  filter.setKeepOrganized(false);
}

}  // namespace pcl_terrain::test
