// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_POINT_SET_SKELETONIZATION_INTERNAL_SKELETON_GRAPH_H
#define CGAL_POINT_SET_SKELETONIZATION_INTERNAL_SKELETON_GRAPH_H

// The working graph of the Section 6 stages. Pruning and merging delete vertices; a
// `boost::adjacency_list` with `vecS` would renumber them, so vertices are only flagged as
// removed and forwarded to the vertex that absorbed them, and one compacting copy at the
// end gives contiguous indices.

#include <CGAL/Point_set_skeletonization/internal/pipeline_data.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <cstddef>
#include <functional>
#include <utility>
#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {
namespace internal {

/// `segment_test(a, b)` is true when the segment ab lies inside the shape.
typedef std::function<bool(const Vec3&, const Vec3&)> Segment_test;
/// `outside_share(a, b)`: the share of the segment ab that lies outside the shape, in [0, 1].
typedef std::function<double(const Vec3&, const Vec3&)> Segment_measure;

struct Skeleton_graph
{
  struct Vertex
  {
    Vec3 position = Vec3::Zero();
    double radius = 0;
    std::size_t group = 0;
    bool moved = false;
    std::vector<std::size_t> members;
    bool removed = false;
  };

  std::vector<Vertex> vertices;
  std::vector<std::vector<std::size_t> > adjacency; // sorted, no self-loop, no parallel edge
  std::vector<std::size_t> forward;                 // forward[v] == v while v is alive

  std::size_t size() const { return vertices.size(); }

  bool is_alive(std::size_t v) const { return v < vertices.size() && !vertices[v].removed; }

  std::size_t add_vertex(const Vertex& vertex)
  {
    const std::size_t v = vertices.size();
    vertices.push_back(vertex);
    vertices.back().removed = false;
    adjacency.emplace_back();
    forward.push_back(v);
    return v;
  }

  bool has_edge(std::size_t a, std::size_t b) const
  {
    CGAL_precondition(a < vertices.size() && b < vertices.size());
    return std::binary_search(adjacency[a].begin(), adjacency[a].end(), b);
  }

  /// returns false, and changes nothing, for a self-loop or an existing edge.
  bool add_edge(std::size_t a, std::size_t b)
  {
    CGAL_precondition(is_alive(a) && is_alive(b));
    if(a == b) return false;
    std::vector<std::size_t>& la = adjacency[a];
    const auto it = std::lower_bound(la.begin(), la.end(), b);
    if(it != la.end() && *it == b) return false;
    la.insert(it, b);
    std::vector<std::size_t>& lb = adjacency[b];
    lb.insert(std::lower_bound(lb.begin(), lb.end(), a), a);
    return true;
  }

  void remove_edge(std::size_t a, std::size_t b)
  {
    CGAL_precondition(a < vertices.size() && b < vertices.size());
    std::vector<std::size_t>& la = adjacency[a];
    const auto ia = std::lower_bound(la.begin(), la.end(), b);
    if(ia == la.end() || *ia != b) return;
    la.erase(ia);
    std::vector<std::size_t>& lb = adjacency[b];
    const auto ib = std::lower_bound(lb.begin(), lb.end(), a);
    CGAL_assertion(ib != lb.end() && *ib == a);
    lb.erase(ib);
  }

  /// removes `v` and its edges; `v` then resolves to `absorbed_by`, which must be alive.
  void remove_vertex(std::size_t v, std::size_t absorbed_by)
  {
    CGAL_precondition(is_alive(v) && is_alive(absorbed_by) && v != absorbed_by);
    const std::vector<std::size_t> neighbors = adjacency[v];
    for(std::size_t w : neighbors) remove_edge(v, w);
    vertices[v].removed = true;
    forward[v] = absorbed_by;
  }

  std::size_t degree(std::size_t v) const { return adjacency[v].size(); }

