// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

// The level-set skeleton: a skeleton from the points themselves, for the shapes where the
// cross-section centroids fail (branches a few spacings thick, leaves, one-sided scans).
// Geodesic distance on the input's neighbourhood graph, from an extremity of each object,
// is cut into slices; each connected piece of a slice (a ring around a tube, a strip across
// a leaf) is a node placed on the axis, and two nodes are adjacent when their pieces share
// graph edges. The graph is the Reeb graph of the geodesic distance: it follows the surface,
// so it never crosses empty space, and its cycles are the handles of the shape.

#ifndef CGAL_POINT_SET_SKELETONIZATION_INTERNAL_LEVEL_SET_SKELETON_H
#define CGAL_POINT_SET_SKELETONIZATION_INTERNAL_LEVEL_SET_SKELETON_H

#include <CGAL/Point_set_skeletonization/Parameters.h>
#include <CGAL/Point_set_skeletonization/internal/Debug.h>
#include <CGAL/Point_set_skeletonization/internal/Disjoint_sets.h>
#include <CGAL/Point_set_skeletonization/internal/Neighbor_search.h>
#include <CGAL/Point_set_skeletonization/internal/Skeleton_graph.h>
#include <CGAL/Point_set_skeletonization/internal/constants.h>
#include <CGAL/Point_set_skeletonization/internal/pipeline_data.h>
#include <CGAL/Point_set_skeletonization/internal/principal_components.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {
namespace internal {

// The level-set stage's own choices are fixed: they are in units of the point spacing and of
// the local radius, and were measured on the test shapes, CGAL's models and the raw scans.
struct Level_set_settings
{
  /// `automatic`: the level sets replace a failed pairing (Skeleton_method::Automatic);
  /// `closed`: the rays of that pairing mostly met an opposite side
  Level_set_settings(const Parameters& p, bool automatic, bool closed)
    : form_cycles(p.expected_genus() > 0 || (p.expected_genus() < 0 && (!automatic || closed))),
      max_cycles(p.expected_genus() < 0 ? std::numeric_limits<std::size_t>::max() : std::size_t(p.expected_genus())),
      min_link_strength(automatic && p.expected_genus() < 0 ? strong_link_strength : handle_link_strength)
  {}

  std::size_t graph_neighbors = 10;  // neighbours of each point in the surface graph
  double link_factor = 3;            // an edge joins points at most this many spacings apart
  double slice_width = 3;            // in average spacings,
  double min_slices = 30;            // but narrower on a sparse object so that it has this many slices
  std::size_t min_object_points = 20;
  std::size_t min_piece_points = 8;
  double fragment_ratio = 0.4;       // a piece smaller than this share of each neighbour is a fragment
  double spur_length = 2;            // terminal chains shorter than this many radii of their junction go
  double vertex_spacing = 1;         // chain vertices this many local radii apart
  // A front through a volume of points (the foliage of a crown) is cut into chunks this many
  // slices across (`covers_area`): with at least this many cells inside its projection, and
  // a median thickness of its cells of at least this share of a slice. Surfaces, even two
  // layers close together (a leaf's sheath round a stem), measure 0.02-0.08 there, foliage
  // 0.06-0.12; noisy points are smoothed first, and then not cut, nor are closed surfaces
  // (`cut_fronts`).
  double front_chunk = 1;
  std::size_t min_front_interior = 1;
  double min_front_thickness = 0.08;
  bool cut_fronts = true;
  // A cycle is kept when its weakest link has this many crossing edges per point of the
  // smaller piece, it is longer than 2 pi local radii and its pieces span this share of the
  // object's geodesic extent. Contacts between the branches of a tree crown pass these tests
  // too, with links of 0.3-1.2; the handles of CGAL's models and of scanned statues have links
  // of 1.05-2.4 (and a few of 0.8-1). Where the level sets replace a failed pairing and the
  // genus is unknown, a cycle needs a strong link and a closed surface: a laser-scanned
  // crown, open, leaves a fifth of its rays without an opposite side, a sparse closed mesh
  // at most 4%.
  static constexpr double handle_link_strength = 0.3, strong_link_strength = 1;
  bool form_cycles;
  std::size_t max_cycles;
  double min_link_strength;
  double min_cycle_length = 2 * 3.14159265358979323846;
  double min_cycle_span = 0.2;
};

struct Level_set_statistics
{
  std::size_t pieces = 0;   // after the fronts were cut
  std::size_t objects = 0;
  std::size_t cycles_kept = 0;
  std::size_t cycles_removed = 0;
  std::size_t spurs_removed = 0;
  std::size_t fronts_cut = 0;
};

/// the symmetric neighbourhood graph of the points, in compressed rows.
struct Surface_graph
{
  std::vector<std::size_t> offsets;   // n + 1
  std::vector<std::size_t> targets;
  std::vector<double> lengths;

