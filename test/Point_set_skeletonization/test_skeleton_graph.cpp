// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

// Unit tests of the skeletal graph stages (Section 6): construction, pruning, junction
// merging, loop closure, smoothing and the working graph itself.

#include <CGAL/Point_set_skeletonization/internal/Skeleton_graph.h>
#include <CGAL/Point_set_skeletonization/internal/junction_merging.h>
#include <CGAL/Point_set_skeletonization/internal/loop_closure.h>
#include <CGAL/Point_set_skeletonization/internal/skeleton_graph_construction.h>
#include <CGAL/Point_set_skeletonization/internal/skeleton_pruning.h>
#include <CGAL/Point_set_skeletonization/internal/skeleton_smoothing.h>
#include <CGAL/Point_set_skeletonization/internal/objects.h>
#include <CGAL/Point_set_skeletonization/internal/inside_test.h>
#include <CGAL/Point_set_skeletonization/internal/correspondence.h>
#include <CGAL/Point_set_skeletonization/internal/level_set_skeleton.h>

#include <CGAL/Simple_cartesian.h>

#include <catch2/catch.hpp>

#include "emst_oracle.h"

#include <algorithm>
#include <functional>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

namespace psi = CGAL::Point_set_skeletonization::internal;
using psi::Skeleton_graph;
using psi::Vec3;
using CGAL::Point_set_skeletonization::Pruning_rule;

namespace {

const double pi = 3.14159265358979323846;

typedef std::pair<std::size_t, std::size_t> Edge;

// Uniform in [0, 1) from the raw generator, so that the values do not depend on the
// standard library's distributions.
struct Unit_random
{
  std::mt19937 engine;
  explicit Unit_random(unsigned int seed) : engine(seed) {}
  double operator()() { return double(engine()) / 4294967296.0; }
};

Skeleton_graph make_graph(const std::vector<Vec3>& positions, const std::vector<Edge>& edges = std::vector<Edge>(),
                          bool moved = true)
{
  Skeleton_graph g;
  for(std::size_t i = 0; i < positions.size(); ++i)
  {
    Skeleton_graph::Vertex v;
    v.position = positions[i];
    v.moved = moved;
    v.radius = 1;
    v.members.push_back(i);
    g.add_vertex(v);
  }
  for(const Edge& e : edges) g.add_edge(e.first, e.second);
  return g;
}

// appends a straight chain of `count` new vertices from `from` (excluded) towards `to`
// (included), linked to vertex `attach` when it is given; returns the new indices.
std::vector<std::size_t> add_chain(Skeleton_graph& g, const Vec3& from, const Vec3& to, std::size_t count,
                                   std::size_t attach = psi::no_index)
{
  std::vector<std::size_t> out;
  std::size_t prev = attach;
  for(std::size_t i = 1; i <= count; ++i)
  {
    Skeleton_graph::Vertex v;
    v.position = from + (to - from) * (double(i) / double(count));
    v.moved = true;
    v.radius = 1;
    v.members.push_back(g.size());
    const std::size_t id = g.add_vertex(v);
    if(prev != psi::no_index) g.add_edge(prev, id);
    prev = id;
    out.push_back(id);
  }
  return out;
}

std::set<Edge> edge_set(const Skeleton_graph& g)
{
  std::set<Edge> out;
  for(std::size_t v = 0; v < g.size(); ++v)
    for(std::size_t w : g.adjacency[v]) out.insert(Edge((std::min)(v, w), (std::max)(v, w)));
  return out;
}

// Independent of Skeleton_graph::is_valid: symmetric, no self-loop, no parallel edge,
// edges between live vertices only.
bool is_simple(const Skeleton_graph& g)
{
  for(std::size_t v = 0; v < g.size(); ++v)
  {
    if(g.vertices[v].removed && !g.adjacency[v].empty()) return false;
    for(std::size_t w : g.adjacency[v])
    {
      if(w == v || g.vertices[w].removed) return false;
      if(std::count(g.adjacency[v].begin(), g.adjacency[v].end(), w) != 1) return false;
      if(std::count(g.adjacency[w].begin(), g.adjacency[w].end(), v) != 1) return false;
    }
  }
  return g.is_valid();
}

std::size_t number_of_components(const Skeleton_graph& g)
{
  std::vector<char> seen(g.size(), 0);
  std::size_t components = 0;
  for(std::size_t s = 0; s < g.size(); ++s)
  {
    if(g.vertices[s].removed || seen[s]) continue;
    ++components;
    std::vector<std::size_t> stack(1, s);
    seen[s] = 1;
    while(!stack.empty())
    {
      const std::size_t v = stack.back();
      stack.pop_back();
      for(std::size_t w : g.adjacency[v]) if(!seen[w]) { seen[w] = 1; stack.push_back(w); }
    }
  }
  return components;
}

void check_simple_and_connected(const Skeleton_graph& g)
{
  CHECK(is_simple(g));
  CHECK(number_of_components(g) == 1);
  CHECK(g.is_connected());
}

// Cycle rank E - V + C of the live graph.
long cycle_rank(const Skeleton_graph& g)
{
  return long(g.number_of_edges()) - long(g.number_of_live_vertices()) + long(number_of_components(g));
}

// Brute-force Prim with the same total order on edges: (squared length, min, max).
std::set<Edge> prim(const std::vector<Vec3>& p)
{
  typedef std::tuple<double, std::size_t, std::size_t> Key;
  const std::size_t n = p.size();
  std::set<Edge> tree;
  if(n < 2) return tree;
  const Key infinite(1e300, n, n);
  std::vector<Key> key(n, infinite);
  std::vector<char> in(n, 0);
  auto edge_key = [&](std::size_t u, std::size_t v) {
    return Key((p[u] - p[v]).squaredNorm(), (std::min)(u, v), (std::max)(u, v));
  };
  in[0] = 1;
  for(std::size_t v = 1; v < n; ++v) key[v] = edge_key(0, v);
  for(std::size_t it = 1; it < n; ++it)
  {
    std::size_t best = n;
    for(std::size_t v = 0; v < n; ++v)
      if(!in[v] && (best == n || key[v] < key[best])) best = v;
    in[best] = 1;
    tree.insert(Edge(std::get<1>(key[best]), std::get<2>(key[best])));
    for(std::size_t v = 0; v < n; ++v)
      if(!in[v])
      {
        const Key k = edge_key(best, v);
        if(k < key[v]) key[v] = k;
      }
  }
  return tree;
}

double total_length(const std::vector<Vec3>& p, const std::set<Edge>& edges)
{
  double sum = 0;
  for(const Edge& e : edges) sum += (p[e.first] - p[e.second]).norm();
  return sum;
}

std::set<Edge> as_set(const std::vector<Edge>& edges)
{
  std::set<Edge> out;
  for(const Edge& e : edges) out.insert(Edge((std::min)(e.first, e.second), (std::max)(e.first, e.second)));
  return out;
}

std::vector<Vec3> random_points(std::size_t n, unsigned int seed)
{
  Unit_random rnd(seed);
  std::vector<Vec3> p;
  for(std::size_t i = 0; i < n; ++i)
  {
    const double x = rnd(), y = rnd(), z = rnd();
    p.push_back(Vec3(x, y, z));
  }
  return p;
}

// `n` points on a circle of radius `r` around `c` in the xy plane, spaced by `step`
// radians from `start`.
std::vector<Vec3> arc(const Vec3& c, double r, std::size_t n, double start, double step)
{
  std::vector<Vec3> out;
  for(std::size_t i = 0; i < n; ++i)
  {
    const double t = start + step * double(i);
    out.push_back(c + Vec3(r * std::cos(t), r * std::sin(t), 0));
  }
  return out;
}

const psi::Segment_test always_inside = [](const Vec3&, const Vec3&) { return true; };
const auto always_bridge = [](std::size_t, std::size_t) { return true; };

// the library's guarded forest with every segment inside and a single object: the plain EMST
void connect_all(Skeleton_graph& g)
{
  psi::connect_skeletal_points(g, always_inside, std::vector<std::size_t>(g.vertices.size(), 0));
}

} // namespace

// ---------------------------------------------------------------------------------------
// The working graph

TEST_CASE("Skeleton_graph keeps sorted lists and refuses self-loops and parallel edges", "[graph]")
{
  Skeleton_graph g = make_graph({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(3, 0, 0)});
  CHECK(g.add_edge(2, 0));
  CHECK(g.add_edge(0, 1));
  CHECK(g.add_edge(0, 3));
  CHECK_FALSE(g.add_edge(1, 0));
  CHECK_FALSE(g.add_edge(2, 2));
  CHECK(g.adjacency[0] == std::vector<std::size_t>({1, 2, 3}));
  CHECK(g.degree(0) == 3);
  CHECK(g.number_of_edges() == 3);
  g.remove_edge(0, 2);
  CHECK(g.number_of_edges() == 2);
  CHECK(g.degree(2) == 0);
  CHECK(is_simple(g));
}

TEST_CASE("compact gives contiguous indices and maps removed vertices to their absorbers", "[graph]")
{
  // 0-1-2-3 with 2-4 and 2-5; 4 is pruned into 2, then 2 is merged into a new vertex 6.
  Skeleton_graph g = make_graph({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(3, 0, 0), Vec3(2, 1, 0),
                                 Vec3(2, -1, 0)},
                                {{0, 1}, {1, 2}, {2, 3}, {2, 4}, {2, 5}});
  g.remove_vertex(4, 2);
  CHECK(g.resolve(4) == 2);
  Skeleton_graph::Vertex merged;
  merged.position = Vec3(2, 0.1, 0);
  const std::size_t j = g.add_vertex(merged);
  CHECK(j == 6);
  const std::vector<std::size_t> neighbors = g.adjacency[2];
  g.remove_vertex(2, j);
  for(std::size_t w : neighbors) g.add_edge(j, w);
  CHECK(g.resolve(4) == 6);
  CHECK(g.resolve(2) == 6);
  CHECK(g.number_of_live_vertices() == 5);
  check_simple_and_connected(g);

  std::vector<std::size_t> old_to_new;
  psi::compact(g, old_to_new);
  REQUIRE(old_to_new.size() == 7);
  // live vertices 0, 1, 3, 5, 6 become 0..4 in index order
  CHECK(old_to_new[0] == 0);
  CHECK(old_to_new[1] == 1);
  CHECK(old_to_new[3] == 2);
  CHECK(old_to_new[5] == 3);
  CHECK(old_to_new[6] == 4);
  CHECK(old_to_new[2] == 4);
  CHECK(old_to_new[4] == 4);
  std::set<std::size_t> image(old_to_new.begin(), old_to_new.end());
  CHECK(image == std::set<std::size_t>({0, 1, 2, 3, 4}));
}

