// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_POINT_SET_SKELETONIZATION_INTERNAL_SKELETON_PRUNING_H
#define CGAL_POINT_SET_SKELETONIZATION_INTERNAL_SKELETON_PRUNING_H

// Spurious branch pruning (Section 6.1). Lengths are relative to the skeleton diameter,
// the largest distance between two skeleton vertices. Beyond the paper, the branches whose
// tip lies inside the tube of another part of the skeleton.

#include <CGAL/Point_set_skeletonization/Parameters.h>
#include <CGAL/Point_set_skeletonization/internal/Skeleton_graph.h>
#include <CGAL/Point_set_skeletonization/internal/constants.h>
#include <CGAL/Point_set_skeletonization/internal/pipeline_data.h>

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

/// the largest distance between two live vertices, exactly. Pairs are scanned by
/// decreasing distance to the box centre c, and |pq| <= |pc| + |qc| stops the scan early,
/// which makes elongated skeletons (the usual case) far cheaper than all pairs.
inline double skeleton_diameter(const Skeleton_graph& g)
{
  const std::vector<std::size_t> live = g.live_vertices();
  const std::size_t n = live.size();
  if(n < 2) return 0;
  std::vector<Vec3> p;
  p.reserve(n);
  for(std::size_t v : live) p.push_back(g.vertices[v].position);

  Vec3 lo = p[0], hi = p[0];
  for(const Vec3& q : p) { lo = lo.cwiseMin(q); hi = hi.cwiseMax(q); }
  const Vec3 c = 0.5 * (lo + hi);
  std::vector<double> r(n);
  for(std::size_t i = 0; i < n; ++i) r[i] = (p[i] - c).norm();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
    return r[i] > r[j] || (r[i] == r[j] && i < j);
  });

  // A first lower bound from a double sweep, so that the scan stops soon.
  auto farthest = [&](std::size_t from) {
    std::size_t best = from;
    double best2 = -1;
    for(std::size_t i = 0; i < n; ++i)
    {
      const double d2 = (p[i] - p[from]).squaredNorm();
      if(d2 > best2) { best2 = d2; best = i; }
    }
    return best;
  };
  const std::size_t s0 = farthest(order[0]);
  const std::size_t s1 = farthest(s0);
  double best2 = (p[s0] - p[s1]).squaredNorm();
  double best = std::sqrt(best2);

  // The slack keeps a pair that rounding would put just below the bound.
  const double slack = 1 + 1e-12;
  for(std::size_t oi = 0; oi + 1 < n; ++oi)
  {
    const std::size_t i = order[oi];
    if((r[i] + r[order[oi + 1]]) * slack < best) break;
    for(std::size_t oj = oi + 1; oj < n; ++oj)
    {
      const std::size_t j = order[oj];
      if((r[i] + r[j]) * slack < best) break;
      const double d2 = (p[i] - p[j]).squaredNorm();
      if(d2 > best2) { best2 = d2; best = std::sqrt(d2); }
    }
  }
  return best;
}

/// a tip of the graph and the vertices up to (not including) its anchor.
struct Pruning_branch
{
  double length = 0;                // polyline length, or the paper's measure
  std::size_t tip = 0;
  std::size_t anchor = 0;           // the vertex that stays (a junction, normally)
  std::vector<std::size_t> path;    // tip first, then towards the anchor
};

/// walks from the degree-1 vertex `tip` through degree-2 vertices to the first vertex of
/// another degree, which becomes the anchor. Cannot loop: a walk entering a cycle would
/// meet a vertex of degree 3 or more first.
inline Pruning_branch trace_terminal_branch(const Skeleton_graph& g, std::size_t tip)
{
  CGAL_precondition(g.is_alive(tip) && g.degree(tip) == 1);
  Pruning_branch b;
  b.tip = tip;
  b.path.push_back(tip);
  std::size_t prev = tip, cur = g.adjacency[tip][0];
  b.length = g.length(prev, cur);
  while(g.degree(cur) == 2)
  {
    const std::size_t next = g.adjacency[cur][0] == prev ? g.adjacency[cur][1] : g.adjacency[cur][0];
    b.path.push_back(cur);
    b.length += g.length(cur, next);
    prev = cur;
    cur = next;
  }
  b.anchor = cur;
  return b;
}

inline bool pruning_branch_less(const Pruning_branch& x, const Pruning_branch& y)
{
  return std::tie(x.length, x.tip) < std::tie(y.length, y.tip);
}

inline void remove_pruning_branch(Skeleton_graph& g, const Pruning_branch& b)
{
  for(std::size_t v : b.path) g.remove_vertex(v, b.anchor);
}

