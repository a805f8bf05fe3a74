// End-to-end tests: from sampled points to the skeleton,
// on shapes whose answer is known and on real models.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Hybrid_feature_point_skeletonization.h>
#include <CGAL/extract_hybrid_feature_point_skeleton.h>
#include <CGAL/Point_set_skeletonization/IO/write_skeleton.h>
#include <CGAL/Point_set_skeletonization/coverage.h>

#include <catch2/catch.hpp>

#include "test_shapes.h"
#include "test_support.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

using namespace test_shapes;
namespace PSS = CGAL::Point_set_skeletonization;
typedef CGAL::Epick K;
typedef std::vector<K::Point_3> Points;
typedef CGAL::Hybrid_feature_point_skeletonization<Points> Skeletonization;
typedef Skeletonization::Skeleton Skeleton;

namespace {

V to_v(const K::Point_3& p) { return V(p.x(), p.y(), p.z()); }

struct Run
{
  Points points;
  std::unique_ptr<Skeletonization> skeletonization;
  Skeleton skeleton;
  test_support::Topology topology;

  explicit Run(const Points& p, const PSS::Parameters& options = PSS::Parameters()) : points(p)
  {
    skeletonization.reset(new Skeletonization(points));
    skeletonization->set_options(options);
    REQUIRE((*skeletonization)(skeleton));
    topology = test_support::topology(skeleton);
    INFO(topology);
  }

  // mean and largest distance of the skeleton vertices to the axes, in units of r
  std::pair<double, double> axis_distance(const std::vector<Capsule>& axes, double r) const
  {
    double sum = 0, worst = 0;
    for(auto v : CGAL::make_range(boost::vertices(skeleton)))
    {
      const double d = distance_to_axes(to_v(skeleton[v].point), axes) / r;
      sum += d;
      worst = (std::max)(worst, d);
    }
    return std::make_pair(sum / double(boost::num_vertices(skeleton)), worst);
  }
};

std::vector<Capsule> circle(double R, double r, V center = V::Zero())
{
  std::vector<Capsule> axis;
  for(int i = 0; i < 720; ++i)
  {
    const double a = 2 * pi * i / 720, b = 2 * pi * (i + 1) / 720;
    axis.push_back({center + V(R * std::cos(a), R * std::sin(a), 0), center + V(R * std::cos(b), R * std::sin(b), 0), r});
  }
  return axis;
}

std::vector<Capsule> star_arms(std::size_t n, double length, double r)
{
  std::vector<Capsule> arms;
  for(std::size_t i = 0; i < n; ++i)
  {
    const double t = 2 * pi * double(i) / double(n);
    arms.push_back({V::Zero(), V(length * std::cos(t), length * std::sin(t), 0), r});
  }
  return arms;
}

std::size_t nearest_arm(const V& p, const std::vector<Capsule>& arms)
{
  std::size_t best = 0;
  for(std::size_t a = 1; a < arms.size(); ++a)
    if(distance_to_segment(p, arms[a].a, arms[a].b) < distance_to_segment(p, arms[best].a, arms[best].b)) best = a;
  return best;
}

// group -> number of centroids per arm
std::map<std::size_t, std::vector<std::size_t> > group_table(const Skeletonization& sk, const std::vector<Capsule>& arms)
{
  std::map<std::size_t, std::vector<std::size_t> > table;
  for(std::size_t c = 0; c < sk.number_of_centroids(); ++c)
  {
    std::vector<std::size_t>& row = table[sk.centroid_group(c)];
    row.resize(arms.size(), 0);
    ++row[nearest_arm(to_v(sk.centroid(c)), arms)];
  }
  return table;
}

// properties every skeleton must have
void check_skeleton_invariants(const Skeleton& skeleton, std::size_t number_of_points, std::size_t components = 1)
{
  const test_support::Topology t = test_support::topology(skeleton);
  CHECK_FALSE(t.self_loops);
  CHECK_FALSE(t.parallel_edges);
  CHECK(t.components == components);
  std::vector<int> seen(number_of_points, 0);
  for(auto v : CGAL::make_range(boost::vertices(skeleton)))
  {
    CHECK(skeleton[v].radius > 0);
    for(std::size_t i : skeleton[v].correspondence)
    {
      REQUIRE(i < number_of_points);
      ++seen[i];
    }
  }
  CHECK(std::count(seen.begin(), seen.end(), 1) == std::ptrdiff_t(number_of_points));
}

} // namespace

TEST_CASE("Y: spectral clustering gives one group per arm", "[clustering]")
{
  const std::vector<Capsule> arms = y_arms(1, 6, 6, 6);
  Points points = to_points(capsule_union(arms, 20000).points);
  Skeletonization sk(points);
  sk.cluster_centroids();
  const auto table = group_table(sk, arms);
  INFO("K = " << sk.statistics().spectral_clusters << ", groups " << sk.statistics().groups);
  std::vector<int> arm_has_group(arms.size(), 0);
  for(const auto& row : table)
  {
    const std::size_t total = std::accumulate(row.second.begin(), row.second.end(), std::size_t(0));
    const std::size_t best = std::size_t(std::max_element(row.second.begin(), row.second.end()) - row.second.begin());
    INFO("group " << row.first << ": " << total << " centroids, " << row.second[best] << " from arm " << best);
    if(total >= 50)
    {
      CHECK(double(row.second[best]) >= 0.9 * double(total));
      ++arm_has_group[best];
    }
  }
  for(std::size_t a = 0; a < arms.size(); ++a) CHECK(arm_has_group[a] == 1);
}

