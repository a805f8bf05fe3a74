// Tests of Section 4 of the paper (frame and distance field, curvature, normals and their
// optimisation, relevant facets and points, centroids) and of the input stage.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Hybrid_feature_point_skeletonization.h>

#include <catch2/catch.hpp>

#include "test_shapes.h"
#include "test_support.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

using namespace test_shapes;
namespace PSS = CGAL::Point_set_skeletonization;
namespace PSSI = CGAL::Point_set_skeletonization::internal;
typedef CGAL::Epick K;
typedef std::vector<K::Point_3> Points;
typedef CGAL::Hybrid_feature_point_skeletonization<Points, CGAL::Default, CGAL::Default, CGAL::Sequential_tag> Skeletonization;

namespace {

V to_v(const K::Point_3& p) { return V(p.x(), p.y(), p.z()); }
V to_v(const K::Vector_3& p) { return V(p.x(), p.y(), p.z()); }

typedef std::pair<K::Point_3, K::Vector_3> Point_with_normal;
typedef CGAL::First_of_pair_property_map<Point_with_normal> Point_of_pair;
typedef CGAL::Second_of_pair_property_map<Point_with_normal> Normal_of_pair;

// the sample's points with its normals, the normal of every `flip_every`-th point reversed
std::vector<Point_with_normal> with_normals_of(const Sample& s, std::size_t flip_every = 0)
{
  std::vector<Point_with_normal> out;
  for(std::size_t i = 0; i < s.points.size(); ++i)
  {
    const double sign = (flip_every > 0 && i % flip_every == 0) ? -1. : 1.;
    out.emplace_back(K::Point_3(s.points[i][0], s.points[i][1], s.points[i][2]),
                     K::Vector_3(sign * s.normals[i][0], sign * s.normals[i][1], sign * s.normals[i][2]));
  }
  return out;
}

std::vector<V> centroids_of(const Skeletonization& sk)
{
  std::vector<V> c;
  for(std::size_t i = 0; i < sk.number_of_centroids(); ++i) c.push_back(to_v(sk.centroid(i)));
  return c;
}

struct Axis_error { double mean = 0, max = 0; };

Axis_error axis_error(const std::vector<V>& points, const std::vector<Capsule>& axes, double r)
{
  Axis_error e;
  for(const V& p : points)
  {
    const double d = distance_to_axes(p, axes) / r;
    e.mean += d;
    e.max = (std::max)(e.max, d);
  }
  e.mean /= double(points.size());
  return e;
}

std::vector<Capsule> circle_axis(double R, double r)
{
  std::vector<Capsule> axis;
  for(int i = 0; i < 720; ++i)
  {
    const double a = 2 * pi * i / 720, b = 2 * pi * (i + 1) / 720;
    axis.push_back({V(R * std::cos(a), R * std::sin(a), 0), V(R * std::cos(b), R * std::sin(b), 0), r});
  }
  return axis;
}

// the internal data a stage test needs, built from analytic points and normals
struct Analytic_setup
{
  std::vector<K::Point_3> points;
  std::vector<V> positions, normals;
  std::vector<char> oriented;
  PSSI::Frame_box frame;
  double spacing = 0;
  std::unique_ptr<PSSI::Neighbor_search<K> > search;

  explicit Analytic_setup(const Sample& s)
    : points(to_points(s.points)), positions(s.points), normals(s.normals), oriented(s.points.size(), 1)
  {
    PSSI::fit_frame_box(positions, frame);
    search.reset(new PSSI::Neighbor_search<K>(points));
    std::vector<std::size_t> nb;
    for(std::size_t i = 0; i < points.size(); ++i)
    {
      search->k_nearest_of(i, 6, nb);
      double sum = 0;
      for(std::size_t j : nb) sum += (positions[j] - positions[i]).norm();
      spacing += sum / 6;
    }
    spacing /= double(points.size());
  }

  PSSI::Neighbor_lists neighbor_lists(std::size_t k) const
  {
    PSSI::Neighbor_lists lists;
    lists.k = k;
    std::vector<std::size_t> nb;
    for(std::size_t i = 0; i < points.size(); ++i)
    {
      search->k_nearest_of(i, k, nb);
      lists.indices.insert(lists.indices.end(), nb.begin(), nb.end());
    }
    return lists;
  }
};

} // namespace

TEST_CASE("Parameters default to the paper's Table 1", "[parameters]")
{
  const PSS::Parameters p;
  CHECK(p.number_of_neighbors() == 8);
  CHECK(p.normal_smoothing_weight() == 1.2);
  CHECK(p.opposite_normal_threshold() == -0.5);
  CHECK(p.density_threshold() == 20);
  CHECK(p.distance_weight() == 0.7);
  CHECK(p.normal_variation_weight() == 0.3);
  CHECK(p.curvature_weight() == 0.3);
  CHECK(p.pruning_threshold() == 0.1);
  CHECK(p.loop_distance_factor() == 2);
  CHECK(p.number_of_geometry_neighbors() == 18);
  const PSS::Parameters paper = PSS::Parameters::paper_mode();
  CHECK(paper.frame() == PSS::Frame::World_AABB);
  CHECK(paper.relevant_point_rule() == PSS::Relevant_point_rule::Paper_nearest);
  CHECK(paper.number_of_neighbors() == 8);
  CHECK(p.surface_fallback());
  CHECK_FALSE(paper.surface_fallback());
  CHECK(p.prune_inside_tubes());
  CHECK_FALSE(paper.prune_inside_tubes());
  CHECK(p.complete_thin_parts());
  CHECK_FALSE(paper.complete_thin_parts());
  CHECK(p.long_pair_gap_factor() == 1.5);
  CHECK(paper.long_pair_gap_factor() == 0);
}