TEST_CASE("make_skeleton_graph copies the skeletal points without edges", "[graph]")
{
  std::vector<psi::Skeletal_point> points(2);
  points[0].position = Vec3(1, 2, 3);
  points[0].group = 4;
  points[0].moved = true;
  points[0].radius = 0.5;
  points[0].members = {7, 9};
  points[1].position = Vec3(-1, 0, 0);
  const Skeleton_graph g = psi::make_skeleton_graph(points);
  REQUIRE(g.size() == 2);
  CHECK(g.vertices[0].position == Vec3(1, 2, 3));
  CHECK(g.vertices[0].group == 4);
  CHECK(g.vertices[0].moved);
  CHECK(g.vertices[0].radius == 0.5);
  CHECK(g.vertices[0].members == std::vector<std::size_t>({7, 9}));
  CHECK_FALSE(g.vertices[1].moved);
  CHECK(g.number_of_edges() == 0);
  CHECK(g.forward == std::vector<std::size_t>({0, 1}));
}

// ---------------------------------------------------------------------------------------
// Primary graph

namespace {

// the primary graph of `p` against brute-force Prim and against Boost's Kruskal
void check_emst(const std::vector<Vec3>& p)
{
  Skeleton_graph g = make_graph(p);
  connect_all(g);
  const std::set<Edge> expected = prim(p);
  const std::set<Edge> got = edge_set(g);
  CHECK(got.size() == p.size() - 1);
  CHECK(got == expected);
  CHECK(total_length(p, got) == Approx(total_length(p, expected)).epsilon(1e-12));
  check_simple_and_connected(g);
  // the library's Kruskal accepts the same edges in the same order as Boost's
  CHECK(psi::guarded_minimum_spanning_forest(p, always_inside, always_bridge) == emst_oracle::euclidean_minimum_spanning_tree(p));
}

} // namespace

TEST_CASE("EMST from the complete graph equals brute-force Prim (s = 300)", "[construction]")
{
  check_emst(random_points(300, 1));
}

TEST_CASE("EMST through the Delaunay path equals brute-force Prim (s = 3000)", "[construction]")
{
  const std::vector<Vec3> p = random_points(3000, 2);
  REQUIRE(p.size() > psi::emst_complete_graph_limit);
  check_emst(p);
}

TEST_CASE("EMST on degenerate inputs: duplicates, coplanar, collinear, fewer than 4 points", "[construction]")
{
  std::vector<std::vector<Vec3> > inputs;
  // a coplanar 12 x 10 grid, full of equal lengths: ties decided by the index pair
  {
    std::vector<Vec3> p;
    for(int i = 0; i < 12; ++i)
      for(int j = 0; j < 10; ++j) p.push_back(Vec3(i, j, 0));
    inputs.push_back(p);
  }
  // collinear, unsorted
  {
    std::vector<Vec3> p;
    for(int i = 0; i < 30; ++i) p.push_back(Vec3(double((i * 7) % 30), 0, 0) * 0.5 + Vec3(1, 1, 1));
    inputs.push_back(p);
  }
  // random points with exact duplicates (a point repeated three times, another twice)
  {
    std::vector<Vec3> p = random_points(60, 3);
    const Vec3 p5 = p[5], p17 = p[17];
    p.push_back(p5);
    p.push_back(p17);
    p.insert(p.begin() + 2, p5);
    inputs.push_back(p);
  }
  // all equal, then 2 and 3 points
  inputs.push_back(std::vector<Vec3>(4, Vec3(1, 2, 3)));
  inputs.push_back({Vec3(0, 0, 0), Vec3(1, 0, 0)});
  inputs.push_back({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 2, 0)});

  for(const std::vector<Vec3>& p : inputs)
  {
    const std::set<Edge> expected = prim(p);
    const std::set<Edge> by_delaunay = as_set(emst_oracle::euclidean_minimum_spanning_tree(p, 0));
    const std::set<Edge> by_complete = as_set(emst_oracle::euclidean_minimum_spanning_tree(p));
    CHECK(by_delaunay.size() == p.size() - 1);
    CHECK(by_delaunay == expected);
    CHECK(by_complete == expected);
    CHECK(as_set(psi::guarded_minimum_spanning_forest(p, always_inside, always_bridge, 0)) == expected);
    CHECK(psi::guarded_minimum_spanning_forest(p, always_inside, always_bridge) == emst_oracle::euclidean_minimum_spanning_tree(p));
  }
  CHECK(emst_oracle::euclidean_minimum_spanning_tree(std::vector<Vec3>(1, Vec3(0, 0, 0))).empty());
  CHECK(emst_oracle::euclidean_minimum_spanning_tree(std::vector<Vec3>()).empty());
}

TEST_CASE("the guarded EMST defers edges through the air", "[construction]")
{
  // Two fingers 0.08 apart with points every 0.1, joined by a palm at x = 0: the plain
  // EMST links them across, the guard makes them go through the palm.
  std::vector<Vec3> p;
  for(int i = 0; i <= 20; ++i) p.push_back(Vec3(0.1 * i, 0, 0));
  for(int i = 0; i <= 20; ++i) p.push_back(Vec3(0.1 * i + 0.05, 0.08, 0));
  p.push_back(Vec3(0.0, 0.04, 0));
  const psi::Segment_test inside = [](const Vec3& a, const Vec3& b) {
    const double x = 0.5 * (a.x() + b.x());
    return x < 0.06 || std::abs(a.y() - b.y()) < 0.01;
  };
  auto crossings = [&](const Skeleton_graph& g) {
    std::size_t n = 0;
    for(const Edge& e : edge_set(g))
      if(!inside(p[e.first], p[e.second])) ++n;
    return n;
  };

  Skeleton_graph plain = make_graph(p);
  connect_all(plain);
  CHECK(crossings(plain) > 0);

  Skeleton_graph guarded = make_graph(p);
  psi::connect_skeletal_points(guarded, inside, std::vector<std::size_t>(p.size(), 0));
  CHECK(crossings(guarded) == 0);
  CHECK(guarded.number_of_edges() == p.size() - 1);
  check_simple_and_connected(guarded);

  // Without the palm the fingers are two objects: one tree each, no edge through the air.
  // As one object, they are joined by one such edge, as a last resort.
  const std::vector<Vec3> fingers(p.begin(), p.end() - 1);
  const psi::Segment_test along = [](const Vec3& a, const Vec3& b) { return std::abs(a.y() - b.y()) < 0.01; };
  std::vector<std::size_t> object(fingers.size());
  for(std::size_t i = 0; i < fingers.size(); ++i) object[i] = fingers[i].y() > 0.04 ? 1 : 0;
  Skeleton_graph apart = make_graph(fingers);
  psi::connect_skeletal_points(apart, along, object);
  CHECK(apart.number_of_edges() == fingers.size() - 2);
  for(const Edge& e : edge_set(apart)) CHECK(object[e.first] == object[e.second]);
  Skeleton_graph joined = make_graph(fingers);
  psi::connect_skeletal_points(joined, along, std::vector<std::size_t>(fingers.size(), 0));
  CHECK(joined.number_of_edges() == fingers.size() - 1);
  check_simple_and_connected(joined);
}

TEST_CASE("the guarded EMST takes the edge least outside where nothing inside connects", "[construction]")
{
  // Two legs 0.12 apart, joined by a body at the top. Leg A's chain has a gap between its
  // foot (y <= 0.03) and its upper part (y >= 0.22), and its noisy surface has a hole there
  // (0.10 < y < 0.12): the way along the leg, 0.19 long, has about a tenth of it outside;
  // the way across to leg B, 0.12 long, more than half.
  std::vector<Vec3> p = {Vec3(0, 0, 0), Vec3(0, 0.03, 0)};
  for(int i = 0; i <= 9; ++i) p.push_back(Vec3(0, 0.22 + 0.03 * i, 0));
  for(int i = 0; i <= 16; ++i) p.push_back(Vec3(0.12, 0.03 * i, 0));
  for(int i = 1; i <= 3; ++i) p.push_back(Vec3(0.03 * i, 0.49, 0));
  auto outside = [](const Vec3& q) {
    const bool air = q.x() > 0.02 && q.x() < 0.10 && q.y() < 0.45;
    const bool hole = q.x() <= 0.02 && q.y() > 0.10 && q.y() < 0.12;
    return air || hole;
  };
  // one sample per 0.005, as the inside test samples once per spacing
  const psi::Segment_measure share = [&](const Vec3& a, const Vec3& b) {
    const int samples = int(std::ceil((b - a).norm() / 0.005)) + 1;
    int n = 0;
    for(int j = 0; j < samples; ++j) if(outside(a + (double(j) / (samples - 1)) * (b - a))) ++n;
    return double(n) / samples;
  };
  const psi::Segment_test inside = [&](const Vec3& a, const Vec3& b) { return share(a, b) == 0; };
  const double gap_share = share(p[1], p[2]), across_share = share(p[1], p[13]);
  REQUIRE(gap_share > 0.05);
  REQUIRE(gap_share < 0.15);
  REQUIRE(across_share > 0.5);

  auto edges_across = [&](const Skeleton_graph& g) {
    std::size_t n = 0;
    for(const Edge& e : edge_set(g))
    {
      const Vec3& a = p[e.first];
      const Vec3& b = p[e.second];
      if(std::abs(a.x() - b.x()) > 0.1 && (std::min)(a.y(), b.y()) < 0.45) ++n;
    }
    return n;
  };
  const std::vector<std::size_t> one_object(p.size(), 0);
  Skeleton_graph shortest = make_graph(p);
  psi::connect_skeletal_points(shortest, inside, one_object);
  CHECK(edges_across(shortest) == 1);   // the foot hangs from the other leg
  Skeleton_graph least_outside = make_graph(p);
  psi::connect_skeletal_points(least_outside, inside, one_object, share);
  CHECK(edges_across(least_outside) == 0);
  const std::set<Edge> along = edge_set(least_outside);
  CHECK(along.count(Edge(0, 2)) + along.count(Edge(1, 2)) == 1);   // the foot hangs from its own leg
  check_simple_and_connected(least_outside);
}

