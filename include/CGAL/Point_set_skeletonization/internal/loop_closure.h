// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_POINT_SET_SKELETONIZATION_INTERNAL_LOOP_CLOSURE_H
#define CGAL_POINT_SET_SKELETONIZATION_INTERNAL_LOOP_CLOSURE_H

// Loop forming (Section 6.4). A spanning tree cannot represent a handle: the tree has a
// gap across each handle, whose two sides are endpoints about one edge apart. Closing
// such pairs restores the cycles.

#include <CGAL/Point_set_skeletonization/internal/Debug.h>
#include <CGAL/Point_set_skeletonization/internal/Disjoint_sets.h>
#include <CGAL/Point_set_skeletonization/internal/Neighbor_search.h>
#include <CGAL/Point_set_skeletonization/internal/Skeleton_graph.h>
#include <CGAL/Point_set_skeletonization/internal/pipeline_data.h>
#include <CGAL/Point_set_skeletonization/internal/constants.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {
namespace internal {

/// the graph distance from `a` to `b`, by Dijkstra from `a`, which stops as soon as the
/// frontier reaches `bound` (the distance is then infinite, as when `b` is not connected);
/// `previous`, when given, gets each reached vertex's predecessor on its shortest path.
inline double graph_distance(const Skeleton_graph& g, std::size_t a, std::size_t b, double bound,
                             std::vector<std::size_t>* previous = nullptr)
{
  const double infinity = std::numeric_limits<double>::infinity();
  typedef std::pair<double, std::size_t> Entry;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > queue;
  std::vector<double> dist(g.size(), infinity);
  if(previous) previous->assign(g.size(), no_index);
  dist[a] = 0;
  queue.push(Entry(0., a));
  while(!queue.empty())
  {
    const Entry top = queue.top();
    queue.pop();
    const std::size_t v = top.second;
    if(top.first > dist[v]) continue;
    if(top.first >= bound) return infinity;
    if(v == b) return top.first;
    for(std::size_t w : g.adjacency[v])
    {
      const double d = top.first + g.length(v, w);
      if(d < dist[w]) { dist[w] = d; if(previous) (*previous)[w] = v; queue.push(Entry(d, w)); }
    }
  }
  return infinity;
}

/// true when the graph distance between `a` and `b` is at least `bound` (or infinite).
inline bool graph_distance_at_least(const Skeleton_graph& g, std::size_t a, std::size_t b, double bound)
{
  return graph_distance(g, a, b, bound) >= bound;
}

/// the vertices of a shortest path from `a` to `b` in the graph, both included (empty when
/// they are not connected).
inline std::vector<std::size_t> shortest_path(const Skeleton_graph& g, std::size_t a, std::size_t b)
{
  std::vector<std::size_t> previous;
  std::vector<std::size_t> path;
  if(graph_distance(g, a, b, std::numeric_limits<double>::infinity(), &previous) == std::numeric_limits<double>::infinity())
    return path;
  for(std::size_t v = b; v != a; v = previous[v]) path.push_back(v);
  path.push_back(a);
  std::reverse(path.begin(), path.end());
  return path;
}

/// true when the closed polygon through `cycle` goes round a hole of the shape. At least half
/// of the segments of the fan from its centroid to its corners must leave the shape: a ring of
/// vertices across a plate, or two strands side by side in a straight tube, span a disk that
/// lies inside (but for a few segments where noise makes the inside test fail). And fewer than
/// half of the corners may have a twin: the nearest corner to which the way along the cycle
/// is at least `cycle_shortcut_ratio` times the distance, when the segment to it lies inside.
/// Two strands side by side in a bent tube pass the fan test, since their centroid lies outside
/// the bend, but each corner has its twin on the other strand; round a hole, such a corner lies
/// across the hole (and on a round cycle there is none). Fewer than 3 corners (two vertices of
/// separate components, whose path is empty) make no cycle.
inline bool cycle_goes_round_a_hole(const std::vector<Vec3>& cycle, const Segment_test& segment_inside)
{
  const std::size_t m = cycle.size();
  if(m < 3) return false;
  Vec3 centre = Vec3::Zero();
  for(const Vec3& p : cycle) centre += p;
  centre /= double(m);
  std::size_t leaving = 0;
  for(const Vec3& p : cycle)
    if(!segment_inside(centre, p)) ++leaving;
  if(2 * leaving < m) return false;

  std::vector<double> arc(m + 1, 0.);
  for(std::size_t i = 0; i < m; ++i) arc[i + 1] = arc[i] + (cycle[(i + 1) % m] - cycle[i]).norm();
  const double length = arc[m];
  std::size_t twins = 0;
  for(std::size_t i = 0; i < m; ++i)
  {
    std::size_t nearest = m;
    double nearest_distance = std::numeric_limits<double>::infinity();
    for(std::size_t j = 0; j < m; ++j)
    {
      const std::size_t steps = (std::min)((i + m - j) % m, (j + m - i) % m);
      const double along = (std::min)(std::abs(arc[i] - arc[j]), length - std::abs(arc[i] - arc[j]));
      const double d = (cycle[i] - cycle[j]).norm();
      if(steps < 2 || along < cycle_shortcut_ratio * d) continue;
      if(d < nearest_distance) { nearest_distance = d; nearest = j; }
    }
    if(nearest < m && segment_inside(cycle[i], cycle[nearest])) ++twins;
  }
  return 2 * twins < m;
}

/// two vertices whose input points touch on the k-NN graph, and the centre of the contact.
struct Touching_vertices
{
  std::size_t a;
  std::size_t b;
  Vec3 contact;
};

/// a pair of vertices `a < b` that could be joined, where the way round through the graph
/// must be at least `ratio` times their distance; `through_contact`: where their segment
/// leaves the shape, the segments to and from `contact` may join them instead.
struct Loop_candidate
{
  double length;
  std::size_t a;
  std::size_t b;
  double ratio = loop_graph_distance_ratio;
  bool through_contact = false;
  Vec3 contact = Vec3::Zero();

