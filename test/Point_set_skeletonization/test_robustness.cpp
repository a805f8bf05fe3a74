// Robustness: determinism, independence of the concurrency tag and of the input
// order, invariance under similarities, cancellation, concurrent runs, and the library's
// answer to bad input. Fixed seeds everywhere; distance tolerances are fractions of the
// bounding-box diagonal of the input, as stated next to each.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Hybrid_feature_point_skeletonization.h>
#include <CGAL/extract_hybrid_feature_point_skeleton.h>
#include <CGAL/Point_set_skeletonization/IO/write_skeleton.h>
#include <CGAL/Random.h>
#include <CGAL/property_map.h>

#include <catch2/catch.hpp>

#include "ground_truth_measures.h"
#include "ground_truth_perturbations.h"
#include "ground_truth_shapes.h"
#include "test_shapes.h"
#include "test_support.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace PSS = CGAL::Point_set_skeletonization;
typedef CGAL::Epick K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef std::vector<Point> Points;
typedef PSS::Skeleton<K> Skeleton;
typedef CGAL::Hybrid_feature_point_skeletonization<Points, CGAL::Default, CGAL::Default, CGAL::Parallel_tag> Parallel_skeletonization;
typedef CGAL::Hybrid_feature_point_skeletonization<Points, CGAL::Default, CGAL::Default, CGAL::Sequential_tag> Sequential_skeletonization;
typedef std::pair<Point, Vector> Point_with_normal;
typedef std::vector<Point_with_normal> Points_with_normals;
typedef CGAL::First_of_pair_property_map<Point_with_normal> First_map;
typedef CGAL::Second_of_pair_property_map<Point_with_normal> Second_map;
typedef CGAL::Hybrid_feature_point_skeletonization<Points_with_normals, K, First_map> Skeletonization_with_normals;
typedef Eigen::Vector3d V;
typedef std::chrono::steady_clock Clock;