  std::size_t size() const { return offsets.empty() ? 0 : offsets.size() - 1; }
};

/// adds to `edges` (both directions) the shortest links that join the parts of the graph
/// lying within `link_factor` times the larger spacing of two of their points, a minimum
/// spanning forest of them: the `k` nearest neighbours of a point can all lie on its own side
/// of a contact (a dense branch passing another one spacing away), which is no gap.
inline void bridge_parts(const std::vector<Vec3>& positions, const std::vector<double>& spacing, double link_factor,
                         std::vector<std::pair<std::size_t, std::size_t> >& edges)
{
  const std::size_t n = positions.size();
  if(n == 0) return;
  Disjoint_sets parts(n);
  for(const auto& e : edges) parts.unite(e.first, e.second);
  std::vector<std::size_t> part_size(n, 0);
  for(std::size_t i = 0; i < n; ++i) ++part_size[parts.find(i)];
  const std::size_t largest = std::size_t(std::max_element(part_size.begin(), part_size.end()) - part_size.begin());
  if(part_size[largest] == n) return;
  // Each candidate pair is found from the end with the larger spacing: the points of the
  // smaller parts search all points, those of the largest part search the smaller parts.
  std::vector<std::size_t> smaller;
  for(std::size_t i = 0; i < n; ++i) if(parts.find(i) != largest) smaller.push_back(i);
  const Position_search all(positions), smaller_parts(positions, smaller);
  std::vector<std::tuple<double, std::size_t, std::size_t> > candidates;
  std::vector<std::size_t> near;
  auto add = [&](std::size_t i, std::size_t j)
  {
    if(parts.find(i) != parts.find(j))
      candidates.emplace_back((positions[i] - positions[j]).norm(), (std::min)(i, j), (std::max)(i, j));
  };
  for(std::size_t i : smaller)
  {
    all.within_radius(positions[i], link_factor * spacing[i], near);
    for(std::size_t j : near) add(i, j);
  }
  for(std::size_t i = 0; i < n; ++i)
  {
    if(parts.find(i) != largest) continue;
    smaller_parts.within_radius(positions[i], link_factor * spacing[i], near);
    for(std::size_t j : near) add(i, smaller[j]);
  }
  std::sort(candidates.begin(), candidates.end());
  for(const auto& c : candidates)
  {
    const std::size_t i = std::get<1>(c), j = std::get<2>(c);
    if(!parts.unite(i, j)) continue;
    edges.emplace_back(i, j);
    edges.emplace_back(j, i);
  }
}

/// the first `k` cached neighbours of each point, made symmetric, without the edges that jump
/// across a gap (`within_link_length`), with the links that join its parts closer than that.
inline Surface_graph make_surface_graph(const std::vector<Vec3>& positions, const Neighbor_lists& neighbors,
                                        const std::vector<double>& spacing, std::size_t k, double link_factor)
{
  const std::size_t n = positions.size();
  k = (std::min)(k, neighbors.k);
  std::vector<std::pair<std::size_t, std::size_t> > edges;
  edges.reserve(2 * n * k);
  for(std::size_t i = 0; i < n; ++i)
    for(const std::size_t* it = neighbors.begin(i); it != neighbors.begin(i) + k; ++it)
      if(within_link_length(positions, spacing, i, *it, link_factor))
      {
        edges.emplace_back(i, *it);
        edges.emplace_back(*it, i);
      }
  bridge_parts(positions, spacing, link_factor, edges);
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  Surface_graph g;
  g.offsets.assign(n + 1, 0);
  for(const auto& e : edges) ++g.offsets[e.first + 1];
  for(std::size_t i = 0; i < n; ++i) g.offsets[i + 1] += g.offsets[i];
  g.targets.reserve(edges.size());
  g.lengths.reserve(edges.size());
  for(const auto& e : edges)
  {
    g.targets.push_back(e.second);
    g.lengths.push_back((positions[e.first] - positions[e.second]).norm());
  }
  return g;
}

/// geodesic distances on `g` from `sources` (infinite where unreached).
inline std::vector<double> geodesic_distances(const Surface_graph& g, const std::vector<std::size_t>& sources)
{
  std::vector<double> d(g.size(), std::numeric_limits<double>::infinity());
  typedef std::pair<double, std::size_t> Entry;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > queue;
  for(std::size_t s : sources) { d[s] = 0; queue.emplace(0., s); }
  while(!queue.empty())
  {
    const Entry top = queue.top();
    queue.pop();
    if(top.first > d[top.second]) continue;
    const std::size_t i = top.second;
    for(std::size_t e = g.offsets[i]; e < g.offsets[i + 1]; ++e)
    {
      const double nd = top.first + g.lengths[e];
      if(nd < d[g.targets[e]]) { d[g.targets[e]] = nd; queue.emplace(nd, g.targets[e]); }
    }
  }
  return d;
}

/// the point of `members` with the largest distance `d` (the smaller index on ties).
inline std::size_t farthest_member(const std::vector<double>& d, const std::vector<std::size_t>& members)
{
  std::size_t best = members.front();
  for(std::size_t i : members) if(d[i] > d[best]) best = i;
  return best;
}

/// the direction in which the distance from the root grows across a piece, when it does so
/// steadily (the linear fit of the distance explains at least half its variance); zero
/// otherwise.
inline Vec3 level_gradient(const std::vector<Vec3>& positions, const std::vector<double>& distance,
                           const std::vector<std::size_t>& points, const Principal_components& frame)
{
  double mean_d = 0;
  for(std::size_t i : points) mean_d += distance[i];
  mean_d /= double(points.size());
  Vec3 c = Vec3::Zero();
  double variance = 0;
  for(std::size_t i : points)
  {
    c += (positions[i] - frame.mean) * (distance[i] - mean_d);
    variance += (distance[i] - mean_d) * (distance[i] - mean_d);
  }
  // g = C^-1 c on the directions of the covariance C that the points span
  Vec3 g = Vec3::Zero();
  for(int k = 0; k < 3; ++k)
    if(frame.values[k] > 1e-12 * frame.values[2]) g += frame.vectors.col(k) * (frame.vectors.col(k).dot(c) / frame.values[k]);
  const double explained = g.dot(c); // the fit's share of the variance, times the variance
  if(!(variance > 0) || explained < 0.5 * variance || !(g.norm() > 0)) return Vec3::Zero();
  return g.normalized();
}

/// the centre and radius of the circle fitted to a piece in the plane through `mean` spanned
/// by the orthonormal `u` and `v`, when the points lie on an arc of it of at least a quarter
/// circle; false otherwise. `extent` is twice the standard deviation of the piece along its
/// widest direction.
inline bool fit_arc(const std::vector<Vec3>& positions, const std::vector<std::size_t>& points, const Vec3& mean,
                    const Vec3& u, const Vec3& v, double extent, std::pair<Vec3, double>& centre)
{
  // Kasa fit: x^2 + y^2 + D x + E y + F = 0 in least squares
  Eigen::MatrixXd A(points.size(), 3);
  Eigen::VectorXd b(points.size());
  for(std::size_t r = 0; r < points.size(); ++r)
  {
    const Vec3 d = positions[points[r]] - mean;
    const double x = d.dot(u), y = d.dot(v);
    A(r, 0) = x; A(r, 1) = y; A(r, 2) = 1;
    b[r] = -(x * x + y * y);
  }
  const Eigen::Vector3d s = A.colPivHouseholderQr().solve(b);
  const Eigen::VectorXd xs = A.col(0), ys = A.col(1);
  const double cx = -s[0] / 2, cy = -s[1] / 2, r2 = cx * cx + cy * cy - s[2];
  if(!(r2 > 0) || !std::isfinite(r2)) return false;
  const double radius = std::sqrt(r2);
  // An arc: the points keep to the circle, which is not much wider than the piece itself
  // (a nearly straight strip fits a huge circle).
  if(radius > 2 * extent) return false;
  double residual = 0;
  for(std::size_t r = 0; r < points.size(); ++r)
  {
    const double x = A(r, 0) - cx, y = A(r, 1) - cy;
    residual += std::abs(std::sqrt(x * x + y * y) - radius);
  }
  residual /= double(points.size());
  if(residual > 0.25 * radius) return false;
  // The centre of an arc of about a quarter circle or more lies near the piece's box (a few
  // points on two parallel lines, the faces of a plate, fit a far-off circle).
  const double dx = xs.maxCoeff() - xs.minCoeff(), dy = ys.maxCoeff() - ys.minCoeff();
  if(cx < xs.minCoeff() - 0.25 * dx || cx > xs.maxCoeff() + 0.25 * dx ||
     cy < ys.minCoeff() - 0.25 * dy || cy > ys.maxCoeff() + 0.25 * dy)
    return false;
  centre = std::make_pair(Vec3(mean + cx * u + cy * v), radius);
  return true;
}

/// the axis point and radius of a piece: the centre of the circle fitted across the piece
/// when the points lie on an arc of at least a quarter circle (fit_arc()), which places the
/// node on the axis of a tube scanned from one side; the centroid otherwise (a strip across
/// a sheet). On a full ring both agree. The arc is sought in the plane of the two widest
/// directions of the piece, or in the plane across the direction in which the distance from
/// the root grows (level_gradient()) when the second widest direction is that one: a slice
/// can be thicker than the depth of the arc of a branch seen from one side, and its two
/// widest directions are then its chord and its thickness (a filled rectangle in that plane
/// can pass for an arc, with its centre on the chord).
inline std::pair<Vec3, double> piece_centre(const std::vector<Vec3>& positions, const std::vector<double>& distance,
                                            const std::vector<std::size_t>& points)
{
  const Principal_components frame = principal_components(positions, points);
  const Vec3& mean = frame.mean;
  double mean_distance = 0;
  for(std::size_t i : points) mean_distance += (positions[i] - mean).norm();
  mean_distance /= double(points.size());
  std::pair<Vec3, double> centre(mean, mean_distance);
  if(points.size() < 6) return centre;

  const Vec3& lambda = frame.values; // increasing
  if(!(lambda[1] > 0)) return centre;
  const Vec3 u = frame.vectors.col(2), v = frame.vectors.col(1);
  const double extent = 2 * std::sqrt(lambda[2] / double(points.size()));
  const Vec3 axis = level_gradient(positions, distance, points, frame);
  if(axis.squaredNorm() > 0 && std::abs(v.dot(axis)) >= std::sqrt(0.5))
  {
    // the second widest direction is the thickness of the slice
    const Vec3 across = (u - u.dot(axis) * axis).normalized();
    fit_arc(positions, points, mean, across, axis.cross(across), extent, centre);
  }
  else
    fit_arc(positions, points, mean, u, v, extent, centre);
  return centre;
}

struct Piece_link { std::size_t a, b, count; double strength; };

/// the pairs of adjacent pieces, with the number of graph edges between them and that number
/// per point of the smaller piece.
inline std::vector<Piece_link> piece_links(const Surface_graph& g, const std::vector<std::size_t>& piece,
                                           const std::vector<std::vector<std::size_t> >& piece_points)
{
  std::vector<std::pair<std::size_t, std::size_t> > crossings;
  for(std::size_t i = 0; i < g.size(); ++i)
    for(std::size_t e = g.offsets[i]; e < g.offsets[i + 1]; ++e)
    {
      const std::size_t a = piece[i], b = piece[g.targets[e]];
      if(a != no_index && b != no_index && a < b) crossings.emplace_back(a, b);
    }
  std::sort(crossings.begin(), crossings.end());
  std::vector<Piece_link> links;
  for(std::size_t i = 0; i < crossings.size();)
  {
    std::size_t j = i;
    while(j < crossings.size() && crossings[j] == crossings[i]) ++j;
    const std::size_t a = crossings[i].first, b = crossings[i].second;
    const double smaller = double((std::min)(piece_points[a].size(), piece_points[b].size()));
    links.push_back({a, b, j - i, double(j - i) / smaller});
    i = j;
  }
  return links;
}

/// renumbers the pieces after some were united in `sets` (numbered by their first point).
inline void renumber_pieces(Disjoint_sets& sets, std::vector<std::size_t>& piece,
                            std::vector<std::vector<std::size_t> >& piece_points)
{
  const std::size_t np = piece_points.size();
  std::vector<std::size_t> number(np, no_index);
  std::vector<std::vector<std::size_t> > merged;
  for(std::size_t i = 0; i < piece.size(); ++i)
  {
    if(piece[i] == no_index) continue;
    const std::size_t r = sets.find(piece[i]);
    if(number[r] == no_index) { number[r] = merged.size(); merged.emplace_back(); }
    piece[i] = number[r];
    merged[piece[i]].push_back(i);
  }
  piece_points.swap(merged);
}

/// the pieces of the slices: the connected parts of each slice on the graph, numbered by their
/// first point.
inline void slice_pieces(const Surface_graph& g, const std::vector<long long>& slice, std::vector<std::size_t>& piece,
                         std::vector<std::vector<std::size_t> >& piece_points)
{
  const std::size_t n = g.size();
  Disjoint_sets same_piece(n);
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t e = g.offsets[i]; e < g.offsets[i + 1]; ++e)
      if(slice[i] >= 0 && slice[i] == slice[g.targets[e]]) same_piece.unite(i, g.targets[e]);
  piece.assign(n, no_index);
  for(std::size_t i = 0; i < n; ++i) if(slice[i] >= 0) piece[i] = i;
  piece_points.assign(n, std::vector<std::size_t>());
  renumber_pieces(same_piece, piece, piece_points);
}

