// libFuzzer target: the bytes are a point file, read as skeletonize_point_set reads
// it (IO::read_point_set() of read_point_set.h: CGAL's Point_set_3 readers after a check of PLY
// and OFF headers; normals used when the file has them), then the whole pipeline runs and the
// outputs are written to memory. Invalid_input (Exceptions.h) is an expected answer, and so is
// a file that read_point_set() refuses (the program reports it as "cannot read"); a crash, a
// sanitizer report, any other exception, a hang or a skeleton that breaks its documented
// properties is a finding.
//
// Byte 0 chooses how the rest is read and run:
//   bits 0-1  format: 0 XYZ (or PWN), 1 OFF, 2 and 3 PLY (ASCII or binary, as its header says)
//   bit 2     ignore the normals of the file (--ignore-normals)
//   bit 3     Parallel_tag instead of Sequential_tag
//   bit 4     Parameters::paper_mode()
// Inputs of more than max_points points are skipped (read_point_set() already bounds the
// counts that a header announces by the size of the file).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/Hybrid_feature_point_skeletonization.h>
#include <CGAL/Point_set_skeletonization/IO/read_point_set.h>
#include <CGAL/Point_set_skeletonization/IO/write_skeleton.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <streambuf>
#include <string>
#include <vector>

namespace {

namespace PSS = CGAL::Point_set_skeletonization;
typedef CGAL::Epick K;
typedef CGAL::Point_set_3<K::Point_3, K::Vector_3> Point_set;

const std::size_t max_points = 3000;

// A finding that is no crash by itself: report it and abort, so that libFuzzer keeps the input.
void finding(const std::string& what)
{
  std::cerr << "fuzz_skeletonize finding: " << what << std::endl;
  std::abort();
}

struct Null_buffer : std::streambuf { int overflow(int c) override { return c; } };

template <class ConcurrencyTag>
void skeletonize(const Point_set& points, bool use_normals, const PSS::Parameters& options)
{
  CGAL::Hybrid_feature_point_skeletonization<Point_set, CGAL::Default, CGAL::Default, ConcurrencyTag> skeletonization(points);
  skeletonization.set_options(options);
  if(use_normals) skeletonization.set_input_normals(points.normal_map());
  PSS::Skeleton<K> skeleton;
  try
  {
    if(!skeletonization(skeleton)) finding("cancelled without a callback");
  }
  catch(const PSS::Invalid_input& e)
  {
    if(boost::num_vertices(skeleton) != 0) finding("Invalid_input with a non-empty skeleton");
    return;
  }

  // the documented properties of a skeleton
  const std::size_t n = points.size();
  if(boost::num_vertices(skeleton) == 0) finding("empty skeleton without an exception");
  std::vector<int> seen(n, 0);
  for(auto v : CGAL::make_range(boost::vertices(skeleton)))
  {
    const K::Point_3& p = skeleton[v].point;
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) finding("non-finite skeleton vertex");
    if(!std::isfinite(skeleton[v].radius) || !(skeleton[v].radius > 0)) finding("radius not finite and positive");
    const std::vector<std::size_t>& c = skeleton[v].correspondence;
    for(std::size_t k = 0; k < c.size(); ++k)
    {
      if(c[k] >= n) finding("correspondence index out of range");
      if(k > 0 && c[k] <= c[k - 1]) finding("correspondence not sorted and unique");
      ++seen[c[k]];
    }
  }
  for(int s : seen) if(s != 1) finding("an input point is not in exactly one correspondence");
  for(auto e : CGAL::make_range(boost::edges(skeleton)))
    if(boost::source(e, skeleton) == boost::target(e, skeleton)) finding("self-loop");

  std::ostringstream out;
  if(!PSS::IO::write_PLY(out, skeleton)) finding("write_PLY failed");
  if(!PSS::IO::write_polylines(out, skeleton)) finding("write_polylines failed");
  if(!PSS::IO::write_correspondence_PLY(out, points, points.point_map(), skeleton)) finding("write_correspondence_PLY failed");
  if(!PSS::IO::write_SVG(out, points, points.point_map(), skeleton, "fuzz")) finding("write_SVG failed");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size < 1) return 0;
  const unsigned mode = data[0];
  const int format = int(mode & 3u);
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);

  Point_set points;
  bool read_ok = false;
  {
    // CGAL's readers complain on std::cerr about every bad line: keep the fuzzer's output readable
    Null_buffer null;
    std::streambuf* saved = std::cerr.rdbuf(&null);
    std::istringstream in(text, std::ios::in | std::ios::binary);
    std::string error;
    read_ok = PSS::IO::read_point_set(in, format == 0 ? "xyz" : format == 1 ? "off" : "ply", points, error);
    std::cerr.rdbuf(saved);
  }
  if(!read_ok) return 0;  // the program reports it as "cannot read"
  if(points.has_garbage()) points.collect_garbage();
  if(points.empty() || points.size() > max_points) return 0;

  const bool paper = (mode & 16u) != 0;
  PSS::Parameters options = paper ? PSS::Parameters::paper_mode() : PSS::Parameters();
  options.min_points(20);  // the smallest allowed: small inputs reach every stage
  const bool use_normals = points.has_normal_map() && !(mode & 4u);
  if(mode & 8u) skeletonize<CGAL::Parallel_tag>(points, use_normals, options);
  else skeletonize<CGAL::Sequential_tag>(points, use_normals, options);
  return 0;
}
