// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

// Unit tests of the two clustering stages of Section 5: tensor spectral clustering (5.1)
// and region growing (5.2).

#include <CGAL/Point_set_skeletonization/internal/tensor_spectral_clustering.h>
#include <CGAL/Point_set_skeletonization/internal/region_growing_clustering.h>

#include <CGAL/Random.h>
#include <CGAL/tags.h>

#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <Spectra/MatOp/DenseSymMatProd.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <set>
#include <sstream>
#include <vector>

namespace PSS = CGAL::Point_set_skeletonization;
namespace I = CGAL::Point_set_skeletonization::internal;
using I::Vec3;

namespace {

const double pi = 3.14159265358979323846;

double gaussian(CGAL::Random& rng)
{
  // Box-Muller on CGAL::Random, which is the same on every platform.
  const double u = 1.0 - rng.get_double(0, 1), v = rng.get_double(0, 1);
  return std::sqrt(-2. * std::log(u)) * std::cos(2. * pi * v);
}

// The draws are sequenced one by one: the evaluation order of constructor arguments is
// unspecified, and the data must be the same with every compiler.
Vec3 gaussian_vector(CGAL::Random& rng)
{
  const double x = gaussian(rng), y = gaussian(rng), z = gaussian(rng);
  return Vec3(x, y, z);
}

Vec3 uniform_vector(CGAL::Random& rng, const Vec3& lo, const Vec3& hi)
{
  const double x = rng.get_double(lo.x(), hi.x());
  const double y = rng.get_double(lo.y(), hi.y());
  const double z = rng.get_double(lo.z(), hi.z());
  return Vec3(x, y, z);
}

Vec3 random_unit(CGAL::Random& rng)
{
  return gaussian_vector(rng).normalized();
}

Vec3 random_in_ball(CGAL::Random& rng)
{
  for(;;)
  {
    const Vec3 v = uniform_vector(rng, Vec3(-1, -1, -1), Vec3(1, 1, 1));
    if(v.squaredNorm() <= 1) return v;
  }
}

// A labelled set of centroids for the spectral tests.
struct Cloud
{
  std::vector<Vec3> positions, normals;
  std::vector<double> curvatures;
  std::vector<std::size_t> truth;
};

// Three blobs on an equilateral triangle of side `separation` (in units of the blob's
// standard deviation, or radius for uniform balls), with random normals, so that the normal
// slice is pure noise, and a constant curvature. (A random curvature is not neutral: sigma_3
// adapts to its spread, so any non-constant H gives a slice whose second normalised
// eigenvalue is about 0.5, which competes with the distance slice.)
Cloud three_blobs(std::size_t per_blob, double separation, bool uniform_balls, unsigned int seed)
{
  CGAL::Random rng(seed);
  Cloud c;
  const Vec3 centres[3] = {Vec3(0, 0, 0), Vec3(separation, 0, 0),
                           Vec3(0.5 * separation, 0.5 * std::sqrt(3.) * separation, 0)};
  for(std::size_t b = 0; b < 3; ++b)
    for(std::size_t i = 0; i < per_blob; ++i)
    {
      const Vec3 offset = uniform_balls ? random_in_ball(rng)
                                        : gaussian_vector(rng);
      c.positions.push_back(centres[b] + offset);
      c.normals.push_back(random_unit(rng));
      c.curvatures.push_back(-0.5);
      c.truth.push_back(b);
    }
  return c;
}

// A Y of three arms of length 10 at 120 degrees in the xy plane, 250 jittered centroids
// each, normals perpendicular to the arm, constant mean curvature.
Cloud y_shape(unsigned int seed)
{
  CGAL::Random rng(seed);
  Cloud c;
  const std::size_t per_arm = 250;
  const double length = 10, jitter = 0.1;
  for(std::size_t a = 0; a < 3; ++a)
  {
    const double angle = 2. * pi * double(a) / 3.;
    const Vec3 dir(std::cos(angle), std::sin(angle), 0);
    const Vec3 u = Vec3(0, 0, 1), v = dir.cross(u);
    for(std::size_t i = 0; i < per_arm; ++i)
    {
      const double t = length * (double(i) + 0.5) / double(per_arm);
      const Vec3 noise = jitter * gaussian_vector(rng);
      c.positions.push_back(t * dir + noise);
      const double phi = rng.get_double(0, 2. * pi);
      c.normals.push_back(std::cos(phi) * u + std::sin(phi) * v);
      c.curvatures.push_back(-1.);
      c.truth.push_back(a);
    }
  }
  return c;
}

// For each found label, the fraction of its points that come from its majority class;
// returns the smallest such fraction, and the majority class of every label.
double worst_purity(const std::vector<std::size_t>& labels, const std::vector<std::size_t>& truth,
                    std::map<std::size_t, std::size_t>* majority = nullptr)
{
  std::map<std::size_t, std::map<std::size_t, std::size_t>> table;
  for(std::size_t i = 0; i < labels.size(); ++i) ++table[labels[i]][truth[i]];
  double worst = 1;
  for(const auto& row : table)
  {
    std::size_t total = 0, best = 0, best_class = 0;
    for(const auto& cell : row.second)
    {
      total += cell.second;
      if(cell.second > best) { best = cell.second; best_class = cell.first; }
    }
    worst = (std::min)(worst, double(best) / double(total));
    if(majority) (*majority)[row.first] = best_class;
  }
  return worst;
}

std::size_t number_of_distinct(const std::vector<std::size_t>& v)
{
  return std::set<std::size_t>(v.begin(), v.end()).size();
}

I::Spectral_clustering_result cluster(const Cloud& c, const I::Spectral_clustering_settings& s = I::Spectral_clustering_settings())
{
  return I::cluster_centroids_spectrally<CGAL::Sequential_tag>(c.positions, c.normals, c.curvatures, s);
}

} // namespace

// ------------------------------------------------------------------------------------------
// Tensor spectral clustering (Section 5.1)
// ------------------------------------------------------------------------------------------

