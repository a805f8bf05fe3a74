// libFuzzer target (issue #8): the bytes are a point file, read as skeletonize_point_set reads
// it (CGAL's Point_set_3 readers, normals used when the file has them), then the whole pipeline
// runs and the outputs are written to memory. Invalid_input (Exceptions.h) is an expected
// answer, and so is a reader's exception (the program reports it as "cannot read"); a crash,
// a sanitizer report, any other exception, a hang or a skeleton that breaks its documented
// properties is a finding.
//
// Byte 0 chooses how the rest is read and run:
//   bits 0-1  format: 0 XYZ (or PWN), 1 OFF, 2 and 3 PLY (ASCII or binary, as its header says)
//   bit 2     ignore the normals of the file (--ignore-normals)
//   bit 3     Parallel_tag instead of Sequential_tag
//   bit 4     Parameters::paper_mode()
// Inputs of more than max_points points are skipped, and so are PLY and OFF headers that
// announce more (CGAL's readers reserve the announced count before reading), and PLY headers
// that crash CGAL 5.5's PLY reader: a property before the first element, or x, y, z (nx, ny,
// nz) of different types.
//
// Known library bugs, reported in issue #8 with the files of reproducers/, are kept from
// stopping the fuzzer until they are fixed (CMake option PSS_FUZZ_KNOWN_BUG_WORKAROUNDS, ON by
// default; then remove the workaround and move the file to corpus/):
//   1. internal::Neighbor_search on an empty vector (relevant_points.h, the on-ray features:
//      always empty in paper mode) binds a reference to null (CGAL::make_property_map takes
//      &v[0]) and fails CGAL_assertion(!pts.empty()) of Kd_tree::build when assertions are on:
//      Paper mode (bit 4) is off until it is fixed; in the default mode it happens when no
//      feature point finds a relevant point on its ray (rare): -fno-sanitize=null and
//      CGAL_NO_ASSERTIONS (CMakeLists.txt) keep it from stopping the fuzzer where the compiler
//      drops the null read of Kd_tree::build.
//   2. Coordinates whose range overflows a double (e.g. -1e308 and 1e308) make the duplicate
//      merging key a NaN converted to an integer: such inputs are skipped below.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/Hybrid_feature_point_skeletonization.h>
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
const unsigned long long max_announced = 100000;

// A finding that is no crash by itself: report it and abort, so that libFuzzer keeps the input.
void finding(const std::string& what)
{
  std::cerr << "fuzz_skeletonize finding: " << what << std::endl;
  std::abort();
}

// The largest count announced by an "element NAME COUNT" line of a PLY header, or by the
// first line of numbers of an OFF header; ~0 for a header that this harness does not pass on.
unsigned long long announced_count(const std::string& text, int format)
{
  std::istringstream in(text);
  std::string line;
  unsigned long long largest = 0;
  if(format >= 2)
  {
    bool element_seen = false, in_vertex = false;
    std::string type_of[6];  // x y z nx ny nz in the vertex element
    const char* const names[6] = {"x", "y", "z", "nx", "ny", "nz"};
    while(std::getline(in, line))
    {
      std::istringstream words(line);
      std::string keyword, name, count;
      words >> keyword;
      if(keyword == "end_header") break;
      // CGAL 5.5's PLY_reader::init() calls m_elements.back() on an empty vector for a
      // property before the first element (a crash of the program too: see the report of
      // issue #8 and reproducers/cgal_ply_property_before_element): not ours to fuzz
      if(keyword == "property" && !element_seen) return ~0ull;
      // CGAL 5.5's Point_set_3 PLY filler reads x, y, z (and nx, ny, nz) with the type of x
      // (nx): another type for y or z is a null dynamic_cast, then a null read (a crash of
      // the program too; reproducers/cgal_ply_mixed_coordinate_types): not ours to fuzz
      if(keyword == "property" && in_vertex && words >> name >> count)
        for(int k = 0; k < 6; ++k)
          if(count == names[k]) type_of[k] = name;
      if(keyword == "element" && words >> name >> count)
      {
        element_seen = true;
        in_vertex = name == "vertex" || name == "vertices";
        // anything that is not a plain small number is refused here
        if(count.size() > 9 || count.find_first_not_of("0123456789") != std::string::npos) return ~0ull;
        largest = (std::max)(largest, std::stoull(count));
      }
    }
    for(int k = 0; k < 6; k += 3)
      if(type_of[k + 1] != type_of[k] || type_of[k + 2] != type_of[k]) return ~0ull;
    return largest;
  }
  // OFF: the counts follow the (optional) OFF/NOFF/COFF... keyword, after comments
  std::string word;
  int numbers = 0;
  while(in >> word && numbers < 3)
  {
    if(word[0] == '#') { std::getline(in, line); continue; }
    if(word.find_first_not_of("0123456789+-") != std::string::npos) { if(numbers == 0) continue; break; }
    if(word.size() > 9) return ~0ull;
    largest = (std::max)(largest, (unsigned long long)std::llabs(std::atoll(word.c_str())));
    ++numbers;
  }
  return largest;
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
  if(format != 0 && announced_count(text, format) > max_announced) return 0;

  Point_set points;
  bool read_ok = false;
  {
    // CGAL's readers complain on std::cerr about every bad line: keep the fuzzer's output readable
    Null_buffer null;
    std::streambuf* saved = std::cerr.rdbuf(&null);
    std::istringstream in(text, std::ios::in | std::ios::binary);
    try
    {
      if(format == 0) read_ok = CGAL::IO::read_XYZ(in, points);
      else if(format == 1) read_ok = CGAL::IO::read_OFF(in, points);
      else read_ok = CGAL::IO::read_PLY(in, points);
    }
    catch(const std::exception&) { read_ok = false; }  // the program reports these as "cannot read"
    std::cerr.rdbuf(saved);
  }
  if(!read_ok) return 0;
  if(points.has_garbage()) points.collect_garbage();
  if(points.empty() || points.size() > max_points) return 0;
#ifndef PSS_FUZZ_NO_KNOWN_BUG_WORKAROUNDS
  {
    // known bug 2: a coordinate range that overflows
    double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    bool first = true;
    for(const auto& i : points)
    {
      const K::Point_3& p = points.point(i);
      for(int a = 0; a < 3; ++a)
      {
        if(!std::isfinite(p[a])) continue;  // rejected by the library as non-finite
        lo[a] = first ? p[a] : (std::min)(lo[a], p[a]);
        hi[a] = first ? p[a] : (std::max)(hi[a], p[a]);
      }
      first = false;
    }
    for(int a = 0; a < 3; ++a) if(!std::isfinite(hi[a] - lo[a])) return 0;
  }
#endif

#ifndef PSS_FUZZ_NO_KNOWN_BUG_WORKAROUNDS
  const bool paper = false;  // known bug 1: paper mode always builds the empty Neighbor_search
#else
  const bool paper = (mode & 16u) != 0;
#endif
  PSS::Parameters options = paper ? PSS::Parameters::paper_mode() : PSS::Parameters();
  options.min_points(20);  // the smallest allowed: small inputs reach every stage
  const bool use_normals = points.has_normal_map() && !(mode & 4u);
  if(mode & 8u) skeletonize<CGAL::Parallel_tag>(points, use_normals, options);
  else skeletonize<CGAL::Sequential_tag>(points, use_normals, options);
  return 0;
}
