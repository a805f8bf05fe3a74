// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_POINT_SET_SKELETONIZATION_INTERNAL_REGION_GROWING_CLUSTERING_H
#define CGAL_POINT_SET_SKELETONIZATION_INTERNAL_REGION_GROWING_CLUSTERING_H

// Section 5.2: region growing inside each group reduces the centroids to skeletal points.
// A pass cuts the group into floor(|G|/k) regions of k points walked from a seed; passes
// repeat on the region centres while |G| > k, until the stop rule ends them: the density of
// Eq. (4) below tau (the paper), or points a fraction of the local radius apart (default).

#include <CGAL/Point_set_skeletonization/Parameters.h>
#include <CGAL/Point_set_skeletonization/internal/Neighbor_search.h>
#include <CGAL/Point_set_skeletonization/internal/pipeline_data.h>
#include <CGAL/Point_set_skeletonization/internal/constants.h>
#include <CGAL/Point_set_skeletonization/internal/principal_components.h>

#include <CGAL/assertions.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {
namespace internal {

struct Region_growing_settings
{
  /// `box_volume`: the volume of the frame box of the input (Eq. 4)
  explicit Region_growing_settings(const Parameters& p = Parameters(), double box_volume = 1)
    : number_of_neighbors(p.number_of_neighbors()), density_threshold(p.density_threshold()),
      seed_rule(p.region_seed_rule()), min_regions_per_pass(p.min_regions_per_pass()), box_volume(box_volume),
      stop_rule(p.region_growing_stop()), spacing_factor(p.skeletal_point_spacing())
  {}

  std::size_t number_of_neighbors;   // k
  double density_threshold;          // tau, Eq. (4)
  Region_seed_rule seed_rule;
  std::size_t min_regions_per_pass;  // guard; 0 = paper
  double box_volume;
  Region_growing_stop stop_rule;
  double spacing_factor;             // Spacing rule: stop once points are this many radii apart
};

struct Region_growing_statistics
{
  std::size_t passes = 0;                // total passes over all groups
  std::size_t stopped_by_size = 0, stopped_by_density = 0, stopped_by_guard = 0; // groups, by the rule that ended them
  std::size_t stopped_by_spacing = 0;
  std::size_t kept_small_groups = 0;     // groups with |G| <= k kept as they are
};

namespace region_growing_helpers {

// Groups up to this size are searched by brute force, larger ones with a Kd-tree.
constexpr std::size_t brute_force_limit = 2000;

inline double squared_distance(const Vec3& a, const Vec3& b)
{
  const double dx = a.x() - b.x(), dy = a.y() - b.y(), dz = a.z() - b.z();
  return dx * dx + dy * dy + dz * dz;
}

/// the median; the mean of the two middle values for an even count.
inline double median_of(std::vector<double> v)
{
  if(v.empty()) return 0;
  const std::size_t h = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + h, v.end());
  const double upper = v[h];
  if(v.size() % 2 == 1) return upper;
  const double lower = *std::max_element(v.begin(), v.begin() + h);
  return 0.5 * (lower + upper);
}

inline Vec3 mean_of(const std::vector<Vec3>& points)
{
  Vec3 c = Vec3::Zero();
  for(const Vec3& p : points) c += p;
  return points.empty() ? c : Vec3(c / double(points.size()));
}

/// the mean distance from each point to its nearest other point.
inline double mean_nearest_spacing(const std::vector<Vec3>& points)
{
  const Position_search search(points);
  double sum = 0;
  std::vector<std::size_t> nn;
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    search.k_nearest_of(i, 1, nn);
    if(!nn.empty()) sum += (points[nn[0]] - points[i]).norm();
  }
  return points.empty() ? 0. : sum / double(points.size());
}

/// the density of Eq. (4): |G| / V with V = (4/3 pi r^3) / vol(Box) and r the largest
/// distance from the mean of G to its points; infinite when r = 0.
inline double group_density(const std::vector<Vec3>& points, double box_volume)
{
  if(points.empty()) return 0;
  const Vec3 c = mean_of(points);
  double r2 = 0;
  for(const Vec3& p : points) r2 = (std::max)(r2, squared_distance(p, c));
  const double r = std::sqrt(r2);
  const double V = (4. / 3.) * 3.14159265358979323846 * r * r * r / box_volume;
  if(!(V > 0)) return (std::numeric_limits<double>::infinity)();
  return double(points.size()) / V;
}