TEST_CASE("three Gaussian blobs 10 sigma apart give K = 3 and full purity", "[spectral]")
{
  const Cloud c = three_blobs(200, 10, false, 1);
  const I::Spectral_clustering_result r = cluster(c);
  CHECK(r.K == 3);
  CHECK(r.sample_size == c.positions.size());
  CHECK_FALSE(r.dense_fallback);
  REQUIRE(r.cluster_labels.size() == c.positions.size());
  // Full purity both ways: each cluster is one blob and each blob one cluster.
  CHECK(worst_purity(r.cluster_labels, c.truth) == 1.0);
  CHECK(worst_purity(c.truth, r.cluster_labels) == 1.0);
  // Groups refine clusters, so they are pure as well.
  CHECK(worst_purity(r.labels, c.truth) == 1.0);
  CHECK(r.number_of_groups >= 3);
  // The pooled spectrum is descending and starts with omega_1 (the normalised trivial pair).
  REQUIRE(r.pooled_eigenvalues.size() >= 4);
  CHECK(r.pooled_eigenvalues[0] == Approx(0.7).epsilon(1e-12));
  CHECK(std::is_sorted(r.pooled_eigenvalues.rbegin(), r.pooled_eigenvalues.rend()));
}

TEST_CASE("with the paper's sigma, a Y of three arms gives K = 3 with each cluster from one arm", "[spectral]")
{
  const Cloud c = y_shape(7);
  I::Spectral_clustering_settings paper_sigma(PSS::Parameters().distance_sigma_ratio(1));
  const I::Spectral_clustering_result r = cluster(c, paper_sigma);
  CHECK(r.K == 3);
  std::map<std::size_t, std::size_t> majority;
  const double purity = worst_purity(r.cluster_labels, c.truth, &majority);
  std::map<std::size_t, std::size_t> sizes, group_sizes;
  for(std::size_t l : r.cluster_labels) ++sizes[l];
  for(std::size_t l : r.labels) ++group_sizes[l];
  std::ostringstream report;
  report << "cluster sizes:";
  for(const auto& s : sizes) report << ' ' << s.second;
  report << "; group sizes:";
  for(const auto& s : group_sizes) report << ' ' << s.second;
  INFO(report.str());
  CHECK(purity >= 0.9);
  // The three clusters come from three different arms.
  std::set<std::size_t> arms;
  for(const auto& m : majority) arms.insert(m.second);
  CHECK(arms.size() == 3);
  CHECK(r.number_of_groups >= 3);
}

TEST_CASE("with the default sigma, the three ends of a Y fall in three clusters", "[spectral]")
{
  // The sharper distance slice also cuts the arms along their length (the junction becomes
  // a cluster of its own), which the region growing that follows does not mind; what must
  // hold is that the arms are told apart.
  const Cloud c = y_shape(7);
  const I::Spectral_clustering_result r = cluster(c);
  CHECK(r.K >= 3);
  CHECK(r.K <= 6);
  const std::size_t per_arm = c.positions.size() / 3;
  std::set<std::size_t> ends;
  for(std::size_t a = 0; a < 3; ++a) ends.insert(r.cluster_labels[(a + 1) * per_arm - 1]);
  CHECK(ends.size() == 3);
  // each arm's outer half is one cluster
  for(std::size_t a = 0; a < 3; ++a)
    for(std::size_t i = a * per_arm + per_arm / 2; i < (a + 1) * per_arm; ++i)
      CHECK(r.cluster_labels[i] == r.cluster_labels[(a + 1) * per_arm - 1]);
}

TEST_CASE("a constant slice gives the same labels as omitting it", "[spectral]")
{
  const Cloud c = y_shape(11); // all H = -1: sigma_3 = 0
  I::Spectral_clustering_settings with_slice, without_slice;
  without_slice.weights[2] = 0;
  const I::Spectral_clustering_result a = cluster(c, with_slice);
  const I::Spectral_clustering_result b = cluster(c, without_slice);
  CHECK(a.K == b.K);
  CHECK(a.pooled_eigenvalues == b.pooled_eigenvalues);
  CHECK(a.cluster_labels == b.cluster_labels);
  CHECK(a.labels == b.labels);
}

TEST_CASE("two runs give identical results", "[spectral]")
{
  const Cloud c = three_blobs(150, 6, false, 3);
  const I::Spectral_clustering_result a = cluster(c), b = cluster(c);
  CHECK(a.K == b.K);
  CHECK(a.pooled_eigenvalues == b.pooled_eigenvalues);
  CHECK(a.cluster_labels == b.cluster_labels);
  CHECK(a.labels == b.labels);
}

#ifdef CGAL_LINKED_WITH_TBB
TEST_CASE("Sequential_tag and Parallel_tag give identical results", "[spectral]")
{
  for(int reading = 0; reading < 2; ++reading)
  {
    const Cloud c = y_shape(5);
    I::Spectral_clustering_settings s;
    s.reading = reading == 0 ? PSS::Tensor_reading::Slices : PSS::Tensor_reading::Mode1_unfolding;
    s.max_points = 500; // also exercises the subsample and its propagation
    const I::Spectral_clustering_result a =
      I::cluster_centroids_spectrally<CGAL::Sequential_tag>(c.positions, c.normals, c.curvatures, s);
    const I::Spectral_clustering_result b =
      I::cluster_centroids_spectrally<CGAL::Parallel_tag>(c.positions, c.normals, c.curvatures, s);
    CHECK(a.K == b.K);
    CHECK(a.pooled_eigenvalues == b.pooled_eigenvalues);
    CHECK(a.cluster_labels == b.cluster_labels);
    CHECK(a.labels == b.labels);
    CHECK(a.number_of_groups == b.number_of_groups);
  }
  // The slice itself is bitwise identical.
  const Cloud c = three_blobs(100, 5, false, 9);
  Eigen::MatrixXd Ls, Lp;
  auto metric = [&](std::size_t i, std::size_t j) {
    return I::spectral_clustering_helpers::euclidean_distance(c.positions[i], c.positions[j]); };
  REQUIRE(I::spectral_clustering_helpers::build_normalized_affinity<CGAL::Sequential_tag>(c.positions.size(), metric, Ls));
  REQUIRE(I::spectral_clustering_helpers::build_normalized_affinity<CGAL::Parallel_tag>(c.positions.size(), metric, Lp));
  CHECK((Ls.array() == Lp.array()).all());
}
#endif

