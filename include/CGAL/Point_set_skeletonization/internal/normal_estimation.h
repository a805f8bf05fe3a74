// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_POINT_SET_SKELETONIZATION_INTERNAL_NORMAL_ESTIMATION_H
#define CGAL_POINT_SET_SKELETONIZATION_INTERNAL_NORMAL_ESTIMATION_H

// Section 4.2 (a): unoriented normals by PCA and their orientation by a minimum spanning
// tree, both from CGAL's Point_set_processing_3, then a global outward check.

#include <CGAL/Point_set_skeletonization/internal/pipeline_data.h>
#include <CGAL/Point_set_skeletonization/internal/constants.h>
#include <CGAL/Point_set_skeletonization/internal/conversions.h>
#include <CGAL/Point_set_skeletonization/internal/Neighbor_search.h>
#include <CGAL/Point_set_skeletonization/internal/parallel_for.h>
#include <CGAL/pca_estimate_normals.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {
namespace internal {

struct Normal_estimation_result
{
  std::vector<Vec3> normals;        // unit, outward where oriented
  std::vector<char> oriented;       // 0 for the points that the MST did not reach
  bool flipped_globally = false;
};

// The fraction of neighbour pairs whose normals point to opposite sides: near 0 for
// consistently oriented normals, near 1/2 for normals of random sign.
inline double normal_inconsistency(const std::vector<Vec3>& normals, const Neighbor_lists& neighbors)
{
  std::size_t opposite = 0, pairs = 0;
  for(std::size_t i = 0; i < normals.size(); ++i)
    for(const std::size_t* it = neighbors.begin(i); it != neighbors.end(i); ++it)
    {
      ++pairs;
      if(normals[i].dot(normals[*it]) < 0) ++opposite;
    }
  return pairs == 0 ? 0. : double(opposite) / double(pairs);
}

// Flips all normals if they point inwards, by the divergence theorem: for a closed surface
// with outward normals, sum (p - c).N > 0. Returns whether it flipped them.
inline bool orient_outwards(const std::vector<Vec3>& positions, const std::vector<char>& oriented,
                            std::vector<Vec3>& normals)
{
  Vec3 c = Vec3::Zero();
  for(const Vec3& p : positions) c += p;
  c /= double(positions.size());
  double flux = 0;
  for(std::size_t i = 0; i < positions.size(); ++i)
    if(oriented[i]) flux += (positions[i] - c).dot(normals[i]);
  if(flux >= 0) return false;
  for(Vec3& v : normals) v = -v;
  return true;
}

// Orients the points not yet oriented in waves: in each wave, a point with an oriented
// neighbour (of the previous waves) takes the sign of its nearest such neighbour whose
// normal is within 30 degrees of its own line, or of its nearest one if none is. The
// nearest-first choice keeps a point on its own sheet where two sheets are close, like the
// tree's graph. Each wave reads only earlier waves, so the result does not depend on threads.
template <class ConcurrencyTag>
void propagate_orientation(const Neighbor_lists& neighbors, std::vector<Vec3>& normals, std::vector<char>& oriented)
{
  const std::size_t n = normals.size();
  const double similar = std::cos(propagation_similar_angle * 3.14159265358979323846 / 180.);
  std::vector<char> next = oriented;
  for(bool changed = true; changed;)
  {
    parallel_for<ConcurrencyTag>(n, [&](std::size_t i)
    {
      if(oriented[i] || normals[i].squaredNorm() == 0) return;
      std::size_t source = no_index;
      for(const std::size_t* it = neighbors.begin(i); it != neighbors.end(i); ++it)
      {
        if(!oriented[*it]) continue;
        if(source == no_index) source = *it;
        if(std::abs(normals[*it].dot(normals[i])) >= similar) { source = *it; break; }
      }
      if(source == no_index) return;
      if(normals[source].dot(normals[i]) < 0) normals[i] = -normals[i];
      next[i] = 1;
    });
    changed = next != oriented;
    oriented = next;
  }
}

// The points that CGAL's minimum spanning tree orients: every point, or, from 10 000 points
// on, every `step`-th point of the internal (Morton) order, an evenly spread subset; never
// more than `max_points`.
inline std::vector<std::size_t> orientation_subset(std::size_t n, std::size_t step, std::size_t max_points)
{
  std::size_t target = n >= 10000 && step > 1 ? n / step : n;
  target = (std::min)(target, max_points);
  std::vector<std::size_t> subset;
  if(target >= n)
  {
    subset.resize(n);
    std::iota(subset.begin(), subset.end(), std::size_t(0));
    return subset;
  }
  for(std::size_t i = 0; i < n; ++i)
    if((i + 1) * target / n > i * target / n) subset.push_back(i);
  return subset;
}

// Orients `normals` (unit or zero) consistently with CGAL's minimum spanning tree, each
// object by its own tree, then each object outwards. The trees orient the points of
// orientation_subset(), and the others are oriented in waves from them
// (propagate_orientation). The trees are sequential code: with the parallel tag,
// `alongside` (if set) runs at the same time on the other cores.
template <class ConcurrencyTag, class GT>
void orient_normals(const std::vector<typename GT::Point_3>& points, const std::vector<Vec3>& positions,
                    const Neighbor_lists& neighbors, std::size_t k_geom, std::size_t step, std::size_t max_points,
                    const GT& traits, const std::function<void()>& alongside, Normal_estimation_result& result)
{
  typedef typename GT::Vector_3 Vector;
  const std::size_t n = points.size();
  const std::vector<std::size_t> subset = orientation_subset(n, step, max_points);

  std::vector<Vector> normals(n, Vector(0, 0, 0));
  for(std::size_t i : subset) normals[i] = to_vector(traits, result.normals[i]);
  auto np = CGAL::parameters::point_map(CGAL::make_property_map(points))
                             .normal_map(CGAL::make_property_map(normals)).geom_traits(traits);
  // The tree orients the component of its k-NN graph that holds the highest point; the
  // points it did not reach (another object, apart by more than the k-NN distance) are
  // oriented by another tree, one object after the other. mst_orient_normals reorders the
  // range it gets: it gets index vectors, and the maps keyed by index keep the results.
  std::vector<std::vector<std::size_t> > components;
  run_concurrently<ConcurrencyTag>([&]
  {
    std::vector<std::size_t> remaining = subset;
    while(remaining.size() > k_geom)
    {
      std::vector<std::size_t> indices = remaining;
      const auto first_unoriented = CGAL::mst_orient_normals(indices, static_cast<unsigned int>(k_geom), np);
      if(first_unoriented == indices.begin()) break;
      components.emplace_back(indices.begin(), first_unoriented);
      remaining.assign(first_unoriented, indices.end());
    }
  }, [&] { if(alongside) alongside(); });

  result.oriented.assign(n, 0);
  for(const auto& component : components)
    for(std::size_t i : component) result.oriented[i] = 1;
  for(std::size_t i : subset)
  {
    const Vec3 v = to_vec3(traits, normals[i]);
    const double len = v.norm();
    result.normals[i] = len > 0 ? Vec3(v / len) : Vec3::Zero();
    if(len == 0) result.oriented[i] = 0;
  }
  // each object outwards on its own
  std::size_t largest = 0;
  for(const auto& component : components)
  {
    std::vector<Vec3> component_positions;
    std::vector<Vec3> component_normals;
    for(std::size_t i : component)
    {
      component_positions.push_back(positions[i]);
      component_normals.push_back(result.normals[i]);
    }
    const bool flipped = orient_outwards(component_positions, std::vector<char>(component.size(), 1), component_normals);
    if(flipped)
      for(std::size_t i : component) result.normals[i] = -result.normals[i];
    if(component.size() > largest) { largest = component.size(); result.flipped_globally = flipped; }
  }
  if(subset.size() < n) propagate_orientation<ConcurrencyTag>(neighbors, result.normals, result.oriented);
}

// PCA normals, then orient_normals (with `alongside`). `callback` follows CGAL's convention:
// it returns false to stop; the estimation then returns false and the result must not be
// used.
template <class ConcurrencyTag, class GT>
bool estimate_oriented_normals(const std::vector<typename GT::Point_3>& points,
                               const std::vector<Vec3>& positions,
                               const Neighbor_lists& neighbors, std::size_t k_geom, std::size_t step,
                               std::size_t max_points, const GT& traits, const std::function<bool(double)>& callback,
                               const std::function<void()>& alongside, Normal_estimation_result& result)
{
  typedef typename GT::Vector_3 Vector;
  const std::size_t n = points.size();
  std::vector<Vector> normals(n, Vector(0, 0, 0));
  std::vector<std::size_t> indices(n);
  std::iota(indices.begin(), indices.end(), std::size_t(0));
  bool go_on = true;
  auto np = CGAL::parameters::point_map(CGAL::make_property_map(points))
                             .normal_map(CGAL::make_property_map(normals)).geom_traits(traits);
  if(callback)
    CGAL::pca_estimate_normals<ConcurrencyTag>(indices, static_cast<unsigned int>(k_geom),
      np.callback([&](double f) { go_on = callback(f); return go_on; }));
  else
    CGAL::pca_estimate_normals<ConcurrencyTag>(indices, static_cast<unsigned int>(k_geom), np);
  if(!go_on) return false;
  result.normals.resize(n);
  for(std::size_t i = 0; i < n; ++i) result.normals[i] = to_vec3(traits, normals[i]);
  orient_normals<ConcurrencyTag>(points, positions, neighbors, k_geom, step, max_points, traits, alongside, result);
  return true;
}

} // namespace internal
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_INTERNAL_NORMAL_ESTIMATION_H