/// default rule: terminal branches whose polyline length is below `threshold`, shortest
/// first, until none is left. Without `needs_junction`, a whole chain component may also
/// go, down to its lowest-index endpoint (in a connected graph a chain is never shorter
/// than the diameter, so this only touches stray components).
inline std::size_t prune_terminal_branches(Skeleton_graph& g, double threshold, bool needs_junction)
{
  // A removal lowers the degree of its anchor only, and creates no endpoint. When an
  // anchor stops being a junction, the branches through it get longer. So the heap holds
  // one entry per tip whose key never exceeds the tip's current branch length, and the
  // smallest entry is exact once re-traced: a lazy, exact shortest-first order.
  typedef std::tuple<double, std::size_t, std::size_t> Entry;  // (length, tip, anchor)
  auto qualifies = [&](const Pruning_branch& b) {
    if(b.length >= threshold) return false;
    if(g.degree(b.anchor) >= 3) return true;
    // A chain component is seen from both ends; keep the walk from the higher end.
    return !needs_junction && g.degree(b.anchor) == 1 && b.anchor < b.tip;
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > heap;
  for(std::size_t v : g.live_vertices())
  {
    if(g.degree(v) != 1) continue;
    const Pruning_branch b = trace_terminal_branch(g, v);
    if(qualifies(b)) heap.push(Entry(b.length, b.tip, b.anchor));
  }

  std::size_t removed = 0;
  while(!heap.empty())
  {
    const Entry top = heap.top();
    heap.pop();
    const std::size_t tip = std::get<1>(top);
    if(!g.is_alive(tip) || g.degree(tip) != 1) continue;
    const Pruning_branch b = trace_terminal_branch(g, tip);
    if(!qualifies(b)) continue;
    if(b.anchor != std::get<2>(top) || b.length != std::get<0>(top))
    {
      heap.push(Entry(b.length, b.tip, b.anchor));
      continue;
    }
    remove_pruning_branch(g, b);
    ++removed;
  }
  return removed;
}

/// the paper's rules, one pass over the graph as it is on entry: rule B removes a tip h-j
/// with deg(j) = 2 hanging from a junction i when |ih| is below `threshold`, then rule A
/// removes a tip j-i when |ij| is below `threshold` (with `needs_junction`, only when i is
/// a junction). Rule B goes first so that a short two-edge tip goes as a whole. A rule is
/// applied only if its vertices still have the degrees it was found with.
inline std::size_t prune_paper_rules(Skeleton_graph& g, double threshold, bool needs_junction)
{
  std::vector<Pruning_branch> rule_a, rule_b;
  for(std::size_t v : g.live_vertices())
  {
    if(g.degree(v) != 1) continue;
    const std::size_t j = g.adjacency[v][0];
    const double edge = g.length(v, j);
    if(edge < threshold && (!needs_junction || g.degree(j) >= 3))
    {
      Pruning_branch b;
      b.length = edge; b.tip = v; b.anchor = j; b.path.push_back(v);
      rule_a.push_back(b);
    }
    if(g.degree(j) == 2)
    {
      const std::size_t i = g.adjacency[j][0] == v ? g.adjacency[j][1] : g.adjacency[j][0];
      const double span = g.length(v, i);
      if(g.degree(i) >= 3 && span < threshold)
      {
        Pruning_branch b;
        b.length = span; b.tip = v; b.anchor = i; b.path.push_back(v); b.path.push_back(j);
        rule_b.push_back(b);
      }
    }
  }
  std::sort(rule_a.begin(), rule_a.end(), pruning_branch_less);
  std::sort(rule_b.begin(), rule_b.end(), pruning_branch_less);

  std::size_t removed = 0;
  for(const Pruning_branch& b : rule_b)
  {
    const std::size_t j = b.path[1];
    if(!g.is_alive(b.tip) || !g.is_alive(j) || !g.is_alive(b.anchor)) continue;
    if(g.degree(b.tip) != 1 || g.degree(j) != 2 || !g.has_edge(b.tip, j) || !g.has_edge(j, b.anchor)) continue;
    if(g.degree(b.anchor) < 3) continue;
    remove_pruning_branch(g, b);
    ++removed;
  }
  for(const Pruning_branch& b : rule_a)
  {
    if(!g.is_alive(b.tip) || !g.is_alive(b.anchor)) continue;
    if(g.degree(b.tip) != 1 || !g.has_edge(b.tip, b.anchor)) continue;
    if(needs_junction && g.degree(b.anchor) < 3) continue;
    remove_pruning_branch(g, b);
    ++removed;
  }
  return removed;
}

/// the distance from `p` to the segment [a, b]; `t` receives the parameter of the closest point.
inline double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b, double& t)
{
  const Vec3 ab = b - a;
  const double l2 = ab.squaredNorm();
  t = l2 > 0 ? (std::min)(1.0, (std::max)(0.0, (p - a).dot(ab) / l2)) : 0.0;
  return (p - (a + t * ab)).norm();
}