TEST_CASE("Spectra's top eigenpairs equal the dense solver's on m = 300", "[spectral]")
{
  namespace h = I::spectral_clustering_helpers;
  CGAL::Random rng(21);
  std::vector<Vec3> points;
  for(std::size_t i = 0; i < 300; ++i)
    points.push_back(uniform_vector(rng, Vec3(0, 0, 0), Vec3(4, 2, 1)));
  Eigen::MatrixXd L;
  REQUIRE(h::build_normalized_affinity<CGAL::Sequential_tag>(points.size(), [&](std::size_t i, std::size_t j) {
    return h::euclidean_distance(points[i], points[j]); }, L));
  CHECK((L - L.transpose()).cwiseAbs().maxCoeff() == 0.0);

  const std::size_t p = 31; // K_max + 1 with K_max = min(30, 300 / 8)
  Eigen::VectorXd sv, dv;
  Eigen::MatrixXd sV, dV;
  Spectra::DenseSymMatProd<double> op(L);
  REQUIRE(h::spectra_top_eigenpairs(op, points.size(), p, sv, sV));
  h::dense_top_eigenpairs(L, p, dv, dV);
  REQUIRE(sv.size() == Eigen::Index(p));
  CHECK(sv[0] == Approx(1.0).epsilon(1e-12)); // the trivial eigenvalue of L
  for(Eigen::Index i = 0; i < Eigen::Index(p); ++i)
  {
    INFO("eigenpair " << i << ": " << sv[i] << " vs " << dv[i]);
    CHECK(std::abs(sv[i] - dv[i]) <= 1e-8);
    const double difference = (std::min)((sV.col(i) - dV.col(i)).norm(), (sV.col(i) + dV.col(i)).norm());
    CHECK(difference <= 1e-8);
  }
  // top_eigenpairs goes through Spectra here, without the fallback, with its own product.
  Eigen::VectorXd tv;
  Eigen::MatrixXd tV;
  CHECK_FALSE(h::top_eigenpairs<CGAL::Sequential_tag>(L, p, tv, tV));
  REQUIRE(tv.size() == Eigen::Index(p));
  for(Eigen::Index i = 0; i < Eigen::Index(p); ++i)
  {
    CHECK(std::abs(tv[i] - dv[i]) <= 1e-8);
    CHECK((std::min)((tV.col(i) - dV.col(i)).norm(), (tV.col(i) + dV.col(i)).norm()) <= 1e-8);
  }
#ifdef CGAL_LINKED_WITH_TBB
  Eigen::VectorXd pv;
  Eigen::MatrixXd pV;
  CHECK_FALSE(h::top_eigenpairs<CGAL::Parallel_tag>(L, p, pv, pV));
  CHECK((pv.array() == tv.array()).all());
  CHECK((pV.array() == tV.array()).all());
#endif
}

