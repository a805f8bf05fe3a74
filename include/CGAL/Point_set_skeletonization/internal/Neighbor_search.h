// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_POINT_SET_SKELETONIZATION_INTERNAL_NEIGHBOR_SEARCH_H
#define CGAL_POINT_SET_SKELETONIZATION_INTERNAL_NEIGHBOR_SEARCH_H

// A Kd-tree over the indices of a point vector: k nearest neighbours, radius queries and
// incremental nearest-first scans. It is built once, with the concurrency tag (CGAL's
// parallel build makes the same splits: the tree does not depend on the tag), and queried
// concurrently afterwards.

#include <CGAL/Point_set_skeletonization/internal/pipeline_data.h>

#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Orthogonal_incremental_neighbor_search.h>
#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {
namespace internal {

template <class GT>
class Neighbor_search
{
public:
  typedef typename GT::Point_3 Point;
  typedef typename GT::FT FT;
  typedef typename CGAL::Pointer_property_map<Point>::const_type Point_map;
  typedef CGAL::Search_traits_3<GT> Base_traits;
  typedef CGAL::Search_traits_adapter<std::size_t, Point_map, Base_traits> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> K_search;
  typedef typename K_search::Distance Distance;
  typedef typename K_search::Tree Tree;
  typedef CGAL::Orthogonal_incremental_neighbor_search<Traits, Distance, typename K_search::Splitter, Tree> Incremental_search;
  typedef CGAL::Fuzzy_sphere<Traits> Sphere;

  /// `points` must outlive the search structure and must not change.
  template <class ConcurrencyTag = CGAL::Sequential_tag>
  explicit Neighbor_search(const std::vector<Point>& points, ConcurrencyTag = ConcurrencyTag())
    : m_points(points),
      m_map(CGAL::make_property_map(points)),
      m_tree(boost::counting_iterator<std::size_t>(0),
             boost::counting_iterator<std::size_t>(points.size()),
             typename Tree::Splitter(), Traits(m_map))
  {
#ifdef CGAL_TBB_STRUCTURE_IN_KD_TREE
    m_tree.template build<ConcurrencyTag>();
#else
    m_tree.build();  // CGAL without TBB or with CGAL_DISABLE_TBB_STRUCTURE_IN_KD_TREE
#endif
  }

  Neighbor_search(const Neighbor_search&) = delete;
  Neighbor_search& operator=(const Neighbor_search&) = delete;

  std::size_t size() const { return m_points.size(); }
  const Point& point(std::size_t i) const { return m_points[i]; }
  const Tree& tree() const { return m_tree; }
  Distance distance() const { return Distance(m_map); }

  /// the `k` nearest points of `q`, nearest first, ties to the smaller index; `exclude` (an
  /// index) is skipped.
  void k_nearest(const Point& q, std::size_t k, std::vector<std::size_t>& out,
                 std::size_t exclude = std::size_t(-1)) const
  {
    out.resize(k);
    out.resize(k_nearest(q, k, out.data(), exclude));
  }

  /// the same into `out[0..m)`, which has room for `k`; returns m (below `k` only when there
  /// are fewer points). (A depth-first descent with a bounded heap that lives with the
  /// thread: no allocation per query, the hot loop of the neighbour cache.)
  std::size_t k_nearest(const Point& q, std::size_t k, std::size_t* out,
                        std::size_t exclude = std::size_t(-1)) const
  {
    if(k == 0 || m_points.empty()) return 0;
    static thread_local std::vector<Candidate> heap;
    heap.clear();
    heap.reserve(k);
    const double c[3] = {CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())};
    double offset[3] = {0, 0, 0};
    k_nearest_in(m_tree.root(), c, offset, k, exclude, heap);
    std::sort_heap(heap.begin(), heap.end());
    for(std::size_t i = 0; i < heap.size(); ++i) out[i] = heap[i].second;
    return heap.size();
  }

  /// the `k` nearest other points of the point of index `i`, nearest first.
  void k_nearest_of(std::size_t i, std::size_t k, std::vector<std::size_t>& out) const
  {
    k_nearest(m_points[i], k, out, i);
  }