TEST_CASE("5-arm star: at least five groups, none mixing two arms", "[clustering]")
{
  const std::vector<Capsule> arms = star_arms(5, 6, 1);
  Points points = to_points(capsule_union(arms, 25000).points);
  Skeletonization sk(points);
  sk.cluster_centroids();
  const auto table = group_table(sk, arms);
  CHECK(table.size() >= 5);
  for(const auto& row : table)
  {
    const std::size_t total = std::accumulate(row.second.begin(), row.second.end(), std::size_t(0));
    std::vector<std::size_t> sorted = row.second;
    std::sort(sorted.rbegin(), sorted.rend());
    INFO("group " << row.first << ": " << total << " centroids, second arm " << sorted[1]);
    CHECK(double(sorted[1]) <= 0.1 * double(total));
  }
}

TEST_CASE("Skeletal points lie on the axes of a cylinder, a torus and a Y", "[clustering]")
{
  struct Case { std::string name; Points points; std::vector<Capsule> axes; };
  std::vector<Case> cases;
  cases.push_back({"cylinder", to_points(open_cylinder(10000, 1, 8).points), {{V(0, 0, 0), V(0, 0, 8), 1}}});
  cases.push_back({"torus", to_points(torus(20000, 3, 1).points), circle(3, 1)});
  const std::vector<Capsule> arms = y_arms(1, 6, 6, 6);
  cases.push_back({"Y", to_points(capsule_union(arms, 20000).points), arms});
  for(Case& c : cases)
  {
    Skeletonization sk(c.points);
    sk.cluster_centroids();
    double sum = 0;
    for(std::size_t s = 0; s < sk.number_of_skeletal_points(); ++s) sum += distance_to_axes(to_v(sk.skeletal_point(s)), c.axes);
    INFO(c.name << ": " << sk.number_of_skeletal_points() << " skeletal points");
    CHECK(sk.number_of_skeletal_points() >= 10);
    CHECK(sum / double(sk.number_of_skeletal_points()) < 0.1);
  }
}

TEST_CASE("Capped cylinder: one chain on the axis", "[skeleton]")
{
  const Run run(to_points(capped_cylinder(10000, 1, 10).points));
  CHECK(run.topology.endpoints == 2);
  CHECK(run.topology.junctions == 0);
  CHECK(run.topology.cycles == 0);
  CHECK(run.axis_distance({{V(0, 0, 0), V(0, 0, 10), 1}}, 1).second <= 0.1);
  for(auto v : CGAL::make_range(boost::vertices(run.skeleton)))
  {
    if(boost::degree(v, run.skeleton) != 1) continue;
    const V p = to_v(run.skeleton[v].point);
    CHECK((std::min)((p - V(0, 0, 0)).norm(), (p - V(0, 0, 10)).norm()) <= 1.5);
  }
  check_skeleton_invariants(run.skeleton, run.points.size());
}

TEST_CASE("Y: one junction, three endpoints, centred", "[skeleton]")
{
  const std::vector<Capsule> arms = y_arms(1, 6, 6, 6);
  const Run run(to_points(capsule_union(arms, 20000).points));
  CHECK(run.topology.junctions == 1);
  CHECK(run.topology.endpoints == 3);
  CHECK(run.topology.cycles == 0);
  CHECK(run.axis_distance(arms, 1).second <= 0.15);
  check_skeleton_invariants(run.skeleton, run.points.size());
}

TEST_CASE("Torus: one cycle, no endpoint", "[skeleton]")
{
  const Run run(to_points(torus(20000, 3, 1).points));
  CHECK(run.topology.cycles == 1);
  CHECK(run.topology.endpoints == 0);
  CHECK(run.axis_distance(circle(3, 1), 1).first <= 0.1);
  check_skeleton_invariants(run.skeleton, run.points.size());
}

TEST_CASE("A solid of genus 2: two independent cycles", "[skeleton]")
{
  const Run run(to_points(double_torus(30000, 3, 1).points));
  CHECK(run.topology.cycles == 2);
  check_skeleton_invariants(run.skeleton, run.points.size());
}

TEST_CASE("Stick human: five endpoints, no cycle", "[skeleton]")
{
  const Run run(to_points(capsule_union(stick_human(), 30000).points));
  CHECK(run.topology.endpoints == 5);
  CHECK(run.topology.cycles == 0);
  check_skeleton_invariants(run.skeleton, run.points.size());
}

// the number of edges of `skeleton` with one end on each side of the plane x = x0
std::size_t edges_across(const Skeleton& skeleton, double x0)
{
  std::size_t across = 0;
  for(auto e : CGAL::make_range(boost::edges(skeleton)))
    if((skeleton[boost::source(e, skeleton)].point.x() < x0) != (skeleton[boost::target(e, skeleton)].point.x() < x0)) ++across;
  return across;
}

TEST_CASE("Several objects: two tubes side by side give two chains and no bridge", "[skeleton][objects]")
{
  // capped cylinders of radius 1 whose axes are 3 apart: a gap of one radius between them
  Sample a = capped_cylinder(8000, 1, 8, 2);
  const Sample b = capped_cylinder(8000, 1, 8, 3);
  for(const V& p : b.points) a.points.push_back(p + V(3, 0, 0));
  const Run run(to_points(a.points));
  CHECK(run.topology.components == 2);
  CHECK(run.topology.endpoints == 4);
  CHECK(run.topology.junctions == 0);
  CHECK(run.skeletonization->statistics().objects == 2);
  CHECK(edges_across(run.skeleton, 1.5) == 0);
  CHECK(run.axis_distance({{V(0, 0, 0), V(0, 0, 8), 1}, {V(3, 0, 0), V(3, 0, 8), 1}}, 1).second <= 0.2);
  check_skeleton_invariants(run.skeleton, run.points.size(), 2);
}

