// Helpers shared by the tests: reading and sampling the bundled meshes, set distances.
#ifndef PSS_TEST_SUPPORT_H
#define PSS_TEST_SUPPORT_H

#include "mesh_sampling.h"

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <Eigen/Dense>

#include <CGAL/Iterator_range.h>
#include <boost/graph/adjacency_list.hpp>

#include <functional>
#include <ostream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace test_support {

#ifndef PSS_TEST_DATA_DIR
#define PSS_TEST_DATA_DIR "data"
#endif

inline std::string data_file(const std::string& name) { return std::string(PSS_TEST_DATA_DIR) + "/" + name; }

inline Mesh read_mesh(const std::string& name)
{
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(data_file(name), mesh) || mesh.is_empty())
    throw std::runtime_error("cannot read " + data_file(name));
  return mesh;
}

inline double bbox_diagonal(const std::vector<K::Point_3>& points)
{
  const CGAL::Bbox_3 b = CGAL::bbox_3(points.begin(), points.end());
  return std::sqrt((b.xmax() - b.xmin()) * (b.xmax() - b.xmin()) + (b.ymax() - b.ymin()) * (b.ymax() - b.ymin()) +
                   (b.zmax() - b.zmin()) * (b.zmax() - b.zmin()));
}

// symmetric Hausdorff distance between two small point sets (brute force)
inline double hausdorff(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b)
{
  auto one_sided = [](const std::vector<Eigen::Vector3d>& x, const std::vector<Eigen::Vector3d>& y)
  {
    double worst = 0;
    for(const auto& p : x)
    {
      double best = 1e300;
      for(const auto& q : y) best = (std::min)(best, (p - q).squaredNorm());
      worst = (std::max)(worst, best);
    }
    return std::sqrt(worst);
  };
  if(a.empty() || b.empty()) return a.empty() && b.empty() ? 0 : 1e300;
  return (std::max)(one_sided(a, b), one_sided(b, a));
}

struct Topology
{
  std::size_t vertices = 0, edges = 0, components = 0, endpoints = 0, junctions = 0, cycles = 0;
  bool self_loops = false, parallel_edges = false;
};

// counts of a Boost graph: cycles = E - V + C (independent cycles)
template <class Graph>
Topology topology(const Graph& g)
{
  Topology t;
  t.vertices = boost::num_vertices(g);
  t.edges = boost::num_edges(g);
  std::vector<std::size_t> parent(t.vertices);
  for(std::size_t i = 0; i < t.vertices; ++i) parent[i] = i;
  std::function<std::size_t(std::size_t)> find = [&](std::size_t i) { return parent[i] == i ? i : parent[i] = find(parent[i]); };
  std::set<std::pair<std::size_t, std::size_t> > seen;
  for(auto e : CGAL::make_range(boost::edges(g)))
  {
    std::size_t a = boost::source(e, g), b = boost::target(e, g);
    if(a == b) t.self_loops = true;
    if(!seen.insert(std::make_pair((std::min)(a, b), (std::max)(a, b))).second) t.parallel_edges = true;
    parent[find(a)] = find(b);
  }
  for(std::size_t i = 0; i < t.vertices; ++i)
  {
    if(find(i) == i) ++t.components;
    const std::size_t d = boost::degree(i, g);
    if(d == 1) ++t.endpoints;
    if(d >= 3) ++t.junctions;
  }
  t.cycles = t.edges + t.components - t.vertices;
  return t;
}

inline std::ostream& operator<<(std::ostream& os, const Topology& t)
{
  return os << "V " << t.vertices << " E " << t.edges << " components " << t.components << " endpoints " << t.endpoints
            << " junctions " << t.junctions << " cycles " << t.cycles;
}

} // namespace test_support

#endif // PSS_TEST_SUPPORT_H
