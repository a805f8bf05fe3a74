// Points uniform by area on a triangle mesh, for the tests and the benchmarks.
#ifndef PSS_TEST_MESH_SAMPLING_H
#define PSS_TEST_MESH_SAMPLING_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace test_support {

typedef CGAL::Epick K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

// n points uniform by area on the faces of a mesh (fan-triangulated), with a fixed seed.
inline std::vector<K::Point_3> sample_mesh(const Mesh& mesh, std::size_t n, unsigned seed = 7)
{
  std::vector<std::array<K::Point_3, 3> > triangles;
  std::vector<double> cumulative;
  double total = 0;
  for(auto f : faces(mesh))
  {
    std::vector<K::Point_3> v;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, mesh), mesh)) v.push_back(mesh.point(target(h, mesh)));
    for(std::size_t i = 1; i + 1 < v.size(); ++i)
    {
      triangles.push_back({v[0], v[i], v[i + 1]});
      total += std::sqrt(CGAL::to_double(CGAL::squared_area(v[0], v[i], v[i + 1])));
      cumulative.push_back(total);
    }
  }
  CGAL::Random rng(seed);
  std::vector<K::Point_3> points;
  points.reserve(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    const double u = rng.get_double(0, total);
    const std::size_t t = std::size_t(std::lower_bound(cumulative.begin(), cumulative.end(), u) - cumulative.begin());
    double a = rng.get_double(0, 1), b = rng.get_double(0, 1);
    if(a + b > 1) { a = 1 - a; b = 1 - b; }
    const auto& tr = triangles[(std::min)(t, triangles.size() - 1)];
    points.push_back(tr[0] + a * (tr[1] - tr[0]) + b * (tr[2] - tr[0]));
  }
  return points;
}

} // namespace test_support

#endif // PSS_TEST_MESH_SAMPLING_H
