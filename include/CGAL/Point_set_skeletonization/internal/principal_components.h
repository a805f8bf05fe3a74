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

/// the principal components of `points` (not empty): the eigen decomposition of the sum of
/// (p - mean)(p - mean)^T.
inline Principal_components principal_components(const std::vector<Vec3>& points)
{
  Principal_components result;
  for(const Vec3& p : points) result.mean += p;
  result.mean /= double(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for(const Vec3& p : points)
  {
    const Vec3 d = p - result.mean;
    covariance += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  result.values = solver.eigenvalues();
  result.vectors = solver.eigenvectors();
  return result;
}

} // namespace internal
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_INTERNAL_PRINCIPAL_COMPONENTS_H
