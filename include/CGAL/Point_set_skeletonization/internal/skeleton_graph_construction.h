// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_POINT_SET_SKELETONIZATION_INTERNAL_SKELETON_GRAPH_CONSTRUCTION_H
#define CGAL_POINT_SET_SKELETONIZATION_INTERNAL_SKELETON_GRAPH_CONSTRUCTION_H

// The primary skeletal graph of Section 6. The paper links every point to its nearest
// point, then repeatedly joins each component to its closest one: that is Boruvka's
// algorithm, so the graph is the Euclidean minimum spanning tree. Edges are ordered by
// (squared length, smaller index, larger index), which makes the tree unique. The guarded
// forest below takes the edges that leave the shape last, by a cost of their own.

#include <CGAL/Point_set_skeletonization/internal/Disjoint_sets.h>
#include <CGAL/Point_set_skeletonization/internal/constants.h>
#include <CGAL/Point_set_skeletonization/internal/Skeleton_graph.h>
#include <CGAL/Point_set_skeletonization/internal/pipeline_data.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Triangulation_data_structure_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <CGAL/assertions.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <numeric>
#include <queue>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {
namespace internal {

/// up to this many points the tree is taken from the complete graph; beyond, from the
/// Delaunay edges, which contain every Euclidean minimum spanning tree.
constexpr std::size_t emst_complete_graph_limit = 300;

/// a candidate edge between point indices `a < b`.
struct Emst_edge
{
  double squared_length;
  std::size_t a;
  std::size_t b;

  bool operator<(const Emst_edge& o) const
  {
    return std::tie(squared_length, a, b) < std::tie(o.squared_length, o.a, o.b);
  }
};

inline Emst_edge make_emst_edge(const std::vector<Vec3>& points, std::size_t a, std::size_t b)
{
  CGAL_precondition(a != b);
  if(b < a) std::swap(a, b);
  return Emst_edge{(points[a] - points[b]).squaredNorm(), a, b};
}

/// every pair of points, sorted.
inline void emst_complete_graph_edges(const std::vector<Vec3>& points, std::vector<Emst_edge>& edges)
{
  const std::size_t n = points.size();
  edges.clear();
  edges.reserve(n < 2 ? 0 : n * (n - 1) / 2);
  for(std::size_t a = 0; a < n; ++a)
    for(std::size_t b = a + 1; b < n; ++b)
      edges.push_back(make_emst_edge(points, a, b));
  std::sort(edges.begin(), edges.end());
}

/// the finite Delaunay edges, sorted. A Delaunay triangulation keeps one vertex per
/// position, so exact duplicates are linked by zero-length edges to the lowest index of
/// their position, which is where the ordered complete graph attaches them too. Lower
/// dimensions (collinear, coplanar, fewer than four points) are handled by the
/// triangulation itself, whose edges are then those of the lower-dimensional Delaunay
/// triangulation.
inline void emst_delaunay_edges(const std::vector<Vec3>& points, std::vector<Emst_edge>& edges)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  typedef CGAL::Triangulation_vertex_base_with_info_3<std::size_t, K> Vb;
  typedef CGAL::Triangulation_data_structure_3<Vb> Tds;
  typedef CGAL::Delaunay_triangulation_3<K, Tds> Delaunay;

