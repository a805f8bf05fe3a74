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
// tree, both from CGAL's Point_set_processing_3, then a repair of the seams where the tree
// flipped part of the surface, and a global outward check.

#include <CGAL/Point_set_skeletonization/internal/pipeline_data.h>
#include <CGAL/Point_set_skeletonization/internal/constants.h>
#include <CGAL/Point_set_skeletonization/internal/conversions.h>
#include <CGAL/Point_set_skeletonization/internal/Neighbor_search.h>
#include <CGAL/Point_set_skeletonization/internal/Disjoint_sets.h>
#include <CGAL/Point_set_skeletonization/internal/parallel_for.h>
#include <CGAL/pca_estimate_normals.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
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
  std::size_t seam_flips = 0;       // normals flipped by repair_orientation_seams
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

// Where two parts pass closer than the reach of the k-NN graph (the crossing of a knot, two
// fingers side by side), CGAL's tree may hop across the gap: the normals of two facing sheets
// lie on parallel lines, so the hop is cheap, and it flips the whole far part. The flip leaves
// a seam on the surface, a curve along which neighbours side by side on one sheet have
// opposite normals. The repair cuts the surface into patches joined by links along the
// surface whose normals agree closely; each link along the surface between two patches then
// votes for the same sign (normals that agree) or for opposite signs (normals that oppose).
// Pairs of patches are joined by their votes, the clearest first, in a union-find with
// parity, and each joined set flips the side with fewer points. Returns the number of normals
// it flipped.
inline std::size_t repair_orientation_seams(const std::vector<Vec3>& positions, const Neighbor_lists& neighbors,
                                            const std::vector<char>& oriented, std::vector<Vec3>& normals)
{
  const std::size_t n = positions.size();
  // the cosine of the two normals of a link along the surface; 0 (no vote) for other links
  auto link_cosine = [&](std::size_t i, std::size_t j)
  {
    if(i == j || !oriented[i] || !oriented[j]) return 0.;
    Vec3 d = positions[j] - positions[i];
    const double length = d.norm();
    if(length == 0) return 0.;
    d /= length;
    if(std::abs(d.dot(normals[i])) > seam_link_tangential || std::abs(d.dot(normals[j])) > seam_link_tangential)
      return 0.;
    return normals[i].dot(normals[j]);
  };

  Disjoint_sets patches(n);
  for(std::size_t i = 0; i < n; ++i)
    for(const std::size_t* it = neighbors.begin(i); it != neighbors.end(i); ++it)
      if(link_cosine(i, *it) > seam_patch_agreement) patches.unite(i, *it);
  // the votes between two patches: agreeing links count +1, opposing ones -1
  std::map<std::pair<std::size_t, std::size_t>, long> votes;
  bool opposing = false;
  for(std::size_t i = 0; i < n; ++i)
    for(const std::size_t* it = neighbors.begin(i); it != neighbors.end(i); ++it)
    {
      const double c = link_cosine(i, *it);
      if(c == 0 || (c < 0 && c >= seam_link_opposite)) continue;
      const std::size_t a = patches.find(i), b = patches.find(*it);
      if(a == b) continue;
      votes[std::minmax(a, b)] += c > 0 ? 1 : -1;
      if(c < 0) opposing = true;
    }
  if(!opposing) return 0;

  std::vector<std::pair<long, std::pair<std::size_t, std::size_t> > > order;
  for(const auto& vote : votes)
    if(std::abs(vote.second) >= long(seam_min_links)) order.push_back({vote.second, vote.first});
  std::sort(order.begin(), order.end(), [](const auto& x, const auto& y)
            { return std::abs(x.first) != std::abs(y.first) ? std::abs(x.first) > std::abs(y.first) : x.second < y.second; });

  // parity union-find over the patch roots: parity[r] is 1 when r's sign is the opposite of
  // its parent's
  std::vector<std::size_t> parent(n), weight(n, 0);
  std::vector<char> parity(n, 0);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  for(std::size_t i = 0; i < n; ++i) if(oriented[i]) ++weight[patches.find(i)];
  auto root_of = [&](std::size_t a, char& sign)
  {
    sign = 0;
    while(parent[a] != a) { sign ^= parity[a]; a = parent[a]; }
    return a;
  };
  for(const auto& vote : order)
  {
    char sa, sb;
    std::size_t ra = root_of(vote.second.first, sa), rb = root_of(vote.second.second, sb);
    if(ra == rb) continue;  // already joined, by clearer votes
    if(weight[ra] < weight[rb]) { std::swap(ra, rb); std::swap(sa, sb); }
    parent[rb] = ra;
    parity[rb] = char(sa ^ sb ^ (vote.first < 0 ? 1 : 0));
    weight[ra] += weight[rb];
  }

  // flip, in each joined set, the points of the sign with fewer points
  std::vector<char> sign(n, 0);
  std::vector<std::size_t> root(n, no_index), opposite(n, 0);
  for(std::size_t i = 0; i < n; ++i)
  {
    if(!oriented[i]) continue;
    root[i] = root_of(patches.find(i), sign[i]);
    if(sign[i]) ++opposite[root[i]];
  }
  std::size_t flipped = 0;
  for(std::size_t i = 0; i < n; ++i)
  {
    if(root[i] == no_index) continue;
    const bool minority = 2 * opposite[root[i]] > weight[root[i]] ? !sign[i] : bool(sign[i]);
    if(minority) { normals[i] = -normals[i]; ++flipped; }
  }
  return flipped;
}

