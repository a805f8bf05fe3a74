// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

// Tests of the skeleton writers: each format is written to a string and parsed back; and of
// the point file reader (read_point_set.h), on malformed PLY headers.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>
#include <CGAL/Point_set_skeletonization/IO/read_point_set.h>
#include <CGAL/Point_set_skeletonization/IO/write_skeleton.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace PSS = CGAL::Point_set_skeletonization;
namespace fs = std::filesystem;

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef CGAL::Simple_cartesian<double> Simple_cartesian_double;

// ---------------------------------------------------------------- test skeletons

template <class GT>
std::size_t add_skeleton_vertex(PSS::Skeleton<GT>& g, double x, double y, double z, double radius)
{
  const std::size_t v = boost::add_vertex(g);
  g[v].point = typename GT::Point_3(x, y, z);
  g[v].radius = radius;
  return v;
}

// A junction with three arms of three vertices each; the coordinates are not short
// decimals, so that a writer losing digits is caught.
template <class GT>
PSS::Skeleton<GT> make_Y()
{
  PSS::Skeleton<GT> g;
  const std::size_t junction = add_skeleton_vertex(g, 1. / 3., -2. / 7., 0.1, 0.5);
  const double directions[3][3] = { { 0, 1, 0 }, { 0.8660254037844386, -0.5, 0.1 }, { -0.8660254037844386, -0.5, -0.3 } };
  for(const auto& d : directions)
  {
    std::size_t previous = junction;
    for(int i = 1; i <= 3; ++i)
    {
      const double t = i / 3.;
      const std::size_t v = add_skeleton_vertex(g, 1. / 3. + t * d[0], -2. / 7. + t * d[1], 0.1 + t * d[2], 0.1 * i + 1e-9);
      boost::add_edge(previous, v, g);
      previous = v;
    }
  }
  return g;
}

template <class GT>
PSS::Skeleton<GT> make_cycle(std::size_t n = 6)
{
  PSS::Skeleton<GT> g;
  const double pi = std::acos(-1.);
  for(std::size_t i = 0; i < n; ++i)
    add_skeleton_vertex(g, 2. * std::cos(2 * pi * i / n), 0.25, 2. * std::sin(2 * pi * i / n), 0.2);
  for(std::size_t i = 0; i < n; ++i)
    boost::add_edge(i, (i + 1) % n, g);
  return g;
}

template <class GT>
PSS::Skeleton<GT> make_single_vertex()
{
  PSS::Skeleton<GT> g;
  add_skeleton_vertex(g, -1e-7, 12345.678901234567, 3e-300, 0.75);
  return g;
}

template <class GT>
std::vector<std::pair<std::string, PSS::Skeleton<GT> > > all_skeletons()
{
  return { { "Y", make_Y<GT>() },
           { "cycle", make_cycle<GT>() },
           { "single vertex", make_single_vertex<GT>() },
           { "empty", PSS::Skeleton<GT>() } };
}

// Points scattered around each vertex of `g`; vertex v lists the points made for it,
// and `unlisted` extra points at the end belong to no vertex.
template <class GT>
std::vector<typename GT::Point_3> make_points(PSS::Skeleton<GT>& g, std::size_t per_vertex, std::size_t unlisted)
{
  std::mt19937 random(42);
  std::uniform_real_distribution<double> offset(-0.05, 0.05);
  std::vector<typename GT::Point_3> points;
  for(std::size_t v = 0; v < boost::num_vertices(g); ++v)
  {
    g[v].correspondence.clear();
    const typename GT::Point_3& c = g[v].point;
    for(std::size_t k = 0; k < per_vertex; ++k)
    {
      g[v].correspondence.push_back(points.size());
      points.emplace_back(c.x() + offset(random), c.y() + offset(random), c.z() + offset(random));
    }
  }
  for(std::size_t k = 0; k < unlisted; ++k)
    points.emplace_back(offset(random), offset(random), offset(random));
  return points;
}

template <class GT>
std::size_t count_vertices_of_degree(const PSS::Skeleton<GT>& g, bool junction)
{
  std::size_t count = 0;
  for(std::size_t v = 0; v < boost::num_vertices(g); ++v)
  {
    const std::size_t d = boost::degree(v, g);
    if(junction ? d >= 3 : d == 1)
      ++count;
  }
  return count;
}

// ---------------------------------------------------------------- a small ASCII PLY reader

struct Ply_element
{
  std::string name;
  std::size_t count = 0;
  std::vector<std::string> property_types;
  std::vector<std::string> property_names;
  std::vector<std::vector<double> > rows;

  std::size_t column(const std::string& property) const
  {
    const auto it = std::find(property_names.begin(), property_names.end(), property);
    REQUIRE(it != property_names.end());
    return static_cast<std::size_t>(it - property_names.begin());
  }
};

struct Ply_file
{
  std::vector<Ply_element> elements;

  const Ply_element& element(const std::string& name) const
  {
    for(const Ply_element& e : elements)
      if(e.name == name)
        return e;
    FAIL("no PLY element " << name);
    return elements.front();
  }
};

// Reads an ASCII PLY without list properties; fails the test on any syntax error.
Ply_file read_ascii_PLY(const std::string& text)
{
  std::istringstream in(text);
  std::string line;
  REQUIRE(std::getline(in, line));
  REQUIRE(line == "ply");
  REQUIRE(std::getline(in, line));
  REQUIRE(line == "format ascii 1.0");

  Ply_file file;
  bool has_end_header = false;
  while(std::getline(in, line))
  {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if(keyword == "comment")
      continue;
    if(keyword == "end_header")
    {
      has_end_header = true;
      break;
    }
    if(keyword == "element")
    {
      Ply_element e;
      REQUIRE(words >> e.name >> e.count);
      file.elements.push_back(e);
    }
    else if(keyword == "property")
    {
      REQUIRE(!file.elements.empty());
      std::string type, name;
      REQUIRE(words >> type >> name);
      REQUIRE(type != "list");
      file.elements.back().property_types.push_back(type);
      file.elements.back().property_names.push_back(name);
    }
    else
      FAIL("unexpected PLY header line: " << line);
  }
  REQUIRE(has_end_header);

  for(Ply_element& e : file.elements)
    for(std::size_t r = 0; r < e.count; ++r)
    {
      REQUIRE(std::getline(in, line));
      std::istringstream values(line);
      std::vector<double> row;
      for(std::size_t c = 0; c < e.property_names.size(); ++c)
      {
        double value;
        REQUIRE(values >> value);
        if(e.property_types[c] == "int")
          REQUIRE(value == std::floor(value));
        row.push_back(value);
      }
      std::string rest;
      REQUIRE_FALSE(values >> rest);
      e.rows.push_back(row);
    }
  // Nothing after the last element.
  std::string rest;
  REQUIRE_FALSE(in >> rest);
  return file;
}