namespace {

// The affinity evaluated on every entry, sums in row order: what the lower-triangle build
// must reproduce bit for bit.
template <class Metric>
Eigen::MatrixXd full_normalized_affinity(std::size_t n, const Metric& metric)
{
  Eigen::MatrixXd L(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  double total = 0;
  std::vector<double> column_sum(n, 0.);
  for(std::size_t j = 0; j < n; ++j)
    for(std::size_t i = 0; i < n; ++i)
    {
      const double d = i == j ? 0. : metric(i, j);
      L(Eigen::Index(i), Eigen::Index(j)) = d;
      column_sum[j] += d;
    }
  for(double c : column_sum) total += c;
  const double sigma = total / (double(n) * double(n));
  std::vector<double> degree(n, 0.);
  for(std::size_t j = 0; j < n; ++j)
    for(std::size_t i = 0; i < n; ++i)
    {
      double& w = L(Eigen::Index(i), Eigen::Index(j));
      w = std::exp(-w * w * (1. / (2. * sigma * sigma)));
      degree[j] += w;
    }
  for(std::size_t j = 0; j < n; ++j)
    for(std::size_t i = 0; i < n; ++i)
      L(Eigen::Index(i), Eigen::Index(j)) *= (1. / std::sqrt(degree[i])) * (1. / std::sqrt(degree[j]));
  return L;
}

} // namespace

TEST_CASE("The slice product is L x, the same with both tags, and the mirror makes L symmetric", "[spectral]")
{
  namespace h = I::spectral_clustering_helpers;
  CGAL::Random rng(5);
  for(const Eigen::Index n : {1, 2, 63, 64, 65, 333}) // the blocks and tiles are 64 wide
  {
    INFO("n = " << n);
    Eigen::MatrixXd A(n, n);
    for(Eigen::Index j = 0; j < n; ++j)
      for(Eigen::Index i = 0; i < n; ++i) A(i, j) = i >= j ? rng.get_double(-1, 1) : 7.; // upper: garbage
    const Eigen::MatrixXd lower = A;
    h::mirror_lower_triangle<CGAL::Sequential_tag>(A);
    CHECK((A - A.transpose()).cwiseAbs().maxCoeff() == 0.0);
    CHECK((A.triangularView<Eigen::Lower>().toDenseMatrix().array() ==
           lower.triangularView<Eigen::Lower>().toDenseMatrix().array()).all());
    Eigen::VectorXd x(n);
    for(Eigen::Index i = 0; i < n; ++i) x[i] = rng.get_double(-1, 1);
    Eigen::VectorXd ys(n);
    h::Symmetric_product<CGAL::Sequential_tag>(A).perform_op(x.data(), ys.data());
    CHECK((ys - A * x).cwiseAbs().maxCoeff() <= 1e-12 * double(n));
#ifdef CGAL_LINKED_WITH_TBB
    Eigen::VectorXd yp(n);
    h::Symmetric_product<CGAL::Parallel_tag>(A).perform_op(x.data(), yp.data());
    CHECK((ys.array() == yp.array()).all());
    Eigen::MatrixXd B = lower;
    h::mirror_lower_triangle<CGAL::Parallel_tag>(B);
    CHECK((B.array() == A.array()).all());
#endif
  }
}

TEST_CASE("The affinity slices built on the lower triangle equal the full evaluation bit for bit", "[spectral]")
{
  namespace h = I::spectral_clustering_helpers;
  CGAL::Random rng(8);
  for(const std::size_t n : {2, 63, 64, 65, 333})
  {
    std::vector<Vec3> positions, normals;
    std::vector<double> curvatures;
    for(std::size_t i = 0; i < n; ++i)
    {
      positions.push_back(uniform_vector(rng, Vec3(0, 0, 0), Vec3(4, 2, 1)));
      normals.push_back(uniform_vector(rng, Vec3(-1, -1, -1), Vec3(1, 1, 1)).normalized());
      curvatures.push_back(rng.get_double(-3, 3));
    }
    const auto distance = [&](std::size_t i, std::size_t j) { return h::euclidean_distance(positions[i], positions[j]); };
    const auto angle = [&](std::size_t i, std::size_t j) { return h::line_angle(normals[i], normals[j]); };
    const auto curvature = [&](std::size_t i, std::size_t j) { return std::abs(curvatures[i] - curvatures[j]); };
    Eigen::MatrixXd L;
    INFO("n = " << n);
    REQUIRE(h::build_normalized_affinity<CGAL::Sequential_tag>(n, distance, L));
    CHECK((L.array() == full_normalized_affinity(n, distance).array()).all());
    REQUIRE(h::build_normalized_affinity<CGAL::Sequential_tag>(n, angle, L)); // into the same matrix
    CHECK((L.array() == full_normalized_affinity(n, angle).array()).all());
    REQUIRE(h::build_normalized_affinity<CGAL::Sequential_tag>(n, curvature, L));
    CHECK((L.array() == full_normalized_affinity(n, curvature).array()).all());
#ifdef CGAL_LINKED_WITH_TBB
    Eigen::MatrixXd Lp;
    REQUIRE(h::build_normalized_affinity<CGAL::Parallel_tag>(n, curvature, Lp));
    CHECK((Lp.array() == L.array()).all());
#endif
  }
}

TEST_CASE("subsampling 5000 centroids to 1000 still gives 3 pure groups", "[spectral]")
{
  const Cloud c = three_blobs(5000 / 3 + 1, 10, true, 17);
  I::Spectral_clustering_settings s;
  s.max_points = 1000;
  const I::Spectral_clustering_result r = cluster(c, s);
  CHECK(r.sample_size == 1000);
  CHECK(r.K == 3);
  CHECK(r.number_of_groups == 3);
  REQUIRE(r.labels.size() == c.positions.size());
  CHECK(worst_purity(r.labels, c.truth) == 1.0);
  CHECK(worst_purity(c.truth, r.labels) == 1.0);
}

TEST_CASE("farthest-point sampling is deterministic and spread out", "[spectral]")
{
  namespace h = I::spectral_clustering_helpers;
  std::vector<Vec3> line;
  for(int i = 0; i <= 100; ++i) line.push_back(Vec3(i, 0, 0));
  // From the middle point (nearest the mean), then both ends, then the quarter points.
  const std::vector<std::size_t> s = h::farthest_point_sample<CGAL::Sequential_tag>(line, 5);
  CHECK(s == std::vector<std::size_t>({0, 25, 50, 75, 100}));
}

TEST_CASE("labels are invariant under sign flips of the eigenvectors", "[spectral]")
{
  namespace h = I::spectral_clustering_helpers;
  CGAL::Random rng(4);
  Eigen::MatrixXd Y(300, 3);
  for(Eigen::Index i = 0; i < 300; ++i)
  {
    const int c = int(i % 3);
    for(Eigen::Index a = 0; a < 3; ++a) Y(i, a) = (a == c ? 1.0 : 0.0) + 0.1 * gaussian(rng);
  }
  Eigen::MatrixXd F = Y;
  F.col(0) *= -1;
  F.col(2) *= -1;
  const std::vector<std::size_t> a = h::kmeans<CGAL::Sequential_tag>(Y, 3, 10, 0);
  const std::vector<std::size_t> b = h::kmeans<CGAL::Sequential_tag>(F, 3, 10, 0);
  CHECK(a == b);
  std::vector<std::size_t> truth(300);
  for(std::size_t i = 0; i < 300; ++i) truth[i] = i % 3;
  CHECK(worst_purity(a, truth) == 1.0);
}

TEST_CASE("the eigengap rules", "[spectral]")
{
  namespace h = I::spectral_clustering_helpers;
  // 1, 0.9, 0.85, 0.8, 0.3, 0.28, 0.27, 0.1: largest gap for K >= 2 is b_4 = 0.5.
  const std::vector<double> l = {1, 0.9, 0.85, 0.8, 0.3, 0.28, 0.27, 0.1};
  CHECK(h::choose_number_of_clusters(l, 2, 6, PSS::Eigengap_rule::Largest_gap) == 4);
  CHECK(h::choose_number_of_clusters(l, 2, 3, PSS::Eigengap_rule::Largest_gap) == 2);
  // b = 0.1, 0.05, 0.05, 0.5, 0.02, 0.01, 0.17; c = 0.05, 0, 0.45, 0.48, 0.01, 0.16:
  // the first interior local maximum of c is at i = 4.
  CHECK(h::choose_number_of_clusters(l, 2, 6, PSS::Eigengap_rule::Paper_second_difference) == 4);
  CHECK(h::choose_number_of_clusters(l, 2, 3, PSS::Eigengap_rule::Paper_second_difference) == 3);
}

TEST_CASE("the eigengap rules on the top of a spectrum decide only when the rest cannot change K", "[spectral]")
{
  namespace h = I::spectral_clustering_helpers;
  const std::vector<double> l = {1, 0.9, 0.85, 0.8, 0.3, 0.28, 0.27, 0.1};
  const auto top = [&](std::size_t known) { return std::vector<double>(l.begin(), l.begin() + known); };
  const auto largest = PSS::Eigengap_rule::Largest_gap;
  // b_4 = 0.5 is known from 6 values; the gaps below 0.28 are at most 0.28 - floor.
  CHECK(h::choose_number_of_clusters(top(6), 8, 0., 2, 6, largest) == 4);
  CHECK(h::choose_number_of_clusters(top(6), 8, -0.3, 2, 6, largest) == 0);
  // from 4 values the best known gap is 0.05, and a gap below 0.8 may be larger
  CHECK(h::choose_number_of_clusters(top(4), 8, 0., 2, 6, largest) == 0);
  // K_max = 3: every gap that counts is known
  CHECK(h::choose_number_of_clusters(top(4), 8, -1., 2, 3, largest) == 2);
  // the paper's rule stops at i = 4, which needs c_5 and so the 7th value
  const auto paper = PSS::Eigengap_rule::Paper_second_difference;
  CHECK(h::choose_number_of_clusters(top(7), 8, 0., 2, 6, paper) == 4);
  CHECK(h::choose_number_of_clusters(top(6), 8, 0., 2, 6, paper) == 0);
  // K_min = 7 makes K = 7, whose eigenvectors reach past the 7 known values
  CHECK(h::choose_number_of_clusters(top(7), 8, 0., 7, 7, paper) == 0);
  CHECK(h::choose_number_of_clusters(l, 7, 7, paper) == 7);
  // every value of l is at least 0.1: from any top of it, the rule decides as from all of it,
  // or not at all
  std::size_t decided = 0;
  for(std::size_t known = 1; known <= l.size(); ++known)
    for(std::size_t K_min = 1; K_min <= 3; ++K_min)
      for(std::size_t K_max = K_min; K_max <= 7; ++K_max)
        for(const auto rule : {largest, paper})
        {
          const std::size_t K = h::choose_number_of_clusters(top(known), l.size(), 0.1, K_min, K_max, rule);
          INFO("known " << known << ", K_min " << K_min << ", K_max " << K_max);
          if(K == 0) continue;
          ++decided;
          CHECK(K == h::choose_number_of_clusters(l, K_min, K_max, rule));
          CHECK(K < known);
        }
  CHECK(decided > 50);
}

TEST_CASE("sixteen blobs need more of the spectrum than the first eigenpairs and give K = 16", "[spectral]")
{
  // sixteen Gaussian blobs 12 sigma apart on a 4 x 4 grid: the distance slice has sixteen
  // eigenvalues near 1, more than the first pass computes
  CGAL::Random rng(23);
  Cloud c;
  for(std::size_t b = 0; b < 16; ++b)
    for(std::size_t i = 0; i < 40; ++i)
    {
      c.positions.push_back(Vec3(12. * double(b % 4), 12. * double(b / 4), 0) + gaussian_vector(rng));
      c.normals.push_back(random_unit(rng));
      c.curvatures.push_back(-0.5);
      c.truth.push_back(b);
    }
  I::Spectral_clustering_settings s;
  s.distance_sigma_scale = 0.2;
  REQUIRE(16 > I::first_eigenpairs_per_slice);
  const I::Spectral_clustering_result r = cluster(c, s);
  CHECK(r.K == 16);
  CHECK(worst_purity(r.cluster_labels, c.truth) == 1.0);
  CHECK(worst_purity(c.truth, r.cluster_labels) == 1.0);
  CHECK(r.pooled_eigenvalues.size() > 16);
}

TEST_CASE("the mode-1 unfolding and the paper's eigengap rule run on the blobs", "[spectral]")
{
  const Cloud c = three_blobs(150, 10, false, 2);
  I::Spectral_clustering_settings s;
  s.reading = PSS::Tensor_reading::Mode1_unfolding;
  const I::Spectral_clustering_result r = cluster(c, s);
  CHECK(r.K == 3);
  CHECK(worst_purity(r.cluster_labels, c.truth) == 1.0);
  CHECK(r.pooled_eigenvalues.size() == std::min<std::size_t>(30, 450 / 8) + 1);
  CHECK(r.pooled_eigenvalues[0] == Approx(1.0).epsilon(1e-12));

  I::Spectral_clustering_settings paper;
  paper.rule = PSS::Eigengap_rule::Paper_second_difference;
  const I::Spectral_clustering_result q = cluster(c, paper);
  CHECK(q.K >= paper.min_clusters);
  CHECK(q.K <= 30);
  CHECK(number_of_distinct(q.cluster_labels) <= q.K);
}

TEST_CASE("fewer than 3k centroids skip the stage and split spatially", "[spectral]")
{
  Cloud c;
  for(int i = 0; i < 10; ++i)
  {
    c.positions.push_back(Vec3(i, 0, 0));
    c.positions.push_back(Vec3(i + 100, 0, 0));
  }
  c.normals.assign(c.positions.size(), Vec3(0, 0, 1));
  c.curvatures.assign(c.positions.size(), 0.);
  const I::Spectral_clustering_result r = cluster(c); // 20 < 24
  CHECK(r.K == 1);
  CHECK(r.sample_size == 0);
  CHECK(number_of_distinct(r.cluster_labels) == 1);
  // two pieces 90 apart with a spacing of 1: two groups, numbered by first appearance
  CHECK(r.number_of_groups == 2);
  CHECK(r.labels[0] == 0);
  CHECK(r.labels[1] == 1);
  for(std::size_t i = 0; i < r.labels.size(); ++i) CHECK(r.labels[i] == i % 2);
}

TEST_CASE("the spatial split cuts a cluster into its connected pieces", "[spectral]")
{
  namespace h = I::spectral_clustering_helpers;
  // Two clusters interleaved on a line of spacing 1: cluster 0 has a gap of 5 (> 3 x 1).
  std::vector<Vec3> p;
  std::vector<std::size_t> l;
  for(int i = 0; i < 20; ++i) { p.push_back(Vec3(i, 0, 0)); l.push_back(0); }
  for(int i = 0; i < 20; ++i) { p.push_back(Vec3(24 + i, 0, 0)); l.push_back(0); }
  for(int i = 0; i < 20; ++i) { p.push_back(Vec3(i, 0.5, 0)); l.push_back(1); }
  std::size_t groups = 0;
  const std::vector<std::size_t> g = h::split_clusters_spatially<CGAL::Sequential_tag>(p, l, groups);
  CHECK(groups == 3);
  for(int i = 0; i < 20; ++i)
  {
    CHECK(g[i] == 0);
    CHECK(g[20 + i] == 1);
    CHECK(g[40 + i] == 2);
  }
}

// ------------------------------------------------------------------------------------------
// Region growing (Section 5.2)
// ------------------------------------------------------------------------------------------

namespace {

std::vector<I::Centroid> centroids_at(const std::vector<Vec3>& positions)
{
  std::vector<I::Centroid> c(positions.size());
  for(std::size_t i = 0; i < positions.size(); ++i)
  {
    c[i].position = positions[i];
    c[i].step = 1;
  }
  return c;
}

std::vector<I::Centroid> collinear(std::size_t n)
{
  std::vector<Vec3> p;
  for(std::size_t i = 0; i < n; ++i) p.push_back(Vec3(double(i), 0, 0));
  return centroids_at(p);
}

// The pass mechanics are tested with the paper's stop rule (Eq. 4), whose outcome on these
// centroids is known exactly; the default rule has tests of its own.
I::Region_growing_settings density_rule(double box_volume = 1)
{
  return I::Region_growing_settings(PSS::Parameters().region_growing_stop(PSS::Region_growing_stop::Density), box_volume);
}

std::vector<std::vector<std::size_t>> partition_of(const std::vector<I::Skeletal_point>& s)
{
  std::vector<std::vector<std::size_t>> p;
  for(const I::Skeletal_point& q : s) p.push_back(q.members);
  return p;
}

} // namespace

TEST_CASE("64 collinear points give 8 contiguous regions and no second pass", "[region]")
{
  const std::vector<I::Centroid> c = collinear(64);
  I::Region_growing_statistics st;
  const std::vector<I::Skeletal_point> s =
    I::grow_regions(c, std::vector<std::size_t>(64, 0), density_rule(), &st);
  REQUIRE(s.size() == 8);
  for(std::size_t j = 0; j < 8; ++j)
  {
    CHECK(s[j].position.x() == 3.5 + 8. * double(j));
    CHECK(s[j].position.y() == 0);
    CHECK(s[j].moved);
    CHECK(s[j].group == 0);
    std::vector<std::size_t> expected;
    for(std::size_t i = 8 * j; i < 8 * j + 8; ++i) expected.push_back(i);
    CHECK(s[j].members == expected);
  }
  CHECK(st.passes == 1);
  CHECK(st.stopped_by_size == 1);
  CHECK(st.kept_small_groups == 0);
}

TEST_CASE("67 collinear points: the 3 residual points join the end region", "[region]")
{
  const std::vector<I::Centroid> c = collinear(67);
  const std::vector<I::Skeletal_point> s =
    I::grow_regions(c, std::vector<std::size_t>(67, 0), density_rule());
  REQUIRE(s.size() == 8);
  for(std::size_t j = 0; j < 7; ++j) CHECK(s[j].position.x() == 3.5 + 8. * double(j));
  CHECK(s[7].members.size() == 11);
  CHECK(s[7].members.front() == 56);
  CHECK(s[7].members.back() == 66);
  CHECK(s[7].position.x() == Approx((56. + 66.) / 2.).epsilon(1e-15)); // mean of 56..66
}

TEST_CASE("12 points: kept as 12 with the guard, 1 point in paper mode", "[region]")
{
  const std::vector<I::Centroid> c = collinear(12);
  const std::vector<std::size_t> g(12, 3);
  I::Region_growing_statistics st;
  const std::vector<I::Skeletal_point> kept = I::grow_regions(c, g, density_rule(), &st);
  REQUIRE(kept.size() == 12);
  for(std::size_t i = 0; i < 12; ++i)
  {
    CHECK_FALSE(kept[i].moved);
    CHECK(kept[i].members == std::vector<std::size_t>(1, i));
    CHECK(kept[i].position == c[i].position);
    CHECK(kept[i].group == 3);
  }
  CHECK(st.stopped_by_guard == 1);
  CHECK(st.passes == 0);

  I::Region_growing_settings paper = density_rule();
  paper.min_regions_per_pass = 0;
  const std::vector<I::Skeletal_point> one = I::grow_regions(c, g, paper, &st);
  REQUIRE(one.size() == 1);
  CHECK(one[0].moved);
  CHECK(one[0].members.size() == 12);
  CHECK(one[0].position.x() == 5.5);
  CHECK(st.passes == 1);
  CHECK(st.stopped_by_size == 1);
}

TEST_CASE("groups of at most k centroids are kept as they are", "[region]")
{
  const std::vector<I::Centroid> c = collinear(8);
  I::Region_growing_statistics st;
  const std::vector<I::Skeletal_point> s =
    I::grow_regions(c, std::vector<std::size_t>(8, 0), density_rule(), &st);
  CHECK(s.size() == 8);
  for(const I::Skeletal_point& p : s) CHECK_FALSE(p.moved);
  CHECK(st.kept_small_groups == 1);
  CHECK(st.stopped_by_size == 1);
  CHECK(st.passes == 0);
}

TEST_CASE("400 centroids on a segment give evenly spaced points on the segment", "[region]")
{
  CGAL::Random rng(8);
  const double length = 10, h = length / 400, lateral = 0.01;
  const Vec3 a(1, 2, 3), dir = Vec3(1, 1, 0.5).normalized();
  std::vector<Vec3> p;
  for(std::size_t i = 0; i < 400; ++i)
  {
    const double t = (double(i) + 0.5 + rng.get_double(-0.2, 0.2)) * h;
    const Vec3 noise = lateral * uniform_vector(rng, Vec3(-1, -1, -1), Vec3(1, 1, 1));
    p.push_back(a + t * dir + noise);
  }
  I::Region_growing_settings settings = density_rule();
  settings.box_volume = length * 2 * 2; // the box of a tube of radius 1 around the segment
  I::Region_growing_statistics st;
  const std::vector<I::Skeletal_point> s = I::grow_regions(centroids_at(p), std::vector<std::size_t>(400, 0), settings, &st);
  CHECK(s.size() == 50);
  CHECK(st.stopped_by_density == 1); // 50 points in a ball of radius 5 against a box of 40

  std::vector<double> t;
  for(const I::Skeletal_point& q : s)
  {
    const Vec3 d = q.position - a;
    const double along = d.dot(dir);
    CHECK((d - along * dir).norm() <= 2 * lateral); // on the segment, within the jitter
    CHECK(along >= 0);
    CHECK(along <= length);
    t.push_back(along);
  }
  std::sort(t.begin(), t.end());
  const double expected = 8 * h;
  for(std::size_t i = 0; i + 1 < t.size(); ++i)
  {
    INFO("spacing " << i << ": " << t[i + 1] - t[i]);
    CHECK(std::abs((t[i + 1] - t[i]) - expected) <= 0.25 * expected);
  }
}

TEST_CASE("the default stop rule spaces skeletal points by a fraction of the local radius", "[region]")
{
  // 400 centroids 0.025 apart on a line, all of local radius r: the default rule
  // (Region_growing_stop::Spacing) stops once the points are about skeletal_point_spacing() x r
  // apart. Radius 2: a pass of 8 (0.2 apart), then a last pass of 5 lands on 1.0. Radius 0.5:
  // one pass of 8 (0.2 apart), since a second pass of lround(0.25 / 0.2) = 1 would not merge.
  const PSS::Parameters defaults;
  REQUIRE(defaults.region_growing_stop() == PSS::Region_growing_stop::Spacing);
  for(const double r : {2.0, 0.5})
  {
    INFO("radius " << r);
    std::vector<I::Centroid> c = collinear(400);
    for(std::size_t i = 0; i < c.size(); ++i) { c[i].position *= 0.025; c[i].step = r; }
    I::Region_growing_statistics st;
    const std::vector<I::Skeletal_point> s =
      I::grow_regions(c, std::vector<std::size_t>(400, 0), I::Region_growing_settings(defaults), &st);
    CHECK(st.stopped_by_spacing == 1);
    CHECK(s.size() == (r == 2.0 ? 10u : 50u));
    std::vector<double> x;
    for(const I::Skeletal_point& q : s)
    {
      CHECK(q.radius == r);
      CHECK(q.position.y() == 0);
      x.push_back(q.position.x());
    }
    std::sort(x.begin(), x.end());
    const double target = defaults.skeletal_point_spacing() * r;
    for(std::size_t i = 1; i < x.size(); ++i)
    {
      CHECK(x[i] - x[i - 1] >= 0.5 * target);
      CHECK(x[i] - x[i - 1] <= 1.5 * target);
    }
  }
}

TEST_CASE("rotating a curved group gives the same partition with Principal_axis", "[region]")
{
  CGAL::Random rng(12);
  std::vector<Vec3> p;
  for(std::size_t i = 0; i < 300; ++i)
  {
    const double angle = rng.get_double(0, 2. * pi / 3.); // a 120-degree arc of radius 5
    p.push_back(Vec3(5 * std::cos(angle), 5 * std::sin(angle), 0) +
                uniform_vector(rng, Vec3(-0.2, -0.2, -0.1), Vec3(0.2, 0.2, 0.1)));
  }
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()) *
                             Eigen::AngleAxisd(2.1, Vec3(-1, 0, 1).normalized())).toRotationMatrix();
  std::vector<Vec3> q;
  for(const Vec3& x : p) q.push_back(R * x + Vec3(10, -4, 7));

  I::Region_growing_settings settings = density_rule();
  settings.box_volume = 1e6; // large: the passes go on until |G| <= k
  I::Region_growing_statistics st;
  const std::vector<std::size_t> g(300, 0);
  const std::vector<I::Skeletal_point> a = I::grow_regions(centroids_at(p), g, settings, &st);
  const std::vector<I::Skeletal_point> b = I::grow_regions(centroids_at(q), g, settings);
  CHECK(st.passes == 2); // 300 -> 37 -> 4
  CHECK(a.size() == 4);
  CHECK(partition_of(a) == partition_of(b));
  for(std::size_t i = 0; i < a.size() && i < b.size(); ++i)
    CHECK((R * a[i].position + Vec3(10, -4, 7) - b[i].position).norm() <= 1e-9);

  // Max_z depends on the orientation: for this rotation the partition changes.
  settings.seed_rule = PSS::Region_seed_rule::Max_z;
  const bool same = partition_of(I::grow_regions(centroids_at(p), g, settings)) ==
                    partition_of(I::grow_regions(centroids_at(q), g, settings));
  CHECK_FALSE(same);
}