// ---------------------------------------------------------------------------------------
// Pruning

namespace {

// A T: a bar from (-1,0) to (1,0) (41 vertices, spacing 0.05), a stem of 0.3 diam = 0.6
// down from the middle, and a spur of 0.05 diam = 0.1 (2 vertices) up from x = 0.5.
struct T_shape
{
  Skeleton_graph g;
  std::size_t center = 0, spur_root = 0;
  std::vector<std::size_t> bar, stem, spur;
};

T_shape make_t_shape()
{
  T_shape t;
  Skeleton_graph::Vertex first;
  first.position = Vec3(-1, 0, 0);
  first.moved = true;
  t.bar.push_back(t.g.add_vertex(first));
  const std::vector<std::size_t> rest = add_chain(t.g, Vec3(-1, 0, 0), Vec3(1, 0, 0), 40, t.bar[0]);
  t.bar.insert(t.bar.end(), rest.begin(), rest.end());
  t.center = t.bar[20];
  t.spur_root = t.bar[30];
  t.stem = add_chain(t.g, Vec3(0, 0, 0), Vec3(0, -0.6, 0), 12, t.center);
  t.spur = add_chain(t.g, Vec3(0.5, 0, 0), Vec3(0.5, 0.1, 0), 2, t.spur_root);
  return t;
}

} // namespace

TEST_CASE("pruning removes a 0.05 diam spur, keeps a 0.3 diam branch, forwards to the junction", "[pruning]")
{
  T_shape t = make_t_shape();
  CHECK(psi::skeleton_diameter(t.g) == Approx(2.0).epsilon(1e-12));
  const std::size_t before = t.g.number_of_live_vertices();
  CHECK(psi::prune_skeleton(t.g, 0.1, Pruning_rule::Terminal_branches, true) == 1);
  CHECK(t.g.number_of_live_vertices() == before - 2);
  for(std::size_t v : t.spur)
  {
    CHECK(t.g.vertices[v].removed);
    CHECK(t.g.resolve(v) == t.spur_root);
  }
  for(std::size_t v : t.stem) CHECK_FALSE(t.g.vertices[v].removed);
  for(std::size_t v : t.bar) CHECK_FALSE(t.g.vertices[v].removed);
  CHECK(t.g.degree(t.spur_root) == 2);
  CHECK(t.g.degree(t.center) == 3);
  check_simple_and_connected(t.g);
}

TEST_CASE("pruning takes the shortest branch first and updates degrees", "[pruning]")
{
  // A limb from (-2,0) to (0,0) ending in a fork of two tips of 0.1 and 0.15 (diam ~2.1):
  // once the shorter tip goes, the fork is no junction, and the longer tip is kept.
  Skeleton_graph g;
  Skeleton_graph::Vertex v0;
  v0.position = Vec3(-2, 0, 0);
  const std::size_t start = g.add_vertex(v0);
  const std::vector<std::size_t> limb = add_chain(g, Vec3(-2, 0, 0), Vec3(0, 0, 0), 20, start);
  const std::size_t fork = limb.back();
  const std::vector<std::size_t> short_tip = add_chain(g, Vec3(0, 0, 0), Vec3(0.06, 0.08, 0), 1, fork);
  const std::vector<std::size_t> long_tip = add_chain(g, Vec3(0, 0, 0), Vec3(0.09, -0.12, 0), 2, fork);
  CHECK(psi::prune_skeleton(g, 0.1, Pruning_rule::Terminal_branches, true) == 1);
  CHECK(g.vertices[short_tip[0]].removed);
  CHECK(g.resolve(short_tip[0]) == fork);
  for(std::size_t v : long_tip) CHECK_FALSE(g.vertices[v].removed);
  CHECK(g.degree(fork) == 2);
  check_simple_and_connected(g);
}

TEST_CASE("a 50-vertex straight chain is unchanged by pruning, and with needs_junction its ends never erode",
          "[pruning]")
{
  const std::vector<std::pair<Pruning_rule, bool> > settings = {
    {Pruning_rule::Terminal_branches, true}, {Pruning_rule::Terminal_branches, false}, {Pruning_rule::Paper, true}};
  for(const auto& s : settings)
    for(double alpha : {0.1, 0.5, 0.99})
    {
      Skeleton_graph g;
      Skeleton_graph::Vertex v0;
      const std::size_t start = g.add_vertex(v0);
      add_chain(g, Vec3(0, 0, 0), Vec3(4.9, 0, 0), 49, start);
      const std::set<Edge> edges = edge_set(g);
      CHECK(psi::prune_skeleton(g, alpha, s.first, s.second) == 0);
      CHECK(g.number_of_live_vertices() == 50);
      CHECK(edge_set(g) == edges);
    }

  // The literal rule A without the junction requirement takes one edge off each end per
  // pass: the erosion the default avoids.
  Skeleton_graph g;
  Skeleton_graph::Vertex v0;
  const std::size_t start = g.add_vertex(v0);
  const std::vector<std::size_t> chain = add_chain(g, Vec3(0, 0, 0), Vec3(4.9, 0, 0), 49, start);
  CHECK(psi::prune_skeleton(g, 0.1, Pruning_rule::Paper, false) == 2);
  CHECK(g.number_of_live_vertices() == 48);
  CHECK(g.resolve(start) == chain[0]);
  CHECK(g.resolve(chain.back()) == chain[chain.size() - 2]);
  check_simple_and_connected(g);
}

TEST_CASE("branches inside other tubes: a short fork goes at any angle, a long strand only alongside", "[pruning]")
{
  // Tubes of radius 0.3 round a bar from (-2,0) to (2,0) with a stem down to (0,-2). Hanging
  // from the bar: (a) a fork of length 0.51 whose tip is 0.1 from the bar; (b) a branch of
  // 0.8 straight up, its tip outside every tube; (c) a strand of 1.25 running 0.15 beside the
  // bar; (d) a loose end of 4.1 coming up from below to 0.1 beyond the stem's free end
  // (0.2 from the stem's last inner vertex); (e) a branch of 0.77 coming down steeply onto the
  // bar, its tip 0.15 above it; (f) a branch of 1.86 doing the same.
  struct Branches { std::vector<std::size_t> a, b, c, d, e, f; };
  auto build = [](Branches& br)
  {
    Skeleton_graph g;
    Skeleton_graph::Vertex first;
    first.position = Vec3(-2, 0, 0);
    std::vector<std::size_t> bar(1, g.add_vertex(first));
    const std::vector<std::size_t> rest = add_chain(g, Vec3(-2, 0, 0), Vec3(2, 0, 0), 40, bar[0]);
    bar.insert(bar.end(), rest.begin(), rest.end());
    add_chain(g, Vec3(0, 0, 0), Vec3(0, -2, 0), 20, bar[20]);
    br.a = add_chain(g, Vec3(0, 0, 0), Vec3(0.5, 0.1, 0), 2, bar[20]);
    br.b = add_chain(g, Vec3(0, 0, 0), Vec3(0, 0.8, 0), 4, bar[20]);
    br.c = add_chain(g, Vec3(-1.5, 0, 0), Vec3(-1.5, 0.15, 0), 1, bar[5]);
    const std::vector<std::size_t> c2 = add_chain(g, Vec3(-1.5, 0.15, 0), Vec3(-0.4, 0.15, 0), 11, br.c.back());
    br.c.insert(br.c.end(), c2.begin(), c2.end());
    br.d = add_chain(g, Vec3(1, 0, 0), Vec3(1, -2.6, 0), 26, bar[30]);
    const std::vector<std::size_t> d2 = add_chain(g, Vec3(1, -2.6, 0), Vec3(0, -2.6, 0), 10, br.d.back());
    const std::vector<std::size_t> d3 = add_chain(g, Vec3(0, -2.6, 0), Vec3(0, -2.1, 0), 5, d2.back());
    br.d.insert(br.d.end(), d2.begin(), d2.end());
    br.d.insert(br.d.end(), d3.begin(), d3.end());
    // (e) from the bar at x = 1.5 up to (1.5, 0.45), then down onto (1.6, 0.15)
    br.e = add_chain(g, Vec3(1.5, 0, 0), Vec3(1.5, 0.45, 0), 3, bar[35]);
    const std::vector<std::size_t> e2 = add_chain(g, Vec3(1.5, 0.45, 0), Vec3(1.6, 0.15, 0), 2, br.e.back());
    br.e.insert(br.e.end(), e2.begin(), e2.end());
    // (f) from the bar at x = -1 up to (-1, 1), then down onto (-0.9, 0.15)
    br.f = add_chain(g, Vec3(-1, 0, 0), Vec3(-1, 1, 0), 5, bar[10]);
    const std::vector<std::size_t> f2 = add_chain(g, Vec3(-1, 1, 0), Vec3(-0.9, 0.15, 0), 4, br.f.back());
    br.f.insert(br.f.end(), f2.begin(), f2.end());
    for(auto& v : g.vertices) v.radius = 0.3;
    return g;
  };
  Branches br;
  for(bool alongside : {true, false})
  {
    INFO("alongside " << alongside);
    Skeleton_graph g = build(br);
    const std::size_t before = g.number_of_live_vertices();
    CHECK(psi::prune_branches_inside_tubes(g, alongside) == (alongside ? 3u : 2u));
    CHECK(g.number_of_live_vertices() == before - br.a.size() - br.e.size() - (alongside ? br.c.size() : 0));
    for(std::size_t v : br.a) CHECK(g.vertices[v].removed);
    for(std::size_t v : br.e) CHECK(g.vertices[v].removed);
    for(std::size_t v : br.c) CHECK(g.vertices[v].removed == alongside);
    for(std::size_t v : br.b) CHECK_FALSE(g.vertices[v].removed);
    for(std::size_t v : br.d) CHECK_FALSE(g.vertices[v].removed);
    for(std::size_t v : br.f) CHECK_FALSE(g.vertices[v].removed);
    check_simple_and_connected(g);
  }

  // without radii nothing contains a tip
  Skeleton_graph g = build(br);
  for(auto& v : g.vertices) v.radius = 0;
  CHECK(psi::prune_branches_inside_tubes(g, true) == 0);
}