// ---------------------------------------------------------------- polylines and SVG helpers

std::vector<std::vector<std::array<double, 3> > > read_polylines(const std::string& text)
{
  std::vector<std::vector<std::array<double, 3> > > polylines;
  std::istringstream in(text);
  std::string line;
  while(std::getline(in, line))
  {
    std::istringstream values(line);
    std::size_t n = 0;
    REQUIRE(values >> n);
    std::vector<std::array<double, 3> > polyline(n);
    for(std::array<double, 3>& p : polyline)
      REQUIRE(values >> p[0] >> p[1] >> p[2]);
    std::string rest;
    REQUIRE_FALSE(values >> rest);
    polylines.push_back(polyline);
  }
  return polylines;
}

std::size_t count_occurrences(const std::string& text, const std::string& pattern)
{
  std::size_t count = 0;
  for(std::size_t at = text.find(pattern); at != std::string::npos; at = text.find(pattern, at + pattern.size()))
    ++count;
  return count;
}

// Every `<tag` has a matching `</tag>` or is self-closed, in the right order.
bool has_balanced_tags(const std::string& svg)
{
  std::vector<std::string> open;
  for(std::size_t at = svg.find('<'); at != std::string::npos; at = svg.find('<', at + 1))
  {
    const std::size_t end = svg.find('>', at);
    if(end == std::string::npos)
      return false;
    const std::string tag = svg.substr(at + 1, end - at - 1);
    if(tag.empty() || tag[0] == '?' || tag[0] == '!')
      continue;
    if(tag[0] == '/')
    {
      if(open.empty() || open.back() != tag.substr(1))
        return false;
      open.pop_back();
    }
    else if(tag.back() != '/')
      open.push_back(tag.substr(0, tag.find_first_of(" \n")));
  }
  return open.empty();
}

template <class GT>
std::string svg_of(const std::vector<typename GT::Point_3>& points, const PSS::Skeleton<GT>& g,
                   const std::string& caption)
{
  std::stringstream out;
  REQUIRE(PSS::IO::write_SVG(out, points, CGAL::Identity_property_map<typename GT::Point_3>(), g, caption));
  return out.str();
}

// A fresh empty folder, removed at the end of the test.
struct Temporary_folder
{
  fs::path path;

  Temporary_folder()
  {
    std::random_device device;
    path = fs::temp_directory_path() / ("pss_test_io_" + std::to_string(device()) + std::to_string(device()));
    fs::create_directories(path);
  }
  ~Temporary_folder()
  {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }

  std::vector<std::string> file_names() const
  {
    std::vector<std::string> names;
    for(const fs::directory_entry& entry : fs::directory_iterator(path))
      names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
};

std::string read_whole_file(const fs::path& path)
{
  std::ifstream in(path);
  std::stringstream content;
  content << in.rdbuf();
  return content.str();
}

void write_whole_file(const fs::path& path, const std::string& content)
{
  std::ofstream out(path);
  out << content;
}

} // namespace

// ---------------------------------------------------------------- PLY

TEMPLATE_TEST_CASE("write_PLY round-trips vertices, radii and edges", "[io][ply]", Epick, Simple_cartesian_double)
{
  for(const auto& named : all_skeletons<TestType>())
  {
    const PSS::Skeleton<TestType>& g = named.second;
    INFO("skeleton: " << named.first);

    std::stringstream out;
    REQUIRE(PSS::IO::write_PLY(out, g));
    const Ply_file ply = read_ascii_PLY(out.str());
    REQUIRE(ply.elements.size() == 2);

    const Ply_element& vertex = ply.element("vertex");
    REQUIRE(vertex.property_names == std::vector<std::string>{ "x", "y", "z", "radius" });
    REQUIRE(vertex.property_types == std::vector<std::string>(4, "double"));
    REQUIRE(vertex.count == boost::num_vertices(g));
    for(std::size_t v = 0; v < vertex.count; ++v)
    {
      const std::vector<double>& row = vertex.rows[v];
      CHECK(std::abs(row[0] - g[v].point.x()) <= 1e-12);
      CHECK(std::abs(row[1] - g[v].point.y()) <= 1e-12);
      CHECK(std::abs(row[2] - g[v].point.z()) <= 1e-12);
      CHECK(std::abs(row[3] - g[v].radius) <= 1e-12);
    }

    const Ply_element& edge = ply.element("edge");
    REQUIRE(edge.property_names == std::vector<std::string>{ "vertex1", "vertex2" });
    REQUIRE(edge.property_types == std::vector<std::string>(2, "int"));
    REQUIRE(edge.count == boost::num_edges(g));
    std::multiset<std::pair<std::size_t, std::size_t> > written, expected;
    for(const std::vector<double>& row : edge.rows)
    {
      const std::size_t a = static_cast<std::size_t>(row[0]), b = static_cast<std::size_t>(row[1]);
      REQUIRE(a < vertex.count);
      REQUIRE(b < vertex.count);
      written.insert(std::minmax(a, b));
    }
    for(const auto& e : boost::make_iterator_range(boost::edges(g)))
      expected.insert(std::minmax(boost::source(e, g), boost::target(e, g)));
    CHECK(written == expected);
  }
}

