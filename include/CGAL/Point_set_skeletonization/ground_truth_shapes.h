// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_POINT_SET_SKELETONIZATION_GROUND_TRUTH_SHAPES_H
#define CGAL_POINT_SET_SKELETONIZATION_GROUND_TRUTH_SHAPES_H

#if !defined(CGAL_EIGEN3_ENABLED) && !defined(DOXYGEN_RUNNING)
#error "ground_truth_shapes needs Eigen (link CGAL::Eigen3_support)"
#endif

#include <CGAL/Point_set_skeletonization/Skeleton.h>
#include <CGAL/Point_set_skeletonization/centredness.h>
#include <CGAL/Point_set_skeletonization/internal/Neighbor_search.h>
#include <CGAL/Point_set_skeletonization/internal/conversions.h>
#include <CGAL/Point_set_skeletonization/internal/pipeline_data.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/Random.h>
#include <CGAL/assertions.h>

#include <boost/graph/adjacency_list.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief ground-truth shapes for tests and benchmarks: unions of tubes with their exact centre
/// curves and radii, uniform samples of their surfaces, perturbations of the samples, and
/// measures of a skeleton against the true curves and the expected topology.
///
/// A tube is the set of points within distance `radius` of a polyline (the union of the
/// capsules of its segments); its ends are round (half balls) or flat (cut by the plane
/// perpendicular to the end segment). Its boundary is therefore at distance exactly `radius`
/// from the polyline, which is the exact centre curve of the tube. Every generator uses fixed
/// seeds (`CGAL::Random`), so that the samples are the same on every run and platform.
namespace Ground_truth {

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief the shape of an open end of a `Tube`.
enum class End_cap {
  Round, ///< a half ball: the tube is a union of capsules
  Flat   ///< a flat disc perpendicular to the end segment (a capped cylinder)
};

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief a tube: the points within `radius` of the polyline `centre`.
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
template <class GT>
struct Tube
{
  /// the centre polyline; for a closed tube the last vertex joins the first (it is not repeated)
  std::vector<typename GT::Point_3> centre;
  /// the radius of the tube
  double radius = 1;
  /// whether the centre polyline is closed
  bool closed = false;
  /// the cap at the first vertex (open tubes only); a flat end needs an end segment longer than `radius`
  End_cap first_cap = End_cap::Round;
  /// the cap at the last vertex (open tubes only)
  End_cap last_cap = End_cap::Round;
};

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief the topology of a curve skeleton: components, endpoints, junctions and independent cycles.
struct Topology
{
  std::size_t components = 0; ///< connected components
  std::size_t endpoints = 0;  ///< vertices of degree 1
  std::size_t junctions = 0;  ///< junctions (see `skeleton_topology()` for how close junctions are counted)
  std::size_t cycles = 0;     ///< independent cycles: edges - vertices + components
};

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief returns whether two topologies have the same four counts.
/// \param a the first topology
/// \param b the second topology
inline bool operator==(const Topology& a, const Topology& b)
{
  return a.components == b.components && a.endpoints == b.endpoints && a.junctions == b.junctions && a.cycles == b.cycles;
}

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief returns whether two topologies differ in at least one count.
/// \param a the first topology
/// \param b the second topology
inline bool operator!=(const Topology& a, const Topology& b) { return !(a == b); }

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief writes a topology as `C/E/J/L` (components, endpoints, junctions, cycles).
/// \param topology the topology to write
inline std::string to_string(const Topology& topology)
{
  std::ostringstream s;
  s << topology.components << '/' << topology.endpoints << '/' << topology.junctions << '/' << topology.cycles;
  return s.str();
}

/// \cond SKIP_IN_MANUAL
namespace internal {

typedef Point_set_skeletonization::internal::Vec3 Vec3;
const double pi = 3.14159265358979323846;

// a point of the traits from coordinates, through the traits' functor
template <class GT>
typename GT::Point_3 make_point(double x, double y, double z)
{
  return GT().construct_point_3_object()(x, y, z);
}

inline Vec3 unit_orthogonal(const Vec3& d)
{
  const Vec3 a = std::abs(d[0]) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  return d.cross(a).normalized();
}

inline double segment_parameter(const Vec3& p, const Vec3& a, const Vec3& b)
{
  const Vec3 d = b - a;
  const double l2 = d.squaredNorm();
  return l2 > 0 ? (std::max)(0., (std::min)(1., (p - a).dot(d) / l2)) : 0.;
}

inline double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b)
{
  return (p - (a + segment_parameter(p, a, b) * (b - a))).norm();
}

// The geometry of one tube, in doubles.
struct Tube_geometry
{
  std::vector<Vec3> vertices;
  double radius = 1;
  bool closed = false;
  End_cap first_cap = End_cap::Round, last_cap = End_cap::Round;

  std::size_t number_of_segments() const { return closed ? vertices.size() : vertices.size() - 1; }
  const Vec3& a(std::size_t s) const { return vertices[s]; }
  const Vec3& b(std::size_t s) const { return vertices[(s + 1) % vertices.size()]; }

  // the smallest distance from p to the segments; a segment that ends at a flat end does not
  // count when p lies beyond the end plane (by more than -slack: slack > 0 makes the end plane
  // itself count as outside).
  double distance(const Vec3& p, double slack) const
  {
    double best = (std::numeric_limits<double>::max)();
    const std::size_t m = number_of_segments();
    for(std::size_t s = 0; s < m; ++s)
    {
      if(!closed && s == 0 && first_cap == End_cap::Flat)
      {
        const Vec3 out = (a(0) - b(0)).normalized();
        if((p - a(0)).dot(out) > -slack) continue;
      }
      if(!closed && s + 1 == m && last_cap == End_cap::Flat)
      {
        const Vec3 out = (b(s) - a(s)).normalized();
        if((p - b(s)).dot(out) > -slack) continue;
      }
      best = (std::min)(best, distance_to_segment(p, a(s), b(s)));
    }
    return best;
  }

  bool is_strictly_inside(const Vec3& p) const
  {
    const double eps = 1e-9 * radius;
    return distance(p, eps) < radius - eps;
  }

  bool is_inside(const Vec3& p) const
  {
    const double eps = 1e-9 * radius;
    return distance(p, -eps) <= radius + eps;
  }