/// the principal axis e0 of the points (the eigenvector of the largest covariance eigenvalue).
inline Vec3 principal_axis(const std::vector<Vec3>& points)
{
  return principal_components(points).vectors.col(2);
}

/// the k nearest unprocessed points of a query, ordered by (squared distance, index), so that
/// exact ties go to the lower index. Brute force over the unprocessed list for small groups;
/// otherwise a Kd-tree over the unprocessed points, rebuilt whenever half of its points have
/// been processed, so that the nearest-first scans skip few processed points.
class Unprocessed_neighbors
{
public:
  explicit Unprocessed_neighbors(const std::vector<Vec3>& points)
    : m_points(points), m_processed(points.size(), false), m_unprocessed(points.size()),
      m_use_tree(points.size() > brute_force_limit)
  {
    for(std::size_t i = 0; i < points.size(); ++i) m_unprocessed_list.push_back(i);
    if(m_use_tree) rebuild();
  }

  std::size_t number_of_unprocessed() const { return m_unprocessed; }
  bool is_processed(std::size_t i) const { return m_processed[i]; }

  void mark_processed(std::size_t i)
  {
    CGAL_assertion(!m_processed[i]);
    m_processed[i] = true;
    --m_unprocessed;
    if(m_use_tree)
    {
      ++m_processed_in_tree;
      if(2 * m_processed_in_tree > m_tree_ids.size() && m_unprocessed > 0) rebuild();
    }
  }

  void k_nearest(const Vec3& q, std::size_t k, std::vector<std::size_t>& out)
  {
    out.clear();
    k = (std::min)(k, m_unprocessed);
    if(k == 0) return;
    std::vector<std::pair<double, std::size_t>> candidates;
    if(!m_use_tree)
    {
      compact_list();
      for(std::size_t i : m_unprocessed_list)
        candidates.push_back(std::make_pair(squared_distance(q, m_points[i]), i));
      std::nth_element(candidates.begin(), candidates.begin() + (k - 1), candidates.end());
      candidates.resize(k);
    }
    else
    {
      // Nearest first; past the k-th point, keep the points at exactly its distance so that
      // the tie-break by index below sees every tied point.
      auto search = m_tree->incremental(q);
      double kth = (std::numeric_limits<double>::infinity)();
      for(auto it = search.begin(); it != search.end(); ++it)
      {
        const std::size_t i = m_tree_ids[it->first];
        if(m_processed[i]) continue;
        const double d2 = squared_distance(q, m_points[i]);
        if(candidates.size() >= k && it->second > kth) break;
        candidates.push_back(std::make_pair(d2, i));
        if(candidates.size() == k) kth = it->second;
      }
    }
    std::sort(candidates.begin(), candidates.end());
    for(std::size_t a = 0; a < k; ++a) out.push_back(candidates[a].second);
  }

private:
  void compact_list()
  {
    m_unprocessed_list.erase(std::remove_if(m_unprocessed_list.begin(), m_unprocessed_list.end(),
                                            [&](std::size_t i) { return m_processed[i]; }),
                             m_unprocessed_list.end());
  }

  void rebuild()
  {
    m_tree.reset();
    m_tree_ids.clear();
    for(std::size_t i = 0; i < m_points.size(); ++i)
      if(!m_processed[i]) m_tree_ids.push_back(i);
    m_processed_in_tree = 0;
    m_tree.reset(new Position_search(m_points, m_tree_ids));
  }

  const std::vector<Vec3>& m_points;
  std::vector<bool> m_processed;
  std::size_t m_unprocessed;
  bool m_use_tree;
  std::vector<std::size_t> m_unprocessed_list;
  std::vector<std::size_t> m_tree_ids;
  std::size_t m_processed_in_tree = 0;
  std::unique_ptr<Position_search> m_tree;
};

