// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_POINT_SET_SKELETONIZATION_INTERNAL_TENSOR_SPECTRAL_CLUSTERING_H
#define CGAL_POINT_SET_SKELETONIZATION_INTERNAL_TENSOR_SPECTRAL_CLUSTERING_H

// Section 5.1: tensor-based spectral clustering of the centroids, followed by a split of
// every cluster into spatially connected groups.
//
// Every slice W^t is a dense m x m matrix (8 m^2 bytes); the slices are built one at a time
// into one matrix and only their top eigenpairs are kept (the mode-1 unfolding keeps the
// three). Beyond `max_points` centroids the clustering runs on a farthest-point subsample.
// The per-column loops may run in parallel: each iteration writes only its own column,
// column block or slot and every reduction is sequential in index order, so the result does
// not depend on the concurrency tag.

#include <CGAL/Point_set_skeletonization/Parameters.h>
#include <CGAL/Point_set_skeletonization/internal/Disjoint_sets.h>
#include <CGAL/Point_set_skeletonization/internal/Neighbor_search.h>
#include <CGAL/Point_set_skeletonization/internal/parallel_for.h>
#include <CGAL/Point_set_skeletonization/internal/pipeline_data.h>
#include <CGAL/Point_set_skeletonization/internal/constants.h>

#include <CGAL/assertions.h>
#include <CGAL/tags.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <Spectra/SymEigsSolver.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {
namespace internal {

struct Spectral_clustering_settings
{
  explicit Spectral_clustering_settings(const Parameters& p = Parameters())
    : weights{p.distance_weight(), p.normal_variation_weight(), p.curvature_weight()},
      min_clusters(p.min_clusters()), max_clusters(p.max_clusters()), number_of_neighbors(p.number_of_neighbors()),
      max_points(p.max_spectral_points()), restarts(p.kmeans_restarts()), seed(p.random_seed()),
      reading(p.tensor_reading()), rule(p.eigengap_rule()), distance_sigma_scale(p.distance_sigma_ratio())
  {}

