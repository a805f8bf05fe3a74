// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers


#ifndef CGAL_POINT_SET_SKELETONIZATION_INTERNAL_PAIR_LENGTH_REFERENCE_H
#define CGAL_POINT_SET_SKELETONIZATION_INTERNAL_PAIR_LENGTH_REFERENCE_H

// The reference of the long-pair rule (Section 4.3): the mean length of the pairs of the k
// feature points nearest to a place. A pair much longer than its neighbours' crosses more
// than the local cross-section. The relevant-point search uses it to bound its scan, the
// shifting stage to reject pairs.

#include <CGAL/Point_set_skeletonization/internal/Neighbor_search.h>
#include <CGAL/Point_set_skeletonization/internal/pipeline_data.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {
namespace internal {

class Pair_length_reference
{
public:
  /// the pairs of the reference: the positions of their feature points and their lengths
  Pair_length_reference(const std::vector<Vec3>& feature_positions, const std::vector<double>& lengths)
    : m_lengths(lengths), m_search(feature_positions)
  {}

  /// the mean length of the pairs of the `k` features nearest to `p`; false if there is none.
  bool mean_near(const Vec3& p, std::size_t k, double& mean) const
  {
    thread_local std::vector<std::size_t> nearest;
    m_search.k_nearest(p, k, nearest);
    return mean_of(nearest, mean);
  }

  /// the same about the feature of pair `i` of the reference, that pair left out.
  bool mean_near_pair(std::size_t i, std::size_t k, double& mean) const
  {
    thread_local std::vector<std::size_t> nearest;
    m_search.k_nearest_of(i, k, nearest);
    return mean_of(nearest, mean);
  }

private:
  bool mean_of(const std::vector<std::size_t>& pairs, double& mean) const
  {
    if(pairs.empty()) return false;
    mean = 0;
    for(std::size_t q : pairs) mean += m_lengths[q];
    mean /= double(pairs.size());
    return true;
  }

  std::vector<double> m_lengths;
  Position_search m_search;
};

} // namespace internal
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_INTERNAL_PAIR_LENGTH_REFERENCE_H