TEST_CASE("write_PLY keeps every bit of a double and restores the stream format", "[io][ply]")
{
  const PSS::Skeleton<Epick> g = make_single_vertex<Epick>();
  std::stringstream out;
  out.precision(3);
  out.setf(std::ios_base::fixed, std::ios_base::floatfield);
  REQUIRE(PSS::IO::write_PLY(out, g));
  CHECK(out.precision() == 3);
  CHECK((out.flags() & std::ios_base::floatfield) == std::ios_base::fixed);

  const Ply_file ply = read_ascii_PLY(out.str());
  const Ply_element& vertex = ply.element("vertex");
  REQUIRE(vertex.rows.size() == 1);
  CHECK(vertex.rows[0][0] == g[0].point.x());
  CHECK(vertex.rows[0][1] == g[0].point.y());
  CHECK(vertex.rows[0][2] == g[0].point.z());
  CHECK(vertex.rows[0][3] == g[0].radius);
}

TEST_CASE("writers return false on a failed stream", "[io]")
{
  PSS::Skeleton<Epick> g = make_Y<Epick>();
  const std::vector<Epick::Point_3> points = make_points(g, 2, 0);
  const CGAL::Identity_property_map<Epick::Point_3> point_map;

  std::stringstream out;
  out.setstate(std::ios_base::badbit);
  CHECK_FALSE(PSS::IO::write_PLY(out, g));
  CHECK_FALSE(PSS::IO::write_polylines(out, g));
  CHECK_FALSE(PSS::IO::write_correspondence_PLY(out, points, point_map, g));
  CHECK_FALSE(PSS::IO::write_SVG(out, points, point_map, g, "caption"));
}

// ---------------------------------------------------------------- polylines

TEMPLATE_TEST_CASE("write_polylines splits at junctions, closes cycles and keeps isolated vertices",
                   "[io][polylines]", Epick, Simple_cartesian_double)
{
  struct Expected { std::string name; PSS::Skeleton<TestType> g; std::size_t polylines; std::size_t points; };
  const std::vector<Expected> cases = { { "Y", make_Y<TestType>(), 3, 12 },
                                        { "cycle", make_cycle<TestType>(), 1, 7 },
                                        { "single vertex", make_single_vertex<TestType>(), 1, 1 },
                                        { "empty", PSS::Skeleton<TestType>(), 0, 0 } };
  for(const Expected& c : cases)
  {
    INFO("skeleton: " << c.name);
    std::stringstream out;
    REQUIRE(PSS::IO::write_polylines(out, c.g));
    const auto polylines = read_polylines(out.str());
    CHECK(polylines.size() == c.polylines);
    std::size_t total = 0;
    for(const auto& polyline : polylines)
      total += polyline.size();
    CHECK(total == c.points);

    // Every written point is a skeleton vertex, to full precision.
    for(const auto& polyline : polylines)
      for(const std::array<double, 3>& p : polyline)
      {
        bool found = false;
        for(std::size_t v = 0; v < boost::num_vertices(c.g); ++v)
          found = found || (p[0] == c.g[v].point.x() && p[1] == c.g[v].point.y() && p[2] == c.g[v].point.z());
        CHECK(found);
      }
  }
}

TEST_CASE("write_polylines gives Y arms that start or end at the junction, and a closed cycle", "[io][polylines]")
{
  const PSS::Skeleton<Epick> y = make_Y<Epick>();
  std::stringstream out;
  REQUIRE(PSS::IO::write_polylines(out, y));
  for(const auto& polyline : read_polylines(out.str()))
  {
    REQUIRE(polyline.size() == 4);
    const std::array<double, 3> junction = { { y[0].point.x(), y[0].point.y(), y[0].point.z() } };
    CHECK((polyline.front() == junction) != (polyline.back() == junction));
  }

  const PSS::Skeleton<Epick> cycle = make_cycle<Epick>();
  std::stringstream cycle_out;
  REQUIRE(PSS::IO::write_polylines(cycle_out, cycle));
  const auto polylines = read_polylines(cycle_out.str());
  REQUIRE(polylines.size() == 1);
  CHECK(polylines[0].front() == polylines[0].back());
}

// ---------------------------------------------------------------- correspondence

TEMPLATE_TEST_CASE("write_correspondence_PLY labels every point with the vertex that lists it",
                   "[io][correspondence]", Epick, Simple_cartesian_double)
{
  for(auto named : all_skeletons<TestType>())
  {
    PSS::Skeleton<TestType>& g = named.second;
    INFO("skeleton: " << named.first);
    const std::size_t unlisted = 3;
    const std::vector<typename TestType::Point_3> points = make_points(g, 4, unlisted);

    std::stringstream out;
    REQUIRE(PSS::IO::write_correspondence_PLY(out, points, CGAL::Identity_property_map<typename TestType::Point_3>(), g));
    const Ply_file ply = read_ascii_PLY(out.str());
    REQUIRE(ply.elements.size() == 1);
    const Ply_element& vertex = ply.element("vertex");
    REQUIRE(vertex.property_names == std::vector<std::string>{ "x", "y", "z", "skeleton_vertex" });
    CHECK(vertex.property_types == std::vector<std::string>{ "double", "double", "double", "int" });
    REQUIRE(vertex.count == points.size());

    std::vector<double> expected(points.size(), -1.);
    for(std::size_t v = 0; v < boost::num_vertices(g); ++v)
      for(std::size_t i : g[v].correspondence)
        expected[i] = static_cast<double>(v);
    for(std::size_t i = 0; i < points.size(); ++i)
    {
      const std::vector<double>& row = vertex.rows[i];
      CHECK(std::abs(row[0] - points[i].x()) <= 1e-12);
      CHECK(std::abs(row[1] - points[i].y()) <= 1e-12);
      CHECK(std::abs(row[2] - points[i].z()) <= 1e-12);
      CHECK(row[3] == expected[i]);
    }
    CHECK(std::count(expected.begin(), expected.end(), -1.) == static_cast<std::ptrdiff_t>(unlisted));
  }
}