  /// the index of the point nearest to `q`.
  /// (A depth-first descent without allocation: the hot query of the ray march, the inside
  /// tests and the correspondence; CGAL's k-search allocates a queue per call. Ties go to
  /// the smaller index.)
  std::size_t nearest(const Point& q) const
  {
    CGAL_precondition(!m_points.empty());
    const double c[3] = {CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())};
    double offset[3] = {0, 0, 0};
    std::size_t best = 0;
    double best_d2 = (std::numeric_limits<double>::max)();
    nearest_in(m_tree.root(), c, offset, best, best_d2, 1.);
    return best;
  }

  /// a lower bound of the distance from `q` to the nearest point, at least
  /// `1 / (1 + eps)` times that distance. (The descent skips the cells that cannot hold a
  /// point nearer than `1 / (1 + eps)` times the best so far: far from the points, the
  /// exact query reads every leaf along the ball's contact with the surface, O(d / h) of
  /// them for a ball of radius d at spacing h, and that grows with the square root of n.)
  double nearest_distance_lower_bound(const Point& q, double eps) const
  {
    CGAL_precondition(!m_points.empty() && eps >= 0);
    const double c[3] = {CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())};
    double offset[3] = {0, 0, 0};
    std::size_t best = 0;
    double best_d2 = (std::numeric_limits<double>::max)();
    const double factor = (1 + eps) * (1 + eps);
    nearest_in(m_tree.root(), c, offset, best, best_d2, factor);
    return std::sqrt(best_d2) / (1 + eps);
  }

  /// every point within distance `r` of `q` (in no particular order).
  void within_radius(const Point& q, FT r, std::vector<std::size_t>& out) const
  {
    out.clear();
    m_tree.search(std::back_inserter(out), Sphere(q, r, FT(0), Traits(m_map)));
  }

  /// a nearest-first scan from `q`: iterate `begin()`..`end()`; `it->first` is the index and
  /// `it->second` the squared distance.
  Incremental_search incremental(const Point& q) const
  {
    return Incremental_search(m_tree, q, FT(0), true, distance());
  }

private:
  // A depth-first descent that reads the near child first. `offset[a]`: the signed distance
  // from `q` to the last cut of axis a crossed on the way to `node`, so that their squares
  // sum to a lower bound of the distance to any point of it (Arya and Mount). `visit(index,
  // squared distance)` sees the points of the leaves entered; the far child is entered when
  // `enter(bound)` says so.
  template <class Visit, class Enter>
  void descend(typename Tree::Node_const_handle node, const double* q, double* offset,
               const Visit& visit, const Enter& enter) const
  {
    if(node->is_leaf())
    {
      const auto* leaf = static_cast<typename Tree::Leaf_node_const_handle>(node);
      for(auto it = leaf->begin(); it != leaf->end(); ++it)
      {
        const Point& p = m_points[*it];
        const double dx = CGAL::to_double(p.x()) - q[0], dy = CGAL::to_double(p.y()) - q[1],
                     dz = CGAL::to_double(p.z()) - q[2];
        visit(std::size_t(*it), dx * dx + dy * dy + dz * dz);
      }
      return;
    }
    const auto* inner = static_cast<typename Tree::Internal_node_const_handle>(node);
    const int cd = inner->cutting_dimension();
    const double diff = q[cd] - CGAL::to_double(inner->cutting_value());
    const bool below = diff < 0;
    descend(below ? inner->lower() : inner->upper(), q, offset, visit, enter);
    const double old = offset[cd];
    offset[cd] = diff;
    // summed afresh rather than updated, so that rounding never puts it above the computed
    // distance of a point of the far cell (ties must reach the comparisons)
    const double far_d2 = offset[0] * offset[0] + offset[1] * offset[1] + offset[2] * offset[2];
    if(enter(far_d2)) descend(below ? inner->upper() : inner->lower(), q, offset, visit, enter);
    offset[cd] = old;
  }

  // the nearest point, ties to the smaller index; a far cell is entered when `factor` times
  // its bound is not above the best
  void nearest_in(typename Tree::Node_const_handle node, const double* q, double* offset,
                  std::size_t& best, double& best_d2, double factor) const
  {
    descend(node, q, offset,
            [&](std::size_t i, double d2) { if(d2 < best_d2 || (d2 == best_d2 && i < best)) { best = i; best_d2 = d2; } },
            // <=: a point of equal distance and smaller index may lie there
            [&](double bound) { return factor * bound <= best_d2; });
  }

  // (squared distance, index): the heap's top is the farthest, ties ordered by index
  typedef std::pair<double, std::size_t> Candidate;

  void k_nearest_in(typename Tree::Node_const_handle node, const double* q, double* offset, std::size_t k,
                    std::size_t exclude, std::vector<Candidate>& heap) const
  {
    descend(node, q, offset, [&](std::size_t i, double d2)
    {
      if(i == exclude) return;
      const Candidate candidate(d2, i);
      if(heap.size() < k)
      {
        heap.push_back(candidate);
        std::push_heap(heap.begin(), heap.end());
      }
      else if(candidate < heap.front())
      {
        std::pop_heap(heap.begin(), heap.end());
        heap.back() = candidate;
        std::push_heap(heap.begin(), heap.end());
      }
    },
    // <=: ties to the smaller index
    [&](double bound) { return heap.size() < k || bound <= heap.front().first; });
  }

  const std::vector<Point>& m_points;
  Point_map m_map;
  Tree m_tree;
};