namespace {

V to_v(const Point& p) { return V(p.x(), p.y(), p.z()); }
Point to_p(const V& v) { return Point(v[0], v[1], v[2]); }

// ---- inputs -------------------------------------------------------------------------------

// A Y of arms 5, 4 and 3 (radius 1) at 120 degrees: its covariance has three distinct
// eigenvalues, so the principal frame is well defined.
Points y_points(std::size_t n = 6000) { return test_shapes::to_points(test_shapes::capsule_union(test_shapes::y_arms(1, 5, 4, 3), n).points); }

const Ground_truth::Shape<K>& stick_human()
{
  static const Ground_truth::Shape<K> shape = Ground_truth::stick_human<K>();
  return shape;
}

// The stick human (torso along z, arms along x, thin along y): a non-degenerate covariance.
Points human_points(std::size_t n = 8000) { return Ground_truth::sample_surface(stick_human(), n, 21).points; }

// ---- runs ---------------------------------------------------------------------------------

template <class Skeletonization = Parallel_skeletonization>
Skeleton skeletonize(const Points& points, const PSS::Parameters& options = PSS::Parameters())
{
  Skeletonization sk(points);
  sk.set_options(options);
  Skeleton skeleton;
  REQUIRE(sk(skeleton));
  return skeleton;
}

std::string ply(const Skeleton& skeleton)
{
  std::ostringstream s;
  REQUIRE(PSS::IO::write_PLY(s, skeleton));
  return s.str();
}

std::vector<std::vector<std::size_t> > correspondence(const Skeleton& skeleton)
{
  std::vector<std::vector<std::size_t> > c;
  for(auto v : CGAL::make_range(boost::vertices(skeleton))) c.push_back(skeleton[v].correspondence);
  return c;
}

// ---- measures -----------------------------------------------------------------------------

double diagonal(const Points& points) { return test_support::bbox_diagonal(points); }

// components, endpoints, junction vertices and independent cycles, counted on the graph
struct Shape_of_graph
{
  std::size_t components, endpoints, junctions, cycles;
  bool operator==(const Shape_of_graph& o) const
  { return components == o.components && endpoints == o.endpoints && junctions == o.junctions && cycles == o.cycles; }
};

Shape_of_graph topology(const Skeleton& s)
{
  const test_support::Topology t = test_support::topology(s);
  return {t.components, t.endpoints, t.junctions, t.cycles};
}

std::string to_string(const Shape_of_graph& t)
{
  std::ostringstream s;
  s << t.components << " component(s), " << t.endpoints << " endpoint(s), " << t.junctions << " junction(s), " << t.cycles << " cycle(s)";
  return s.str();
}

// The stick human's topology as the quality suite counts it: junction vertices joined by a
// branch shorter than twice the local radius are one junction (its shoulders are of degree 4).
// `to_shape` maps a skeleton of a transformed human back to the shape, `scale` is the scale of
// the transformation.
Ground_truth::Topology human_topology(const Skeleton& s, const std::function<V(const V&)>& to_shape = nullptr, double scale = 1)
{
  return Ground_truth::skeleton_topology<K>(s, [&](const Point& p)
  { return 2 * scale * stick_human().local_radius(to_shape ? to_p(to_shape(to_v(p))) : p); });
}

double distance_to_segment(const V& p, const V& a, const V& b)
{
  const V d = b - a;
  const double l = d.squaredNorm();
  const double t = l > 0 ? (std::max)(0., (std::min)(1., (p - a).dot(d) / l)) : 0.;
  return (p - (a + t * d)).norm();
}

// largest distance from a vertex of `a` to the polylines (edges, or vertices where there is
// no edge) of `b`
double one_sided(const Skeleton& a, const Skeleton& b)
{
  std::vector<std::pair<V, V> > segments;
  for(auto e : CGAL::make_range(boost::edges(b)))
    segments.emplace_back(to_v(b[boost::source(e, b)].point), to_v(b[boost::target(e, b)].point));
  for(auto v : CGAL::make_range(boost::vertices(b)))
    if(boost::degree(v, b) == 0) segments.emplace_back(to_v(b[v].point), to_v(b[v].point));
  double worst = 0;
  for(auto v : CGAL::make_range(boost::vertices(a)))
  {
    const V p = to_v(a[v].point);
    double best = std::numeric_limits<double>::infinity();
    for(const auto& s : segments) best = (std::min)(best, distance_to_segment(p, s.first, s.second));
    worst = (std::max)(worst, best);
  }
  return worst;
}

// symmetric Hausdorff distance between two skeletons, vertex to polyline
double hausdorff(const Skeleton& a, const Skeleton& b)
{
  if(boost::num_vertices(a) == 0 || boost::num_vertices(b) == 0)
    return boost::num_vertices(a) == boost::num_vertices(b) ? 0 : std::numeric_limits<double>::infinity();
  return (std::max)(one_sided(a, b), one_sided(b, a));
}

// a copy of `s` with every vertex moved by `f` (radii scaled by `scale`)
Skeleton transformed(const Skeleton& s, const std::function<V(const V&)>& f, double scale = 1)
{
  Skeleton t = s;
  for(auto v : CGAL::make_range(boost::vertices(t)))
  {
    t[v].point = to_p(f(to_v(t[v].point)));
    t[v].radius *= scale;
  }
  return t;
}

Points transformed(const Points& points, const std::function<V(const V&)>& f)
{
  Points out;
  out.reserve(points.size());
  for(const Point& p : points) out.push_back(to_p(f(to_v(p))));
  return out;
}

// What every skeleton must be: non-empty, finite, inside the input's (slightly enlarged)
// bounding box, positive radii no larger than the box, a simple graph, and every input point
// in the correspondence of exactly one vertex.
void check_valid(const Skeleton& skeleton, const Points& points)
{
  REQUIRE(boost::num_vertices(skeleton) > 0);
  const CGAL::Bbox_3 box = CGAL::bbox_3(points.begin(), points.end());
  const double d = diagonal(points), margin = 1e-6 * d;
  std::vector<int> seen(points.size(), 0);
  for(auto v : CGAL::make_range(boost::vertices(skeleton)))
  {
    const V p = to_v(skeleton[v].point);
    REQUIRE(p.allFinite());
    for(int a = 0; a < 3; ++a)
    {
      CHECK(p[a] >= box.min(a) - margin);
      CHECK(p[a] <= box.max(a) + margin);
    }
    CHECK(std::isfinite(skeleton[v].radius));
    CHECK(skeleton[v].radius > 0);
    CHECK(skeleton[v].radius <= d);
    for(std::size_t i : skeleton[v].correspondence)
    {
      REQUIRE(i < points.size());
      ++seen[i];
    }
  }
  CHECK(std::count(seen.begin(), seen.end(), 1) == std::ptrdiff_t(points.size()));
  const test_support::Topology t = test_support::topology(skeleton);
  CHECK_FALSE(t.self_loops);
  CHECK_FALSE(t.parallel_edges);
}

// the code of the Invalid_input thrown by a run, or -1 if the run gave a skeleton
template <class Skeletonization = Parallel_skeletonization>
int invalid_input_code(const Points& points, Skeleton* out = nullptr)
{
  Skeletonization sk(points);
  Skeleton skeleton;
  bool done = false;
  try { done = sk(skeleton); }  // (a REQUIRE here would catch the exception itself)
  catch(const PSS::Invalid_input& e)
  {
    CHECK(boost::num_vertices(skeleton) == 0);
    CHECK(std::string(e.what()).size() > 0);
    return int(e.code());
  }
  REQUIRE(done);
  if(out) *out = skeleton;
  return -1;
}

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// a random order of 0..n-1 (Fisher-Yates with CGAL::Random, fixed seed)
std::vector<std::size_t> random_order(std::size_t n, unsigned int seed)
{
  CGAL::Random rng(seed);
  return Ground_truth::internal::random_order(n, rng);
}

// point j of the result is points[order[j]]
Points permuted(const Points& points, const std::vector<std::size_t>& order)
{
  Points out;
  for(std::size_t i : order) out.push_back(points[i]);
  return out;
}

} // namespace

// ---- determinism, concurrency tag, input order ----------------------------------------------

