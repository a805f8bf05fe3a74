// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_POINT_SET_SKELETONIZATION_INTERNAL_RELEVANT_POINTS_H
#define CGAL_POINT_SET_SKELETONIZATION_INTERNAL_RELEVANT_POINTS_H

// Section 4.3: relevant facets (Prop. 1) and relevant points. For a feature point f with
// outward normal N'_f, whose frame coordinates are nu:
//  - the relevant facets are the box facets whose outward normal makes an acute angle with
//    N'_f: one per axis with |nu_a| > dead zone (hi_a if nu_a > 0, lo_a otherwise);
//  - condition (2), "farther from every relevant facet than f", is then the strict sign test
//    sign(u_a(P) - u_a(f)) = -sign(nu_a): P lies in the open orthant behind f;
//  - condition (1): N_P . N'_f < theta (opposite normals);
//  - condition (3): the nearest such P (paper), or, by default, the nearest such P that also
//    lies within rho of the inward ray f - t N'_f, t > 0 (ray tube). On a convex section the
//    paper's nearest point sits at the edge of the admissible cone, 120 degrees away on a
//    circle; the tube picks the antipode. Without a tube point the paper point is used.
// The tube is searched by marching along the ray, sphere tracing through empty space and
// range queries near the surface; the paper rule by an incremental nearest-first scan.

#include <CGAL/Point_set_skeletonization/Parameters.h>
#include <CGAL/Point_set_skeletonization/internal/Neighbor_search.h>
#include <CGAL/Point_set_skeletonization/internal/parallel_for.h>
#include <CGAL/Point_set_skeletonization/internal/pipeline_data.h>
#include <CGAL/Point_set_skeletonization/internal/pair_length_reference.h>
#include <CGAL/Point_set_skeletonization/internal/conversions.h>


#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {
namespace internal {

enum class Pair_status : unsigned char {
  On_ray,            // relevant point found in the ray tube (Ray_tube rule)
  Nearest,           // the paper's nearest admissible point (Paper_nearest, or no tube point)
  No_facet,          // no normal component beyond the dead zone
  No_relevant_point  // nothing admissible within the search limits
};

struct Relevant_point_settings
{
  /// `spacing`: the average spacing of the points (absolute)
  explicit Relevant_point_settings(const Parameters& p = Parameters(), double spacing = 0)
    : theta(p.opposite_normal_threshold()), dead_zone(p.facet_dead_zone()),
      tube_radius(p.tube_radius_factor() * spacing), spacing(spacing), max_visits(p.max_relevant_point_visits()),
      long_pair_factor(p.long_pair_factor()), reference_neighbors(p.number_of_neighbors()), rule(p.relevant_point_rule())
  {}