TEST_CASE("paper pruning rules A and B remove 1- and 2-edge tips in one pass", "[pruning]")
{
  // A bar of length 2 with three short tips at distinct junctions: 1 edge (rule A),
  // 2 edges (rule B) and 3 edges (neither rule; the default removes it).
  auto build = [](std::vector<std::size_t>& a, std::vector<std::size_t>& b, std::vector<std::size_t>& c) {
    Skeleton_graph g;
    Skeleton_graph::Vertex v0;
    v0.position = Vec3(-1, 0, 0);
    const std::size_t start = g.add_vertex(v0);
    const std::vector<std::size_t> bar = add_chain(g, Vec3(-1, 0, 0), Vec3(1, 0, 0), 40, start);
    // copies: add_chain grows the vertex array
    const Vec3 pa = g.vertices[bar[9]].position, pb = g.vertices[bar[19]].position, pc = g.vertices[bar[29]].position;
    a = add_chain(g, pa, pa + Vec3(0, 0.1, 0), 1, bar[9]);
    b = add_chain(g, pb, pb + Vec3(0, 0.12, 0), 2, bar[19]);
    c = add_chain(g, pc, pc + Vec3(0, 0.15, 0), 3, bar[29]);
    return g;
  };
  std::vector<std::size_t> a, b, c;
  Skeleton_graph g = build(a, b, c);
  CHECK(psi::prune_skeleton(g, 0.1, Pruning_rule::Paper, true) == 2);
  for(std::size_t v : a) CHECK(g.vertices[v].removed);
  for(std::size_t v : b) CHECK(g.vertices[v].removed);
  for(std::size_t v : c) CHECK_FALSE(g.vertices[v].removed);
  check_simple_and_connected(g);

  Skeleton_graph h = build(a, b, c);
  CHECK(psi::prune_skeleton(h, 0.1, Pruning_rule::Terminal_branches, true) == 3);
  for(std::size_t v : c) CHECK(h.vertices[v].removed);
  check_simple_and_connected(h);
}

namespace {

// The default rule done slowly: trace every terminal branch, remove the single shortest
// one that qualifies, start again.
std::size_t reference_prune(Skeleton_graph& g, double threshold, bool needs_junction)
{
  std::size_t removed = 0;
  for(;;)
  {
    bool found = false;
    psi::Pruning_branch best;
    for(std::size_t v : g.live_vertices())
    {
      if(g.degree(v) != 1) continue;
      const psi::Pruning_branch b = psi::trace_terminal_branch(g, v);
      const bool ok = b.length < threshold
                   && (g.degree(b.anchor) >= 3 || (!needs_junction && g.degree(b.anchor) == 1 && b.anchor < v));
      if(ok && (!found || std::make_pair(b.length, b.tip) < std::make_pair(best.length, best.tip)))
      {
        best = b;
        found = true;
      }
    }
    if(!found) return removed;
    for(std::size_t v : best.path) g.remove_vertex(v, best.anchor);
    ++removed;
  }
}

} // namespace

TEST_CASE("default pruning is exactly shortest first (against a one-at-a-time reference)", "[pruning]")
{
  for(unsigned int seed : {11u, 12u, 13u})
  {
    const std::vector<Vec3> p = random_points(400, seed);
    for(double alpha : {0.05, 0.1, 0.3})
      for(bool needs_junction : {true, false})
      {
        Skeleton_graph g = make_graph(p);
        connect_all(g);
        Skeleton_graph h = g;
        const double threshold = alpha * psi::skeleton_diameter(g);
        const std::size_t n = psi::prune_skeleton(g, alpha, Pruning_rule::Terminal_branches, needs_junction);
        CHECK(n > 0);
        CHECK(reference_prune(h, threshold, needs_junction) == n);
        CHECK(g.forward == h.forward);
        CHECK(edge_set(g) == edge_set(h));
        check_simple_and_connected(g);
      }
  }
}

TEST_CASE("skeleton_diameter is the largest pairwise distance", "[pruning]")
{
  const std::vector<Vec3> p = random_points(700, 4);
  double expected = 0;
  for(std::size_t i = 0; i < p.size(); ++i)
    for(std::size_t j = i + 1; j < p.size(); ++j) expected = (std::max)(expected, (p[i] - p[j]).norm());
  const Skeleton_graph g = make_graph(p);
  CHECK(psi::skeleton_diameter(g) == expected);
}

// ---------------------------------------------------------------------------------------
// Junction merging

TEST_CASE("adjacent junctions merge into one vertex at their midpoint", "[merging]")
{
  Skeleton_graph g = make_graph({Vec3(0, 0, 0), Vec3(0.2, 0.02, 0), Vec3(-1, 1, 0), Vec3(-1, -1, 0),
                                 Vec3(1.2, 1, 0), Vec3(1.2, -1, 0)},
                                {{0, 1}, {0, 2}, {0, 3}, {1, 4}, {1, 5}});
  g.vertices[0].group = 3;
  g.vertices[1].group = 5;
  g.vertices[0].radius = 1;
  g.vertices[1].radius = 2;
  g.vertices[0].moved = false;
  g.vertices[1].moved = false;
  CHECK(psi::merge_junctions(g) == 1);
  REQUIRE(g.size() == 7);
  const Skeleton_graph::Vertex& j = g.vertices[6];
  CHECK_FALSE(j.removed);
  CHECK((j.position - Vec3(0.1, 0.01, 0)).norm() < 1e-15);
  CHECK(j.moved);
  CHECK(j.radius == 1.5);
  CHECK(j.group == 3);
  CHECK(j.members == std::vector<std::size_t>({0, 1}));
  CHECK(g.adjacency[6] == std::vector<std::size_t>({2, 3, 4, 5}));
  CHECK(g.resolve(0) == 6);
  CHECK(g.resolve(1) == 6);
  CHECK(g.number_of_live_vertices() == 5);
  check_simple_and_connected(g);
}

TEST_CASE("junction-intermediate-junction merges into one vertex at the mean", "[merging]")
{
  Skeleton_graph g = make_graph({Vec3(0, 0, 0), Vec3(0.2, 0.03, 0), Vec3(0.4, 0, 0), Vec3(-1, 1, 0),
                                 Vec3(-1, -1, 0), Vec3(1.4, 1, 0), Vec3(1.4, -1, 0)},
                                {{0, 1}, {1, 2}, {0, 3}, {0, 4}, {2, 5}, {2, 6}});
  CHECK(psi::merge_junctions(g) == 1);
  REQUIRE(g.size() == 8);
  const Skeleton_graph::Vertex& j = g.vertices[7];
  CHECK((j.position - Vec3(0.2, 0.01, 0)).norm() < 1e-15);
  CHECK(j.members == std::vector<std::size_t>({0, 1, 2}));
  CHECK(g.adjacency[7] == std::vector<std::size_t>({3, 4, 5, 6}));
  for(std::size_t v : {0, 1, 2}) CHECK(g.resolve(std::size_t(v)) == 7);
  check_simple_and_connected(g);
}

TEST_CASE("junction merging repeats shortest first and leaves other vertices alone", "[merging]")
{
  // Junctions A(0,0) - B(0.1,0) - C(0.35,0), each with two leaves: A-B (0.1) merges first,
  // then the merged vertex (0.05,0) and C (0.3 apart) merge at their midpoint.
  Skeleton_graph g = make_graph({Vec3(0, 0, 0), Vec3(0.1, 0, 0), Vec3(0.35, 0, 0), Vec3(-1, 1, 0),
                                 Vec3(-1, -1, 0), Vec3(0.1, 1, 0), Vec3(0.1, -1, 0), Vec3(1.35, 1, 0),
                                 Vec3(1.35, -1, 0)},
                                {{0, 1}, {1, 2}, {0, 3}, {0, 4}, {1, 5}, {1, 6}, {2, 7}, {2, 8}});
  CHECK(psi::merge_junctions(g) == 2);
  REQUIRE(g.size() == 11);
  CHECK((g.vertices[9].position - Vec3(0.05, 0, 0)).norm() < 1e-15);
  CHECK((g.vertices[10].position - Vec3(0.2, 0, 0)).norm() < 1e-15);
  CHECK(g.resolve(0) == 10);
  CHECK(g.degree(10) == 6);
  CHECK(g.number_of_live_vertices() == 7);
  check_simple_and_connected(g);

  Skeleton_graph chain;
  Skeleton_graph::Vertex v0;
  add_chain(chain, Vec3(0, 0, 0), Vec3(1, 0, 0), 10, chain.add_vertex(v0));
  const std::set<Edge> edges = edge_set(chain);
  CHECK(psi::merge_junctions(chain) == 0);
  CHECK(edge_set(chain) == edges);
}

// ---------------------------------------------------------------------------------------
// Smoothing

TEST_CASE("smoothing leaves an equally spaced straight chain invariant", "[smoothing]")
{
  Skeleton_graph g;
  Skeleton_graph::Vertex v0;
  v0.position = Vec3(1, 2, 3);
  v0.moved = true;
  add_chain(g, Vec3(1, 2, 3), Vec3(4, -1, 5), 30, g.add_vertex(v0));
  const Skeleton_graph before = g;
  CHECK(psi::smooth_skeleton(g, 3) == 29);
  for(std::size_t v = 0; v < g.size(); ++v)
    CHECK((g.vertices[v].position - before.vertices[v].position).norm() < 1e-14);
}

TEST_CASE("smoothing cancels alternating offsets at interior vertices while ends and unmoved vertices stay",
          "[smoothing]")
{
  const double a = 0.3;
  std::vector<Vec3> p;
  std::vector<Edge> e;
  for(int i = 0; i < 21; ++i)
  {
    p.push_back(Vec3(0.5 * i, (i % 2 == 0 ? a : -a), 0));
    if(i > 0) e.push_back(Edge(i - 1, i));
  }
  Skeleton_graph g = make_graph(p, e);
  g.vertices[7].moved = false;
  CHECK(psi::smooth_skeleton(g, 1) == 18);
  CHECK(g.vertices[0].position == p[0]);
  CHECK(g.vertices[20].position == p[20]);
  CHECK(g.vertices[7].position == p[7]);
  for(int i = 1; i < 20; ++i)
  {
    if(i == 7) continue;
    CHECK(std::abs(g.vertices[i].position.y()) < 1e-15);
    CHECK(std::abs(g.vertices[i].position.x() - 0.5 * i) < 1e-14);
  }
}