TEST_CASE("Determinism: five runs give byte-identical PLY and identical correspondence", "[robustness][determinism]")
{
  for(const Points& points : {y_points(), human_points()})
  {
    const Skeleton first = skeletonize(points);
    check_valid(first, points);
    const std::string reference = ply(first);
    const auto reference_correspondence = correspondence(first);
    for(int run = 1; run < 5; ++run)
    {
      const Skeleton again = skeletonize(points);
      CHECK(ply(again) == reference);
      CHECK(correspondence(again) == reference_correspondence);
    }
  }
}

TEST_CASE("Sequential_tag and Parallel_tag give byte-identical skeletons", "[robustness][determinism]")
{
  for(const Points& points : {y_points(), human_points()})
  {
    const Skeleton parallel = skeletonize<Parallel_skeletonization>(points);
    const Skeleton sequential = skeletonize<Sequential_skeletonization>(points);
    CHECK(ply(sequential) == ply(parallel));
    CHECK(correspondence(sequential) == correspondence(parallel));
  }
}

TEST_CASE("A permutation of the input gives the same topology and a skeleton within 1% of the diagonal",
          "[robustness][order]")
{
  for(const Points& points : {y_points(), human_points()})
  {
    const std::vector<std::size_t> order = random_order(points.size(), 2024);
    const Points shuffled = permuted(points, order);

    const Skeleton a = skeletonize(points), b = skeletonize(shuffled);
    check_valid(b, shuffled);
    INFO("original: " << to_string(topology(a)) << "; permuted: " << to_string(topology(b)));
    CHECK(topology(a) == topology(b));
    const double d = hausdorff(a, b);
    WARN("permutation: Hausdorff " << d / diagonal(points) << " of the diagonal");
    CHECK(d <= 0.01 * diagonal(points));

    // the correspondence follows the points: input point order[j] of `points` is point j of
    // `shuffled`; both must go to vertices at the same place (within the same tolerance
    // plus the local vertex spacing, i.e. nearby vertices of the two skeletons)
    std::vector<V> vertex_of_a(points.size()), vertex_of_b(points.size());
    for(auto v : CGAL::make_range(boost::vertices(a)))
      for(std::size_t i : a[v].correspondence) vertex_of_a[i] = to_v(a[v].point);
    for(auto v : CGAL::make_range(boost::vertices(b)))
      for(std::size_t j : b[v].correspondence) vertex_of_b[order[j]] = to_v(b[v].point);
    std::size_t far = 0;
    for(std::size_t i = 0; i < points.size(); ++i)
      if((vertex_of_a[i] - vertex_of_b[i]).norm() > 0.1 * diagonal(points)) ++far;
    CHECK(far <= points.size() / 100);
  }
}

// ---- invariance under similarities ----------------------------------------------------------

TEST_CASE("Rotation, translation and scaling map the skeleton by the same similarity", "[robustness][invariance]")
{
  // The stick human and the uneven Y have three distinct principal axes (a torus or a regular
  // Y would have a degenerate covariance, whose principal frame is arbitrary).
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, V(1, 2, 3).normalized()).toRotationMatrix();
  struct Similarity { std::string name; double scale; Eigen::Matrix3d rotation; double offset_in_diagonals; };
  const std::vector<Similarity> similarities = {
    {"rotation 1.1 rad about (1,2,3)", 1, R, 0},
    {"translation by 1e3 diagonals", 1, Eigen::Matrix3d::Identity(), 1e3},
    {"scale 1e-3", 1e-3, Eigen::Matrix3d::Identity(), 0},
    {"scale 0.05", 0.05, Eigen::Matrix3d::Identity(), 0},
    {"scale 7", 7, Eigen::Matrix3d::Identity(), 0},
    {"scale 1e3", 1e3, Eigen::Matrix3d::Identity(), 0},
    {"rotation, scale 30 and translation", 30, R, 10}};

  for(const bool human : {true, false})
  {
    const Points points = human ? human_points() : y_points();
    const double diag = diagonal(points);
    const Skeleton reference = skeletonize(points);
    check_valid(reference, points);
    const Shape_of_graph reference_topology = topology(reference);
    INFO((human ? "stick human" : "Y") << ", reference: " << to_string(reference_topology));
    if(human) CHECK(human_topology(reference) == stick_human().expected_topology());

    for(const Similarity& s : similarities)
    {
      const V offset = s.offset_in_diagonals * diag * V(0.6, -0.48, 0.64);
      const std::function<V(const V&)> f = [&](const V& p) { return V(s.scale * (s.rotation * p) + offset); };
      const std::function<V(const V&)> inverse = [&](const V& p) { return V(s.rotation.transpose() * (p - offset) / s.scale); };
      const Points moved = transformed(points, f);
      const Skeleton skeleton = skeletonize(moved);
      check_valid(skeleton, moved);
      INFO(s.name << ": " << to_string(topology(skeleton)));
      CHECK(topology(skeleton) == reference_topology);
      if(human) CHECK(human_topology(skeleton, inverse, s.scale) == stick_human().expected_topology());
      const double d = hausdorff(transformed(reference, f, s.scale), skeleton);
      WARN((human ? "stick human, " : "Y, ") << s.name << ": Hausdorff " << d / (s.scale * diag) << " of the diagonal");
      CHECK(d <= 0.01 * s.scale * diag);
    }
  }
}