  // the reference centre curve: closed curves repeat their first vertex, flat ends are moved
  // inwards by the radius (where the curve skeleton of a flat end begins).
  std::vector<Vec3> reference_curve() const
  {
    std::vector<Vec3> curve = vertices;
    if(closed) { curve.push_back(vertices.front()); return curve; }
    if(first_cap == End_cap::Flat)
    {
      const Vec3 d = curve[1] - curve[0];
      const double l = d.norm();
      curve[0] += (std::min)(radius, 0.5 * l) / l * d;
    }
    if(last_cap == End_cap::Flat)
    {
      const std::size_t m = curve.size() - 1;
      const Vec3 d = curve[m - 1] - curve[m];
      const double l = d.norm();
      curve[m] += (std::min)(radius, 0.5 * l) / l * d;
    }
    return curve;
  }
};

// A piece of the boundary of a tube that is sampled directly (before rejection by the others).
struct Surface_element
{
  enum Kind { Lateral, Lune, Half_sphere, Disc } kind = Lateral;
  std::size_t tube = 0;
  Vec3 centre, d1, d2;     // Lateral: segment from centre along d1 (length `length`); Lune: joint,
                           // in and out directions; Half_sphere/Disc: end and outward direction d1
  double length = 0, angle = 0, area = 0;
};

inline std::vector<Surface_element> surface_elements(const std::vector<Tube_geometry>& tubes)
{
  std::vector<Surface_element> elements;
  for(std::size_t t = 0; t < tubes.size(); ++t)
  {
    const Tube_geometry& tube = tubes[t];
    const double r = tube.radius;
    const std::size_t m = tube.number_of_segments();
    for(std::size_t s = 0; s < m; ++s)
    {
      Surface_element e;
      e.kind = Surface_element::Lateral;
      e.tube = t;
      e.centre = tube.a(s);
      e.length = (tube.b(s) - tube.a(s)).norm();
      if(!(e.length > 0)) continue;
      e.d1 = (tube.b(s) - tube.a(s)) / e.length;
      e.area = 2 * pi * r * e.length;
      elements.push_back(e);
    }
    const std::size_t n = tube.vertices.size();
    for(std::size_t v = 0; v < n; ++v)
    {
      if(!tube.closed && (v == 0 || v + 1 == n)) continue;
      const Vec3 in = (tube.vertices[v] - tube.vertices[(v + n - 1) % n]).normalized();
      const Vec3 out = (tube.vertices[(v + 1) % n] - tube.vertices[v]).normalized();
      const double angle = std::acos((std::max)(-1., (std::min)(1., in.dot(out))));
      if(!(angle > 1e-9) || in.cross(out).norm() < 1e-12) continue;
      Surface_element e;
      e.kind = Surface_element::Lune;
      e.tube = t;
      e.centre = tube.vertices[v];
      e.d1 = in;
      e.d2 = out;
      e.angle = angle;
      e.area = 2 * angle * r * r;
      elements.push_back(e);
    }
    if(!tube.closed)
    {
      for(int end = 0; end < 2; ++end)
      {
        Surface_element e;
        e.tube = t;
        e.centre = end == 0 ? tube.vertices.front() : tube.vertices.back();
        e.d1 = end == 0 ? Vec3((tube.vertices[0] - tube.vertices[1]).normalized())
                        : Vec3((tube.vertices[n - 1] - tube.vertices[n - 2]).normalized());
        const End_cap cap = end == 0 ? tube.first_cap : tube.last_cap;
        e.kind = cap == End_cap::Round ? Surface_element::Half_sphere : Surface_element::Disc;
        e.area = cap == End_cap::Round ? 2 * pi * r * r : pi * r * r;
        elements.push_back(e);
      }
    }
  }
  return elements;
}

// a uniform point (and its outward normal) on an element
inline std::pair<Vec3, Vec3> sample_element(const Surface_element& e, double r, CGAL::Random& rng)
{
  const double two_pi = 2 * pi;
  switch(e.kind)
  {
    case Surface_element::Lateral:
    {
      const Vec3 e1 = unit_orthogonal(e.d1), e2 = e.d1.cross(e1);
      const double t = rng.get_double(0, e.length), theta = rng.get_double(0, two_pi);
      const Vec3 u = std::cos(theta) * e1 + std::sin(theta) * e2;
      return std::make_pair(Vec3(e.centre + t * e.d1 + r * u), u);
    }
    case Surface_element::Lune:
    {
      // the outer wedge between the end planes of the two segments; Archimedes: z uniform
      const Vec3 b = e.d1.cross(e.d2).normalized();
      const Vec3 m = b.cross(e.d1);
      const double psi = rng.get_double(-0.5 * pi, -0.5 * pi + e.angle), z = rng.get_double(-1, 1);
      const double rho = std::sqrt((std::max)(0., 1 - z * z));
      const Vec3 u = rho * (std::cos(psi) * e.d1 + std::sin(psi) * m) + z * b;
      return std::make_pair(Vec3(e.centre + r * u), u);
    }
    case Surface_element::Half_sphere:
    {
      const Vec3 e1 = unit_orthogonal(e.d1), e2 = e.d1.cross(e1);
      const double z = rng.get_double(0, 1), phi = rng.get_double(0, two_pi);
      const double rho = std::sqrt((std::max)(0., 1 - z * z));
      const Vec3 u = z * e.d1 + rho * (std::cos(phi) * e1 + std::sin(phi) * e2);
      return std::make_pair(Vec3(e.centre + r * u), u);
    }
    default:
    {
      const Vec3 e1 = unit_orthogonal(e.d1), e2 = e.d1.cross(e1);
      const double rho = r * std::sqrt(rng.get_double(0, 1)), phi = rng.get_double(0, two_pi);
      return std::make_pair(Vec3(e.centre + rho * (std::cos(phi) * e1 + std::sin(phi) * e2)), e.d1);
    }
  }
}

inline double gaussian(CGAL::Random& rng)
{
  // Box-Muller; 1 - u avoids log(0)
  const double u = 1. - rng.get_double(0, 1), v = rng.get_double(0, 1);
  return std::sqrt(-2. * std::log(u)) * std::cos(2 * pi * v);
}

// a random permutation of 0..n-1 (Fisher-Yates with CGAL::Random)
inline std::vector<std::size_t> random_order(std::size_t n, CGAL::Random& rng)
{
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  for(std::size_t i = n; i > 1; --i)
    std::swap(order[i - 1], order[std::size_t(rng.get_int(0, int(i)))]);
  return order;
}

} // namespace internal
/// \endcond

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief a union of tubes with its name and the topology that its curve skeleton should have.
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
template <class GT>
class Shape
{
public:
  /// the geometric traits class
  typedef GT Geom_traits;
  /// the point type
  typedef typename GT::Point_3 Point_3;

  /// creates an empty shape
  Shape() {}

  /// creates the union of `tubes`, called `name`, whose curve skeleton should have the
  /// topology `expected`.
  /// \pre every tube has at least 2 vertices (3 if closed)
  Shape(const std::string& name, const std::vector<Tube<GT> >& tubes, const Topology& expected)
    : m_name(name), m_tubes(tubes), m_expected(expected)
  {
    const GT traits;
    for(const Tube<GT>& tube : tubes)
    {
      CGAL_precondition(tube.centre.size() >= (tube.closed ? 3u : 2u));
      internal::Tube_geometry g;
      for(const Point_3& p : tube.centre) g.vertices.push_back(Point_set_skeletonization::internal::to_vec3(traits, p));
      g.radius = tube.radius;
      g.closed = tube.closed;
      g.first_cap = tube.first_cap;
      g.last_cap = tube.last_cap;
      m_geometry.push_back(g);
      m_curves.push_back(g.reference_curve());
    }
  }

