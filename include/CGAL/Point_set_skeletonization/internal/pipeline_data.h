// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_POINT_SET_SKELETONIZATION_INTERNAL_PIPELINE_DATA_H
#define CGAL_POINT_SET_SKELETONIZATION_INTERNAL_PIPELINE_DATA_H

// Plain data passed between the stages. The stages exchange these, never each other's
// internals; positions are in double precision (the traits' FT is double).

#include <Eigen/Core>
#include <Eigen/Dense>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {
namespace internal {

typedef Eigen::Vector3d Vec3;

constexpr std::size_t no_index = (std::numeric_limits<std::size_t>::max)();

/// whether the points i and j lie at most `link_factor` times the larger of their spacings
/// apart: an edge of the surface graph, not a jump across a gap (the larger spacing, so that
/// a change of density is not a gap).
inline bool within_link_length(const std::vector<Vec3>& positions, const std::vector<double>& spacing,
                               std::size_t i, std::size_t j, double link_factor)
{
  return (positions[i] - positions[j]).norm() <= link_factor * (std::max)(spacing[i], spacing[j]);
}

/// The Morton (Z-order) code of p in the cube [lo, lo + extent]^3, 21 bits per axis.
inline std::uint64_t morton_code(const Vec3& p, const Vec3& lo, double extent)
{
  auto spread = [](std::uint64_t v)  // inserts two zero bits between the bits of v
  {
    v &= 0x1fffff;
    v = (v | v << 32) & 0x1f00000000ffffULL;
    v = (v | v << 16) & 0x1f0000ff0000ffULL;
    v = (v | v << 8) & 0x100f00f00f00f00fULL;
    v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
  };
  std::uint64_t code = 0;
  for(int a = 0; a < 3; ++a)
  {
    const double t = extent > 0 ? (p[a] - lo[a]) / extent : 0.;
    const std::uint64_t q = std::uint64_t((std::min)(1., (std::max)(0., t)) * double(0x1fffff));
    code |= spread(q) << a;
  }
  return code;
}

/// An orthonormal frame and the box of the points in it (Section 4.1): frame coordinates
/// are u(p) = axes^T (p - origin), and the box is [lo, hi] in those coordinates.
struct Frame_box
{
  Vec3 origin = Vec3::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // columns e0, e1, e2
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Zero();

  Vec3 coordinates(const Vec3& p) const { return axes.transpose() * (p - origin); }
  Vec3 direction(const Vec3& v) const { return axes.transpose() * v; }
  double diagonal() const { return (hi - lo).norm(); }
  double volume() const { const Vec3 e = hi - lo; return e[0] * e[1] * e[2]; }
};

/// A feature point and its relevant point (Section 4.3).
struct Feature_pair
{
  std::size_t feature = no_index;
  std::size_t relevant = no_index;
  double length = 0;        // distance between the two points
  bool on_ray = false;      // the relevant point lies in the ray tube (false: paper fallback)
};

/// A cross-section centroid of Section 4.3: the shifted feature point of one pair.
struct Centroid
{
  Vec3 position;
  Vec3 normal;            // optimised normal of the feature point
  double curvature = 0;   // mean curvature H of the feature point
  double step = 0;        // half the pair length: the local radius
  std::size_t feature = no_index;   // input index of the feature point
  std::size_t relevant = no_index;  // input index of its relevant point
};

/// A skeletal point of Section 5.2: the centre of one region of centroids.
struct Skeletal_point
{
  Vec3 position;
  std::size_t group = 0;              // spectral group (after the spatial split)
  bool moved = false;                 // true when it stands for two or more centroids
  double radius = 0;                  // median step of its member centroids
  std::vector<std::size_t> members;   // indices of its centroids
};

} // namespace internal
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_INTERNAL_PIPELINE_DATA_H