  double theta;                     // condition (1)
  double dead_zone;                 // epsilon_f
  double tube_radius;               // rho (absolute)
  double spacing;                   // h (absolute), the step of the ray march
  std::size_t max_visits;           // limit of the incremental scan
  double long_pair_factor;          // gamma of the long-pair rule: bounds the paper's scan
  std::size_t reference_neighbors;  // k of the long-pair rule
  Point_set_skeletonization::Relevant_point_rule rule;
};

// The relevant facets as a sign per axis: +1 (hi facet), -1 (lo facet) or 0 (none).
inline Eigen::Vector3i relevant_facets(const Vec3& frame_normal, double dead_zone)
{
  Eigen::Vector3i s = Eigen::Vector3i::Zero();
  for(int a = 0; a < 3; ++a)
  {
    if(frame_normal[a] > dead_zone) s[a] = 1;
    else if(frame_normal[a] < -dead_zone) s[a] = -1;
  }
  return s;
}

// Condition (2) as the orthant test on frame coordinates.
inline bool behind_relevant_facets(const Vec3& u_candidate, const Vec3& u_feature, const Eigen::Vector3i& facets)
{
  for(int a = 0; a < 3; ++a)
  {
    if(facets[a] > 0 && !(u_candidate[a] < u_feature[a])) return false;
    if(facets[a] < 0 && !(u_candidate[a] > u_feature[a])) return false;
  }
  return true;
}

// A nearest-first scan of a Kd-tree restricted to the open orthant behind a feature point
// (condition (2): c_a . (p - f) < 0 for the relevant facets). Cells that lie wholly in front
// of a relevant facet are never entered; without that, the scan of a feature on a fat part
// read every point of its own side within reach, O(n) visits per scan at n points. The
// queue holds cells and points by distance; at equal distance cells come first and points
// by index, so that the order does not depend on the tree. `filter(index)` sees every point
// of the orthant that a leaf holds within the distance bound and says whether it is a
// candidate, or that the scan must stop; only candidates enter the queue (on a fat part the
// nearest admissible point lies beyond thousands of nearer orthant points with normals
// that are not opposite enough). `visit(index, squared distance)` sees the candidates
// nearest first and returns true to stop the scan.
enum class Scan_verdict { Skip, Keep, Stop };

template <class Tree>
class Orthant_scan
{
public:
  Orthant_scan(const std::vector<Vec3>& positions, const Frame_box& frame, std::size_t apex,
               const Eigen::Vector3i& facets)
    : m_positions(positions), m_frame(frame), m_facets(facets), m_apex(positions[apex]),
      m_apex_coordinates(frame.coordinates(positions[apex])), m_tolerance(1e-9 * frame.diagonal())
  {
    for(int a = 0; a < 3; ++a)
      if(facets[a] != 0) m_constraints[m_count++] = double(facets[a]) * frame.axes.col(a);
  }
  // a copy would share the queue of the thread that made the original
  Orthant_scan(const Orthant_scan&) = delete;
  Orthant_scan& operator=(const Orthant_scan&) = delete;

  template <class Filter, class Visitor>
  void run(const Tree& tree, double max_squared_distance, const Filter& filter, const Visitor& visit)
  {
    if(tree.size() == 0) return;
    m_queue.clear();
    Box root;
    for(int i = 0; i < 3; ++i)
    {
      root.lo[i] = tree.bounding_box().min_coord(i);
      root.hi[i] = tree.bounding_box().max_coord(i);
    }
    push_cell(tree.root(), root, max_squared_distance);
    while(!m_queue.empty())
    {
      std::pop_heap(m_queue.begin(), m_queue.end(), Later());
      const Entry e = m_queue.back();
      m_queue.pop_back();
      if(e.node == nullptr)
      {
        if(visit(e.point, e.d2)) return;
        continue;
      }
      if(e.node->is_leaf())
      {
        const Leaf* leaf = static_cast<const Leaf*>(e.node);
        for(auto it = leaf->begin(); it != leaf->end(); ++it)
        {
          const std::size_t p = *it;
          const double d2 = (m_positions[p] - m_apex).squaredNorm();
          if(d2 > max_squared_distance ||
             !behind_relevant_facets(m_frame.coordinates(m_positions[p]), m_apex_coordinates, m_facets))
            continue;
          const Scan_verdict verdict = filter(p);
          if(verdict == Scan_verdict::Stop) return;
          if(verdict == Scan_verdict::Keep) push(Entry{d2, nullptr, p, e.box});
        }
      }
      else
      {
        const Internal* node = static_cast<const Internal*>(e.node);
        const int cd = node->cutting_dimension();
        Box lower = e.box, upper = e.box;
        lower.hi[cd] = upper.lo[cd] = node->cutting_value();
        push_cell(node->lower(), lower, max_squared_distance);
        push_cell(node->upper(), upper, max_squared_distance);
      }
    }
  }

private:
  typedef typename Tree::Node Node;
  typedef typename Tree::Leaf_node Leaf;
  typedef typename Tree::Internal_node Internal;
  struct Box { double lo[3], hi[3]; };
  struct Entry { double d2; const Node* node; std::size_t point; Box box; };
  struct Later  // the heap's order: the top is the smallest (d2, cell before point, index)
  {
    bool operator()(const Entry& a, const Entry& b) const
    {
      if(a.d2 != b.d2) return a.d2 > b.d2;
      if((a.node == nullptr) != (b.node == nullptr)) return a.node == nullptr;
      return a.point > b.point;
    }
  };