TEST_CASE("smoothing a cycle wraps around and moves every vertex", "[smoothing]")
{
  std::vector<Vec3> p;
  std::vector<Edge> e;
  const std::size_t n = 12;
  for(std::size_t i = 0; i < n; ++i)
  {
    const double r = (i % 2 == 0) ? 1.2 : 0.8;
    const double t = 2 * pi * double(i) / double(n);
    p.push_back(Vec3(r * std::cos(t), r * std::sin(t), 0.1 * double(i % 3)));
    e.push_back(Edge(i, (i + 1) % n));
  }
  Skeleton_graph g = make_graph(p, e);
  CHECK(psi::smooth_skeleton(g, 1) == n);
  for(std::size_t i = 0; i < n; ++i)
  {
    const Vec3 expected = 0.25 * p[(i + n - 1) % n] + 0.5 * p[i] + 0.25 * p[(i + 1) % n];
    CHECK((g.vertices[i].position - expected).norm() < 1e-15);
  }
}

TEST_CASE("smoothing keeps junctions and group boundaries fixed", "[smoothing]")
{
  // A Y whose arms zig-zag; on the first arm the group changes between vertices 3 and 4.
  Skeleton_graph g;
  Skeleton_graph::Vertex center;
  const std::size_t c = g.add_vertex(center);
  std::vector<std::vector<std::size_t> > arms;
  for(int k = 0; k < 3; ++k)
  {
    const double t = 2 * pi * k / 3;
    arms.push_back(add_chain(g, Vec3(0, 0, 0), 3 * Vec3(std::cos(t), std::sin(t), 0), 6, c));
    for(std::size_t i = 0; i < arms[k].size(); ++i)
      g.vertices[arms[k][i]].position.z() = (i % 2 == 0) ? 0.1 : -0.1;
  }
  for(std::size_t i = 3; i < 6; ++i) g.vertices[arms[0][i]].group = 1;
  const Skeleton_graph before = g;
  // arm 0: vertices 0, 1 and 4 are smoothed (2 and 3 sit on the group boundary, 5 is a
  // tip); arms 1 and 2: vertices 0 to 4
  CHECK(psi::smooth_skeleton(g, 1) == 3 + 5 + 5);
  CHECK(g.vertices[c].position == before.vertices[c].position);
  CHECK(g.vertices[arms[0][2]].position == before.vertices[arms[0][2]].position);
  CHECK(g.vertices[arms[0][3]].position == before.vertices[arms[0][3]].position);
  for(int k = 0; k < 3; ++k) CHECK(g.vertices[arms[k][5]].position == before.vertices[arms[k][5]].position);
  const Vec3 expected = 0.25 * before.vertices[arms[0][3]].position + 0.5 * before.vertices[arms[0][4]].position
                      + 0.25 * before.vertices[arms[0][5]].position;
  CHECK((g.vertices[arms[0][4]].position - expected).norm() < 1e-15);
  CHECK(g.vertices[arms[1][0]].position != before.vertices[arms[1][0]].position);
  CHECK(psi::smooth_skeleton(g, 0) == 0);
}

// ---------------------------------------------------------------------------------------
// Loop closure

namespace {

// N points on a circle of radius 1 with spacing delta = 2 pi / (N + 0.5): the gap between
// the last and the first point is 1.5 delta, the longest edge, so the EMST leaves it out.
std::vector<Vec3> ring_with_gap(const Vec3& c, std::size_t n, double gap_in_steps, double gap_angle)
{
  const double step = 2 * pi / (double(n - 1) + gap_in_steps);
  return arc(c, 1, n, gap_angle + 0.5 * gap_in_steps * step, step);
}

Skeleton_graph emst_graph(const std::vector<Vec3>& p)
{
  Skeleton_graph g = make_graph(p);
  connect_all(g);
  return g;
}

// a shape with round holes of radius 0.5 round `centres`: a segment is inside unless it
// passes through one of them
psi::Segment_test holes_at(const std::vector<Vec3>& centres)
{
  return [centres](const Vec3& a, const Vec3& b) {
    for(int i = 0; i <= 20; ++i)
      for(const Vec3& c : centres)
        if((a + (b - a) * (i / 20.0) - c).norm() < 0.5) return false;
    return true;
  };
}

} // namespace

TEST_CASE("a circle with the EMST gap closes into one cycle of degree-2 vertices", "[loops]")
{
  const std::vector<Vec3> p = ring_with_gap(Vec3(0, 0, 0), 40, 1.5, 0.3);
  Skeleton_graph g = emst_graph(p);
  REQUIRE(g.number_of_edges() == 39);
  const psi::Segment_test hole = holes_at({Vec3(0, 0, 0)});
  CHECK(psi::close_loops(g, 8, 2, -1, hole) == 1);
  CHECK(g.has_edge(0, 39));
  for(std::size_t v = 0; v < g.size(); ++v) CHECK(g.degree(v) == 2);
  CHECK(cycle_rank(g) == 1);
  check_simple_and_connected(g);

  for(int genus : {1, 2})
  {
    Skeleton_graph h = emst_graph(p);
    CHECK(psi::close_loops(h, 8, 2, genus, hole) == 1);
    CHECK(cycle_rank(h) == 1);
  }
}

TEST_CASE("expected_genus = 0 adds no loop", "[loops]")
{
  Skeleton_graph g = emst_graph(ring_with_gap(Vec3(0, 0, 0), 40, 1.5, 0.3));
  CHECK(psi::close_loops(g, 8, 2, 0, always_inside) == 0);
  CHECK(cycle_rank(g) == 0);
}

TEST_CASE("a straight chain (cylinder) and a tree with distant tips get no loop", "[loops]")
{
  Skeleton_graph chain;
  Skeleton_graph::Vertex v0;
  add_chain(chain, Vec3(0, 0, 0), Vec3(10, 0, 0), 49, chain.add_vertex(v0));
  CHECK(psi::close_loops(chain, 8, 2, -1, always_inside) == 0);
  CHECK(cycle_rank(chain) == 0);

  Skeleton_graph y;
  const std::size_t c = y.add_vertex(v0);
  for(int k = 0; k < 3; ++k)
  {
    const double t = 2 * pi * k / 3;
    add_chain(y, Vec3(0, 0, 0), 3 * Vec3(std::cos(t), std::sin(t), 0), 10, c);
  }
  CHECK(psi::close_loops(y, 8, 2, -1, always_inside) == 0);
  CHECK(cycle_rank(y) == 0);
}

TEST_CASE("two parallel fingers 0.5 r apart get no loop when the bridge is outside", "[loops]")
{
  // r = 1. Arm along -x to a palm junction at the origin, two fingers along +x at
  // y = -0.25 and y = +0.25 with edges of 0.4 r: the tips are 0.5 r apart, within
  // 2 x the local edge length, and far apart in the graph.
  Skeleton_graph g;
  Skeleton_graph::Vertex palm;
  const std::size_t j = g.add_vertex(palm);
  add_chain(g, Vec3(0, 0, 0), Vec3(-2, 0, 0), 5, j);
  const std::vector<std::size_t> f1 = add_chain(g, Vec3(0, -0.25, 0), Vec3(2, -0.25, 0), 5, j);
  const std::vector<std::size_t> f2 = add_chain(g, Vec3(0, 0.25, 0), Vec3(2, 0.25, 0), 5, j);
  // The gap between the fingers (|y| < 0.2 beyond the palm) is air.
  const psi::Segment_test inside = [](const Vec3& a, const Vec3& b) {
    for(int i = 0; i <= 10; ++i)
    {
      const Vec3 s = a + (b - a) * (i / 10.0);
      if(s.x() > 0.3 && std::abs(s.y()) < 0.2) return false;
    }
    return true;
  };
  Skeleton_graph copy = g;
  CHECK(psi::close_loops(g, 8, 2, -1, inside) == 0);
  CHECK(cycle_rank(g) == 0);
  // with the air ending before the tips (a handle) they are joined
  const psi::Segment_test air_before_tips = [](const Vec3& a, const Vec3& b) {
    for(int i = 0; i <= 10; ++i)
    {
      const Vec3 s = a + (b - a) * (i / 10.0);
      if(s.x() > 0.3 && s.x() < 1.7 && std::abs(s.y()) < 0.2) return false;
    }
    return true;
  };
  CHECK(psi::close_loops(copy, 8, 2, -1, air_before_tips) == 1);
  CHECK(copy.has_edge(f1.back(), f2.back()));
}

TEST_CASE("sibling tips of one junction are not joined (graph distance guard)", "[loops]")
{
  Skeleton_graph g;
  Skeleton_graph::Vertex v0;
  v0.position = Vec3(-3, 0, 0);
  const std::vector<std::size_t> stem = add_chain(g, Vec3(-3, 0, 0), Vec3(0, 0, 0), 10, g.add_vertex(v0));
  const std::vector<std::size_t> a = add_chain(g, Vec3(0, 0, 0), Vec3(0.3, 0.1, 0), 1, stem.back());
  const std::vector<std::size_t> b = add_chain(g, Vec3(0, 0, 0), Vec3(0.3, -0.1, 0), 1, stem.back());
  CHECK(psi::close_loops(g, 8, 2, -1, always_inside) == 0);
  CHECK_FALSE(g.has_edge(a[0], b[0]));
}

