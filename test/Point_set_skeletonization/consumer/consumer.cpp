// Skeletonizes a point cloud through the installed package, with CGAL named parameters, and
// checks that the version of the headers is the one CMake's package version file gave.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/extract_hybrid_feature_point_skeleton.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <vector>

typedef CGAL::Epick K;
namespace PSS = CGAL::Point_set_skeletonization;

int main(int argc, char** argv)
{
  if(std::strcmp(POINT_SET_SKELETONIZATION_VERSION_STRING, CMAKE_PACKAGE_VERSION) != 0)
  {
    std::cerr << "version.h says " << POINT_SET_SKELETONIZATION_VERSION_STRING << ", the CMake package "
              << CMAKE_PACKAGE_VERSION << std::endl;
    return EXIT_FAILURE;
  }
  if(argc != 2) { std::cerr << "usage: consumer points.xyz" << std::endl; return EXIT_FAILURE; }
  std::ifstream in(argv[1]);
  std::vector<K::Point_3> points;
  double x, y, z;
  while(in >> x >> y >> z) points.emplace_back(x, y, z);

  PSS::Skeleton<K> skeleton;
  PSS::Statistics statistics;
  const bool done = CGAL::extract_hybrid_feature_point_skeleton(points, skeleton,
    PSS::parameters::statistics(statistics, PSS::parameters::settings(PSS::Parameters().pruning_threshold(0.1)))
      .random_seed(1));
  std::cout << "version " << POINT_SET_SKELETONIZATION_VERSION_STRING << ": " << points.size() << " points, "
            << boost::num_vertices(skeleton) << " skeleton vertices, " << boost::num_edges(skeleton) << " edges" << std::endl;
  if(!done || boost::num_vertices(skeleton) < 2 || statistics.skeleton_vertices != boost::num_vertices(skeleton))
    return EXIT_FAILURE;
  return EXIT_SUCCESS;
}
