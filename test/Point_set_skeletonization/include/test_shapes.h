// Analytic surfaces sampled directly, with their outward normals, for the tests of single
// stages: a Fibonacci sphere, open and capped cylinders, a box, an elliptic cylinder, a true
// torus, and quick unions of capsules (each capsule gets points in proportion to its area).
// The shapes with exact centre curves, for measuring whole skeletons, are the tube unions of
// ground_truth_shapes.h, whose geometric helpers these samplers share.
#ifndef PSS_TEST_SHAPES_H
#define PSS_TEST_SHAPES_H

#include "ground_truth_shapes.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Random.h>

#include <Eigen/Dense>

#include <cmath>
#include <vector>

namespace test_shapes {

typedef Eigen::Vector3d V;
using Ground_truth::internal::pi;
using Ground_truth::internal::unit_orthogonal;
using Ground_truth::internal::distance_to_segment;

struct Sample { std::vector<V> points, normals; };

// Fibonacci sphere of radius r about c.
inline Sample sphere(std::size_t n, double r = 1, V c = V::Zero())
{
  Sample s;
  const double golden = pi * (3. - std::sqrt(5.));
  for(std::size_t i = 0; i < n; ++i)
  {
    const double z = 1 - 2 * (double(i) + 0.5) / double(n);
    const double rho = std::sqrt(1 - z * z), phi = golden * double(i);
    V nrm(rho * std::cos(phi), rho * std::sin(phi), z);
    s.points.push_back(c + r * nrm);
    s.normals.push_back(nrm);
  }
  return s;
}

// a uniform point of the lateral surface of the cylinder of radius r along z, z in [0, length]
inline void add_lateral_point(Sample& s, double r, double length, CGAL::Random& rng)
{
  const double t = rng.get_double(0, 2 * pi), z = rng.get_double(0, length);
  V nrm(std::cos(t), std::sin(t), 0);
  s.points.push_back(V(r * nrm[0], r * nrm[1], z));
  s.normals.push_back(nrm);
}

// Open cylinder (lateral surface only) along z, radius r, z in [0, length].
inline Sample open_cylinder(std::size_t n, double r, double length, unsigned seed = 1)
{
  CGAL::Random rng(seed);
  Sample s;
  for(std::size_t i = 0; i < n; ++i) add_lateral_point(s, r, length, rng);
  return s;
}

// Cylinder with flat caps along z, radius r, z in [0, length].
inline Sample capped_cylinder(std::size_t n, double r, double length, unsigned seed = 2)
{
  CGAL::Random rng(seed);
  Sample s;
  const double lateral = 2 * pi * r * length, cap = pi * r * r;
  for(std::size_t i = 0; i < n; ++i)
  {
    const double u = rng.get_double(0, lateral + 2 * cap);
    if(u < lateral)
      add_lateral_point(s, r, length, rng);
    else
    {
      const double rr = r * std::sqrt(rng.get_double(0, 1)), t = rng.get_double(0, 2 * pi);
      const bool top = u > lateral + cap;
      s.points.push_back(V(rr * std::cos(t), rr * std::sin(t), top ? length : 0));
      s.normals.push_back(V(0, 0, top ? 1 : -1));
    }
  }
  return s;
}

// Surface of the box [0, a] x [0, b] x [0, c], uniform by area.
inline Sample box_surface(std::size_t n, double a, double b, double c, unsigned seed = 8)
{
  CGAL::Random rng(seed);
  Sample s;
  const double extent[3] = {a, b, c};
  const double area[3] = {b * c, a * c, a * b};  // of the two faces normal to x, y, z
  for(std::size_t i = 0; i < n; ++i)
  {
    double u = rng.get_double(0, 2 * (area[0] + area[1] + area[2]));
    int axis = 0;
    while(axis < 2 && u >= 2 * area[axis]) u -= 2 * area[axis++];
    const bool high = u >= area[axis];
    V p, nrm = V::Zero();
    for(int k = 0; k < 3; ++k) p[k] = rng.get_double(0, extent[k]);
    p[axis] = high ? extent[axis] : 0;
    nrm[axis] = high ? 1 : -1;
    s.points.push_back(p);
    s.normals.push_back(nrm);
  }
  return s;
}

// Elliptic cylinder with flat caps (semi-axes a, b), z in [0, length]; rejection sampling
// on the perimeter keeps it uniform by area.
inline Sample elliptic_cylinder(std::size_t n, double a, double b, double length, unsigned seed = 3)
{
  CGAL::Random rng(seed);
  Sample s;
  const double max_speed = (std::max)(a, b);
  while(s.points.size() < n)
  {
    const double t = rng.get_double(0, 2 * pi);
    const double speed = std::sqrt(a * a * std::sin(t) * std::sin(t) + b * b * std::cos(t) * std::cos(t));
    if(rng.get_double(0, max_speed) > speed) continue;
    const double z = rng.get_double(0, length);
    s.points.push_back(V(a * std::cos(t), b * std::sin(t), z));
    s.normals.push_back(V(b * std::cos(t), a * std::sin(t), 0).normalized());
  }
  return s;
}

// Torus about the z axis: major radius R, minor radius r, uniform by area.
inline Sample torus(std::size_t n, double R, double r, unsigned seed = 4)
{
  CGAL::Random rng(seed);
  Sample s;
  while(s.points.size() < n)
  {
    const double u = rng.get_double(0, 2 * pi), v = rng.get_double(0, 2 * pi);
    if(rng.get_double(0, R + r) > R + r * std::cos(v)) continue;
    V nrm(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v));
    s.points.push_back(V((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)));
    s.normals.push_back(nrm);
  }
  return s;
}

struct Capsule { V a, b; double r; };