TEST_CASE("Every setting refuses a value outside its range, in every build type", "[parameters]")
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  typedef std::function<void(PSS::Parameters&)> Set;
  // each setting with values outside its documented range
  const std::vector<std::pair<std::string, std::vector<Set> > > bad = {
    {"number_of_neighbors", {[](PSS::Parameters& p) { p.number_of_neighbors(0); }, [](PSS::Parameters& p) { p.number_of_neighbors(2); }}},
    {"normal_smoothing_weight", {[](PSS::Parameters& p) { p.normal_smoothing_weight(-0.1); }, [=](PSS::Parameters& p) { p.normal_smoothing_weight(inf); }}},
    {"opposite_normal_threshold", {[](PSS::Parameters& p) { p.opposite_normal_threshold(-1.5); }, [](PSS::Parameters& p) { p.opposite_normal_threshold(0.1); }}},
    {"density_threshold", {[](PSS::Parameters& p) { p.density_threshold(-1); }, [](PSS::Parameters& p) { p.density_threshold(0); }}},
    {"distance_weight", {[](PSS::Parameters& p) { p.distance_weight(-1); }, [=](PSS::Parameters& p) { p.distance_weight(nan); }}},
    {"normal_variation_weight", {[](PSS::Parameters& p) { p.normal_variation_weight(-1); }}},
    {"curvature_weight", {[](PSS::Parameters& p) { p.curvature_weight(-1); }}},
    {"pruning_threshold", {[](PSS::Parameters& p) { p.pruning_threshold(1.5); }, [](PSS::Parameters& p) { p.pruning_threshold(1); }, [](PSS::Parameters& p) { p.pruning_threshold(-0.1); }}},
    {"number_of_geometry_neighbors", {[](PSS::Parameters& p) { p.number_of_geometry_neighbors(5); }}},
    {"tube_radius_factor", {[](PSS::Parameters& p) { p.tube_radius_factor(0); }}},
    {"facet_dead_zone", {[](PSS::Parameters& p) { p.facet_dead_zone(0.5); }, [](PSS::Parameters& p) { p.facet_dead_zone(-0.01); }}},
    {"long_pair_factor", {[](PSS::Parameters& p) { p.long_pair_factor(0); }}},
    {"long_pair_gap_factor", {[](PSS::Parameters& p) { p.long_pair_gap_factor(-1); }, [=](PSS::Parameters& p) { p.long_pair_gap_factor(inf); }}},
    {"ball_ratio", {[](PSS::Parameters& p) { p.ball_ratio(1.01); }, [](PSS::Parameters& p) { p.ball_ratio(-0.01); }}},
    {"max_chord_angle", {[](PSS::Parameters& p) { p.max_chord_angle(0); }, [](PSS::Parameters& p) { p.max_chord_angle(181); }}},
    {"object_link_factor", {[](PSS::Parameters& p) { p.object_link_factor(0); }, [=](PSS::Parameters& p) { p.object_link_factor(nan); }}},
    {"distance_sigma_ratio", {[](PSS::Parameters& p) { p.distance_sigma_ratio(-2); }}},
    {"min_clusters", {[](PSS::Parameters& p) { p.min_clusters(0); }}},
    {"max_clusters", {[](PSS::Parameters& p) { p.max_clusters(0); }}},
    {"kmeans_restarts", {[](PSS::Parameters& p) { p.kmeans_restarts(0); }}},
    {"skeletal_point_spacing", {[](PSS::Parameters& p) { p.skeletal_point_spacing(0); }}},
    {"loop_distance_factor", {[](PSS::Parameters& p) { p.loop_distance_factor(0); }}},
    {"expected_genus", {[](PSS::Parameters& p) { p.expected_genus(-2); }}},
    {"min_points", {[](PSS::Parameters& p) { p.min_points(19); }}},
    {"outlier_ratio", {[](PSS::Parameters& p) { p.outlier_ratio(1.9); }, [](PSS::Parameters& p) { p.outlier_ratio(-1); }, [=](PSS::Parameters& p) { p.outlier_ratio(nan); }}},
    {"max_relevant_point_visits", {[](PSS::Parameters& p) { p.max_relevant_point_visits(0); }}},
    {"orientation_step", {[](PSS::Parameters& p) { p.orientation_step(0); }}},
    {"max_orientation_points", {[](PSS::Parameters& p) { p.max_orientation_points(999); }}},
    {"max_spectral_points", {[](PSS::Parameters& p) { p.max_spectral_points(9); }}},
  };
  for(const auto& setting : bad)
    for(const Set& set : setting.second)
    {
      INFO(setting.first);
      PSS::Parameters p;
      const PSS::Parameters before = p;
      bool thrown = false;
      try { set(p); }
      catch(const PSS::Invalid_parameter& e)
      {
        thrown = true;
        const std::string what = e.what();
        INFO(what);
        CHECK(e.setting() == setting.first);
        CHECK(what.find(setting.first) != std::string::npos);
        CHECK(what.find("allowed") != std::string::npos);
      }
      CHECK(thrown);
      // the settings are left as they were
      CHECK(p.number_of_neighbors() == before.number_of_neighbors());
      CHECK(p.pruning_threshold() == before.pruning_threshold());
      CHECK(p.density_threshold() == before.density_threshold());
    }

  // an Invalid_parameter is a std::invalid_argument; the ends of the ranges are accepted
  CHECK_THROWS_AS(PSS::Parameters().number_of_neighbors(1), std::invalid_argument);
  CHECK_NOTHROW(PSS::Parameters().number_of_neighbors(3).number_of_geometry_neighbors(6).opposite_normal_threshold(-1)
                  .opposite_normal_threshold(0).pruning_threshold(0).ball_ratio(0).ball_ratio(1).max_chord_angle(180)
                  .facet_dead_zone(0).long_pair_gap_factor(0).expected_genus(-1).min_points(20).max_orientation_points(1000).max_spectral_points(10)
                  .normal_smoothing_weight(0).distance_weight(0).min_regions_per_pass(0).smoothing_passes(0)
                  .outlier_ratio(0).outlier_ratio(2));
}