TEST_CASE("Several objects: a hand beside a torus, each with its own skeleton", "[skeleton][objects][real]")
{
  Points points = test_support::sample_mesh(test_support::read_mesh("hand.off"), 15000);
  const double diag = test_support::bbox_diagonal(points);
  double x_max = -1e300, y_mid = 0, z_mid = 0;
  for(const auto& p : points) { x_max = (std::max)(x_max, p.x()); y_mid += p.y(); z_mid += p.z(); }
  y_mid /= double(points.size());
  z_mid /= double(points.size());
  // a torus of tube radius 0.04 diag whose outer side is 0.1 diag beyond the hand
  const double r = 0.04 * diag, R = 0.12 * diag;
  const V centre(x_max + 0.1 * diag + R + r, y_mid, z_mid);
  for(const V& p : torus(8000, R, r).points) points.push_back(K::Point_3(p[0] + centre[0], p[1] + centre[1], p[2] + centre[2]));
  const Run run(points);
  CHECK(run.topology.components == 2);
  CHECK(run.skeletonization->statistics().objects == 2);
  CHECK(edges_across(run.skeleton, x_max + 0.05 * diag) == 0);
  // the torus part is one cycle
  Skeleton torus_part;
  std::map<Skeleton::vertex_descriptor, Skeleton::vertex_descriptor> copy;
  for(auto v : CGAL::make_range(boost::vertices(run.skeleton)))
    if(run.skeleton[v].point.x() > x_max + 0.05 * diag) copy[v] = boost::add_vertex(run.skeleton[v], torus_part);
  for(auto e : CGAL::make_range(boost::edges(run.skeleton)))
  {
    auto s = copy.find(boost::source(e, run.skeleton)), t = copy.find(boost::target(e, run.skeleton));
    if(s != copy.end() && t != copy.end()) boost::add_edge(s->second, t->second, torus_part);
  }
  const test_support::Topology torus_topology = test_support::topology(torus_part);
  INFO(torus_topology);
  CHECK(torus_topology.components == 1);
  CHECK(torus_topology.cycles == 1);
  check_skeleton_invariants(run.skeleton, run.points.size(), 2);
}

TEST_CASE("A thin plate: the thin-part warning and level sets give a curve across it where the paper's stages give a net", "[skeleton][thin]")
{
  // 8 x 8 x 0.15 at 15 000 points: the plate is about 1.5 spacings thick, thinner than the
  // reach of the MST orientation, so both faces get normals of one sign and no chord crosses it
  // (at 3 spacings, the tree flips one face with a seam along the rim, which is mended)
  const double a = 8, c = 0.15;
  const Points plate = to_points(box_surface(15000, a, a, c).points);
  {
    const Run run(plate);
    const PSS::Statistics& st = run.skeletonization->statistics();
    CHECK(st.thin_part_warning);
    CHECK(st.level_sets);
    CHECK_FALSE(st.surface_fallback);
    check_skeleton_invariants(run.skeleton, run.points.size(), 1);
    CHECK(run.topology.cycles == 0);
    // a few curves from corner to corner (not yet the single medial curve), where the
    // fallback below spreads hundreds of vertices over the plate
    CHECK(run.topology.vertices <= 60);
    double largest_offset = 0, extent = 0;
    for(auto v : CGAL::make_range(boost::vertices(run.skeleton)))
    {
      const K::Point_3& p = run.skeleton[v].point;
      largest_offset = (std::max)(largest_offset, std::abs(p.z() - 0.5 * c));
      for(auto w : CGAL::make_range(boost::vertices(run.skeleton)))
        extent = (std::max)(extent, std::sqrt(CGAL::squared_distance(p, run.skeleton[w].point)));
    }
    CHECK(largest_offset <= 0.5 * c * (1 + 1e-9));   // between the faces
    CHECK(extent >= a);   // from corner to corner, or across
  }

  // the paper's stages with the surface fallback: a graph over the plate
  const Run run(plate, PSS::Parameters().skeleton_method(PSS::Skeleton_method::Feature_points));
  const PSS::Statistics& st = run.skeletonization->statistics();
  CHECK(st.thin_part_warning);
  CHECK(st.surface_fallback);
  check_skeleton_invariants(run.skeleton, run.points.size(), 1);
  // off both faces, near the mid-surface on the whole, and spanning the plate
  double lo[2] = {a, a}, hi[2] = {0, 0}, largest_offset = 0, mean_offset = 0;
  for(auto v : CGAL::make_range(boost::vertices(run.skeleton)))
  {
    const K::Point_3& p = run.skeleton[v].point;
    const double offset = std::abs(p.z() - 0.5 * c);
    largest_offset = (std::max)(largest_offset, offset);
    mean_offset += offset / double(boost::num_vertices(run.skeleton));
    for(int k = 0; k < 2; ++k) { lo[k] = (std::min)(lo[k], p[k]); hi[k] = (std::max)(hi[k], p[k]); }
  }
  CHECK(largest_offset <= 0.4 * c);
  CHECK(mean_offset <= 0.1 * c);
  for(int k = 0; k < 2; ++k) CHECK(hi[k] - lo[k] >= 0.8 * a);

  // without the fallback (and in paper mode), the paper's answer: no skeleton
  Points points = run.points;
  Skeletonization plain(points);
  plain.set_options(PSS::Parameters().surface_fallback(false).skeleton_method(PSS::Skeleton_method::Feature_points));
  Skeleton skeleton;
  try
  {
    plain(skeleton);
    FAIL("no Invalid_input");
  }
  catch(const PSS::Invalid_input& e)
  {
    CHECK(e.code() == PSS::Invalid_input::No_skeleton);
    CHECK(plain.statistics().thin_part_warning);
    CHECK_FALSE(plain.statistics().surface_fallback);
  }
  CHECK(boost::num_vertices(skeleton) == 0);
}

