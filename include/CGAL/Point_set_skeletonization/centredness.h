// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_POINT_SET_SKELETONIZATION_CENTREDNESS_H
#define CGAL_POINT_SET_SKELETONIZATION_CENTREDNESS_H

#if !defined(CGAL_EIGEN3_ENABLED) && !defined(DOXYGEN_RUNNING)
#error "centredness needs Eigen (link CGAL::Eigen3_support)"
#endif

#include <CGAL/Point_set_skeletonization/Skeleton.h>
#include <CGAL/Point_set_skeletonization/internal/Neighbor_search.h>
#include <CGAL/Point_set_skeletonization/internal/conversions.h>
#include <CGAL/Point_set_skeletonization/internal/pipeline_data.h>

#include <CGAL/assertions.h>
#include <CGAL/property_map.h>

#include <boost/graph/adjacency_list.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <set>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief how `centredness()` treats the samples that fall on junctions of the skeleton.
enum class Centredness_junction_rule {
  /// the rule of Figure 29 of the paper: the value of a junction sample is the mean of the
  /// values of its neighbouring samples, one in each branch that meets at the junction.
  Branch_average,
  /// junction samples are left out of the average.
  Exclude
};

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief the settings of `centredness()`, the quantitative centredness criterion of
/// Section 7.2 of the paper.
///
/// Each getter returns the value, and the setter of the same name sets it and returns
/// `*this`, so that settings chain: `Centredness_options().number_of_rays(36)`.
class Centredness_options
{
public:
  /// the number of samples placed along the whole skeleton when `sampling_step()` is 0:
  /// the step is then the total length of the skeleton divided by this number.
  /// %Default: 200. Range: at least 1.
  std::size_t number_of_samples() const { return m_number_of_samples; }
  /// sets `number_of_samples()` and returns `*this`. \pre `n >= 1`
  Centredness_options& number_of_samples(std::size_t n) { CGAL_precondition(n >= 1); m_number_of_samples = n; return *this; }

  /// the arc length between consecutive samples along each branch of the skeleton, in the
  /// unit of the coordinates; 0 derives it from `number_of_samples()`.
  /// The paper samples the skeleton "uniformly" without giving the step.
  /// %Default: 0. Range: non-negative.
  double sampling_step() const { return m_sampling_step; }
  /// sets `sampling_step()` and returns `*this`. \pre `v >= 0`
  Centredness_options& sampling_step(double v) { CGAL_precondition(v >= 0); m_sampling_step = v; return *this; }

  /// the largest angle, in degrees, between the line from the sample to an input point and the
  /// plane perpendicular to the skeleton at the sample, for the point to count as lying in that
  /// plane. This is the threshold φ of Section 7.2 of the paper.
  /// %Default: 10. Range: (0, 90).
  double plane_angle_tolerance() const { return m_plane_angle; }
  /// sets `plane_angle_tolerance()` and returns `*this`. \pre `v > 0 && v < 90`
  Centredness_options& plane_angle_tolerance(double v) { CGAL_precondition(v > 0 && v < 90); m_plane_angle = v; return *this; }

  /// the number of rays emitted uniformly from each sample in its plane. Ray `i` and ray
  /// `i + number_of_rays()/2` are opposite; each ray owns the angular sector of width
  /// 360°/`number_of_rays()` around it. The paper does not give the number.
  /// %Default: 72 (one ray every 5°). Range: even, at least 4.
  std::size_t number_of_rays() const { return m_number_of_rays; }
  /// sets `number_of_rays()` and returns `*this`. \pre `n >= 4` and `n` is even
  Centredness_options& number_of_rays(std::size_t n) { CGAL_precondition(n >= 4 && n % 2 == 0); m_number_of_rays = n; return *this; }