/// merges the fragments of rings into the adjacent piece they share the most edges with: a
/// piece of fewer than `min_points` points, or one smaller than `fragment_ratio` times each
/// of its neighbours (an island of a ring cut by the slice boundary; the first piece of a
/// branch has the next piece of the branch, of its own size, as a neighbour). Renumbers the
/// pieces.
inline void merge_small_pieces(const Surface_graph& g, std::size_t min_points, double fragment_ratio,
                               std::vector<std::size_t>& piece, std::vector<std::vector<std::size_t> >& piece_points)
{
  const std::size_t np = piece_points.size();
  const std::vector<Piece_link> links = piece_links(g, piece, piece_points);
  std::vector<std::vector<std::pair<std::size_t, std::size_t> > > adjacent(np);  // (count, piece)
  for(const Piece_link& l : links) { adjacent[l.a].emplace_back(l.count, l.b); adjacent[l.b].emplace_back(l.count, l.a); }
  std::vector<std::size_t> order(np), size(np);
  for(std::size_t p = 0; p < np; ++p) size[p] = piece_points[p].size();
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return size[x] < size[y]; });
  Disjoint_sets sets(np);
  for(std::size_t p : order)
  {
    const std::size_t r = sets.find(p);
    std::size_t best = no_index, best_count = 0;
    bool fragment = true;
    for(const auto& a : adjacent[p])
    {
      const std::size_t q = sets.find(a.second);
      if(q == r) continue;
      if(double(size[r]) >= fragment_ratio * double(size[q])) fragment = false;
      if(a.first > best_count || (a.first == best_count && q < best)) { best = q; best_count = a.first; }
    }
    if(best == no_index || (size[r] >= min_points && !fragment)) continue;
    const std::size_t total = size[r] + size[best];
    sets.unite(r, best);
    size[sets.find(r)] = total;
  }
  renumber_pieces(sets, piece, piece_points);
}