  double weights[3];                 // omega: distance, normal angle, curvature slices
  std::size_t min_clusters;          // K_min
  std::size_t max_clusters;          // K_max is min(max_clusters, m / number_of_neighbors), at least min_clusters
  std::size_t number_of_neighbors;   // k; if m < 3k the stage is skipped: one cluster
  std::size_t max_points;            // m_max: farthest-point subsample beyond this
  std::size_t restarts;              // k-means++ restarts
  unsigned int seed;
  Tensor_reading reading;
  Eigengap_rule rule;
  double distance_sigma_scale;       // sigma of the distance slice, in units of the mean distance
};

struct Spectral_clustering_result
{
  std::vector<std::size_t> labels;         // per input centroid: final group id after the spatial split, 0..number_of_groups-1, numbered in order of first appearance by centroid index
  std::vector<std::size_t> cluster_labels; // per input centroid: the k-means label before the spatial split
  std::size_t K = 1;                       // number of spectral clusters chosen
  std::size_t number_of_groups = 1;        // after the spatial split
  std::vector<double> pooled_eigenvalues;  // the top of the pooled, weighted, normalised spectrum that decided K (descending)
  bool dense_fallback = false;             // Spectra did not converge on some slice, dense solver used
  std::size_t sample_size = 0;             // number of centroids actually clustered (m, or m_max after subsampling)
};

namespace spectral_clustering_helpers {

// Written out so that metric(i, j) and metric(j, i) are bitwise equal: W and L stay exactly
// symmetric, which the symmetric eigensolvers assume.
inline double euclidean_distance(const Vec3& a, const Vec3& b)
{
  const double dx = a.x() - b.x(), dy = a.y() - b.y(), dz = a.z() - b.z();
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// The angle between the lines of two normals: a feature point and its own relevant point
// have opposite normals yet describe the same section.
inline double line_angle(const Vec3& a, const Vec3& b)
{
  double c = std::abs(a.x() * b.x() + a.y() * b.y() + a.z() * b.z());
  c = (std::min)(c, 1.0);
  return std::acos(c);
}

/// copies the strict lower triangle of the square matrix `A` onto its upper triangle, tile by
/// tile so that both sides are read and written in cache-sized blocks.
template <class ConcurrencyTag>
void mirror_lower_triangle(Eigen::MatrixXd& A)
{
  const std::size_t n = std::size_t(A.rows()), tile = 64, tiles = (n + tile - 1) / tile;
  parallel_for<ConcurrencyTag>(tiles, [&](std::size_t jb) { // the tiles of column block jb above the diagonal
    const std::size_t j0 = jb * tile, j1 = (std::min)(n, j0 + tile);
    for(std::size_t i0 = 0; i0 < j1; i0 += tile)
      for(std::size_t j = j0; j < j1; ++j)
        for(std::size_t i = i0, i1 = (std::min)(j, i0 + tile); i < i1; ++i)
          A(Eigen::Index(i), Eigen::Index(j)) = A(Eigen::Index(j), Eigen::Index(i));
  });
}

/// the sum of every column of `A`, each in row order.
template <class ConcurrencyTag>
std::vector<double> column_sums(const Eigen::MatrixXd& A)
{
  std::vector<double> sum(std::size_t(A.cols()), 0.);
  parallel_for<ConcurrencyTag>(sum.size(), [&](std::size_t j) {
    double s = 0;
    for(Eigen::Index i = 0; i < A.rows(); ++i) s += A(i, Eigen::Index(j));
    sum[j] = s;
  });
  return sum;
}

/// builds the normalised affinity L = D^-1/2 W D^-1/2 of one metric over `n` items into `L`,
/// with W = exp(-d^2 / (2 sigma^2)) and sigma the mean of d including the zero diagonal.
/// Returns false, leaving `L` empty, when sigma = 0: then W is constant and L = 11^T / n,
/// whose spectrum is {1, 0, ..., 0}; the trivial pair is dropped for every slice but the
/// first and the null space is degenerate, so such a slice carries no information.
/// The metric is symmetric, bit for bit: d and W are evaluated on the lower triangle and
/// mirrored, and every sum runs over a whole column in row order.
template <class ConcurrencyTag, class Metric>
bool build_normalized_affinity(std::size_t n, const Metric& metric, Eigen::MatrixXd& L, double sigma_scale = 1)
{
  if(n == 0) { L.resize(0, 0); return false; }
  // the same size keeps the buffer: the slices are built in turn into one matrix
  L.resize(Eigen::Index(n), Eigen::Index(n));

  // Columns, not rows: Eigen is column-major.
  parallel_for<ConcurrencyTag>(n, [&](std::size_t j) {
    L(Eigen::Index(j), Eigen::Index(j)) = 0.;
    for(std::size_t i = j + 1; i < n; ++i) L(Eigen::Index(i), Eigen::Index(j)) = metric(i, j);
  });
  mirror_lower_triangle<ConcurrencyTag>(L);
  const std::vector<double> column_sum = column_sums<ConcurrencyTag>(L);

  double total = 0;
  for(std::size_t j = 0; j < n; ++j) total += column_sum[j];
  const double sigma = sigma_scale * total / (double(n) * double(n));
  if(!(sigma > 0) || !std::isfinite(sigma))
  {
    L.resize(0, 0);
    return false;
  }

  const double inv_two_sigma2 = 1. / (2. * sigma * sigma);
  parallel_for<ConcurrencyTag>(n, [&](std::size_t j) {
    for(std::size_t i = j; i < n; ++i)
    {
      double& w = L(Eigen::Index(i), Eigen::Index(j));
      w = std::exp(-w * w * inv_two_sigma2);
    }
  });
  mirror_lower_triangle<ConcurrencyTag>(L);
  const std::vector<double> degree = column_sums<ConcurrencyTag>(L); // by symmetry, the row sums

  std::vector<double> scale(n);
  for(std::size_t i = 0; i < n; ++i) scale[i] = 1. / std::sqrt(degree[i]);

  parallel_for<ConcurrencyTag>(n, [&](std::size_t j) {
    for(std::size_t i = 0; i < n; ++i)
      L(Eigen::Index(i), Eigen::Index(j)) *= scale[i] * scale[j];
  });
  return true;
}

/// the `p` largest eigenpairs of the symmetric matrix `A` by a dense decomposition,
/// eigenvalues in descending order.
inline void dense_top_eigenpairs(const Eigen::MatrixXd& A, std::size_t p,
                                 Eigen::VectorXd& values, Eigen::MatrixXd& vectors)
{
  const Eigen::Index n = A.rows();
  const Eigen::Index q = (std::min)(Eigen::Index(p), n);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(A);
  values.resize(q);
  vectors.resize(n, q);
  for(Eigen::Index c = 0; c < q; ++c)
  {
    values[c] = solver.eigenvalues()[n - 1 - c];
    vectors.col(c) = solver.eigenvectors().col(n - 1 - c);
  }
}

/// the `p` largest eigenpairs of a symmetric operator by Spectra's Lanczos solver,
/// eigenvalues in descending order. Returns false if it did not converge.
template <class Operator>
bool spectra_top_eigenpairs(Operator& op, std::size_t n, std::size_t p,
                            Eigen::VectorXd& values, Eigen::MatrixXd& vectors)
{
  if(p == 0 || p >= n) return false;
  const std::size_t ncv = (std::min)(n, (std::max)(2 * p + 1, std::size_t(20)));
  try
  {
    Spectra::SymEigsSolver<Operator> eigs(op, Eigen::Index(p), Eigen::Index(ncv));
    eigs.init(); // fixed internal seed: deterministic
    eigs.compute(Spectra::SortRule::LargestAlge, 1000, 1e-10);
    if(eigs.info() != Spectra::CompInfo::Successful) return false;
    values = eigs.eigenvalues();
    vectors = eigs.eigenvectors();
  }
  catch(const std::exception&)
  {
    return false;
  }
  return values.size() == Eigen::Index(p) && vectors.cols() == Eigen::Index(p);
}

/// y = L x for an exactly symmetric dense `L`: entry i is the dot product of column i with x,
/// so that the columns are read in storage order and split between the threads; the result
/// does not depend on how they are split.
template <class ConcurrencyTag>
class Symmetric_product
{
public:
  using Scalar = double;

  explicit Symmetric_product(const Eigen::MatrixXd& L) : m_L(L) {}
  Symmetric_product(Eigen::MatrixXd&&) = delete; // it keeps a reference

  Eigen::Index rows() const { return m_L.rows(); }
  Eigen::Index cols() const { return m_L.cols(); }

  void perform_op(const double* x_in, double* y_out) const
  {
    const Eigen::Index n = m_L.rows(), block = 64;
    const Eigen::Map<const Eigen::VectorXd> x(x_in, n);
    parallel_for<ConcurrencyTag>(std::size_t((n + block - 1) / block), [&](std::size_t b) {
      const Eigen::Index first = Eigen::Index(b) * block, last = (std::min)(n, first + block);
      for(Eigen::Index i = first; i < last; ++i) y_out[i] = m_L.col(i).dot(x);
    });
  }

private:
  const Eigen::MatrixXd& m_L;
};

/// the `p` largest eigenpairs of the exactly symmetric matrix `L`, descending: Spectra, then
/// the dense solver as a fallback. Returns true if the fallback was needed.
template <class ConcurrencyTag>
bool top_eigenpairs(const Eigen::MatrixXd& L, std::size_t p, Eigen::VectorXd& values, Eigen::MatrixXd& vectors)
{
  Symmetric_product<ConcurrencyTag> op(L);
  if(spectra_top_eigenpairs(op, std::size_t(L.rows()), p, values, vectors)) return false;
  dense_top_eigenpairs(L, p, values, vectors);
  return true;
}

/// y = sum_t omega_t^2 L^t (L^t x): the Gram matrix of the mode-1 unfolding
/// [omega_1 L^1, omega_2 L^2, omega_3 L^3], never formed.
class Mode1_gram_operator
{
public:
  using Scalar = double;

  Mode1_gram_operator(const std::vector<const Eigen::MatrixXd*>& slices,
                      const std::vector<double>& weights)
    : m_slices(slices), m_weights(weights), m_n(slices.empty() ? 0 : slices.front()->rows()),
      m_tmp(m_n)
  {}

  Eigen::Index rows() const { return m_n; }
  Eigen::Index cols() const { return m_n; }

  void perform_op(const double* x_in, double* y_out) const
  {
    Eigen::Map<const Eigen::VectorXd> x(x_in, m_n);
    Eigen::Map<Eigen::VectorXd> y(y_out, m_n);
    y.setZero();
    for(std::size_t t = 0; t < m_slices.size(); ++t)
    {
      m_tmp.noalias() = *m_slices[t] * x;
      y.noalias() += (m_weights[t] * m_weights[t]) * (*m_slices[t] * m_tmp);
    }
  }

  Eigen::MatrixXd dense() const
  {
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(m_n, m_n);
    for(std::size_t t = 0; t < m_slices.size(); ++t)
      S.noalias() += (m_weights[t] * m_weights[t]) * (*m_slices[t] * *m_slices[t]);
    return S;
  }

private:
  std::vector<const Eigen::MatrixXd*> m_slices;
  std::vector<double> m_weights;
  Eigen::Index m_n;
  mutable Eigen::VectorXd m_tmp;
};

/// K from the pooled spectrum, with b_i = l_i - l_{i+1}, 1-based: `l` holds its `l.size()`
/// largest values (descending) out of `total`, and each value not in `l` lies between `floor`
/// and l.back(). Returns 0 when it cannot tell that those values leave K unchanged, or when K
/// would reach past `l`: the rule then needs more of the spectrum.
inline std::size_t choose_number_of_clusters(const std::vector<double>& l, std::size_t total, double floor,
                                             std::size_t K_min, std::size_t K_max, Eigengap_rule rule)
{
  if(total < 2) return 1;
  const std::size_t known = l.size(); // b_i is known for i < known
  K_max = (std::min)(K_max, total - 1);
  K_min = (std::max)(std::size_t(1), (std::min)(K_min, K_max));
  auto b = [&](std::size_t i) { return l[i - 1] - l[i]; };

  if(rule == Eigengap_rule::Largest_gap)
  {
    if(K_min >= known) return 0;
    std::size_t best = K_min;
    for(std::size_t i = K_min + 1; i <= K_max && i < known; ++i)
      if(b(i) > b(best)) best = i; // ties: the smallest K
    // a gap past the known values is at most l.back() - floor
    if(K_max >= known && !(b(best) > l.back() - floor)) return 0;
    return best;
  }

  // The paper: the first i where c_i = |b_i - b_{i+1}| is a local maximum. c_1 follows the
  // huge trivial gap, so only interior maxima count; a sequence without one decreases from
  // c_1, whose index is then clamped to K_min.
  const std::size_t nc = total - 2; // c_1 .. c_nc
  auto c = [&](std::size_t i) { return std::abs(b(i) - b(i + 1)); };
  std::size_t K = 1;
  for(std::size_t i = 2; i + 1 <= nc; ++i)
  {
    if(i + 2 >= known) return 0; // c_{i+1} needs l_{i+3}, l[i + 2] in 0-based storage
    if(c(i) > c(i - 1) && c(i) >= c(i + 1)) { K = i; break; }
  }
  K = (std::min)((std::max)(K, K_min), K_max);
  // the eigenvectors of the K top values are chosen: they must be known
  return K < known ? K : 0;
}

/// K from the whole pooled spectrum `l` (descending).
inline std::size_t choose_number_of_clusters(const std::vector<double>& l, std::size_t K_min,
                                             std::size_t K_max, Eigengap_rule rule)
{
  return choose_number_of_clusters(l, l.size(), 0., K_min, K_max, rule);
}

// A uniform double in [0, 1) from the 53 high bits: std::uniform_real_distribution is
// implementation-defined, and results must not depend on the standard library.
inline double uniform_01(std::mt19937_64& rng)
{
  return double(rng() >> 11) * (1.0 / 9007199254740992.0);
}

/// the rows of a matrix (n x d) as points of k-means, stored row-major: the distance loops
/// run over rows.
class Kmeans_points
{
public:
  explicit Kmeans_points(const Eigen::MatrixXd& Y)
    : m_n(std::size_t(Y.rows())), m_d(std::size_t(Y.cols())), m_y(m_n * m_d)
  {
    for(std::size_t i = 0; i < m_n; ++i)
      for(std::size_t a = 0; a < m_d; ++a) m_y[i * m_d + a] = Y(Eigen::Index(i), Eigen::Index(a));
  }

  std::size_t size() const { return m_n; }
  std::size_t dimension() const { return m_d; }
  const double* row(std::size_t i) const { return &m_y[i * m_d]; }

  double squared_distance(const double* p, const double* q) const
  {
    double s = 0;
    for(std::size_t a = 0; a < m_d; ++a) { const double t = p[a] - q[a]; s += t * t; }
    return s;
  }

  /// k-means++: the first centre uniformly, each next one with probability proportional to
  /// the squared distance to the nearest centre so far. `centres` holds K rows.
  void seed_centres(std::size_t K, std::mt19937_64& rng, std::vector<double>& centres) const
  {
    const std::size_t n = m_n, d = m_d;
    std::vector<bool> chosen(n, false);
    std::vector<double> d2(n);
    const std::size_t first = (std::min)(std::size_t(uniform_01(rng) * double(n)), n - 1);
    chosen[first] = true;
    std::copy(row(first), row(first) + d, centres.begin());
    for(std::size_t i = 0; i < n; ++i) d2[i] = squared_distance(row(i), &centres[0]);
    for(std::size_t c = 1; c < K; ++c)
    {
      const std::size_t pick = pick_by_squared_distance(d2, chosen, rng);
      chosen[pick] = true;
      std::copy(row(pick), row(pick) + d, centres.begin() + c * d);
      for(std::size_t i = 0; i < n; ++i)
        d2[i] = (std::min)(d2[i], squared_distance(row(i), &centres[c * d]));
    }
  }

  /// the label of every point: its nearest centre (ties: the first).
  template <class ConcurrencyTag>
  void assign(const std::vector<double>& centres, std::size_t K, std::vector<std::size_t>& labels) const
  {
    parallel_for<ConcurrencyTag>(m_n, [&](std::size_t i) {
      std::size_t best = 0;
      double best_d = squared_distance(row(i), &centres[0]);
      for(std::size_t c = 1; c < K; ++c)
      {
        const double dc = squared_distance(row(i), &centres[c * m_d]);
        if(dc < best_d) { best_d = dc; best = c; }
      }
      labels[i] = best;
    });
  }

  /// the centres as the means of their points; `count` receives the sizes.
  void update_centres(const std::vector<std::size_t>& labels, std::vector<double>& centres,
                      std::vector<std::size_t>& count) const
  {
    std::fill(centres.begin(), centres.end(), 0.);
    std::fill(count.begin(), count.end(), 0);
    for(std::size_t i = 0; i < m_n; ++i)
    {
      ++count[labels[i]];
      for(std::size_t a = 0; a < m_d; ++a) centres[labels[i] * m_d + a] += m_y[i * m_d + a];
    }
    for(std::size_t c = 0; c < count.size(); ++c)
      if(count[c] > 0)
        for(std::size_t a = 0; a < m_d; ++a) centres[c * m_d + a] /= double(count[c]);
  }

  /// reseeds each empty cluster with the point farthest from its centre, taken from a
  /// cluster that keeps at least one point.
  void reseed_empty_clusters(std::vector<std::size_t>& labels, std::vector<double>& centres,
                             std::vector<std::size_t>& count) const
  {
    for(std::size_t c = 0; c < count.size(); ++c)
    {
      if(count[c] > 0) continue;
      std::size_t far = m_n;
      double far_d = -1;
      for(std::size_t i = 0; i < m_n; ++i)
      {
        if(count[labels[i]] < 2) continue;
        const double di = squared_distance(row(i), &centres[labels[i] * m_d]);
        if(di > far_d) { far_d = di; far = i; }
      }
      if(far == m_n) break;
      labels[far] = c;
      update_centres(labels, centres, count);
    }
  }

  double inertia(const std::vector<std::size_t>& labels, const std::vector<double>& centres) const
  {
    double sum = 0;
    for(std::size_t i = 0; i < m_n; ++i) sum += squared_distance(row(i), &centres[labels[i] * m_d]);
    return sum;
  }

private:
  // a point drawn with probability proportional to d2; when every point sits on a centre,
  // the first point not chosen yet
  std::size_t pick_by_squared_distance(const std::vector<double>& d2, const std::vector<bool>& chosen,
                                       std::mt19937_64& rng) const
  {
    double total = 0;
    for(std::size_t i = 0; i < m_n; ++i) total += d2[i];
    std::size_t pick = m_n;
    if(total > 0)
    {
      const double target = uniform_01(rng) * total;
      double cumulative = 0;
      std::size_t last_positive = m_n;
      for(std::size_t i = 0; i < m_n; ++i)
      {
        if(d2[i] <= 0) continue;
        last_positive = i;
        cumulative += d2[i];
        if(cumulative > target) { pick = i; break; }
      }
      if(pick == m_n) pick = last_positive;
    }
    else
      for(std::size_t i = 0; i < m_n; ++i) if(!chosen[i]) { pick = i; break; }
    return pick;
  }

  std::size_t m_n, m_d;
  std::vector<double> m_y;
};

/// k-means on the rows of `Y` (n x d): k-means++ seeding with std::mt19937_64(seed + r) for
/// r < restarts, at most `max_iterations` Lloyd iterations, the lowest inertia kept (ties: the
/// first restart). An empty cluster takes the point farthest from its centre.
template <class ConcurrencyTag>
std::vector<std::size_t> kmeans(const Eigen::MatrixXd& Y, std::size_t K, std::size_t restarts,
                                unsigned int seed, std::size_t max_iterations = 300)
{
  const std::size_t n = std::size_t(Y.rows());
  std::vector<std::size_t> best_labels(n, 0);
  if(n == 0 || K <= 1) return best_labels;
  K = (std::min)(K, n);
  const Kmeans_points points(Y);

  double best_inertia = (std::numeric_limits<double>::infinity)();
  std::vector<double> centres(K * points.dimension());
  std::vector<std::size_t> labels(n), new_labels(n), count(K);
  for(std::size_t r = 0; r < (std::max)(restarts, std::size_t(1)); ++r)
  {
    std::mt19937_64 rng(std::uint64_t(seed) + std::uint64_t(r));
    points.seed_centres(K, rng, centres);
    points.assign<ConcurrencyTag>(centres, K, labels);
    for(std::size_t it = 0; it < max_iterations; ++it)
    {
      points.update_centres(labels, centres, count);
      points.reseed_empty_clusters(labels, centres, count);
      points.assign<ConcurrencyTag>(centres, K, new_labels);
      if(new_labels == labels) break;
      labels.swap(new_labels);
    }
    const double inertia = points.inertia(labels, centres);
    if(inertia < best_inertia)
    {
      best_inertia = inertia;
      best_labels = labels;
    }
  }
  return best_labels;
}

/// renumbers `labels` in place in order of first appearance; returns the number of labels.
inline std::size_t renumber_by_first_appearance(std::vector<std::size_t>& labels)
{
  std::vector<std::pair<std::size_t, std::size_t>> seen; // (old, new), sorted by old
  std::size_t next = 0;
  for(std::size_t& l : labels)
  {
    auto it = std::lower_bound(seen.begin(), seen.end(), std::make_pair(l, std::size_t(0)));
    if(it != seen.end() && it->first == l) { l = it->second; continue; }
    seen.insert(it, std::make_pair(l, next));
    l = next++;
  }
  return next;
}

/// indices of `count` centroids by farthest-point sampling from the centroid nearest the
/// mean (ties: the lower index), in increasing index order.
template <class ConcurrencyTag>
std::vector<std::size_t> farthest_point_sample(const std::vector<Vec3>& positions, std::size_t count)
{
  const std::size_t m = positions.size();
  std::vector<std::size_t> sample;
  if(m == 0 || count == 0) return sample;
  if(count >= m)
  {
    for(std::size_t i = 0; i < m; ++i) sample.push_back(i);
    return sample;
  }

  Vec3 mean = Vec3::Zero();
  for(const Vec3& p : positions) mean += p;
  mean /= double(m);
  std::size_t start = 0;
  double start_d = (std::numeric_limits<double>::infinity)();
  for(std::size_t i = 0; i < m; ++i)
  {
    const double di = (positions[i] - mean).squaredNorm();
    if(di < start_d) { start_d = di; start = i; }
  }

  // Blocks keep the parallel overhead low; each block reports its own farthest point, and
  // the blocks are reduced in order, so ties go to the lower index whatever the tag.
  const std::size_t block = 4096;
  const std::size_t number_of_blocks = (m + block - 1) / block;
  std::vector<double> min_d2(m, (std::numeric_limits<double>::infinity)());
  std::vector<std::pair<double, std::size_t>> block_best(number_of_blocks);
  std::vector<bool> taken(m, false);
  std::size_t current = start;
  for(std::size_t s = 0; s < count; ++s)
  {
    sample.push_back(current);
    taken[current] = true;
    if(s + 1 == count) break;
    const Vec3 c = positions[current];
    parallel_for<ConcurrencyTag>(number_of_blocks, [&](std::size_t b) {
      std::pair<double, std::size_t> best(-1., m);
      const std::size_t end = (std::min)(m, (b + 1) * block);
      for(std::size_t i = b * block; i < end; ++i)
      {
        const double di = (positions[i] - c).squaredNorm();
        if(di < min_d2[i]) min_d2[i] = di;
        if(!taken[i] && min_d2[i] > best.first) best = std::make_pair(min_d2[i], i);
      }
      block_best[b] = best;
    });
    std::pair<double, std::size_t> best(-1., m);
    for(const auto& bb : block_best)
      if(bb.second < m && bb.first > best.first) best = bb;
    current = best.second;
  }
  std::sort(sample.begin(), sample.end());
  return sample;
}

/// splits every cluster of `cluster_labels` into the connected components of the graph
/// |c_i - c_j| <= max(3 x (median nearest-neighbour distance), min(r_i, r_j)), numbered by
/// first appearance. The local radii r (empty: none) keep the centroids of one tube together when
/// they are sparse along it: two parts are separate when farther apart than their radius.
template <class ConcurrencyTag>
std::vector<std::size_t> split_clusters_spatially(const std::vector<Vec3>& positions,
                                                  const std::vector<std::size_t>& cluster_labels,
                                                  std::size_t& number_of_groups,
                                                  const std::vector<double>& radii = std::vector<double>())
{
  const std::size_t m = positions.size();
  std::vector<std::size_t> labels(m, 0);
  number_of_groups = 0;
  if(m == 0) return labels;
  if(m == 1) { number_of_groups = 1; return labels; }

  const Position_search search(positions);

  std::vector<double> nearest_distance(m);
  parallel_for<ConcurrencyTag>(m, [&](std::size_t i) {
    std::vector<std::size_t> nn;
    search.k_nearest_of(i, 1, nn);
    nearest_distance[i] = nn.empty() ? 0. : euclidean_distance(positions[i], positions[nn[0]]);
  });
  std::vector<double> sorted = nearest_distance;
  std::sort(sorted.begin(), sorted.end());
  const double median = (m % 2 == 1) ? sorted[m / 2] : 0.5 * (sorted[m / 2 - 1] + sorted[m / 2]);
  const double radius = group_link_factor * median;

  // The partition does not depend on the order of the unions, and the numbering by first
  // appearance not on the representatives.
  Disjoint_sets sets(m);
  std::vector<std::size_t> in_range;
  for(std::size_t i = 0; i < m; ++i)
  {
    const double reach = radii.empty() ? radius : (std::max)(radius, radii[i]);
    search.within_radius(positions[i], reach, in_range);
    for(std::size_t j : in_range)
    {
      if(j <= i || cluster_labels[j] != cluster_labels[i]) continue;
      if(!radii.empty() && euclidean_distance(positions[i], positions[j]) > (std::max)(radius, (std::min)(radii[i], radii[j])))
        continue;
      sets.unite(i, j);
    }
  }
  for(std::size_t i = 0; i < m; ++i) labels[i] = sets.find(i);

  number_of_groups = renumber_by_first_appearance(labels);
  return labels;
}

/// clamps `values` to median +- 3 robust standard deviations (1.4826 MAD). Jet-fitted
/// curvature has heavy tails: without this, a few extreme centroids are almost disconnected
/// in the curvature slice, each brings an eigenvalue near 1, and K counts outliers.
inline void winsorize(std::vector<double>& values)
{
  if(values.size() < 3) return;
  std::vector<double> sorted = values;
  std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
  const double median = sorted[sorted.size() / 2];
  for(double& v : sorted) v = std::abs(v - median);
  std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
  const double spread = 3 * 1.4826 * sorted[sorted.size() / 2];
  for(double& v : values) v = (std::min)(median + spread, (std::max)(median - spread, v));
}

// The centroids that are clustered (all of them, or a farthest-point sample) and what the
// three slices measure: positions, normal lines and winsorized curvatures.
struct Clustered_centroids
{
  std::vector<std::size_t> sample;   // indices of the clustered centroids, increasing
  std::vector<Vec3> positions, normals;
  std::vector<double> curvatures;

  std::size_t size() const { return sample.size(); }
};

template <class ConcurrencyTag>
Clustered_centroids select_centroids(const std::vector<Vec3>& positions, const std::vector<Vec3>& normals,
                                     const std::vector<double>& curvatures, std::size_t max_points)
{
  Clustered_centroids set;
  const std::size_t m = positions.size();
  if(m > max_points)
    set.sample = farthest_point_sample<ConcurrencyTag>(positions, max_points);
  else
    for(std::size_t i = 0; i < m; ++i) set.sample.push_back(i);
  for(std::size_t i : set.sample)
  {
    set.positions.push_back(positions[i]);
    set.normals.push_back(normals[i]);
    set.curvatures.push_back(curvatures[i]);
  }
  winsorize(set.curvatures);
  return set;
}

// Slice t of the affinity tensor, normalised (false: it carries no information).
template <class ConcurrencyTag>
bool build_slice(const Clustered_centroids& set, int t, double distance_sigma_scale, Eigen::MatrixXd& L)
{
  const std::size_t s = set.size();
  if(t == 0)
    return build_normalized_affinity<ConcurrencyTag>(s, [&](std::size_t i, std::size_t j) {
      return euclidean_distance(set.positions[i], set.positions[j]); }, L, distance_sigma_scale);
  if(t == 1)
    return build_normalized_affinity<ConcurrencyTag>(s, [&](std::size_t i, std::size_t j) {
      return line_angle(set.normals[i], set.normals[j]); }, L);
  return build_normalized_affinity<ConcurrencyTag>(s, [&](std::size_t i, std::size_t j) {
    return std::abs(set.curvatures[i] - set.curvatures[j]); }, L);
}

// The spectral space: eigenvectors of the slices, and the (slice, column) of each chosen one.
struct Spectral_space
{
  std::vector<Eigen::MatrixXd> vectors = std::vector<Eigen::MatrixXd>(3);
  std::vector<std::pair<int, Eigen::Index>> chosen;
};

// Each frontal slice decomposed on its own; the spectra pooled, weighted and normalised. The
// slices are built and decomposed in turn, each with every core, in one matrix: a third of
// the memory of three slices at once, and no core waits for the slowest slice.
//
// The eigengap rules read the pooled spectrum from its top, and K is usually a few clusters:
// each slice first gives its `first_eigenpairs_per_slice` top pairs, and all K_max + 1 only
// when the rule needs values below those (choose_number_of_clusters() returns 0). The pooled
// spectrum is known down to the largest of the slices' smallest computed values, since no
// unknown value of a slice exceeds its smallest computed one. No unknown value is negative in
// the slices of positions and curvatures: the Gaussian of a Euclidean distance is a positive
// definite kernel, so W and L have no negative eigenvalue. The angles between normal lines are
// not Euclidean; there, every unknown eigenvalue is bounded by the square root of |L|_F^2
// minus the squares of the computed ones. Lanczos needs far fewer products of the matrix for a
// few pairs: on the 3000 centroids of a tree of 80 000 points, all pairs take 64, 224 and 106
// products, and the whole clustering takes 0.41 s with two cores instead of 0.76 s.
template <class ConcurrencyTag>
void read_slices(const Clustered_centroids& set, const Spectral_clustering_settings& settings,
                 std::size_t K_min, std::size_t K_max, Spectral_clustering_result& result, Spectral_space& space)
{
  const std::size_t p = K_max + 1;
  struct Pooled { double value; int slice; Eigen::Index index; };
  std::vector<Pooled> pooled;
  std::vector<double> spectrum;
  Eigen::MatrixXd L;
  for(std::size_t q = (std::min)(p, first_eigenpairs_per_slice);; q = p)
  {
    pooled.clear();
    std::size_t total = 0;
    bool fallback = false;
    // no unknown value is above threshold or below floor
    double threshold = -(std::numeric_limits<double>::infinity)(), floor = -eigenvalue_margin;
    for(int t = 0; t < 3; ++t)
    {
      if(!(settings.weights[t] > 0)) continue;
      if(!build_slice<ConcurrencyTag>(set, t, settings.distance_sigma_scale, L)) continue;
      Eigen::VectorXd values;
      if(top_eigenpairs<ConcurrencyTag>(L, q, values, space.vectors[t])) fallback = true;
      const double w = settings.weights[t];
      const double first = values[0];
      // Slices 2 and 3 lose their trivial pair: it duplicates slice 1's trivial direction.
      for(Eigen::Index i = (t == 0 ? 0 : 1); i < values.size(); ++i)
        pooled.push_back(Pooled{w * values[i] / first, t, i});
      total += (t == 0 ? p : p - 1);
      threshold = (std::max)(threshold, w * values[values.size() - 1] / first);
      if(t == 1 && q < p)
      {
        // the computed eigenvalues are within the solver's tolerance: a margin on |L|_F^2
        const double rest = (1 + frobenius_margin) * L.squaredNorm() - values.squaredNorm();
        floor = (std::min)(floor, -w * std::sqrt((std::max)(rest, 0.)) / first);
      }
    }
    std::sort(pooled.begin(), pooled.end(), [](const Pooled& a, const Pooled& b) {
      if(a.value != b.value) return a.value > b.value;
      if(a.slice != b.slice) return a.slice < b.slice;
      return a.index < b.index;
    });
    // Known: the values down to the largest of the smallest computed values of the slices.
    spectrum.clear();
    for(const Pooled& e : pooled)
      if(q == p || e.value >= threshold) spectrum.push_back(e.value);
    result.dense_fallback = fallback;
    if(spectrum.empty()) { result.K = 1; if(q == p) break; continue; }
    result.K = choose_number_of_clusters(spectrum, total, floor, K_min, K_max, settings.rule);
    if(result.K > 0 || q == p) break;
  }
  result.pooled_eigenvalues = spectrum;
  for(std::size_t c = 0; c < result.K && c < pooled.size(); ++c)
    space.chosen.push_back(std::make_pair(pooled[c].slice, pooled[c].index));
}

// Mode-1 unfolding: its left singular vectors are the eigenvectors of
// S = sum_t omega_t^2 (L^t)^2, so every informative slice is kept at once.
template <class ConcurrencyTag>
void read_mode1_unfolding(const Clustered_centroids& set, const Spectral_clustering_settings& settings,
                          std::size_t K_min, std::size_t K_max, Spectral_clustering_result& result,
                          Spectral_space& space)
{
  const std::size_t p = K_max + 1;
  std::vector<Eigen::MatrixXd> slices(3);
  std::vector<const Eigen::MatrixXd*> used;
  std::vector<double> used_weights;
  for(int t = 0; t < 3; ++t)
  {
    const double w = settings.weights[t];
    if(!(w > 0)) continue;
    if(!build_slice<ConcurrencyTag>(set, t, settings.distance_sigma_scale, slices[t])) continue;
    used.push_back(&slices[t]);
    used_weights.push_back(w);
  }
  if(used.empty()) return;
  Mode1_gram_operator op(used, used_weights);
  Eigen::VectorXd values;
  if(!spectra_top_eigenpairs(op, set.size(), p, values, space.vectors[0]))
  {
    result.dense_fallback = true;
    dense_top_eigenpairs(op.dense(), p, values, space.vectors[0]);
  }
  // singular values of the unfolding, normalised by the first
  const double first = std::sqrt((std::max)(values[0], 0.));
  for(Eigen::Index i = 0; i < values.size(); ++i)
    result.pooled_eigenvalues.push_back(first > 0 ? std::sqrt((std::max)(values[i], 0.)) / first : 0.);
  result.K = choose_number_of_clusters(result.pooled_eigenvalues, K_min, K_max, settings.rule);
  for(std::size_t c = 0; c < result.K && Eigen::Index(c) < values.size(); ++c)
    space.chosen.push_back(std::make_pair(0, Eigen::Index(c)));
}

// k-means in the spectral space: the chosen eigenvectors as columns, neither scaled nor
// normalised. One cluster when fewer than K columns were found.
template <class ConcurrencyTag>
std::vector<std::size_t> cluster_spectral_space(const Spectral_space& space, std::size_t s,
                                                const Spectral_clustering_settings& settings,
                                                Spectral_clustering_result& result)
{
  if(result.K <= 1 || space.chosen.size() != result.K)
  {
    result.K = 1;
    return std::vector<std::size_t>(s, 0);
  }
  Eigen::MatrixXd V(Eigen::Index(s), Eigen::Index(result.K));
  for(std::size_t c = 0; c < space.chosen.size(); ++c)
    V.col(Eigen::Index(c)) = space.vectors[space.chosen[c].first].col(space.chosen[c].second);
  return kmeans<ConcurrencyTag>(V, result.K, settings.restarts, settings.seed);
}

// the labels of all centroids from those of the sample: each takes that of its nearest
// sample point, and the sample keeps its own
template <class ConcurrencyTag>
std::vector<std::size_t> labels_from_sample(const std::vector<Vec3>& positions, const Clustered_centroids& set,
                                            const std::vector<std::size_t>& sample_labels)
{
  if(set.size() == positions.size()) return sample_labels;
  std::vector<std::size_t> labels(positions.size());
  const Position_search search(set.positions);
  parallel_for<ConcurrencyTag>(positions.size(), [&](std::size_t i) {
    labels[i] = sample_labels[search.nearest(positions[i])];
  });
  for(std::size_t a = 0; a < set.size(); ++a) labels[set.sample[a]] = sample_labels[a];
  return labels;
}

} // namespace spectral_clustering_helpers

/// clusters the centroids (positions, normals and mean curvatures of their feature points)
/// by the tensor spectral clustering of Section 5.1, then splits every cluster into
/// spatially connected groups.
template <class ConcurrencyTag>
Spectral_clustering_result cluster_centroids_spectrally(const std::vector<Vec3>& positions,
                                                        const std::vector<Vec3>& normals,
                                                        const std::vector<double>& curvatures,
                                                        const Spectral_clustering_settings& settings,
                                                        const std::vector<double>& radii = std::vector<double>())
{
  namespace h = spectral_clustering_helpers;
  CGAL_precondition(normals.size() == positions.size());
  CGAL_precondition(curvatures.size() == positions.size());

  Spectral_clustering_result result;
  const std::size_t m = positions.size();
  if(m == 0)
  {
    result.K = 0;
    result.number_of_groups = 0;
    return result;
  }

  const std::size_t k = (std::max)(settings.number_of_neighbors, std::size_t(1));
  result.cluster_labels.assign(m, 0);
  result.K = 1;

  if(m >= 3 * k)
  {
    const h::Clustered_centroids set =
      h::select_centroids<ConcurrencyTag>(positions, normals, curvatures, (std::max)(settings.max_points, 3 * k));
    const std::size_t s = set.size();
    result.sample_size = s;

    // p = K_max + 1 eigenpairs, and p < s as Lanczos needs.
    std::size_t K_max = (std::min)(settings.max_clusters, s / k);
    K_max = (std::max)(K_max, settings.min_clusters);
    K_max = (std::max)(std::size_t(1), (std::min)(K_max, s - 2));
    const std::size_t K_min = (std::max)(std::size_t(1), (std::min)(settings.min_clusters, K_max));

    h::Spectral_space space;
    if(settings.reading == Tensor_reading::Slices)
      h::read_slices<ConcurrencyTag>(set, settings, K_min, K_max, result, space);
    else
      h::read_mode1_unfolding<ConcurrencyTag>(set, settings, K_min, K_max, result, space);
    const std::vector<std::size_t> sample_labels = h::cluster_spectral_space<ConcurrencyTag>(space, s, settings, result);
    result.cluster_labels = h::labels_from_sample<ConcurrencyTag>(positions, set, sample_labels);
    h::renumber_by_first_appearance(result.cluster_labels);
  }

  result.labels = h::split_clusters_spatially<ConcurrencyTag>(positions, result.cluster_labels,
                                                              result.number_of_groups, radii);
  return result;
}

} // namespace internal
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_INTERNAL_TENSOR_SPECTRAL_CLUSTERING_H