// The surface of a union of capsules, uniform by area: each capsule is sampled in
// proportion to its area and samples inside another capsule are dropped.
inline Sample capsule_union(const std::vector<Capsule>& capsules, std::size_t n_total, unsigned seed = 5)
{
  CGAL::Random rng(seed);
  std::vector<double> area;
  double total = 0;
  for(const Capsule& c : capsules)
  {
    area.push_back(2 * pi * c.r * (c.b - c.a).norm() + 4 * pi * c.r * c.r);
    total += area.back();
  }
  Sample s;
  for(std::size_t ci = 0; ci < capsules.size(); ++ci)
  {
    const Capsule& c = capsules[ci];
    const V d = (c.b - c.a).normalized();
    const V e1 = unit_orthogonal(d), e2 = d.cross(e1);
    const double len = (c.b - c.a).norm();
    const std::size_t m = std::size_t(double(n_total) * area[ci] / total);
    for(std::size_t i = 0; i < m; ++i)
    {
      V p, nrm;
      if(rng.get_double(0, area[ci]) < 2 * pi * c.r * len)
      {
        const double t = rng.get_double(0, 2 * pi), z = rng.get_double(0, len);
        nrm = std::cos(t) * e1 + std::sin(t) * e2;
        p = c.a + z * d + c.r * nrm;
      }
      else
      {
        V g(rng.get_double(-1, 1), rng.get_double(-1, 1), rng.get_double(-1, 1));
        while(g.squaredNorm() > 1 || g.squaredNorm() < 1e-6) g = V(rng.get_double(-1, 1), rng.get_double(-1, 1), rng.get_double(-1, 1));
        nrm = g.normalized();
        p = (nrm.dot(d) > 0 ? c.b : c.a) + c.r * nrm;
      }
      bool inside = false;
      for(std::size_t cj = 0; cj < capsules.size() && !inside; ++cj)
        if(cj != ci && distance_to_segment(p, capsules[cj].a, capsules[cj].b) < capsules[cj].r) inside = true;
      if(!inside) { s.points.push_back(p); s.normals.push_back(nrm); }
    }
  }
  return s;
}

// Three arms of radius r from the origin at 120 degrees in the xy plane, of the given lengths.
inline std::vector<Capsule> y_arms(double r, double l0, double l1, double l2)
{
  std::vector<Capsule> c;
  const double len[3] = {l0, l1, l2};
  for(int i = 0; i < 3; ++i)
  {
    const double t = 2 * pi * i / 3 + pi / 2;
    c.push_back({V::Zero(), V(len[i] * std::cos(t), len[i] * std::sin(t), 0), r});
  }
  return c;
}

// A stick human: torso, head, two arms and two legs, with different radii.
inline std::vector<Capsule> stick_human()
{
  return {
    {V(0, 0, 0), V(0, 0, 4), 0.8},        // torso
    {V(0, 0, 5.1), V(0, 0, 5.5), 0.6},    // head
    {V(0, 0, 3.6), V(-3.2, 0, 3.6), 0.35},// arms
    {V(0, 0, 3.6), V(3.2, 0, 3.6), 0.35},
    {V(-0.35, 0, 0.2), V(-0.9, 0, -4), 0.4}, // legs
    {V(0.35, 0, 0.2), V(0.9, 0, -4), 0.4}};
}

// A solid of genus 2: two tori (major radius R, minor r) side by side, overlapping.
inline Sample double_torus(std::size_t n, double R, double r, unsigned seed = 6)
{
  const double shift = 0.9 * R;
  auto inside = [&](const V& p, double cx)
  {
    const double q = std::hypot(p[0] - cx, p[1]) - R;
    return q * q + p[2] * p[2] < r * r;
  };
  Sample s;
  for(int side = 0; side < 2; ++side)
  {
    const double cx = side == 0 ? -shift : shift;
    const Sample t = torus(n / 2, R, r, seed + unsigned(side));
    for(std::size_t i = 0; i < t.points.size(); ++i)
    {
      const V p = t.points[i] + V(cx, 0, 0);
      if(inside(p, -cx)) continue;
      s.points.push_back(p);
      s.normals.push_back(t.normals[i]);
    }
  }
  return s;
}

// the core circles of the double torus, as short segments
inline std::vector<Capsule> double_torus_axes(double R, double r)
{
  std::vector<Capsule> axes;
  const double shift = 0.9 * R;
  for(double cx : {-shift, shift})
    for(int i = 0; i < 360; ++i)
    {
      const double a = 2 * pi * i / 360, b = 2 * pi * (i + 1) / 360;
      axes.push_back({V(cx + R * std::cos(a), R * std::sin(a), 0), V(cx + R * std::cos(b), R * std::sin(b), 0), r});
    }
  return axes;
}

// distance from p to the nearest axis segment of the capsules
inline double distance_to_axes(const V& p, const std::vector<Capsule>& capsules)
{
  double d = 1e300;
  for(const Capsule& c : capsules) d = (std::min)(d, distance_to_segment(p, c.a, c.b));
  return d;
}

// random rotation (fixed seed) as a matrix
inline Eigen::Matrix3d random_rotation(unsigned seed)
{
  CGAL::Random rng(seed);
  Eigen::Quaterniond q(rng.get_double(-1, 1), rng.get_double(-1, 1), rng.get_double(-1, 1), rng.get_double(-1, 1));
  q.normalize();
  return q.toRotationMatrix();
}

inline std::vector<CGAL::Epick::Point_3> to_points(const std::vector<V>& v)
{
  std::vector<CGAL::Epick::Point_3> p;
  p.reserve(v.size());
  for(const V& x : v) p.emplace_back(x[0], x[1], x[2]);
  return p;
}

} // namespace test_shapes

#endif // PSS_TEST_SHAPES_H