TEST_CASE("Sphere: exactly six distance extremes, on the axes", "[features]")
{
  const Sample s = sphere(20000, 1.);
  Points points = to_points(s.points);
  Skeletonization sk(points);
  sk.set_options(PSS::Parameters().frame(PSS::Frame::World_AABB));
  sk.compute_hybrid_feature_points();
  std::size_t d_features = 0;
  for(std::size_t f = 0; f < sk.number_of_feature_points(); ++f)
  {
    if(!(sk.feature_point_kinds(f) & PSSI::D_kinds)) continue;
    ++d_features;
    const V p = to_v(points[sk.feature_point(f)]).normalized();
    const double best = (std::max)({std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
    CHECK(std::acos((std::min)(1., best)) * 180 / pi < 1.0);
  }
  CHECK(d_features == 6);
  double lo[3] = {1, 1, 1}, hi[3] = {0, 0, 0};
  for(std::size_t i = 0; i < points.size(); ++i)
    for(int a = 0; a < 3; ++a) { lo[a] = (std::min)(lo[a], sk.distance_field(i)[a]); hi[a] = (std::max)(hi[a], sk.distance_field(i)[a]); }
  for(int a = 0; a < 3; ++a) { CHECK(lo[a] == 0.); CHECK(hi[a] == 1.); }
}

TEST_CASE("Sphere: mean curvature -1/R and outward normals", "[features][normals]")
{
  const double R = 2;
  const Sample s = sphere(20000, R);
  Points points = to_points(s.points);
  Skeletonization sk(points);
  sk.compute_hybrid_feature_points();
  std::size_t outward = 0;
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    CHECK(sk.mean_curvature(i) == Approx(-1 / R).epsilon(0.01));
    if(to_v(sk.normal(i)).dot(s.normals[i]) > std::cos(10 * pi / 180)) ++outward;
  }
  CHECK(double(outward) >= 0.995 * double(points.size()));
}

TEST_CASE("Jet fits made before the orientation give the curvatures of fits made after it", "[features]")
{
  // A flat ellipsoid, thinner than a neighbourhood at its rim: there, patches drop the
  // neighbours of the other sheet and must be fitted again; elsewhere the early fit is taken,
  // with the sign of the oriented normal.
  const double c = 0.15;
  const std::size_t no_point = std::size_t(-1);
  const Sample unit = sphere(6000, 1.);
  Sample s;
  for(std::size_t i = 0; i < unit.points.size(); ++i)
  {
    const V& p = unit.points[i];
    s.points.push_back(V(p[0], p[1], c * p[2]));
    s.normals.push_back(V(p[0], p[1], p[2] / c).normalized());
  }
  Analytic_setup setup(s);
  for(std::size_t i = 0; i < setup.oriented.size(); i += 97) setup.oriented[i] = 0;
  const std::size_t k_geom = 18;
  const PSSI::Neighbor_lists neighbors = setup.neighbor_lists(k_geom - 1);

  PSSI::Full_patch_jet_fits<K> none, prefits;
#ifdef CGAL_LINKED_WITH_TBB
  PSSI::fit_jets_on_full_patches<CGAL::Parallel_tag>(setup.points, neighbors, k_geom, prefits);
#else
  PSSI::fit_jets_on_full_patches<CGAL::Sequential_tag>(setup.points, neighbors, k_geom, prefits);
#endif
  REQUIRE(prefits.h.size() == setup.points.size());
  std::vector<double> after, early;
  std::vector<char> after_valid, early_valid;
  PSSI::compute_mean_curvatures<CGAL::Sequential_tag>(setup.points, setup.normals, setup.oriented, neighbors, k_geom,
                                                      K(), none, after, after_valid);
  PSSI::compute_mean_curvatures<CGAL::Sequential_tag>(setup.points, setup.normals, setup.oriented, neighbors, k_geom,
                                                      K(), prefits, early, early_valid);
  CHECK(early == after);
  CHECK(early_valid == after_valid);

  // both branches occur: patches that lose a neighbour of the other sheet (not only one
  // without an oriented normal), and early fits taken with normals of both signs
  std::size_t other_sheet = 0, unoriented_only = 0, opposed = 0, aligned = 0;
  std::size_t an_opposed = no_point, an_aligned = no_point;
  for(std::size_t i = 0; i < setup.points.size(); ++i)
  {
    if(!setup.oriented[i]) continue;
    const std::size_t* nb = neighbors.begin(i);
    const bool sheet = std::any_of(nb, nb + k_geom - 1, [&](std::size_t q)
                                   { return setup.oriented[q] && setup.normals[q].dot(setup.normals[i]) <= 0; });
    const bool unoriented = std::any_of(nb, nb + k_geom - 1, [&](std::size_t q) { return !setup.oriented[q]; });
    if(sheet) ++other_sheet;
    else if(unoriented) ++unoriented_only;
    else if(to_v(prefits.normal[i]).dot(setup.normals[i]) < 0) { ++opposed; an_opposed = i; }
    else { ++aligned; an_aligned = i; }
  }
  CAPTURE(other_sheet, unoriented_only, opposed, aligned);
  CHECK(other_sheet > 100);
  CHECK(opposed > 100);
  CHECK(aligned > 100);

  // the early fits are really taken: a changed early fit changes the curvature, with its sign
  REQUIRE(an_opposed != no_point);
  REQUIRE(an_aligned != no_point);
  PSSI::Full_patch_jet_fits<K> changed = prefits;
  changed.h[an_opposed] += 1;
  changed.h[an_aligned] += 1;
  std::vector<double> from_changed;
  std::vector<char> changed_valid;
  PSSI::compute_mean_curvatures<CGAL::Sequential_tag>(setup.points, setup.normals, setup.oriented, neighbors, k_geom,
                                                      K(), changed, from_changed, changed_valid);
  CHECK(from_changed[an_aligned] == Approx(after[an_aligned] + 1));
  CHECK(from_changed[an_opposed] == Approx(after[an_opposed] - 1));
}

namespace {

template <class Tag>
void check_concurrency_helpers()
{
  std::atomic<int> count{0};
  PSSI::run_concurrently<Tag>([&] { ++count; },
                              [&] { PSSI::parallel_for<Tag>(1000, [&](std::size_t) { ++count; }); });
  CHECK(count == 1001);
  CHECK_THROWS_AS(PSSI::run_concurrently<Tag>([] { throw std::runtime_error("f"); }, [] {}), std::runtime_error);
  CHECK_THROWS_AS(PSSI::run_concurrently<Tag>([] {}, [] { throw std::runtime_error("g"); }), std::runtime_error);
}

} // namespace

TEST_CASE("run_concurrently runs both functions once and passes exceptions on", "[parallel]")
{
  check_concurrency_helpers<CGAL::Sequential_tag>();
#ifdef CGAL_LINKED_WITH_TBB
  check_concurrency_helpers<CGAL::Parallel_tag>();
#endif
}

TEST_CASE("Ellipsoid: the curvature extremes include the tips", "[features]")
{
  Sample s = sphere(20000, 1.);
  for(V& p : s.points) p = V(3 * p[0], 2 * p[1], p[2]);
  Points points = to_points(s.points);
  Skeletonization sk(points);
  sk.compute_hybrid_feature_points();
  bool tip[2] = {false, false};
  for(std::size_t f = 0; f < sk.number_of_feature_points(); ++f)
  {
    if(!(sk.feature_point_kinds(f) & PSSI::H_min)) continue;
    const V p = to_v(points[sk.feature_point(f)]);
    for(int side = 0; side < 2; ++side)
    {
      const V tip_direction(side == 0 ? 1 : -1, 0, 0);
      if(std::acos((std::min)(1., p.normalized().dot(tip_direction))) < 5 * pi / 180) tip[side] = true;
    }
  }
  CHECK(tip[0]);
  CHECK(tip[1]);
}

TEST_CASE("The tree's subset: every step-th point from 10 000 points on, at most the cap", "[normals]")
{
  CHECK(PSSI::orientation_subset(9999, 2, 250000).size() == 9999);
  const auto half = PSSI::orientation_subset(20000, 2, 250000);
  REQUIRE(half.size() == 10000);
  for(std::size_t j = 0; j < half.size(); ++j) CHECK(half[j] == 2 * j + 1);
  CHECK(PSSI::orientation_subset(1000000, 2, 250000).size() == 250000);
  CHECK(PSSI::orientation_subset(1000000, 1, 250000).size() == 250000);
  CHECK(PSSI::orientation_subset(100000, 1, 250000).size() == 100000);
  CHECK(PSS::Parameters().orientation_step() == 1);
}

TEST_CASE("Torus: outward normals, with the tree on every point or on a subset", "[normals]")
{
  const Sample s = torus(20000, 3, 1);
  Points points = to_points(s.points);
  // (1, 250000), the default: the tree on every point; (2, 250000): on every second point;
  // (1, 2000): on a tenth of the points; propagation the rest
  const auto setting = GENERATE(std::make_pair(std::size_t(1), std::size_t(250000)),
                                std::make_pair(std::size_t(2), std::size_t(250000)),
                                std::make_pair(std::size_t(1), std::size_t(2000)));
  CAPTURE(setting.first, setting.second);
  Skeletonization sk(points);
  sk.set_options(PSS::Parameters().orientation_step(setting.first).max_orientation_points(setting.second));
  sk.estimate_normals();
  CHECK(sk.statistics().unoriented_normals == 0);
  std::size_t outward = 0;
  for(std::size_t i = 0; i < points.size(); ++i)
    if(to_v(sk.normal(i)).dot(s.normals[i]) > std::cos(10 * pi / 180)) ++outward;
  CHECK(double(outward) >= 0.995 * double(points.size()));
}

TEST_CASE("An orientation flipped on part of a torus is mended at its seams", "[normals]")
{
  // CGAL's tree can hop between two parts close together and flip the far one: here the half
  // x > 0.3 of a torus is flipped, which leaves two seams across the tube
  const Sample s = torus(6000, 3, 1);
  Analytic_setup setup(s);
  const PSSI::Neighbor_lists lists = setup.neighbor_lists(17);
  std::vector<V> normals = s.normals;
  std::size_t flipped_half = 0;
  for(std::size_t i = 0; i < normals.size(); ++i)
    if(s.points[i].x() > 0.3) { normals[i] = -normals[i]; ++flipped_half; }
  REQUIRE(flipped_half > normals.size() / 3);
  const std::size_t mended = PSSI::repair_orientation_seams(setup.positions, lists, setup.oriented, normals);
  CHECK(mended >= flipped_half - flipped_half / 100);
  CHECK(mended <= flipped_half + flipped_half / 100);
  PSSI::orient_objects_outwards(setup.positions, lists, setup.oriented, normals);
  std::size_t outward = 0;
  for(std::size_t i = 0; i < normals.size(); ++i)
    if(normals[i].dot(s.normals[i]) > 0) ++outward;
  CHECK(outward == normals.size());

  // consistent normals, exact or off by up to 30 degrees, are left as they are
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for(double tilt : {0., std::tan(30 * pi / 180) / std::sqrt(3.)})
  {
    std::vector<V> noisy = s.normals;
    for(V& n : noisy) n = (n + tilt * V(u(rng), u(rng), u(rng))).normalized();
    CAPTURE(tilt);
    CHECK(PSSI::repair_orientation_seams(setup.positions, lists, setup.oriented, noisy) == 0);
  }
}

TEST_CASE("Normal optimisation leaves constant normals unchanged", "[normals]")
{
  Sample s;
  CGAL::Random rng(11);
  for(int i = 0; i < 2000; ++i)
  {
    s.points.push_back(V(rng.get_double(0, 10), rng.get_double(0, 10), 0));
    s.normals.push_back(V(0, 0, 1));
  }
  Analytic_setup setup(s);
  const PSSI::Neighbor_lists lists = setup.neighbor_lists(8);
  std::vector<std::size_t> all(s.points.size());
  std::iota(all.begin(), all.end(), std::size_t(0));
  for(auto mode : {PSS::Normal_optimization::Coupled, PSS::Normal_optimization::Local})
  {
    for(double lambda : {0., 1.2})
    {
      const auto result = PSSI::optimize_normals<CGAL::Sequential_tag>(setup.positions, setup.normals, setup.oriented,
                                                                       all, lists, 8, lambda, mode);
      double worst = 0;
      for(std::size_t i = 0; i < all.size(); ++i) worst = (std::max)(worst, (result.normals[i] - setup.normals[i]).norm());
      CHECK(worst < 1e-12);
    }
  }
}

TEST_CASE("Normal optimisation reduces the error on a noisy sphere", "[normals]")
{
  const Sample s = sphere(3000, 1.);
  Analytic_setup setup(s);
  CGAL::Random rng(12);
  std::vector<V> noisy(s.normals.size());
  double input_error = 0;
  for(std::size_t i = 0; i < noisy.size(); ++i)
  {
    // Gaussian noise per component (Box-Muller), sigma 0.15 (about 10 degrees)
    V g;
    for(int a = 0; a < 3; ++a)
    {
      const double u1 = rng.get_double(1e-12, 1), u2 = rng.get_double(0, 1);
      g[a] = 0.15 * std::sqrt(-2 * std::log(u1)) * std::cos(2 * pi * u2);
    }
    noisy[i] = (s.normals[i] + g).normalized();
    input_error += PSSI::angle_between_unit(noisy[i], s.normals[i]);
  }
  input_error /= double(noisy.size());
  const PSSI::Neighbor_lists lists = setup.neighbor_lists(8);
  std::vector<std::size_t> all(s.points.size());
  std::iota(all.begin(), all.end(), std::size_t(0));
  for(auto mode : {PSS::Normal_optimization::Coupled, PSS::Normal_optimization::Local})
  {
    const auto result = PSSI::optimize_normals<CGAL::Sequential_tag>(setup.positions, noisy, setup.oriented, all, lists, 8, 1.2, mode);
    double error = 0;
    for(std::size_t i = 0; i < noisy.size(); ++i) error += PSSI::angle_between_unit(result.normals[i], s.normals[i]);
    error /= double(noisy.size());
    INFO("input error " << input_error * 180 / pi << " degrees, after " << error * 180 / pi);
    CHECK(error <= 0.6 * input_error);
  }
}

TEST_CASE("Coupled normal optimisation agrees with a dense solve", "[normals]")
{
  const Sample s = sphere(500, 1.);
  Analytic_setup setup(s);
  CGAL::Random rng(13);
  std::vector<V> noisy(s.normals.size());
  for(std::size_t i = 0; i < noisy.size(); ++i)
    noisy[i] = (s.normals[i] + 0.2 * V(rng.get_double(-1, 1), rng.get_double(-1, 1), rng.get_double(-1, 1))).normalized();
  const PSSI::Neighbor_lists lists = setup.neighbor_lists(8);
  const double lambda = 1.2;
  const auto lw = PSSI::compute_laplacian_weights<CGAL::Sequential_tag>(setup.positions, noisy, setup.oriented, lists, 8);
  const Eigen::Index n = Eigen::Index(noisy.size());
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n, n), N(n, 3);
  for(Eigen::Index i = 0; i < n; ++i)
  {
    N.row(i) = noisy[std::size_t(i)].transpose();
    L(i, i) = lw.degree[std::size_t(i)];
    for(std::size_t s2 = 0; s2 < lw.k; ++s2)
    {
      const std::size_t q = lw.neighbor[std::size_t(i) * lw.k + s2];
      if(q == PSSI::no_index) break;
      L(i, Eigen::Index(q)) -= lw.weight[std::size_t(i) * lw.k + s2];
    }
  }
  const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(n, n) + lambda * L.transpose() * L;
  const Eigen::MatrixXd X = A.ldlt().solve(N);
  std::vector<std::size_t> all(noisy.size());
  std::iota(all.begin(), all.end(), std::size_t(0));
  const auto result = PSSI::optimize_normals<CGAL::Sequential_tag>(setup.positions, noisy, setup.oriented, all, lists, 8, lambda,
                                                                   PSS::Normal_optimization::Coupled);
  // A's eigenvalues are >= 1, so |x - x*| <= |residual| <= 1e-6 |N| per column (|N| = sqrt(n)
  // at most), and renormalising a vector of length >= 0.1 at most multiplies that by 20.
  double worst = 0;
  for(Eigen::Index i = 0; i < n; ++i)
    worst = (std::max)(worst, (result.normals[std::size_t(i)] - V(X.row(i).transpose()).normalized()).norm());
  CHECK(worst < 20 * 1e-6 * std::sqrt(double(n)));
  CHECK(result.residual <= 1e-6);
}