/// the shortest path from `a` to `b` in a weighted graph: its length and the range of `level`
/// over its nodes.
struct Cycle_extent { double length = std::numeric_limits<double>::infinity(); double span = 0; };

inline Cycle_extent cycle_extent(const std::vector<std::vector<std::pair<std::size_t, double> > >& graph,
                                 const std::vector<double>& level, std::size_t a, std::size_t b)
{
  std::vector<double> d(graph.size(), std::numeric_limits<double>::infinity());
  std::vector<std::size_t> previous(graph.size(), no_index);
  typedef std::pair<double, std::size_t> Entry;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > queue;
  d[a] = 0;
  queue.emplace(0., a);
  while(!queue.empty())
  {
    const Entry top = queue.top();
    queue.pop();
    if(top.first > d[top.second]) continue;
    if(top.second == b) break;
    for(const auto& t : graph[top.second])
      if(top.first + t.second < d[t.first]) { d[t.first] = top.first + t.second; previous[t.first] = top.second; queue.emplace(d[t.first], t.first); }
  }
  Cycle_extent c;
  if(!std::isfinite(d[b])) return c;
  c.length = d[b];
  double low = level[b], high = level[b];
  for(std::size_t v = b; v != no_index; v = previous[v]) { low = (std::min)(low, level[v]); high = (std::max)(high, level[v]); }
  c.span = high - low;
  return c;
}

