// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_POINT_SET_SKELETONIZATION_INTERNAL_DISTANCE_FIELD_SUBSTITUTION_H
#define CGAL_POINT_SET_SKELETONIZATION_INTERNAL_DISTANCE_FIELD_SUBSTITUTION_H

// Section 4.1, Eq. (1): the frame, its box, and the distance field substitution D.
// D_a is an affine function of the frame coordinate u_a, so the local extremes of D are
// those of the frame coordinates; D itself is only computed for output.

#include <CGAL/Point_set_skeletonization/Parameters.h>
#include <CGAL/Point_set_skeletonization/internal/pipeline_data.h>
#include <CGAL/Point_set_skeletonization/internal/principal_components.h>
#include <CGAL/optimal_bounding_box.h>
#include <CGAL/Aff_transformation_3.h>

#include <Eigen/Eigenvalues>

#include <limits>
#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {
namespace internal {

// Fixes the box of `frame` to the extent of `points` in its coordinates.
inline void fit_frame_box(const std::vector<Vec3>& points, Frame_box& frame)
{
  frame.lo = Vec3::Constant((std::numeric_limits<double>::max)());
  frame.hi = Vec3::Constant(-(std::numeric_limits<double>::max)());
  for(const Vec3& p : points)
  {
    const Vec3 u = frame.coordinates(p);
    frame.lo = frame.lo.cwiseMin(u);
    frame.hi = frame.hi.cwiseMax(u);
  }
}

// The covariance axes, in decreasing eigenvalue order, with signs fixed by the third moment
// so that the frame depends only on the shape (rotation and translation invariance).
inline Frame_box principal_axes_frame(const std::vector<Vec3>& points)
{
  Frame_box frame;
  const Principal_components pca = principal_components(points);
  const Vec3& c = pca.mean;
  Eigen::Matrix3d axes;
  for(int a = 0; a < 3; ++a) axes.col(a) = pca.vectors.col(2 - a);
  for(int a = 0; a < 2; ++a)
  {
    double third = 0;
    for(const Vec3& p : points) { const double t = (p - c).dot(axes.col(a)); third += t * t * t; }
    if(third < 0) axes.col(a) = -axes.col(a);
  }
  axes.col(2) = axes.col(0).cross(axes.col(1));
  frame.origin = c;
  frame.axes = axes;
  fit_frame_box(points, frame);
  return frame;
}

// The minimum-volume oriented box of CGAL (fixed seed, so deterministic).
template <class GT>
Frame_box optimal_obb_frame(const std::vector<typename GT::Point_3>& cgal_points,
                            const std::vector<Vec3>& points)
{
  CGAL::Aff_transformation_3<GT> transformation;
  CGAL::oriented_bounding_box(cgal_points, transformation, CGAL::parameters::random_seed(0));
  Frame_box frame;
  for(int r = 0; r < 3; ++r)
    for(int c = 0; c < 3; ++c)
      frame.axes(c, r) = CGAL::to_double(transformation.m(r, c)); // rows of the map are the axes
  // re-orthonormalise and make it right-handed (the optimiser returns a rotation up to rounding)
  Eigen::HouseholderQR<Eigen::Matrix3d> qr(frame.axes);
  Eigen::Matrix3d q = qr.householderQ();
  for(int a = 0; a < 3; ++a)
    if(q.col(a).dot(frame.axes.col(a)) < 0) q.col(a) = -q.col(a);
  q.col(2) = q.col(0).cross(q.col(1));
  frame.axes = q;
  fit_frame_box(points, frame);
  return frame;
}

template <class GT>
Frame_box compute_frame(Point_set_skeletonization::Frame rule,
                        const std::vector<typename GT::Point_3>& cgal_points,
                        const std::vector<Vec3>& points)
{
  switch(rule)
  {
    case Point_set_skeletonization::Frame::World_AABB:
    {
      Frame_box frame;
      fit_frame_box(points, frame);
      return frame;
    }
    case Point_set_skeletonization::Frame::Optimal_OBB:
      return optimal_obb_frame<GT>(cgal_points, points);
    default:
      return principal_axes_frame(points);
  }
}

// Eq. (1): D_a(p) = (u_a(p) - lo_a) / (hi_a - lo_a), in [0, 1] (0 along a flat axis).
inline Vec3 distance_field(const Frame_box& frame, const Vec3& p)
{
  const Vec3 u = frame.coordinates(p) - frame.lo;
  const Vec3 extent = frame.hi - frame.lo;
  Vec3 d;
  for(int a = 0; a < 3; ++a) d[a] = extent[a] > 0 ? u[a] / extent[a] : 0.;
  return d;
}

} // namespace internal
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_INTERNAL_DISTANCE_FIELD_SUBSTITUTION_H