/// whether the tip of branch `b` lies inside the tube (the radius interpolated along each
/// edge) of an edge off the branch, the junction's other edges included: with `short_branch`,
/// any such edge; otherwise only one the branch runs alongside, parallel to it near the tip,
/// and none whose tube holds the tip at a free end (the loose end of a broken handle, facing
/// another one).
inline bool tip_inside_tube(const Skeleton_graph& g, const Pruning_branch& b, bool short_branch,
                            std::vector<char>& on_branch)
{
  CGAL_precondition(on_branch.size() == g.size());
  for(std::size_t v : b.path) on_branch[v] = 1;
  const Vec3& tip = g.vertices[b.tip].position;
  // the direction near the tip: from the branch vertex one junction radius back
  const double back_length = g.vertices[b.anchor].radius;
  Vec3 back = g.vertices[b.anchor].position;
  double walked = 0;
  for(std::size_t i = 1; i < b.path.size(); ++i)
  {
    walked += g.length(b.path[i - 1], b.path[i]);
    if(walked >= back_length) { back = g.vertices[b.path[i]].position; break; }
  }
  const Vec3 direction = tip - back;
  bool inside = false, alongside = false, at_free_end = false;
  for(std::size_t u = 0; u < g.size(); ++u)
  {
    if(!g.is_alive(u) || on_branch[u]) continue;
    for(std::size_t w : g.adjacency[u])
    {
      if(w < u || on_branch[w]) continue;
      const Vec3& pu = g.vertices[u].position;
      const Vec3& pw = g.vertices[w].position;
      double t;
      const double d = distance_to_segment(tip, pu, pw, t);
      if(!(d < (1 - t) * g.vertices[u].radius + t * g.vertices[w].radius)) continue;
      inside = true;
      if((t <= 0 && g.degree(u) == 1) || (t >= 1 && g.degree(w) == 1)) { at_free_end = true; continue; }
      const Vec3 edge = pw - pu;
      const double norms = direction.norm() * edge.norm();
      if(norms > 0 && std::abs(direction.dot(edge)) >= tube_alongside_cosine * norms) alongside = true;
    }
  }
  for(std::size_t v : b.path) on_branch[v] = 0;
  return short_branch ? inside : alongside && !at_free_end;
}

/// removes the terminal branches, hanging from a junction, whose tip lies inside the tube of
/// another part of the skeleton: those at most `tube_spur_radii` radii of their junction
/// long, and with `alongside` longer ones that run beside that part (a second strand).
/// Each round takes the branches by increasing length, re-traced, until a round removes
/// none; returns how many went. Edges whose ends have no radius contain nothing.
inline std::size_t prune_branches_inside_tubes(Skeleton_graph& g, bool alongside)
{
  std::size_t removed = 0;
  std::vector<char> on_branch(g.size(), 0);
  for(bool changed = true; changed;)
  {
    changed = false;
    std::vector<Pruning_branch> branches;
    for(std::size_t v : g.live_vertices())
    {
      if(g.degree(v) != 1) continue;
      Pruning_branch b = trace_terminal_branch(g, v);
      if(g.degree(b.anchor) >= 3) branches.push_back(std::move(b));
    }
    std::sort(branches.begin(), branches.end(), pruning_branch_less);
    for(const Pruning_branch& found : branches)
    {
      // an earlier removal may have changed the branch
      if(!g.is_alive(found.tip) || g.degree(found.tip) != 1) continue;
      const Pruning_branch b = trace_terminal_branch(g, found.tip);
      if(g.degree(b.anchor) < 3) continue;
      const bool short_branch = b.length <= tube_spur_radii * g.vertices[b.anchor].radius;
      if(!short_branch && !alongside) continue;
      if(!tip_inside_tube(g, b, short_branch, on_branch)) continue;
      remove_pruning_branch(g, b);
      ++removed;
      changed = true;
    }
  }
  CGAL_postcondition(g.is_valid());
  return removed;
}

/// removes spurious branches (Section 6.1) and returns how many were removed. A removed
/// vertex forwards to the vertex its branch hung from. `alpha` is relative to the
/// diameter of the skeleton on entry.
inline std::size_t prune_skeleton(Skeleton_graph& g, double alpha, Pruning_rule rule, bool needs_junction)
{
  CGAL_precondition(alpha >= 0);
  const double threshold = alpha * skeleton_diameter(g);
  if(threshold <= 0) return 0;
  const std::size_t removed = rule == Pruning_rule::Paper ? prune_paper_rules(g, threshold, needs_junction)
                                                          : prune_terminal_branches(g, threshold, needs_junction);
  CGAL_postcondition(g.is_valid());
  return removed;
}

} // namespace internal
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_INTERNAL_SKELETON_PRUNING_H