TEST_CASE("Max_z starts at the highest centroid", "[region]")
{
  std::vector<Vec3> p;
  for(int i = 0; i < 64; ++i) p.push_back(Vec3(0, 0, i));
  I::Region_growing_settings settings = density_rule();
  settings.seed_rule = PSS::Region_seed_rule::Max_z;
  const std::vector<I::Skeletal_point> s =
    I::grow_regions(centroids_at(p), std::vector<std::size_t>(64, 0), settings);
  REQUIRE(s.size() == 8);
  for(std::size_t j = 0; j < 8; ++j) CHECK(s[j].position.z() == 59.5 - 8. * double(j));
}

TEST_CASE("Eq. 4: density for a known radius and box", "[region]")
{
  // Six points at distance 2 from their mean, a box of volume 8.
  const std::vector<Vec3> p = {Vec3(2, 0, 0), Vec3(-2, 0, 0), Vec3(0, 2, 0),
                               Vec3(0, -2, 0), Vec3(0, 0, 2), Vec3(0, 0, -2)};
  const double V = (4. / 3.) * pi * 8. / 8.;
  CHECK(I::region_growing_helpers::group_density(p, 8.) == Approx(6. / V).epsilon(1e-14));
  // Scaling the points and the box together leaves the density unchanged.
  std::vector<Vec3> s;
  for(const Vec3& x : p) s.push_back(1000. * x + Vec3(5, 5, 5));
  CHECK(I::region_growing_helpers::group_density(s, 8e9) == Approx(6. / V).epsilon(1e-12));
}