TEST_CASE("Relevant facets follow the signs of the normal", "[relevant]")
{
  CHECK(PSSI::relevant_facets(V(0.6, -0.8, 0), 0.05) == Eigen::Vector3i(1, -1, 0));
  CHECK(PSSI::relevant_facets(V(0, 0, 1), 0.05) == Eigen::Vector3i(0, 0, 1));
  CHECK(PSSI::relevant_facets(V(1, 1, 1).normalized(), 0.05) == Eigen::Vector3i(1, 1, 1));
  CHECK(PSSI::relevant_facets(V(0.03, 0, -1).normalized(), 0.05) == Eigen::Vector3i(0, 0, -1));
  CHECK(PSSI::relevant_facets(V(0.03, 0, -1).normalized(), 0.) == Eigen::Vector3i(1, 0, -1));
}

TEST_CASE("Condition (2) by plane distances equals the orthant test", "[relevant]")
{
  // box [0,1]^3; the relevant facet of axis a is hi_a for nu_a > 0 (distance 1 - u_a) and
  // lo_a for nu_a < 0 (distance u_a)
  CGAL::Random rng(14);
  for(int trial = 0; trial < 10000; ++trial)
  {
    const V p(rng.get_double(0, 1), rng.get_double(0, 1), rng.get_double(0, 1));
    const V f(rng.get_double(0, 1), rng.get_double(0, 1), rng.get_double(0, 1));
    const V nu = V(rng.get_double(-1, 1), rng.get_double(-1, 1), rng.get_double(-1, 1)).normalized();
    const Eigen::Vector3i facets = PSSI::relevant_facets(nu, 0.05);
    bool by_distance = true;
    for(int a = 0; a < 3; ++a)
    {
      if(facets[a] > 0) by_distance = by_distance && (1 - p[a] > 1 - f[a]);
      if(facets[a] < 0) by_distance = by_distance && (p[a] > f[a]);
    }
    CHECK(by_distance == PSSI::behind_relevant_facets(p, f, facets));
  }
}

