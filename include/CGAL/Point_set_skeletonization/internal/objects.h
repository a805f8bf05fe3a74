// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers


#ifndef CGAL_POINT_SET_SKELETONIZATION_INTERNAL_OBJECTS_H
#define CGAL_POINT_SET_SKELETONIZATION_INTERNAL_OBJECTS_H

// Objects: the connected components of the input points, two points being linked when one
// is among the k nearest of the other and they are closer than a factor times the smaller of
// their spacings. A hole in a surface (missing data) leaves the surface connected around it;
// two shapes further apart than a few spacings are two objects, and the skeleton never links
// them through the air.

#include <CGAL/Point_set_skeletonization/internal/Disjoint_sets.h>
#include <CGAL/Point_set_skeletonization/internal/Neighbor_search.h>
#include <CGAL/Point_set_skeletonization/internal/conversions.h>
#include <CGAL/Point_set_skeletonization/internal/pipeline_data.h>

#include <algorithm>
#include <cstddef>
#include <map>
#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {
namespace internal {

/// the object of every point: the representative of its component (a point index).
inline std::vector<std::size_t> label_objects(const std::vector<Vec3>& positions, const Neighbor_lists& neighbors,
                                              const std::vector<double>& spacing, double link_factor)
{
  const std::size_t n = positions.size();
  Disjoint_sets sets(n);
  for(std::size_t i = 0; i < n; ++i)
    for(const std::size_t* it = neighbors.begin(i); it != neighbors.end(i); ++it)
      if((positions[*it] - positions[i]).norm() <= link_factor * (std::min)(spacing[i], spacing[*it]))
        sets.unite(i, *it);
  std::vector<std::size_t> object(n);
  for(std::size_t i = 0; i < n; ++i) object[i] = sets.find(i);
  return object;
}

/// the object of a point of the skeleton: the most frequent among its `k` nearest input
/// points (ties: the smaller label), so that a stray point inside a tube does not decide.
template <class GT>
std::size_t object_near(const Neighbor_search<GT>& search, const GT& traits, const Vec3& p,
                        const std::vector<std::size_t>& object, std::size_t k)
{
  std::vector<std::size_t> nb;
  search.k_nearest(to_point(traits, p), k, nb);
  std::map<std::size_t, std::size_t> count;
  for(std::size_t q : nb) ++count[object[q]];
  std::size_t best = object[nb.front()], best_count = 0;
  for(const auto& c : count)
    if(c.second > best_count) { best = c.first; best_count = c.second; }
  return best;
}

} // namespace internal
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_INTERNAL_OBJECTS_H