TEST_CASE("write_correspondence_PLY reads points through the point map", "[io][correspondence]")
{
  PSS::Skeleton<Simple_cartesian_double> g = make_Y<Simple_cartesian_double>();
  const std::vector<Simple_cartesian_double::Point_3> points = make_points(g, 2, 0);
  std::vector<std::pair<Simple_cartesian_double::Point_3, int> > pairs;
  for(const auto& p : points)
    pairs.emplace_back(p, 7);

  std::stringstream direct, through_map;
  REQUIRE(PSS::IO::write_correspondence_PLY(direct, points,
                                            CGAL::Identity_property_map<Simple_cartesian_double::Point_3>(), g));
  REQUIRE(PSS::IO::write_correspondence_PLY(
    through_map, pairs, CGAL::First_of_pair_property_map<std::pair<Simple_cartesian_double::Point_3, int> >(), g));
  CHECK(direct.str() == through_map.str());
}

// ---------------------------------------------------------------- SVG

TEMPLATE_TEST_CASE("write_SVG draws three panels, every edge, endpoint and junction", "[io][svg]",
                   Epick, Simple_cartesian_double)
{
  for(auto named : all_skeletons<TestType>())
  {
    PSS::Skeleton<TestType>& g = named.second;
    INFO("skeleton: " << named.first);
    const std::vector<typename TestType::Point_3> points = make_points(g, 30, 5);
    const std::string svg = svg_of(points, g, "test");

    CHECK(svg.rfind("<?xml", 0) == 0);
    CHECK(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\"") != std::string::npos);
    CHECK(has_balanced_tags(svg));
    CHECK(count_occurrences(svg, "class=\"panel\"") == 3);
    for(const char* label : { ">front</text>", ">side</text>", ">top</text>" })
      CHECK(count_occurrences(svg, label) == 1);
    CHECK(count_occurrences(svg, "<line") == 3 * boost::num_edges(g));
    CHECK(count_occurrences(svg, "<circle") ==
          3 * (count_vertices_of_degree(g, false) + count_vertices_of_degree(g, true)));
    CHECK(count_occurrences(svg, "r=\"5\"") == 3 * count_vertices_of_degree(g, true));
    CHECK(count_occurrences(svg, "r=\"3\"") == 3 * count_vertices_of_degree(g, false));
    // One dot per point in each panel.
    CHECK(count_occurrences(svg, "h0") == 3 * points.size());
    CHECK(svg.find("nan") == std::string::npos);
    CHECK(svg.find("inf") == std::string::npos);
  }
}

TEST_CASE("write_SVG escapes the caption for XML", "[io][svg]")
{
  PSS::Skeleton<Epick> g = make_Y<Epick>();
  const std::vector<Epick::Point_3> points = make_points(g, 5, 0);
  const std::string svg = svg_of(points, g, "a & b < c > d \"quoted\" tab\tbell\a");

  CHECK(svg.find(">a &amp; b &lt; c &gt; d &quot;quoted&quot; tab\tbell </text>") != std::string::npos);
  CHECK(svg.find("a & b") == std::string::npos);
  CHECK(svg.find("\"quoted\"") == std::string::npos);
  CHECK(svg.find('\a') == std::string::npos);
  CHECK(has_balanced_tags(svg));
}

TEST_CASE("write_SVG uses the same scale in all panels and stays inside them", "[io][svg]")
{
  // A box of extents 4 x 2 x 1: the x extent sets the scale, 290 px for 4 units.
  PSS::Skeleton<Epick> g;
  add_skeleton_vertex(g, 0, 0, 0, 1);
  add_skeleton_vertex(g, 4, 2, 1, 1);
  boost::add_edge(0, 1, g);
  const std::string svg = svg_of(std::vector<Epick::Point_3>(), g, "");

  std::vector<double> lengths;
  for(std::size_t at = svg.find("<line"); at != std::string::npos; at = svg.find("<line", at + 1))
  {
    const std::string element = svg.substr(at, svg.find("/>", at) - at);
    auto number = [&](const std::string& name) {
      const std::string key = " " + name + "=\"";
      return std::stod(element.substr(element.find(key) + key.size()));
    };
    const double x1 = number("x1"), y1 = number("y1"), x2 = number("x2"), y2 = number("y2");
    lengths.push_back(std::abs(x2 - x1));
    lengths.push_back(std::abs(y2 - y1));
    for(double x : { x1, x2 })
      CHECK((x >= 0 && x <= 1000));
  }
  REQUIRE(lengths.size() == 6);
  const double px_per_unit = 290. / 4.;
  // front: dx = 4, dy = 2; side: dz = 1, dy = 2; top: dx = 4, dz = 1.
  const double expected[6] = { 4, 2, 1, 2, 4, 1 };
  for(int i = 0; i < 6; ++i)
    CHECK(lengths[i] == Approx(expected[i] * px_per_unit).margin(0.11));
}

TEST_CASE("write_SVG draws a bounded, deterministic subsample of a large point set", "[io][svg]")
{
  PSS::Skeleton<Epick> g = make_Y<Epick>();
  const std::vector<Epick::Point_3> points = make_points(g, 5000, 0); // 50 000 points
  const std::string svg = svg_of(points, g, "large");
  const std::size_t dots = count_occurrences(svg, "h0");
  CHECK(dots <= 3 * 20000);
  CHECK(dots >= 3 * 15000);
  CHECK(svg.size() < 2000000);
  CHECK(svg == svg_of(points, g, "large"));
}

// ---------------------------------------------------------------- atomic file writing