  void push(const Entry& e)
  {
    m_queue.push_back(e);
    std::push_heap(m_queue.begin(), m_queue.end(), Later());
  }

  void push_cell(const Node* node, const Box& box, double max_squared_distance)
  {
    double d2 = 0;
    for(int i = 0; i < 3; ++i)
    {
      const double gap = (std::max)({0., box.lo[i] - m_apex[i], m_apex[i] - box.hi[i]});
      d2 += gap * gap;
    }
    if(d2 > max_squared_distance) return;
    for(int c = 0; c < m_count; ++c)
    {
      // the smallest c . (p - f) over the box: each coordinate at its better end
      double lowest = 0;
      for(int i = 0; i < 3; ++i)
      {
        const double k = m_constraints[c][i];
        lowest += k * ((k >= 0 ? box.lo[i] : box.hi[i]) - m_apex[i]);
      }
      if(lowest > m_tolerance) return;  // no rounding can put a point of the box behind f
    }
    push(Entry{d2, node, 0, box});
  }

  const std::vector<Vec3>& m_positions;
  const Frame_box& m_frame;
  Eigen::Vector3i m_facets;
  Vec3 m_apex, m_apex_coordinates;
  double m_tolerance;
  Vec3 m_constraints[3];
  int m_count = 0;
  // the queue lives with the thread: no allocation per scan (run() is not reentrant, and
  // the filter and the visitor start no scan); it keeps its largest size
  static std::vector<Entry>& thread_queue()
  {
    thread_local std::vector<Entry> queue;
    return queue;
  }
  std::vector<Entry>& m_queue = thread_queue();
};

// The points grouped by the direction of their normal (a cube map of 3 x 3 cells per face),
// one Kd-tree per group. The paper's nearest admissible point has a normal opposite to the
// feature's (condition (1)), so a nearest-first scan only needs the groups whose normals can
// be within acos(-theta) of -N_f: the feature's own sheet, which holds every point closer
// than the other side, is never visited. A scan of all points costs O((r/h)^2) visits per
// feature on a fat part; this costs a few.
template <class GT>
class Normal_direction_index
{
public:
  typedef typename Neighbor_search<GT>::Tree Tree;

  static constexpr int cells = 6;

  static std::size_t group_of(const Vec3& n)
  {
    int a = 0;
    for(int c = 1; c < 3; ++c) if(std::abs(n[c]) > std::abs(n[a])) a = c;
    const double u = n[(a + 1) % 3] / std::abs(n[a]), v = n[(a + 2) % 3] / std::abs(n[a]);
    auto cell = [](double t) { return (std::min)(cells - 1, (std::max)(0, int(std::floor((t + 1) * 0.5 * cells)))); };
    return std::size_t(((2 * a + (n[a] > 0 ? 1 : 0)) * cells + cell(u)) * cells + cell(v));
  }

  Normal_direction_index(const Neighbor_search<GT>& search, const std::vector<Vec3>& normals,
                         const std::vector<char>& oriented)
  {
    const std::size_t groups = 6 * cells * cells;
    std::vector<std::vector<std::size_t> > members(groups);
    for(std::size_t i = 0; i < normals.size(); ++i)
      if(oriented[i] && normals[i].squaredNorm() > 0) members[group_of(normals[i])].push_back(i);
    for(std::size_t g = 0; g < groups; ++g)
    {
      if(members[g].empty()) continue;
      Group group;
      Vec3 mean = Vec3::Zero();
      for(std::size_t i : members[g]) mean += normals[i];
      group.center = mean.norm() > 0 ? Vec3(mean.normalized()) : normals[members[g][0]];
      for(std::size_t i : members[g])
        group.radius = (std::max)(group.radius, std::acos((std::max)(-1., (std::min)(1., normals[i].dot(group.center)))));
      group.tree.reset(new Tree(members[g].begin(), members[g].end(), typename Tree::Splitter(), search.tree().traits()));
      group.tree->build();
      m_groups.push_back(std::move(group));
    }
  }

