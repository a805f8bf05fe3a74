// Ground-truth shapes for the tests and the benchmarks: unions of tubes with their exact
// centre curves and radii, and uniform samples of their surfaces. The perturbations of the
// samples are in ground_truth_perturbations.h, the measures of a skeleton against the truth in
// ground_truth_measures.h; test_shapes.h has the analytic surfaces (sphere, box, true torus...)
// sampled directly, for the tests of single stages.
//
// A tube is the set of points within distance `radius` of a polyline (the union of the
// capsules of its segments); its ends are round (half balls) or flat (cut by the plane
// perpendicular to the end segment). Its boundary is therefore at distance exactly `radius`
// from the polyline, which is the exact centre curve of the tube. Every generator uses fixed
// seeds (`CGAL::Random`), so that the samples are the same on every run and platform.
// GT, everywhere: a model of `PointSetSkeletonizationTraits` with `double` as `FT`.
#ifndef PSS_TEST_GROUND_TRUTH_SHAPES_H
#define PSS_TEST_GROUND_TRUTH_SHAPES_H

#include <CGAL/Random.h>
#include <CGAL/assertions.h>
#include <CGAL/number_utils.h>

#include <CGAL/Point_set_skeletonization/internal/conversions.h>
#include <CGAL/Point_set_skeletonization/internal/pipeline_data.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace Ground_truth {

namespace PSSI = CGAL::Point_set_skeletonization::internal;

// the shape of an open end of a `Tube`.
enum class End_cap {
  Round, // a half ball: the tube is a union of capsules
  Flat   // a flat disc perpendicular to the end segment (a capped cylinder)
};

// a tube: the points within `radius` of the polyline `centre`.
template <class GT>
struct Tube
{
  // the centre polyline; for a closed tube the last vertex joins the first (it is not repeated)
  std::vector<typename GT::Point_3> centre;
  // the radius of the tube
  double radius = 1;
  // whether the centre polyline is closed
  bool closed = false;
  // the cap at the first vertex (open tubes only); a flat end needs an end segment longer than `radius`
  End_cap first_cap = End_cap::Round;
  // the cap at the last vertex (open tubes only)
  End_cap last_cap = End_cap::Round;
};

// the topology of a curve skeleton: components, endpoints, junctions and independent cycles.
struct Topology
{
  std::size_t components = 0; // connected components
  std::size_t endpoints = 0;  // vertices of degree 1
  std::size_t junctions = 0;  // junctions (see `skeleton_topology()` for how close junctions are counted)
  std::size_t cycles = 0;     // independent cycles: edges - vertices + components
};

// returns whether two topologies have the same four counts.
// a: the first topology
// b: the second topology
inline bool operator==(const Topology& a, const Topology& b)
{
  return a.components == b.components && a.endpoints == b.endpoints && a.junctions == b.junctions && a.cycles == b.cycles;
}

// returns whether two topologies differ in at least one count.
// a: the first topology
// b: the second topology
inline bool operator!=(const Topology& a, const Topology& b) { return !(a == b); }

// writes a topology as `C/E/J/L` (components, endpoints, junctions, cycles).
// topology: the topology to write
inline std::string to_string(const Topology& topology)
{
  std::ostringstream s;
  s << topology.components << '/' << topology.endpoints << '/' << topology.junctions << '/' << topology.cycles;
  return s.str();
}

namespace internal {

typedef PSSI::Vec3 Vec3;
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

} // namespace internal

// a union of tubes with its name and the topology that its curve skeleton should have.
template <class GT>
class Shape
{
public:
  // the geometric traits class
  typedef GT Geom_traits;
  // the point type
  typedef typename GT::Point_3 Point_3;

  // creates an empty shape
  Shape() {}