  bool operator<(const Loop_candidate& o) const
  {
    return std::tie(length, a, b) < std::tie(o.length, o.a, o.b);
  }
};

/// ē(v) for each vertex of `queries`: the mean length of the distinct edges incident to
/// the `k` nearest other live vertices of v (0 when they have no edge).
inline std::vector<double> local_mean_edge_lengths(const Skeleton_graph& g, const std::vector<std::size_t>& queries,
                                                   std::size_t k)
{
  std::vector<double> out(queries.size(), 0.);
  const std::vector<std::size_t> live = g.live_vertices();
  if(live.size() < 2 || k == 0) return out;
  std::vector<std::size_t> local(g.size(), no_index);
  std::vector<Vec3> points;
  points.reserve(live.size());
  for(std::size_t i = 0; i < live.size(); ++i)
  {
    points.push_back(g.vertices[live[i]].position);
    local[live[i]] = i;
  }
  const Position_search search(points);
  std::vector<std::size_t> neighbors;
  std::vector<std::pair<std::size_t, std::size_t> > edges;
  for(std::size_t q = 0; q < queries.size(); ++q)
  {
    CGAL_precondition(g.is_alive(queries[q]));
    search.k_nearest_of(local[queries[q]], k, neighbors);
    edges.clear();
    for(std::size_t i : neighbors)
    {
      const std::size_t v = live[i];
      for(std::size_t w : g.adjacency[v]) edges.emplace_back((std::min)(v, w), (std::max)(v, w));
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    if(edges.empty()) continue;
    double sum = 0;
    for(const auto& e : edges) sum += g.length(e.first, e.second);
    out[q] = sum / double(edges.size());
  }
  return out;
}

/// joins endpoints to form the loops of a shape with handles (Section 6.4) and returns the
/// number of loops formed (each one edge, or two through a contact). A candidate is an
/// endpoint a and another vertex b (an endpoint, as in the paper, or an inner vertex: with two
/// handles or more the spanning tree can end both loose ends of a handle against chains) with |ab| <= loop_factor max((ē(a) + ē(b)) / 2,
/// 2 max(r(a), r(b))), where ē averages the edges around the `k` nearest vertices and r is the
/// local radius. It is joined only if the graph distance is at least
/// `loop_graph_distance_ratio` |ab| (a real loop, not a fold between sibling tips) and
/// `segment_inside(a, b)` holds (no bridge through the air), and the new cycle goes round a
/// hole (`cycle_goes_round_a_hole()`). With `expected_genus` = -1 every such candidate is
/// joined, shortest first, each endpoint at most once; with g >= 0 at most g of them, and
/// when g = 1 and none was joined, the closest endpoint pair of one component whose segment
/// is inside.
/// Two vertices of `touching`, at least one an endpoint (their input points touch on the
/// surface, as the two sides of a break in a tube do, or a loose end and the chain it broke
/// from) are candidates too, at any distance, and need a graph distance of
/// only `loop_touching_graph_distance_ratio` |ab|; where their segment leaves the shape (a
/// bent tube), they are joined through a new vertex at the centre of their contact. Where
/// both ways leave it, `outside_share`, when given, may still let one of them through: the
/// one with the smaller share of samples outside (the segment on a tie; through the contact,
/// the mean of the two halves weighted by their lengths), if that share is at most
/// `touching_outside_share` (the inside test fails on a few samples of a thin or noisy tube).
inline std::size_t close_loops(Skeleton_graph& g, std::size_t k, double loop_factor, int expected_genus,
                               const Segment_test& segment_inside,
                               const std::vector<Touching_vertices>& touching = {},
                               const Segment_measure& outside_share = Segment_measure())
{
  CGAL_precondition(expected_genus >= -1);
  if(expected_genus == 0) return 0;
  std::vector<std::size_t> endpoints;
  for(std::size_t v : g.live_vertices()) if(g.degree(v) == 1) endpoints.push_back(v);
  if(endpoints.size() < 2) return 0;

  const std::vector<double> mean_edge = local_mean_edge_lengths(g, endpoints, k);
  auto threshold = [&](std::size_t i, std::size_t b, double mean_edge_b)
  {
    // The paper's "twice the average edge length", or twice the local tube diameter:
    // skeletal points of adjacent groups can be farther apart than the edges within a
    // group, and the radius of a loose end is often underestimated.
    const double edge_scale = 0.5 * (mean_edge[i] + mean_edge_b);
    const double radius_scale = 2 * (std::max)(g.vertices[endpoints[i]].radius, g.vertices[b].radius);
    return loop_factor * (std::max)(edge_scale, radius_scale);
  };
  std::vector<Loop_candidate> all_pairs, candidates;
  std::vector<char> is_endpoint(g.size(), 0);
  for(std::size_t v : endpoints) is_endpoint[v] = 1;
  for(std::size_t i = 0; i < endpoints.size(); ++i)
    for(std::size_t j = i + 1; j < endpoints.size(); ++j)
    {
      const Loop_candidate c{g.length(endpoints[i], endpoints[j]), endpoints[i], endpoints[j]};
      all_pairs.push_back(c);
      if(c.length <= threshold(i, endpoints[j], mean_edge[j])) candidates.push_back(c);
    }
  // An endpoint may also close a loop onto the inside of a chain: with two handles or more
  // the spanning tree can end both loose ends of one handle against chains, not endpoints.
  for(std::size_t i = 0; i < endpoints.size(); ++i)
    for(std::size_t b : g.live_vertices())
    {
      if(is_endpoint[b] || b == endpoints[i]) continue;
      const double length = g.length(endpoints[i], b);
      if(length <= threshold(i, b, mean_edge[i]))
        candidates.push_back(Loop_candidate{length, (std::min)(endpoints[i], b), (std::max)(endpoints[i], b)});
    }
  for(const Touching_vertices& t : touching)
  {
    if(t.a == t.b || (!is_endpoint[t.a] && !is_endpoint[t.b])) continue;
    Loop_candidate c{g.length(t.a, t.b), (std::min)(t.a, t.b), (std::max)(t.a, t.b)};
    c.ratio = loop_touching_graph_distance_ratio;
    c.through_contact = true;
    c.contact = t.contact;
    auto same = std::find_if(candidates.begin(), candidates.end(),
                             [&c](const Loop_candidate& o) { return o.a == c.a && o.b == c.b; });
    if(same == candidates.end()) candidates.push_back(c);
    else *same = c;
  }
  std::sort(candidates.begin(), candidates.end());

  const std::size_t limit = expected_genus < 0 ? (std::numeric_limits<std::size_t>::max)()
                                               : std::size_t(expected_genus);
  std::vector<char> used(g.size(), 0);
  std::size_t added = 0;
  // with CGAL_POINT_SET_SKELETONIZATION_VERBOSE, what became of each candidate, and why
#define CGAL_PSS_TRACE_LOOP(what) CGAL_PSS_TRACE("loop forming: (" << g.vertices[c.a].position.transpose() << ") to (" \
    << g.vertices[c.b].position.transpose() << "), " << c.length << " apart" << (c.through_contact ? ", touching" : "") << ": " << what)
  for(const Loop_candidate& c : candidates)
  {
    if(added >= limit) { CGAL_PSS_TRACE("loop forming: the expected genus is reached"); break; }
    // each endpoint closes at most one loop (an inner vertex may take several)
    if((is_endpoint[c.a] && used[c.a]) || (is_endpoint[c.b] && used[c.b]) || g.has_edge(c.a, c.b))
    { CGAL_PSS_TRACE_LOOP("already an edge, or an endpoint already joined"); continue; }
    // The distance is taken on the current graph, so that an earlier loop counts.
    if(!graph_distance_at_least(g, c.a, c.b, c.ratio * c.length))
    { CGAL_PSS_TRACE_LOOP("the way round is too short"); continue; }
    const Vec3 pa = g.vertices[c.a].position, pb = g.vertices[c.b].position;
    bool direct = segment_inside(pa, pb);
    if(!direct && !(c.through_contact && segment_inside(pa, c.contact) && segment_inside(c.contact, pb)))
    {
      if(!c.through_contact || !outside_share)
      { CGAL_PSS_TRACE_LOOP("the segment leaves the shape"); continue; }
      // their points touch: a short stretch outside is taken for a failure of the inside test
      const double to = (c.contact - pa).norm(), from = (pb - c.contact).norm();
      const double share_direct = outside_share(pa, pb);
      const double share_contact = to + from > 0
        ? (to * outside_share(pa, c.contact) + from * outside_share(c.contact, pb)) / (to + from) : 1.;
      if((std::min)(share_direct, share_contact) > touching_outside_share)
      {
        CGAL_PSS_TRACE_LOOP("the segment leaves the shape (" << share_direct << " of it outside, " << share_contact
                            << " of the way through the contact; at most " << touching_outside_share << ")");
        continue;
      }
      direct = share_direct <= share_contact;
      CGAL_PSS_TRACE_LOOP("a failure of the inside test on " << (std::min)(share_direct, share_contact) << " of the way"
                          << (direct ? "" : " through the contact") << " (at most " << touching_outside_share << ")");
    }
    std::vector<Vec3> cycle;
    for(std::size_t v : shortest_path(g, c.a, c.b)) cycle.push_back(g.vertices[v].position);
    if(!direct) cycle.push_back(c.contact);
    if(!cycle_goes_round_a_hole(cycle, segment_inside))
    { CGAL_PSS_TRACE_LOOP("the cycle goes round no hole"); continue; }
    CGAL_PSS_TRACE_LOOP("joined" << (direct ? "" : " through the contact"));
    if(direct) g.add_edge(c.a, c.b);
    else
    {
      Skeleton_graph::Vertex middle;
      middle.position = c.contact;
      middle.radius = 0.5 * (g.vertices[c.a].radius + g.vertices[c.b].radius);
      middle.group = g.vertices[c.a].group;
      const std::size_t m = g.add_vertex(middle);
      g.add_edge(c.a, m);
      g.add_edge(m, c.b);
    }
    used[c.a] = used[c.b] = 1;
    ++added;
  }

  // The paper's genus-1 rule: the closest endpoints, whatever the local edge lengths, of one
  // component (two objects stay apart).
  if(expected_genus == 1 && added == 0)
  {
    Disjoint_sets components(g.size());
    for(std::size_t v : g.live_vertices())
      for(std::size_t w : g.adjacency[v]) components.unite(v, w);
    std::sort(all_pairs.begin(), all_pairs.end());
    for(const Loop_candidate& c : all_pairs)
    {
      if(g.has_edge(c.a, c.b)) continue;
      if(components.find(c.a) != components.find(c.b)) continue;
      if(!segment_inside(g.vertices[c.a].position, g.vertices[c.b].position)) continue;
      CGAL_PSS_TRACE_LOOP("joined (the closest endpoints of a shape of genus 1)");
      g.add_edge(c.a, c.b);
      ++added;
      break;
    }
  }
#undef CGAL_PSS_TRACE_LOOP
  CGAL_postcondition(g.is_valid());
  return added;
}

} // namespace internal
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_INTERNAL_LOOP_CLOSURE_H