TEST_CASE("A single-view scan (hippo1.ply): the thin-part warning and level sets give one tree per object", "[skeleton][thin][real]")
{
  // a scanned hippo seen from one side, no opposite side anywhere: a height field in two
  // pieces, the rear leg cut off by occlusion and the rest (the front leg's strip, sparse,
  // lies within three of its spacings of the body, which is no gap)
  CGAL::Point_set_3<K::Point_3> input;
  REQUIRE(CGAL::IO::read_point_set(test_support::data_file("hippo1.ply"), input));
  Points points(input.points().begin(), input.points().end());
  const Run run(points);
  const PSS::Statistics& st = run.skeletonization->statistics();
  CHECK(st.thin_part_warning);
  CHECK(st.level_sets);
  CHECK_FALSE(st.surface_fallback);
  CHECK(st.objects == 2);
  CHECK(run.topology.components == 2);
  CHECK(run.topology.cycles == 0);
  check_skeleton_invariants(run.skeleton, run.points.size(), st.objects);
}

TEST_CASE("A closed tube has no thin-part warning", "[skeleton][thin]")
{
  const Run run(to_points(capped_cylinder(10000, 1, 8).points));
  CHECK_FALSE(run.skeletonization->statistics().thin_part_warning);
  CHECK_FALSE(run.skeletonization->statistics().surface_fallback);
}

TEST_CASE("A missing patch inside one object leaves it one object", "[skeleton][objects]")
{
  // a ball of radius 0.8 cut out of the side of a capped cylinder: a hole, not a separation
  const Sample full = capped_cylinder(12000, 1, 10);
  std::vector<V> kept;
  for(const V& p : full.points)
    if((p - V(1, 0, 5)).norm() > 0.8) kept.push_back(p);
  REQUIRE(kept.size() < full.points.size());
  const Run run(to_points(kept));
  CHECK(run.skeletonization->statistics().objects == 1);
  CHECK(run.topology.endpoints == 2);
  CHECK(run.topology.junctions == 0);
  check_skeleton_invariants(run.skeleton, run.points.size());
}

TEST_CASE("Real models: knot.off has one cycle, eight.off and double-torus-example.off two, at 20 000 and 5 000 points", "[skeleton][real]")
{
  // at 20 000 and 5 000 points (tubes a few spacings thick; at 5 000, the orientation of the
  // knot's normals hops where its tube passes close to itself, and is mended, and a stretch of
  // one lobe keeps a centroid only through the long pairs that fill gaps): one loop round each
  // handle, no loose end
  const std::vector<std::tuple<std::string, std::size_t, std::vector<std::size_t> > > models = {
    {"knot.off", 1, {20000, 5000}}, {"eight.off", 2, {20000, 5000}}, {"double-torus-example.off", 2, {20000, 5000}}};
  for(const auto& [name, genus, sizes] : models)
  {
    const test_support::Mesh mesh = test_support::read_mesh(name);
    for(std::size_t n : sizes)
    {
      const Run run(test_support::sample_mesh(mesh, n));
      INFO(name << " at " << n << " points: " << run.topology);
      CHECK(run.topology.components == 1);
      CHECK(run.topology.cycles == genus);
      CHECK(run.topology.endpoints == 0);
      check_skeleton_invariants(run.skeleton, run.points.size());
    }
  }
}

TEST_CASE("Mesh vertices as points: knot.off one cycle, eight.off two, man.off one tree", "[skeleton][real][sparse]")
{
  // Sparse (315 and 2 080 vertices) or anisotropic (rings of vertices along the limbs of the
  // man): the level sets make the skeleton of the closed tubes, and their strong links close
  // the handles; the man's vertex rings, close along each ring and far apart between rings,
  // are no thin part.
  const std::vector<std::pair<std::string, std::size_t> > models = {{"knot.off", 1}, {"eight.off", 2}, {"man.off", 0}};
  for(const auto& model : models)
  {
    const test_support::Mesh mesh = test_support::read_mesh(model.first);
    Points vertices;
    for(auto v : mesh.vertices()) vertices.push_back(mesh.point(v));
    const Run run(vertices);
    INFO(model.first << ": " << run.topology);
    CHECK(run.topology.components == 1);
    CHECK(run.topology.cycles == model.second);
    if(model.second == 0) CHECK(run.topology.endpoints == 5);   // head, two hands, two feet
    check_skeleton_invariants(run.skeleton, run.points.size());
  }
}

TEST_CASE("Real model: man.off gives one tree inside the mesh", "[skeleton][real]")
{
  const test_support::Mesh mesh = test_support::read_mesh("man.off");
  const Run run(test_support::sample_mesh(mesh, 20000));
  CHECK(run.topology.cycles == 0);
  CHECK(run.topology.components == 1);
  CGAL::Side_of_triangle_mesh<test_support::Mesh, K> inside(mesh);
  std::size_t in = 0;
  for(auto v : CGAL::make_range(boost::vertices(run.skeleton)))
    if(inside(run.skeleton[v].point) == CGAL::ON_BOUNDED_SIDE) ++in;
  INFO(in << " of " << run.topology.vertices << " vertices inside");
  CHECK(double(in) >= 0.95 * double(run.topology.vertices));
  check_skeleton_invariants(run.skeleton, run.points.size());
}

TEST_CASE("The outputs parse back with the skeleton's counts", "[skeleton][io]")
{
  const Run run(to_points(capsule_union(y_arms(1, 5, 4, 3), 10000).points));
  std::stringstream ply;
  REQUIRE(PSS::IO::write_PLY(ply, run.skeleton));
  std::string word;
  std::size_t vertices = 0, edges = 0;
  while(ply >> word && word != "end_header")
    if(word == "element") { std::string kind; std::size_t count; ply >> kind >> count; (kind == "vertex" ? vertices : edges) = count; }
  CHECK(vertices == run.topology.vertices);
  CHECK(edges == run.topology.edges);
  for(std::size_t v = 0; v < vertices; ++v)
  {
    double x, y, z, r;
    REQUIRE(ply >> x >> y >> z >> r);
    CHECK(V(x, y, z) == to_v(run.skeleton[v].point));
  }
  for(std::size_t e = 0; e < edges; ++e)
  {
    std::size_t a, b;
    REQUIRE(ply >> a >> b);
    CHECK(boost::edge(a, b, run.skeleton).second);
  }

  std::stringstream polylines;
  REQUIRE(PSS::IO::write_polylines(polylines, run.skeleton));
  std::size_t segments = 0, line_count = 0;
  std::string line;
  while(std::getline(polylines, line))
  {
    std::istringstream in(line);
    std::size_t count;
    REQUIRE(in >> count);
    segments += count - 1;
    ++line_count;
  }
  CHECK(segments == run.topology.edges);  // every edge in exactly one polyline
  CHECK(line_count == 3);                 // a Y: three branches

  std::stringstream svg;
  REQUIRE(PSS::IO::write_SVG(svg, run.points, CGAL::Identity_property_map<K::Point_3>(), run.skeleton, "Y"));
  const std::string text = svg.str();
  std::size_t lines = 0;
  for(std::size_t at = text.find("<line"); at != std::string::npos; at = text.find("<line", at + 1)) ++lines;
  CHECK(lines == 3 * run.topology.edges);  // one per edge and view
}