// ---- cancellation ---------------------------------------------------------------------------

TEST_CASE("A callback returning false cancels promptly and leaves the skeleton empty", "[robustness][cancel]")
{
  const Points points = human_points(12000);
  Clock::time_point start = Clock::now();
  const Skeleton full = skeletonize(points);
  const double full_time = seconds_since(start);
  const std::string full_ply = ply(full);

  // inside the normal estimation (0.03-0.18), at the ends of the stages, and at the very end
  for(const double at : {0.0, 0.05, 0.3, 0.5, 0.72, 0.8, 0.86, 0.9, 1.0})
  {
    INFO("cancel at fraction " << at);
    Parallel_skeletonization sk(points);
    // CGAL's parallel normal estimation calls the callback from a thread of its own
    std::atomic<int> calls_after_false(0);
    std::atomic<bool> refused(false);
    std::atomic<long long> refused_at(0);
    std::atomic<double> last(-1);
    std::atomic<bool> monotone(true);
    sk.set_callback([&](double f)
    {
      if(refused) { ++calls_after_false; return false; }
      if(!(f >= last.load() - 1e-12) || !(f >= 0 && f <= 1)) monotone = false;
      last = f;
      if(f + 1e-12 < at) return true;
      refused_at = Clock::now().time_since_epoch().count();
      refused = true;
      return false;
    });
    Skeleton skeleton;
    boost::add_vertex(skeleton);
    start = Clock::now();
    CHECK_FALSE(sk(skeleton));
    const Clock::time_point end = Clock::now();
    CHECK(refused);
    CHECK(boost::num_vertices(skeleton) == 0);
    CHECK(monotone);
    CHECK(calls_after_false <= 2);  // a parallel loop may call it once more while stopping
    // from the refusal to the return: unwinding only, far below a full run
    const double after = std::chrono::duration<double>(end - Clock::time_point(Clock::duration(refused_at.load()))).count();
    INFO("full run " << full_time << " s, cancelled run " << seconds_since(start) << " s, " << after << " s after the refusal");
    CHECK(after < 0.2 * full_time);
    if(at == 0.0) CHECK(std::chrono::duration<double>(end - start).count() < 0.5 * full_time);

    // the object stays usable: without the callback the run resumes and gives the full result
    if(at == 0.05 || at == 0.5 || at == 0.86 || at == 1.0)
    {
      sk.set_callback(nullptr);
      Skeleton resumed;
      CHECK(sk(resumed));
      CHECK(ply(resumed) == full_ply);
    }
  }

  // the free function returns false and leaves the skeleton empty
  Skeleton skeleton;
  boost::add_vertex(skeleton);
  CHECK_FALSE(CGAL::extract_hybrid_feature_point_skeleton(points, skeleton, PSS::Parameters(),
                CGAL::parameters::callback(std::function<bool(double)>([](double f) { return f < 0.4; }))));
  CHECK(boost::num_vertices(skeleton) == 0);
}

// ---- concurrent runs ------------------------------------------------------------------------

TEST_CASE("Two skeletonizations in two threads at once equal the runs one after the other", "[robustness][threads]")
{
  const Points a = y_points(), b = human_points();
  const std::string ply_a = ply(skeletonize(a)), ply_b = ply(skeletonize(b));
  const std::string sequential_a = ply(skeletonize<Sequential_skeletonization>(a));

  for(int round = 0; round < 2; ++round)
  {
    // Catch2's assertions are not thread-safe: the threads only compute
    std::string out[3];
    std::string error[3];
    auto job = [&](int k, const Points& points, bool sequential)
    {
      try
      {
        Skeleton s;
        bool ok = false;
        if(sequential) { Sequential_skeletonization sk(points); ok = sk(s); }
        else { Parallel_skeletonization sk(points); ok = sk(s); }
        if(!ok) error[k] = "cancelled";
        std::ostringstream o;
        PSS::IO::write_PLY(o, s);
        out[k] = o.str();
      }
      catch(const std::exception& e) { error[k] = e.what(); }
    };
    std::thread t0(job, 0, std::cref(a), false), t1(job, 1, std::cref(b), false), t2(job, 2, std::cref(a), true);
    t0.join(); t1.join(); t2.join();
    for(const std::string& e : error) CHECK(e.empty());
    CHECK(out[0] == ply_a);
    CHECK(out[1] == ply_b);
    CHECK(out[2] == sequential_a);
    CHECK(out[2] == ply_a);
  }
}

// ---- paper mode -----------------------------------------------------------------------------

// Regression test of library bug 1 (fixed): with Relevant_point_rule::Paper_nearest no
// feature point is "on ray", and compute_relevant_points() built internal::Neighbor_search on the
// empty vector of on-ray points: a null reference (&points[0], reported by UBSan) and
// CGAL_assertion(!pts.empty()) of Kd_tree::build() failing in a Debug build. It now builds no
// search tree on no point; the sanitizer run (scripts/run_sanitizer_tests.sh) runs this test.
TEST_CASE("Paper mode gives a valid skeleton (bug 1)", "[robustness][paper]")
{
  const Points points = human_points();
  Parallel_skeletonization sk(points);
  sk.set_options(PSS::Parameters::paper_mode());
  Skeleton skeleton;
  REQUIRE(sk(skeleton));
  check_valid(skeleton, points);
}