/// one pass of region growing over a group: regions of k points walked from a seed, each
/// next region grown about the point of the last one farthest from its centre.
class Region_walk
{
public:
  Region_walk(const std::vector<Vec3>& points, std::size_t k)
    : m_points(points), m_k(k), m_search(points), m_mean(mean_of(points)), m_along(points.size())
  {
    // Points ordered along e0 (ties by index); the two ends, skipping processed points, are
    // the extremes of the unprocessed set. The pointers only move inwards: O(n) over the pass.
    const Vec3 e0 = principal_axis(points);
    for(std::size_t i = 0; i < points.size(); ++i) m_along[i] = std::make_pair(e0.dot(points[i] - m_mean), i);
    std::sort(m_along.begin(), m_along.end());
    m_back = points.size();
  }

  /// the regions as lists of indices into the points, sorted, in creation order.
  std::vector<std::vector<std::size_t>> run(Region_seed_rule seed_rule)
  {
    start_region(first_seed(seed_rule));
    while(m_search.number_of_unprocessed() >= m_k)
    {
      // The query is already processed and only serves as the query.
      const std::size_t q = farthest_of_last_region();
      m_search.k_nearest(m_points[q], m_k, m_neighbors);
      Vec3 c;
      double radius;
      centre_and_radius(m_neighbors, c, radius);
      // Jump guard: a region far wider than the typical one spans a gap (e.g. the two sides
      // of a U); restart from the unprocessed extreme along e0 farther from the query.
      if(spans_a_gap(radius))
        start_region(extreme_farther_from(q));
      else
        accept(m_neighbors, false);
    }
    join_residual_points();
    return m_regions;
  }

private:
  // s1: the principal-axis extreme farther from the mean (rotation invariant; the lowest
  // index among equal extreme projections), or the highest point (the paper).
  std::size_t first_seed(Region_seed_rule seed_rule) const
  {
    const std::size_t n = m_points.size();
    std::size_t seed = 0;
    if(seed_rule == Region_seed_rule::Max_z)
    {
      for(std::size_t i = 1; i < n; ++i)
        if(m_points[i].z() > m_points[seed].z()) seed = i;
      return seed;
    }
    std::size_t lo = m_along.front().second, hi = n;
    for(std::size_t a = n; a-- > 0;)
    {
      if(m_along[a].first != m_along.back().first) break;
      hi = m_along[a].second;
    }
    const double dlo = squared_distance(m_points[lo], m_mean), dhi = squared_distance(m_points[hi], m_mean);
    return (dlo > dhi || (dlo == dhi && lo < hi)) ? lo : hi;
  }

  void centre_and_radius(const std::vector<std::size_t>& region, Vec3& c, double& radius) const
  {
    c = Vec3::Zero();
    for(std::size_t i : region) c += m_points[i];
    c /= double(region.size());
    double r2 = 0;
    for(std::size_t i : region) r2 = (std::max)(r2, squared_distance(m_points[i], c));
    radius = std::sqrt(r2);
  }

  void accept(std::vector<std::size_t> region, bool seed_already_processed)
  {
    for(std::size_t a = (seed_already_processed ? 1 : 0); a < region.size(); ++a)
      m_search.mark_processed(region[a]);
    Vec3 c;
    double radius;
    centre_and_radius(region, c, radius);
    std::sort(region.begin(), region.end());
    m_regions.push_back(region);
    m_centres.push_back(c);
    m_sorted_radii.insert(std::upper_bound(m_sorted_radii.begin(), m_sorted_radii.end(), radius), radius);
  }

  // a region started at an unprocessed point: the point and its k-1 nearest unprocessed points
  void start_region(std::size_t s)
  {
    m_search.mark_processed(s);
    m_search.k_nearest(m_points[s], m_k - 1, m_neighbors);
    std::vector<std::size_t> region(1, s);
    region.insert(region.end(), m_neighbors.begin(), m_neighbors.end());
    accept(region, true);
  }

  std::size_t farthest_of_last_region() const
  {
    const std::vector<std::size_t>& last = m_regions.back();
    std::size_t q = last.front();
    double q_d = -1;
    for(std::size_t i : last)
    {
      const double di = squared_distance(m_points[i], m_centres.back());
      if(di > q_d) { q_d = di; q = i; } // region sorted: ties keep the lower index
    }
    return q;
  }

  bool spans_a_gap(double radius) const
  {
    if(m_sorted_radii.size() < 2) return false;
    const std::size_t r = m_sorted_radii.size();
    const double median = (r % 2 == 1) ? m_sorted_radii[r / 2]
                                       : 0.5 * (m_sorted_radii[r / 2 - 1] + m_sorted_radii[r / 2]);
    return radius > region_jump_factor * median;
  }