TEST_CASE("write_file_atomically writes the file on success", "[io][file]")
{
  Temporary_folder folder;
  const fs::path path = folder.path / "skeleton.ply";
  const PSS::Skeleton<Epick> g = make_Y<Epick>();

  REQUIRE(PSS::IO::write_file_atomically(path.string(), [&](std::ostream& os) { return PSS::IO::write_PLY(os, g); }));
  std::stringstream expected;
  REQUIRE(PSS::IO::write_PLY(expected, g));
  CHECK(read_whole_file(path) == expected.str());
  CHECK(folder.file_names() == std::vector<std::string>{ "skeleton.ply" });

  // Replacing an existing file.
  REQUIRE(PSS::IO::write_file_atomically(path.string(), [](std::ostream& os) { os << "new\n"; return true; }));
  CHECK(read_whole_file(path) == "new\n");
  CHECK(folder.file_names() == std::vector<std::string>{ "skeleton.ply" });
}

TEST_CASE("write_file_atomically writes a device in place", "[io][file]")
{
  // the rename of a temporary file onto /dev/null would replace the device by a regular file
  REQUIRE(fs::is_character_file("/dev/null"));
  bool called = false;
  CHECK(PSS::IO::write_file_atomically("/dev/null", [&](std::ostream& os) { called = true; os << "discarded\n"; return true; }));
  CHECK(called);
  CHECK(fs::is_character_file("/dev/null"));
  CHECK_FALSE(PSS::IO::write_file_atomically("/dev/null", [](std::ostream&) { return false; }));
  CHECK(fs::is_character_file("/dev/null"));
}

TEST_CASE("write_file_atomically keeps an existing file when the writer fails", "[io][file]")
{
  Temporary_folder folder;
  const fs::path path = folder.path / "skeleton.polylines.txt";
  write_whole_file(path, "old content\n");

  CHECK_FALSE(PSS::IO::write_file_atomically(path.string(), [](std::ostream& os) {
    os << "half-written";
    return false;
  }));
  CHECK(read_whole_file(path) == "old content\n");
  CHECK(folder.file_names() == std::vector<std::string>{ "skeleton.polylines.txt" });

  // A stream error counts as a failure even if the writer says true.
  CHECK_FALSE(PSS::IO::write_file_atomically(path.string(), [](std::ostream& os) {
    os << "partial";
    os.setstate(std::ios_base::failbit);
    return true;
  }));
  CHECK(read_whole_file(path) == "old content\n");
  CHECK(folder.file_names() == std::vector<std::string>{ "skeleton.polylines.txt" });

  // And a failure without an existing file leaves the folder empty.
  CHECK_FALSE(PSS::IO::write_file_atomically((folder.path / "other.svg").string(),
                                             [](std::ostream&) { return false; }));
  CHECK(folder.file_names() == std::vector<std::string>{ "skeleton.polylines.txt" });
}

TEST_CASE("write_file_atomically keeps an existing file and rethrows when the writer throws", "[io][file]")
{
  Temporary_folder folder;
  const fs::path path = folder.path / "skeleton.svg";
  write_whole_file(path, "old content\n");

  CHECK_THROWS_AS(PSS::IO::write_file_atomically(path.string(), [](std::ostream& os) -> bool {
    os << "half-written";
    throw std::runtime_error("writer failed");
  }), std::runtime_error);
  CHECK(read_whole_file(path) == "old content\n");
  CHECK(folder.file_names() == std::vector<std::string>{ "skeleton.svg" });
}

TEST_CASE("write_file_atomically fails cleanly when the folder does not exist", "[io][file]")
{
  Temporary_folder folder;
  const fs::path path = folder.path / "missing" / "skeleton.ply";
  bool called = false;
  CHECK_FALSE(PSS::IO::write_file_atomically(path.string(), [&](std::ostream&) { called = true; return true; }));
  CHECK_FALSE(called);
  CHECK(folder.file_names().empty());
}

// ---------------------------------------------------------------- reading point files

namespace {

typedef CGAL::Point_set_3<Epick::Point_3, Epick::Vector_3> Point_set;

const std::string xyz_float = "property float x\nproperty float y\nproperty float z\n";

std::string ascii_PLY(const std::string& declarations, const std::string& data = "")
{
  return "ply\nformat ascii 1.0\n" + declarations + "end_header\n" + data;
}

// The error of check_PLY_header() on `text`, empty if the header is accepted; the stream must
// be back at its start, in a good state.
std::string PLY_error(const std::string& text)
{
  std::istringstream in(text, std::ios::in | std::ios::binary);
  std::string error = "not set";
  const bool ok = PSS::IO::check_PLY_header(in, error);
  CHECK(ok == error.empty());
  CHECK(in.good());
  CHECK(in.tellg() == std::streampos(0));
  return error;
}

std::string OFF_error(const std::string& text)
{
  std::istringstream in(text);
  std::string error = "not set";
  const bool ok = PSS::IO::check_OFF_header(in, error);
  CHECK(ok == error.empty());
  CHECK(in.tellg() == std::streampos(0));
  return error;
}

// Writes `text` to NAME in `folder` and reads it with read_point_set(): the error, empty on
// success, and the points in `points`.
std::string read_error(const Temporary_folder& folder, const std::string& name, const std::string& text,
                       Point_set& points)
{
  const fs::path path = folder.path / name;
  {
    std::ofstream out(path, std::ios::binary);
    out << text;
  }
  std::string error = "not set";
  const bool ok = PSS::IO::read_point_set(path.string(), points, error);
  CHECK(ok == error.empty());
  return error;
}

// The bytes of `value`, in little-endian order or, with `big`, in big-endian order.
template <class T>
std::string bytes_of(T value, bool big = false)
{
  std::string bytes(sizeof(T), '\0');
  std::memcpy(&bytes[0], &value, sizeof(T));
  const std::uint16_t one = 1;
  const bool host_little = *reinterpret_cast<const unsigned char*>(&one) == 1;
  if(host_little == big) std::reverse(bytes.begin(), bytes.end());
  return bytes;
}

// n points of a helix, as binary PLY vertices of float x, y, z (and float nx, ny, nz)
std::string binary_vertices(std::size_t n, bool normals, bool big = false)
{
  std::string data;
  for(std::size_t i = 0; i < n; ++i)
  {
    const float t = 0.1f * float(i);
    for(float v : { std::cos(t), std::sin(t), 0.05f * t })
      data += bytes_of(v, big);
    if(normals)
      for(float v : { std::cos(t), std::sin(t), 0.f })
        data += bytes_of(v, big);
  }
  return data;
}

} // namespace