/// the neighbour of the degree-2 node `current` that is not `previous`: the next node of a chain.
inline std::size_t next_on_chain(const std::vector<std::vector<std::size_t> >& adjacent, std::size_t previous,
                                 std::size_t current)
{
  return adjacent[current][0] == previous ? adjacent[current][1] : adjacent[current][0];
}

/// removes the terminal chains shorter than `factor` times the radius of the junction they
/// hang from (a slice boundary grazing a bump, the cap around the root), repeatedly; returns
/// for each node the node that stands for it (itself when kept).
inline std::vector<std::size_t> remove_spurs(std::vector<std::vector<std::size_t> >& adjacent,
                                             const std::vector<Vec3>& position, const std::vector<double>& radius,
                                             double factor, std::size_t& removed)
{
  const std::size_t np = adjacent.size();
  std::vector<std::size_t> absorber(np);
  std::iota(absorber.begin(), absorber.end(), std::size_t(0));
  auto erase = [&](std::size_t a, std::size_t b)
  {
    adjacent[a].erase(std::find(adjacent[a].begin(), adjacent[a].end(), b));
    adjacent[b].erase(std::find(adjacent[b].begin(), adjacent[b].end(), a));
  };
  for(bool changed = true; changed;)
  {
    changed = false;
    for(std::size_t tip = 0; tip < np; ++tip)
    {
      if(absorber[tip] != tip || adjacent[tip].size() != 1) continue;
      std::vector<std::size_t> chain(1, tip);
      double length = 0;
      std::size_t previous = tip, current = adjacent[tip][0];
      while(adjacent[current].size() == 2)
      {
        length += (position[current] - position[previous]).norm();
        chain.push_back(current);
        const std::size_t next = next_on_chain(adjacent, previous, current);
        previous = current;
        current = next;
      }
      if(adjacent[current].size() < 3) continue;   // a whole path, not a spur
      length += (position[current] - position[previous]).norm();
      if(length >= factor * radius[current]) continue;
      CGAL_PSS_TRACE("level sets: spur of " << chain.size() << " nodes from (" << position[tip].transpose() << ") removed: "
                     << length << " long (at least " << factor * radius[current] << " to stay)");
      erase(previous, current);
      for(std::size_t c = 0; c + 1 < chain.size(); ++c) erase(chain[c], chain[c + 1]);
      for(std::size_t c : chain) absorber[c] = current;
      ++removed;
      changed = true;
    }
  }
  for(std::size_t p = 0; p < np; ++p)
    while(absorber[absorber[p]] != absorber[p]) absorber[p] = absorber[absorber[p]];
  return absorber;
}

/// the sources of the geodesic distance at an extremity of an object: the points of the end of
/// the part there, within half a slice of the extremity along the part's direction (the
/// rim of an open tube, the edge of a leaf, the tip of a cap), so that the first slices cross
/// the part instead of circling the extremity; the extremity alone where the end is not
/// elongated.
inline std::vector<std::size_t> end_of_part(const Surface_graph& g, const std::vector<Vec3>& positions,
                                            const std::vector<std::size_t>& members, std::size_t extremity,
                                            double width)
{
  const std::vector<double> d = geodesic_distances(g, {extremity});
  double extent = 0;
  for(std::size_t i : members) extent = (std::max)(extent, d[i]);
  const double reach = (std::min)(8 * width, 0.25 * extent);
  std::vector<std::size_t> ball;
  for(std::size_t i : members) if(d[i] <= reach) ball.push_back(i);
  if(ball.size() < 10) return std::vector<std::size_t>(1, extremity);
  const Principal_components pca = principal_components(positions, ball);
  if(!(pca.values[2] > 2 * pca.values[1])) return std::vector<std::size_t>(1, extremity);
  Vec3 axis = pca.vectors.col(2);
  if(axis.dot(pca.mean - positions[extremity]) < 0) axis = -axis;
  std::vector<std::size_t> end;
  for(std::size_t i : ball)
    if((positions[i] - positions[extremity]).dot(axis) <= 0.5 * width) end.push_back(i);
  return end;
}