TEST_CASE("Free function on a Point_set_3 (sequential) equals the class (parallel)", "[skeleton][generic]")
{
  const Points points = to_points(capsule_union(y_arms(1, 5, 4, 3), 10000).points);
  CGAL::Point_set_3<K::Point_3> point_set;
  for(const auto& p : points) point_set.insert(p);
  Skeleton from_function;
  REQUIRE(CGAL::extract_hybrid_feature_point_skeleton<CGAL::Sequential_tag>(point_set, from_function));

  const Run run(points);
  REQUIRE(boost::num_vertices(from_function) == boost::num_vertices(run.skeleton));
  REQUIRE(boost::num_edges(from_function) == boost::num_edges(run.skeleton));
  for(std::size_t v = 0; v < boost::num_vertices(from_function); ++v)
  {
    CHECK(to_v(from_function[v].point) == to_v(run.skeleton[v].point));
    CHECK(from_function[v].correspondence == run.skeleton[v].correspondence);
    CHECK(from_function[v].radius == run.skeleton[v].radius);
  }
}

namespace {

bool same_skeleton(const Skeleton& a, const Skeleton& b)
{
  if(boost::num_vertices(a) != boost::num_vertices(b) || boost::num_edges(a) != boost::num_edges(b)) return false;
  for(std::size_t v = 0; v < boost::num_vertices(a); ++v)
    if(a[v].point != b[v].point || a[v].radius != b[v].radius || a[v].correspondence != b[v].correspondence) return false;
  return true;
}

} // namespace

Points read_xyz(const std::string& path)
{
  std::ifstream in(path);
  REQUIRE(in);
  Points points;
  double x, y, z;
  while(in >> x >> y >> z) points.emplace_back(x, y, z);
  return points;
}

// the lowest and highest coordinates of the points along the axis `up`
std::pair<double, double> height_range(const Points& points, int up)
{
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for(const K::Point_3& p : points) { low = (std::min)(low, p[up]); high = (std::max)(high, p[up]); }
  return std::make_pair(low, high);
}

TEST_CASE("Bundled samples: the ring with arms has a loop, three junctions and three limbs, the fist is a hard case", "[skeleton][real]")
{
  // the sample of the Quick start and of the program
  const Run ring(read_xyz(PSS_EXAMPLE_DATA_DIR "/ring_with_arms.xyz"));
  check_skeleton_invariants(ring.skeleton, ring.points.size());
  CHECK(ring.topology.cycles == 1);
  CHECK(ring.topology.junctions == 3);
  CHECK(ring.topology.endpoints == 3);

  // a clenched fist: touching fingers offer loop forming a loop through the palm, whose disk
  // lies inside the fist, not round a hole; its skeleton is one tree
  const Run fist(read_xyz(PSS_EXAMPLE_DATA_DIR "/hand.xyz"));
  check_skeleton_invariants(fist.skeleton, fist.points.size());
  CHECK(fist.topology.cycles == 0);
  CHECK(fist.topology.endpoints >= 3);
}

TEST_CASE("Noisy and sparse animal clouds: four legs followed to the ground, a head and a tail, no cycle", "[skeleton][real][noise][sparse]")
{
  // noisy points of a small dinosaur and of a horse, and the vertices of a coarse horse mesh:
  // one tree with an end per leg, the head and the tail (the coarse horse has no tail);
  // where the up axis is known, the four lowest ends are the hooves, within a tenth of the
  // height of the ground: no leg stops halfway with its lower part hanging from another leg
  struct Animal { const char* file; std::size_t ends; int up; };
  const std::vector<Animal> animals = {{"dinopet_noise0.5.xyz", 6, -1}, {"dinopet_gauss0.002.xyz", 6, -1},
                                       {"dinopet_random0.03.xyz", 6, -1}, {"horse_noise0.25.xyz", 6, 1},
                                       {"horse_sparse.xyz", 5, 2}};
  for(const Animal& animal : animals)
  {
    const Run run(read_xyz(test_support::data_file(animal.file)));
    INFO(animal.file << ": " << run.topology);
    check_skeleton_invariants(run.skeleton, run.points.size());
    CHECK(run.topology.components == 1);
    CHECK(run.topology.cycles == 0);
    CHECK(run.topology.endpoints == animal.ends);
    if(animal.up < 0) continue;
    const std::pair<double, double> height = height_range(run.points, animal.up);
    const double low = height.first, high = height.second;
    std::vector<double> end_heights;
    for(auto v : CGAL::make_range(boost::vertices(run.skeleton)))
      if(boost::degree(v, run.skeleton) == 1) end_heights.push_back((run.skeleton[v].point[animal.up] - low) / (high - low));
    std::sort(end_heights.begin(), end_heights.end());
    REQUIRE(end_heights.size() >= 4);
    CHECK(end_heights[3] < 0.1);
  }
}