  // creates the union of `tubes`, called `name`, whose curve skeleton should have the
  // topology `expected`.
  // precondition: every tube has at least 2 vertices (3 if closed)
  Shape(const std::string& name, const std::vector<Tube<GT> >& tubes, const Topology& expected)
    : m_name(name), m_tubes(tubes), m_expected(expected)
  {
    const GT traits;
    for(const Tube<GT>& tube : tubes)
    {
      CGAL_precondition(tube.centre.size() >= (tube.closed ? 3u : 2u));
      internal::Tube_geometry g;
      for(const Point_3& p : tube.centre) g.vertices.push_back(PSSI::to_vec3(traits, p));
      g.radius = tube.radius;
      g.closed = tube.closed;
      g.first_cap = tube.first_cap;
      g.last_cap = tube.last_cap;
      m_geometry.push_back(g);
      m_curves.push_back(g.reference_curve());
    }
  }

  // the name of the shape
  const std::string& name() const { return m_name; }
  // the tubes of the union
  const std::vector<Tube<GT> >& tubes() const { return m_tubes; }
  // the topology that the curve skeleton of the shape should have (junctions counted as in
  // `skeleton_topology()`)
  const Topology& expected_topology() const { return m_expected; }

  // returns whether `p` lies in the solid (its boundary included)
  // p: the point to test
  bool is_inside(const Point_3& p) const
  {
    const Vec3 q = PSSI::to_vec3(GT(), p);
    for(const internal::Tube_geometry& g : m_geometry)
      if(g.is_inside(q)) return true;
    return false;
  }

  // returns whether `p` lies in the interior of the solid (not on its boundary)
  // p: the point to test
  bool is_strictly_inside(const Point_3& p) const
  {
    const Vec3 q = PSSI::to_vec3(GT(), p);
    for(const internal::Tube_geometry& g : m_geometry)
      if(g.is_strictly_inside(q)) return true;
    return false;
  }

  // returns the distance from `p` to the centre polyline of tube `tube` (the segments that end
  // at a flat end do not count beyond its plane)
  // tube: the index of the tube in `tubes()`
  // p: the query point
  // precondition: `tube < tubes().size()`
  double distance_to_tube_centre(std::size_t tube, const Point_3& p) const
  {
    CGAL_precondition(tube < m_geometry.size());
    return m_geometry[tube].distance(PSSI::to_vec3(GT(), p), 0.);
  }

  // returns the reference centre curves, one polyline per tube: the centre polyline, with the
  // first vertex repeated at the end for a closed tube, and with each flat end moved inwards by
  // the radius (the curve skeleton of a flat end starts one radius inside, where the medial
  // axis of the end branches towards the rim).
  std::vector<std::vector<Point_3> > centre_curves() const
  {
    std::vector<std::vector<Point_3> > curves;
    for(const std::vector<Vec3>& c : m_curves)
    {
      curves.emplace_back();
      for(const Vec3& v : c) curves.back().push_back(PSSI::to_point(GT(), v));
    }
    return curves;
  }

  // returns points along the reference centre curves, at most `step` apart, each with the
  // local radius there (see `local_radius()`)
  // step: the largest distance between consecutive points of a curve
  // precondition: `step > 0`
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
          samples.emplace_back(PSSI::to_point(GT(), p), inscribed_radius(p));
        }
      }
    return samples;
  }

  // returns the distance from `p` to the nearest point q of the reference centre curves, and
  // the local radius of the shape at q: the radius of the largest ball centred at q that fits
  // in one tube (the radius of q's tube, or more where q lies inside a thicker tube).
  // p: the query point
  std::pair<double, double> distance_to_centre_curves(const Point_3& p) const
  {
    const Vec3 x = PSSI::to_vec3(GT(), p);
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

  // returns the local radius of the shape near `p`: the local radius (see
  // `distance_to_centre_curves()`) at the point of the centre curves nearest to `p`
  // p: the query point
  double local_radius(const Point_3& p) const { return distance_to_centre_curves(p).second; }

  const std::vector<internal::Tube_geometry>& geometry() const { return m_geometry; }

private:
  typedef internal::Vec3 Vec3;
  static_assert((std::is_same<typename GT::FT, double>::value), "the traits' FT must be double");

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

// a point sample of a shape, with the outward normals and the tube of each point.
template <class GT>
struct Sample
{
  // the value of `tubes` for a point that lies on no tube (an outlier)
  static constexpr std::size_t no_tube = (std::numeric_limits<std::size_t>::max)();
  // the points
  std::vector<typename GT::Point_3> points;
  // the unit outward normal of each point (the null vector for outliers)
  std::vector<typename GT::Vector_3> normals;
  // the tube whose boundary each point was drawn on, or `no_tube`
  std::vector<std::size_t> tubes;
  // the area of the sampled surface, estimated while sampling (0 if unknown)
  double area = 0;
};

// samples the boundary of the union of the tubes of `shape` uniformly by area.
//
// Each tube boundary is made of the lateral surfaces of the cylinders of its segments, the
// outer lunes of the balls at its bends, and its end caps (half spheres or discs). A piece is
// drawn with a probability proportional to its area, a point is drawn uniformly on it, and the
// point is rejected when it lies strictly inside a tube of the union. The accepted points are
// therefore uniform on the boundary of the union, and the rejection rate gives its area.
//
// shape: the shape
// n: the number of points
// seed: the seed of the `CGAL::Random` generator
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
    sample.points.push_back(PSSI::to_point(traits, pn.first));
    sample.normals.push_back(PSSI::to_vector(traits, pn.second));
    sample.tubes.push_back(e.tube);
  }
  sample.area = total * double(n) / double(drawn);
  return sample;
}