  /// the name of the shape
  const std::string& name() const { return m_name; }
  /// the tubes of the union
  const std::vector<Tube<GT> >& tubes() const { return m_tubes; }
  /// the topology that the curve skeleton of the shape should have (junctions counted as in
  /// `skeleton_topology()`)
  const Topology& expected_topology() const { return m_expected; }

  /// returns whether `p` lies in the solid (its boundary included)
  /// \param p the point to test
  bool is_inside(const Point_3& p) const
  {
    const Vec3 q = Point_set_skeletonization::internal::to_vec3(GT(), p);
    for(const internal::Tube_geometry& g : m_geometry)
      if(g.is_inside(q)) return true;
    return false;
  }

  /// returns whether `p` lies in the interior of the solid (not on its boundary)
  /// \param p the point to test
  bool is_strictly_inside(const Point_3& p) const
  {
    const Vec3 q = Point_set_skeletonization::internal::to_vec3(GT(), p);
    for(const internal::Tube_geometry& g : m_geometry)
      if(g.is_strictly_inside(q)) return true;
    return false;
  }

  /// returns the distance from `p` to the centre polyline of tube `tube` (the segments that end
  /// at a flat end do not count beyond its plane)
  /// \param tube the index of the tube in `tubes()`
  /// \param p the query point
  /// \pre `tube < tubes().size()`
  double distance_to_tube_centre(std::size_t tube, const Point_3& p) const
  {
    CGAL_precondition(tube < m_geometry.size());
    return m_geometry[tube].distance(Point_set_skeletonization::internal::to_vec3(GT(), p), 0.);
  }

  /// returns the reference centre curves, one polyline per tube: the centre polyline, with the
  /// first vertex repeated at the end for a closed tube, and with each flat end moved inwards by
  /// the radius (the curve skeleton of a flat end starts one radius inside, where the medial
  /// axis of the end branches towards the rim).
  std::vector<std::vector<Point_3> > centre_curves() const
  {
    std::vector<std::vector<Point_3> > curves;
    for(const std::vector<Vec3>& c : m_curves)
    {
      curves.emplace_back();
      for(const Vec3& v : c) curves.back().push_back(Point_set_skeletonization::internal::to_point(GT(), v));
    }
    return curves;
  }

  /// returns points along the reference centre curves, at most `step` apart, each with the
  /// local radius there (see `local_radius()`)
  /// \param step the largest distance between consecutive points of a curve
  /// \pre `step > 0`
  std::vector<std::pair<Point_3, double> > sample_centre_curves(double step) const
  {
    CGAL_precondition(step > 0);
    std::vector<std::pair<Point_3, double> > samples;
    for(const std::vector<Vec3>& c : m_curves)
      for(std::size_t s = 0; s + 1 < c.size(); ++s)
      {
        const double length = (c[s + 1] - c[s]).norm();
        const std::size_t pieces = (std::max)(std::size_t(1), std::size_t(std::ceil(length / step)));
        const bool last = s + 2 == c.size();
        for(std::size_t k = 0; k < pieces + (last ? 1 : 0); ++k)
        {
          const Vec3 p = c[s] + (double(k) / double(pieces)) * (c[s + 1] - c[s]);
          samples.emplace_back(Point_set_skeletonization::internal::to_point(GT(), p), inscribed_radius(p));
        }
      }
    return samples;
  }

  /// returns the distance from `p` to the nearest point q of the reference centre curves, and
  /// the local radius of the shape at q: the radius of the largest ball centred at q that fits
  /// in one tube (the radius of q's tube, or more where q lies inside a thicker tube).
  /// \param p the query point
  std::pair<double, double> distance_to_centre_curves(const Point_3& p) const
  {
    const Vec3 x = Point_set_skeletonization::internal::to_vec3(GT(), p);
    double best = (std::numeric_limits<double>::max)();
    Vec3 nearest = x;
    for(const std::vector<Vec3>& c : m_curves)
      for(std::size_t s = 0; s + 1 < c.size(); ++s)
      {
        const Vec3 q = c[s] + internal::segment_parameter(x, c[s], c[s + 1]) * (c[s + 1] - c[s]);
        const double d = (x - q).norm();
        if(d < best) { best = d; nearest = q; }
      }
    return std::make_pair(best, inscribed_radius(nearest));
  }

  /// returns the local radius of the shape near `p`: the local radius (see
  /// `distance_to_centre_curves()`) at the point of the centre curves nearest to `p`
  /// \param p the query point
  double local_radius(const Point_3& p) const { return distance_to_centre_curves(p).second; }

  /// \cond SKIP_IN_MANUAL
  const std::vector<internal::Tube_geometry>& geometry() const { return m_geometry; }
  /// \endcond

private:
  typedef internal::Vec3 Vec3;
  CGAL_static_assertion_msg((std::is_same<typename GT::FT, double>::value), "the traits' FT must be double");

  double inscribed_radius(const Vec3& q) const
  {
    double best = 0;
    for(const internal::Tube_geometry& g : m_geometry)
      best = (std::max)(best, g.radius - g.distance(q, -1e-9 * g.radius));
    return best;
  }

  std::string m_name;
  std::vector<Tube<GT> > m_tubes;
  Topology m_expected;
  std::vector<internal::Tube_geometry> m_geometry;
  std::vector<std::vector<Vec3> > m_curves;
};

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief a point sample of a shape, with the outward normals and the tube of each point.
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
template <class GT>
struct Sample
{
  /// the value of `tubes` for a point that lies on no tube (an outlier)
  static constexpr std::size_t no_tube = (std::numeric_limits<std::size_t>::max)();
  /// the points
  std::vector<typename GT::Point_3> points;
  /// the unit outward normal of each point (the null vector for outliers)
  std::vector<typename GT::Vector_3> normals;
  /// the tube whose boundary each point was drawn on, or `no_tube`
  std::vector<std::size_t> tubes;
  /// the area of the sampled surface, estimated while sampling (0 if unknown)
  double area = 0;
};

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief samples the boundary of the union of the tubes of `shape` uniformly by area.
///
/// Each tube boundary is made of the lateral surfaces of the cylinders of its segments, the
/// outer lunes of the balls at its bends, and its end caps (half spheres or discs). A piece is
/// drawn with a probability proportional to its area, a point is drawn uniformly on it, and the
/// point is rejected when it lies strictly inside a tube of the union. The accepted points are
/// therefore uniform on the boundary of the union, and the rejection rate gives its area.
///
/// \param shape the shape
/// \param n the number of points
/// \param seed the seed of the `CGAL::Random` generator
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
template <class GT>
Sample<GT> sample_surface(const Shape<GT>& shape, std::size_t n, unsigned int seed = 1)
{
  typedef internal::Vec3 Vec3;
  const GT traits;
  const std::vector<internal::Tube_geometry>& tubes = shape.geometry();
  const std::vector<internal::Surface_element> elements = internal::surface_elements(tubes);
  std::vector<double> cumulative;
  double total = 0;
  for(const internal::Surface_element& e : elements) { total += e.area; cumulative.push_back(total); }
  Sample<GT> sample;
  if(elements.empty() || n == 0) return sample;
  CGAL::Random rng(seed);
  std::size_t drawn = 0;
  while(sample.points.size() < n)
  {
    ++drawn;
    const double u = rng.get_double(0, total);
    const std::size_t k = (std::min)(elements.size() - 1,
      std::size_t(std::upper_bound(cumulative.begin(), cumulative.end(), u) - cumulative.begin()));
    const internal::Surface_element& e = elements[k];
    const std::pair<Vec3, Vec3> pn = internal::sample_element(e, tubes[e.tube].radius, rng);
    bool inside = false;
    for(std::size_t t = 0; t < tubes.size() && !inside; ++t) inside = tubes[t].is_strictly_inside(pn.first);
    if(inside) continue;
    sample.points.push_back(Point_set_skeletonization::internal::to_point(traits, pn.first));
    sample.normals.push_back(Point_set_skeletonization::internal::to_vector(traits, pn.second));
    sample.tubes.push_back(e.tube);
  }
  sample.area = total * double(n) / double(drawn);
  return sample;
}