TEST_CASE("members cover every centroid exactly once", "[region]")
{
  CGAL::Random rng(30);
  std::vector<Vec3> p;
  std::vector<std::size_t> g;
  // groups of assorted sizes (one above the brute-force limit, one small), labels shuffled
  const std::size_t sizes[5] = {2500, 7, 13, 150, 64};
  const std::size_t labels[5] = {4, 9, 1, 0, 6};
  for(std::size_t a = 0; a < 5; ++a)
    for(std::size_t i = 0; i < sizes[a]; ++i)
    {
      p.push_back(Vec3(20. * double(a), 0, 0) + 3. * random_in_ball(rng));
      g.push_back(labels[a]);
    }
  // interleave the groups in the input order
  std::vector<std::size_t> order(p.size());
  for(std::size_t i = 0; i < order.size(); ++i) order[i] = (i * 7919) % order.size();
  std::vector<Vec3> pp;
  std::vector<std::size_t> gg;
  for(std::size_t i : order) { pp.push_back(p[i]); gg.push_back(g[i]); }
  REQUIRE(std::set<std::size_t>(order.begin(), order.end()).size() == order.size());

  I::Region_growing_settings settings = density_rule();
  settings.box_volume = 100 * 6 * 6;
  const std::vector<I::Skeletal_point> s = I::grow_regions(centroids_at(pp), gg, settings);
  std::vector<int> seen(pp.size(), 0);
  std::size_t previous_group = 0;
  for(const I::Skeletal_point& q : s)
  {
    CHECK(q.group >= previous_group); // ordered by group
    previous_group = q.group;
    CHECK(std::is_sorted(q.members.begin(), q.members.end()));
    CHECK(q.moved == (q.members.size() >= 2));
    Vec3 mean = Vec3::Zero();
    for(std::size_t i : q.members)
    {
      ++seen[i];
      CHECK(gg[i] == q.group);
      mean += pp[i];
    }
    if(q.members.size() <= 8) CHECK((q.position - mean / double(q.members.size())).norm() <= 1e-12);
  }
  CHECK(std::count(seen.begin(), seen.end(), 1) == std::ptrdiff_t(pp.size()));
}

