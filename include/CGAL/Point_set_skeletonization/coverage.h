// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_POINT_SET_SKELETONIZATION_COVERAGE_H
#define CGAL_POINT_SET_SKELETONIZATION_COVERAGE_H

#if !defined(CGAL_EIGEN3_ENABLED) && !defined(DOXYGEN_RUNNING)
#error "skeleton_coverage needs Eigen (link CGAL::Eigen3_support)"
#endif

#include <CGAL/Point_set_skeletonization/Skeleton.h>
#include <CGAL/Point_set_skeletonization/centredness.h>
#include <CGAL/Point_set_skeletonization/internal/Neighbor_search.h>
#include <CGAL/Point_set_skeletonization/internal/conversions.h>

#include <CGAL/Iterator_range.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief how much of a point cloud a skeleton accounts for, as computed by `skeleton_coverage()`.
struct Skeleton_coverage
{
  /// the share of the input points within two local radii of the skeleton, in [0, 1]
  double coverage = 0;
  /// the 95th percentile of the distance from the input points to the skeleton, relative to the
  /// diagonal of the points' bounding box (infinite for an empty skeleton)
  double reach = 0;
  /// the number of samples of the skeleton that were used
  std::size_t samples = 0;
};

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief measures how much of a point cloud a curve skeleton accounts for: a missed branch
/// leaves its points far from the skeleton, which lowers the coverage and raises the reach.
///
/// The skeleton is sampled at its vertices and along its edges, every half average spacing of
/// the points (the mean distance to the 6 nearest neighbours). The local radius of a sample is
/// its distance to the nearest input point. An input point is covered when its distance to
/// the nearest sample is at most twice that sample's local radius.
///
/// Read both with the topology and a picture: the coverage undervalues sheets (a skeleton in
/// the middle of a leaf has a local radius of about a point spacing) and noisy clouds (noise
/// shrinks the local radius), and a net spread over the surface scores well on reach.
///
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
/// \tparam PointRange a model of `ConstRange` whose iterator type is a `ForwardIterator`
/// \tparam PointMap a model of `ReadablePropertyMap` whose key type is the value type of the
///         iterator of `PointRange` and whose value type is `GT::Point_3`
///
/// \param points the point cloud
/// \param point_map the property map giving the position of each element of `points`
/// \param skeleton the curve skeleton to evaluate
///
/// \returns the coverage and the reach; both 0 when `points` is empty.
template <class GT, class PointRange, class PointMap>
Skeleton_coverage skeleton_coverage(const PointRange& points, PointMap point_map, const Skeleton<GT>& skeleton)
{
  typedef internal::Vec3 Vec3;
  static_assert((std::is_same<typename GT::FT, double>::value), "skeleton_coverage needs a traits class with double as FT");
  const GT traits;
  Skeleton_coverage result;
  std::vector<typename GT::Point_3> cloud;
  std::vector<Vec3> positions;
  for(const auto& element : points)
  {
    cloud.push_back(get(point_map, element));
    positions.push_back(internal::to_vec3(traits, cloud.back()));
  }
  if(positions.empty()) return result;
  if(boost::num_vertices(skeleton) == 0)
  {
    result.reach = std::numeric_limits<double>::infinity();
    return result;
  }
  Vec3 lo = positions.front(), hi = positions.front();
  for(const Vec3& p : positions) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  const double diagonal = (hi - lo).norm();
  const internal::Neighbor_search<GT> search(cloud);
  const double spacing = cloud.size() > 6 ? internal::estimated_average_spacing(search, positions) : 0.;

  std::vector<Vec3> samples;
  for(auto v : CGAL::make_range(boost::vertices(skeleton)))
    samples.push_back(internal::to_vec3(traits, skeleton[v].point));
  const double step = 0.5 * spacing;
  for(auto e : CGAL::make_range(boost::edges(skeleton)))
  {
    const Vec3 a = internal::to_vec3(traits, skeleton[boost::source(e, skeleton)].point);
    const Vec3 b = internal::to_vec3(traits, skeleton[boost::target(e, skeleton)].point);
    const double length = (b - a).norm();
    const std::size_t intervals = step > 0 ? std::size_t(std::ceil(length / step)) : 1;
    for(std::size_t i = 1; i < intervals; ++i) samples.push_back(a + (b - a) * (double(i) / double(intervals)));
  }
  result.samples = samples.size();
  std::vector<double> local_radius(samples.size());
  for(std::size_t s = 0; s < samples.size(); ++s)
    local_radius[s] = (positions[search.nearest(internal::to_point(traits, samples[s]))] - samples[s]).norm();

  const internal::Position_search sample_search(samples);
  std::vector<double> distance(positions.size());
  std::size_t covered = 0;
  for(std::size_t i = 0; i < positions.size(); ++i)
  {
    const std::size_t s = sample_search.nearest(positions[i]);
    distance[i] = (positions[i] - samples[s]).norm();
    if(distance[i] <= 2 * local_radius[s]) ++covered;
  }
  result.coverage = double(covered) / double(positions.size());
  const std::size_t rank = std::size_t(std::ceil(0.95 * double(positions.size()))) - 1;
  std::nth_element(distance.begin(), distance.begin() + std::ptrdiff_t(rank), distance.end());
  result.reach = diagonal > 0 ? distance[rank] / diagonal : 0.;
  return result;
}

} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_COVERAGE_H