  // the groups that may hold a normal n with n . nf < theta
  template <class Visitor>
  void for_each_candidate_group(const Vec3& nf, double theta, const Visitor& visit) const
  {
    const double limit = std::acos((std::max)(-1., (std::min)(1., -theta)));
    for(const Group& g : m_groups)
    {
      const double angle = std::acos((std::max)(-1., (std::min)(1., -nf.dot(g.center))));
      if(angle - g.radius < limit + 1e-9) visit(*g.tree);
    }
  }

private:
  struct Group
  {
    Vec3 center = Vec3::Zero();
    double radius = 0;
    std::unique_ptr<Tree> tree;
  };
  std::vector<Group> m_groups;
};

template <class GT>
class Relevant_point_finder
{
public:
  Relevant_point_finder(const Neighbor_search<GT>& search, const std::vector<Vec3>& positions,
                        const std::vector<Vec3>& candidate_normals, const std::vector<char>& oriented,
                        const Frame_box& frame, const Relevant_point_settings& settings, const GT& traits)
    : m_search(search), m_positions(positions), m_normals(candidate_normals), m_oriented(oriented),
      m_frame(frame), m_settings(settings), m_traits(traits), m_by_normal(search, candidate_normals, oriented)
  {}

  // finds the relevant point of feature `f` with (optimised) normal `nf` in the ray tube
  // (Ray_tube rule); returns No_relevant_point when the paper's scan is still to be done.
  Pair_status find_on_ray(std::size_t f, const Vec3& nf, Feature_pair& pair) const
  {
    pair = Feature_pair();
    pair.feature = f;
    const Eigen::Vector3i facets = relevant_facets(m_frame.direction(nf), m_settings.dead_zone);
    if(facets.isZero()) return Pair_status::No_facet;
    if(m_settings.rule != Point_set_skeletonization::Relevant_point_rule::Ray_tube) return Pair_status::No_relevant_point;
    const std::size_t r = march_ray(f, nf, m_frame.coordinates(m_positions[f]), facets);
    if(r == no_index) return Pair_status::No_relevant_point;
    pair.relevant = r;
    pair.length = (m_positions[r] - m_positions[f]).norm();
    pair.on_ray = true;
    return Pair_status::On_ray;
  }

  // the paper's nearest admissible point of feature `f`, not farther than `max_length`
  Pair_status find_nearest(std::size_t f, const Vec3& nf, double max_length, Feature_pair& pair) const
  {
    pair = Feature_pair();
    pair.feature = f;
    const Eigen::Vector3i facets = relevant_facets(m_frame.direction(nf), m_settings.dead_zone);
    if(facets.isZero()) return Pair_status::No_facet;
    const std::size_t r = nearest_admissible(f, nf, facets, max_length);
    if(r == no_index) return Pair_status::No_relevant_point;
    pair.relevant = r;
    pair.length = (m_positions[r] - m_positions[f]).norm();
    return Pair_status::Nearest;
  }

  // condition (1): another point with an oriented normal opposite enough to N'_f
  bool opposite(std::size_t f, std::size_t p, const Vec3& nf) const
  {
    return p != f && m_oriented[p] && m_normals[p].dot(nf) < m_settings.theta;
  }