TEST_CASE("check_PLY_header: the ply and format lines and end_header", "[io][read]")
{
  CHECK_THAT(PLY_error("PLY\nformat ascii 1.0\nend_header\n"), Catch::Contains("not a PLY file"));
  CHECK_THAT(PLY_error(""), Catch::Contains("not a PLY file"));
  CHECK_THAT(PLY_error("ply\nformat text 1.0\nelement vertex 0\n" + xyz_float + "end_header\n"),
             Catch::Contains("format"));
  CHECK_THAT(PLY_error("ply\nformat ascii\nelement vertex 0\n" + xyz_float + "end_header\n"),
             Catch::Contains("format"));
  CHECK_THAT(PLY_error("ply\nformat ascii 1.0\nelement vertex 1\n" + xyz_float + "1 2 3\n"),
             Catch::Contains("no end_header"));
  // the three formats, comments, obj_info and Windows line ends
  CHECK(PLY_error(ascii_PLY("comment made by hand\nobj_info test\nelement vertex 1\n" + xyz_float, "1 2 3\n")).empty());
  CHECK(PLY_error("ply\r\nformat ascii 1.0\r\nelement vertex 1\r\nproperty float x\r\nproperty float y\r\n"
                  "property float z\r\nend_header\r\n1 2 3\r\n").empty());
  for(const std::string format : { "binary_little_endian", "binary_big_endian" })
    CHECK(PLY_error("ply\nformat " + format + " 1.0\nelement vertex 2\n" + xyz_float + "end_header\n" +
                    binary_vertices(2, false)).empty());
}

TEST_CASE("check_PLY_header: a property before any element", "[io][read]")
{
  CHECK_THAT(PLY_error(ascii_PLY("property float x\nelement vertex 1\nproperty float y\nproperty float z\n", "1 2 3\n")),
             Catch::Contains("property before any element"));
  CHECK_THAT(PLY_error(ascii_PLY("comment no element yet\nproperty list uchar int vertex_indices\n")),
             Catch::Contains("property before any element"));
}

TEST_CASE("check_PLY_header: a vertex element with x, y and z", "[io][read]")
{
  CHECK_THAT(PLY_error(ascii_PLY("element face 1\nproperty list uchar int vertex_indices\n", "3 0 1 2\n")),
             Catch::Contains("no vertex element"));
  CHECK_THAT(PLY_error(ascii_PLY("element vertex 2\nproperty float a\nproperty float b\nproperty float c\n", "1 2 3\n4 5 6\n")),
             Catch::Contains("no x, y, z properties in the vertex element"));
  CHECK_THAT(PLY_error(ascii_PLY("element vertex 2\nproperty float x\nproperty float y\n", "1 2\n4 5\n")),
             Catch::Contains("no x, y, z properties in the vertex element") && Catch::Contains("missing: z"));
  // x, y, z in another element do not count
  CHECK_THAT(PLY_error(ascii_PLY("element vertex 1\nproperty float a\nelement point 1\n" + xyz_float, "1\n1 2 3\n")),
             Catch::Contains("no x, y, z"));
  CHECK_THAT(PLY_error(ascii_PLY("element vertex 1\n" + xyz_float + "element vertices 1\n" + xyz_float, "1 2 3\n1 2 3\n")),
             Catch::Contains("more than one vertex element"));
  CHECK_THAT(PLY_error(ascii_PLY("element vertex 1\n" + xyz_float + "property double q\nproperty float q\n", "1 2 3 4 5\n")),
             Catch::Contains("property 'q' twice in the vertex element"));
  // the element "vertices" is a vertex element too
  CHECK(PLY_error(ascii_PLY("element vertices 1\n" + xyz_float, "1 2 3\n")).empty());
}

TEST_CASE("check_PLY_header: x, y, z (and nx, ny, nz) of one type, float or double", "[io][read]")
{
  const std::string mixed[] = { "property float x\nproperty double y\nproperty float z\n",
                                "property uint8 x\nproperty float y\nproperty float z\n",
                                "property double x\nproperty double y\nproperty float z\n" };
  for(const std::string& declarations : mixed)
    CHECK_THAT(PLY_error(ascii_PLY("element vertex 1\n" + declarations, "1 2 3\n")),
               Catch::Contains("x, y, z of different types (CGAL's reader cannot read them)"));
  CHECK_THAT(PLY_error(ascii_PLY("element vertex 1\nproperty int x\nproperty int y\nproperty int z\n", "1 2 3\n")),
             Catch::Contains("x, y, z of type int"));
  CHECK_THAT(PLY_error(ascii_PLY("element vertex 1\nproperty list uchar float x\nproperty list uchar float y\n"
                                 "property list uchar float z\n", "1 1 1 2 1 3\n")),
             Catch::Contains("x, y, z of type list"));
  CHECK_THAT(PLY_error(ascii_PLY("element vertex 1\n" + xyz_float + "property float nx\nproperty double ny\nproperty float nz\n",
                                 "1 2 3 0 0 1\n")),
             Catch::Contains("nx, ny, nz of different types"));
  CHECK_THAT(PLY_error(ascii_PLY("element vertex 1\n" + xyz_float + "property double nx\nproperty double ny\nproperty double nz\n",
                                 "1 2 3 0 0 1\n")),
             Catch::Contains("nx, ny, nz of type double with x, y, z of type float"));
  CHECK_THAT(PLY_error(ascii_PLY("element vertex 1\n" + xyz_float + "property char nx\nproperty char ny\nproperty char nz\n",
                                 "1 2 3 0 0 1\n")),
             Catch::Contains("nx, ny, nz of type char"));
  // accepted: float32 is float, double coordinates with float normals, an incomplete normal
  CHECK(PLY_error(ascii_PLY("element vertex 1\nproperty float x\nproperty float32 y\nproperty float z\n", "1 2 3\n")).empty());
  CHECK(PLY_error(ascii_PLY("element vertex 1\nproperty float64 x\nproperty double y\nproperty double z\n"
                            "property float nx\nproperty float ny\nproperty float nz\n", "1 2 3 0 0 1\n")).empty());
  CHECK(PLY_error(ascii_PLY("element vertex 1\n" + xyz_float + "property double nx\nproperty int ny\n", "1 2 3 0 1\n")).empty());
  // types that CGAL's reader does not know
  CHECK_THAT(PLY_error(ascii_PLY("element vertex 1\n" + xyz_float + "property int64 t\n", "1 2 3 4\n")),
             Catch::Contains("unknown property type 'int64'"));
  CHECK_THAT(PLY_error(ascii_PLY("element vertex 1\n" + xyz_float + "element face 1\nproperty list float int vertex_indices\n",
                                 "1 2 3\n3 0 0 0\n")),
             Catch::Contains("unknown type of list length 'float'"));
}

