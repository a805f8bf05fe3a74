// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_POINT_SET_SKELETONIZATION_INTERNAL_THIN_PART_COMPLETION_H
#define CGAL_POINT_SET_SKELETONIZATION_INTERNAL_THIN_PART_COMPLETION_H

// Thin parts that the paper's skeleton misses: where a shape is thick for the most part, the
// cross-section centroids make its skeleton, but a branch a spacing or two in radius gets no
// centroid and no skeleton. The points far from the skeleton mark those parts; each part
// that runs away from the skeleton gets the level-set skeleton of its own points, joined to
// the skeleton by one edge where the part's points touch the points the skeleton reaches.

#include <CGAL/Point_set_skeletonization/internal/Disjoint_sets.h>
#include <CGAL/Point_set_skeletonization/internal/Neighbor_search.h>
#include <CGAL/Point_set_skeletonization/internal/Skeleton_graph.h>
#include <CGAL/Point_set_skeletonization/internal/level_set_skeleton.h>
#include <CGAL/Point_set_skeletonization/internal/parallel_for.h>
#include <CGAL/Point_set_skeletonization/internal/pipeline_data.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {
namespace internal {

/// The choices of the stage, in units of the spacing and of the local radius; measured on the
/// ground-truth shapes (a tree with twigs 1.5 spacings in radius; the thick shapes, noisy or
/// not, get nothing), \cgal's models and the raw scans.
struct Thin_part_settings
{
  double reach_radii = 3;            // a point is reached within this many local radii (plus 2 spacings) of the skeleton
  double reach_spacings = 2;
  std::size_t min_part_points = 50;  // smaller parts are the ends of tubes and noise
  std::size_t graph_neighbors = 10;  // the parts are connected on the k-NN graph ...
  double link_factor = 3;            // ... by edges at most this many spacings long
  double min_length_radii = 4;       // a part's skeleton at least this many of its radii long
  double min_departure = 0.5;        // and going away from the skeleton by this share of its length
};

struct Thin_part_statistics
{
  std::size_t added = 0;  // parts whose skeleton was added
};

/// adds to `graph` the skeletons of the parts of the points that it does not reach, and gives
/// the graph vertex of each point of an added part in `vertex_of_point` (`no_index` for the
/// others). A point is not reached when it lies farther than `reach_radii` local radii plus
/// `reach_spacings` spacings from every sample of the graph's edges. The local radius of a
/// vertex is its distance to the nearest point (`nearest_point_distance`), interpolated along
/// the edges, which are sampled at most half a local radius apart (and at least one average
/// spacing). The unreached points are grouped into parts on the k-NN graph. A part gets the
/// level-set skeleton of its own points, without cycles, when that skeleton is long (a thin
/// branch, not a patch of noise) and goes away from the graph (a strip of surface beside a
/// thick part, where the graph runs off-centre, stays at the same distance along its length).
/// It is joined by one edge: from its vertex of a point whose k-NN graph neighbour is reached,
/// to the graph vertex that reaches that neighbour, the shortest such edge. A part without
/// such neighbours (an object of its own) stays a component of its own.
template <class ConcurrencyTag, class NearestPointDistance>
Thin_part_statistics add_thin_parts(Skeleton_graph& graph, const std::vector<Vec3>& positions,
                                    const Neighbor_lists& neighbors, const std::vector<double>& spacing,
                                    double average_spacing, Level_set_settings level_sets,
                                    NearestPointDistance nearest_point_distance, const Thin_part_settings& settings,
                                    std::vector<std::size_t>& vertex_of_point)
{
  Thin_part_statistics stats;
  const std::size_t n = positions.size();
  vertex_of_point.assign(n, no_index);
  level_sets.form_cycles = false;   // a branch; the handles are the paper's loop forming's
  std::vector<double> vertex_radius(graph.size(), 0);
  parallel_for<ConcurrencyTag>(graph.size(), [&](std::size_t v)
  {
    if(graph.is_alive(v)) vertex_radius[v] = nearest_point_distance(graph.vertices[v].position);
  });
  // samples of the graph, each with its nearest vertex along its edge and its local radius
  std::vector<Vec3> sample;
  std::vector<double> sample_radius;
  std::vector<std::size_t> sample_vertex;
  for(std::size_t v = 0; v < graph.size(); ++v)
  {
    if(!graph.is_alive(v)) continue;
    sample.push_back(graph.vertices[v].position);
    sample_radius.push_back(vertex_radius[v]);
    sample_vertex.push_back(v);
    for(std::size_t w : graph.adjacency[v])
    {
      if(w < v) continue;
      const Vec3 a = graph.vertices[v].position, b = graph.vertices[w].position;
      const double step = (std::max)(average_spacing, 0.5 * (std::min)(vertex_radius[v], vertex_radius[w]));
      const std::size_t pieces = std::size_t(std::ceil((b - a).norm() / step));
      for(std::size_t k = 1; k < pieces; ++k)
      {
        const double t = double(k) / double(pieces);
        sample.push_back(a + t * (b - a));
        sample_radius.push_back((1 - t) * vertex_radius[v] + t * vertex_radius[w]);
        sample_vertex.push_back(2 * k < pieces ? v : w);
      }
    }
  }
  if(sample.empty() || n < 2) return stats;
  const Position_search samples(sample);

  std::vector<char> unreached(n, 0);
  parallel_for<ConcurrencyTag>(n, [&](std::size_t i)
  {
    const std::size_t s = samples.nearest(positions[i]);
    unreached[i] = (positions[i] - sample[s]).norm() > settings.reach_radii * sample_radius[s] + settings.reach_spacings * spacing[i];
  });
  if(std::find(unreached.begin(), unreached.end(), char(1)) == unreached.end()) return stats;
  const std::size_t k = (std::min)(settings.graph_neighbors, neighbors.k);
  auto linked = [&](std::size_t i, std::size_t j) { return within_link_length(positions, spacing, i, j, settings.link_factor); };
  Disjoint_sets sets(n);
  for(std::size_t i = 0; i < n; ++i)
    if(unreached[i])
      for(const std::size_t* q = neighbors.begin(i); q != neighbors.begin(i) + k; ++q)
        if(unreached[*q] && linked(i, *q)) sets.unite(i, *q);
  std::vector<std::size_t> number(n, no_index);
  std::vector<std::vector<std::size_t> > parts;
  for(std::size_t i = 0; i < n; ++i)
  {
    if(!unreached[i]) continue;
    const std::size_t r = sets.find(i);
    if(number[r] == no_index) { number[r] = parts.size(); parts.emplace_back(); }
    parts[number[r]].push_back(i);
  }

  for(const std::vector<std::size_t>& members : parts)
  {
    if(members.size() < settings.min_part_points) continue;
    // the level-set skeleton of the part's own points
    std::vector<Vec3> own;
    std::vector<double> own_spacing;
    for(std::size_t i : members) { own.push_back(positions[i]); own_spacing.push_back(spacing[i]); }
    const Position_search search(own);
    Neighbor_lists own_neighbors;
    own_neighbors.k = (std::min)(neighbors.k, own.size() - 1);
    std::vector<std::size_t> near;
    for(std::size_t t = 0; t < own.size(); ++t)
    {
      search.k_nearest_of(t, own_neighbors.k, near);
      own_neighbors.indices.insert(own_neighbors.indices.end(), near.begin(), near.end());
    }
    std::vector<std::size_t> own_vertex;
    Level_set_statistics level_set_stats;
    const Skeleton_graph part = level_set_skeleton(own, own_neighbors, own_spacing, average_spacing, level_sets,
                                                   own_vertex, level_set_stats);
    // long, and going away from the graph
    std::vector<double> radii;
    double length = 0, nearest = std::numeric_limits<double>::infinity(), farthest = 0;
    for(std::size_t v = 0; v < part.size(); ++v)
    {
      if(!part.is_alive(v)) continue;
      radii.push_back(part.vertices[v].radius);
      for(std::size_t w : part.adjacency[v])
        if(v < w) length += (part.vertices[v].position - part.vertices[w].position).norm();
      const double d = (part.vertices[v].position - sample[samples.nearest(part.vertices[v].position)]).norm();
      nearest = (std::min)(nearest, d);
      farthest = (std::max)(farthest, d);
    }
    if(radii.size() < 2) continue;
    std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
    const double radius = radii[radii.size() / 2];
    if(length < settings.min_length_radii * radius || farthest - nearest < settings.min_departure * length) continue;

    std::vector<std::size_t> new_vertex(part.size(), no_index);
    for(std::size_t v = 0; v < part.size(); ++v)
      if(part.is_alive(v)) new_vertex[v] = graph.add_vertex(part.vertices[v]);
    for(std::size_t v = 0; v < part.size(); ++v)
      for(std::size_t w : part.adjacency[v])
        if(v < w && new_vertex[v] != no_index && new_vertex[w] != no_index) graph.add_edge(new_vertex[v], new_vertex[w]);
    // the link: from the part's vertex of a point next to a reached point, to the graph
    // vertex that reaches that point, the shortest such link
    double best = std::numeric_limits<double>::infinity();
    std::size_t from = no_index, to = no_index;
    for(std::size_t t = 0; t < members.size(); ++t)
    {
      const std::size_t i = members[t];
      if(own_vertex[t] == no_index || new_vertex[own_vertex[t]] == no_index) continue;
      vertex_of_point[i] = new_vertex[own_vertex[t]];
      for(const std::size_t* q = neighbors.begin(i); q != neighbors.begin(i) + k; ++q)
      {
        if(unreached[*q] || !linked(i, *q)) continue;
        const std::size_t v = sample_vertex[samples.nearest(positions[*q])];
        const double d = (part.vertices[own_vertex[t]].position - graph.vertices[v].position).norm();
        if(d < best) { best = d; from = new_vertex[own_vertex[t]]; to = v; }
      }
    }
    if(from != no_index) graph.add_edge(from, to);
    ++stats.added;
  }
  return stats;
}

} // namespace internal
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_INTERNAL_THIN_PART_COMPLETION_H