TEST_CASE("Neighbour queries on a lattice equal brute force, ties to the smaller index", "[neighbors]")
{
  // a 12 x 10 x 8 grid in shuffled order: a lattice point has 6 neighbours at distance 1 and
  // a cell centre 8 corners at one distance, so ties decide most answers
  std::vector<V> grid;
  for(int x = 0; x < 12; ++x)
    for(int y = 0; y < 10; ++y)
      for(int z = 0; z < 8; ++z) grid.push_back(V(x, y, z));
  CGAL::Random rng(21);
  for(std::size_t i = grid.size() - 1; i > 0; --i) std::swap(grid[i], grid[std::size_t(rng.get_int(0, int(i) + 1))]);
  const Points points = to_points(grid);
  const PSSI::Neighbor_search<K> search(points);
  std::vector<V> queries;
  for(int i = 0; i < 300; ++i) queries.push_back(grid[std::size_t(rng.get_int(0, int(grid.size())))]);
  for(int i = 0; i < 300; ++i) queries.push_back(V(rng.get_int(0, 11), rng.get_int(0, 9), rng.get_int(0, 7)) + V(0.5, 0.5, 0.5));
  for(int i = 0; i < 300; ++i) queries.push_back(V(rng.get_double(-30, 40), rng.get_double(-30, 40), rng.get_double(-30, 40)));
  std::size_t mismatches = 0, bad_bounds = 0, bad_lists = 0;
  std::vector<std::size_t> list;
  for(const V& q : queries)
  {
    std::vector<std::pair<double, std::size_t> > by_distance;
    for(std::size_t i = 0; i < grid.size(); ++i) by_distance.emplace_back((grid[i] - q).squaredNorm(), i);
    std::sort(by_distance.begin(), by_distance.end());
    const K::Point_3 p(q[0], q[1], q[2]);
    if(search.nearest(p) != by_distance[0].second) ++mismatches;
    const double d = std::sqrt(by_distance[0].first);
    const double bound = search.nearest_distance_lower_bound(p, 0.25);
    if(!(bound <= d && bound >= d / 1.25 - 1e-12)) ++bad_bounds;
    // k nearest of q, and of the nearest lattice point without itself
    search.k_nearest(p, 13, list);
    for(std::size_t j = 0; j < 13; ++j) if(list.size() != 13 || list[j] != by_distance[j].second) { ++bad_lists; break; }
    const std::size_t self = by_distance[0].second;
    search.k_nearest_of(self, 13, list);
    std::vector<std::pair<double, std::size_t> > others;
    for(std::size_t i = 0; i < grid.size(); ++i)
      if(i != self) others.emplace_back((grid[i] - grid[self]).squaredNorm(), i);
    std::sort(others.begin(), others.end());
    for(std::size_t j = 0; j < 13; ++j) if(list.size() != 13 || list[j] != others[j].second) { ++bad_lists; break; }
  }
  CHECK(mismatches == 0);
  CHECK(bad_bounds == 0);
  CHECK(bad_lists == 0);
}

TEST_CASE("On a lattice sphere, the relevant point search equals a brute-force argmin with ties", "[relevant]")
{
  // the integer points within 1/2 of a sphere of radius 8, in shuffled order, with radial
  // normals, in the axis-aligned frame: mirror images have equal distances and equal
  // normal products, and points lie exactly on the orthant boundaries, so that the answer
  // often rests on the tie rule (the smaller index)
  Sample s;
  for(int x = -9; x <= 9; ++x)
    for(int y = -9; y <= 9; ++y)
      for(int z = -9; z <= 9; ++z)
      {
        const V p(x, y, z);
        if(std::abs(p.norm() - 8) >= 0.5) continue;
        s.points.push_back(p);
        s.normals.push_back(p.normalized());
      }
  CGAL::Random rng(5);
  for(std::size_t i = s.points.size() - 1; i > 0; --i)
  {
    const std::size_t j = std::size_t(rng.get_int(0, int(i) + 1));
    std::swap(s.points[i], s.points[j]);
    std::swap(s.normals[i], s.normals[j]);
  }
  Analytic_setup setup(s);
  setup.frame.origin = V::Zero();
  setup.frame.axes = Eigen::Matrix3d::Identity();
  setup.frame.lo = V(-9, -9, -9);
  setup.frame.hi = V(9, 9, 9);
  for(auto rule : {PSS::Relevant_point_rule::Ray_tube, PSS::Relevant_point_rule::Paper_nearest})
  {
    CAPTURE(int(rule));
    PSSI::Relevant_point_settings settings;
    settings.rule = rule;
    settings.spacing = setup.spacing;
    settings.tube_radius = 2 * setup.spacing;
    PSSI::Relevant_point_finder<K> finder(*setup.search, setup.positions, setup.normals, setup.oriented, setup.frame, settings, K());
    std::size_t checked = 0, found = 0, tied = 0, wrong = 0;
    for(std::size_t f = 0; f < setup.positions.size(); ++f)
    {
      const V nf = setup.normals[f];
      const Eigen::Vector3i facets = PSSI::relevant_facets(setup.frame.direction(nf), settings.dead_zone);
      if(facets.isZero()) continue;
      const V uf = setup.frame.coordinates(setup.positions[f]);
      std::size_t best = PSSI::no_index, ties = 0;
      double best_d2 = 1e300;
      for(std::size_t p = 0; p < setup.positions.size(); ++p)
      {
        if(!finder.admissible(f, p, nf, uf, facets)) continue;
        if(rule == PSS::Relevant_point_rule::Ray_tube && !finder.in_tube(f, p, nf)) continue;
        const double d2 = (setup.positions[p] - setup.positions[f]).squaredNorm();
        if(d2 < best_d2) { best_d2 = d2; best = p; ties = 0; }
        else if(d2 == best_d2) ++ties;
      }
      PSSI::Feature_pair pair;
      if(rule == PSS::Relevant_point_rule::Ray_tube) finder.find_on_ray(f, nf, pair);
      else finder.find_nearest(f, nf, std::numeric_limits<double>::max(), pair);
      if(pair.relevant != best) ++wrong;
      ++checked;
      if(best != PSSI::no_index) ++found;
      if(ties > 0) ++tied;
    }
    INFO(checked << " features, " << found << " with a relevant point, " << tied << " of them tied");
    CHECK(wrong == 0);
    CHECK(found > checked / 2);
    CHECK(tied > found / 4);
  }
}

TEST_CASE("The relevant point search equals a brute-force argmin", "[relevant]")
{
  const Sample s = open_cylinder(8000, 1, 6);
  Analytic_setup setup(s);
  for(auto rule : {PSS::Relevant_point_rule::Ray_tube, PSS::Relevant_point_rule::Paper_nearest})
  {
    PSSI::Relevant_point_settings settings;
    settings.rule = rule;
    settings.spacing = setup.spacing;
    settings.tube_radius = 2 * setup.spacing;
    PSSI::Relevant_point_finder<K> finder(*setup.search, setup.positions, setup.normals, setup.oriented, setup.frame, settings, K());
    for(std::size_t f = 0; f < 200 * 37; f += 37)
    {
      const V nf = setup.normals[f];
      const Eigen::Vector3i facets = PSSI::relevant_facets(setup.frame.direction(nf), settings.dead_zone);
      const V uf = setup.frame.coordinates(setup.positions[f]);
      std::size_t best = PSSI::no_index;
      double best_d = 1e300;
      for(std::size_t p = 0; p < setup.positions.size(); ++p)
      {
        if(!finder.admissible(f, p, nf, uf, facets)) continue;
        if(rule == PSS::Relevant_point_rule::Ray_tube && !finder.in_tube(f, p, nf)) continue;
        const double d = (setup.positions[p] - setup.positions[f]).norm();
        if(d < best_d) { best_d = d; best = p; }
      }
      PSSI::Feature_pair pair;
      if(rule == PSS::Relevant_point_rule::Ray_tube) finder.find_on_ray(f, nf, pair);
      else finder.find_nearest(f, nf, std::numeric_limits<double>::max(), pair);
      CHECK(pair.relevant == best);
    }
  }
}