  bool admissible(std::size_t f, std::size_t p, const Vec3& nf, const Vec3& uf, const Eigen::Vector3i& facets) const
  {
    return opposite(f, p, nf) && behind_relevant_facets(m_frame.coordinates(m_positions[p]), uf, facets);
  }

  bool in_tube(std::size_t f, std::size_t p, const Vec3& nf) const
  {
    const Vec3 d = m_positions[p] - m_positions[f];
    const double t = -d.dot(nf);
    return t > 0 && (d + t * nf).norm() <= m_settings.tube_radius;
  }

  // The nearest admissible point in the tube. Each sample t of the ray clears a window of
  // the tube around it: with d the distance to the nearest input point, no tube point
  // projects within c = sqrt(d^2 - rho^2) of t; where d is small, a range query of radius
  // sqrt(rho^2 + (h/2)^2) reads the points of the window |t' - t| <= h/2. The next sample
  // sits where the cleared window ends plus h/2, so the windows cover the tube and the
  // result is the exact argmin; through the empty inside of the shape the steps grow with d
  // (sphere tracing), so that a ray costs O(log) queries instead of O(r/h). The march
  // stops past the best distance or where the ray leaves the box.
  std::size_t march_ray(std::size_t f, const Vec3& nf, const Vec3& uf, const Eigen::Vector3i& facets) const
  {
    const double h = m_settings.spacing;
    const double rho = m_settings.tube_radius;
    const double ball = std::sqrt(rho * rho + 0.25 * h * h);
    // d may be a lower bound of the distance to the nearest point: the windows then clear
    // less and still cover the tube. An exact d costs O(d / h) leaves far from the surface.
    const double distance_slack = 0.25;
    // samples outside the box still see the points within `ball` of it
    const double t_max = exit_distance(uf, -m_frame.direction(nf), ball) + ball;
    const Vec3& pf = m_positions[f];
    std::size_t best = no_index;
    double best_distance = (std::numeric_limits<double>::max)();
    thread_local std::vector<std::size_t> hits;  // no allocation per ray
    for(double t = 0.5 * h; t <= t_max && t <= best_distance + h;)
    {
      const Vec3 sample = pf - t * nf;
      const typename GT::Point_3 q = to_point(m_traits, sample);
      const double d = m_search.nearest_distance_lower_bound(q, distance_slack);
      double cleared = 0.5 * h;
      if(d > ball)
        cleared = std::sqrt(d * d - rho * rho);
      else
      {
        m_search.within_radius(q, ball, hits);
        for(std::size_t p : hits)
        {
          if(!in_tube(f, p, nf) || !admissible(f, p, nf, uf, facets)) continue;
          const double dist = (m_positions[p] - pf).norm();
          if(dist < best_distance || (dist == best_distance && p < best)) { best = p; best_distance = dist; }
        }
      }
      t += cleared + 0.5 * h;
    }
    return best;
  }

  // The paper's argmin: the nearest admissible point, by nearest-first scans of the groups
  // of points whose normals can be opposite; each scan stops at its first admissible point
  // or past the best distance so far.
  std::size_t nearest_admissible(std::size_t f, const Vec3& nf, const Eigen::Vector3i& facets, double max_length) const
  {
    const double bound = (std::min)(max_length, m_frame.diagonal());
    double best_d2 = bound * bound;
    std::size_t best = no_index, visits = 0;
    Orthant_scan<typename Normal_direction_index<GT>::Tree> scan(m_positions, m_frame, f, facets);
    m_by_normal.for_each_candidate_group(nf, m_settings.theta, [&](const typename Normal_direction_index<GT>::Tree& tree)
    {
      if(visits > m_settings.max_visits) return;
      scan.run(tree, best_d2, [&](std::size_t p)
      {
        if(++visits > m_settings.max_visits) return Scan_verdict::Stop;
        return opposite(f, p, nf) ? Scan_verdict::Keep : Scan_verdict::Skip;
      },
      [&](std::size_t p, double d2)
      {
        // the first candidate is the group's nearest admissible point (conditions (1), (2))
        if(d2 < best_d2 || (d2 == best_d2 && p < best)) { best = p; best_d2 = d2; }
        return true;
      });
    });
    return best;
  }

private:
  // distance along the frame direction `d` from `u` to the boundary of the frame box
  // enlarged by `margin`
  double exit_distance(const Vec3& u, const Vec3& d, double margin) const
  {
    double t = (std::numeric_limits<double>::max)();
    for(int a = 0; a < 3; ++a)
    {
      if(d[a] > 1e-12) t = (std::min)(t, (m_frame.hi[a] + margin - u[a]) / d[a]);
      else if(d[a] < -1e-12) t = (std::min)(t, (m_frame.lo[a] - margin - u[a]) / d[a]);
    }
    return (std::max)(0., (std::min)(t, m_frame.diagonal()));
  }