  const std::size_t n = points.size();
  edges.clear();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
    return std::make_tuple(points[i].x(), points[i].y(), points[i].z(), i)
         < std::make_tuple(points[j].x(), points[j].y(), points[j].z(), j);
  });

  std::vector<std::pair<K::Point_3, std::size_t> > unique_points;
  unique_points.reserve(n);
  for(std::size_t r = 0; r < n; )
  {
    const std::size_t first = order[r];
    std::size_t e = r + 1;
    while(e < n && points[order[e]] == points[first])
    {
      edges.push_back(Emst_edge{0., first, order[e]});
      ++e;
    }
    unique_points.emplace_back(K::Point_3(points[first].x(), points[first].y(), points[first].z()), first);
    r = e;
  }

  if(unique_points.size() >= 2)
  {
    Delaunay dt(unique_points.begin(), unique_points.end());
    for(auto it = dt.finite_edges_begin(); it != dt.finite_edges_end(); ++it)
    {
      const std::size_t a = it->first->vertex(it->second)->info();
      const std::size_t b = it->first->vertex(it->third)->info();
      edges.push_back(make_emst_edge(points, a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end(), [](const Emst_edge& x, const Emst_edge& y) {
                return x.a == y.a && x.b == y.b;
              }), edges.end());
}

/// the candidate edges of the tree: complete graph up to `complete_graph_limit` points,
/// Delaunay edges beyond.
inline void emst_candidate_edges(const std::vector<Vec3>& points, std::size_t complete_graph_limit,
                                 std::vector<Emst_edge>& edges)
{
  if(points.size() <= complete_graph_limit) emst_complete_graph_edges(points, edges);
  else emst_delaunay_edges(points, edges);
}

/// Kruskal on the sorted candidate edges, except that edges whose segment fails
/// `segment_inside` are only used after all the others (deferred to the end of Kruskal), and
/// then only between points for which `may_bridge(a, b)` holds (points of one object): the
/// result is a forest with one tree per object when objects are apart. The deferred edges are
/// taken in order of their length with the share `outside_share` of it counted
/// `outside_length_weight` times (when given; else of their length): where a noisy limb
/// leaves a gap in its own chain, the way along the limb, a few samples out, goes before the
/// shorter way across the air to the next limb. With a segment test and a bridge test that
/// always hold, it is the Euclidean minimum spanning tree. The segment test is evaluated only
/// for edges that would join two components at their turn, which gives the same tree as
/// testing every edge first.
template <class Bridge_test>
std::vector<std::pair<std::size_t, std::size_t> >
guarded_minimum_spanning_forest(const std::vector<Vec3>& points, const Segment_test& segment_inside,
                                const Bridge_test& may_bridge,
                                std::size_t complete_graph_limit = emst_complete_graph_limit,
                                const Segment_measure& outside_share = Segment_measure())
{
  const std::size_t n = points.size();
  std::vector<std::pair<std::size_t, std::size_t> > tree;
  if(n < 2) return tree;
  std::vector<Emst_edge> edges;
  emst_candidate_edges(points, complete_graph_limit, edges);

  Disjoint_sets sets(n);
  std::vector<std::size_t> deferred;
  for(std::size_t r = 0; r < edges.size() && tree.size() + 1 < n; ++r)
  {
    const Emst_edge& e = edges[r];
    if(sets.find(e.a) == sets.find(e.b)) continue;
    if(!segment_inside(points[e.a], points[e.b])) { deferred.push_back(r); continue; }
    sets.unite(e.a, e.b);
    tree.emplace_back(e.a, e.b);
  }
  // The deferred edges by cost, lazily: an edge's share outside is measured only when its
  // length (a lower bound of its cost) comes up and it still joins two components.
  typedef std::tuple<double, bool, std::size_t> Entry;   // cost or its bound, exact, edge rank
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > queue;
  for(std::size_t r : deferred) queue.emplace(std::sqrt(edges[r].squared_length), !outside_share, r);
  while(!queue.empty() && tree.size() + 1 < n)
  {
    const Entry top = queue.top();
    queue.pop();
    const Emst_edge& e = edges[std::get<2>(top)];
    if(sets.find(e.a) == sets.find(e.b) || !may_bridge(e.a, e.b)) continue;
    if(!std::get<1>(top))
    {
      const double share = outside_share(points[e.a], points[e.b]);
      CGAL_assertion(share >= 0 && share <= 1);   // else the length is no lower bound of the cost
      queue.emplace(std::get<0>(top) * (1 + (outside_length_weight - 1) * share), true, std::get<2>(top));
      continue;
    }
    sets.unite(e.a, e.b);
    tree.emplace_back(e.a, e.b);
  }
  return tree;
}

namespace skeleton_graph_construction_impl {

inline void add_tree(Skeleton_graph& g, const std::vector<std::size_t>& live,
                     const std::vector<std::pair<std::size_t, std::size_t> >& tree)
{
  for(const auto& e : tree) g.add_edge(live[e.first], live[e.second]);
}

inline std::vector<Vec3> live_positions(const Skeleton_graph& g, const std::vector<std::size_t>& live)
{
  std::vector<Vec3> positions;
  positions.reserve(live.size());
  for(std::size_t v : live) positions.push_back(g.vertices[v].position);
  return positions;
}

} // namespace skeleton_graph_construction_impl

/// adds the spanning forest of the live vertices in which edges failing
/// `segment_inside(a, b)` come after all others (ranked by their length with the stretch
/// outside, by `outside_share`, weighted), so that touching limbs are not linked through the
/// air when an inside path exists, and in which such edges only link vertices of the same
/// object (`object[v]`, by vertex index of `g`).
inline void connect_skeletal_points(Skeleton_graph& g, const Segment_test& segment_inside,
                                    const std::vector<std::size_t>& object,
                                    const Segment_measure& outside_share = Segment_measure())
{
  const std::vector<std::size_t> live = g.live_vertices();
  const std::vector<Vec3> positions = skeleton_graph_construction_impl::live_positions(g, live);
  skeleton_graph_construction_impl::add_tree(g, live, guarded_minimum_spanning_forest(
    positions, segment_inside, [&](std::size_t a, std::size_t b) { return object[live[a]] == object[live[b]]; },
    emst_complete_graph_limit, outside_share));
}

} // namespace internal
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_INTERNAL_SKELETON_GRAPH_CONSTRUCTION_H