TEST_CASE("A street tree from a laser scan: one tree from the base of the trunk", "[skeleton][real][thin]")
{
  // a dense branch passes others within a spacing, though no point's nearest neighbours
  // cross to them: the level sets still see one object
  const Run tree(read_xyz(test_support::data_file("tree_lille_11.xyz")));
  INFO(tree.topology);
  check_skeleton_invariants(tree.skeleton, tree.points.size());
  CHECK(tree.skeletonization->statistics().level_sets);
  CHECK(tree.topology.components == 1);
  CHECK(tree.topology.cycles == 0);
  // the trunk is followed down to the ground: the lowest vertex is an end within 2% of the
  // height of the lowest point
  const std::pair<double, double> height = height_range(tree.points, 2);
  const double low = height.first, high = height.second;
  auto lowest = *boost::vertices(tree.skeleton).first;
  for(auto v : CGAL::make_range(boost::vertices(tree.skeleton)))
    if(tree.skeleton[v].point.z() < tree.skeleton[lowest].point.z()) lowest = v;
  CHECK(boost::degree(lowest, tree.skeleton) == 1);
  CHECK(tree.skeleton[lowest].point.z() - low < 0.02 * (high - low));
  // the fronts through the foliage are cut and the twigs kept: 95% of the points lie within
  // 3% of the diagonal of the skeleton (0.036 without either)
  CHECK(tree.skeletonization->statistics().level_set_fronts_cut > 0);
  CHECK(PSS::skeleton_coverage(tree.points, CGAL::Identity_property_map<K::Point_3>(), tree.skeleton).reach <= 0.03);
}

TEST_CASE("Named parameters: settings, statistics and the seed, as CGAL's named parameters", "[skeleton][generic]")
{
  const Points points = to_points(capsule_union(y_arms(1, 5, 4, 3), 6000).points);
  const PSS::Parameters coarse = PSS::Parameters().skeletal_point_spacing(2);

  // settings() as the third argument gives what the Parameters argument gives
  Skeleton with_parameters, with_named, with_defaults;
  REQUIRE(CGAL::extract_hybrid_feature_point_skeleton<CGAL::Sequential_tag>(points, with_parameters, coarse));
  PSS::Statistics statistics;
  REQUIRE(CGAL::extract_hybrid_feature_point_skeleton<CGAL::Sequential_tag>(points, with_named,
            PSS::parameters::statistics(statistics, PSS::parameters::settings(coarse))));
  CHECK(same_skeleton(with_parameters, with_named));
  REQUIRE(CGAL::extract_hybrid_feature_point_skeleton<CGAL::Sequential_tag>(points, with_defaults));
  CHECK(boost::num_vertices(with_defaults) > boost::num_vertices(with_named));  // the settings were taken

  // the statistics are those of the run
  CHECK(statistics.input_points == points.size());
  CHECK(statistics.skeleton_vertices == boost::num_vertices(with_named));
  CHECK(statistics.skeleton_edges == boost::num_edges(with_named));
  CHECK_FALSE(statistics.normals_from_input);

  // CGAL's named parameters chain behind the package's, in any order
  Skeleton chained;
  REQUIRE(CGAL::extract_hybrid_feature_point_skeleton<CGAL::Sequential_tag>(points, chained,
            PSS::parameters::settings(coarse).point_map(CGAL::Identity_property_map<K::Point_3>()).random_seed(0)));
  CHECK(same_skeleton(chained, with_named));
  Skeleton chained_before;
  REQUIRE(CGAL::extract_hybrid_feature_point_skeleton<CGAL::Sequential_tag>(points, chained_before,
            PSS::parameters::settings(coarse, CGAL::parameters::random_seed(0u))));
  CHECK(same_skeleton(chained_before, with_named));

  // the statistics are copied when the input is refused too
  PSS::Statistics refused;
  const Points few(points.begin(), points.begin() + 40);
  Skeleton none;
  CHECK_THROWS_AS(CGAL::extract_hybrid_feature_point_skeleton(few, none, PSS::parameters::statistics(refused)),
                  PSS::Invalid_input);
  CHECK(refused.input_points == few.size());
}

TEST_CASE("A Point_set_3 with a normal property: its normals are used by default", "[skeleton][generic]")
{
  const Sample sample = capsule_union(y_arms(1, 5, 4, 3), 6000);
  CGAL::Point_set_3<K::Point_3> with_normals, without_normals;
  with_normals.add_normal_map();
  for(std::size_t i = 0; i < sample.points.size(); ++i)
  {
    const K::Point_3 p(sample.points[i][0], sample.points[i][1], sample.points[i][2]);
    with_normals.insert(p, K::Vector_3(sample.normals[i][0], sample.normals[i][1], sample.normals[i][2]));
    without_normals.insert(p);
  }
  REQUIRE(with_normals.has_normal_map());
  REQUIRE_FALSE(without_normals.has_normal_map());

  Skeleton by_default, explicit_map, estimated, from_vector;
  PSS::Statistics st_default, st_explicit, st_estimated;
  REQUIRE(CGAL::extract_hybrid_feature_point_skeleton<CGAL::Sequential_tag>(with_normals, by_default,
            PSS::parameters::statistics(st_default)));
  REQUIRE(CGAL::extract_hybrid_feature_point_skeleton<CGAL::Sequential_tag>(with_normals, explicit_map,
            PSS::parameters::statistics(st_explicit, CGAL::parameters::normal_map(with_normals.normal_map()))));
  CHECK(st_default.normals_from_input);
  CHECK(st_explicit.normals_from_input);
  CHECK(same_skeleton(by_default, explicit_map));

  // without a normal property the normals are estimated: the result of a plain range of points
  REQUIRE(CGAL::extract_hybrid_feature_point_skeleton<CGAL::Sequential_tag>(without_normals, estimated,
            PSS::parameters::statistics(st_estimated)));
  CHECK_FALSE(st_estimated.normals_from_input);
  REQUIRE(CGAL::extract_hybrid_feature_point_skeleton<CGAL::Sequential_tag>(to_points(sample.points), from_vector));
  CHECK(same_skeleton(estimated, from_vector));
}