// ---- bad input ------------------------------------------------------------------------------

TEST_CASE("Non-finite coordinates: Invalid_input::Non_finite_coordinate", "[robustness][input]")
{
  const Points clean = y_points(3000);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for(const Point& bad : {Point(nan, 0, 0), Point(0, nan, nan), Point(inf, 0, 0), Point(0, 0, -inf), Point(nan, inf, -inf)})
    for(std::size_t where : {std::size_t(0), std::size_t(1234), clean.size() - 1})
    {
      Points points = clean;
      points[where] = bad;
      CHECK(invalid_input_code(points) == int(PSS::Invalid_input::Non_finite_coordinate));
    }
  Points all_nan(500, Point(nan, nan, nan));
  CHECK(invalid_input_code(all_nan) == int(PSS::Invalid_input::Non_finite_coordinate));
}

TEST_CASE("Too few points: 0, 1, 10, 40, min_points - 1 and all identical", "[robustness][input]")
{
  const Points clean = y_points(3000);
  for(std::size_t n : {std::size_t(0), std::size_t(1), std::size_t(10), std::size_t(40), PSS::Parameters().min_points() - 1})
  {
    INFO(n << " points");
    CHECK(invalid_input_code(Points(clean.begin(), clean.begin() + std::ptrdiff_t(n))) == int(PSS::Invalid_input::Too_few_points));
    CHECK(invalid_input_code<Sequential_skeletonization>(Points(clean.begin(), clean.begin() + std::ptrdiff_t(n))) ==
          int(PSS::Invalid_input::Too_few_points));
  }
  CHECK(invalid_input_code(Points(5000, Point(1, 2, 3))) == int(PSS::Invalid_input::Too_few_points));
  CHECK(invalid_input_code(Points(5000, Point(0, 0, 0))) == int(PSS::Invalid_input::Too_few_points));
  // 1200 copies of 40 distinct points: too few distinct points
  Points copies;
  for(int c = 0; c < 30; ++c) copies.insert(copies.end(), clean.begin(), clean.begin() + 40);
  CHECK(invalid_input_code(copies) == int(PSS::Invalid_input::Too_few_points));
}

TEST_CASE("Half the points duplicated: the same skeleton, duplicates with their originals", "[robustness][input]")
{
  const Points clean = human_points();
  Points doubled = clean;
  for(std::size_t i = 0; i < clean.size(); i += 2) doubled.push_back(clean[i]);
  // and shuffled among the others, deterministically
  const std::vector<std::size_t> order = random_order(doubled.size(), 99);
  const Points mixed = permuted(doubled, order);

  const Skeleton a = skeletonize(clean), b = skeletonize(mixed);
  check_valid(b, mixed);
  INFO("clean: " << to_string(topology(a)) << "; with duplicates: " << to_string(topology(b)));
  CHECK(topology(b) == topology(a));
  CHECK(human_topology(b) == stick_human().expected_topology());
  CHECK(hausdorff(a, b) <= 0.01 * diagonal(clean));
  // equal points share their vertex
  std::vector<std::size_t> vertex_of(mixed.size());
  for(auto v : CGAL::make_range(boost::vertices(b)))
    for(std::size_t i : b[v].correspondence) vertex_of[i] = std::size_t(v);
  std::vector<std::size_t> first_of(doubled.size(), std::size_t(-1));
  std::size_t split = 0;
  for(std::size_t j = 0; j < mixed.size(); ++j)
  {
    const std::size_t original = order[j] < clean.size() ? order[j] : 2 * (order[j] - clean.size());
    if(first_of[original] == std::size_t(-1)) first_of[original] = vertex_of[j];
    else if(first_of[original] != vertex_of[j]) ++split;
  }
  CHECK(split == 0);
}

TEST_CASE("Collinear and coplanar points: Invalid_input::Degenerate_point_set", "[robustness][input]")
{
  CGAL::Random rng(5);
  Points line, tilted_line, plane, tilted_plane, two_points;
  const Eigen::Matrix3d R = test_shapes::random_rotation(3);
  for(int i = 0; i < 2000; ++i)
  {
    const double t = rng.get_double(-5, 5), u = rng.get_double(-2, 2);
    line.push_back(Point(t, 0, 0));
    tilted_line.push_back(to_p(R * V(t, 0, 0) + V(100, -3, 7)));
    plane.push_back(Point(t, u, 0));
    tilted_plane.push_back(to_p(R * V(t, u, 0) + V(1e3, 1e3, 1e3)));
    two_points.push_back(i % 2 ? Point(0, 0, 0) : Point(1, 1, 1));
  }
  CHECK(invalid_input_code(line) == int(PSS::Invalid_input::Degenerate_point_set));
  CHECK(invalid_input_code(tilted_line) == int(PSS::Invalid_input::Degenerate_point_set));
  CHECK(invalid_input_code(plane) == int(PSS::Invalid_input::Degenerate_point_set));
  CHECK(invalid_input_code(tilted_plane) == int(PSS::Invalid_input::Degenerate_point_set));
  CHECK(invalid_input_code(two_points) == int(PSS::Invalid_input::Too_few_points));
  // a sampled square sheet (a 3D shape of zero thickness)
  Points sheet;
  for(int i = 0; i < 60; ++i)
    for(int j = 0; j < 60; ++j) sheet.push_back(to_p(R * V(i * 0.1, j * 0.1, 0)));
  CHECK(invalid_input_code(sheet) == int(PSS::Invalid_input::Degenerate_point_set));
}