TEST_CASE("check_PLY_header: element counts are plain non-negative integers", "[io][read]")
{
  for(const std::string count : { "-1", "+3", "12abc", "1e3", "0x10", "" })
    CHECK_THAT(PLY_error(ascii_PLY("element vertex " + count + "\n" + xyz_float, "1 2 3\n")),
               Catch::Contains("not a non-negative integer"));
  CHECK_THAT(PLY_error(ascii_PLY("element vertex 1\n" + xyz_float + "element face -5\nproperty list uchar int vertex_indices\n",
                                 "1 2 3\n")),
             Catch::Contains("not a non-negative integer"));
  CHECK(PLY_error(ascii_PLY("element vertex 0\n" + xyz_float)).empty());
}

TEST_CASE("check_PLY_header: the vertex count must fit in the bytes after the header", "[io][read]")
{
  // ASCII: at least a digit and a separator per value (the last one needs no separator)
  CHECK_THAT(PLY_error(ascii_PLY("element vertex 4000000000\n" + xyz_float, "1 2 3\n")),
             Catch::Contains("the header announces 4000000000 vertices but the file holds at most 1"));
  CHECK_THAT(PLY_error(ascii_PLY("element vertex 99999999999999999999999999\n" + xyz_float, "1 2 3\n")),
             Catch::Contains("vertices but the file holds at most 1"));
  CHECK_THAT(PLY_error(ascii_PLY("element vertex 3\n" + xyz_float, "1 2 3\n4 5 6\n7 8")),
             Catch::Contains("announces 3 vertices"));
  CHECK(PLY_error(ascii_PLY("element vertex 3\n" + xyz_float, "1 2 3\n4 5 6\n7 8 9")).empty());
  // binary: 12 bytes per vertex of 3 floats, a list counting its length only
  const std::string header = "ply\nformat binary_little_endian 1.0\nelement vertex ";
  CHECK(PLY_error(header + "10\n" + xyz_float + "end_header\n" + binary_vertices(10, false)).empty());
  CHECK_THAT(PLY_error(header + "11\n" + xyz_float + "end_header\n" + binary_vertices(10, false)),
             Catch::Contains("the header announces 11 vertices but the file holds at most 10"));
  CHECK_THAT(PLY_error(header + "4000000000\n" + xyz_float + "end_header\n" + binary_vertices(10, false)),
             Catch::Contains("the header announces 4000000000 vertices"));
  CHECK_THAT(PLY_error(header + "10\n" + xyz_float + "property list uchar int indices\nend_header\n" + binary_vertices(10, false)),
             Catch::Contains("the header announces 10 vertices but the file holds at most 9"));
  // another element's count too
  CHECK_THAT(PLY_error(ascii_PLY("element vertex 1\n" + xyz_float + "element face 1000\nproperty list uchar int vertex_indices\n",
                                 "1 2 3\n3 0 0 0\n")),
             Catch::Contains("announces 1000 items of element 'face'"));
}

TEST_CASE("check_PLY_header: the length of each list must fit in the file", "[io][read]")
{
  const std::string faces = "element face 2\nproperty list uchar int vertex_indices\n";
  const std::string vertices = "element vertex 3\n" + xyz_float;
  CHECK(PLY_error(ascii_PLY(vertices + faces, "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 2 1 0\n")).empty());
  CHECK_THAT(PLY_error(ascii_PLY(vertices + "element face 1\nproperty list uint int vertex_indices\n",
                                 "0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n")),
             Catch::Contains("a list 'vertex_indices' of element 'face' announces 4000000000 values"));
  // CGAL converts a negative length to std::size_t
  CHECK_THAT(PLY_error(ascii_PLY(vertices + "element face 1\nproperty list int int vertex_indices\n",
                                 "0 0 0\n1 0 0\n0 1 0\n-1 0 1 2\n")),
             Catch::Contains("announces 18446744073709551615 values"));
  for(const bool big : { false, true })
  {
    const std::string header = std::string("ply\nformat binary_") + (big ? "big" : "little") + "_endian 1.0\n" + vertices +
                               "element face 2\nproperty list uint int vertex_indices\nend_header\n" + binary_vertices(3, false, big);
    std::string face = bytes_of(std::uint32_t(3), big);
    for(std::int32_t i : { 0, 1, 2 }) face += bytes_of(i, big);
    CHECK(PLY_error(header + face + face).empty());
    CHECK_THAT(PLY_error(header + face + bytes_of(std::uint32_t(0xFFFFFFF0u), big) + face.substr(4)),
               Catch::Contains("announces 4294967280 values"));
  }
}