// Each group of points (an object) outwards on its own (orient_outwards); returns whether the
// largest group was flipped.
inline bool orient_groups_outwards(const std::vector<Vec3>& positions, const std::vector<std::vector<std::size_t> >& groups,
                                   std::vector<Vec3>& normals)
{
  bool largest_flipped = false;
  std::size_t largest = 0;
  for(const auto& group : groups)
  {
    if(group.empty()) continue;
    std::vector<Vec3> group_positions, group_normals;
    for(std::size_t i : group) { group_positions.push_back(positions[i]); group_normals.push_back(normals[i]); }
    const bool flipped = orient_outwards(group_positions, std::vector<char>(group.size(), 1), group_normals);
    if(flipped) for(std::size_t i : group) normals[i] = -normals[i];
    if(group.size() > largest) { largest = group.size(); largest_flipped = flipped; }
  }
  return largest_flipped;
}

// Each object (a connected part of the k-NN graph of the oriented points) outwards on its
// own; returns whether the largest one was flipped.
inline bool orient_objects_outwards(const std::vector<Vec3>& positions, const Neighbor_lists& neighbors,
                                    const std::vector<char>& oriented, std::vector<Vec3>& normals)
{
  const std::size_t n = positions.size();
  Disjoint_sets objects(n);
  for(std::size_t i = 0; i < n; ++i)
    for(const std::size_t* it = neighbors.begin(i); it != neighbors.end(i); ++it)
      if(oriented[i] && oriented[*it]) objects.unite(i, *it);
  std::vector<std::size_t> group_of(n, no_index);
  std::vector<std::vector<std::size_t> > groups;
  for(std::size_t i = 0; i < n; ++i)
  {
    if(!oriented[i]) continue;
    std::size_t& g = group_of[objects.find(i)];
    if(g == no_index) { g = groups.size(); groups.emplace_back(); }
    groups[g].push_back(i);
  }
  return orient_groups_outwards(positions, groups, normals);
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
// (propagate_orientation). Then the seams are mended (repair_orientation_seams) and, where
// that flipped normals, each object is made to point outwards again. The trees are sequential
// code: with the parallel tag, `alongside` (if set) runs at the same time on the other cores.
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
  result.flipped_globally = orient_groups_outwards(positions, components, result.normals);
  if(subset.size() < n) propagate_orientation<ConcurrencyTag>(neighbors, result.normals, result.oriented);
  result.seam_flips = repair_orientation_seams(positions, neighbors, result.oriented, result.normals);
  if(result.seam_flips > 0 && orient_objects_outwards(positions, neighbors, result.oriented, result.normals))
    result.flipped_globally = !result.flipped_globally;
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