  /// the distance within which a ray meets an input point of the plane, in the unit of the
  /// coordinates; 0 means the average spacing h of the points (the mean distance to their 6
  /// nearest neighbours, estimated on at most 2000 of them). A ray meets a point P of the plane
  /// when P lies in the ray's angular sector or within this distance of the ray, so that a ray
  /// cannot slip between the samples of a surface where the band of the plane holds few points
  /// (thin parts: a sector of a tube of radius r holds about 0.03 ρ r² points, ρ the density).
  /// The paper does not say how a ray meets a point cloud. %Default: 0. Range: non-negative.
  double hit_radius() const { return m_hit_radius; }
  /// sets `hit_radius()` and returns `*this`. \pre `v >= 0`
  Centredness_options& hit_radius(double v) { CGAL_precondition(v >= 0); m_hit_radius = v; return *this; }

  /// bounds the search for the intersections of rays that hit nothing nearby (holes, open
  /// scans): once half of the rays of a sample have hit the point cloud, the search stops at
  /// this multiple of the median distance of the hits so far, and the remaining rays have no
  /// intersection. Not in the paper. %Default: 6. Range: at least 1.
  double search_radius_factor() const { return m_search_factor; }
  /// sets `search_radius_factor()` and returns `*this`. \pre `v >= 1`
  Centredness_options& search_radius_factor(double v) { CGAL_precondition(v >= 1); m_search_factor = v; return *this; }

  /// the largest distance from a sample to an intersection point, in the unit of the
  /// coordinates; 0 means no bound. Not in the paper. %Default: 0. Range: non-negative.
  double max_ray_length() const { return m_max_ray_length; }
  /// sets `max_ray_length()` and returns `*this`. \pre `v >= 0`
  Centredness_options& max_ray_length(double v) { CGAL_precondition(v >= 0); m_max_ray_length = v; return *this; }