/// a Kd-tree over positions of the pipeline (`Vec3`, or those of the listed indices only),
/// which keeps the copy of the points it searches. Indices are positions in that copy.
class Position_search
{
public:
  typedef CGAL::Simple_cartesian<double> Kernel;
  typedef Kernel::Point_3 Point;
  typedef Neighbor_search<Kernel> Search;

  static Point to_point(const Vec3& p) { return Point(p[0], p[1], p[2]); }

  explicit Position_search(const std::vector<Vec3>& positions)
    : m_points(copy(positions, nullptr)), m_search(m_points) {}
  Position_search(const std::vector<Vec3>& positions, const std::vector<std::size_t>& indices)
    : m_points(copy(positions, &indices)), m_search(m_points) {}

  Position_search(const Position_search&) = delete;
  Position_search& operator=(const Position_search&) = delete;

  std::size_t size() const { return m_points.size(); }
  const Search& search() const { return m_search; }

  std::size_t nearest(const Vec3& q) const { return m_search.nearest(to_point(q)); }
  void k_nearest(const Vec3& q, std::size_t k, std::vector<std::size_t>& out) const
  { m_search.k_nearest(to_point(q), k, out); }
  void k_nearest_of(std::size_t i, std::size_t k, std::vector<std::size_t>& out) const
  { m_search.k_nearest_of(i, k, out); }
  void within_radius(const Vec3& q, double r, std::vector<std::size_t>& out) const
  { m_search.within_radius(to_point(q), r, out); }
  Search::Incremental_search incremental(const Vec3& q) const { return m_search.incremental(to_point(q)); }

private:
  static std::vector<Point> copy(const std::vector<Vec3>& positions, const std::vector<std::size_t>* indices)
  {
    std::vector<Point> points;
    points.reserve(indices ? indices->size() : positions.size());
    if(indices) for(std::size_t i : *indices) points.push_back(to_point(positions[i]));
    else for(const Vec3& p : positions) points.push_back(to_point(p));
    return points;
  }

  std::vector<Point> m_points;  // before m_search, which refers to it
  Search m_search;
};

/// the k nearest other points of every point, computed once and reused by the stages.
struct Neighbor_lists
{
  std::size_t k = 0;
  std::vector<std::size_t> indices;  // row i holds the k neighbours of point i (k * n)

  const std::size_t* begin(std::size_t i) const { return indices.data() + i * k; }
  const std::size_t* end(std::size_t i) const { return indices.data() + (i + 1) * k; }
};

} // namespace internal
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_INTERNAL_NEIGHBOR_SEARCH_H
