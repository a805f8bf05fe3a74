// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_POINT_SET_SKELETONIZATION_INTERNAL_INPUT_FILTERING_H
#define CGAL_POINT_SET_SKELETONIZATION_INTERNAL_INPUT_FILTERING_H

// Two measures of the prepared input, from the shared neighbour cache, and the filters they
// call for:
// - outliers: the score of a point is that of CGAL's `remove_outliers()`, the root of the mean
//   squared distance from the point to itself and its 6 nearest neighbours. A point is an
//   outlier when its score exceeds a ratio (3) times the median score of its neighbours: it
//   stands off the surface they sample, whatever the density there. Outliers far from every
//   surface have only outliers as neighbours; they are caught by their score relative to the
//   median of all points (`far_outlier_ratio`). `remove_outliers()` itself has only a global
//   threshold, which takes the sparse half of an unevenly sampled cloud with the outliers
//   (a torus sampled 5 times more densely on one side loses points there and its loop), so
//   the scores are computed here, from the cached neighbours, at no extra search.
// - the noise level: the median, over a regular subsample, of the residual of a quadric fitted
//   to a point's neighbours, in units of its spacing. Clean samples and meshes measure 0.001-0.15,
//   noisy scans 0.3-0.5 (the measure saturates near 0.5 when the noise exceeds the spacing).
//   Above `noisy_level`, CGAL's `jet_smooth_point_set()` projects the internal copy of the
//   points onto their local jets.

#include <CGAL/Point_set_skeletonization/internal/Neighbor_search.h>
#include <CGAL/Point_set_skeletonization/internal/constants.h>
#include <CGAL/Point_set_skeletonization/internal/conversions.h>
#include <CGAL/Point_set_skeletonization/internal/parallel_for.h>
#include <CGAL/Point_set_skeletonization/internal/pipeline_data.h>

#include <CGAL/jet_smooth_point_set.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {
namespace internal {

namespace input_filtering_impl {

inline double median(std::vector<double> values)
{
  if(values.empty()) return 0;
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(mid), values.end());
  return values[mid];
}

// CGAL's score of `remove_outliers()` with k = spacing_neighbors + 1 (its neighbours include
// the point itself)
inline double outlier_score(const std::vector<Vec3>& positions, const Neighbor_lists& neighbors, std::size_t i)
{
  double sum = 0;
  for(std::size_t j = 0; j < spacing_neighbors; ++j)
    sum += (positions[neighbors.begin(i)[j]] - positions[i]).squaredNorm();
  return std::sqrt(sum / double(spacing_neighbors + 1));
}

} // namespace input_filtering_impl

/// the internal indices, increasing, of the outliers: the points whose score exceeds
/// `ratio` times the median score of their 6 nearest neighbours, or `far_outlier_ratio` times
/// the median score of all points (none when `ratio` is 0).
inline std::vector<std::size_t> outliers(const std::vector<Vec3>& positions, const Neighbor_lists& neighbors,
                                         double ratio)
{
  namespace impl = input_filtering_impl;
  std::vector<std::size_t> removed;
  if(ratio <= 0 || neighbors.k < spacing_neighbors) return removed;
  std::vector<double> score(positions.size());
  for(std::size_t i = 0; i < positions.size(); ++i) score[i] = impl::outlier_score(positions, neighbors, i);
  const double far = far_outlier_ratio * impl::median(score);
  std::vector<double> around(spacing_neighbors);
  for(std::size_t i = 0; i < positions.size(); ++i)
  {
    for(std::size_t j = 0; j < spacing_neighbors; ++j) around[j] = score[neighbors.begin(i)[j]];
    if(score[i] > far || score[i] > ratio * impl::median(around)) removed.push_back(i);
  }
  return removed;
}

/// the noise level of the points: the median over every `stride`-th point of the root mean
/// square residual of the least-squares quadric (a 2-jet over the plane of its principal
/// components) through its cached neighbours, divided by its spacing. A quadric follows the
/// curvature, so that coarse but clean samples measure low; a plane does not (the vertices of
/// a coarse horse mesh: 0.34 against a plane, 0.15 against a quadric).
template <class ConcurrencyTag>
double noise_level(const std::vector<Vec3>& positions, const Neighbor_lists& neighbors,
                   const std::vector<double>& spacing, std::size_t stride = 4)
{
  const std::size_t k = neighbors.k;
  if(k < 8) return 0;
  std::vector<double> residual((positions.size() + stride - 1) / stride, -1.);
  parallel_for<ConcurrencyTag>(residual.size(), [&](std::size_t r)
  {
    const std::size_t i = r * stride;
    if(!(spacing[i] > 0)) return;
    Vec3 mean = Vec3::Zero();
    for(const std::size_t* j = neighbors.begin(i); j != neighbors.end(i); ++j) mean += positions[*j];
    mean /= double(k);
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for(const std::size_t* j = neighbors.begin(i); j != neighbors.end(i); ++j)
    {
      const Vec3 d = positions[*j] - mean;
      covariance += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    const Eigen::Matrix3d frame = solver.eigenvectors();  // columns: normal, then the tangents
    Eigen::Matrix<double, Eigen::Dynamic, 6> A(static_cast<Eigen::Index>(k), 6);
    Eigen::VectorXd z(static_cast<Eigen::Index>(k));
    Eigen::Index row = 0;
    for(const std::size_t* j = neighbors.begin(i); j != neighbors.end(i); ++j, ++row)
    {
      const Vec3 d = frame.transpose() * (positions[*j] - mean);
      const double u = d[2] / spacing[i], v = d[1] / spacing[i];
      A.row(row) << u * u, u * v, v * v, u, v, 1.;
      z[row] = d[0] / spacing[i];
    }
    const Eigen::VectorXd coefficients = A.colPivHouseholderQr().solve(z);
    residual[r] = std::sqrt((A * coefficients - z).squaredNorm() / double(k));
  });
  residual.erase(std::remove(residual.begin(), residual.end(), -1.), residual.end());
  return input_filtering_impl::median(std::move(residual));
}

/// projects `points` onto their jets (CGAL's `jet_smooth_point_set()` with `k` neighbours)
/// and returns the new positions relative to the same origin as `positions`.
template <class ConcurrencyTag, class GT>
void smooth_points(std::vector<typename GT::Point_3>& points, std::vector<Vec3>& positions, std::size_t k,
                   const GT& traits)
{
  CGAL::jet_smooth_point_set<ConcurrencyTag>(points, unsigned(k), CGAL::parameters::geom_traits(traits));
  for(std::size_t i = 0; i < points.size(); ++i) positions[i] = to_vec3(traits, points[i]);
}

} // namespace internal
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_INTERNAL_INPUT_FILTERING_H