TEST_CASE("A callback returning false cancels and leaves the skeleton empty", "[skeleton]")
{
  const Points points = to_points(capsule_union(y_arms(1, 5, 4, 3), 6000).points);
  Skeletonization sk(points);
  std::size_t calls = 0;
  sk.set_callback([&](double f) { ++calls; return f < 0.5; });
  Skeleton skeleton;
  boost::add_vertex(skeleton);
  CHECK_FALSE(sk(skeleton));
  CHECK(boost::num_vertices(skeleton) == 0);
  CHECK(calls > 0);
}

namespace {

// A tube of radius r along z, z in [0, length], seen from one side only: the points of the
// half facing +x, as a single scan gives them.
Points one_sided_tube(std::size_t n, double r, double length)
{
  CGAL::Random rng(11);
  Points points;
  while(points.size() < n)
  {
    const double t = rng.get_double(-0.5 * pi, 0.5 * pi), z = rng.get_double(0, length);
    points.emplace_back(r * std::cos(t), r * std::sin(t), z);
  }
  return points;
}

// the median radius of the vertices, and the median and largest distances to the z axis of
// the vertices farther than r from the ends
struct Tube_fit { double radius, median_offset, largest_offset; };
Tube_fit tube_fit(const Skeleton& skeleton, double r, double length)
{
  std::vector<double> radii, offsets;
  for(auto v : CGAL::make_range(boost::vertices(skeleton)))
  {
    const K::Point_3& p = skeleton[v].point;
    radii.push_back(skeleton[v].radius);
    if(p.z() > r && p.z() < length - r) offsets.push_back(std::hypot(p.x(), p.y()));
  }
  std::sort(radii.begin(), radii.end());
  std::sort(offsets.begin(), offsets.end());
  return {radii[radii.size() / 2], offsets[offsets.size() / 2], offsets.back()};
}

} // namespace

TEST_CASE("Level sets: a Y of tubes two spacings thick, found by the automatic method", "[skeleton][thin][level sets]")
{
  // arms of radius 1 and length 12 at about 1 000 points: the radius is about two spacings
  const std::vector<Capsule> arms = y_arms(1, 12, 12, 12);
  const Run run(to_points(capsule_union(arms, 1000).points));
  const PSS::Statistics& st = run.skeletonization->statistics();
  INFO("average spacing " << st.average_spacing);
  CHECK(st.average_spacing >= 0.35);
  CHECK(st.level_sets);
  check_skeleton_invariants(run.skeleton, run.points.size(), 1);
  CHECK(run.topology.endpoints == 3);
  CHECK(run.topology.junctions == 1);
  CHECK(run.topology.cycles == 0);
  // near the axes: the junction is placed where the slices split, past the centre
  CHECK(run.axis_distance(arms, 1).second <= 1.5);
  CHECK(run.axis_distance(arms, 1).first <= 0.35);
}

TEST_CASE("Level sets: a tube seen from one side gets its axis and its radius from the circle fits", "[skeleton][thin][level sets]")
{
  const double r = 1, length = 20;
  const Run half(one_sided_tube(3000, r, length), PSS::Parameters().skeleton_method(PSS::Skeleton_method::Level_sets));
  CHECK(half.skeletonization->statistics().level_sets);
  CHECK(half.topology.components == 1);
  CHECK(half.topology.endpoints == 2);
  CHECK(half.topology.junctions == 0);
  const Tube_fit one_side = tube_fit(half.skeleton, r, length);
  CHECK(std::abs(one_side.radius - r) <= 0.2 * r);
  // on the axis (the centroid of a half ring is 0.64 r off it); a slice whose half ring
  // splits in two puts a vertex off the axis, but inside the tube
  CHECK(one_side.median_offset <= 0.1 * r);
  CHECK(one_side.largest_offset < r);

  const Run full(to_points(open_cylinder(6000, r, length).points),
                 PSS::Parameters().skeleton_method(PSS::Skeleton_method::Level_sets));
  const Tube_fit all_round = tube_fit(full.skeleton, r, length);
  CHECK(full.topology.endpoints == 2);
  CHECK(std::abs(all_round.radius - r) <= 0.2 * r);
  CHECK(all_round.median_offset <= 0.1 * r);
  CHECK(all_round.largest_offset <= 0.3 * r);
}

TEST_CASE("Level sets: a flat strip (a leaf) gives one curve along its middle", "[skeleton][thin][level sets]")
{
  const double length = 40, width = 4;
  CGAL::Random rng(12);
  Points points;
  // bent along its length, as a leaf is (an exactly planar cloud is refused as degenerate)
  for(int i = 0; i < 4000; ++i)
  {
    const double x = rng.get_double(0, length);
    points.emplace_back(x, rng.get_double(0, width), 0.1 * length * std::sin(pi * x / length));
  }
  const Run run(points);
  CHECK(run.skeletonization->statistics().level_sets);
  check_skeleton_invariants(run.skeleton, points.size(), 1);
  CHECK(run.topology.endpoints == 2);
  CHECK(run.topology.junctions == 0);
  double lo = length, hi = 0;
  std::vector<double> offsets;
  for(auto v : CGAL::make_range(boost::vertices(run.skeleton)))
  {
    const K::Point_3& p = run.skeleton[v].point;
    lo = (std::min)(lo, p.x());
    hi = (std::max)(hi, p.x());
    if(p.x() > width && p.x() < length - width) offsets.push_back(std::abs(p.y() - 0.5 * width));
  }
  std::sort(offsets.begin(), offsets.end());
  CHECK(hi - lo >= length - 2 * width);
  // along the middle (the curve wavers where a strip across the leaf splits)
  CHECK(offsets[offsets.size() / 2] <= 0.1 * width);
}

