// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_POINT_SET_SKELETONIZATION_INTERNAL_NORMAL_OPTIMIZATION_H
#define CGAL_POINT_SET_SKELETONIZATION_INTERNAL_NORMAL_OPTIMIZATION_H

// Section 4.2 (b), Eq. (2)-(3): skeleton-guided normal optimisation. We minimise
//   E(X) = sum_i |X_i - N_i|^2 + lambda sum_i |L_i(X)|^2
// (Eq. (2) literally squares a dot product, which would push X away from N). L_i is the
// weighted Laplacian of Eq. (3) with weights made dimensionless by the local spacing h_i,
// so that lambda means the same at every scale. Coupled: L acts on the unknowns, and the
// normal equations are the sparse SPD system (I + lambda L^T L) X = N. Local: the literal
// Eq. (3), neighbours keep N, one closed form per feature point.

#include <CGAL/Point_set_skeletonization/Parameters.h>
#include <CGAL/Point_set_skeletonization/internal/Neighbor_search.h>
#include <CGAL/Point_set_skeletonization/internal/parallel_for.h>
#include <CGAL/Point_set_skeletonization/internal/pipeline_data.h>
#include <CGAL/Point_set_skeletonization/internal/constants.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {
namespace internal {

struct Normal_optimization_result
{
  std::vector<Vec3> normals;          // optimised unit normals (input normals where kept)
  std::size_t kept = 0;               // points whose solution was degenerate or flipped
  std::size_t iterations = 0;         // conjugate gradient iterations (Coupled)
  double residual = 0;                // conjugate gradient relative residual (Coupled)
};

// The Laplacian weights w_ij of Eq. (3), with j over the same-sheet k nearest neighbours.
struct Laplacian_weights
{
  std::size_t k = 0;
  std::vector<std::size_t> neighbor;  // k per row; no_index for unused slots
  std::vector<double> weight;         // k per row
  std::vector<double> degree;         // d_i = sum_j w_ij
};

inline double angle_between_unit(const Vec3& a, const Vec3& b)
{
  return std::acos((std::max)(-1., (std::min)(1., a.dot(b))));
}

template <class ConcurrencyTag>
Laplacian_weights compute_laplacian_weights(const std::vector<Vec3>& positions,
                                            const std::vector<Vec3>& normals,
                                            const std::vector<char>& oriented,
                                            const Neighbor_lists& neighbors, std::size_t k)
{
  const std::size_t n = positions.size();
  Laplacian_weights lw;
  lw.k = (std::min)(k, neighbors.k);
  lw.neighbor.assign(n * lw.k, no_index);
  lw.weight.assign(n * lw.k, 0.);
  lw.degree.assign(n, 0.);

  // I_i: the k nearest neighbours on the same sheet (other-sheet normals are not "nearby").
  parallel_for<ConcurrencyTag>(n, [&](std::size_t i)
  {
    if(!oriented[i]) return;
    const std::size_t* nb = neighbors.begin(i);
    for(std::size_t j = 0, s = 0; j < lw.k; ++j)
    {
      const std::size_t q = nb[j];
      if(oriented[q] && normals[q].dot(normals[i]) > 0 && (positions[q] - positions[i]).norm() > 0)
        lw.neighbor[i * lw.k + s++] = q;
    }
  });

  // a_j = 1 / sum of the angles to its own neighbours, clamped so that it stays finite
  std::vector<double> a(n, 0.);
  const double epsilon = 1e-3 * double(lw.k);
  parallel_for<ConcurrencyTag>(n, [&](std::size_t j)
  {
    if(!oriented[j]) return;
    double sum = 0;
    for(std::size_t s = 0; s < lw.k; ++s)
    {
      const std::size_t q = lw.neighbor[j * lw.k + s];
      if(q == no_index) break;
      sum += angle_between_unit(normals[q], normals[j]);
    }
    a[j] = 1. / (std::max)(epsilon, sum);
  });

  parallel_for<ConcurrencyTag>(n, [&](std::size_t i)
  {
    double a_sum = 0, h = 0;
    std::size_t count = 0;
    for(std::size_t s = 0; s < lw.k; ++s)
    {
      const std::size_t q = lw.neighbor[i * lw.k + s];
      if(q == no_index) break;
      a_sum += a[q];
      h += (positions[q] - positions[i]).norm();
      ++count;
    }
    if(count == 0) return;
    h /= double(count);
    double d = 0;
    for(std::size_t s = 0; s < count; ++s)
    {
      const std::size_t q = lw.neighbor[i * lw.k + s];
      // h / |p_q - p_i| is capped (laplacian_weight_cap): the weights of neighbours at a
      // tiny fraction of the spacing made the system ill-conditioned for no geometric reason.
      const double w = (a[q] / a_sum) * (std::min)(laplacian_weight_cap, h / (positions[q] - positions[i]).norm());
      lw.weight[i * lw.k + s] = w;
      d += w;
    }
    lw.degree[i] = d;
  });
  return lw;
}

// Renormalise a solution; keep the input normal where the solution degenerates or flips.
inline bool renormalize(const Vec3& x, const Vec3& original, Vec3& out)
{
  const double len = x.norm();
  if(!(len >= 0.1) || x.dot(original) <= 0) { out = original; return false; }
  out = x / len;
  return true;
}

// A sparse matrix in compressed rows; row r holds entries [start[r], start[r+1]).
struct Sparse_rows
{
  std::vector<std::size_t> start, column;
  std::vector<double> value;
};

// L = diag(d) - W of the Laplacian weights; rows of points without neighbours stay empty.
inline Sparse_rows laplacian_rows(const Laplacian_weights& lw, std::size_t n)
{
  Sparse_rows L;
  L.start.assign(n + 1, 0);
  L.column.reserve(n * (lw.k + 1));
  L.value.reserve(n * (lw.k + 1));
  for(std::size_t i = 0; i < n; ++i)
  {
    if(lw.degree[i] != 0)
    {
      L.column.push_back(i);
      L.value.push_back(lw.degree[i]);
      for(std::size_t s = 0; s < lw.k; ++s)
      {
        const std::size_t q = lw.neighbor[i * lw.k + s];
        if(q == no_index) break;
        L.column.push_back(q);
        L.value.push_back(-lw.weight[i * lw.k + s]);
      }
    }
    L.start[i + 1] = L.column.size();
  }
  return L;
}

// The transpose by a counting sort: entries of a row come in increasing source row, so that
// the products below add in a fixed order whatever the number of threads.
inline Sparse_rows transpose(const Sparse_rows& L, std::size_t n)
{
  Sparse_rows T;
  T.start.assign(n + 1, 0);
  for(std::size_t c : L.column) ++T.start[c + 1];
  for(std::size_t i = 0; i < n; ++i) T.start[i + 1] += T.start[i];
  T.column.resize(L.column.size());
  T.value.resize(L.value.size());
  std::vector<std::size_t> fill(T.start.begin(), T.start.end() - 1);
  for(std::size_t r = 0; r < n; ++r)
    for(std::size_t e = L.start[r]; e < L.start[r + 1]; ++e)
    {
      const std::size_t slot = fill[L.column[e]]++;
      T.column[slot] = r;
      T.value[slot] = L.value[e];
    }
  return T;
}

template <class ConcurrencyTag>
void multiply(const Sparse_rows& M, const std::vector<Vec3>& x, std::vector<Vec3>& y)
{
  parallel_for<ConcurrencyTag>(y.size(), [&](std::size_t r)
  {
    Vec3 sum = Vec3::Zero();
    for(std::size_t e = M.start[r]; e < M.start[r + 1]; ++e) sum += M.value[e] * x[M.column[e]];
    y[r] = sum;
  });
}

// Per-column dot products of two n x 3 blocks, summed over fixed blocks of rows in a fixed
// order, so that the result is the same with one thread or many.
template <class ConcurrencyTag>
Vec3 column_dots(const std::vector<Vec3>& a, const std::vector<Vec3>& b)
{
  const std::size_t block = 4096, blocks = (a.size() + block - 1) / block;
  std::vector<Vec3> partial(blocks, Vec3::Zero());
  parallel_for<ConcurrencyTag>(blocks, [&](std::size_t k)
  {
    Vec3 sum = Vec3::Zero();
    for(std::size_t i = k * block, end = (std::min)(a.size(), i + block); i < end; ++i)
      sum += a[i].cwiseProduct(b[i]);
    partial[k] = sum;
  });
  Vec3 total = Vec3::Zero();
  for(const Vec3& p : partial) total += p;
  return total;
}

struct Conjugate_gradient_result
{
  std::size_t iterations = 0;
  double residual = 0;  // largest relative residual of the three columns
};

// Jacobi-preconditioned conjugate gradient on (I + lambda L^T L) X = N, one independent
// recurrence per column, started from X = N (the solution is a smoothing of N). The
// tolerance 1e-6 on the relative residual leaves normal errors far below 1e-3 radians.
template <class ConcurrencyTag>
Conjugate_gradient_result solve_normal_system(const Sparse_rows& L, const Sparse_rows& Lt, double lambda,
                                              const std::vector<Vec3>& b, std::vector<Vec3>& x,
                                              double tolerance = 1e-6, std::size_t max_iterations = 1000)
{
  const std::size_t n = b.size();
  std::vector<double> inverse_diagonal(n);
  parallel_for<ConcurrencyTag>(n, [&](std::size_t i)
  {
    double d = 0;  // (L^T L)_ii = sum over the rows r of L_ri^2
    for(std::size_t e = Lt.start[i]; e < Lt.start[i + 1]; ++e) d += Lt.value[e] * Lt.value[e];
    inverse_diagonal[i] = 1. / (1. + lambda * d);
  });
  std::vector<Vec3> u(n), Ap(n);
  auto apply = [&](const std::vector<Vec3>& v, std::vector<Vec3>& out)
  {
    multiply<ConcurrencyTag>(L, v, u);
    multiply<ConcurrencyTag>(Lt, u, out);
    parallel_for<ConcurrencyTag>(n, [&](std::size_t i) { out[i] = v[i] + lambda * out[i]; });
  };

  x = b;
  std::vector<Vec3> r(n), z(n), p(n);
  apply(x, Ap);
  parallel_for<ConcurrencyTag>(n, [&](std::size_t i)
  {
    r[i] = b[i] - Ap[i];
    z[i] = inverse_diagonal[i] * r[i];
  });
  p = z;
  const Vec3 b_norm2 = column_dots<ConcurrencyTag>(b, b);
  Vec3 rz = column_dots<ConcurrencyTag>(r, z);
  Conjugate_gradient_result result;
  auto relative_residual = [&](const Vec3& r_norm2)
  {
    double worst = 0;
    for(int c = 0; c < 3; ++c)
      if(b_norm2[c] > 0) worst = (std::max)(worst, std::sqrt(r_norm2[c] / b_norm2[c]));
    return worst;
  };
  result.residual = relative_residual(column_dots<ConcurrencyTag>(r, r));
  while(result.residual > tolerance && result.iterations < max_iterations)
  {
    apply(p, Ap);
    const Vec3 pAp = column_dots<ConcurrencyTag>(p, Ap);
    Vec3 alpha;
    for(int c = 0; c < 3; ++c) alpha[c] = pAp[c] > 0 ? rz[c] / pAp[c] : 0.;
    parallel_for<ConcurrencyTag>(n, [&](std::size_t i)
    {
      x[i] += alpha.cwiseProduct(p[i]);
      r[i] -= alpha.cwiseProduct(Ap[i]);
      z[i] = inverse_diagonal[i] * r[i];
    });
    const Vec3 rz_next = column_dots<ConcurrencyTag>(r, z);
    Vec3 beta;
    for(int c = 0; c < 3; ++c) beta[c] = rz[c] > 0 ? rz_next[c] / rz[c] : 0.;
    rz = rz_next;
    parallel_for<ConcurrencyTag>(n, [&](std::size_t i) { p[i] = z[i] + beta.cwiseProduct(p[i]); });
    ++result.iterations;
    result.residual = relative_residual(column_dots<ConcurrencyTag>(r, r));
  }
  return result;
}

// `features` lists the points the Local mode optimises; Coupled optimises every point.
template <class ConcurrencyTag>
Normal_optimization_result optimize_normals(const std::vector<Vec3>& positions,
                                            const std::vector<Vec3>& normals,
                                            const std::vector<char>& oriented,
                                            const std::vector<std::size_t>& features,
                                            const Neighbor_lists& neighbors,
                                            std::size_t k, double lambda,
                                            Point_set_skeletonization::Normal_optimization mode)
{
  const std::size_t n = positions.size();
  Normal_optimization_result result;
  result.normals = normals;
  if(mode == Point_set_skeletonization::Normal_optimization::None || lambda == 0) return result;

  const Laplacian_weights lw = compute_laplacian_weights<ConcurrencyTag>(positions, normals, oriented, neighbors, k);

  if(mode == Point_set_skeletonization::Normal_optimization::Local)
  {
    std::vector<char> kept(features.size(), 0);
    parallel_for<ConcurrencyTag>(features.size(), [&](std::size_t f)
    {
      const std::size_t i = features[f];
      if(!oriented[i]) return;
      Vec3 m = Vec3::Zero();
      for(std::size_t s = 0; s < lw.k; ++s)
      {
        const std::size_t q = lw.neighbor[i * lw.k + s];
        if(q == no_index) break;
        m += lw.weight[i * lw.k + s] * normals[q];
      }
      const double d = lw.degree[i];
      const Vec3 x = (normals[i] + lambda * d * m) / (1. + lambda * d * d);
      kept[f] = !renormalize(x, normals[i], result.normals[i]);
    });
    result.kept = std::size_t(std::count(kept.begin(), kept.end(), 1));
    return result;
  }

  // Coupled: L = diag(d) - W, A = I + lambda L^T L (SPD, eigenvalues >= 1), solved
  // matrix-free: A x = x + lambda L^T (L x), with L and L^T in compressed rows. Forming
  // L^T L would cost (k+1)^2 entries per row (2.5 GB at a million points) for no gain.
  const Sparse_rows L = laplacian_rows(lw, n);
  const Sparse_rows Lt = transpose(L, n);
  std::vector<Vec3> x;
  const Conjugate_gradient_result cg = solve_normal_system<ConcurrencyTag>(L, Lt, lambda, normals, x);
  result.iterations = cg.iterations;
  result.residual = cg.residual;

  for(std::size_t i = 0; i < n; ++i)
  {
    if(!oriented[i]) continue;
    if(!renormalize(x[i], normals[i], result.normals[i])) ++result.kept;
  }
  return result;
}

} // namespace internal
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_INTERNAL_NORMAL_OPTIMIZATION_H