/// \name Shapes
/// The shapes of the quality suite; lengths are in units of the radius of the main tube.
/// @{

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief returns a cylinder with flat caps, of radius `r` and length `length`, along z from the origin.
/// Expected topology: 1 component, 2 endpoints, no junction, no cycle.
/// \param r the radius
/// \param length the length
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
template <class GT>
Shape<GT> capped_cylinder(double r = 1, double length = 10)
{
  Tube<GT> t;
  t.centre = {internal::make_point<GT>(0, 0, 0), internal::make_point<GT>(0, 0, length)};
  t.radius = r;
  t.first_cap = t.last_cap = End_cap::Flat;
  return Shape<GT>("capped cylinder", {t}, Topology{1, 2, 0, 0});
}

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief returns a bent tube of radius 0.7 with round ends: 4 straight, an arc of radius 3
/// turning by 120°, then 3 straight, in the xy plane.
/// Expected topology: 1 component, 2 endpoints, no junction, no cycle.
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
template <class GT>
Shape<GT> bent_tube()
{
  const auto point = [](double x, double y, double z) { return internal::make_point<GT>(x, y, z); };
  Tube<GT> t;
  t.radius = 0.7;
  t.centre.push_back(point(-4, 0, 0));
  const double R = 3, turn = 2 * internal::pi / 3;
  const std::size_t pieces = 40;
  for(std::size_t i = 0; i <= pieces; ++i)
  {
    const double a = turn * double(i) / double(pieces);
    t.centre.push_back(point(R * std::sin(a), R - R * std::cos(a), 0));
  }
  const double ex = R * std::sin(turn), ey = R - R * std::cos(turn);
  t.centre.push_back(point(ex + 3 * std::cos(turn), ey + 3 * std::sin(turn), 0));
  return Shape<GT>("bent tube", {t}, Topology{1, 2, 0, 0});
}

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief returns a helical tube of radius 0.6 with round ends: helix radius 2.5, pitch 3,
/// 2.5 turns about z.
/// Expected topology: 1 component, 2 endpoints, no junction, no cycle.
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
template <class GT>
Shape<GT> helix()
{
  Tube<GT> t;
  t.radius = 0.6;
  const double R = 2.5, pitch = 3, turns = 2.5;
  const std::size_t pieces = std::size_t(48 * turns);
  for(std::size_t i = 0; i <= pieces; ++i)
  {
    const double a = 2 * internal::pi * turns * double(i) / double(pieces);
    t.centre.push_back(internal::make_point<GT>(R * std::cos(a), R * std::sin(a), pitch * a / (2 * internal::pi)));
  }
  return Shape<GT>("helix", {t}, Topology{1, 2, 0, 0});
}

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief returns a star of `arms` capsules of radius 1 and length `length` from the origin in
/// the xy plane, evenly spaced (3 arms: the Y).
/// Expected topology: 1 component, `arms` endpoints, 1 junction, no cycle.
/// \param arms the number of arms
/// \param length the length of each arm's axis
/// \param name the name of the shape
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
template <class GT>
Shape<GT> star(std::size_t arms = 5, double length = 6, const std::string& name = "5-arm star")
{
  std::vector<Tube<GT> > tubes;
  for(std::size_t i = 0; i < arms; ++i)
  {
    const double a = 2 * internal::pi * double(i) / double(arms) + internal::pi / 2;
    Tube<GT> t;
    t.radius = 1;
    t.centre = {internal::make_point<GT>(0, 0, 0), internal::make_point<GT>(length * std::cos(a), length * std::sin(a), 0)};
    tubes.push_back(t);
  }
  return Shape<GT>(name, tubes, Topology{1, arms, 1, 0});
}

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief returns the Y: three capsules of radius 1 and length 6 from the origin at 120°.
/// Expected topology: 1 component, 3 endpoints, 1 junction, no cycle.
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
template <class GT>
Shape<GT> y_shape() { return star<GT>(3, 6, "Y"); }

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief returns a torus about z, major radius `R`, minor radius `r` (a closed tube along a
/// regular 256-gon, which is its exact centre curve).
/// Expected topology: 1 component, no endpoint, no junction, 1 cycle.
/// \param R the major radius
/// \param r the minor radius
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
template <class GT>
Shape<GT> torus(double R = 3, double r = 1)
{
  Tube<GT> t;
  t.radius = r;
  t.closed = true;
  for(std::size_t i = 0; i < 256; ++i)
  {
    const double a = 2 * internal::pi * double(i) / 256.;
    t.centre.push_back(internal::make_point<GT>(R * std::cos(a), R * std::sin(a), 0));
  }
  return Shape<GT>("torus", {t}, Topology{1, 0, 0, 1});
}

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief returns a solid of genus 2 made of tubes of radius 0.8: a straight bar from (0,-2,0)
/// to (0,2,0) and two arcs of radius 2√2 about (∓2,0,0) that join its ends on either side
/// (a "θ" with two holes).
/// Expected topology: 1 component, no endpoint, 2 junctions (the bar ends), 2 cycles.
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
template <class GT>
Shape<GT> genus_two()
{
  const auto point = [](double x, double y, double z) { return internal::make_point<GT>(x, y, z); };
  std::vector<Tube<GT> > tubes;
  Tube<GT> bar;
  bar.radius = 0.8;
  bar.centre = {point(0, -2, 0), point(0, 2, 0)};
  tubes.push_back(bar);
  const double rho = std::sqrt(8.), start = internal::pi / 4;
  for(int side = -1; side <= 1; side += 2)
  {
    Tube<GT> arc;
    arc.radius = 0.8;
    const std::size_t pieces = 90;
    for(std::size_t i = 0; i <= pieces; ++i)
    {
      // from (0,2) around the far side to (0,-2), about the centre (2 side, 0)
      const double a = start + (2 * internal::pi - 2 * start) * double(i) / double(pieces);
      const double x = -2 + rho * std::cos(a);
      arc.centre.push_back(point(side < 0 ? x : -x, rho * std::sin(a), 0));
    }
    tubes.push_back(arc);
  }
  return Shape<GT>("genus 2", tubes, Topology{1, 0, 2, 2});
}

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief returns a stick human with a torso of radius 0.8, a head and neck of radius 0.5,
/// arms of radius 0.35 and legs of radius 0.42.
/// Expected topology: 1 component, 5 endpoints, 2 junctions (shoulders, of degree 4, and hips),
/// no cycle.
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
template <class GT>
Shape<GT> stick_human()
{
  typedef typename GT::Point_3 P;
  const auto point = [](double x, double y, double z) { return internal::make_point<GT>(x, y, z); };
  std::vector<Tube<GT> > tubes;
  auto add = [&](std::vector<P> c, double r) { Tube<GT> t; t.centre = c; t.radius = r; tubes.push_back(t); };
  add({point(0, 0, 0), point(0, 0, 4)}, 0.8);                          // torso
  add({point(0, 0, 4), point(0, 0, 5.5)}, 0.5);                        // neck and head
  add({point(0, 0, 3.6), point(-3.4, 0, 3.6)}, 0.35);                  // arms
  add({point(0, 0, 3.6), point(3.4, 0, 3.6)}, 0.35);
  add({point(0, 0, 0), point(-0.55, 0, -0.7), point(-0.9, 0, -4.4)}, 0.42); // legs
  add({point(0, 0, 0), point(0.55, 0, -0.7), point(0.9, 0, -4.4)}, 0.42);
  return Shape<GT>("stick human", tubes, Topology{1, 5, 2, 0});
}

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief returns a binary tree with three levels of branching: a trunk of length 4 and radius
/// 0.6 along z, then branches of lengths 3.2, 2.6 and 2.2 and radii 0.45, 0.34 and 0.26 that
/// leave their parent at ±35°, in planes that alternate between two perpendicular directions.
/// Expected topology: 1 component, 9 endpoints (8 leaves and the root), 7 junctions, no cycle.
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
template <class GT>
Shape<GT> binary_tree()
{
  typedef internal::Vec3 Vec3;
  std::vector<Tube<GT> > tubes;
  const double lengths[3] = {3.2, 2.6, 2.2}, radii[3] = {0.45, 0.34, 0.26};
  const double spread = 35 * internal::pi / 180;
  auto to_p = [](const Vec3& v) { return internal::make_point<GT>(v[0], v[1], v[2]); };
  Tube<GT> trunk;
  trunk.radius = 0.6;
  trunk.centre = {to_p(Vec3(0, 0, 0)), to_p(Vec3(0, 0, 4))};
  tubes.push_back(trunk);
  struct Node { Vec3 tip, direction, side; };
  std::vector<Node> level = {{Vec3(0, 0, 4), Vec3(0, 0, 1), Vec3(1, 0, 0)}};
  for(int depth = 0; depth < 3; ++depth)
  {
    std::vector<Node> next;
    for(const Node& node : level)
      for(int sign = -1; sign <= 1; sign += 2)
      {
        const Vec3 d = (std::cos(spread) * node.direction + sign * std::sin(spread) * node.side).normalized();
        Tube<GT> t;
        t.radius = radii[depth];
        const Vec3 tip = node.tip + lengths[depth] * d;
        t.centre = {to_p(node.tip), to_p(tip)};
        tubes.push_back(t);
        // the next split is in the plane perpendicular to this one
        next.push_back({tip, d, d.cross(node.side).normalized()});
      }
    level = next;
  }
  return Shape<GT>("binary tree", tubes, Topology{1, 9, 7, 0});
}

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief returns every shape of the quality suite: capped cylinder, bent tube, helix, Y,
/// 5-arm star, torus, genus 2, stick human and binary tree.
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
template <class GT>
std::vector<Shape<GT> > all_shapes()
{
  return {capped_cylinder<GT>(), bent_tube<GT>(), helix<GT>(), y_shape<GT>(), star<GT>(),
          torus<GT>(), genus_two<GT>(), stick_human<GT>(), binary_tree<GT>()};
}

/// @}

/// \name Perturbations
/// @{

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief returns the length of the diagonal of the bounding box of `points`.
/// \param points the points
/// \tparam Point a point type of a \cgal Kernel (its functors, found with `CGAL::Kernel_traits`, are used)
template <class Point>
double bounding_box_diagonal(const std::vector<Point>& points)
{
  typedef typename CGAL::Kernel_traits<Point>::Kernel Kernel;
  if(points.empty()) return 0;
  internal::Vec3 lo = Point_set_skeletonization::internal::to_vec3(Kernel(), points.front()), hi = lo;
  for(const Point& p : points)
  {
    const internal::Vec3 v = Point_set_skeletonization::internal::to_vec3(Kernel(), p);
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return (hi - lo).norm();
}

/// \cond SKIP_IN_MANUAL
namespace internal {

template <class GT>
Sample<GT> keep_points(const Sample<GT>& sample, const std::vector<char>& keep)
{
  Sample<GT> out;
  out.area = sample.area;
  for(std::size_t i = 0; i < sample.points.size(); ++i)
  {
    if(!keep[i]) continue;
    out.points.push_back(sample.points[i]);
    out.normals.push_back(sample.normals[i]);
    out.tubes.push_back(sample.tubes[i]);
  }
  return out;
}

// the mean distance to the 6 nearest neighbours (the average spacing h of the library)
template <class GT>
double average_spacing(const std::vector<typename GT::Point_3>& points)
{
  if(points.size() < 7) return 0;
  const Point_set_skeletonization::internal::Neighbor_search<GT> search(points);
  double sum = 0;
  std::vector<std::size_t> nb;
  const GT traits;
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    search.k_nearest_of(i, 6, nb);
    const Vec3 p = Point_set_skeletonization::internal::to_vec3(traits, points[i]);
    for(std::size_t j : nb) sum += (Point_set_skeletonization::internal::to_vec3(traits, points[j]) - p).norm();
  }
  return sum / (6. * double(points.size()));
}

} // namespace internal
/// \endcond

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief adds Gaussian noise to every point: each coordinate is moved by an independent normal
/// deviate of standard deviation `fraction` times the diagonal of the bounding box of the points.
/// The normals are kept.
/// \param sample the sample
/// \param fraction the standard deviation, as a fraction of the bounding box diagonal
/// \param seed the seed of the `CGAL::Random` generator
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
template <class GT>
Sample<GT> add_gaussian_noise(const Sample<GT>& sample, double fraction, unsigned int seed = 11)
{
  const GT traits;
  const double sigma = fraction * bounding_box_diagonal(sample.points);
  CGAL::Random rng(seed);
  Sample<GT> out = sample;
  for(auto& p : out.points)
  {
    const internal::Vec3 v = Point_set_skeletonization::internal::to_vec3(traits, p);
    const double dx = internal::gaussian(rng), dy = internal::gaussian(rng), dz = internal::gaussian(rng);
    p = Point_set_skeletonization::internal::to_point(traits, internal::Vec3(v + sigma * internal::Vec3(dx, dy, dz)));
  }
  return out;
}

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief removes round(`fraction` × n) points chosen uniformly at random.
/// \param sample the sample
/// \param fraction the fraction of the points to remove, in [0, 1]
/// \param seed the seed of the `CGAL::Random` generator
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
template <class GT>
Sample<GT> remove_uniformly(const Sample<GT>& sample, double fraction, unsigned int seed = 12)
{
  CGAL_precondition(fraction >= 0 && fraction <= 1);
  CGAL::Random rng(seed);
  const std::size_t n = sample.points.size();
  const std::size_t removed = std::size_t(std::llround(fraction * double(n)));
  const std::vector<std::size_t> order = internal::random_order(n, rng);
  std::vector<char> keep(n, 1);
  for(std::size_t i = 0; i < removed; ++i) keep[order[i]] = 0;
  return internal::keep_points(sample, keep);
}

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief removes round(`fraction` × n) points in patches: a ball of radius `radius_factor` times
/// the radius of the tube of its centre is placed on a random remaining point, and the points
/// inside are removed, nearest to the centre first, until the fraction is reached (so the last
/// ball may be partly emptied).
/// \param shape the shape of the sample (for the tube radii)
/// \param sample the sample
/// \param fraction the fraction of the points to remove, in [0, 1]
/// \param radius_factor the radius of a patch, in units of the local tube radius
/// \param seed the seed of the `CGAL::Random` generator
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
template <class GT>
Sample<GT> remove_patches(const Shape<GT>& shape, const Sample<GT>& sample, double fraction,
                          double radius_factor = 0.75, unsigned int seed = 13)
{
  CGAL_precondition(fraction >= 0 && fraction <= 1 && radius_factor > 0);
  typedef internal::Vec3 Vec3;
  const GT traits;
  CGAL::Random rng(seed);
  const std::size_t n = sample.points.size();
  const std::size_t target = std::size_t(std::llround(fraction * double(n)));
  std::vector<Vec3> p(n);
  for(std::size_t i = 0; i < n; ++i) p[i] = Point_set_skeletonization::internal::to_vec3(traits, sample.points[i]);
  std::vector<char> keep(n, 1);
  std::vector<std::size_t> remaining(n);
  std::iota(remaining.begin(), remaining.end(), std::size_t(0));
  std::size_t removed = 0;
  while(removed < target && !remaining.empty())
  {
    const std::size_t c = remaining[std::size_t(rng.get_int(0, int(remaining.size())))];
    const std::size_t tube = sample.tubes[c];
    const double r = radius_factor * (tube < shape.tubes().size() ? shape.tubes()[tube].radius
                                                                  : shape.local_radius(sample.points[c]));
    std::vector<std::pair<double, std::size_t> > inside;
    for(std::size_t i : remaining)
    {
      const double d = (p[i] - p[c]).norm();
      if(d <= r) inside.emplace_back(d, i);
    }
    std::sort(inside.begin(), inside.end());
    for(const auto& e : inside)
    {
      if(removed == target) break;
      keep[e.second] = 0;
      ++removed;
    }
    std::vector<std::size_t> still;
    for(std::size_t i : remaining) if(keep[i]) still.push_back(i);
    remaining.swap(still);
  }
  return internal::keep_points(sample, keep);
}

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief keeps the points that a scanner far away in the direction `view` sees.
///
/// A point whose normal faces away from the viewpoint (negative dot product with `view`) is
/// hidden by the surface itself: on a closed surface the ray towards the viewer leaves the solid
/// through another sample. The other points go through a depth buffer: they are projected
/// orthogonally on a plane perpendicular to `view` and binned into square cells of side 3h
/// (h: the mean distance to the 6 nearest neighbours, so that the front surface covers every
/// cell), and a point is kept when its depth exceeds the nearest depth of its cell by at most
/// (2 + min(8, tan θ)) cells, θ being the angle between its normal and `view`: on a surface
/// sloped by θ the samples of one cell span a depth of up to one cell times tan θ, so only a
/// sample clearly in front of the point, on another part of the shape, hides it. Points with a
/// null normal (outliers) go through the depth buffer only, with a tolerance of 2 cells.
/// \param sample the sample
/// \param view the direction from the shape to the viewpoint (need not be unit)
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
template <class GT>
Sample<GT> single_view_scan(const Sample<GT>& sample, const std::array<double, 3>& view = {{1, 0.6, 0.8}})
{
  typedef internal::Vec3 Vec3;
  const GT traits;
  const std::size_t n = sample.points.size();
  if(n == 0) return sample;
  const Vec3 v = Vec3(view[0], view[1], view[2]).normalized();
  const Vec3 a = internal::unit_orthogonal(v), b = v.cross(a);
  const double cell = 3 * internal::average_spacing<GT>(sample.points);
  std::vector<Vec3> uvw(n);
  double umin = (std::numeric_limits<double>::max)(), vmin = umin;
  for(std::size_t i = 0; i < n; ++i)
  {
    const Vec3 p = Point_set_skeletonization::internal::to_vec3(traits, sample.points[i]);
    uvw[i] = Vec3(p.dot(a), p.dot(b), -p.dot(v));  // depth: smaller is nearer to the viewer
    umin = (std::min)(umin, uvw[i][0]);
    vmin = (std::min)(vmin, uvw[i][1]);
  }
  std::vector<std::pair<long, long> > key(n);
  std::vector<std::size_t> order(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    key[i] = std::make_pair(long(std::floor((uvw[i][0] - umin) / cell)), long(std::floor((uvw[i][1] - vmin) / cell)));
    order[i] = i;
  }
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return key[x] < key[y]; });
  std::vector<char> keep(n, 0);
  for(std::size_t begin = 0; begin < n; )
  {
    std::size_t end = begin;
    double nearest = (std::numeric_limits<double>::max)();
    while(end < n && key[order[end]] == key[order[begin]]) { nearest = (std::min)(nearest, uvw[order[end]][2]); ++end; }
    for(std::size_t k = begin; k < end; ++k)
    {
      const std::size_t i = order[k];
      const Vec3 normal = Point_set_skeletonization::internal::to_vec3(traits, sample.normals[i]);
      const double length = normal.norm(), cosine = length > 0 ? normal.dot(v) / length : 1.;
      if(cosine < 0) continue;  // facing away: hidden by the surface itself
      const double slope = cosine > 0 ? (std::min)(8., std::sqrt((std::max)(0., 1 - cosine * cosine)) / cosine) : 8.;
      if(uvw[i][2] <= nearest + (2 + slope) * cell) keep[i] = 1;
    }
    begin = end;
  }
  return internal::keep_points(sample, keep);
}

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief adds round(`fraction` × n) outliers drawn uniformly in the bounding box of the points
/// (null normals, no tube).
/// \param sample the sample
/// \param fraction the number of outliers, as a fraction of the number of points
/// \param seed the seed of the `CGAL::Random` generator
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
template <class GT>
Sample<GT> add_outliers(const Sample<GT>& sample, double fraction, unsigned int seed = 14)
{
  CGAL_precondition(fraction >= 0);
  Sample<GT> out = sample;
  if(sample.points.empty()) return out;
  const GT traits;
  internal::Vec3 lo = Point_set_skeletonization::internal::to_vec3(traits, sample.points.front()), hi = lo;
  for(const auto& p : sample.points)
  {
    const internal::Vec3 v = Point_set_skeletonization::internal::to_vec3(traits, p);
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  CGAL::Random rng(seed);
  const std::size_t count = std::size_t(std::llround(fraction * double(sample.points.size())));
  for(std::size_t i = 0; i < count; ++i)
  {
    const double x = rng.get_double(lo[0], hi[0]), y = rng.get_double(lo[1], hi[1]), z = rng.get_double(lo[2], hi[2]);
    out.points.push_back(internal::make_point<GT>(x, y, z));
    out.normals.push_back(GT().construct_vector_3_object()(0, 0, 0));
    out.tubes.push_back(Sample<GT>::no_tube);
  }
  return out;
}

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief makes one half of the sample sparser than the other: the bounding box is cut in two at
/// the middle of its longest side, and round(`fraction` × m) of the m points of the upper half
/// are removed uniformly at random (`fraction` = 0.75 makes the lower half 4 times denser).
/// \param sample the sample
/// \param fraction the fraction of the points of the upper half to remove, in [0, 1]
/// \param seed the seed of the `CGAL::Random` generator
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
template <class GT>
Sample<GT> uneven_density(const Sample<GT>& sample, double fraction = 0.75, unsigned int seed = 15)
{
  CGAL_precondition(fraction >= 0 && fraction <= 1);
  const GT traits;
  const std::size_t n = sample.points.size();
  if(n == 0) return sample;
  internal::Vec3 lo = Point_set_skeletonization::internal::to_vec3(traits, sample.points.front()), hi = lo;
  for(const auto& p : sample.points)
  {
    const internal::Vec3 v = Point_set_skeletonization::internal::to_vec3(traits, p);
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  int axis = 0;
  for(int k = 1; k < 3; ++k) if(hi[k] - lo[k] > hi[axis] - lo[axis]) axis = k;
  const double middle = 0.5 * (lo[axis] + hi[axis]);
  std::vector<std::size_t> upper;
  for(std::size_t i = 0; i < n; ++i)
    if(Point_set_skeletonization::internal::to_vec3(traits, sample.points[i])[axis] > middle) upper.push_back(i);
  CGAL::Random rng(seed);
  const std::vector<std::size_t> order = internal::random_order(upper.size(), rng);
  const std::size_t removed = std::size_t(std::llround(fraction * double(upper.size())));
  std::vector<char> keep(n, 1);
  for(std::size_t k = 0; k < removed; ++k) keep[upper[order[k]]] = 0;
  return internal::keep_points(sample, keep);
}

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief the perturbations of the quality suite.
enum class Perturbation_kind {
  None,            ///< the clean sample
  Gaussian_noise,  ///< `add_gaussian_noise()`; amount: σ as a fraction of the bounding box diagonal
  Uniform_removal, ///< `remove_uniformly()`; amount: the fraction removed
  Missing_patches, ///< `remove_patches()`; amount: the fraction removed
  Single_view,     ///< `single_view_scan()`; amount: unused
  Outliers,        ///< `add_outliers()`; amount: the number of outliers as a fraction of the points
  Uneven_density   ///< `uneven_density()`; amount: the fraction removed from the upper half
};

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief a perturbation of a sample: its kind, its amount and its seed.
struct Perturbation
{
  Perturbation_kind kind = Perturbation_kind::None; ///< the kind
  double amount = 0;                                ///< the amount (see `Perturbation_kind`)
  unsigned int seed = 1;                            ///< the seed of the random choices

  /// returns a short name, such as "noise 0.3%" or "patches 20%"
  std::string name() const
  {
    std::ostringstream s;
    const double percent = 100 * amount;
    switch(kind)
    {
      case Perturbation_kind::None: return "clean";
      case Perturbation_kind::Gaussian_noise: s << "noise " << percent << "%"; break;
      case Perturbation_kind::Uniform_removal: s << "removal " << percent << "%"; break;
      case Perturbation_kind::Missing_patches: s << "patches " << percent << "%"; break;
      case Perturbation_kind::Single_view: return "single view";
      case Perturbation_kind::Outliers: s << "outliers " << percent << "%"; break;
      case Perturbation_kind::Uneven_density: s << "uneven density x" << 1. / (1. - amount); break;
    }
    return s.str();
  }
};

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief returns the perturbations of the quality suite: clean, 0.3% and 1% noise, 10%, 20% and
/// 40% uniform removal, 10%, 20% and 40% missing patches, single view, 1% outliers, and one half
/// 5 times denser than the other.
inline std::vector<Perturbation> all_perturbations()
{
  return {{Perturbation_kind::None, 0, 1},
          {Perturbation_kind::Gaussian_noise, 0.003, 11},
          {Perturbation_kind::Gaussian_noise, 0.01, 16},
          {Perturbation_kind::Uniform_removal, 0.1, 17},
          {Perturbation_kind::Uniform_removal, 0.2, 12},
          {Perturbation_kind::Uniform_removal, 0.4, 18},
          {Perturbation_kind::Missing_patches, 0.1, 19},
          {Perturbation_kind::Missing_patches, 0.2, 13},
          {Perturbation_kind::Missing_patches, 0.4, 20},
          {Perturbation_kind::Single_view, 0, 1},
          {Perturbation_kind::Outliers, 0.01, 14},
          {Perturbation_kind::Uneven_density, 0.8, 15}};
}

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief applies `perturbation` to `sample` and returns the result.
/// \param shape the shape of the sample
/// \param sample the sample
/// \param perturbation the perturbation
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
template <class GT>
Sample<GT> perturb(const Shape<GT>& shape, const Sample<GT>& sample, const Perturbation& perturbation)
{
  switch(perturbation.kind)
  {
    case Perturbation_kind::Gaussian_noise: return add_gaussian_noise(sample, perturbation.amount, perturbation.seed);
    case Perturbation_kind::Uniform_removal: return remove_uniformly(sample, perturbation.amount, perturbation.seed);
    case Perturbation_kind::Missing_patches: return remove_patches(shape, sample, perturbation.amount, 0.75, perturbation.seed);
    case Perturbation_kind::Single_view: return single_view_scan(sample);
    case Perturbation_kind::Outliers: return add_outliers(sample, perturbation.amount, perturbation.seed);
    case Perturbation_kind::Uneven_density: return uneven_density(sample, perturbation.amount, perturbation.seed);
    default: return sample;
  }
}

/// @}

/// \name Measures
/// @{

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief computes the topology of a skeleton.
///
/// Components, endpoints (degree 1) and independent cycles (E - V + C, self-loops and parallel
/// edges ignored) are counted on the graph. Junctions (degree at least 3) are counted as
/// clusters: two junctions joined by a branch (a path through vertices of degree 2) shorter
/// than `merge_length` at the middle of that branch count as one, since a branch shorter than
/// the thickness of the shape is no branch of the shape (a junction of degree 4 is often
/// extracted as two junctions of degree 3 close together). A `merge_length` of 0 counts every
/// junction vertex.
///
/// \param skeleton the skeleton
/// \param merge_length gives, at a point, the length below which a branch between two
///        junctions does not separate them
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
template <class GT>
Topology skeleton_topology(const Skeleton<GT>& skeleton,
                           const std::function<double(const typename GT::Point_3&)>& merge_length)
{
  typedef Point_set_skeletonization::internal::Vec3 Vec3;
  const GT traits;
  Topology t;
  const std::vector<std::vector<std::size_t> > adjacency = Point_set_skeletonization::internal::simple_adjacency(skeleton);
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
    for(const Point_set_skeletonization::internal::Skeleton_branch& b : Point_set_skeletonization::internal::split_into_branches(adjacency))
    {
      if(b.cyclic) continue;
      const std::size_t first = b.vertices.front(), last = b.vertices.back();
      if(adjacency[first].size() < 3 || adjacency[last].size() < 3 || first == last) continue;
      std::vector<Vec3> polyline;
      for(std::size_t v : b.vertices)
        polyline.push_back(Point_set_skeletonization::internal::to_vec3(traits, skeleton[typename boost::graph_traits<Skeleton<GT> >::vertex_descriptor(v)].point));
      std::vector<double> cumulative(1, 0.);
      for(std::size_t i = 1; i < polyline.size(); ++i) cumulative.push_back(cumulative.back() + (polyline[i] - polyline[i - 1]).norm());
      const Vec3 middle = Point_set_skeletonization::internal::point_at_arc_length(polyline, cumulative, 0.5 * cumulative.back());
      if(cumulative.back() < merge_length(Point_set_skeletonization::internal::to_point(traits, middle)))
        cluster[find_cluster(first)] = find_cluster(last);
    }
  }
  for(std::size_t v = 0; v < n; ++v)
    if(adjacency[v].size() >= 3 && find_cluster(v) == v) ++t.junctions;
  return t;
}

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief the errors of a skeleton against the ground truth of a `Shape`.
///
/// Distances are relative to the local radius of the shape (see `Shape::distance_to_centre_curves()`).
struct Skeleton_errors
{
  double mean_skeleton_to_curves = 0; ///< mean over the skeleton vertices of the distance to the centre curves
  double max_skeleton_to_curves = 0;  ///< largest such distance
  double mean_curves_to_skeleton = 0; ///< mean over points along the centre curves of the distance to the skeleton (its edges)
  double max_curves_to_skeleton = 0;  ///< largest such distance
  Topology topology;                  ///< the topology of the skeleton (junction clusters: see `skeleton_topology()`)
  std::size_t junction_vertices = 0;  ///< the vertices of degree at least 3
  bool topology_matches = false;      ///< whether `topology` equals the shape's expected topology
};

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief measures `skeleton` against the centre curves and the expected topology of `shape`.
///
/// The skeleton-to-curves distances are measured from every vertex; the curves-to-skeleton
/// distances from points at most a quarter of the smallest tube radius apart along the reference
/// centre curves, to the nearest edge (or vertex, if there is no edge) of the skeleton. Both are
/// divided by the local radius of the shape at the curve point involved. Junctions closer than
/// twice the local radius merge (see `skeleton_topology()`). An empty skeleton gives infinite
/// distances and a zero topology.
///
/// \param shape the ground truth
/// \param skeleton the skeleton to measure
/// \tparam GT a model of `PointSetSkeletonizationTraits` with `double` as `FT`
template <class GT>
Skeleton_errors compare_to_ground_truth(const Shape<GT>& shape, const Skeleton<GT>& skeleton)
{
  typedef Point_set_skeletonization::internal::Vec3 Vec3;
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
    vertices[v] = Point_set_skeletonization::internal::to_vec3(traits, skeleton[vertex_descriptor(v)].point);
    const std::pair<double, double> d = shape.distance_to_centre_curves(skeleton[vertex_descriptor(v)].point);
    const double relative = d.first / d.second;
    errors.mean_skeleton_to_curves += relative;
    errors.max_skeleton_to_curves = (std::max)(errors.max_skeleton_to_curves, relative);
  }
  errors.mean_skeleton_to_curves /= double(n);

  std::vector<std::pair<std::size_t, std::size_t> > edges;
  const std::vector<std::vector<std::size_t> > adjacency = Point_set_skeletonization::internal::simple_adjacency(skeleton);
  for(std::size_t v = 0; v < n; ++v)
    for(std::size_t w : adjacency[v])
      if(v < w) edges.emplace_back(v, w);
  double smallest_radius = (std::numeric_limits<double>::max)();
  for(const Tube<GT>& t : shape.tubes()) smallest_radius = (std::min)(smallest_radius, t.radius);
  const std::vector<std::pair<typename GT::Point_3, double> > samples = shape.sample_centre_curves(0.25 * smallest_radius);
  for(const auto& s : samples)
  {
    const Vec3 p = Point_set_skeletonization::internal::to_vec3(traits, s.first);
    double best = (std::numeric_limits<double>::max)();
    if(edges.empty())
      for(const Vec3& v : vertices) best = (std::min)(best, (p - v).norm());
    for(const auto& e : edges)
      best = (std::min)(best, internal::distance_to_segment(p, vertices[e.first], vertices[e.second]));
    const double relative = best / s.second;
    errors.mean_curves_to_skeleton += relative;
    errors.max_curves_to_skeleton = (std::max)(errors.max_curves_to_skeleton, relative);
  }
  if(!samples.empty()) errors.mean_curves_to_skeleton /= double(samples.size());
  return errors;
}

/// @}

} // namespace Ground_truth
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_GROUND_TRUTH_SHAPES_H