TEST_CASE("a genus-2 figure eight gets two independent cycles", "[loops]")
{
  // Two rings of radius 1 around (-2,0) and (2,0), gaps on their outer sides, joined by a
  // bar along the x axis.
  std::vector<Vec3> p = ring_with_gap(Vec3(-2, 0, 0), 40, 1.5, pi);
  const std::vector<Vec3> right = ring_with_gap(Vec3(2, 0, 0), 40, 1.5, 0);
  p.insert(p.end(), right.begin(), right.end());
  for(int i = -9; i <= 9; ++i) p.push_back(Vec3(0.1 * i, 0, 0));

  Skeleton_graph g = emst_graph(p);
  REQUIRE(cycle_rank(g) == 0);
  const psi::Segment_test holes = holes_at({Vec3(-2, 0, 0), Vec3(2, 0, 0)});
  CHECK(psi::close_loops(g, 8, 2, -1, holes) == 2);
  CHECK(cycle_rank(g) == 2);
  CHECK(long(g.number_of_edges()) - long(g.number_of_live_vertices()) + 1 == 2);
  CHECK(g.has_edge(0, 39));
  CHECK(g.has_edge(40, 79));
  check_simple_and_connected(g);

  Skeleton_graph h = emst_graph(p);
  CHECK(psi::close_loops(h, 8, 2, 1, holes) == 1);
  CHECK(cycle_rank(h) == 1);
}

TEST_CASE("band contacts count the neighbour pairs between the points of two vertices", "[loops]")
{
  // 30 points on a line, each with its two neighbours on it (the ends: the next two), in
  // three sets of 10: each pair of consecutive sets has 2 pairs across, 2 / (2 x 10)
  psi::Neighbor_lists neighbors;
  neighbors.k = 2;
  std::vector<std::size_t> vertex(30);
  for(std::size_t i = 0; i < 30; ++i)
  {
    vertex[i] = i / 10;
    const std::size_t a = i == 0 ? 2 : i - 1, b = i == 29 ? 27 : i + 1;
    neighbors.indices.push_back(a);
    neighbors.indices.push_back(b);
  }
  std::vector<Vec3> positions;
  for(std::size_t i = 0; i < 30; ++i) positions.push_back(Vec3(double(i), 0, 0));
  const std::vector<psi::Band_contact> contacts = psi::band_contacts(positions, vertex, neighbors, 3);
  REQUIRE(contacts.size() == 2);
  CHECK((contacts[0].a == 0 && contacts[0].b == 1));
  CHECK((contacts[1].a == 1 && contacts[1].b == 2));
  for(const psi::Band_contact& c : contacts) CHECK(c.strength == Approx(0.1));
  // the contact lies between the last point of one set and the first of the next
  CHECK((contacts[0].centre - Vec3(9.5, 0, 0)).norm() < 1e-12);
  CHECK((contacts[1].centre - Vec3(19.5, 0, 0)).norm() < 1e-12);
}

TEST_CASE("a loop is closed only round a hole of the shape", "[loops]")
{
  // the same ring across a plate (every segment inside): its disk is inside, no handle
  Skeleton_graph plate = emst_graph(ring_with_gap(Vec3(0, 0, 0), 40, 1.5, 0.3));
  CHECK(psi::close_loops(plate, 8, 2, -1, always_inside) == 0);
  CHECK(cycle_rank(plate) == 0);

  const std::vector<Vec3> cycle = ring_with_gap(Vec3(0, 0, 0), 40, 1.5, 0.3);
  CHECK(psi::cycle_goes_round_a_hole(cycle, holes_at({Vec3(0, 0, 0)})));
  CHECK_FALSE(psi::cycle_goes_round_a_hole(cycle, always_inside));
  // a hole beside the ring that only a few segments of the fan reach is not enough
  CHECK_FALSE(psi::cycle_goes_round_a_hole(cycle, holes_at({Vec3(0.9, 0, 0)})));

  // a ring tube: radius 3 round the z axis, tube radius 0.5
  const psi::Segment_test in_ring_tube = [](const Vec3& a, const Vec3& b) {
    for(int i = 0; i <= 20; ++i)
    {
      const Vec3 p = a + (b - a) * (i / 20.0);
      if(std::hypot(std::hypot(p.x(), p.y()) - 3, p.z()) > 0.5) return false;
    }
    return true;
  };
  std::vector<Vec3> axis, hairpin;
  for(int i = 0; i < 60; ++i) axis.push_back(Vec3(3 * std::cos(2 * pi * i / 60), 3 * std::sin(2 * pi * i / 60), 0));
  CHECK(psi::cycle_goes_round_a_hole(axis, in_ring_tube));
  // two strands side by side along half of the tube, joined at both ends: their centroid lies
  // outside the bend, so the fan leaves the tube, but every strand has its twin beside it
  for(int i = 0; i <= 20; ++i) hairpin.push_back(Vec3(2.8 * std::cos(pi * i / 20), 2.8 * std::sin(pi * i / 20), 0));
  for(int i = 20; i >= 0; --i) hairpin.push_back(Vec3(3.2 * std::cos(pi * i / 20), 3.2 * std::sin(pi * i / 20), 0));
  Vec3 centroid = Vec3::Zero();
  for(const Vec3& p : hairpin) centroid += p / double(hairpin.size());
  CHECK_FALSE(in_ring_tube(centroid, centroid));
  CHECK_FALSE(psi::cycle_goes_round_a_hole(hairpin, in_ring_tube));
  // the same strands round a slot along the middle of the tube: a twin needs a segment inside
  const psi::Segment_test in_slotted_tube = [&in_ring_tube](const Vec3& a, const Vec3& b) {
    if(!in_ring_tube(a, b)) return false;
    for(int i = 0; i <= 20; ++i)
    {
      const Vec3 p = a + (b - a) * (i / 20.0);
      if(std::abs(std::hypot(p.x(), p.y()) - 3) < 0.05) return false;
    }
    return true;
  };
  CHECK(psi::cycle_goes_round_a_hole(hairpin, in_slotted_tube));
  // fewer than three corners make no cycle
  const psi::Segment_test nowhere_inside = [](const Vec3&, const Vec3&) { return false; };
  CHECK_FALSE(psi::cycle_goes_round_a_hole({}, nowhere_inside));
  CHECK_FALSE(psi::cycle_goes_round_a_hole({Vec3(0, 0, 0), Vec3(1, 0, 0)}, nowhere_inside));
  // the first ring as the axis of a thick tube round a small hole (tube radius 0.7, hole
  // radius 0.3): no corner is 3 times farther along the ring than in a straight line, so none
  // has a twin, though chords across a quarter of the ring stay inside
  const psi::Segment_test in_thick_ring = [](const Vec3& a, const Vec3& b) {
    for(int i = 0; i <= 20; ++i)
    {
      const Vec3 p = a + (b - a) * (i / 20.0);
      if(std::hypot(std::hypot(p.x(), p.y()) - 1, p.z()) > 0.7) return false;
    }
    return true;
  };
  CHECK(in_thick_ring(cycle[0], cycle[10]));
  CHECK(psi::cycle_goes_round_a_hole(cycle, in_thick_ring));
  const Skeleton_graph ring = emst_graph(cycle);
  CHECK(psi::shortest_path(ring, 0, 39).size() == 40);
  CHECK(psi::shortest_path(ring, 5, 5) == std::vector<std::size_t>(1, 5));
}

TEST_CASE("loose ends whose points touch close a gap too wide for the distance rule", "[loops]")
{
  // A gap of 7.5 steps (about 1 radian): the ends are 0.97 apart, 5.4 times less than the
  // way round the ring, beyond twice the edge length and short of the ratio of 8.
  const std::vector<Vec3> p = ring_with_gap(Vec3(0, 0, 0), 40, 7.5, 0.3);
  const psi::Segment_test hole = holes_at({Vec3(0, 0, 0)});
  Skeleton_graph g = emst_graph(p);
  REQUIRE(g.number_of_edges() == 39);
  CHECK(psi::close_loops(g, 8, 2, -1, hole) == 0);
  // the touching pair needs a loose end: vertices 1 and 38, next to the ends, are 4.2 times
  // closer than the way round, and both inner
  const Vec3 gap_middle = (p[0] + p[39]).normalized();   // on the circle (|p| = 1)
  CHECK(psi::close_loops(g, 8, 2, -1, hole, {{1, 38, gap_middle}}) == 0);
  CHECK(psi::close_loops(g, 8, 2, -1, hole, {{39, 0, gap_middle}}) == 1);
  CHECK(g.has_edge(0, 39));
  CHECK(cycle_rank(g) == 1);
  // a loose end and the inside of the chain it faces (4.7 times closer than the way round)
  Skeleton_graph chain = emst_graph(p);
  CHECK(psi::close_loops(chain, 8, 2, -1, hole, {{38, 0, gap_middle}}) == 1);
  CHECK(chain.has_edge(0, 38));
  CHECK(cycle_rank(chain) == 1);
  // and still go round a hole
  Skeleton_graph plate = emst_graph(p);
  CHECK(psi::close_loops(plate, 8, 2, -1, always_inside, {{0, 39, gap_middle}}) == 0);

  // a bent tube: the chord between the ends leaves the shape near its middle (0.87 from the
  // centre), the way through the centre of the contact (on the circle) does not
  const Vec3 chord_middle = 0.5 * (p[0] + p[39]);
  const psi::Segment_test bent = [&](const Vec3& a, const Vec3& b) {
    for(int i = 0; i <= 20; ++i)
    {
      const Vec3 s = a + (b - a) * (i / 20.0);
      if(s.norm() < 0.5 || (s - chord_middle).norm() < 0.08) return false;
    }
    return true;
  };
  Skeleton_graph tube = emst_graph(p);
  CHECK(psi::close_loops(tube, 8, 2, -1, bent, {{0, 39, chord_middle}}) == 0);
  CHECK(psi::close_loops(tube, 8, 2, -1, bent, {{0, 39, gap_middle}}) == 1);
  REQUIRE(tube.size() == 41);
  CHECK(tube.has_edge(0, 40));
  CHECK(tube.has_edge(40, 39));
  CHECK((tube.vertices[40].position - gap_middle).norm() < 1e-12);
  CHECK(cycle_rank(tube) == 1);
  check_simple_and_connected(tube);

  // A thin tube whose inside test also fails at one spot on the way through the contact
  // (normals flipped there): both ways leave the shape. Given the share of each way outside,
  // the smaller one (a 0.06-wide spot on a way of 1.0: 0.07) is a failure of the test, not a gap.
  const Vec3 spot = 0.5 * (p[0] + gap_middle);
  // the share of 21 samples outside, and the inside test that none is
  auto sampled = [](const std::function<bool(const Vec3&)>& outside) {
    const psi::Segment_measure share = [outside](const Vec3& a, const Vec3& b) {
      int n = 0;
      for(int i = 0; i <= 20; ++i) if(outside(a + (b - a) * (i / 20.0))) ++n;
      return n / 21.0;
    };
    return std::make_pair(psi::Segment_test([share](const Vec3& a, const Vec3& b) { return share(a, b) == 0; }), share);
  };
  const auto thin = sampled([&](const Vec3& s) {
    return s.norm() < 0.5 || (s - chord_middle).norm() < 0.08 || (s - spot).norm() < 0.03;
  });
  CHECK(thin.second(p[0], p[39]) > 0.1);
  CHECK(thin.second(p[0], gap_middle) > 0);
  Skeleton_graph flipped = emst_graph(p);
  CHECK(psi::close_loops(flipped, 8, 2, -1, thin.first, {{0, 39, gap_middle}}) == 0);
  CHECK(psi::close_loops(flipped, 8, 2, -1, thin.first, {{0, 39, gap_middle}}, thin.second) == 1);
  REQUIRE(flipped.size() == 41);
  CHECK(flipped.has_edge(0, 40));
  CHECK(flipped.has_edge(40, 39));
  CHECK(cycle_rank(flipped) == 1);
  // where the failures lie at the contact instead (0.19 of that way) and on a shorter stretch
  // of the chord (0.05 of it), the chord joins them, with no new vertex
  const auto flipped_at_contact = sampled([&](const Vec3& s) {
    return s.norm() < 0.5 || (s - chord_middle).norm() < 0.03 || (s - gap_middle).norm() < 0.1;
  });
  CHECK_FALSE(flipped_at_contact.first(p[0], p[39]));
  Skeleton_graph chord = emst_graph(p);
  CHECK(psi::close_loops(chord, 8, 2, -1, flipped_at_contact.first, {{0, 39, gap_middle}}, flipped_at_contact.second) == 1);
  CHECK(chord.size() == 40);
  CHECK(chord.has_edge(0, 39));
  CHECK(cycle_rank(chord) == 1);
  // two limbs apart: both ways cross the air between them over much more than a quarter
  const auto limbs = sampled([&](const Vec3& s) {
    return s.norm() < 0.5 || (s - chord_middle).norm() < 0.3 || (s - gap_middle).norm() < 0.3;
  });
  CHECK(limbs.second(p[0], p[39]) > psi::touching_outside_share);
  Skeleton_graph apart = emst_graph(p);
  CHECK(psi::close_loops(apart, 8, 2, -1, limbs.first, {{0, 39, gap_middle}}, limbs.second) == 0);
  CHECK(cycle_rank(apart) == 0);
}

