// Quality suite: the centredness criterion of Section 7.2 of the
// paper, the ground-truth shape generator, and a fast subset of the quality targets run
// through the whole skeletonizer. Fixed seeds everywhere; tolerances are derived from the
// geometry in the comments next to them.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Hybrid_feature_point_skeletonization.h>
#include <CGAL/Point_set_skeletonization/centredness.h>
#include <CGAL/Point_set_skeletonization/coverage.h>
#include <CGAL/property_map.h>

#include <catch2/catch.hpp>

#include "ground_truth_measures.h"
#include "ground_truth_perturbations.h"
#include "ground_truth_shapes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace PSS = CGAL::Point_set_skeletonization;
namespace GT_shapes = Ground_truth;
typedef CGAL::Epick K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef std::vector<Point> Points;
typedef PSS::Skeleton<K> Skeleton;
typedef GT_shapes::Shape<K> Shape;
typedef GT_shapes::Sample<K> Sample;
typedef CGAL::Hybrid_feature_point_skeletonization<Points> Skeletonization;

namespace {

const double pi = 3.14159265358979323846;

// a skeleton made of polylines (each a list of points), sharing vertices at equal points
Skeleton polyline_skeleton(const std::vector<std::vector<Point> >& polylines)
{
  Skeleton s;
  std::vector<Point> known;
  auto vertex = [&](const Point& p)
  {
    for(std::size_t i = 0; i < known.size(); ++i)
      if(CGAL::squared_distance(known[i], p) < 1e-20) return i;
    known.push_back(p);
    const std::size_t v = boost::add_vertex(s);
    s[v].point = p;
    s[v].radius = 1;
    return v;
  };
  for(const auto& line : polylines)
    for(std::size_t i = 0; i + 1 < line.size(); ++i)
    {
      const std::size_t a = vertex(line[i]), b = vertex(line[i + 1]);
      if(a != b && !boost::edge(a, b, s).second) boost::add_edge(a, b, s);
    }
  return s;
}

std::vector<Point> segment_points(const Point& a, const Point& b, std::size_t pieces)
{
  std::vector<Point> line;
  for(std::size_t i = 0; i <= pieces; ++i)
    line.push_back(a + (double(i) / double(pieces)) * (b - a));
  return line;
}

// the analytic centredness of a point at distance e (in units of r) from the centre of a
// circle: a ray at angle t from the offset direction meets the circle at
// sqrt(1 - e^2 sin^2 t) - e cos t, the opposite ray at sqrt(1 - e^2 sin^2 t) + e cos t, and the
// criterion is the mean of their ratio over t (Simpson's rule on [0, pi/2], by symmetry).
double analytic_circle_centredness(double e)
{
  auto f = [e](double t)
  {
    const double s = std::sqrt(1 - e * e * std::sin(t) * std::sin(t)), c = e * std::cos(t);
    return (s - c) / (s + c);
  };
  const int n = 2000;
  const double h = 0.5 * pi / n;
  double sum = f(0) + f(0.5 * pi);
  for(int i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * f(i * h);
  return sum * h / 3 / (0.5 * pi);
}

double centredness_of(const Points& points, const Skeleton& skeleton)
{
  return PSS::centredness(points, CGAL::Identity_property_map<Point>(), skeleton);
}

std::string describe(const Skeletonization& sk)
{
  const PSS::Statistics& s = sk.statistics();
  std::ostringstream o;
  o << "features " << s.feature_points << ", pairs on ray " << s.pairs_on_ray << ", fallback " << s.pairs_fallback
    << ", no relevant point " << s.pairs_without_relevant_point << ", rejected long/skewed/outside/ball "
    << s.pairs_rejected_long << "/" << s.pairs_rejected_skewed << "/" << s.pairs_rejected_outside << "/" << s.pairs_rejected_ball
    << ", centroids " << s.centroids << ", K " << s.spectral_clusters << ", groups " << s.groups
    << ", skeletal points " << s.skeletal_points << " (" << s.skeletal_points_outside << " outside), pruned " << s.pruned_branches << " (+" << s.tube_pruned_branches << " in tubes)"
    << ", merged junctions " << s.merged_junctions << ", loops added " << s.loops_added
    << ", skeleton V/E " << s.skeleton_vertices << "/" << s.skeleton_edges;
  return o.str();
}

// the whole skeletonizer on a sample, measured against the shape
struct Quality_run
{
  Points points;
  std::unique_ptr<Skeletonization> skeletonization;
  Skeleton skeleton;
  GT_shapes::Skeleton_errors errors;
  double centredness = 0;

  Quality_run(const Shape& shape, const Sample& input, const Sample& clean,
              const PSS::Parameters& options = PSS::Parameters())
    : points(input.points)
  {
    skeletonization.reset(new Skeletonization(points));
    skeletonization->set_options(options);
    REQUIRE((*skeletonization)(skeleton));
    errors = GT_shapes::compare_to_ground_truth(shape, skeleton);
    // centredness against the clean surface, as the paper measures it "with respect to the
    // original model" (Table 5)
    centredness = centredness_of(clean.points, skeleton);
  }

  std::string report() const
  {
    std::ostringstream o;
    o << "topology (C/E/J/L) " << GT_shapes::to_string(errors.topology) << ", junction vertices "
      << errors.junction_vertices << "; centredness " << centredness << "; skeleton->curves mean/max "
      << errors.mean_skeleton_to_curves << "/" << errors.max_skeleton_to_curves << " r; curves->skeleton mean/max "
      << errors.mean_curves_to_skeleton << "/" << errors.max_curves_to_skeleton << " r; " << describe(*skeletonization);
    return o.str();
  }
};

} // namespace

// ---------------------------------------------------------------------------------------------
// Centredness (Section 7.2)
// ---------------------------------------------------------------------------------------------

TEST_CASE("Centredness: the exact axis of a sampled cylinder is centred", "[quality][centredness]")
{
  const Shape shape = GT_shapes::capped_cylinder<K>(1, 10);
  const Sample sample = GT_shapes::sample_surface(shape, 20000, 3);
  // the axis, one radius away from the caps (where the curve skeleton of a flat end starts)
  const Skeleton axis = polyline_skeleton({segment_points(Point(0, 0, 1), Point(0, 0, 9), 16)});
  PSS::Centredness_details<K> details;
  const double value = PSS::centredness(sample.points, CGAL::Identity_property_map<Point>(), axis,
                                        PSS::Centredness_options(), details);
  INFO("centredness " << value << " over " << details.samples_used << " samples, step " << details.step);
  // On the axis every ray meets the wall at distance r / cos(phi), phi <= 10 degrees out of the
  // plane, so LC >= cos(10 deg) = 0.985 even in the worst case; the nearest point of a sector has
  // a small phi, so the value is close to 1.
  CHECK(value >= 0.98);
  CHECK(details.samples_used >= 190);  // 200 samples asked, 8 r of axis: step 0.04 r
  CHECK(details.step == Approx(8. / 200));
  for(const auto& s : details.samples)
  {
    CHECK(s.is_defined);
    // every ray and its opposite hit the wall, unless a 5-degree sector of the +-10-degree band
    // is empty (about 9 points expected per sector here, so rarely)
    CHECK(s.pairs >= 34);
  }
}

TEST_CASE("Centredness: an axis offset by half the radius matches the analytic value", "[quality][centredness]")
{
  const Shape shape = GT_shapes::capped_cylinder<K>(1, 10);
  // 0.5 r from the wall, a 5-degree sector of the +-10-degree band covers 2 tan(10 deg) 0.5 x
  // 0.5 (5 pi / 180) = 0.0077 r^2 of wall: 60000 points (870 per r^2) put 6.7 points in it, so
  // that almost no near ray misses (an empty sector drops a pair, and near pairs are the low ones).
  const Sample sample = GT_shapes::sample_surface(shape, 60000, 3);
  const Skeleton centred = polyline_skeleton({segment_points(Point(0, 0, 1), Point(0, 0, 9), 16)});
  const Skeleton offset = polyline_skeleton({segment_points(Point(0.5, 0, 1), Point(0.5, 0, 9), 16)});
  const double expected = analytic_circle_centredness(0.5);
  const double value = centredness_of(sample.points, offset);
  INFO("offset 0.5 r: " << value << ", analytic " << expected);
  CHECK(expected == Approx(0.5213).margin(1e-3));
  // The discretisation error: the first hit of a ray is the nearest point of its 5-degree
  // sector, which moves it by at most e sin(2.5 deg) = 0.022 r along the wall, and a point up to
  // 10 degrees out of the plane is up to 1/cos(10 deg) - 1 = 1.5% farther; both bound the
  // ratio's error by about 0.03.
  CHECK(std::abs(value - expected) <= 0.03);
  CHECK(value < centredness_of(sample.points, centred) - 0.4);
  // the first-order law near the axis: 1 - (4/pi) e, so an offset of 0.1 r is already visible
  const Skeleton small = polyline_skeleton({segment_points(Point(0.1, 0, 1), Point(0.1, 0, 9), 16)});
  const double small_value = centredness_of(sample.points, small);
  INFO("offset 0.1 r: " << small_value << ", analytic " << analytic_circle_centredness(0.1));
  CHECK(std::abs(small_value - analytic_circle_centredness(0.1)) <= 0.03);
}

TEST_CASE("Centredness: a junction takes the mean of its neighbouring samples (Figure 29)", "[quality][centredness]")
{
  const Shape shape = GT_shapes::y_shape<K>();
  const Sample sample = GT_shapes::sample_surface(shape, 20000, 4);
  std::vector<std::vector<Point> > arms;
  for(const auto& tube : shape.tubes()) arms.push_back(segment_points(tube.centre[0], tube.centre[1], 6));
  const Skeleton y = polyline_skeleton(arms);
  PSS::Centredness_details<K> details;
  const double value = PSS::centredness(sample.points, CGAL::Identity_property_map<Point>(), y,
                                        PSS::Centredness_options(), details);
  CHECK(details.branches == 3);
  std::size_t junctions = 0;
  double sum_all = 0, junction_value = 0;
  for(const auto& s : details.samples)
  {
    if(s.is_defined) sum_all += s.value;
    if(s.kind != PSS::Centredness_sample_kind::Junction) continue;
    ++junctions;
    junction_value = s.value;
    REQUIRE(s.neighbors.size() == 3);  // one neighbouring sample per branch
    double mean = 0;
    std::vector<std::size_t> branches;
    for(std::size_t n : s.neighbors)
    {
      const auto& nb = details.samples[n];
      CHECK(nb.kind == PSS::Centredness_sample_kind::Branch);
      CHECK(nb.is_defined);
      // the neighbouring sample is the next one along the branch, one step away
      CHECK(std::sqrt(CGAL::squared_distance(nb.position, s.position)) == Approx(details.step).epsilon(0.05));
      branches.push_back(nb.branch);
      mean += nb.value;
    }
    std::sort(branches.begin(), branches.end());
    CHECK(std::unique(branches.begin(), branches.end()) == branches.end());
    CHECK(s.value == Approx(mean / 3).epsilon(1e-12));
  }
  CHECK(junctions == 1);
  CHECK(value == Approx(sum_all / double(details.samples_used)).epsilon(1e-12));
  // the neighbours are centred on their arms (one step from the junction, where the plane cuts
  // through the other arms too, which can only shorten the far side slightly)
  INFO("junction " << junction_value << ", skeleton " << value);
  CHECK(junction_value >= 0.8);
  CHECK(value >= 0.95);

  // Exclude drops exactly the junction sample from the mean
  PSS::Centredness_details<K> excluded;
  const double without = PSS::centredness(sample.points, CGAL::Identity_property_map<Point>(), y,
    PSS::Centredness_options().junction_rule(PSS::Centredness_junction_rule::Exclude), excluded);
  CHECK(excluded.samples_used + 1 == details.samples_used);
  CHECK(without == Approx((sum_all - junction_value) / double(excluded.samples_used)).epsilon(1e-12));
}

TEST_CASE("Centredness: a closed circle on a torus, and Simple_cartesian", "[quality][centredness]")
{
  typedef CGAL::Simple_cartesian<double> SC;
  const GT_shapes::Shape<SC> shape = GT_shapes::torus<SC>(3, 1);
  const GT_shapes::Sample<SC> sample = GT_shapes::sample_surface(shape, 20000, 5);
  PSS::Skeleton<SC> circle;
  const std::size_t m = 40;
  for(std::size_t i = 0; i < m; ++i)
  {
    const std::size_t v = boost::add_vertex(circle);
    circle[v].point = SC::Point_3(3 * std::cos(2 * pi * double(i) / double(m)), 3 * std::sin(2 * pi * double(i) / double(m)), 0);
  }
  for(std::size_t i = 0; i < m; ++i) boost::add_edge(i, (i + 1) % m, circle);
  PSS::Centredness_details<SC> details;
  const double value = PSS::centredness(sample.points, CGAL::Identity_property_map<SC::Point_3>(), circle,
                                        PSS::Centredness_options(), details);
  INFO("torus circle: " << value);
  // The chord of a 40-gon lies at most R (1 - cos(4.5 deg)) = 0.009 r inside the core circle,
  // which costs about (4/pi) 0.009 = 0.012 at the vertices' midpoints at most.
  CHECK(value >= 0.97);
  CHECK(details.branches == 1);
  for(const auto& s : details.samples) CHECK(s.kind == PSS::Centredness_sample_kind::Branch);
  // an empty skeleton has no sample
  CHECK(PSS::centredness(sample.points, CGAL::Identity_property_map<SC::Point_3>(), PSS::Skeleton<SC>()) == 0);
}

// ---------------------------------------------------------------------------------------------
// Ground-truth shapes
// ---------------------------------------------------------------------------------------------

TEST_CASE("Coverage and reach: the whole axis of a cylinder and half of it and nothing", "[quality][coverage]")
{
  const double r = 1, length = 10;
  const Shape shape = GT_shapes::capped_cylinder<K>(r, length);
  const Sample sample = GT_shapes::sample_surface(shape, 20000, 3);
  const double diagonal = std::sqrt(length * length + 8 * r * r);
  // the curve skeleton, the axis one radius away from the caps: a lateral point's nearest
  // sample (its foot on the axis) is r from the wall, a point near a cap is at most sqrt(2) r
  // from the end of the axis, whose local radius is r: all are covered
  const PSS::Skeleton_coverage whole = PSS::skeleton_coverage(sample.points, CGAL::Identity_property_map<Point>(),
    polyline_skeleton({segment_points(Point(0, 0, r), Point(0, 0, length - r), 4)}));
  CHECK(whole.coverage >= 0.99);
  CHECK(whole.reach >= 0.99 * r / diagonal);
  CHECK(whole.reach <= 1.42 * r / diagonal);
  CHECK(whole.samples > 4);
  // half the axis: the points up to sqrt(3) r beyond its end are covered (66% of the area),
  // and the farthest 5% (the far cap) are about half the length away
  const PSS::Skeleton_coverage half = PSS::skeleton_coverage(sample.points, CGAL::Identity_property_map<Point>(),
    polyline_skeleton({segment_points(Point(0, 0, r), Point(0, 0, 0.5 * length), 4)}));
  CHECK(half.coverage <= 0.7);
  CHECK(half.coverage >= 0.6);
  CHECK(half.reach >= 0.8 * 0.5 * length / diagonal);
  const PSS::Skeleton_coverage none = PSS::skeleton_coverage(sample.points, CGAL::Identity_property_map<Point>(), Skeleton());
  CHECK(none.coverage == 0);
  CHECK(std::isinf(none.reach));
}

TEST_CASE("Ground truth: samples lie on the boundary of the union, normals point outwards", "[quality][ground_truth]")
{
  for(const Shape& shape : GT_shapes::all_shapes<K>())
  {
    const Sample sample = GT_shapes::sample_surface(shape, 4000, 6);
    REQUIRE(sample.points.size() == 4000);
    std::size_t not_on_boundary = 0, bad_normals = 0;
    for(std::size_t i = 0; i < sample.points.size(); ++i)
    {
      const Point& p = sample.points[i];
      const Vector& n = sample.normals[i];
      if(!shape.is_inside(p) || shape.is_strictly_inside(p)) ++not_on_boundary;
      const double eps = 1e-3 * shape.tubes()[sample.tubes[i]].radius;
      if(std::abs(n.squared_length() - 1) > 1e-9 || shape.is_inside(p + eps * n) || !shape.is_inside(p - eps * n)) ++bad_normals;
    }
    INFO(shape.name());
    CHECK(not_on_boundary == 0);
    CHECK(bad_normals == 0);
  }
}

TEST_CASE("Ground truth: sampling is uniform by area", "[quality][ground_truth]")
{
  const std::size_t n = 20000;
  SECTION("capped cylinder: the caps get their share, and the area is exact")
  {
    const Shape shape = GT_shapes::capped_cylinder<K>(1, 10);
    const Sample sample = GT_shapes::sample_surface(shape, n, 7);
    std::size_t caps = 0;
    std::vector<std::size_t> slices(10, 0);
    for(const Point& p : sample.points)
    {
      if(p.z() < 1e-12 || p.z() > 10 - 1e-12) ++caps;
      else ++slices[std::min<std::size_t>(9, std::size_t(p.z()))];
    }
    const double expected = 2 * pi / (2 * pi * 10 + 2 * pi);  // 2 pi r^2 / (2 pi r L + 2 pi r^2)
    const double sigma = std::sqrt(expected * (1 - expected) / double(n));
    CHECK(std::abs(double(caps) / double(n) - expected) <= 4 * sigma);
    // each unit slice of the lateral surface holds a tenth of the lateral points (binomial, 4 sigma)
    const double lateral = double(n - caps);
    for(std::size_t c : slices) CHECK(std::abs(double(c) - lateral / 10) <= 4 * std::sqrt(lateral * 0.1 * 0.9));
    CHECK(sample.area == Approx(2 * pi * 10 + 2 * pi).epsilon(1e-9));  // nothing is rejected
  }
  SECTION("torus: the outer half is larger, as the area element R + r cos v says")
  {
    const Shape shape = GT_shapes::torus<K>(3, 1);
    const Sample sample = GT_shapes::sample_surface(shape, n, 8);
    std::size_t outer = 0;
    for(const Point& p : sample.points)
      if(std::hypot(p.x(), p.y()) > 3) ++outer;
    // fraction of area with cos v > 0: (pi R + 2 r) / (2 pi R) = 1/2 + r / (pi R)
    const double expected = 0.5 + 1 / (pi * 3);
    const double sigma = std::sqrt(expected * (1 - expected) / double(n));
    INFO("outer fraction " << double(outer) / double(n) << ", expected " << expected);
    CHECK(std::abs(double(outer) / double(n) - expected) <= 4 * sigma);
    // Pappus: 4 pi^2 R r; the 256-gon changes it by 1e-4; the rejection estimate has a relative
    // standard deviation of about 0.3% at this size
    CHECK(sample.area == Approx(4 * pi * pi * 3).epsilon(0.012));
  }
  SECTION("Y: each arm gets the same number of points, and the junction is not oversampled")
  {
    const Shape shape = GT_shapes::y_shape<K>();
    const Sample sample = GT_shapes::sample_surface(shape, n, 9);
    std::vector<std::size_t> per_arm(3, 0);
    std::size_t near_centre = 0;
    for(std::size_t i = 0; i < sample.points.size(); ++i)
    {
      ++per_arm[sample.tubes[i]];
      if(std::sqrt(CGAL::squared_distance(sample.points[i], Point(0, 0, 0))) < 2) ++near_centre;
    }
    for(std::size_t c : per_arm) CHECK(std::abs(double(c) - double(n) / 3) <= 4 * std::sqrt(double(n) * (1. / 3) * (2. / 3)));
    // Local density: the number of points within rho of a point is n pi rho^2 / area on any
    // smooth part (exactly on a sphere, to second order in rho on a cylinder). Compare the points
    // near the junction (the union's boundary there is made of the trimmed lateral surfaces)
    // with those far from it, keeping only points at least rho away from a crease.
    const double rho = 0.3;
    const PSS::internal::Neighbor_search<K> search(sample.points);
    double near_sum = 0, far_sum = 0;
    std::size_t near_count = 0, far_count = 0;
    std::vector<std::size_t> ball;
    for(std::size_t i = 0; i < sample.points.size(); i += 4)
    {
      const Point& p = sample.points[i];
      bool smooth = true;
      for(std::size_t t = 0; t < shape.tubes().size(); ++t)
        if(t != sample.tubes[i] && shape.distance_to_tube_centre(t, p) < 1 + rho) smooth = false;
      if(!smooth) continue;
      search.within_radius(p, rho, ball);
      const double r0 = std::sqrt(CGAL::squared_distance(p, Point(0, 0, 0)));
      if(r0 < 2.5) { near_sum += double(ball.size()); ++near_count; }
      else if(r0 > 3.5 && r0 < 6) { far_sum += double(ball.size()); ++far_count; }
    }
    const double expected = double(n) * pi * rho * rho / sample.area + 1;  // the point itself
    INFO("near the junction: " << near_sum / double(near_count) << " (" << near_count << " points), far: "
         << far_sum / double(far_count) << " (" << far_count << "), expected " << expected);
    REQUIRE(near_count > 100);
    // Poisson counts of about 50: the mean of a few hundred overlapping balls is within 3%
    CHECK(near_sum / double(near_count) == Approx(expected).epsilon(0.05));
    CHECK(far_sum / double(far_count) == Approx(expected).epsilon(0.05));
  }
}

TEST_CASE("Ground truth: the exact centre curves lie inside, one radius from the surface", "[quality][ground_truth]")
{
  for(const Shape& shape : GT_shapes::all_shapes<K>())
  {
    const Sample sample = GT_shapes::sample_surface(shape, 20000, 12);
    const PSS::internal::Neighbor_search<K> search(sample.points);
    std::size_t outside = 0, too_close = 0;
    const auto curve = shape.sample_centre_curves(0.1);
    for(const auto& c : curve)
    {
      if(!shape.is_inside(c.first)) ++outside;
      // the ball of the local radius about a centre point lies in the solid, so no surface
      // sample is nearer than that
      const Point& q = sample.points[search.nearest(c.first)];
      if(std::sqrt(CGAL::squared_distance(q, c.first)) < c.second * (1 - 1e-9)) ++too_close;
    }
    INFO(shape.name() << ": " << curve.size() << " curve points");
    CHECK(curve.size() > 50);
    CHECK(outside == 0);
    CHECK(too_close == 0);
  }
}

TEST_CASE("Ground truth: a tube is found when the skeleton follows three quarters of its centre curve", "[quality][ground_truth]")
{
  const Shape shape = GT_shapes::thin_tree<K>();
  const std::vector<std::vector<Point> > curves = shape.centre_curves();
  REQUIRE(curves.size() == 31);
  // the whole tree, then the tree without its 16 twigs, whose curves leave from their parents' tips
  const GT_shapes::Skeleton_errors whole = GT_shapes::compare_to_ground_truth(shape, polyline_skeleton(curves));
  CHECK(GT_shapes::tubes_found(shape, whole, 0.) == std::make_pair(std::size_t(31), std::size_t(31)));
  const std::vector<std::vector<Point> > without_twigs(curves.begin(), curves.begin() + 15);
  const GT_shapes::Skeleton_errors bare = GT_shapes::compare_to_ground_truth(shape, polyline_skeleton(without_twigs));
  REQUIRE(bare.tube_reached.size() == 31);
  CHECK(GT_shapes::tubes_found(shape, bare, 0.) == std::make_pair(std::size_t(15), std::size_t(31)));
  for(std::size_t t = 15; t < 31; ++t) CHECK(bare.tube_reached[t] < 0.1);
  // the radius bound leaves the twigs (radius 0.072) out of the count
  CHECK(GT_shapes::tubes_found(shape, bare, 0.1) == std::make_pair(std::size_t(15), std::size_t(15)));
  // half of each twig: below three quarters
  std::vector<std::vector<Point> > half = without_twigs;
  for(std::size_t t = 15; t < 31; ++t)
    half.push_back({curves[t].front(), CGAL::midpoint(curves[t].front(), curves[t].back())});
  const GT_shapes::Skeleton_errors halves = GT_shapes::compare_to_ground_truth(shape, polyline_skeleton(half));
  REQUIRE(halves.tube_reached.size() == 31);
  for(std::size_t t = 15; t < 31; ++t) CHECK(std::abs(halves.tube_reached[t] - 0.5) < 0.1);
  CHECK(GT_shapes::tubes_found(shape, halves, 0.).first == 15);
}

TEST_CASE("Ground truth: perturbations remove, move and add what they say", "[quality][ground_truth]")
{
  const Shape shape = GT_shapes::y_shape<K>();
  const Sample clean = GT_shapes::sample_surface(shape, 20000, 13);
  const std::size_t n = clean.points.size();
  const double h = std::sqrt(clean.area / double(n));  // mean spacing of a uniform sample

  SECTION("Gaussian noise: the displacements have the requested standard deviation")
  {
    const double diagonal = GT_shapes::bounding_box_diagonal(clean.points);
    const Sample noisy = GT_shapes::add_gaussian_noise(clean, 0.003, 14);
    REQUIRE(noisy.points.size() == n);
    double sum2 = 0;
    for(std::size_t i = 0; i < n; ++i) sum2 += (noisy.points[i] - clean.points[i]).squared_length();
    const double sigma = std::sqrt(sum2 / (3. * double(n)));
    // 3n squared normal deviates: relative standard error sqrt(1 / (6 n)) = 0.3%
    CHECK(sigma == Approx(0.003 * diagonal).epsilon(0.015));
  }
  SECTION("uniform removal and missing patches remove the exact fraction; patches leave holes")
  {
    const Sample uniform = GT_shapes::remove_uniformly(clean, 0.2, 15);
    const Sample patches = GT_shapes::remove_patches(shape, clean, 0.2, 0.75, 16);
    CHECK(uniform.points.size() == n - 4000);
    CHECK(patches.points.size() == n - 4000);
    // distance from each removed point to the nearest kept point: about h for a uniform removal,
    // about half a patch radius (0.75 r = 9.7 h here) for patches
    auto mean_gap = [&](const Sample& kept)
    {
      const PSS::internal::Neighbor_search<K> search(kept.points);
      std::vector<char> is_kept(n, 0);
      std::size_t j = 0;
      for(std::size_t i = 0; i < n && j < kept.points.size(); ++i)
        if(clean.points[i] == kept.points[j]) { is_kept[i] = 1; ++j; }
      double sum = 0;
      std::size_t count = 0;
      for(std::size_t i = 0; i < n; ++i)
      {
        if(is_kept[i]) continue;
        sum += std::sqrt(CGAL::squared_distance(clean.points[i], kept.points[search.nearest(clean.points[i])]));
        ++count;
      }
      return sum / double(count) / h;
    };
    const double uniform_gap = mean_gap(uniform), patch_gap = mean_gap(patches);
    INFO("mean gap in h: uniform " << uniform_gap << ", patches " << patch_gap);
    CHECK(uniform_gap < 1.0);
    CHECK(patch_gap > 2.5);
  }
  SECTION("outliers are added in the bounding box")
  {
    const Sample noisy = GT_shapes::add_outliers(clean, 0.02, 17);
    CHECK(noisy.points.size() == n + 400);
    const CGAL::Bbox_3 box = CGAL::bbox_3(clean.points.begin(), clean.points.end());
    for(std::size_t i = n; i < noisy.points.size(); ++i)
    {
      CHECK(CGAL::do_overlap(box, noisy.points[i].bbox()));
      CHECK(noisy.tubes[i] == Sample::no_tube);
    }
  }
  SECTION("uneven density: the upper half keeps a quarter of its points")
  {
    const Sample uneven = GT_shapes::uneven_density(clean, 0.75, 18);
    const CGAL::Bbox_3 box = CGAL::bbox_3(clean.points.begin(), clean.points.end());
    // the longest side of the Y's box is x (arms to x = +-6 cos 30 deg, plus the radius)
    REQUIRE(box.xmax() - box.xmin() > box.ymax() - box.ymin());
    const double middle = 0.5 * (box.xmin() + box.xmax());
    std::size_t upper_before = 0, upper_after = 0;
    for(const Point& p : clean.points) if(p.x() > middle) ++upper_before;
    for(const Point& p : uneven.points) if(p.x() > middle) ++upper_after;
    CHECK(upper_after == upper_before - std::size_t(std::llround(0.75 * double(upper_before))));
    CHECK(uneven.points.size() == n - (upper_before - upper_after));
  }
  SECTION("single view: on a convex tube the front is kept and the back is dropped")
  {
    const Shape cylinder = GT_shapes::capped_cylinder<K>(1, 10);
    const Sample all = GT_shapes::sample_surface(cylinder, 20000, 19);
    const std::array<double, 3> view = {{1, 0.6, 0.8}};
    const Sample seen = GT_shapes::single_view_scan(all, view);
    const Vector v = Vector(1, 0.6, 0.8) / std::sqrt(2.);
    std::size_t front = 0, front_kept = 0, back_kept = 0;
    std::set<std::tuple<double, double, double> > kept;
    for(const Point& p : seen.points) kept.insert(std::make_tuple(p.x(), p.y(), p.z()));
    for(std::size_t i = 0; i < all.points.size(); ++i)
    {
      const double c = all.normals[i] * v;
      const bool k = kept.count(std::make_tuple(all.points[i].x(), all.points[i].y(), all.points[i].z())) > 0;
      if(c > 0.3) { ++front; front_kept += k; }
      if(c < 0) back_kept += k;
    }
    INFO("front kept " << front_kept << "/" << front << ", back kept " << back_kept << ", kept " << seen.points.size());
    CHECK(double(front_kept) >= 0.98 * double(front));
    CHECK(back_kept == 0);
  }
  SECTION("single view: one arm of the Y hides the other")
  {
    // seen from +x, the arm towards (-5.2, -3) lies exactly behind its mirror image, the arm
    // towards (5.2, -3); both face the viewer (normal . x > 0) on their +x side
    const std::array<double, 3> view = {{1, 0, 0}};
    const Sample seen = GT_shapes::single_view_scan(clean, view);
    std::set<std::tuple<double, double, double> > kept;
    for(const Point& p : seen.points) kept.insert(std::make_tuple(p.x(), p.y(), p.z()));
    std::size_t front = 0, front_kept = 0, hidden = 0, hidden_kept = 0;
    for(std::size_t i = 0; i < n; ++i)
    {
      const Point& p = clean.points[i];
      if(clean.normals[i].x() < 0.3 || p.y() > -1.5) continue;  // the two lower arms, away from the centre
      const bool k = kept.count(std::make_tuple(p.x(), p.y(), p.z())) > 0;
      if(p.x() > 0) { ++front; front_kept += k; }
      else { ++hidden; hidden_kept += k; }
    }
    INFO("front arm kept " << front_kept << "/" << front << ", hidden arm kept " << hidden_kept << "/" << hidden);
    CHECK(double(front_kept) >= 0.98 * double(front));
    CHECK(double(hidden_kept) <= 0.02 * double(hidden));
  }
}

// ---------------------------------------------------------------------------------------------
// Fast subset of the quality targets, through the whole skeletonizer
// ---------------------------------------------------------------------------------------------

TEST_CASE("Quality: clean capped cylinder, exact topology and centredness >= 0.98", "[quality][pipeline]")
{
  const Shape shape = GT_shapes::capped_cylinder<K>(1, 10);
  const Sample clean = GT_shapes::sample_surface(shape, 10000, 20);
  const Quality_run run(shape, clean, clean);
  INFO(run.report());
  CHECK(run.errors.topology_matches);
  // 0.98 is the paper's own cylinder result (0.9856, Figure 30); with the first-order law
  // 1 - (4/pi) e it allows a mean offset from the axis of 0.016 r.
  CHECK(run.centredness >= 0.98);
}

namespace {

// the skeleton of a clean sample of n points (seed 21) has the expected topology and a
// centredness of at least 0.90, which allows a mean offset of about 0.08 r (analytic: 0.1 r
// gives 0.88)
void check_clean_shape(const Shape& shape, std::size_t n)
{
  const Sample clean = GT_shapes::sample_surface(shape, n, 21);
  const Quality_run run(shape, clean, clean);
  INFO(shape.name() << ": " << run.report());
  CHECK(run.errors.topology_matches);
  CHECK(run.centredness >= 0.90);
}

} // namespace

TEST_CASE("Quality: clean Y, torus and stick human, exact topology and centredness >= 0.90", "[quality][pipeline]")
{
  check_clean_shape(GT_shapes::y_shape<K>(), 20000);
  check_clean_shape(GT_shapes::torus<K>(), 20000);
  check_clean_shape(GT_shapes::stick_human<K>(), 30000);
}

TEST_CASE("Quality: centredness >= 0.90 on the other clean tube shapes", "[quality][pipeline]")
{
  for(const Shape& shape : {GT_shapes::bent_tube<K>(), GT_shapes::helix<K>(), GT_shapes::star<K>(), GT_shapes::genus_two<K>(),
                            GT_shapes::lattice<K>()})
    check_clean_shape(shape, 20000);
}

TEST_CASE("Quality: centredness >= 0.90 on the clean binary tree", "[quality][pipeline]")
{
  check_clean_shape(GT_shapes::binary_tree<K>(), 20000);
}

TEST_CASE("Quality: a thin tree scanned from one side, exact topology and every branch of two spacings or more", "[quality][pipeline][thin]")
{
  // its twigs are 1.5 spacings in radius, the branches of the level before 2.1; the sample of the
  // quality suite (seed 1)
  const Shape shape = GT_shapes::thin_tree<K>();
  const Sample clean = GT_shapes::sample_surface(shape, 20000, 1);
  const double h = GT_shapes::internal::average_spacing<K>(clean.points);
  const Sample input = GT_shapes::single_view_scan(clean);
  const Quality_run run(shape, input, clean);
  const std::pair<std::size_t, std::size_t> found = GT_shapes::tubes_found(shape, run.errors, 2 * h);
  INFO(run.report() << "; tubes of radius >= 2h found " << found.first << "/" << found.second);
  CHECK(run.errors.topology_matches);
  CHECK(found.second == 15);
  CHECK(found.first == found.second);
  CHECK(GT_shapes::tubes_found(shape, run.errors, 0.).first == shape.tubes().size());
}

namespace {

// the share of the points drawn on the tubes [first, last) of `shape` whose skeleton vertex lies
// within `radii` radii of the tube's centre curve
double share_near_own_tube(const Shape& shape, const Sample& sample, const Skeleton& skeleton,
                           std::size_t first, std::size_t last, double radii)
{
  const std::size_t none = (std::numeric_limits<std::size_t>::max)();
  std::vector<std::size_t> vertex_of(sample.points.size(), none);
  for(auto v : CGAL::make_range(boost::vertices(skeleton)))
    for(std::size_t i : skeleton[v].correspondence) vertex_of[i] = std::size_t(v);
  std::size_t near = 0, count = 0;
  for(std::size_t i = 0; i < sample.points.size(); ++i)
  {
    const std::size_t t = sample.tubes[i];
    if(t < first || t >= last) continue;
    ++count;
    near += vertex_of[i] != none && shape.distance_to_tube_centre(t, skeleton[vertex_of[i]].point) <= radii * shape.tubes()[t].radius;
  }
  return count > 0 ? double(near) / double(count) : 0.;
}

} // namespace

TEST_CASE("Quality: a complete thin tree, its twigs found from the points that the skeleton does not reach", "[quality][pipeline][thin]")
{
  // the twigs (the last 16 tubes) are 1.5 spacings in radius: with the paper's long-pair rule
  // alone (no long pair fills a gap) the paper's stages give them no centroid, and the thick
  // rest of the tree keeps the paper's skeleton
  const Shape shape = GT_shapes::thin_tree<K>();
  const Sample clean = GT_shapes::sample_surface(shape, 20000, 1);
  const double h = GT_shapes::internal::average_spacing<K>(clean.points);
  const PSS::Parameters paper_pairs = PSS::Parameters().long_pair_gap_factor(0);
  const Quality_run run(shape, clean, clean, paper_pairs);
  const PSS::Statistics& statistics = run.skeletonization->statistics();
  INFO(run.report() << "; thin parts added " << statistics.thin_parts_added);
  CHECK_FALSE(statistics.level_sets);
  CHECK(statistics.thin_parts_added >= 1);
  CHECK(run.errors.topology_matches);
  CHECK(GT_shapes::tubes_found(shape, run.errors, 2 * h) == std::make_pair(std::size_t(15), std::size_t(15)));
  CHECK(GT_shapes::tubes_found(shape, run.errors, 0.).first == 31);
  // the points of the twigs belong to vertices on their twig (3 radii: 4.5 spacings)
  const double on_twigs = share_near_own_tube(shape, clean, run.skeleton, 15, 31, 3);
  CHECK(on_twigs >= 0.9);

  // without the stage: twigs missing, and more of their points on the vertices of their parents
  const Quality_run without(shape, clean, clean, PSS::Parameters(paper_pairs).complete_thin_parts(false));
  INFO("without: " << without.report());
  CHECK(without.skeletonization->statistics().thin_parts_added == 0);
  CHECK(GT_shapes::tubes_found(shape, without.errors, 0.).first < 31);
  CHECK(share_near_own_tube(shape, clean, without.skeleton, 15, 31, 3) < on_twigs - 0.02);
  // the added twigs, from level sets, are centred about as well as the rest
  CHECK(run.centredness >= without.centredness - 0.02);

  // by default, the long pairs that fill gaps give the twigs centroids: every tube is found
  // by the paper's stages, as centred
  const Quality_run filled(shape, clean, clean);
  INFO("default: " << filled.report());
  CHECK(filled.skeletonization->statistics().pairs_kept_in_gaps > 0);
  CHECK(filled.errors.topology_matches);
  CHECK(GT_shapes::tubes_found(shape, filled.errors, 0.).first == 31);
  CHECK(share_near_own_tube(shape, clean, filled.skeleton, 15, 31, 3) >= 0.9);
  CHECK(filled.centredness >= run.centredness - 0.02);
}

TEST_CASE("Quality: thick shapes get no thin part", "[quality][pipeline][thin]")
{
  for(const Shape& shape : {GT_shapes::stick_human<K>(), GT_shapes::genus_two<K>(), GT_shapes::binary_tree<K>()})
  {
    const Sample clean = GT_shapes::sample_surface(shape, 20000, 1);
    const Quality_run run(shape, clean, clean);
    INFO(shape.name() << ": " << run.report());
    CHECK(run.skeletonization->statistics().thin_parts_added == 0);
  }
}

TEST_CASE("Quality: the Y keeps its topology under 0.3% noise, 20% removal and 20% missing patches", "[quality][pipeline]")
{
  const Shape shape = GT_shapes::y_shape<K>();
  const Sample clean = GT_shapes::sample_surface(shape, 20000, 22);
  const std::vector<GT_shapes::Perturbation> perturbations = {
    {GT_shapes::Perturbation_kind::Gaussian_noise, 0.003, 23},
    {GT_shapes::Perturbation_kind::Uniform_removal, 0.2, 24},
    {GT_shapes::Perturbation_kind::Missing_patches, 0.2, 25}};
  for(const GT_shapes::Perturbation& p : perturbations)
  {
    const Sample input = GT_shapes::perturb(shape, clean, p);
    const Quality_run run(shape, input, clean);
    INFO(p.name() << ": " << run.report());
    CHECK(run.errors.topology_matches);
  }
}

TEST_CASE("Quality: noise of 1% of the diagonal is measured and smoothed, the torus keeps its one loop",
          "[quality][pipeline][noise]")
{
  // Noise of about three spacings: without the jet smoothing the torus gets 8 endpoints and 5
  // junctions. With noise of 0.3% (about a spacing) the points are left as they are.
  const Shape shape = GT_shapes::torus<K>();
  const Sample clean = GT_shapes::sample_surface(shape, 20000, 1);
  const Sample noisy = GT_shapes::perturb(shape, clean, {GT_shapes::Perturbation_kind::Gaussian_noise, 0.01, 16});
  const Quality_run run(shape, noisy, clean);
  INFO(run.report());
  CHECK(run.skeletonization->statistics().points_smoothed);
  CHECK(run.errors.topology_matches);
  CHECK(run.centredness >= 0.90);

  const Sample mild = GT_shapes::perturb(shape, clean, {GT_shapes::Perturbation_kind::Gaussian_noise, 0.003, 11});
  const Quality_run mild_run(shape, mild, clean);
  INFO(mild_run.report());
  CHECK_FALSE(mild_run.skeletonization->statistics().points_smoothed);
  CHECK(mild_run.errors.topology_matches);
  const Quality_run clean_run(shape, clean, clean);
  CHECK_FALSE(clean_run.skeletonization->statistics().points_smoothed);
  CHECK(clean_run.skeletonization->statistics().noise_level < 0.15);
}

TEST_CASE("Quality: branches inside the tubes of others go, so that 1% of noise or outliers leaves the exact topology",
          "[quality][pipeline][noise]")
{
  // The suite's cases (20000 points, the suite's seeds) where noise or outliers leave a second
  // strand or a fork inside a tube: without the rule the helix, the star and the genus-2 shape
  // get an extra endpoint, the stick human a false loop through its doubled trunk (the check
  // without the rule shows that the rule is what mends them).
  struct Case { Shape shape; GT_shapes::Perturbation perturbation; };
  const std::vector<Case> cases = {
    {GT_shapes::helix<K>(), {GT_shapes::Perturbation_kind::Gaussian_noise, 0.01, 16}},
    {GT_shapes::stick_human<K>(), {GT_shapes::Perturbation_kind::Gaussian_noise, 0.01, 16}},
    {GT_shapes::star<K>(), {GT_shapes::Perturbation_kind::Outliers, 0.01, 14}},
    {GT_shapes::genus_two<K>(), {GT_shapes::Perturbation_kind::Outliers, 0.01, 14}}};
  for(const Case& c : cases)
  {
    const Sample clean = GT_shapes::sample_surface(c.shape, 20000, 1);
    const Sample input = GT_shapes::perturb(c.shape, clean, c.perturbation);
    const Quality_run run(c.shape, input, clean);
    INFO(c.shape.name() << ", " << c.perturbation.name() << ": " << run.report());
    CHECK(run.skeletonization->statistics().tube_pruned_branches >= 1);
    CHECK(run.errors.topology_matches);
    const Quality_run without(c.shape, input, clean, PSS::Parameters().prune_inside_tubes(false));
    INFO("without: " << without.report());
    CHECK_FALSE(without.errors.topology_matches);
  }
}

TEST_CASE("Quality: with 5% outliers the torus keeps its loop and the genus-2 shape its two", "[quality][pipeline][outliers]")
{
  // The suite's cases (20000 points, the suite's seed). The outliers spoil the inside test on
  // part of the way between the two sides of a break in a tube, whose points touch; the loop
  // closes there all the same, and the torus's skeleton stays within its tube all round.
  struct Case { Shape shape; std::size_t cycles; };
  const std::vector<Case> cases = {{GT_shapes::torus<K>(), 1}, {GT_shapes::genus_two<K>(), 2}};
  for(const Case& c : cases)
  {
    const Sample clean = GT_shapes::sample_surface(c.shape, 20000, 1);
    const Sample input = GT_shapes::perturb(c.shape, clean, {GT_shapes::Perturbation_kind::Outliers, 0.05, 22});
    const Quality_run run(c.shape, input, clean);
    INFO(c.shape.name() << ": " << run.report());
    CHECK(run.errors.topology.components == 1);
    CHECK(run.errors.topology.cycles == c.cycles);
    if(c.cycles == 1)
    {
      CHECK(run.errors.max_skeleton_to_curves < 1);
      CHECK(run.errors.max_curves_to_skeleton < 1);
    }
  }
}

TEST_CASE("Quality: the paper's Table 5 scenario, the stick human with 10, 20 and 40% of the points missing",
          "[quality][pipeline][missing]")
{
  // Table 5 of the paper: centredness about 0.83 at 41% missing data. Centredness is scored on
  // the clean sample, the topology against the true curves.
  const Shape shape = GT_shapes::stick_human<K>();
  const Sample clean = GT_shapes::sample_surface(shape, 20000, 26);
  for(double missing : {0.1, 0.2, 0.4})
  {
    const Sample input = GT_shapes::perturb(shape, clean, {GT_shapes::Perturbation_kind::Uniform_removal, missing, 27});
    const Quality_run run(shape, input, clean);
    INFO(missing * 100 << "% missing: " << run.report());
    CHECK(run.errors.topology_matches);
    CHECK(run.centredness >= 0.83);
  }
}
