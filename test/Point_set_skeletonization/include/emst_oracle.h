// An independent Euclidean minimum spanning tree for the tests: Boost's Kruskal on the
// library's candidate edges (complete graph or Delaunay edges), to compare with the library's
// own Kruskal in guarded_minimum_spanning_forest().
#ifndef PSS_TEST_EMST_ORACLE_H
#define PSS_TEST_EMST_ORACLE_H

#include <CGAL/Point_set_skeletonization/internal/skeleton_graph_construction.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/kruskal_min_spanning_tree.hpp>

#include <cstddef>
#include <iterator>
#include <utility>
#include <vector>

namespace emst_oracle {

typedef std::vector<std::pair<std::size_t, std::size_t> > Tree;

// Kruskal on sorted candidate edges. The weight given to Boost is the rank in the sorted
// list, so that ties are broken by the index pair and not by the heap.
inline Tree kruskal_on_sorted_edges(std::size_t n,
                                    const std::vector<CGAL::Point_set_skeletonization::internal::Emst_edge>& sorted_edges)
{
  typedef boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                boost::property<boost::edge_weight_t, std::size_t>,
                                boost::no_property, boost::vecS> Graph;
  Tree tree;
  if(n < 2) return tree;
  Graph bg(n);
  for(std::size_t r = 0; r < sorted_edges.size(); ++r)
    boost::add_edge(sorted_edges[r].a, sorted_edges[r].b, r, bg);
  std::vector<boost::graph_traits<Graph>::edge_descriptor> out;
  boost::kruskal_minimum_spanning_tree(bg, std::back_inserter(out));
  for(const auto& e : out)
  {
    std::size_t a = boost::source(e, bg), b = boost::target(e, bg);
    if(b < a) std::swap(a, b);
    tree.emplace_back(a, b);
  }
  return tree;
}

// the Euclidean minimum spanning tree of `points`, as index pairs (a < b)
inline Tree euclidean_minimum_spanning_tree(
  const std::vector<CGAL::Point_set_skeletonization::internal::Vec3>& points,
  std::size_t complete_graph_limit = CGAL::Point_set_skeletonization::internal::emst_complete_graph_limit)
{
  std::vector<CGAL::Point_set_skeletonization::internal::Emst_edge> edges;
  CGAL::Point_set_skeletonization::internal::emst_candidate_edges(points, complete_graph_limit, edges);
  return kruskal_on_sorted_edges(points.size(), edges);
}

} // namespace emst_oracle

#endif // PSS_TEST_EMST_ORACLE_H