TEST_CASE("Coordinates around 1e12 and 1e-12: the right topology or Invalid_input, never garbage", "[robustness][input]")
{
  const Points clean = human_points(8000);
  const double diag = diagonal(clean);
  const Skeleton original = skeletonize(clean);
  struct Case { std::string name; double scale; V offset; };
  const std::vector<Case> cases = {
    {"scaled by 1e12", 1e12, V::Zero()},
    {"scaled by 1e-12", 1e-12, V::Zero()},
    {"translated to 1e12", 1, V(1e12, -1e12, 1e12)},
    {"scaled by 1e-12 and translated to 1e-10", 1e-12, V(1e-10, 1e-10, -1e-10)},
    {"scaled by 1e12 and translated to 1e14", 1e12, V(1e14, 0, 0)}};
  for(const Case& c : cases)
  {
    INFO(c.name);
    const std::function<V(const V&)> f = [&](const V& p) { return V(c.scale * p + c.offset); };
    const std::function<V(const V&)> inverse = [&](const V& p) { return V((p - c.offset) / c.scale); };
    const Points moved = transformed(clean, f);
    Skeleton skeleton;
    const int code = invalid_input_code(moved, &skeleton);
    if(code >= 0) { WARN(c.name << ": Invalid_input code " << code); continue; }
    check_valid(skeleton, moved);
    INFO(to_string(topology(skeleton)));
    CHECK(topology(skeleton) == topology(original));
    CHECK(human_topology(skeleton, inverse, c.scale) == stick_human().expected_topology());
    // At 1e12 a coordinate has an ulp of 1.2e-4, about 1e-3 of the point spacing: the input
    // itself moves. `rounded` is the skeleton of the rounded input: the moved points brought
    // back (for a translation the subtraction is exact, so `moved` is `rounded` translated
    // exactly), skeletonized near the origin, then moved again.
    // (for a scaling alone, the rounding of the input is relative and negligible)
    const Skeleton rounded = c.offset == V::Zero() ? original : skeletonize(transformed(moved, inverse));
    const double d_rounded = hausdorff(transformed(rounded, f, c.scale), skeleton);
    const double d_original = hausdorff(transformed(original, f, c.scale), skeleton);
    WARN(c.name << ": Hausdorff to the skeleton of the rounded input " << d_rounded / (c.scale * diag)
         << " of the diagonal, to that of the exact input " << d_original / (c.scale * diag));
    // 1% of the diagonal (measured: 0 to the rounded input, 0.7% to the exact one at 1e12)
    CHECK(d_rounded <= 0.01 * c.scale * diag);
    CHECK(d_original <= 0.01 * c.scale * diag);
  }
}

// Regression test of library bug 2 (fixed): copy_and_check_input() sizes the grid that
// merges duplicates with 1e-9 x (hi - lo).norm(), which squares the extents: it overflowed to
// infinity beyond about 1e154 and underflowed to 0 below about 1e-154, and then every point fell
// in one cell, so that a shape of thousands of distinct points was rejected as "too few distinct
// points: 1" (and the covariance test, overflowing near 1e153, called the shape coplanar). Extents
// beyond 1e150 or below 1e-150 are now Invalid_input::Coordinate_range.
TEST_CASE("Scales 1e150 to 1e200 and 1e-150 to 1e-200: the right topology or the right Invalid_input (bug 2)",
          "[robustness][input]")
{
  const Points clean = human_points(5000);
  for(const double scale : {1e150, 1e-150, 1e200, 1e-200})
  {
    INFO("scale " << scale);
    const Points moved = transformed(clean, [&](const V& p) { return V(scale * p); });
    Skeleton skeleton;
    const int code = invalid_input_code(moved, &skeleton);
    if(code >= 0)
    {
      // 5000 distinct points around a volume: neither reason applies
      CHECK(code != int(PSS::Invalid_input::Too_few_points));
      CHECK(code != int(PSS::Invalid_input::Degenerate_point_set));
      continue;
    }
    check_valid(skeleton, moved);
    CHECK(human_topology(skeleton, [&](const V& p) { return V(p / scale); }, scale) == stick_human().expected_topology());
  }
}

// Regression test of library bug 2, second part (fixed): when the range of a coordinate overflows
// (points at -1e308 and 1e308), (x - lo) / cell was inf / inf and the NaN was converted to
// std::int64_t: undefined behaviour (UBSan: "-nan is outside the range of representable values of
// type 'long'"). Now Invalid_input::Coordinate_range, before the grid.
TEST_CASE("A coordinate range beyond the double range: Invalid_input (bug 2)", "[robustness][input]")
{
  Points points = human_points(5000);
  points.push_back(Point(1e308, 0, 0));
  points.push_back(Point(-1e308, 0, 0));
  CHECK(invalid_input_code(points) >= 0);
}