TEST_CASE("the radius of a skeletal point is the median step of its members", "[region]")
{
  std::vector<I::Centroid> c = collinear(67);
  for(std::size_t i = 0; i < c.size(); ++i) c[i].step = double((i * 37) % 67) / 10.;
  const std::vector<I::Skeletal_point> s =
    I::grow_regions(c, std::vector<std::size_t>(67, 0), density_rule());
  REQUIRE(s.size() == 8);
  for(const I::Skeletal_point& q : s)
  {
    std::vector<double> steps;
    for(std::size_t i : q.members) steps.push_back(c[i].step);
    std::sort(steps.begin(), steps.end());
    const std::size_t n = steps.size();
    const double median = n % 2 ? steps[n / 2] : 0.5 * (steps[n / 2 - 1] + steps[n / 2]);
    CHECK(q.radius == median);
  }
  // a kept centroid keeps its own step
  const std::vector<I::Skeletal_point> kept =
    I::grow_regions(std::vector<I::Centroid>(c.begin(), c.begin() + 5), std::vector<std::size_t>(5, 0),
                    density_rule());
  for(std::size_t i = 0; i < 5; ++i) CHECK(kept[i].radius == c[i].step);
}

TEST_CASE("the jump guard keeps a region from spanning a gap", "[region]")
{
  // 20 points at t = 0..19, then 48 points at t = 100..147: the walk from t = 0 would take
  // 16..19 together with 100..103.
  std::vector<Vec3> p;
  for(int i = 0; i < 20; ++i) p.push_back(Vec3(i, 0, 0));
  for(int i = 0; i < 48; ++i) p.push_back(Vec3(100 + i, 0, 0));
  I::Region_growing_settings settings = density_rule();
  settings.box_volume = 1e-3; // the density stops after one pass
  const std::vector<I::Skeletal_point> s =
    I::grow_regions(centroids_at(p), std::vector<std::size_t>(p.size(), 0), settings);
  CHECK(s.size() == 8);
  for(const I::Skeletal_point& q : s)
  {
    const bool left = q.members.front() < 20, right = q.members.back() >= 20;
    CHECK_FALSE((left && right));
  }
}