TEST_CASE("Level sets: a crown of foliage (a volume of points) gets branches through it, a surface gets none cut", "[skeleton][thin][level sets]")
{
  // a trunk (a tube's surface) under a ball of points filling its volume, as the leaves of a
  // crown do; the fronts of the geodesic distance through the ball are cut into chunks, so
  // that the skeleton branches through it instead of running along its middle
  const double r = 1, height = 8, R = 4;
  const double pi = 3.14159265358979323846;
  CGAL::Random rng(13);
  Points points;
  for(int i = 0; i < 5000; ++i)
  {
    const double a = rng.get_double(0, 2 * pi);
    points.emplace_back(r * std::cos(a), r * std::sin(a), rng.get_double(0, height));
  }
  const K::Point_3 centre(0, 0, height + R - 0.5);
  while(points.size() < 25000)
  {
    const K::Vector_3 d(rng.get_double(-R, R), rng.get_double(-R, R), rng.get_double(-R, R));
    if(d.squared_length() <= R * R && (centre + d).z() > height - 0.2) points.push_back(centre + d);
  }
  // (points drawn in a volume measure as noise, which would be smoothed; leaves are locally flat)
  const Run crown(points, PSS::Parameters().skeleton_method(PSS::Skeleton_method::Level_sets)
                                           .point_smoothing(PSS::Point_smoothing::Never));
  check_skeleton_invariants(crown.skeleton, points.size(), 1);
  CHECK(crown.topology.cycles == 0);
  CHECK(crown.skeletonization->statistics().level_set_fronts_cut > 0);
  // 95% of the points within a third of the crown's radius of the skeleton (a chain along
  // the middle of the ball leaves them up to its radius away)
  const PSS::Skeleton_coverage measure = PSS::skeleton_coverage(points, CGAL::Identity_property_map<K::Point_3>(), crown.skeleton);
  const double diagonal = std::sqrt(4 * R * R + 4 * R * R + (height + 2 * R - 0.5) * (height + 2 * R - 0.5));
  CHECK(measure.reach * diagonal < R / 3);
  // the trunk's vertices stay on its axis
  for(auto v : CGAL::make_range(boost::vertices(crown.skeleton)))
  {
    const K::Point_3& p = crown.skeleton[v].point;
    if(p.z() > 1 && p.z() < height - 1) CHECK(std::hypot(p.x(), p.y()) < 0.3 * r);
  }

  // fronts on surfaces are curves, or thin: none is cut on a torus, a stick human or a
  // single-view scan (not smoothed either, which would switch the cut off)
  const PSS::Parameters level_sets = PSS::Parameters().skeleton_method(PSS::Skeleton_method::Level_sets)
                                                      .point_smoothing(PSS::Point_smoothing::Never);
  CHECK(Run(to_points(torus(20000, 3, 1).points), level_sets).skeletonization->statistics().level_set_fronts_cut == 0);
  CHECK(Run(to_points(capsule_union(stick_human(), 20000).points), level_sets).skeletonization->statistics().level_set_fronts_cut == 0);
  CHECK(Run(one_sided_tube(3000, 1, 20), level_sets).skeletonization->statistics().level_set_fronts_cut == 0);
}

TEST_CASE("Level sets: cycles around the handles of a torus and of a solid of genus 2 and none on a stick human", "[skeleton][level sets]")
{
  const PSS::Parameters level_sets = PSS::Parameters().skeleton_method(PSS::Skeleton_method::Level_sets);
  const Run ring(to_points(torus(20000, 3, 1).points), level_sets);
  CHECK(ring.topology.components == 1);
  CHECK(ring.topology.cycles == 1);
  const Run two(to_points(double_torus(20000, 3, 1).points), level_sets);
  CHECK(two.topology.components == 1);
  CHECK(two.topology.cycles == 2);
  // (its shoulders get a stub: on closed thick shapes the automatic method keeps the paper's skeleton)
  const Run human(to_points(capsule_union(stick_human(), 20000).points), level_sets);
  CHECK(human.topology.cycles == 0);
  CHECK(human.topology.components == 1);
  // the automatic method forms the cycles of the level sets when the genus is given, or
  // through strong links on a closed surface; the explicit method with the weaker links
  typedef PSS::internal::Level_set_settings Settings;
  const PSS::Parameters automatic_genus_1 = PSS::Parameters().expected_genus(1);
  CHECK(Settings(automatic_genus_1, true, false).form_cycles);
  CHECK(Settings(automatic_genus_1, true, false).max_cycles == 1);
  CHECK_FALSE(Settings(PSS::Parameters(), true, false).form_cycles);
  CHECK(Settings(PSS::Parameters(), true, true).form_cycles);
  CHECK(Settings(PSS::Parameters(), true, true).min_link_strength > Settings(PSS::Parameters(), false, false).min_link_strength);
  CHECK(Settings(PSS::Parameters(), false, false).form_cycles);
  CHECK_FALSE(Settings(PSS::Parameters().expected_genus(0), false, true).form_cycles);
}

TEST_CASE("Automatic method: a closed thick shape keeps the paper's skeleton and paper mode never takes the level sets", "[skeleton][level sets]")
{
  const Points points = to_points(capped_cylinder(10000, 1, 8).points);
  const Run automatic(points);
  CHECK_FALSE(automatic.skeletonization->statistics().level_sets);
  const Run feature_points(points, PSS::Parameters().skeleton_method(PSS::Skeleton_method::Feature_points));
  CHECK(test_support::topology(automatic.skeleton).vertices == test_support::topology(feature_points.skeleton).vertices);
  CHECK(boost::num_edges(automatic.skeleton) == boost::num_edges(feature_points.skeleton));
  const Points strip = one_sided_tube(3000, 1, 20);
  Skeletonization paper(strip);
  paper.set_options(PSS::Parameters::paper_mode());
  Skeleton skeleton;
  try { paper(skeleton); } catch(const PSS::Invalid_input&) {}
  CHECK_FALSE(paper.statistics().level_sets);
}