TEST_CASE("Cylinder with analytic normals: the ray tube removes the bias of the nearest rule", "[relevant]")
{
  const double r = 1;
  const Sample s = open_cylinder(8000, r, 6);
  Analytic_setup setup(s);
  std::vector<std::size_t> features;
  std::vector<V> feature_normals;
  for(std::size_t i = 0; i < s.points.size(); i += 16)
    if(s.points[i][2] > 1.5 * r && s.points[i][2] < 6 - 1.5 * r) { features.push_back(i); feature_normals.push_back(s.normals[i]); }
  auto offsets = [&](PSS::Relevant_point_rule rule, PSS::Centroid_rule centroid_rule)
  {
    PSSI::Relevant_point_settings settings;
    settings.rule = rule;
    settings.spacing = setup.spacing;
    settings.tube_radius = 2 * setup.spacing;
    const auto pairs = PSSI::compute_relevant_points<CGAL::Sequential_tag>(*setup.search, setup.positions, setup.normals,
                                                                           setup.oriented, features, feature_normals,
                                                                           setup.frame, settings, K());
    std::vector<double> d;
    for(std::size_t i = 0; i < features.size(); ++i)
    {
      const auto& pair = pairs.pairs[i];
      REQUIRE(pair.relevant != PSSI::no_index);
      const double step = 0.5 * pair.length;
      const V c = centroid_rule == PSS::Centroid_rule::Shift
                    ? V(setup.positions[pair.feature] - step * feature_normals[i])
                    : V(0.5 * (setup.positions[pair.feature] + setup.positions[pair.relevant]));
      d.push_back(std::hypot(c[0], c[1]) / r);
    }
    return d;
  };
  auto mean = [](const std::vector<double>& d) { return std::accumulate(d.begin(), d.end(), 0.) / double(d.size()); };
  const auto tube = offsets(PSS::Relevant_point_rule::Ray_tube, PSS::Centroid_rule::Shift);
  CHECK(mean(tube) <= 0.02);
  CHECK(*std::max_element(tube.begin(), tube.end()) <= 0.05);
  CHECK(mean(offsets(PSS::Relevant_point_rule::Paper_nearest, PSS::Centroid_rule::Shift)) == Approx(0.13).margin(0.02));
  CHECK(mean(offsets(PSS::Relevant_point_rule::Paper_nearest, PSS::Centroid_rule::Midpoint)) == Approx(0.50).margin(0.03));
}

namespace {

// the centroids of a sample of the cylinder of radius r along z, z in [0, length] (normals
// estimated), and their distances to its axis
struct Cylinder_centroids
{
  std::size_t count;
  Axis_error error;
};

Cylinder_centroids cylinder_centroids(const Sample& s, double r, double length)
{
  Points points = to_points(s.points);
  Skeletonization sk(points);
  sk.shift_feature_points();
  return {sk.number_of_centroids(), axis_error(centroids_of(sk), {{V(0, 0, 0), V(0, 0, length), r}}, r)};
}

} // namespace

TEST_CASE("Pipeline normals: centroids of a cylinder lie on its axis", "[centroids]")
{
  const Cylinder_centroids c = cylinder_centroids(open_cylinder(10000, 1, 8), 1, 8);
  INFO("cylinder: " << c.count << " centroids, mean " << c.error.mean << " r, max " << c.error.max << " r");
  CHECK(c.count > 200);
  CHECK(c.error.mean < 0.05);
}

TEST_CASE("Long pairs fill the gaps between the centroids of a thin cylinder", "[centroids]")
{
  // 1 000 points on a cylinder of radius 1 and length 20, about 2.8 spacings in radius: the
  // long-pair rule rejects about half of the pairs, and the rest leave stretches of the axis
  // without a centroid
  const double r = 1, length = 20;
  Points points = to_points(open_cylinder(1000, r, length, 3).points);
  auto largest_gap = [](std::vector<V> c) {
    std::sort(c.begin(), c.end(), [](const V& a, const V& b) { return a[2] < b[2]; });
    double gap = 0;
    for(std::size_t i = 1; i < c.size(); ++i) gap = (std::max)(gap, c[i][2] - c[i - 1][2]);
    return gap;
  };
  Skeletonization paper_rule(points);
  paper_rule.set_options(PSS::Parameters().long_pair_gap_factor(0));
  paper_rule.shift_feature_points();
  Skeletonization filled(points);
  filled.shift_feature_points();
  const PSS::Statistics& a = paper_rule.statistics();
  const PSS::Statistics& b = filled.statistics();
  const double gap_before = largest_gap(centroids_of(paper_rule)), gap_after = largest_gap(centroids_of(filled));
  const Axis_error e = axis_error(centroids_of(filled), {{V(0, 0, 0), V(0, 0, length), r}}, r);
  INFO(a.centroids << " centroids, largest gap " << gap_before << "; with the long pairs in gaps " << b.centroids
       << " (" << b.pairs_kept_in_gaps << " kept), largest gap " << gap_after << ", mean error " << e.mean << " r");
  CHECK(a.pairs_kept_in_gaps == 0);
  CHECK(b.pairs_kept_in_gaps > 0);
  // the kept pairs are long pairs, and only they are added
  CHECK(b.pairs_rejected_long + b.pairs_kept_in_gaps == a.pairs_rejected_long);
  CHECK(b.centroids == a.centroids + b.pairs_kept_in_gaps);
  CHECK(gap_before > r);
  CHECK(gap_after < gap_before);
  CHECK(e.mean < 0.15);
}

TEST_CASE("Pipeline normals: no centroid of a capped cylinder strays from the axis", "[centroids]")
{
  const Cylinder_centroids c = cylinder_centroids(capped_cylinder(10000, 1, 10), 1, 10);
  INFO("capped cylinder: " << c.count << " centroids, mean " << c.error.mean << " r, max " << c.error.max << " r");
  CHECK(c.count > 200);
  CHECK(c.error.max <= 0.1);
}

TEST_CASE("Pipeline normals: centroids of a torus lie on its core circle", "[centroids]")
{
  const Sample s = torus(20000, 3, 1);
  Points points = to_points(s.points);
  Skeletonization sk(points);
  sk.shift_feature_points();
  const Axis_error e = axis_error(centroids_of(sk), circle_axis(3, 1), 1);
  INFO("torus: " << sk.number_of_centroids() << " centroids, mean " << e.mean << " r, max " << e.max << " r");
  CHECK(sk.number_of_centroids() > 200);
  CHECK(e.mean < 0.1);
}