  /// what happens at the junctions of the skeleton.
  /// %Default: `Centredness_junction_rule::Branch_average` (Figure 29 of the paper).
  Centredness_junction_rule junction_rule() const { return m_junction_rule; }
  /// sets `junction_rule()` and returns `*this`.
  Centredness_options& junction_rule(Centredness_junction_rule v) { m_junction_rule = v; return *this; }

private:
  std::size_t m_number_of_samples = 200;
  double m_sampling_step = 0;
  double m_plane_angle = 10;
  std::size_t m_number_of_rays = 72;
  double m_search_factor = 6;
  double m_max_ray_length = 0;
  double m_hit_radius = 0;
  Centredness_junction_rule m_junction_rule = Centredness_junction_rule::Branch_average;
};

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief the kind of a sample of `centredness()`.
enum class Centredness_sample_kind {
  Branch,   ///< a sample inside a branch (or on a cycle without junction)
  Endpoint, ///< the end vertex of a terminal branch (a vertex of degree 1)
  Junction  ///< a vertex of degree at least 3 (Figure 29 of the paper)
};

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief one sample of the skeleton and its centredness degree, as computed by `centredness()`.
/// \tparam GT a model of `PointSetSkeletonizationTraits`
template <class GT>
struct Centredness_sample
{
  /// the position O_m of the sample on the skeleton
  typename GT::Point_3 position;
  /// the unit skeletal direction at the sample (the null vector for junctions)
  typename GT::Vector_3 direction;
  /// the kind of the sample
  Centredness_sample_kind kind = Centredness_sample_kind::Branch;
  /// the index of the branch the sample lies on (for a junction: its first branch)
  std::size_t branch = 0;
  /// the number of rays that hit an input point
  std::size_t hits = 0;
  /// the number of pairs of opposite rays that both hit an input point
  std::size_t pairs = 0;
  /// whether the sample has a centredness degree (at least one pair, or, for a junction,
  /// at least one neighbouring sample with a degree)
  bool is_defined = false;
  /// the centredness degree of the sample: the mean of l_min / l_max over its pairs, or
  /// the mean of the degrees of `neighbors` for a junction
  double value = 0;
  /// for a junction: the indices of the neighbouring samples, one per branch end at the junction
  std::vector<std::size_t> neighbors;
};

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief the per-sample details of a `centredness()` evaluation.
/// \tparam GT a model of `PointSetSkeletonizationTraits`
template <class GT>
struct Centredness_details
{
  /// every sample, in the order of the branches
  std::vector<Centredness_sample<GT> > samples;
  /// the step used along the branches
  double step = 0;
  /// the hit radius used (see `Centredness_options::hit_radius()`)
  double hit_radius = 0;
  /// the number of branches (paths between vertices of degree other than 2, and cycles)
  std::size_t branches = 0;
  /// the number of samples whose degree enters the average
  std::size_t samples_used = 0;
  /// the centredness degree of the skeleton, also returned by `centredness()`
  double value = 0;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// A branch: a path between two vertices of degree other than 2 (through vertices of degree 2),
// or a cycle of degree-2 vertices (cyclic, first vertex repeated at the end).
struct Skeleton_branch
{
  std::vector<std::size_t> vertices;
  bool cyclic = false;
};

// the distinct neighbours of every vertex, self-loops ignored
template <class Graph>
std::vector<std::vector<std::size_t> > simple_adjacency(const Graph& g)
{
  std::vector<std::vector<std::size_t> > adjacency(boost::num_vertices(g));
  typename boost::graph_traits<Graph>::edge_iterator e, e_end;
  for(boost::tie(e, e_end) = boost::edges(g); e != e_end; ++e)
  {
    const std::size_t a = std::size_t(boost::source(*e, g)), b = std::size_t(boost::target(*e, g));
    if(a == b) continue;
    adjacency[a].push_back(b);
    adjacency[b].push_back(a);
  }
  for(auto& row : adjacency)
  {
    std::sort(row.begin(), row.end());
    row.erase(std::unique(row.begin(), row.end()), row.end());
  }
  return adjacency;
}

// splits a graph, given by its simple adjacency, into branches (deterministic: index order)
inline std::vector<Skeleton_branch> split_into_branches(const std::vector<std::vector<std::size_t> >& adjacency)
{
  std::vector<Skeleton_branch> branches;
  std::set<std::pair<std::size_t, std::size_t> > visited;
  auto key = [](std::size_t a, std::size_t b) { return std::make_pair((std::min)(a, b), (std::max)(a, b)); };
  auto other = [&](std::size_t v, std::size_t from) { return adjacency[v][0] == from ? adjacency[v][1] : adjacency[v][0]; };
  // the branch from `start` through `first`, along vertices of degree 2 up to a vertex of
  // another degree (an open branch) or back to `start` (a cycle, whose vertices all have degree 2)
  auto walk = [&](std::size_t start, std::size_t first, bool cyclic)
  {
    Skeleton_branch branch;
    branch.cyclic = cyclic;
    branch.vertices.push_back(start);
    visited.insert(key(start, first));
    std::size_t previous = start, current = first;
    while(current != start && adjacency[current].size() == 2)
    {
      branch.vertices.push_back(current);
      const std::size_t next = other(current, previous);
      visited.insert(key(current, next));
      previous = current;
      current = next;
    }
    branch.vertices.push_back(current);
    return branch;
  };
  const std::size_t n = adjacency.size();
  for(std::size_t v = 0; v < n; ++v)
  {
    if(adjacency[v].size() == 2 || adjacency[v].empty()) continue;
    for(std::size_t w : adjacency[v])
      if(!visited.count(key(v, w))) branches.push_back(walk(v, w, false));
  }
  for(std::size_t v = 0; v < n; ++v)
    if(adjacency[v].size() == 2 && !visited.count(key(v, adjacency[v][0])))
      branches.push_back(walk(v, adjacency[v][0], true));
  return branches;
}

// the point at arc length s of a polyline with cumulative lengths `cumulative`
inline Vec3 point_at_arc_length(const std::vector<Vec3>& polyline, const std::vector<double>& cumulative, double s)
{
  if(s <= 0) return polyline.front();
  if(s >= cumulative.back()) return polyline.back();
  const std::size_t i = std::size_t(std::upper_bound(cumulative.begin(), cumulative.end(), s) - cumulative.begin());
  const double length = cumulative[i] - cumulative[i - 1];
  const double t = length > 0 ? (s - cumulative[i - 1]) / length : 0.;
  return polyline[i - 1] + t * (polyline[i] - polyline[i - 1]);
}

struct Ray_evaluation
{
  std::size_t hits = 0;
  std::size_t pairs = 0;
  double value = 0;
};

// Section 7.2 at one sample: among the points within the angle tolerance of the plane, the
// first one (nearest to the sample) met by each ray: a ray meets a point when the point lies in
// the ray's sector or within `hit_radius` of the ray. Then l_min / l_max over opposite rays.
template <class GT>
Ray_evaluation evaluate_rays(const Neighbor_search<GT>& search, const std::vector<Vec3>& positions,
                             const Vec3& origin, const Vec3& direction, const Centredness_options& options,
                             double hit_radius, double tiny)
{
  Ray_evaluation result;
  const double norm = direction.norm();
  if(!(norm > 0)) return result;
  const Vec3 t = direction / norm;
  Vec3 helper = std::abs(t[0]) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  const Vec3 e1 = t.cross(helper).normalized();
  const Vec3 e2 = t.cross(e1);

  const std::size_t rays = options.number_of_rays();
  const double pi = 3.14159265358979323846;
  const double width = 2 * pi / double(rays);            // ray i points at -pi + (i + 1/2) width
  const double sin_tolerance = std::sin(options.plane_angle_tolerance() * pi / 180.);
  const double limit = options.max_ray_length() > 0 ? options.max_ray_length() : (std::numeric_limits<double>::max)();
  std::vector<double> hit(rays, -1.);
  std::vector<double> filled_distances;
  filled_distances.reserve(rays);
  double adaptive_limit = (std::numeric_limits<double>::max)();

  const typename GT::Point_3 query = to_point(GT(), origin);
  auto scan = search.incremental(query);
  for(auto it = scan.begin(); it != scan.end(); ++it)
  {
    const double d = std::sqrt(CGAL::to_double(it->second));
    if(d > limit || d > adaptive_limit) break;
    if(d <= tiny) continue;
    const Vec3 v = positions[it->first] - origin;
    const double along = v.dot(t);
    if(std::abs(along) > sin_tolerance * d) continue;     // not in the plane (angle >= tolerance)
    const double x = v.dot(e1), y = v.dot(e2);
    const double angle = std::atan2(y, x);                 // in [-pi, pi]
    const double projected = std::sqrt(x * x + y * y);
    // the rays whose direction is within `reach` of the point's: its sector, or the rays that
    // pass within hit_radius of it
    const double reach = projected > hit_radius ? (std::max)(0.5 * width, std::asin(hit_radius / projected)) : 0.5 * pi;
    const long first = long(std::ceil((angle - reach + pi) / width - 0.5));
    const long last = long(std::floor((angle + reach + pi) / width - 0.5));
    bool added = false;
    for(long k = first; k <= last && k < first + long(rays); ++k)
    {
      const std::size_t ray = std::size_t(((k % long(rays)) + long(rays)) % long(rays));
      if(hit[ray] >= 0) continue;                         // not the first point met by this ray
      hit[ray] = d;
      filled_distances.push_back(d);
      added = true;
    }
    if(filled_distances.size() == rays) break;
    if(added && 2 * filled_distances.size() >= rays)
    {
      std::vector<double> copy = filled_distances;
      std::nth_element(copy.begin(), copy.begin() + std::ptrdiff_t(copy.size() / 2), copy.end());
      adaptive_limit = options.search_radius_factor() * copy[copy.size() / 2];
    }
  }

  result.hits = filled_distances.size();
  double sum = 0;
  for(std::size_t i = 0; i < rays / 2; ++i)
  {
    const double a = hit[i], b = hit[i + rays / 2];
    if(a < 0 || b < 0) continue;
    sum += (std::min)(a, b) / (std::max)(a, b);
    ++result.pairs;
  }
  if(result.pairs > 0) result.value = sum / double(result.pairs);
  return result;
}

// the polylines of the branches and their cumulative arc lengths
struct Branch_polylines
{
  std::vector<std::vector<Vec3> > points;
  std::vector<std::vector<double> > cumulative;
  double total_length = 0;
};

inline Branch_polylines branch_polylines(const std::vector<Skeleton_branch>& branches,
                                         const std::vector<Vec3>& vertex_position)
{
  Branch_polylines polylines;
  polylines.points.resize(branches.size());
  polylines.cumulative.resize(branches.size());
  for(std::size_t b = 0; b < branches.size(); ++b)
  {
    std::vector<Vec3>& points = polylines.points[b];
    std::vector<double>& cumulative = polylines.cumulative[b];
    for(std::size_t v : branches[b].vertices) points.push_back(vertex_position[v]);
    cumulative.push_back(0.);
    for(std::size_t i = 1; i < points.size(); ++i)
      cumulative.push_back(cumulative.back() + (points[i] - points[i - 1]).norm());
    polylines.total_length += cumulative.back();
  }
  return polylines;
}

// the average spacing: mean distance to the 6 nearest neighbours, on at most 2000 points
template <class GT>
double estimated_average_spacing(const Neighbor_search<GT>& search, const std::vector<Vec3>& positions)
{
  const std::size_t stride = (std::max)(std::size_t(1), positions.size() / 2000);
  std::vector<std::size_t> neighbors;
  double sum = 0;
  std::size_t count = 0;
  for(std::size_t i = 0; i < positions.size(); i += stride)
  {
    search.k_nearest_of(i, 6, neighbors);
    for(std::size_t j : neighbors) { sum += (positions[j] - positions[i]).norm(); ++count; }
  }
  return count > 0 ? sum / double(count) : 0.;
}

// The samples of each branch, in order along it: its end vertices (one sample per vertex,
// shared by the branches that meet there) and the interior samples, uniform by arc length.
// Adds them to `details.samples` (kind and branch) and their positions to `sample_position`.
template <class GT>
std::vector<std::vector<std::size_t> >
place_samples(const std::vector<Skeleton_branch>& branches, const Branch_polylines& polylines,
              const std::vector<Vec3>& vertex_position, const std::vector<std::vector<std::size_t> >& adjacency,
              double step, Centredness_details<GT>& details, std::vector<Vec3>& sample_position)
{
  std::vector<std::size_t> vertex_sample(vertex_position.size(), no_index);
  std::vector<std::vector<std::size_t> > branch_samples(branches.size());
  auto new_sample = [&](const Vec3& p, Centredness_sample_kind kind, std::size_t branch)
  {
    Centredness_sample<GT> s;
    s.kind = kind;
    s.branch = branch;
    details.samples.push_back(s);
    sample_position.push_back(p);
    return details.samples.size() - 1;
  };
  for(std::size_t b = 0; b < branches.size(); ++b)
  {
    const double length = polylines.cumulative[b].back();
    const std::size_t minimum = branches[b].cyclic ? 3 : 2;
    const std::size_t intervals = (std::max)(minimum, std::size_t(std::lround(step > 0 ? length / step : 0.)));
    std::vector<std::size_t>& list = branch_samples[b];
    const std::size_t last = branches[b].cyclic ? intervals - 1 : intervals;
    for(std::size_t k = 0; k <= last; ++k)
    {
      const bool end = !branches[b].cyclic && (k == 0 || k == intervals);
      if(end)
      {
        const std::size_t v = k == 0 ? branches[b].vertices.front() : branches[b].vertices.back();
        if(vertex_sample[v] == no_index)
          vertex_sample[v] = new_sample(vertex_position[v],
                                        adjacency[v].size() == 1 ? Centredness_sample_kind::Endpoint
                                                                 : Centredness_sample_kind::Junction, b);
        list.push_back(vertex_sample[v]);
      }
      else
        list.push_back(new_sample(point_at_arc_length(polylines.points[b], polylines.cumulative[b],
                                                      length * double(k) / double(intervals)),
                                  Centredness_sample_kind::Branch, b));
    }
  }
  return branch_samples;
}

// The skeletal direction at each sample but the junctions: from the previous to the next
// sample of its branch (to the next one at an end); zero at the junctions.
template <class GT>
std::vector<Vec3> sample_directions(const std::vector<Skeleton_branch>& branches,
                                    const std::vector<std::vector<std::size_t> >& branch_samples,
                                    const Centredness_details<GT>& details, const std::vector<Vec3>& sample_position)
{
  std::vector<Vec3> direction(sample_position.size(), Vec3::Zero());
  for(std::size_t b = 0; b < branches.size(); ++b)
  {
    const std::vector<std::size_t>& list = branch_samples[b];
    const std::size_t m = list.size();
    for(std::size_t k = 0; k < m; ++k)
    {
      const std::size_t s = list[k];
      if(details.samples[s].kind == Centredness_sample_kind::Junction) continue;
      std::size_t before, after;
      if(branches[b].cyclic) { before = list[(k + m - 1) % m]; after = list[(k + 1) % m]; }
      else if(k == 0) { before = list[0]; after = list[1]; }
      else if(k + 1 == m) { before = list[m - 2]; after = list[m - 1]; }
      else { before = list[k - 1]; after = list[k + 1]; }
      direction[s] = sample_position[after] - sample_position[before];
    }
  }
  return direction;
}

// junction neighbours: the next sample into each branch
template <class GT>
void link_junctions(const std::vector<Skeleton_branch>& branches, const std::vector<std::vector<std::size_t> >& branch_samples,
                    Centredness_details<GT>& details)
{
  for(std::size_t b = 0; b < branches.size(); ++b)
  {
    if(branches[b].cyclic) continue;
    const std::vector<std::size_t>& list = branch_samples[b];
    if(details.samples[list.front()].kind == Centredness_sample_kind::Junction)
      details.samples[list.front()].neighbors.push_back(list[1]);
    if(details.samples[list.back()].kind == Centredness_sample_kind::Junction)
      details.samples[list.back()].neighbors.push_back(list[list.size() - 2]);
  }
}

// Figure 29: a junction takes the mean of its neighbouring samples in each branch; then the
// mean over the samples that count.
template <class GT>
double average_degrees(Centredness_details<GT>& details, const Centredness_options& options)
{
  for(Centredness_sample<GT>& sample : details.samples)
  {
    if(sample.kind != Centredness_sample_kind::Junction) continue;
    double sum = 0;
    std::size_t count = 0;
    for(std::size_t s : sample.neighbors)
      if(details.samples[s].is_defined) { sum += details.samples[s].value; ++count; }
    sample.is_defined = count > 0;
    sample.value = count > 0 ? sum / double(count) : 0.;
  }

  double sum = 0;
  for(const Centredness_sample<GT>& sample : details.samples)
  {
    if(!sample.is_defined) continue;
    if(sample.kind == Centredness_sample_kind::Junction &&
       options.junction_rule() == Centredness_junction_rule::Exclude) continue;
    sum += sample.value;
    ++details.samples_used;
  }
  return details.samples_used > 0 ? sum / double(details.samples_used) : 0.;
}

} // namespace internal
/// \endcond

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief computes the centredness degree of a curve skeleton with respect to a point cloud,
/// with the quantitative criterion of Section 7.2 of the paper, and fills `details` with the
/// degree of every sample.
///
/// The criterion, and how each step of the paper is read:
/// - **Samples.** The skeleton is split into branches: the paths between vertices of degree
///   other than 2, and the cycles made only of vertices of degree 2. Each branch of length L is
///   sampled uniformly by arc length with max(2, round(L/δ)) intervals (at least 3 on a cycle),
///   δ = `options.sampling_step()`, or the total length divided by
///   `options.number_of_samples()`. The branch ends are samples, shared by the branches that
///   meet there; interior vertices of the skeleton are not samples unless they fall on one.
///   Isolated vertices have no direction and are ignored.
/// - **Skeletal direction.** At a sample inside a branch it is the direction from the previous
///   to the next sample (the "neighbouring sample points" of the paper); at an endpoint it is
///   the direction to the next sample.
/// - **Points in the plane.** An input point P is in the plane perpendicular to the direction at
///   the sample O when the angle between the line OP and that plane is below
///   `options.plane_angle_tolerance()` (10° in the paper).
/// - **Intersections.** `options.number_of_rays()` rays are emitted uniformly in the plane. Ray i
///   meets an in-plane point when the projection of the point on the plane lies in the angular
///   sector of the ray or within `options.hit_radius()` of the ray (by default the average
///   spacing of the points, so that a ray cannot pass between the samples of the surface); the
///   intersection point C_i is the point met by ray i that is nearest to O (by Euclidean
///   distance), and |C_i O| is its distance to O. Rays that meet no point near enough (see
///   `options.search_radius_factor()` and `options.max_ray_length()`) have no intersection.
/// - **Pairs.** C_i and C_j are "almost on a straight line" with O when their rays are opposite
///   (j = i + `number_of_rays()`/2), so the angle C_i O C_j differs from 180° by less than one
///   sector. Each pair gives LC = l_min / l_max; the degree of the sample is the mean LC over its
///   pairs (counting each pair once is the same as averaging LC_i over every C_i that has a
///   partner, as the paper does). A sample without pair has no degree.
/// - **Junctions** (Figure 29). With `Centredness_junction_rule::Branch_average`, the degree of a
///   sample on a vertex of degree at least 3 is the mean of the degrees of its neighbouring
///   samples, one in each branch leaving the junction (a branch that comes back to the same
///   junction counts twice); every branch has an interior sample, so this is well defined.
///   These neighbouring samples also count as samples of their own.
/// - **Skeleton.** The degree of the skeleton is the mean over the samples that have one. It
///   lies in [0, 1]; 1 means that every sample is at the centre of its cross-section.
///
/// The input points are searched with a Kd-tree, nearest first from each sample, and the search
/// stops when every ray has hit, or, once half of the rays have hit, at
/// `options.search_radius_factor()` times the median distance of the hits, so that a sample
/// visits only the points near its cross-section. Only a sample whose plane meets the cloud in
/// fewer than half of its directions (a sample outside the shape, or an open scan seen from
/// outside) searches up to `options.max_ray_length()`, which is unbounded by default.
///
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
/// \tparam PointRange a model of `ConstRange` whose iterator type is a `ForwardIterator`
/// \tparam PointMap a model of `ReadablePropertyMap` whose key type is the value type of the
///         iterator of `PointRange` and whose value type is `GT::Point_3`
///
/// \param points the point cloud that the skeleton should be centred in
/// \param point_map the property map giving the position of each element of `points`
/// \param skeleton the curve skeleton to evaluate
/// \param options the settings of the criterion
/// \param details receives the samples and their degrees (cleared first)
///
/// \returns the centredness degree of `skeleton`, in [0, 1], or 0 if no sample has one
///          (empty skeleton, or no input point around it).
template <class GT, class PointRange, class PointMap>
double centredness(const PointRange& points,
                   PointMap point_map,
                   const Skeleton<GT>& skeleton,
                   const Centredness_options& options,
                   Centredness_details<GT>& details)
{
  typedef internal::Vec3 Vec3;
  static_assert((std::is_same<typename GT::FT, double>::value), "centredness needs a traits class with double as FT");
  static_assert((std::is_convertible<typename boost::property_traits<PointMap>::value_type, typename GT::Point_3>::value),
                "the point map must give GT::Point_3");
  const GT traits;
  details = Centredness_details<GT>();

  std::vector<typename GT::Point_3> cloud;
  std::vector<Vec3> positions;
  for(const auto& element : points)
  {
    cloud.push_back(get(point_map, element));
    positions.push_back(internal::to_vec3(traits, cloud.back()));
  }
  if(cloud.empty() || boost::num_vertices(skeleton) == 0) return 0;
  Vec3 lo = positions.front(), hi = positions.front();
  for(const Vec3& p : positions) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  const double tiny = 1e-12 * (std::max)((hi - lo).norm(), 1e-300);
  const internal::Neighbor_search<GT> search(cloud);
  double hit_radius = options.hit_radius();
  if(hit_radius == 0 && cloud.size() > 6) hit_radius = internal::estimated_average_spacing(search, positions);
  details.hit_radius = hit_radius;

  std::vector<Vec3> vertex_position(boost::num_vertices(skeleton));
  for(std::size_t v = 0; v < vertex_position.size(); ++v)
    vertex_position[v] = internal::to_vec3(traits, skeleton[typename boost::graph_traits<Skeleton<GT> >::vertex_descriptor(v)].point);
  const std::vector<std::vector<std::size_t> > adjacency = internal::simple_adjacency(skeleton);
  const std::vector<internal::Skeleton_branch> branches = internal::split_into_branches(adjacency);
  details.branches = branches.size();

  const internal::Branch_polylines polylines = internal::branch_polylines(branches, vertex_position);
  if(branches.empty()) return 0;
  const double step = options.sampling_step() > 0 ? options.sampling_step()
                                                  : polylines.total_length / double(options.number_of_samples());
  details.step = step;

  std::vector<Vec3> sample_position;
  const std::vector<std::vector<std::size_t> > branch_samples =
    internal::place_samples(branches, polylines, vertex_position, adjacency, step, details, sample_position);
  const std::vector<Vec3> sample_direction = internal::sample_directions(branches, branch_samples, details, sample_position);
  internal::link_junctions(branches, branch_samples, details);

  // the degree of every non-junction sample
  for(std::size_t s = 0; s < details.samples.size(); ++s)
  {
    Centredness_sample<GT>& sample = details.samples[s];
    sample.position = internal::to_point(traits, sample_position[s]);
    const double norm = sample_direction[s].norm();
    sample.direction = internal::to_vector(traits, norm > 0 ? Vec3(sample_direction[s] / norm) : Vec3(Vec3::Zero()));
    if(sample.kind == Centredness_sample_kind::Junction) continue;
    const internal::Ray_evaluation e =
      internal::evaluate_rays(search, positions, sample_position[s], sample_direction[s], options, hit_radius, tiny);
    sample.hits = e.hits;
    sample.pairs = e.pairs;
    sample.is_defined = e.pairs > 0;
    sample.value = e.value;
  }

  details.value = internal::average_degrees(details, options);
  return details.value;
}

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief computes the centredness degree of a curve skeleton with respect to a point cloud,
/// with the quantitative criterion of Section 7.2 of the paper.
///
/// Same as the overload with `details`, which documents the criterion, without the
/// per-sample output.
///
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
/// \tparam PointRange a model of `ConstRange` whose iterator type is a `ForwardIterator`
/// \tparam PointMap a model of `ReadablePropertyMap` whose key type is the value type of the
///         iterator of `PointRange` and whose value type is `GT::Point_3`
///
/// \param points the point cloud that the skeleton should be centred in
/// \param point_map the property map giving the position of each element of `points`
/// \param skeleton the curve skeleton to evaluate
/// \param options the settings of the criterion
///
/// \returns the centredness degree of `skeleton`, in [0, 1], or 0 if no sample has one.
template <class GT, class PointRange, class PointMap>
double centredness(const PointRange& points,
                   PointMap point_map,
                   const Skeleton<GT>& skeleton,
                   const Centredness_options& options = Centredness_options())
{
  Centredness_details<GT> details;
  return centredness(points, point_map, skeleton, options, details);
}

} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_CENTREDNESS_H