/// whether the points of a piece are a front through a volume of points (the foliage of a
/// crown) rather than a curve on a surface: projected on the plane of their two widest
/// directions, in square cells of side `cell`, at least `min_interior` occupied cells have
/// their eight neighbours occupied (a ring around a tube, an arc of one scanned from one side
/// and a strip across a sheet are one or two cells wide), and the median thickness of the
/// cells (the smallest standard deviation of the points of a cell, over the cells of at least
/// 6 points) is at least `min_thickness` cells (a patch of surface is thin).
inline bool covers_area(const std::vector<Vec3>& positions, const std::vector<std::size_t>& points, double cell,
                        std::size_t min_interior, double min_thickness)
{
  if(points.size() < 9 * min_interior) return false;
  const Principal_components pca = principal_components(positions, points);
  const Vec3 u = pca.vectors.col(2), v = pca.vectors.col(1);
  typedef std::pair<long long, long long> Cell;
  std::vector<std::pair<Cell, std::size_t> > point_cells;
  point_cells.reserve(points.size());
  for(std::size_t i : points)
  {
    const Vec3 d = positions[i] - pca.mean;
    point_cells.push_back({Cell((long long)(std::floor(d.dot(u) / cell)), (long long)(std::floor(d.dot(v) / cell))), i});
  }
  std::sort(point_cells.begin(), point_cells.end());
  std::vector<Cell> cells;
  std::vector<double> thickness;   // of the cells with enough points to tell
  for(std::size_t a = 0; a < point_cells.size();)
  {
    std::size_t b = a;
    while(b < point_cells.size() && point_cells[b].first == point_cells[a].first) ++b;
    cells.push_back(point_cells[a].first);
    if(b - a >= 6)
    {
      const double smallest = principal_components_of(b - a, [&](std::size_t k) -> const Vec3&
                                { return positions[point_cells[a + k].second]; }).values[0];
      thickness.push_back(std::sqrt((std::max)(0., smallest) / double(b - a)));
    }
    a = b;
  }
  std::size_t interior = 0;
  for(const Cell& c : cells)
  {
    bool inside = true;
    for(long long dx = -1; dx <= 1 && inside; ++dx)
      for(long long dy = -1; dy <= 1 && inside; ++dy)
        inside = std::binary_search(cells.begin(), cells.end(), Cell(c.first + dx, c.second + dy));
    if(inside) ++interior;
  }
  if(interior < min_interior || thickness.empty()) return false;
  std::nth_element(thickness.begin(), thickness.begin() + thickness.size() / 2, thickness.end());
  return thickness[thickness.size() / 2] >= min_thickness * cell;
}

/// cuts every piece that is a front through a volume (`covers_area`, cells one slice wide)
/// into chunks about `chunk` slices across, so that the skeleton branches through the volume
/// instead of running along its middle: the points go to the nearest of seeds spread by
/// farthest-point sampling (a piece of P points and S seeds costs P S), and each chunk into its
/// connected parts on the graph (the small ones are the tips of the foliage, and stay). `cut`
/// receives, per piece before the cut, whether it was cut. Returns the number of pieces cut.
inline std::size_t cut_volume_fronts(const Surface_graph& g, const std::vector<Vec3>& positions, double width,
                                     double chunk, std::size_t min_interior, double min_thickness,
                                     std::vector<std::size_t>& piece,
                                     std::vector<std::vector<std::size_t> >& piece_points, std::vector<char>& cut)
{
  const std::size_t n = piece.size();
  std::vector<std::size_t> seed_of(n, no_index);
  std::vector<double> seed_distance(n, std::numeric_limits<double>::infinity());
  cut.assign(piece_points.size(), 0);
  std::size_t count = 0;
  for(std::size_t p = 0; p < piece_points.size(); ++p)
  {
    const std::vector<std::size_t>& points = piece_points[p];
    if(!covers_area(positions, points, width, min_interior, min_thickness)) continue;
    cut[p] = 1;
    ++count;
    // farthest-point seeds from the piece's first point, until every point is within half a chunk
    std::size_t seed = points.front();
    for(;;)
    {
      std::size_t farthest = seed;
      double far_distance = 0;
      for(std::size_t i : points)
      {
        const double d = (positions[i] - positions[seed]).norm();
        if(d < seed_distance[i]) { seed_distance[i] = d; seed_of[i] = seed; }
        if(seed_distance[i] > far_distance) { far_distance = seed_distance[i]; farthest = i; }
      }
      if(far_distance <= 0.5 * chunk * width) break;
      seed = farthest;
    }
  }
  if(count == 0) return 0;
  // a piece after the cut: the points of a piece that was not cut, or the connected part of a
  // chunk of one that was (the points of an uncut piece have no seed)
  Disjoint_sets parts(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    if(piece[i] == no_index) continue;
    for(std::size_t e = g.offsets[i]; e < g.offsets[i + 1]; ++e)
    {
      const std::size_t j = g.targets[e];
      if(piece[j] == piece[i] && seed_of[j] == seed_of[i]) parts.unite(i, j);
    }
  }
  std::vector<std::size_t> number(n, no_index);
  piece_points.clear();
  for(std::size_t i = 0; i < n; ++i)
  {
    if(piece[i] == no_index) continue;
    std::size_t& slot = number[parts.find(i)];
    if(slot == no_index) { slot = piece_points.size(); piece_points.emplace_back(); }
    piece[i] = slot;
    piece_points[slot].push_back(i);
  }
  return count;
}