TEST_CASE("Pipeline normals: centroids of a Y lie on its three axes", "[centroids]")
{
  const std::vector<Capsule> arms = y_arms(1, 6, 6, 6);
  const Sample s = capsule_union(arms, 20000);
  Points points = to_points(s.points);
  Skeletonization sk(points);
  sk.shift_feature_points();
  const Axis_error e = axis_error(centroids_of(sk), arms, 1);
  INFO("Y: " << sk.number_of_centroids() << " centroids, mean " << e.mean << " r, max " << e.max << " r");
  CHECK(sk.number_of_centroids() > 300);
  CHECK(e.mean < 0.1);
  // every arm has centroids
  std::size_t per_arm[3] = {0, 0, 0};
  for(const V& c : centroids_of(sk))
  {
    std::size_t best = 0;
    for(std::size_t a = 1; a < 3; ++a)
      if(distance_to_segment(c, arms[a].a, arms[a].b) < distance_to_segment(c, arms[best].a, arms[best].b)) best = a;
    ++per_arm[best];
  }
  for(std::size_t a = 0; a < 3; ++a) CHECK(per_arm[a] > 50);
}

TEST_CASE("A rotation and a scale map the centroids by the same similarity", "[centroids][invariance]")
{
  const Sample s = elliptic_cylinder(8000, 1, 0.7, 6);
  Points points = to_points(s.points);
  Skeletonization sk(points);
  sk.shift_feature_points();
  const std::vector<V> original = centroids_of(sk);

  const Eigen::Matrix3d R = random_rotation(15);
  const double scale = 1000;
  const V t(5, -3, 2);
  Points moved;
  for(const V& p : s.points) { const V q = scale * (R * p) + t; moved.emplace_back(q[0], q[1], q[2]); }
  Skeletonization sk2(moved);
  sk2.shift_feature_points();
  std::vector<V> mapped;
  for(const V& c : original) mapped.push_back(scale * (R * c) + t);
  const double diag = test_support::bbox_diagonal(moved);
  CHECK(sk2.number_of_centroids() == sk.number_of_centroids());
  CHECK(test_support::hausdorff(mapped, centroids_of(sk2)) <= 1e-6 * diag);
}

TEST_CASE("hand.off: every centroid lies inside the mesh", "[centroids][real]")
{
  const test_support::Mesh mesh = test_support::read_mesh("hand.off");
  Points points = test_support::sample_mesh(mesh, 20000);
  Skeletonization sk(points);
  sk.shift_feature_points();
  CGAL::Side_of_triangle_mesh<test_support::Mesh, K> inside(mesh);
  std::size_t outside = 0;
  for(std::size_t c = 0; c < sk.number_of_centroids(); ++c)
    if(inside(sk.centroid(c)) != CGAL::ON_BOUNDED_SIDE) ++outside;
  INFO(sk.number_of_centroids() << " centroids, " << outside << " outside");
  CHECK(sk.number_of_centroids() > 100);
  CHECK(outside == 0);
}

TEST_CASE("Sequential and parallel runs, kernels and ranges give the same centroids", "[centroids][generic]")
{
  const std::vector<Capsule> arms = y_arms(1, 5, 4, 3);
  const Sample s = capsule_union(arms, 8000);
  Points points = to_points(s.points);
  const Points copy = points;
  Skeletonization sequential(points);
  sequential.shift_feature_points();
  const std::vector<V> reference = centroids_of(sequential);
  CHECK(points == copy);  // the input is never modified

  CGAL::Hybrid_feature_point_skeletonization<Points> parallel(points);
  parallel.shift_feature_points();
  REQUIRE(parallel.number_of_centroids() == reference.size());
  for(std::size_t c = 0; c < reference.size(); ++c) CHECK(to_v(parallel.centroid(c)) == reference[c]);
  // the parallel run fits its jets while the normals are oriented (fit_jets_alongside)
  std::size_t same_curvature = 0;
  for(std::size_t i = 0; i < points.size(); ++i)
    if(parallel.mean_curvature(i) == sequential.mean_curvature(i)) ++same_curvature;
  CHECK(same_curvature == points.size());

  typedef CGAL::Simple_cartesian<double> SC;
  std::vector<SC::Point_3> sc_points;
  for(const V& p : s.points) sc_points.emplace_back(p[0], p[1], p[2]);
  CGAL::Hybrid_feature_point_skeletonization<std::vector<SC::Point_3> > sc(sc_points);
  sc.shift_feature_points();
  REQUIRE(sc.number_of_centroids() == reference.size());
  for(std::size_t c = 0; c < reference.size(); ++c)
  {
    const SC::Point_3 p = sc.centroid(c);
    CHECK((V(p.x(), p.y(), p.z()) - reference[c]).norm() < 1e-9);
  }

  CGAL::Point_set_3<K::Point_3> point_set;
  for(const auto& p : points) point_set.insert(p);
  CGAL::Hybrid_feature_point_skeletonization<CGAL::Point_set_3<K::Point_3> > ps(point_set);
  ps.shift_feature_points();
  REQUIRE(ps.number_of_centroids() == reference.size());
  for(std::size_t c = 0; c < reference.size(); ++c) CHECK(to_v(ps.centroid(c)) == reference[c]);

  const std::vector<Point_with_normal> with_normals = with_normals_of(s);
  CGAL::Hybrid_feature_point_skeletonization<std::vector<Point_with_normal>, K, Point_of_pair> given(with_normals, Point_of_pair());
  given.set_input_normals(Normal_of_pair());
  given.shift_feature_points();
  CHECK(given.statistics().normals_from_input);
  CHECK(given.number_of_centroids() > 100);
  CHECK(axis_error(reference, arms, 1).mean < 0.1);
}

TEST_CASE("Input normals of random sign: oriented again, the same curvatures with both tags", "[features][generic]")
{
  const Sample s = capsule_union(y_arms(1, 5, 4, 3), 8000);
  const std::vector<Point_with_normal> with_normals = with_normals_of(s, 3);
  CGAL::Hybrid_feature_point_skeletonization<std::vector<Point_with_normal>, K, Point_of_pair, CGAL::Sequential_tag>
    sequential(with_normals, Point_of_pair());
  CGAL::Hybrid_feature_point_skeletonization<std::vector<Point_with_normal>, K, Point_of_pair> parallel(with_normals, Point_of_pair());
  sequential.set_input_normals(Normal_of_pair());
  parallel.set_input_normals(Normal_of_pair());
  sequential.compute_hybrid_feature_points();
  parallel.compute_hybrid_feature_points();
  CHECK(sequential.statistics().input_normals_reoriented);
  CHECK(parallel.statistics().input_normals_reoriented);
  std::size_t same = 0, outward = 0;
  for(std::size_t i = 0; i < with_normals.size(); ++i)
  {
    if(parallel.mean_curvature(i) == sequential.mean_curvature(i)) ++same;
    if(to_v(parallel.normal(i)).dot(s.normals[i]) > 0.9) ++outward;
  }
  CHECK(same == with_normals.size());
  CHECK(double(outward) >= 0.99 * double(with_normals.size()));
  CHECK(parallel.number_of_feature_points() == sequential.number_of_feature_points());
}

TEST_CASE("Bad input gives a clear exception", "[input]")
{
  auto code_of = [](const Points& points) -> int
  {
    Skeletonization sk(points);
    try { sk.shift_feature_points(); }
    catch(const PSS::Invalid_input& e) { return int(e.code()); }
    return -1;
  };
  const Sample s = sphere(1000, 1.);
  Points points = to_points(s.points);
  CHECK(code_of(Points(points.begin(), points.begin() + 40)) == int(PSS::Invalid_input::Too_few_points));
  Points with_nan = points;
  with_nan[17] = K::Point_3(std::nan(""), 0, 0);
  CHECK(code_of(with_nan) == int(PSS::Invalid_input::Non_finite_coordinate));
  Points flat;
  for(const V& p : s.points) flat.emplace_back(p[0], p[1], 0.);
  CHECK(code_of(flat) == int(PSS::Invalid_input::Degenerate_point_set));
  Points same(500, K::Point_3(1, 2, 3));
  CHECK(code_of(same) == int(PSS::Invalid_input::Too_few_points));
}