TEST_CASE("Input normals of zero length or non-finite mark unused points", "[robustness][input][normals]")
{
  const Ground_truth::Sample<K> sample = Ground_truth::sample_surface(stick_human(), 10000, 21);
  const Points& points = sample.points;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto with = [&](const std::vector<Vector>& normals)
  {
    Points_with_normals pn;
    for(std::size_t i = 0; i < points.size(); ++i) pn.emplace_back(points[i], normals[i]);
    return pn;
  };
  // the code of the Invalid_input of a run with these normals, -1 for a (valid) skeleton
  auto run = [&](const Points_with_normals& pn, Skeleton& skeleton, Skeletonization_with_normals* out = nullptr) -> int
  {
    Skeletonization_with_normals local(pn, First_map());
    Skeletonization_with_normals& sk = out ? *out : local;
    sk.set_input_normals(Second_map());
    bool done = false;
    try { done = sk(skeleton); }
    catch(const PSS::Invalid_input& e) { CHECK(boost::num_vertices(skeleton) == 0); return int(e.code()); }
    REQUIRE(done);
    check_valid(skeleton, points);
    return -1;
  };

  SECTION("all zero: Invalid_input::No_oriented_normal")
  {
    const Points_with_normals pn = with(std::vector<Vector>(points.size(), Vector(0, 0, 0)));
    Skeleton skeleton;
    CHECK(run(pn, skeleton) == int(PSS::Invalid_input::No_oriented_normal));
    // through the free function and its normal_map
    Skeleton s2;
    int code = -1;
    try { CGAL::extract_hybrid_feature_point_skeleton(pn, s2, PSS::Parameters(), CGAL::parameters::point_map(First_map()).normal_map(Second_map())); }
    catch(const PSS::Invalid_input& e) { code = int(e.code()); }
    CHECK(code == int(PSS::Invalid_input::No_oriented_normal));
    CHECK(boost::num_vertices(s2) == 0);
  }

  SECTION("all NaN or infinite: Invalid_input::No_oriented_normal")
  {
    const double inf = std::numeric_limits<double>::infinity();
    Skeleton skeleton;
    CHECK(run(with(std::vector<Vector>(points.size(), Vector(nan, 0, nan))), skeleton) == int(PSS::Invalid_input::No_oriented_normal));
    CHECK(run(with(std::vector<Vector>(points.size(), Vector(inf, 0, 0))), skeleton) == int(PSS::Invalid_input::No_oriented_normal));
  }

  SECTION("10% zero, 1% NaN, the rest exact: a valid skeleton of the right topology")
  {
    std::vector<Vector> normals = sample.normals;
    for(std::size_t i = 0; i < normals.size(); i += 10) normals[i] = Vector(0, 0, 0);
    for(std::size_t i = 5; i < normals.size(); i += 100) normals[i] = Vector(nan, nan, nan);
    const Points_with_normals pn = with(normals);
    Skeletonization_with_normals sk(pn, First_map());
    Skeleton skeleton;
    REQUIRE(run(pn, skeleton, &sk) == -1);
    CHECK(sk.statistics().normals_from_input);
    CHECK(sk.statistics().unoriented_normals >= points.size() / 10);
    CHECK_FALSE(sk.has_oriented_normal(0));
    CHECK(human_topology(skeleton) == stick_human().expected_topology());
  }

}

// Regression test of bug 1 (see "Paper mode" above): with one usable normal no feature point is
// on ray.
TEST_CASE("One non-zero input normal: Invalid_input or a valid skeleton (bug 1)", "[robustness][input][normals]")
{
  const Ground_truth::Sample<K> sample = Ground_truth::sample_surface(stick_human(), 10000, 21);
  Points_with_normals pn;
  for(std::size_t i = 0; i < sample.points.size(); ++i)
    pn.emplace_back(sample.points[i], i == 7 ? sample.normals[i] : Vector(0, 0, 0));
  Skeletonization_with_normals sk(pn, First_map());
  sk.set_input_normals(Second_map());
  Skeleton skeleton;
  bool done = false;
  try { done = sk(skeleton); }
  catch(const PSS::Invalid_input& e)
  {
    CHECK(boost::num_vertices(skeleton) == 0);
    WARN("one normal: Invalid_input code " << int(e.code()) << ": " << e.what());
    return;
  }
  REQUIRE(done);
  check_valid(skeleton, sample.points);
}

TEST_CASE("10% outliers in the bounding box: no crash, a valid skeleton or Invalid_input", "[robustness][input]")
{
  const Ground_truth::Sample<K> sample = Ground_truth::sample_surface(stick_human(), 10000, 21);
  const Ground_truth::Sample<K> noisy = Ground_truth::add_outliers(sample, 0.1, 14);
  REQUIRE(noisy.points.size() == 11000);
  Skeleton skeleton;
  const int code = invalid_input_code(noisy.points, &skeleton);
  if(code >= 0) { WARN("10% outliers: Invalid_input code " << code); return; }
  check_valid(skeleton, noisy.points);
  WARN("10% outliers: " << to_string(topology(skeleton)) << ", quality-suite topology "
       << Ground_truth::to_string(human_topology(skeleton)) << " (expected "
       << Ground_truth::to_string(stick_human().expected_topology()) << ")");
  // most vertices still lie inside the solid
  std::size_t inside = 0;
  for(auto v : CGAL::make_range(boost::vertices(skeleton))) if(stick_human().is_inside(skeleton[v].point)) ++inside;
  CHECK(double(inside) >= 0.5 * double(boost::num_vertices(skeleton)));
}

