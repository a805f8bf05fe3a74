// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers


#ifndef CGAL_POINT_SET_SKELETONIZATION_INTERNAL_INSIDE_TEST_H
#define CGAL_POINT_SET_SKELETONIZATION_INTERNAL_INSIDE_TEST_H

// Inside tests against the oriented point cloud: a point is inside when it lies behind the
// oriented surface seen from its nearest input point. They guard the skeletal points and the
// edges of the graph (Section 6) and the loops of Section 6.4.

#include <CGAL/Point_set_skeletonization/internal/Neighbor_search.h>
#include <CGAL/Point_set_skeletonization/internal/conversions.h>
#include <CGAL/Point_set_skeletonization/internal/pipeline_data.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {
namespace internal {

template <class GT>
class Inside_test
{
public:
  /// `normals` are the oriented normals of the points of `search` (`positions`); a segment is
  /// sampled once per `spacing`. Every argument must outlive the test.
  Inside_test(const Neighbor_search<GT>& search, const std::vector<Vec3>& positions,
              const std::vector<Vec3>& normals, double spacing, const GT& traits)
    : m_search(search), m_positions(positions), m_normals(normals), m_spacing(spacing), m_traits(traits)
  {}

  bool point_is_inside(const Vec3& p) const
  {
    const std::size_t q = m_search.nearest(to_point(m_traits, p));
    return (p - m_positions[q]).dot(m_normals[q]) <= 0;
  }

  /// whether all the samples of the segment are inside. The samples are visited coarse to
  /// fine (0, m, m/2, 3m/4, ...) so that an outside stretch shows up after few queries.
  bool segment_is_inside(const Vec3& a, const Vec3& b) const
  {
    const std::size_t last = number_of_samples(a, b) - 1;
    std::size_t top = 1;
    while(top < last) top *= 2;
    auto inside_at = [&](std::size_t j) { return point_is_inside(sample(a, b, j, last)); };
    if(!inside_at(0) || !inside_at(last)) return false;
    for(std::size_t stride = top; stride >= 2; stride /= 2)
      for(std::size_t j = stride / 2; j < last; j += stride)  // the odd multiples of stride / 2
        if(!inside_at(j)) return false;
    return true;
  }

  /// the share of the same samples that lie outside: 0 for a segment inside, about 1/2 for
  /// one across the gap between two limbs, a few samples for one along a limb whose noisy
  /// surface has a gap.
  double outside_share(const Vec3& a, const Vec3& b) const
  {
    const std::size_t samples = number_of_samples(a, b);
    std::size_t outside = 0;
    for(std::size_t j = 0; j < samples; ++j)
      if(!point_is_inside(sample(a, b, j, samples - 1))) ++outside;
    return double(outside) / double(samples);
  }

private:
  // one sample per spacing, both ends included
  std::size_t number_of_samples(const Vec3& a, const Vec3& b) const
  { return (std::max)(std::size_t(2), std::size_t(std::ceil((b - a).norm() / m_spacing)) + 1); }
  static Vec3 sample(const Vec3& a, const Vec3& b, std::size_t j, std::size_t last)
  { return a + (double(j) / double(last)) * (b - a); }

  const Neighbor_search<GT>& m_search;
  const std::vector<Vec3>& m_positions;
  const std::vector<Vec3>& m_normals;
  double m_spacing;
  const GT& m_traits;
};

} // namespace internal
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_INTERNAL_INSIDE_TEST_H