TEST_CASE("check_OFF_header: the vertex count must fit in the file", "[io][read]")
{
  CHECK(OFF_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").empty());
  CHECK(OFF_error("# comment\nNOFF\n# more\n1 0 0\n0 0 0 0 0 1\n").empty());
  CHECK_THAT(OFF_error("OFF\n4000000000 0 0\n1 2 3\n"),
             Catch::Contains("the header announces 4000000000 vertices but the file holds at most 4"));
  CHECK_THAT(OFF_error("NOFF\n1000 0 0\n1 2 3 0 0 1\n"), Catch::Contains("announces 1000 vertices"));
  CHECK_THAT(OFF_error("COFF\n4000000000 0 0\n"), Catch::Contains("announces 4000000000 vertices"));
  // left to CGAL's reader: other signatures and counts that are not plain integers
  CHECK(OFF_error("PLY\n4000000000 0 0\n").empty());
  CHECK(OFF_error("OFF\n-5 0 0\n1 2 3\n").empty());
}

TEST_CASE("read_point_set reads good PLY, OFF and XYZ files", "[io][read]")
{
  Temporary_folder folder;
  {
    Point_set points;
    CHECK(read_error(folder, "ascii.ply", ascii_PLY("comment a\nelement vertex 4\n" + xyz_float + "element face 1\n"
                                                    "property list uchar int vertex_indices\n",
                                                    "0 0 0\n1 0 0\n0 1 0\n0 0 1.5\n3 0 1 2\n"), points).empty());
    CHECK(points.size() == 4);
    CHECK_FALSE(points.has_normal_map());
    CHECK(points.point(*(points.begin() + 3)) == Epick::Point_3(0, 0, 1.5));
  }
  for(const bool big : { false, true })
  {
    Point_set points;
    const std::string header = std::string("ply\nformat binary_") + (big ? "big" : "little") + "_endian 1.0\nelement vertex 50\n" +
                               xyz_float + "property float nx\nproperty float ny\nproperty float nz\nend_header\n";
    CHECK(read_error(folder, "binary.PLY", header + binary_vertices(50, true, big), points).empty());
    CHECK(points.size() == 50);
    REQUIRE(points.has_normal_map());
    const Epick::Point_3 p = points.point(*(points.begin() + 10));
    CHECK(p.x() == double(std::cos(0.1f * 10.f)));  // as binary_vertices() computes it
    CHECK(points.normal(*(points.begin() + 10)).z() == 0);
  }
  {
    Point_set points;
    CHECK(read_error(folder, "normals.ply", ascii_PLY("element vertex 2\nproperty double x\nproperty double y\nproperty double z\n"
                                                      "property double nx\nproperty double ny\nproperty double nz\n",
                                                      "1 2 3 0 0 1\n4 5 6 1 0 0\n"), points).empty());
    CHECK(points.size() == 2);
    REQUIRE(points.has_normal_map());
    CHECK(points.normal(*(points.begin() + 1)) == Epick::Vector_3(1, 0, 0));
  }
  {
    Point_set points;
    CHECK(read_error(folder, "points.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", points).empty());
    CHECK(points.size() == 3);
    // the vertices of a mesh with colours
    Point_set coloured;
    CHECK(read_error(folder, "coloured.off", "COFF\n4 1 0\n0 0 0 192 192 192 255\n1 0 0 192 192 192 255\n"
                                             "0 1 0 192 192 192 255\n0 0 2.5 9 9 9 255\n3 0 1 2\n", coloured).empty());
    REQUIRE(coloured.size() == 4);
    CHECK(coloured.point(*(coloured.begin() + 3)) == Epick::Point_3(0, 0, 2.5));
    Point_set more;
    CHECK(read_error(folder, "points.xyz", "0 0 0\n1 0 0\n", more).empty());
    CHECK(more.size() == 2);
    Point_set with_normals;
    CHECK(read_error(folder, "points.pwn", "0 0 0 0 0 1\n1 0 0 0 0 1\n", with_normals).empty());
    CHECK(with_normals.size() == 2);
    CHECK(with_normals.has_normal_map());
  }
  // the stream version
  {
    std::istringstream in(ascii_PLY("element vertex 2\n" + xyz_float, "1 2 3\n4 5 6\n"), std::ios::in | std::ios::binary);
    Point_set points;
    std::string error;
    CHECK(PSS::IO::read_point_set(in, "ply", points, error));
    CHECK(error.empty());
    CHECK(points.size() == 2);
  }
}

TEST_CASE("read_point_set refuses the PLY headers that crash CGAL 5.5, with a reason", "[io][read]")
{
  Temporary_folder folder;
  const std::pair<std::string, std::string> cases[] = {
    { ascii_PLY("property float x\nelement vertex 1\nproperty float y\nproperty float z\n", "1 2 3\n"), "property before any element" },
    { ascii_PLY("element vertex 2\nproperty float x\nproperty double y\nproperty float z\n", "1 2 3\n4 5 6\n"), "x, y, z of different types" },
    { ascii_PLY("element vertex 2\nproperty float a\nproperty float b\nproperty float c\n", "1 2 3\n4 5 6\n"), "no x, y, z" },
    { ascii_PLY("element vertex 4000000000\n" + xyz_float, "1 2 3\n"), "announces 4000000000 vertices" },
    { "OFF\n4000000000 0 0\n1 2 3\n", "announces 4000000000 vertices" },
    { "solid\n", "not a PLY file" }
  };
  int i = 0;
  for(const auto& c : cases)
  {
    Point_set points;
    const std::string name = "bad" + std::to_string(i++) + (c.first.compare(0, 3, "OFF") == 0 ? ".off" : ".ply");
    CHECK_THAT(read_error(folder, name, c.first, points), Catch::Contains(c.second));
    CHECK(points.empty());
  }
  Point_set points;
  CHECK_THAT(read_error(folder, "truncated.ply", ascii_PLY("element vertex 2\n" + xyz_float, "1 2 3\n4 5 x\n"), points),
             Catch::Contains("CGAL's PLY reader failed"));
  CHECK_THAT(read_error(folder, "points.abc", "1 2 3\n", points), Catch::Contains("unknown extension"));
  CHECK_THAT(read_error(folder, "no_extension", "1 2 3\n", points), Catch::Contains("unknown extension"));
  std::string error;
  CHECK_FALSE(PSS::IO::read_point_set((folder.path / "missing.ply").string(), points, error));
  CHECK_THAT(error, Catch::Contains("cannot open"));
}