  const Neighbor_search<GT>& m_search;
  const std::vector<Vec3>& m_positions;
  const std::vector<Vec3>& m_normals;
  const std::vector<char>& m_oriented;
  const Frame_box& m_frame;
  Relevant_point_settings m_settings;
  GT m_traits;
  Normal_direction_index<GT> m_by_normal;
};

struct Relevant_point_result
{
  std::vector<Feature_pair> pairs;      // one per feature point, parallel to the feature list
  std::vector<Pair_status> status;
};

template <class ConcurrencyTag, class GT>
Relevant_point_result compute_relevant_points(const Neighbor_search<GT>& search,
                                              const std::vector<Vec3>& positions,
                                              const std::vector<Vec3>& candidate_normals,
                                              const std::vector<char>& oriented,
                                              const std::vector<std::size_t>& features,
                                              const std::vector<Vec3>& feature_normals,
                                              const Frame_box& frame,
                                              const Relevant_point_settings& settings,
                                              const GT& traits)
{
  Relevant_point_finder<GT> finder(search, positions, candidate_normals, oriented, frame, settings, traits);
  Relevant_point_result result;
  result.pairs.resize(features.size());
  result.status.assign(features.size(), Pair_status::No_relevant_point);
  parallel_for<ConcurrencyTag>(features.size(), [&](std::size_t i)
  {
    result.status[i] = finder.find_on_ray(features[i], feature_normals[i], result.pairs[i]);
  });

  // The paper's scan, for the features without a tube point. With the Ray_tube rule, a pair
  // longer than long_pair_factor x the mean length of the k nearest tube pairs is all but
  // always rejected by the long-pair check of the shifting stage, so the scan stops there:
  // on fat parts the paper's point lies beyond thousands of nearer points.
  std::vector<Vec3> on_ray_positions;
  std::vector<double> on_ray_lengths;
  for(std::size_t i = 0; i < features.size(); ++i)
    if(result.status[i] == Pair_status::On_ray)
    {
      on_ray_positions.push_back(positions[features[i]]);
      on_ray_lengths.push_back(result.pairs[i].length);
    }
  const bool bounded = settings.rule == Point_set_skeletonization::Relevant_point_rule::Ray_tube &&
                       !on_ray_positions.empty();
  std::unique_ptr<const Pair_length_reference> reference;  // not on no points
  if(bounded) reference.reset(new Pair_length_reference(on_ray_positions, on_ray_lengths));
  parallel_for<ConcurrencyTag>(features.size(), [&](std::size_t i)
  {
    if(result.status[i] != Pair_status::No_relevant_point) return;
    double max_length = (std::numeric_limits<double>::max)();
    double mean;
    if(bounded && reference->mean_near(positions[features[i]], settings.reference_neighbors, mean))
      max_length = settings.long_pair_factor * mean;
    result.status[i] = finder.find_nearest(features[i], feature_normals[i], max_length, result.pairs[i]);
  });
  return result;
}

} // namespace internal
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_INTERNAL_RELEVANT_POINTS_H