  /// the live vertex that `v` was absorbed into (`v` itself while alive).
  std::size_t resolve(std::size_t v) const
  {
    CGAL_precondition(v < forward.size());
    // Absorbers are alive when they absorb, so the chain only moves to newer removals
    // and ends.
    while(forward[v] != v) v = forward[v];
    return v;
  }

  std::size_t number_of_live_vertices() const
  {
    std::size_t n = 0;
    for(const Vertex& v : vertices) if(!v.removed) ++n;
    return n;
  }

  std::size_t number_of_edges() const
  {
    std::size_t n = 0;
    for(const std::vector<std::size_t>& l : adjacency) n += l.size();
    return n / 2;
  }

  /// the live vertices in index order.
  std::vector<std::size_t> live_vertices() const
  {
    std::vector<std::size_t> out;
    for(std::size_t v = 0; v < vertices.size(); ++v) if(!vertices[v].removed) out.push_back(v);
    return out;
  }

  /// the Euclidean length of the segment between two vertices.
  double length(std::size_t a, std::size_t b) const
  {
    return (vertices[a].position - vertices[b].position).norm();
  }

  /// checks the invariants: symmetric sorted lists without self-loops or parallel edges,
  /// edges between live vertices only, and `forward` consistent with the flags.
  bool is_valid() const
  {
    if(adjacency.size() != vertices.size() || forward.size() != vertices.size()) return false;
    for(std::size_t v = 0; v < vertices.size(); ++v)
    {
      const std::vector<std::size_t>& l = adjacency[v];
      if(vertices[v].removed)
      {
        if(!l.empty() || forward[v] == v || forward[v] >= vertices.size()) return false;
        continue;
      }
      if(forward[v] != v) return false;
      for(std::size_t i = 0; i < l.size(); ++i)
      {
        const std::size_t w = l[i];
        if(w == v || w >= vertices.size() || vertices[w].removed) return false;
        if(i > 0 && l[i - 1] >= w) return false;
        if(!std::binary_search(adjacency[w].begin(), adjacency[w].end(), v)) return false;
      }
    }
    return true;
  }

  /// true when the live vertices form one connected component (or there are none).
  bool is_connected() const
  {
    const std::vector<std::size_t> live = live_vertices();
    if(live.empty()) return true;
    std::vector<char> seen(vertices.size(), 0);
    std::vector<std::size_t> stack(1, live.front());
    seen[live.front()] = 1;
    std::size_t reached = 1;
    while(!stack.empty())
    {
      const std::size_t v = stack.back();
      stack.pop_back();
      for(std::size_t w : adjacency[v])
        if(!seen[w]) { seen[w] = 1; ++reached; stack.push_back(w); }
    }
    return reached == live.size();
  }
};

/// the graph of the skeletal points, without edges; vertex i is skeletal point i.
inline Skeleton_graph make_skeleton_graph(const std::vector<Skeletal_point>& points)
{
  Skeleton_graph g;
  g.vertices.reserve(points.size());
  g.adjacency.reserve(points.size());
  g.forward.reserve(points.size());
  for(const Skeletal_point& p : points)
  {
    Skeleton_graph::Vertex v;
    v.position = p.position;
    v.radius = p.radius;
    v.group = p.group;
    v.moved = p.moved;
    v.members = p.members;
    g.add_vertex(v);
  }
  return g;
}

/// numbers the live vertices 0..s-1 in index order; `old_to_new[v]` is the new index of
/// `g.resolve(v)`, for every vertex, removed or not.
inline void compact(const Skeleton_graph& g, std::vector<std::size_t>& old_to_new)
{
  const std::size_t n = g.vertices.size();
  std::vector<std::size_t> number(n, no_index);
  std::size_t next = 0;
  for(std::size_t v = 0; v < n; ++v)
    if(!g.vertices[v].removed) number[v] = next++;
  old_to_new.assign(n, no_index);
  for(std::size_t v = 0; v < n; ++v) old_to_new[v] = number[g.resolve(v)];
}

} // namespace internal
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_INTERNAL_SKELETON_GRAPH_H