/// the level-set skeleton of the points. `vertex_of_point` receives the graph vertex of every
/// point (`no_index` for the points of objects too small to have one).
inline Skeleton_graph level_set_skeleton(const std::vector<Vec3>& positions, const Neighbor_lists& neighbors,
                                         const std::vector<double>& spacing, double average_spacing,
                                         const Level_set_settings& settings,
                                         std::vector<std::size_t>& vertex_of_point, Level_set_statistics& stats)
{
  const std::size_t n = positions.size();
  const Surface_graph g = make_surface_graph(positions, neighbors, spacing, settings.graph_neighbors,
                                             settings.link_factor);

  // objects and their roots: an extremity of each, the farthest point from its first point
  Disjoint_sets objects(n);
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t e = g.offsets[i]; e < g.offsets[i + 1]; ++e) objects.unite(i, g.targets[e]);
  std::vector<std::size_t> object_of_point(n);
  std::iota(object_of_point.begin(), object_of_point.end(), std::size_t(0));
  std::vector<std::vector<std::size_t> > members_of_object(n);
  renumber_pieces(objects, object_of_point, members_of_object);
  std::vector<std::size_t> roots;
  for(const std::vector<std::size_t>& m : members_of_object)
  {
    if(m.size() < settings.min_object_points) continue;
    const std::size_t extremity = farthest_member(geodesic_distances(g, {m.front()}), m);
    const std::vector<std::size_t> end = end_of_part(g, positions, m, extremity, settings.slice_width * average_spacing);
    roots.insert(roots.end(), end.begin(), end.end());
    ++stats.objects;
  }
  // one Dijkstra from all roots: objects are apart, so each point gets its own root's distance
  const std::vector<double> distance = geodesic_distances(g, roots);

  // pieces: connected parts of each slice
  // Slices a few spacings wide, narrower on a sparse object so that it still has
  // `min_slices` of them.
  double extent = 0;
  for(double d : distance) if(std::isfinite(d)) extent = (std::max)(extent, d);
  const double width = (std::min)(settings.slice_width * average_spacing, extent / settings.min_slices);
  std::vector<long long> slice(n, -1);
  for(std::size_t i = 0; i < n; ++i)
    if(std::isfinite(distance[i])) slice[i] = (long long)(std::floor(distance[i] / width));
  std::vector<std::size_t> piece;
  std::vector<std::vector<std::size_t> > piece_points;
  slice_pieces(g, slice, piece, piece_points);
  merge_small_pieces(g, settings.min_piece_points, settings.fragment_ratio, piece, piece_points);
  // Fronts through a volume of points are cut into chunks; `origin` tells the chunks of one
  // piece, whose links run along the front and not away from the root. A volume has no
  // handle to go round: no link of a chunk closes a cycle.
  const std::vector<std::size_t> unsplit = piece;
  std::vector<char> cut(piece_points.size(), 0);
  if(settings.cut_fronts)
    stats.fronts_cut = cut_volume_fronts(g, positions, width, settings.front_chunk, settings.min_front_interior,
                                         settings.min_front_thickness, piece, piece_points, cut);
  std::vector<std::size_t> origin(piece_points.size());
  std::vector<char> chunk(piece_points.size());
  for(std::size_t p = 0; p < piece_points.size(); ++p)
  {
    origin[p] = unsplit[piece_points[p].front()];
    chunk[p] = cut[origin[p]];
  }

  const std::size_t np = piece_points.size();
  stats.pieces = np;
  std::vector<Piece_link> links = piece_links(g, piece, piece_points);
  std::vector<double> node_level(np, 0);
  for(std::size_t p = 0; p < np; ++p)
  {
    for(std::size_t i : piece_points[p]) node_level[p] += distance[i];
    node_level[p] /= double(piece_points[p].size());
  }

  // nodes
  std::vector<Vec3> node_position(np);
  std::vector<double> node_radius(np);
  for(std::size_t p = 0; p < np; ++p)
  {
    const std::pair<Vec3, double> c = piece_centre(positions, distance, piece_points[p]);
    node_position[p] = c.first;
    node_radius[p] = (std::max)(c.second, average_spacing);
  }

  // The strongest links make a spanning forest; a further link closes a cycle, kept when it
  // is strong and long enough to go round a handle rather than round the tube itself.
  std::vector<std::size_t> order(links.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  // the links between chunks of one piece come last: a chunk hangs from a piece or chunk of a
  // neighbouring slice where it touches one
  auto along_front = [&](const Piece_link& k) { return origin[k.a] == origin[k.b]; };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y)
                   {
                     if(along_front(links[x]) != along_front(links[y])) return !along_front(links[x]);
                     return links[x].strength > links[y].strength;
                   });
  Disjoint_sets forest(np);
  std::vector<std::vector<std::pair<std::size_t, double> > > tree(np);
  std::vector<std::size_t> extra;
  for(std::size_t l : order)
  {
    const Piece_link& k = links[l];
    if(forest.find(k.a) != forest.find(k.b))
    {
      forest.unite(k.a, k.b);
      const double len = (node_position[k.a] - node_position[k.b]).norm();
      tree[k.a].emplace_back(k.b, len);
      tree[k.b].emplace_back(k.a, len);
    }
    else extra.push_back(l);
  }
  std::vector<std::pair<std::size_t, std::size_t> > node_edges;
  for(std::size_t p = 0; p < np; ++p)
    for(const auto& t : tree[p]) if(p < t.first) node_edges.emplace_back(p, t.first);
  for(std::size_t l : extra)
  {
    const Piece_link& k = links[l];
    if(chunk[k.a] || chunk[k.b]) continue;
    if(!settings.form_cycles || stats.cycles_kept >= settings.max_cycles || k.strength < settings.min_link_strength)
    {
      CGAL_PSS_TRACE("level sets: cycle through (" << node_position[k.a].transpose() << ") and (" << node_position[k.b].transpose()
                     << ") removed: link strength " << k.strength << " (at least " << settings.min_link_strength << "), "
                     << stats.cycles_kept << " cycles kept (at most " << settings.max_cycles << ")"
                     << (settings.form_cycles ? "" : ", no cycles wanted"));
      ++stats.cycles_removed;
      continue;
    }
    const double link_length = (node_position[k.a] - node_position[k.b]).norm();
    const double limit = settings.min_cycle_length * (std::max)(node_radius[k.a], node_radius[k.b]);
    const Cycle_extent c = cycle_extent(tree, node_level, k.a, k.b);
    const double min_span = (std::max)(2 * width, settings.min_cycle_span * extent);
    if(c.length + link_length <= limit || c.span < min_span)
    {
      CGAL_PSS_TRACE("level sets: cycle through (" << node_position[k.a].transpose() << ") and (" << node_position[k.b].transpose()
                     << ") removed: link strength " << k.strength << ", length " << c.length + link_length << " (at least " << limit
                     << "), span " << c.span << " (at least " << min_span << ")");
      ++stats.cycles_removed;
      continue;
    }
    ++stats.cycles_kept;
    tree[k.a].emplace_back(k.b, link_length);
    tree[k.b].emplace_back(k.a, link_length);
    node_edges.emplace_back((std::min)(k.a, k.b), (std::max)(k.a, k.b));
  }

  std::vector<std::vector<std::size_t> > adjacent(np);
  for(const auto& e : node_edges) { adjacent[e.first].push_back(e.second); adjacent[e.second].push_back(e.first); }
  for(auto& a : adjacent) std::sort(a.begin(), a.end());
  const std::vector<std::size_t> absorber =
    remove_spurs(adjacent, node_position, node_radius, settings.spur_length, stats.spurs_removed);

  // Chains of nodes become vertices about `vertex_spacing` local radii long; junctions and
  // ends stay single vertices.
  std::vector<std::size_t> degree(np, 0);
  for(std::size_t p = 0; p < np; ++p) degree[p] = adjacent[p].size();
  std::vector<std::size_t> group(np, no_index);
  std::size_t groups = 0;
  for(std::size_t p = 0; p < np; ++p)
    if(absorber[p] == p && degree[p] != 2) group[p] = groups++;
  // A chain from a junction back to itself keeps two vertices, and each of several chains
  // between the same two junctions one, so that a short cycle is not collapsed.
  auto chain_key = [](std::size_t a, std::size_t b) { return std::make_pair((std::min)(a, b), (std::max)(a, b)); };
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> chain_count;   // each chain twice
  for(std::size_t p = 0; p < np; ++p)
    if(absorber[p] == p && degree[p] != 2)
      for(std::size_t q : adjacent[p])
      {
        std::size_t previous = p, current = q;
        while(degree[current] == 2)
        {
          const std::size_t following = next_on_chain(adjacent, previous, current);
          previous = current;
          current = following;
        }
        ++chain_count[chain_key(p, current)];
      }
  std::vector<std::size_t> chain;
  auto walk = [&](std::size_t from, std::size_t next)
  {
    // the chain of degree-2 nodes that starts at `next`, cut every `vertex_spacing` radii
    chain.clear();
    std::size_t previous = from, current = next;
    while(degree[current] == 2 && group[current] == no_index)
    {
      chain.push_back(current);
      const std::size_t following = next_on_chain(adjacent, previous, current);
      previous = current;
      current = following;
    }
    if(chain.empty()) return;
    std::vector<std::size_t> local(chain.size());
    std::size_t count = 0;
    double length = 0;
    for(std::size_t c = 0; c < chain.size(); ++c)
    {
      if(c == 0 || length >= settings.vertex_spacing * node_radius[chain[c]]) { ++count; length = 0; }
      local[c] = count - 1;
      length += (node_position[c + 1 < chain.size() ? chain[c + 1] : current] - node_position[chain[c]]).norm();
    }
    const std::size_t min_count = current == from ? 2 : (chain_count[chain_key(from, current)] > 2 ? 1 : 0);
    if(count < min_count && chain.size() >= min_count)
    {
      for(std::size_t c = 0; c < chain.size(); ++c) local[c] = c * min_count / chain.size();
      count = min_count;
    }
    for(std::size_t c = 0; c < chain.size(); ++c) group[chain[c]] = groups + local[c];
    groups += count;
  };
  for(std::size_t p = 0; p < np; ++p)
    if(degree[p] != 2)
      for(std::size_t q : adjacent[p]) walk(p, q);
  for(std::size_t p = 0; p < np; ++p)    // closed chains without a junction
    if(degree[p] == 2 && group[p] == no_index) { group[p] = groups++; walk(p, adjacent[p][0]); }
  for(std::size_t p = 0; p < np; ++p)    // a spur's nodes: their junction's vertex
    if(absorber[p] != p) group[p] = group[absorber[p]];

  Skeleton_graph skeleton;
  std::vector<Vec3> sum(groups, Vec3::Zero());
  std::vector<double> radius_sum(groups, 0), weight(groups, 0);
  for(std::size_t p = 0; p < np; ++p)
  {
    if(absorber[p] != p) continue;
    const double w = double(piece_points[p].size());
    sum[group[p]] += w * node_position[p];
    radius_sum[group[p]] += w * node_radius[p];
    weight[group[p]] += w;
  }
  for(std::size_t v = 0; v < groups; ++v)
  {
    Skeleton_graph::Vertex vertex;
    vertex.position = sum[v] / weight[v];
    vertex.radius = radius_sum[v] / weight[v];
    skeleton.add_vertex(vertex);
  }
  for(const auto& e : node_edges) skeleton.add_edge(group[e.first], group[e.second]);
  vertex_of_point.assign(n, no_index);
  for(std::size_t i = 0; i < n; ++i) if(piece[i] != no_index) vertex_of_point[i] = group[piece[i]];
  return skeleton;
}

} // namespace internal
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_INTERNAL_LEVEL_SET_SKELETON_H