  std::size_t extreme_farther_from(std::size_t q)
  {
    while(m_front < m_back && m_search.is_processed(m_along[m_front].second)) ++m_front;
    while(m_back > m_front && m_search.is_processed(m_along[m_back - 1].second)) --m_back;
    CGAL_assertion(m_front < m_back);
    std::size_t lo = m_along[m_front].second, hi = m_along[m_back - 1].second;
    for(std::size_t a = m_back - 1; a > m_front; --a) // lowest index among tied maxima
    {
      if(m_along[a - 1].first != m_along[m_back - 1].first) break;
      if(!m_search.is_processed(m_along[a - 1].second)) hi = m_along[a - 1].second;
    }
    const double dlo = squared_distance(m_points[lo], m_points[q]);
    const double dhi = squared_distance(m_points[hi], m_points[q]);
    return (dlo > dhi || (dlo == dhi && lo < hi)) ? lo : hi;
  }

  // Residual points join the region with the closest centre (ties: the earlier region).
  void join_residual_points()
  {
    if(m_search.number_of_unprocessed() == 0) return;
    for(std::size_t i = 0; i < m_points.size(); ++i)
    {
      if(m_search.is_processed(i)) continue;
      std::size_t best = 0;
      double best_d = squared_distance(m_points[i], m_centres[0]);
      for(std::size_t r = 1; r < m_centres.size(); ++r)
      {
        const double dr = squared_distance(m_points[i], m_centres[r]);
        if(dr < best_d) { best_d = dr; best = r; }
      }
      m_regions[best].insert(std::upper_bound(m_regions[best].begin(), m_regions[best].end(), i), i);
    }
  }

  const std::vector<Vec3>& m_points;
  std::size_t m_k;
  Unprocessed_neighbors m_search;
  Vec3 m_mean;
  std::vector<std::pair<double, std::size_t>> m_along;
  std::size_t m_front = 0, m_back = 0;  // m_along[front .. back) may still hold unprocessed points
  std::vector<std::vector<std::size_t>> m_regions;
  std::vector<Vec3> m_centres;
  std::vector<double> m_sorted_radii;   // radii of the accepted regions, sorted
  std::vector<std::size_t> m_neighbors;
};

/// one pass of region growing over `points` (|points| >= k): the regions as lists of indices
/// into `points`, sorted, in creation order.
inline std::vector<std::vector<std::size_t>> grow_regions_once(const std::vector<Vec3>& points,
                                                               std::size_t k,
                                                               Region_seed_rule seed_rule)
{
  if(points.empty() || k == 0) return std::vector<std::vector<std::size_t>>();
  return Region_walk(points, k).run(seed_rule);
}

// A group while region growing reduces it: its current points and the centroids each one
// stands for.
struct Reduced_group
{
  std::vector<Vec3> positions;
  std::vector<std::vector<std::size_t>> members;
};

// The size of the regions of the next pass, or 0 when the group is done, with the rule that
// stopped it counted in `stats`; `last_pass` is set when that pass ends the group.
inline std::size_t next_region_size(const Reduced_group& group, std::size_t passes, double group_radius,
                                    const Region_growing_settings& settings, std::size_t k,
                                    Region_growing_statistics& stats, bool& last_pass)
{
  const std::size_t n = group.positions.size();
  last_pass = false;
  if(n <= k)
  {
    ++stats.stopped_by_size;
    if(passes == 0) ++stats.kept_small_groups;
    return 0;
  }
  // The first pass always runs: the stop rules only say when to stop iterating.
  if(passes > 0 && settings.stop_rule == Region_growing_stop::Density &&
     group_density(group.positions, settings.box_volume) < settings.density_threshold)
  {
    ++stats.stopped_by_density;
    return 0;
  }
  // Spacing rule: a pass multiplies the spacing by about k, so the last pass uses smaller
  // regions that land on the target spacing instead of overshooting it.
  std::size_t region_size = k;
  if(settings.stop_rule == Region_growing_stop::Spacing)
  {
    const double spacing = mean_nearest_spacing(group.positions);
    const double target = settings.spacing_factor * group_radius;
    if(spacing >= target)
    {
      ++stats.stopped_by_spacing;
      return 0;
    }
    if(spacing * double(k) > target)
    {
      region_size = std::size_t(std::lround(target / spacing));
      if(region_size < 2)
      {
        ++stats.stopped_by_spacing;
        return 0;
      }
      last_pass = true;
    }
  }
  if(n / k < settings.min_regions_per_pass)
  {
    ++stats.stopped_by_guard;
    return 0;
  }
  return region_size;
}

