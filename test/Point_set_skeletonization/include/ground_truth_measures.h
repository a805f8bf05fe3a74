// Measures of a skeleton against a ground-truth shape: its topology (with close junctions
// merged) and its distances to the exact centre curves.
#ifndef PSS_TEST_GROUND_TRUTH_MEASURES_H
#define PSS_TEST_GROUND_TRUTH_MEASURES_H

#include "ground_truth_shapes.h"

#include <CGAL/Point_set_skeletonization/Skeleton.h>
#include <CGAL/Point_set_skeletonization/centredness.h>

#include <boost/graph/adjacency_list.hpp>

#include <functional>
#include <numeric>

namespace Ground_truth {

using CGAL::Point_set_skeletonization::Skeleton;

// computes the topology of a skeleton.
//
// Components, endpoints (degree 1) and independent cycles (E - V + C, self-loops and parallel
// edges ignored) are counted on the graph. Junctions (degree at least 3) are counted as
// clusters: two junctions joined by a branch (a path through vertices of degree 2) shorter
// than `merge_length` at the middle of that branch count as one, since a branch shorter than
// the thickness of the shape is no branch of the shape (a junction of degree 4 is often
// extracted as two junctions of degree 3 close together). A `merge_length` of 0 counts every
// junction vertex.
//
// skeleton: the skeleton
// merge_length: gives, at a point, the length below which a branch between two
//        junctions does not separate them
template <class GT>
Topology skeleton_topology(const Skeleton<GT>& skeleton,
                           const std::function<double(const typename GT::Point_3&)>& merge_length)
{
  typedef PSSI::Vec3 Vec3;
  const GT traits;
  Topology t;
  const std::vector<std::vector<std::size_t> > adjacency = PSSI::simple_adjacency(skeleton);
  const std::size_t n = adjacency.size();
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  std::function<std::size_t(std::size_t)> find = [&](std::size_t i) { return parent[i] == i ? i : parent[i] = find(parent[i]); };
  std::size_t edges = 0;
  for(std::size_t v = 0; v < n; ++v)
    for(std::size_t w : adjacency[v])
      if(v < w) { ++edges; parent[find(v)] = find(w); }
  for(std::size_t v = 0; v < n; ++v)
  {
    if(find(v) == v) ++t.components;
    if(adjacency[v].size() == 1) ++t.endpoints;
  }
  t.cycles = edges + t.components - n;

  std::vector<std::size_t> cluster(n);
  std::iota(cluster.begin(), cluster.end(), std::size_t(0));
  std::function<std::size_t(std::size_t)> find_cluster = [&](std::size_t i) { return cluster[i] == i ? i : cluster[i] = find_cluster(cluster[i]); };
  if(merge_length)
  {
    for(const PSSI::Skeleton_branch& b : PSSI::split_into_branches(adjacency))
    {
      if(b.cyclic) continue;
      const std::size_t first = b.vertices.front(), last = b.vertices.back();
      if(adjacency[first].size() < 3 || adjacency[last].size() < 3 || first == last) continue;
      std::vector<Vec3> polyline;
      for(std::size_t v : b.vertices)
        polyline.push_back(PSSI::to_vec3(traits, skeleton[typename boost::graph_traits<Skeleton<GT> >::vertex_descriptor(v)].point));
      std::vector<double> cumulative(1, 0.);
      for(std::size_t i = 1; i < polyline.size(); ++i) cumulative.push_back(cumulative.back() + (polyline[i] - polyline[i - 1]).norm());
      const Vec3 middle = PSSI::point_at_arc_length(polyline, cumulative, 0.5 * cumulative.back());
      if(cumulative.back() < merge_length(PSSI::to_point(traits, middle)))
        cluster[find_cluster(first)] = find_cluster(last);
    }
  }
  for(std::size_t v = 0; v < n; ++v)
    if(adjacency[v].size() >= 3 && find_cluster(v) == v) ++t.junctions;
  return t;
}

// the errors of a skeleton against the ground truth of a `Shape`.
//
// Distances are relative to the local radius of the shape (see `Shape::distance_to_centre_curves()`).
struct Skeleton_errors
{
  double mean_skeleton_to_curves = 0; // mean over the skeleton vertices of the distance to the centre curves
  double max_skeleton_to_curves = 0;  // largest such distance
  double mean_curves_to_skeleton = 0; // mean over points along the centre curves of the distance to the skeleton (its edges)
  double max_curves_to_skeleton = 0;  // largest such distance
  std::vector<double> tube_reached;   // per tube of the shape, the share of its centre-curve points within one local radius of the skeleton (empty for an empty skeleton)
  Topology topology;                  // the topology of the skeleton (junction clusters: see `skeleton_topology()`)
  std::size_t junction_vertices = 0;  // the vertices of degree at least 3
  bool topology_matches = false;      // whether `topology` equals the shape's expected topology
};

// measures `skeleton` against the centre curves and the expected topology of `shape`.
//
// The skeleton-to-curves distances are measured from every vertex; the curves-to-skeleton
// distances from points at most a quarter of the smallest tube radius apart along the reference
// centre curves, to the nearest edge (or vertex, if there is no edge) of the skeleton. Both are
// divided by the local radius of the shape at the curve point involved; the curve points of each
// tube within one local radius of the skeleton give `tube_reached`. Junctions closer than
// twice the local radius merge (see `skeleton_topology()`). An empty skeleton gives infinite
// distances and a zero topology.
//
// shape: the ground truth
// skeleton: the skeleton to measure
template <class GT>
Skeleton_errors compare_to_ground_truth(const Shape<GT>& shape, const Skeleton<GT>& skeleton)
{
  typedef PSSI::Vec3 Vec3;
  typedef typename boost::graph_traits<Skeleton<GT> >::vertex_descriptor vertex_descriptor;
  const GT traits;
  Skeleton_errors errors;
  errors.topology = skeleton_topology<GT>(skeleton, [&](const typename GT::Point_3& p) { return 2 * shape.local_radius(p); });
  errors.topology_matches = errors.topology == shape.expected_topology();
  const std::size_t n = boost::num_vertices(skeleton);
  for(std::size_t v = 0; v < n; ++v)
    if(boost::degree(vertex_descriptor(v), skeleton) >= 3) ++errors.junction_vertices;
  if(n == 0)
  {
    errors.mean_skeleton_to_curves = errors.max_skeleton_to_curves = std::numeric_limits<double>::infinity();
    errors.mean_curves_to_skeleton = errors.max_curves_to_skeleton = std::numeric_limits<double>::infinity();
    return errors;
  }
  std::vector<Vec3> vertices(n);
  for(std::size_t v = 0; v < n; ++v)
  {
    vertices[v] = PSSI::to_vec3(traits, skeleton[vertex_descriptor(v)].point);
    const std::pair<double, double> d = shape.distance_to_centre_curves(skeleton[vertex_descriptor(v)].point);
    const double relative = d.first / d.second;
    errors.mean_skeleton_to_curves += relative;
    errors.max_skeleton_to_curves = (std::max)(errors.max_skeleton_to_curves, relative);
  }
  errors.mean_skeleton_to_curves /= double(n);

  std::vector<std::pair<std::size_t, std::size_t> > edges;
  const std::vector<std::vector<std::size_t> > adjacency = PSSI::simple_adjacency(skeleton);
  for(std::size_t v = 0; v < n; ++v)
    for(std::size_t w : adjacency[v])
      if(v < w) edges.emplace_back(v, w);
  double smallest_radius = (std::numeric_limits<double>::max)();
  for(const Tube<GT>& t : shape.tubes()) smallest_radius = (std::min)(smallest_radius, t.radius);
  std::size_t samples = 0;
  for(const std::vector<typename GT::Point_3>& curve : shape.centre_curves())
  {
    std::size_t reached = 0, count = 0;
    for(std::size_t s = 0; s + 1 < curve.size(); ++s)
    {
      const Vec3 a = PSSI::to_vec3(traits, curve[s]), b = PSSI::to_vec3(traits, curve[s + 1]);
      const std::size_t pieces = (std::max)(std::size_t(1), std::size_t(std::ceil((b - a).norm() / (0.25 * smallest_radius))));
      for(std::size_t k = 0; k < pieces + (s + 2 == curve.size() ? 1 : 0); ++k, ++count)
      {
        const Vec3 p = a + (double(k) / double(pieces)) * (b - a);
        double best = (std::numeric_limits<double>::max)();
        if(edges.empty())
          for(const Vec3& v : vertices) best = (std::min)(best, (p - v).norm());
        for(const auto& e : edges)
          best = (std::min)(best, internal::distance_to_segment(p, vertices[e.first], vertices[e.second]));
        const double relative = best / shape.local_radius(PSSI::to_point(traits, p));
        reached += relative <= 1;
        errors.mean_curves_to_skeleton += relative;
        errors.max_curves_to_skeleton = (std::max)(errors.max_curves_to_skeleton, relative);
      }
    }
    samples += count;
    errors.tube_reached.push_back(count > 0 ? double(reached) / double(count) : 0.);
  }
  if(samples > 0) errors.mean_curves_to_skeleton /= double(samples);
  return errors;
}

// returns the number of tubes of `shape` of radius at least `min_radius`, and how many of them
// the skeleton follows: at least three quarters of the tube's centre curve within one local
// radius of the skeleton (a branch that the skeleton misses keeps only the part of its curve
// inside its parent).
// shape: the ground truth
// errors: the errors of a skeleton of `shape`, from `compare_to_ground_truth()`
// min_radius: the smallest radius of the tubes counted
template <class GT>
std::pair<std::size_t, std::size_t> tubes_found(const Shape<GT>& shape, const Skeleton_errors& errors, double min_radius)
{
  std::size_t found = 0, counted = 0;
  for(std::size_t t = 0; t < shape.tubes().size(); ++t)
  {
    if(shape.tubes()[t].radius < min_radius) continue;
    ++counted;
    if(t < errors.tube_reached.size() && errors.tube_reached[t] >= 0.75) ++found;
  }
  return std::make_pair(found, counted);
}

} // namespace Ground_truth

#endif // PSS_TEST_GROUND_TRUTH_MEASURES_H