TEST_CASE("loop forming does not join two separate components", "[loops]")
{
  // two chains along the x axis, 0.05 apart: close and inside, but no cycle to close
  std::vector<Vec3> p;
  std::vector<Edge> edges;
  for(std::size_t i = 0; i < 10; ++i) p.push_back(Vec3(0.1 * double(i), 0, 0));
  for(std::size_t i = 0; i < 10; ++i) p.push_back(Vec3(0.95 + 0.1 * double(i), 0, 0));
  for(std::size_t i = 0; i + 1 < 20; ++i) if(i != 9) edges.emplace_back(i, i + 1);
  Skeleton_graph g = make_graph(p, edges);
  REQUIRE(number_of_components(g) == 2);
  CHECK(psi::close_loops(g, 8, 2, -1, always_inside, {{9, 10, Vec3(0.925, 0, 0)}}) == 0);
  CHECK(number_of_components(g) == 2);
  // nor does the genus-1 rule: it closes its one loop with the closest endpoints of one chain,
  // though 9 and 10 are the closest pair
  CHECK(psi::close_loops(g, 8, 2, 1, always_inside) == 1);
  CHECK(number_of_components(g) == 2);
  CHECK_FALSE(g.has_edge(9, 10));
}

TEST_CASE("genus 1: the closest endpoints are joined even beyond the local edge rule", "[loops]")
{
  // a gap of 3 steps is beyond twice the edge length, and beyond twice the sum of the
  // (thin) radii
  const std::vector<Vec3> p = ring_with_gap(Vec3(0, 0, 0), 40, 3, 0.3);
  Skeleton_graph g = emst_graph(p);
  for(auto& v : g.vertices) v.radius = 0.05;
  CHECK(psi::close_loops(g, 8, 2, -1, always_inside) == 0);
  CHECK(psi::close_loops(g, 8, 2, 1, always_inside) == 1);
  CHECK(g.has_edge(0, 39));
  CHECK(cycle_rank(g) == 1);

  Skeleton_graph h = emst_graph(p);
  const psi::Segment_test never = [](const Vec3&, const Vec3&) { return false; };
  CHECK(psi::close_loops(h, 8, 2, 1, never) == 0);
}

// ---------------------------------------------------------------------------------------
// All stages

TEST_CASE("after every stage the graph is simple and connected, and compact maps every vertex", "[pipeline]")
{
  // A noisy figure eight with short spurs and a cluster of points at the bar's middle.
  Unit_random rnd(7);
  std::vector<Vec3> p = ring_with_gap(Vec3(-2, 0, 0), 40, 1.5, pi);
  const std::vector<Vec3> right = ring_with_gap(Vec3(2, 0, 0), 40, 1.5, 0);
  p.insert(p.end(), right.begin(), right.end());
  for(int i = -9; i <= 9; ++i) p.push_back(Vec3(0.1 * i, 0, 0));
  for(Vec3& q : p) q += 0.01 * Vec3(rnd() - 0.5, rnd() - 0.5, rnd() - 0.5);
  // spurs: one vertex 0.08 radially out of each ring, and four above the bar's middle
  const std::size_t first_spur = p.size();
  p.push_back(Vec3(-2, 0, 0) + 1.08 * (p[30] - Vec3(-2, 0, 0)));
  p.push_back(Vec3(2, 0, 0) + 1.08 * (p[65] - Vec3(2, 0, 0)));
  for(int i = 0; i < 4; ++i) p.push_back(Vec3(0.005 * i, 0.05 + 0.04 * i, 0));

  Skeleton_graph g = make_graph(p);
  for(std::size_t v = 0; v < 40; ++v) g.vertices[v].group = 1;
  connect_all(g);
  check_simple_and_connected(g);
  CHECK(g.number_of_edges() == p.size() - 1);

  const std::size_t pruned = psi::prune_skeleton(g, 0.1, Pruning_rule::Terminal_branches, true);
  CHECK(pruned == 3);
  for(std::size_t v = first_spur; v < p.size(); ++v) CHECK(g.vertices[v].removed);
  check_simple_and_connected(g);
  CHECK(cycle_rank(g) == 0);

  psi::merge_junctions(g);
  check_simple_and_connected(g);
  CHECK(cycle_rank(g) == 0);

  CHECK(psi::close_loops(g, 8, 2, -1, holes_at({Vec3(-2, 0, 0), Vec3(2, 0, 0)})) == 2);
  check_simple_and_connected(g);
  CHECK(cycle_rank(g) == 2);

  CHECK(psi::smooth_skeleton(g, 1) > 0);
  check_simple_and_connected(g);
  CHECK(cycle_rank(g) == 2);

  std::vector<std::size_t> old_to_new;
  psi::compact(g, old_to_new);
  REQUIRE(old_to_new.size() == g.size());
  const std::vector<std::size_t> live = g.live_vertices();
  for(std::size_t i = 0; i < live.size(); ++i) CHECK(old_to_new[live[i]] == i);
  for(std::size_t v = 0; v < g.size(); ++v)
  {
    const std::size_t r = g.resolve(v);
    CHECK_FALSE(g.vertices[r].removed);
    CHECK(old_to_new[v] == old_to_new[r]);
    CHECK(old_to_new[v] < live.size());
  }
}

// ------------------------------------------------------------------------------------------
// Objects, inside tests and the point-to-vertex correspondence
// ------------------------------------------------------------------------------------------

namespace {

typedef CGAL::Simple_cartesian<double> Search_kernel;

// a Fibonacci sphere: n points of radius r about c, with their outward normals
void sphere(const Vec3& c, double r, std::size_t n, std::vector<Vec3>& points, std::vector<Vec3>& normals)
{
  const double golden = pi * (3. - std::sqrt(5.));
  for(std::size_t i = 0; i < n; ++i)
  {
    const double z = 1. - 2. * (double(i) + 0.5) / double(n);
    const double s = std::sqrt(1. - z * z);
    const Vec3 u(s * std::cos(golden * double(i)), s * std::sin(golden * double(i)), z);
    points.push_back(c + r * u);
    normals.push_back(u);
  }
}

std::vector<Search_kernel::Point_3> as_points(const std::vector<Vec3>& positions)
{
  std::vector<Search_kernel::Point_3> points;
  for(const Vec3& p : positions) points.emplace_back(p[0], p[1], p[2]);
  return points;
}

// the k-NN lists and spacings of `positions`, by brute force
void brute_neighbors(const std::vector<Vec3>& positions, std::size_t k, psi::Neighbor_lists& lists,
                     std::vector<double>& spacing)
{
  lists.k = k;
  lists.indices.clear();
  spacing.assign(positions.size(), 0.);
  for(std::size_t i = 0; i < positions.size(); ++i)
  {
    std::vector<std::pair<double, std::size_t>> all;
    for(std::size_t j = 0; j < positions.size(); ++j)
      if(j != i) all.emplace_back((positions[j] - positions[i]).norm(), j);
    std::sort(all.begin(), all.end());
    for(std::size_t a = 0; a < k; ++a) lists.indices.push_back(all[a].second);
    for(std::size_t a = 0; a < 6; ++a) spacing[i] += all[a].first / 6.;
  }
}

} // namespace