// The shapes of the quality suite; lengths are in units of the radius of the main tube.

// returns a cylinder with flat caps, of radius `r` and length `length`, along z from the origin.
// Expected topology: 1 component, 2 endpoints, no junction, no cycle.
// r: the radius
// length: the length
template <class GT>
Shape<GT> capped_cylinder(double r = 1, double length = 10)
{
  Tube<GT> t;
  t.centre = {internal::make_point<GT>(0, 0, 0), internal::make_point<GT>(0, 0, length)};
  t.radius = r;
  t.first_cap = t.last_cap = End_cap::Flat;
  return Shape<GT>("capped cylinder", {t}, Topology{1, 2, 0, 0});
}

// returns a bent tube of radius 0.7 with round ends: 4 straight, an arc of radius 3
// turning by 120°, then 3 straight, in the xy plane.
// Expected topology: 1 component, 2 endpoints, no junction, no cycle.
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

// returns a helical tube of radius 0.6 with round ends: helix radius 2.5, pitch 3,
// 2.5 turns about z.
// Expected topology: 1 component, 2 endpoints, no junction, no cycle.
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

// returns a star of `arms` capsules of radius 1 and length `length` from the origin in
// the xy plane, evenly spaced (3 arms: the Y).
// Expected topology: 1 component, `arms` endpoints, 1 junction, no cycle.
// arms: the number of arms
// length: the length of each arm's axis
// name: the name of the shape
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

// returns the Y: three capsules of radius 1 and length 6 from the origin at 120°.
// Expected topology: 1 component, 3 endpoints, 1 junction, no cycle.
template <class GT>
Shape<GT> y_shape() { return star<GT>(3, 6, "Y"); }

// returns a torus about z, major radius `R`, minor radius `r` (a closed tube along a
// regular 256-gon, which is its exact centre curve).
// Expected topology: 1 component, no endpoint, no junction, 1 cycle.
// R: the major radius
// r: the minor radius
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

// returns a solid of genus 2 made of tubes of radius 0.8: a straight bar from (0,-2,0)
// to (0,2,0) and two arcs of radius 2√2 about (∓2,0,0) that join its ends on either side
// (a "θ" with two holes).
// Expected topology: 1 component, no endpoint, 2 junctions (the bar ends), 2 cycles.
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

// returns a lattice of tubes of radius 0.7 with six square holes, a plate with holes: the
// centre lines of a grid of 3 by 2 squares of side 4 in the plane z = 0 (a closed rectangle
// from (0,0) to (12,8), one line across at y = 4 and two at x = 4 and x = 8).
// Expected topology: 1 component, no endpoint, 8 junctions (the 6 nodes on the rim, of
// degree 3, and the 2 inside, of degree 4), 6 cycles.
template <class GT>
Shape<GT> lattice()
{
  const auto point = [](double x, double y, double z) { return internal::make_point<GT>(x, y, z); };
  const double r = 0.7;
  std::vector<Tube<GT> > tubes;
  Tube<GT> rim;
  rim.radius = r;
  rim.closed = true;
  rim.centre = {point(0, 0, 0), point(12, 0, 0), point(12, 8, 0), point(0, 8, 0)};
  tubes.push_back(rim);
  // the inner lines end on the rim's centre line, so their round ends lie inside the rim
  Tube<GT> across;
  across.radius = r;
  across.centre = {point(0, 4, 0), point(12, 4, 0)};
  tubes.push_back(across);
  for(double x : {4., 8.})
  {
    Tube<GT> up;
    up.radius = r;
    up.centre = {point(x, 0, 0), point(x, 8, 0)};
    tubes.push_back(up);
  }
  return Shape<GT>("lattice", tubes, Topology{1, 0, 8, 6});
}

