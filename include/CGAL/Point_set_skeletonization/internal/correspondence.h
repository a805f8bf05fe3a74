// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers


#ifndef CGAL_POINT_SET_SKELETONIZATION_INTERNAL_CORRESPONDENCE_H
#define CGAL_POINT_SET_SKELETONIZATION_INTERNAL_CORRESPONDENCE_H

// Point-to-skeleton correspondence: every distinct input point gets one skeleton vertex.
// A multi-source Dijkstra on the k-NN graph starts from the feature and relevant points of
// every centroid that went into a vertex, labelled with that vertex, so that each point goes
// to the vertex whose cross-sections it is geodesically nearest to; points it cannot reach
// (another component of the k-NN graph) take the vertex nearest to them.

#include <CGAL/Point_set_skeletonization/internal/Neighbor_search.h>
#include <CGAL/Point_set_skeletonization/internal/pipeline_data.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {
namespace internal {

/// the vertex of every centroid: that of the skeletal point it belongs to, through
/// `graph_vertex_of_skeletal_point` (no_index: left out of the graph) and the compacting map
/// `old_to_new`; no_index for centroids of no vertex.
inline std::vector<std::size_t> vertices_of_centroids(std::size_t number_of_centroids,
                                                      const std::vector<Skeletal_point>& skeletal_points,
                                                      const std::vector<std::size_t>& graph_vertex_of_skeletal_point,
                                                      const std::vector<std::size_t>& old_to_new)
{
  std::vector<std::size_t> vertex(number_of_centroids, no_index);
  for(std::size_t s = 0; s < skeletal_points.size(); ++s)
  {
    const std::size_t g = graph_vertex_of_skeletal_point[s];
    if(g == no_index) continue;
    for(std::size_t c : skeletal_points[s].members) vertex[c] = old_to_new[g];
  }
  return vertex;
}

/// the vertex (an index into `vertex_positions`) of every point of `positions`.
inline std::vector<std::size_t> assign_points_to_vertices(const std::vector<Vec3>& positions,
                                                          const Neighbor_lists& neighbors,
                                                          const std::vector<Centroid>& centroids,
                                                          const std::vector<std::size_t>& centroid_vertex,
                                                          const std::vector<Vec3>& vertex_positions)
{
  const std::size_t n = positions.size();
  std::vector<std::size_t> label(n, no_index);
  std::vector<double> distance(n, (std::numeric_limits<double>::max)());
  typedef std::pair<double, std::size_t> Entry;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > queue;
  for(std::size_t c = 0; c < centroids.size(); ++c)
  {
    if(centroid_vertex[c] == no_index) continue;
    for(std::size_t p : {centroids[c].feature, centroids[c].relevant})
      if(label[p] == no_index) { label[p] = centroid_vertex[c]; distance[p] = 0; queue.emplace(0., p); }
  }
  while(!queue.empty())
  {
    const Entry top = queue.top();
    queue.pop();
    if(top.first > distance[top.second]) continue;
    const std::size_t i = top.second;
    for(const std::size_t* it = neighbors.begin(i); it != neighbors.end(i); ++it)
    {
      const double d = top.first + (positions[*it] - positions[i]).norm();
      // equal distances: the smaller label, so that the result does not depend on the heap
      if(d < distance[*it] || (d == distance[*it] && label[i] < label[*it]))
      {
        distance[*it] = d;
        label[*it] = label[i];
        queue.emplace(d, *it);
      }
    }
  }
  std::vector<std::size_t> unreached;
  for(std::size_t i = 0; i < n; ++i) if(label[i] == no_index) unreached.push_back(i);
  if(!unreached.empty())
  {
    const Position_search search(vertex_positions);
    for(std::size_t i : unreached) label[i] = search.nearest(positions[i]);
  }
  return label;
}

/// two vertices `a < b` whose sets of points touch on the k-NN graph, how much, and where:
/// the mean of the midpoints of the neighbour pairs across (for two slices of a tube, a ring
/// round it, whose mean lies on its axis).
struct Band_contact
{
  std::size_t a;
  std::size_t b;
  double strength;
  Vec3 centre;
};

/// the contacts between the sets of points (at `positions`) of the vertices (`vertex_of_point`,
/// labels below `number_of_vertices`). The strength is the number of neighbour pairs from one
/// set to the other over k times the geometric mean of the sets' sizes: 0.05 to 0.4 between
/// consecutive slices of a tube, near 0 where a finger touches the palm at one spot.
inline std::vector<Band_contact> band_contacts(const std::vector<Vec3>& positions,
                                               const std::vector<std::size_t>& vertex_of_point,
                                               const Neighbor_lists& neighbors, std::size_t number_of_vertices)
{
  std::vector<double> size(number_of_vertices, 0);
  for(std::size_t v : vertex_of_point) size[v] += 1;
  // each vertex touches a few others: short lists, searched linearly; each entry holds the
  // other vertex, the number of pairs across and the sum of their midpoints
  struct Across { std::size_t b; double pairs; Vec3 midpoints; };
  std::vector<std::vector<Across> > across(number_of_vertices);
  for(std::size_t i = 0; i < vertex_of_point.size(); ++i)
    for(const std::size_t* it = neighbors.begin(i); it != neighbors.end(i); ++it)
    {
      const std::size_t a = (std::min)(vertex_of_point[i], vertex_of_point[*it]);
      const std::size_t b = (std::max)(vertex_of_point[i], vertex_of_point[*it]);
      if(a == b) continue;
      const Vec3 midpoint = 0.5 * (positions[i] + positions[*it]);
      auto found = std::find_if(across[a].begin(), across[a].end(), [b](const Across& e) { return e.b == b; });
      if(found == across[a].end()) across[a].push_back(Across{b, 1., midpoint});
      else { found->pairs += 1; found->midpoints += midpoint; }
    }
  std::vector<Band_contact> contacts;
  for(std::size_t a = 0; a < number_of_vertices; ++a)
  {
    std::sort(across[a].begin(), across[a].end(), [](const Across& x, const Across& y) { return x.b < y.b; });
    for(const Across& e : across[a])
      contacts.push_back(Band_contact{a, e.b, e.pairs / (double(neighbors.k) * std::sqrt(size[a] * size[e.b])),
                                      Vec3(e.midpoints / e.pairs)});
  }
  return contacts;
}

} // namespace internal
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_INTERNAL_CORRESPONDENCE_H