TEST_CASE("Objects: two spheres apart are two objects, touching ones one", "[objects]")
{
  for(const double gap : {3.0, 0.0})
  {
    INFO("gap " << gap);
    std::vector<Vec3> points, normals;
    sphere(Vec3(0, 0, 0), 1, 400, points, normals);
    sphere(Vec3(2 + gap, 0, 0), 1, 400, points, normals);
    psi::Neighbor_lists lists;
    std::vector<double> spacing;
    brute_neighbors(points, 8, lists, spacing);
    const std::vector<std::size_t> object = psi::label_objects(points, lists, spacing, 3);
    const std::set<std::size_t> labels(object.begin(), object.end());
    CHECK(labels.size() == (gap > 0 ? 2u : 1u));
    for(std::size_t i = 0; i < 400; ++i)
    {
      CHECK(object[i] == object[0]);
      CHECK(object[400 + i] == object[400]);
    }
    // a skeleton point takes the object of most of its nearest input points
    const std::vector<Search_kernel::Point_3> cloud = as_points(points);
    const psi::Neighbor_search<Search_kernel> search(cloud);
    CHECK(psi::object_near(search, Search_kernel(), Vec3(0.1, 0, 0), object, 8) == object[0]);
    CHECK(psi::object_near(search, Search_kernel(), Vec3(2 + gap - 0.1, 0, 0), object, 8) == object[400]);
  }
}

TEST_CASE("Inside tests against an oriented sphere", "[objects]")
{
  std::vector<Vec3> points, normals;
  sphere(Vec3(1, 2, 3), 2, 2000, points, normals);
  const std::vector<Search_kernel::Point_3> cloud = as_points(points);
  const psi::Neighbor_search<Search_kernel> search(cloud);
  const double spacing = 2 * std::sqrt(4 * pi / 2000.);
  const psi::Inside_test<Search_kernel> test(search, points, normals, spacing, Search_kernel());
  CHECK(test.point_is_inside(Vec3(1, 2, 3)));
  CHECK(test.point_is_inside(Vec3(1, 2, 4.7)));
  CHECK_FALSE(test.point_is_inside(Vec3(1, 2, 5.3)));
  CHECK_FALSE(test.point_is_inside(Vec3(10, 2, 3)));
  CHECK(test.segment_is_inside(Vec3(-0.5, 2, 3), Vec3(2.5, 2, 3)));
  // both ends inside, the middle outside: a chord between two caps passes the surface
  std::vector<Vec3> two_points, two_normals;
  sphere(Vec3(0, 0, 0), 1, 1000, two_points, two_normals);
  sphere(Vec3(3, 0, 0), 1, 1000, two_points, two_normals);
  const std::vector<Search_kernel::Point_3> two_cloud = as_points(two_points);
  const psi::Neighbor_search<Search_kernel> two_search(two_cloud);
  const psi::Inside_test<Search_kernel> two(two_search, two_points, two_normals, 0.1, Search_kernel());
  CHECK(two.point_is_inside(Vec3(0.5, 0, 0)));
  CHECK(two.point_is_inside(Vec3(2.5, 0, 0)));
  CHECK_FALSE(two.segment_is_inside(Vec3(0.5, 0, 0), Vec3(2.5, 0, 0)));
  CHECK(two.segment_is_inside(Vec3(-0.5, 0, 0), Vec3(0.5, 0, 0)));
}

TEST_CASE("Correspondence: each point goes to the geodesically nearest source, unreached ones to the nearest vertex", "[correspondence]")
{
  // a path of 21 points 0..20 along x (each linked to the next two), and 3 isolated points
  std::vector<Vec3> positions;
  for(int i = 0; i <= 20; ++i) positions.push_back(Vec3(i, 0, 0));
  positions.push_back(Vec3(5, 10, 0));
  positions.push_back(Vec3(15, 10, 0));
  positions.push_back(Vec3(30, 10, 0));
  psi::Neighbor_lists lists;
  lists.k = 2;
  for(std::size_t i = 0; i < positions.size(); ++i)
  {
    std::size_t a = i, b = i;
    if(i <= 20) { a = i == 0 ? 1 : i - 1; b = i == 20 ? 19 : i + 1; }
    lists.indices.push_back(a);
    lists.indices.push_back(b);
  }
  // centroid 0 of vertex 1 seeds points 2 and 4, centroid 1 of vertex 0 seeds points 16 and
  // 18, centroid 2 belongs to no vertex
  std::vector<psi::Centroid> centroids(3);
  centroids[0].feature = 2; centroids[0].relevant = 4;
  centroids[1].feature = 16; centroids[1].relevant = 18;
  centroids[2].feature = 10; centroids[2].relevant = 10;
  const std::vector<std::size_t> centroid_vertex{1, 0, psi::no_index};
  const std::vector<Vec3> vertices{Vec3(17, 0, 0), Vec3(3, 0, 0)};
  const std::vector<std::size_t> label =
    psi::assign_points_to_vertices(positions, lists, centroids, centroid_vertex, vertices);
  REQUIRE(label.size() == positions.size());
  for(int i = 0; i <= 20; ++i)
  {
    INFO("point " << i);
    // 4 and 16 are 12 apart: 0..9 are nearer to 4, 11..20 to 16; 10 ties and takes the smaller label
    CHECK(label[std::size_t(i)] == (i <= 10 ? (i < 10 ? 1u : 0u) : 0u));
  }
  CHECK(label[21] == 1);  // nearest vertex (3, 0, 0)
  CHECK(label[22] == 0);
  CHECK(label[23] == 0);

  // the vertices of the centroids through the skeletal points and the compaction
  std::vector<psi::Skeletal_point> skeletal(2);
  skeletal[0].members = {0, 2};
  skeletal[1].members = {1};
  const std::vector<std::size_t> graph_vertex{3, psi::no_index};
  const std::vector<std::size_t> old_to_new{0, 0, 1, 2};
  const std::vector<std::size_t> v = psi::vertices_of_centroids(3, skeletal, graph_vertex, old_to_new);
  CHECK(v == std::vector<std::size_t>{2, psi::no_index, 2});
}

TEST_CASE("the surface graph joins parts closer than its link length that no neighbour list crosses", "[level sets]")
{
  // Rows of points along x, each point's neighbour list holding only its two neighbours along
  // its own row (as on a densely scanned branch that passes another). Row r rises by r / 1000
  // per point, so that the closest pair of two rows is their first points.
  struct Row { std::size_t count; double step, y; };
  std::vector<Vec3> p;
  std::vector<std::size_t> row_of;
  auto graph_of = [&](const std::vector<Row>& rows)
  {
    p.clear();
    row_of.clear();
    psi::Neighbor_lists neighbors;
    neighbors.k = 2;
    std::vector<double> spacing;
    for(std::size_t r = 0; r < rows.size(); ++r)
    {
      const std::size_t first = p.size(), last = first + rows[r].count - 1;
      for(std::size_t i = 0; i < rows[r].count; ++i)
      {
        p.push_back(Vec3(rows[r].step * double(i), rows[r].y + 0.001 * double(r * i), 0));
        spacing.push_back(rows[r].step);
        row_of.push_back(r);
        neighbors.indices.push_back(i == 0 ? first + 2 : first + i - 1);
        neighbors.indices.push_back(first + i == last ? last - 2 : first + i + 1);
      }
    }
    return psi::make_surface_graph(p, neighbors, spacing, 2, 3);
  };
  // the links between rows, as (point, point, length)
  auto links_between = [&](const psi::Surface_graph& g)
  {
    std::vector<std::tuple<std::size_t, std::size_t, double> > links;
    for(std::size_t i = 0; i < g.size(); ++i)
      for(std::size_t e = g.offsets[i]; e < g.offsets[i + 1]; ++e)
        if(i < g.targets[e] && row_of[i] != row_of[g.targets[e]])
          links.emplace_back(i, g.targets[e], (p[i] - p[g.targets[e]]).norm());
    return links;
  };

  // Three rows with points 0.1 apart: row B 0.25 from row A (2.5 spacings), row C 10
  // spacings from row B. A and B are one part, joined once, by their closest pair; C stays
  // apart.
  auto links = links_between(graph_of({{20, 0.1, 0}, {20, 0.1, 0.25}, {20, 0.1, 1.25}}));
  REQUIRE(links.size() == 1);
  CHECK(std::get<0>(links[0]) == 0);
  CHECK(std::get<1>(links[0]) == 20);
  CHECK(std::get<2>(links[0]) == Approx(0.25));

  // A sparse row (spacing 0.3, the largest part) 0.5 from a dense one (spacing 0.05): within
  // 3 times the larger spacing, though 10 times the dense row's, so they are one part.
  links = links_between(graph_of({{30, 0.3, 0}, {10, 0.05, 0.5}}));
  REQUIRE(links.size() == 1);
  CHECK(std::get<0>(links[0]) == 0);
  CHECK(std::get<1>(links[0]) == 30);
  CHECK(std::get<2>(links[0]) == Approx(0.5));
}

TEST_CASE("a piece of a slice thicker than its arc is deep gets the circle's centre from the plane across the level gradient", "[level sets]")
{
  // the half facing +x of a vertical tube of radius 1, in a slice 2 thick (z in [0, 2]): the
  // two widest directions are the chord (y) and the thickness (z), not the depth (x)
  const double r = 1, thickness = 2;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-0.5 * 3.14159265358979323846, 0.5 * 3.14159265358979323846), height(0, thickness);
  std::vector<Vec3> p;
  std::vector<double> distance, level;
  std::vector<std::size_t> piece;
  for(std::size_t i = 0; i < 400; ++i)
  {
    const double t = angle(rng), z = height(rng);
    p.push_back(Vec3(r * std::cos(t), r * std::sin(t), z));
    distance.push_back(10 + z); // from a root below
    level.push_back(10);        // no gradient across the piece
    piece.push_back(i);
  }
  const psi::Principal_components frame = psi::principal_components(p, piece);
  REQUIRE(std::abs(frame.vectors.col(1).z()) > 0.9);
  const Vec3 g = psi::level_gradient(p, distance, piece, frame);
  CHECK(g.z() > 0.99);
  CHECK(psi::level_gradient(p, level, piece, frame).norm() == 0.0);

  const std::pair<Vec3, double> c = psi::piece_centre(p, distance, piece);
  CHECK(std::hypot(c.first.x(), c.first.y()) <= 0.05 * r);
  CHECK(std::abs(c.second - r) <= 0.05 * r);
  // without a gradient the arc is not found in the plane of the chord and the thickness: the
  // centroid, 2 / pi of the radius off the axis
  const std::pair<Vec3, double> flat = psi::piece_centre(p, level, piece);
  CHECK(std::abs(flat.first.x() - 2 / 3.14159265358979323846 * r) <= 0.05 * r);
}