// returns a stick human with a torso of radius 0.8, a head and neck of radius 0.5,
// arms of radius 0.35 and legs of radius 0.42.
// Expected topology: 1 component, 5 endpoints, 2 junctions (shoulders, of degree 4, and hips),
// no cycle.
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

// returns a binary tree with three levels of branching: a trunk of length 4 and radius
// 0.6 along z, then branches of lengths 3.2, 2.6 and 2.2 and radii 0.45, 0.34 and 0.26 that
// leave their parent at ±35°, in planes that alternate between two perpendicular directions.
// Expected topology: 1 component, 9 endpoints (8 leaves and the root), 7 junctions, no cycle.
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

// returns a slender tree with four levels of branching, thin enough that its twigs have a
// radius of 1.5 point spacings at 20000 points: a trunk of length 4 and radius 0.3 along z,
// then branches whose lengths shrink by 0.8 and radii by 0.7 at each level (the twigs, of
// radius 0.072, are 1.5 spacings in radius; the branches of the level before, 2.1). Each
// branch leaves its parent at ±32°, in a plane turned by 90° from its parent's; tubes that do
// not share an end are more than 7 times the sum of their radii apart.
// Expected topology: 1 component, 17 endpoints (16 twigs and the root), 15 junctions, no cycle.
template <class GT>
Shape<GT> thin_tree()
{
  typedef internal::Vec3 Vec3;
  std::vector<Tube<GT> > tubes;
  const double spread = 32 * internal::pi / 180;
  auto to_p = [](const Vec3& v) { return internal::make_point<GT>(v[0], v[1], v[2]); };
  double length = 4, radius = 0.3;
  Tube<GT> trunk;
  trunk.radius = radius;
  trunk.centre = {to_p(Vec3(0, 0, 0)), to_p(Vec3(0, 0, length))};
  tubes.push_back(trunk);
  struct Node { Vec3 tip, direction, side; };
  std::vector<Node> level = {{Vec3(0, 0, length), Vec3(0, 0, 1), Vec3(1, 0, 0)}};
  for(int depth = 0; depth < 4; ++depth)
  {
    length *= 0.8;
    radius *= 0.7;
    std::vector<Node> next;
    for(const Node& node : level)
      for(int sign = -1; sign <= 1; sign += 2)
      {
        const Vec3 d = (std::cos(spread) * node.direction + sign * std::sin(spread) * node.side).normalized();
        Tube<GT> t;
        t.radius = radius;
        const Vec3 tip = node.tip + length * d;
        t.centre = {to_p(node.tip), to_p(tip)};
        tubes.push_back(t);
        next.push_back({tip, d, d.cross(node.side).normalized()});
      }
    level = next;
  }
  return Shape<GT>("thin tree", tubes, Topology{1, 17, 15, 0});
}

// returns every shape of the quality suite: capped cylinder, bent tube, helix, Y,
// 5-arm star, torus, genus 2, lattice, stick human, binary tree and thin tree.
template <class GT>
std::vector<Shape<GT> > all_shapes()
{
  return {capped_cylinder<GT>(), bent_tube<GT>(), helix<GT>(), y_shape<GT>(), star<GT>(),
          torus<GT>(), genus_two<GT>(), lattice<GT>(), stick_human<GT>(), binary_tree<GT>(), thin_tree<GT>()};
}

} // namespace Ground_truth

#endif // PSS_TEST_GROUND_TRUTH_SHAPES_H