TEST_CASE("the Kd-tree search of unprocessed points equals brute force", "[region]")
{
  namespace h = I::region_growing_helpers;
  CGAL::Random rng(40);
  std::vector<Vec3> p;
  for(std::size_t i = 0; i < 3000; ++i)
  {
    const int x = rng.get_int(0, 30), y = rng.get_int(0, 30), z = rng.get_int(0, 3);
    p.push_back(Vec3(x, y, z));
  }
  h::Unprocessed_neighbors search(p); // above the brute-force limit: Kd-tree
  std::vector<bool> processed(p.size(), false);
  std::vector<std::size_t> out;
  std::size_t q = 0;
  while(search.number_of_unprocessed() >= 8)
  {
    search.k_nearest(p[q], 8, out);
    // brute force, ties (frequent on this integer grid) by index
    std::vector<std::pair<double, std::size_t>> all;
    for(std::size_t i = 0; i < p.size(); ++i)
      if(!processed[i]) all.push_back(std::make_pair(h::squared_distance(p[q], p[i]), i));
    std::sort(all.begin(), all.end());
    std::vector<std::size_t> expected;
    for(std::size_t a = 0; a < 8; ++a) expected.push_back(all[a].second);
    REQUIRE(out == expected);
    for(std::size_t i : out) { search.mark_processed(i); processed[i] = true; }
    q = out.back();
  }
}

TEST_CASE("large groups are reduced without a quadratic search", "[region]")
{
  // 20 000 centroids on a helix: the Kd-tree path, several passes.
  CGAL::Random rng(50);
  std::vector<Vec3> p;
  for(std::size_t i = 0; i < 20000; ++i)
  {
    const double t = 20. * double(i) / 20000.;
    p.push_back(Vec3(3 * std::cos(t), 3 * std::sin(t), t) + 0.05 * random_in_ball(rng));
  }
  I::Region_growing_settings settings = density_rule();
  settings.box_volume = 1e9;
  I::Region_growing_statistics st;
  const std::vector<I::Skeletal_point> s = I::grow_regions(centroids_at(p), std::vector<std::size_t>(p.size(), 0), settings, &st);
  CHECK(st.passes >= 3);
  CHECK(s.size() <= 8);
  std::size_t total = 0;
  for(const I::Skeletal_point& q : s) total += q.members.size();
  CHECK(total == p.size());
}