TEST_CASE("Duplicated points are merged and do not change the centroids", "[input]")
{
  const std::vector<Capsule> arms = y_arms(1, 5, 4, 3);
  const Sample s = capsule_union(arms, 6000);
  Points points = to_points(s.points);
  Skeletonization sk(points);
  sk.shift_feature_points();
  Points doubled = points;
  doubled.insert(doubled.end(), points.begin(), points.begin() + std::ptrdiff_t(points.size() / 2));
  Skeletonization sk2(doubled);
  sk2.shift_feature_points();
  CHECK(sk2.statistics().merged_duplicates == points.size() / 2);
  REQUIRE(sk2.number_of_centroids() == sk.number_of_centroids());
  for(std::size_t c = 0; c < sk.number_of_centroids(); ++c) CHECK(to_v(sk2.centroid(c)) == to_v(sk.centroid(c)));
}

// ------------------------------------------------------------------------------------------
// The input stage on its own (internal/input_preparation.h)
// ------------------------------------------------------------------------------------------

namespace {

// a jittered 6 x 5 x 4 lattice of unit spacing, offset far from the origin
std::vector<K::Point_3> offset_lattice()
{
  CGAL::Random rng(12);
  std::vector<K::Point_3> points;
  for(int x = 0; x < 6; ++x)
    for(int y = 0; y < 5; ++y)
      for(int z = 0; z < 4; ++z)
        points.emplace_back(1000 + x + rng.get_double(-0.1, 0.1), -500 + y + rng.get_double(-0.1, 0.1),
                            7 + z + rng.get_double(-0.1, 0.1));
  return points;
}

PSSI::Prepared_input prepare(const std::vector<K::Point_3>& points, std::size_t min_points = 20)
{
  return PSSI::prepare_input<CGAL::Sequential_tag>(points, CGAL::Identity_property_map<K::Point_3>(), K(), min_points);
}

} // namespace

TEST_CASE("Input preparation merges near duplicates and keeps both numberings", "[input]")
{
  std::vector<K::Point_3> points = offset_lattice();
  const std::size_t n = points.size();
  const double diagonal = std::sqrt(5. * 5 + 4 * 4 + 3 * 3);
  points.push_back(points[7]);                                                        // exact duplicate
  points.push_back(points[11] + K::Vector_3(1e-12 * diagonal, 0, 0));                   // far below the grid
  points.push_back(points[13] + K::Vector_3(1e-6 * diagonal, 0, 0));                    // a distinct point
  const PSSI::Prepared_input p = prepare(points);
  CHECK(p.merged_duplicates == 2);
  REQUIRE(p.positions.size() == n + 1);
  REQUIRE(p.input_to_internal.size() == points.size());
  CHECK(p.input_to_internal[n] == p.input_to_internal[7]);
  CHECK(p.input_to_internal[n + 1] == p.input_to_internal[11]);
  CHECK(p.input_to_internal[n + 2] != p.input_to_internal[13]);
  // the first input point stands for its duplicates, and both maps agree
  CHECK(p.internal_to_input[p.input_to_internal[n]] == 7);
  CHECK(p.internal_to_input[p.input_to_internal[n + 1]] == 11);
  for(std::size_t j = 0; j < p.positions.size(); ++j) CHECK(p.input_to_internal[p.internal_to_input[j]] == j);
  // positions relative to the lowest corner of the box, exactly p - lo
  PSSI::Vec3 lo = PSSI::Vec3::Constant(1e300);
  for(const PSSI::Vec3& q : p.positions) lo = lo.cwiseMin(q);
  CHECK(lo == PSSI::Vec3::Zero());
  for(std::size_t j = 0; j < p.positions.size(); ++j)
  {
    const K::Point_3& q = points[p.internal_to_input[j]];
    CHECK(p.positions[j] == PSSI::Vec3(q.x(), q.y(), q.z()) - p.origin);
  }
}

TEST_CASE("Input preparation: the internal order does not depend on the input order", "[input]")
{
  const std::vector<K::Point_3> points = offset_lattice();
  std::vector<K::Point_3> shuffled = points;
  std::mt19937 engine(3);
  std::shuffle(shuffled.begin(), shuffled.end(), engine);
  const PSSI::Prepared_input a = prepare(points), b = prepare(shuffled);
  CHECK(a.positions == b.positions);
  CHECK(a.origin == b.origin);
  // the Morton order keeps neighbours close: consecutive points are near on average
  double step = 0;
  for(std::size_t j = 1; j < a.positions.size(); ++j) step += (a.positions[j] - a.positions[j - 1]).norm();
  CHECK(step / double(a.positions.size() - 1) < 2.5);  // a random order averages about 3.3 on this box
}

TEST_CASE("Input preparation refuses bad input with the reason", "[input]")
{
  typedef PSS::Invalid_input E;
  auto code_of = [](const std::vector<K::Point_3>& points, std::size_t min_points) {
    try { prepare(points, min_points); }
    catch(const E& e) { return int(e.code()); }
    return -1;
  };
  std::vector<K::Point_3> points = offset_lattice();
  CHECK(code_of(points, points.size() + 1) == E::Too_few_points);
  std::vector<K::Point_3> doubled = points;
  doubled.insert(doubled.end(), points.begin(), points.end());
  CHECK(code_of(doubled, points.size() + 1) == E::Too_few_points);  // as many distinct points only
  CHECK(code_of(doubled, points.size()) == -1);
  std::vector<K::Point_3> non_finite = points;
  non_finite[5] = K::Point_3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  CHECK(code_of(non_finite, 20) == E::Non_finite_coordinate);
  std::vector<K::Point_3> huge = points;
  huge[0] = K::Point_3(1e200, 0, 0);
  CHECK(code_of(huge, 20) == E::Coordinate_range);
  std::vector<K::Point_3> flat;
  for(const K::Point_3& q : points) flat.emplace_back(q.x(), q.y(), 3.);
  CHECK(code_of(flat, 20) == E::Degenerate_point_set);
}

TEST_CASE("The neighbour cache holds the k nearest other points and the spacing", "[input][neighbors]")
{
  const PSSI::Prepared_input p = prepare(offset_lattice());
  std::vector<K::Point_3> points;
  for(const PSSI::Vec3& q : p.positions) points.emplace_back(q[0], q[1], q[2]);
  const PSSI::Neighbor_search<K> search(points);
  PSSI::Neighbor_lists neighbors;
  std::vector<double> spacing;
  const std::size_t k = 9;
  PSSI::cache_neighbors<CGAL::Sequential_tag>(search, points, p.positions, k, neighbors, spacing);
  REQUIRE(neighbors.k == k);
  for(std::size_t i = 0; i < p.positions.size(); ++i)
  {
    std::vector<std::pair<double, std::size_t>> all;
    for(std::size_t j = 0; j < p.positions.size(); ++j)
      if(j != i) all.emplace_back((p.positions[j] - p.positions[i]).squaredNorm(), j);
    std::sort(all.begin(), all.end());
    double sum = 0;
    for(std::size_t a = 0; a < k; ++a)
    {
      CHECK(neighbors.begin(i)[a] == all[a].second);
      if(a < PSSI::spacing_neighbors) sum += std::sqrt(all[a].first);
    }
    CHECK(spacing[i] == Approx(sum / double(PSSI::spacing_neighbors)).epsilon(1e-12));
  }
}
