// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_POINT_SET_SKELETONIZATION_INTERNAL_PRINCIPAL_COMPONENTS_H
#define CGAL_POINT_SET_SKELETONIZATION_INTERNAL_PRINCIPAL_COMPONENTS_H

// The mean and the eigen decomposition of the covariance of a point set: the frame of the
// distance field, the flatness check of the input and the seed axis of region growing.

#include <CGAL/Point_set_skeletonization/internal/pipeline_data.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {
namespace internal {

struct Principal_components
{
  Vec3 mean = Vec3::Zero();
  Vec3 values = Vec3::Zero();                              // eigenvalues, increasing
  Eigen::Matrix3d vectors = Eigen::Matrix3d::Identity();   // unit eigenvectors, as columns in that order
};

/// the principal components of the `n` points `point(0)`, ..., `point(n - 1)` (n > 0): the
/// eigen decomposition of the sum of (p - mean)(p - mean)^T.
template <class PointAt>
Principal_components principal_components_of(std::size_t n, PointAt point)
{
  Principal_components result;
  for(std::size_t k = 0; k < n; ++k) result.mean += point(k);
  result.mean /= double(n);
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for(std::size_t k = 0; k < n; ++k)
  {
    const Vec3 d = point(k) - result.mean;
    covariance += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  result.values = solver.eigenvalues();
  result.vectors = solver.eigenvectors();
  return result;
}

/// the principal components of `points` (not empty).
inline Principal_components principal_components(const std::vector<Vec3>& points)
{
  return principal_components_of(points.size(), [&](std::size_t k) -> const Vec3& { return points[k]; });
}

/// the principal components of the points `positions[i]` for i in `indices` (not empty).
inline Principal_components principal_components(const std::vector<Vec3>& positions,
                                                 const std::vector<std::size_t>& indices)
{
  return principal_components_of(indices.size(), [&](std::size_t k) -> const Vec3& { return positions[indices[k]]; });
}

} // namespace internal
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_INTERNAL_PRINCIPAL_COMPONENTS_H