TEST_CASE("Outliers in the box are left out: the sample kept, the far outliers removed, every point mapped",
          "[robustness][input][outliers]")
{
  const Ground_truth::Sample<K> sample = Ground_truth::sample_surface(stick_human(), 10000, 21);
  const Ground_truth::Sample<K> noisy = Ground_truth::add_outliers(sample, 0.01, 14);
  const std::size_t n = sample.points.size();
  REQUIRE(noisy.points.size() == n + 100);

  Parallel_skeletonization clean_run(sample.points);
  Skeleton clean;
  REQUIRE(clean_run(clean));
  CHECK(clean_run.statistics().outliers == 0);
  const double h = clean_run.statistics().average_spacing;

  Parallel_skeletonization run(noisy.points);
  Skeleton skeleton;
  REQUIRE(run(skeleton));
  check_valid(skeleton, noisy.points);
  // the outliers farther than 4 spacings from the surface sample
  std::size_t far = 0, far_removed = 0, flagged = 0;
  for(std::size_t i = 0; i < noisy.points.size(); ++i)
  {
    if(run.is_outlier(i)) ++flagged;
    if(i < n) { CHECK_FALSE(run.is_outlier(i)); continue; }
    const V p = to_v(noisy.points[i]);
    double nearest = std::numeric_limits<double>::infinity();
    for(const Point& q : sample.points) nearest = (std::min)(nearest, (to_v(q) - p).norm());
    if(nearest <= 4 * h) continue;
    ++far;
    if(run.is_outlier(i)) ++far_removed;
  }
  INFO(far_removed << " of " << far << " far outliers removed, " << flagged << " points flagged");
  CHECK(flagged == run.statistics().outliers);
  CHECK(far >= 50);
  CHECK(double(far_removed) >= 0.9 * double(far));
  // an outlier belongs to the vertex of its nearest kept point, with that point's normal
  std::vector<std::size_t> vertex_of(noisy.points.size(), std::size_t(-1));
  for(auto v : CGAL::make_range(boost::vertices(skeleton)))
    for(std::size_t i : skeleton[v].correspondence) vertex_of[i] = std::size_t(v);
  for(std::size_t i = n; i < noisy.points.size(); ++i)
  {
    if(!run.is_outlier(i)) continue;
    const V p = to_v(noisy.points[i]);
    std::size_t nearest = 0;
    for(std::size_t j = 1; j < noisy.points.size(); ++j)
      if(!run.is_outlier(j) && (to_v(noisy.points[j]) - p).squaredNorm() < (to_v(noisy.points[nearest]) - p).squaredNorm())
        nearest = j;
    CHECK(vertex_of[i] == vertex_of[nearest]);
    CHECK(run.normal(i) == run.normal(nearest));
  }
  CHECK(human_topology(skeleton) == stick_human().expected_topology());

  // with the ratio 0 every point stays
  Parallel_skeletonization kept(noisy.points);
  kept.set_options(PSS::Parameters().outlier_ratio(0));
  kept.prepare_input();
  CHECK(kept.statistics().outliers == 0);
  for(std::size_t i = 0; i < noisy.points.size(); ++i) CHECK_FALSE(kept.is_outlier(i));
}

TEST_CASE("Noise level: below 0.2 spacings on a clean sample, above 0.3 with noise of 1% of the diagonal",
          "[robustness][input][noise]")
{
  const Ground_truth::Sample<K> sample = Ground_truth::sample_surface(stick_human(), 10000, 21);
  Parallel_skeletonization clean(sample.points);
  clean.prepare_input();
  const Points noisy_points = Ground_truth::add_gaussian_noise(sample, 0.01, 16).points;
  Parallel_skeletonization noisy(noisy_points);
  noisy.prepare_input();
  INFO("clean " << clean.statistics().noise_level << ", noisy " << noisy.statistics().noise_level);
  CHECK(clean.statistics().noise_level > 0);
  CHECK(clean.statistics().noise_level < 0.2);
  CHECK(noisy.statistics().noise_level > 0.3);
}

TEST_CASE("Sparse input: a Y of about 90 or 180 points gets its three arms", "[robustness][input][sparse]")
{
  // y_points(n) keeps the samples outside the other arms: about 70% of n
  for(std::size_t n : {std::size_t(125), std::size_t(250)})
  {
    const Points points = y_points(n);
    INFO(points.size() << " points");
    CHECK(points.size() >= 80);
    Skeleton skeleton;
    REQUIRE(invalid_input_code(points, &skeleton) < 0);
    check_valid(skeleton, points);
    INFO(to_string(topology(skeleton)));
    CHECK(topology(skeleton) == Shape_of_graph({1, 3, 1, 0}));
  }
}