// Each region becomes one point, at the mean of its points, standing for all their centroids.
inline void merge_regions(const std::vector<std::vector<std::size_t>>& regions, Reduced_group& group)
{
  Reduced_group merged;
  for(const std::vector<std::size_t>& region : regions)
  {
    Vec3 c = Vec3::Zero();
    std::vector<std::size_t> union_of_members;
    for(std::size_t i : region)
    {
      c += group.positions[i];
      union_of_members.insert(union_of_members.end(), group.members[i].begin(), group.members[i].end());
    }
    std::sort(union_of_members.begin(), union_of_members.end());
    merged.positions.push_back(c / double(region.size()));
    merged.members.push_back(std::move(union_of_members));
  }
  group = std::move(merged);
}

// Passes of region growing over one group until a stop rule ends it; returns the passes.
inline std::size_t reduce_group(Reduced_group& group, double group_radius, const Region_growing_settings& settings,
                                std::size_t k, Region_growing_statistics& stats)
{
  std::size_t passes = 0;
  bool last_pass = false;
  while(!last_pass)
  {
    const std::size_t region_size = next_region_size(group, passes, group_radius, settings, k, stats, last_pass);
    if(region_size == 0) break;
    merge_regions(grow_regions_once(group.positions, region_size, settings.seed_rule), group);
    ++passes;
    if(last_pass) ++stats.stopped_by_spacing;
  }
  return passes;
}

} // namespace region_growing_helpers

/// reduces the centroids of every group to skeletal points by the region growing of
/// Section 5.2. `group_labels[i]` is the group of `centroids[i]`. The output is ordered by
/// group, then by creation order; the members of every point are sorted.
inline std::vector<Skeletal_point> grow_regions(const std::vector<Centroid>& centroids,
                                                const std::vector<std::size_t>& group_labels,
                                                const Region_growing_settings& settings,
                                                Region_growing_statistics* statistics = nullptr)
{
  namespace h = region_growing_helpers;
  CGAL_precondition(group_labels.size() == centroids.size());
  CGAL_precondition(settings.box_volume > 0);

  Region_growing_statistics stats;
  std::vector<Skeletal_point> output;
  const std::size_t k = (std::max)(settings.number_of_neighbors, std::size_t(1));

  // Groups in increasing label order, members in increasing index order.
  std::vector<std::pair<std::size_t, std::size_t>> by_group(centroids.size());
  for(std::size_t i = 0; i < centroids.size(); ++i) by_group[i] = std::make_pair(group_labels[i], i);
  std::sort(by_group.begin(), by_group.end());

  std::size_t begin = 0;
  while(begin < by_group.size())
  {
    const std::size_t label = by_group[begin].first;
    std::size_t end = begin;
    while(end < by_group.size() && by_group[end].first == label) ++end;

    h::Reduced_group group;
    std::vector<double> group_steps;
    for(std::size_t a = begin; a < end; ++a)
    {
      const std::size_t c = by_group[a].second;
      group.positions.push_back(centroids[c].position);
      group.members.push_back(std::vector<std::size_t>(1, c));
      group_steps.push_back(centroids[c].step);
    }
    stats.passes += h::reduce_group(group, h::median_of(group_steps), settings, k, stats);

    for(std::size_t a = 0; a < group.positions.size(); ++a)
    {
      Skeletal_point sp;
      sp.position = group.positions[a];
      sp.group = label;
      sp.moved = group.members[a].size() >= 2;
      std::vector<double> steps;
      for(std::size_t i : group.members[a]) steps.push_back(centroids[i].step);
      sp.radius = h::median_of(steps);
      sp.members = std::move(group.members[a]);
      output.push_back(std::move(sp));
    }
    begin = end;
  }

  if(statistics != nullptr) *statistics = stats;
  return output;
}

} // namespace internal
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_INTERNAL_REGION_GROWING_CLUSTERING_H
