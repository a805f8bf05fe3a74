// Performance benchmark of Point_set_skeletonization.
//
// For point clouds sampled uniformly by area from closed meshes (man.off and elephant.off by
// default) at several sizes, runs the whole pipeline once with CGAL::Sequential_tag and once
// with CGAL::Parallel_tag (when TBB is linked), and CGAL's Mean_curvature_flow_skeletonization
// on the mesh itself, each configuration in its own child process (this program re-executed
// with an internal flag) so that the peak resident memory (VmHWM) is that of one run.
// It prints per-stage wall times (Statistics::stage_seconds), total wall and CPU time, counts
// and peak memory, checks that both concurrency tags give the same skeleton, and optionally
// writes a Markdown report (--markdown) and a log-log SVG plot of time against points (--plot).
//
// Run with --help for the options; README.md in this folder explains what is measured.

// Our header first: boost::disjoint_sets (used by the skeleton graph) fails to compile when
// boost/graph/reverse_graph.hpp (pulled in by Mean_curvature_flow_skeletonization.h) comes first.
#include <CGAL/Hybrid_feature_point_skeletonization.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Random.h>
#include <CGAL/Real_timer.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Mean_curvature_flow_skeletonization.h>
#include <CGAL/Point_set_skeletonization/Exceptions.h>
#include <CGAL/tags.h>
#include <CGAL/version.h>

#include <boost/graph/adjacency_list.hpp>

#include <algorithm>
#include <random>
#include <array>
#include <atomic>
#include <chrono>
#include <thread>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <exception>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <signal.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "mesh_sampling.h"
#include "ground_truth_shapes.h"

#ifndef PSS_SOURCE_DIR
#define PSS_SOURCE_DIR "."
#endif

namespace {

typedef CGAL::Epick K;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;

const char* const child_flag = "--internal-child-run";

// The stages that loop over the input points or the feature points (the loops of
// jet fitting, PCA, feature extremes, relevant-point search, correspondence); their summed
// time gives the parallel speedup "on the per-point stages".
const std::set<std::string> per_point_stages = {"input", "normals", "features", "normal optimization",
                                                "relevant points", "correspondence"};
// The stages that wrap reused CGAL code: PCA normals + MST orientation ("normals") and jet
// fitting ("features", which also holds our cheap extremum search). With the parallel tag
// most jet fits run during "normals", alongside the MST.
const std::set<std::string> cgal_stages = {"normals", "features"};

// ---------------------------------------------------------------------------------------------
// small helpers

std::string trim(const std::string& s)
{
  const std::size_t b = s.find_first_not_of(" \t\r\n");
  if(b == std::string::npos) return std::string();
  const std::size_t e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

bool file_exists(const std::string& path)
{
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

std::string base_name(const std::string& path)
{
  const std::size_t s = path.find_last_of('/');
  return s == std::string::npos ? path : path.substr(s + 1);
}

std::string dir_name(const std::string& path)
{
  const std::size_t s = path.find_last_of('/');
  return s == std::string::npos ? std::string(".") : (s == 0 ? std::string("/") : path.substr(0, s));
}

std::string absolute_path(const std::string& path)
{
  char* r = ::realpath(path.c_str(), nullptr);
  if(r == nullptr) return path;
  std::string result(r);
  std::free(r);
  return result;
}

// "10k" -> 10000, "1M" -> 1000000, "320000" -> 320000
bool parse_size(const std::string& text, std::size_t& n)
{
  const std::string s = trim(text);
  if(s.empty()) return false;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  double factor = 1;
  const std::string suffix(end);
  if(suffix == "k" || suffix == "K") factor = 1e3;
  else if(suffix == "m" || suffix == "M") factor = 1e6;
  else if(!suffix.empty()) return false;
  if(!(v > 0)) return false;
  n = std::size_t(std::llround(v * factor));
  return n > 0;
}

std::vector<std::string> split(const std::string& s, char c)
{
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while(std::getline(ss, item, c))
    if(!trim(item).empty()) out.push_back(trim(item));
  return out;
}

std::string size_label(std::size_t n)
{
  std::ostringstream s;
  if(n >= 1000000 && n % 1000000 == 0) s << n / 1000000 << "M";
  else if(n >= 1000 && n % 1000 == 0) s << n / 1000 << "k";
  else s << n;
  return s.str();
}

std::string fixed(double v, int digits)
{
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

// seconds with a precision that suits their magnitude
std::string seconds(double v)
{
  if(!(v >= 0)) return "-";
  if(v < 0.1) return fixed(v, 3);
  if(v < 100) return fixed(v, 2);
  return fixed(v, 0);
}

// VmHWM or VmRSS of this process, in kB (0 if unknown)
long status_kb(const char* key)
{
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::string k(key);
  while(std::getline(in, line))
    if(line.compare(0, k.size(), k) == 0 && line.size() > k.size() && line[k.size()] == ':')
      return std::atol(line.c_str() + k.size() + 1);
  return 0;
}

std::string read_first_line_with(const char* file, const std::string& key)
{
  std::ifstream in(file);
  std::string line;
  while(std::getline(in, line))
    if(line.compare(0, key.size(), key) == 0)
    {
      const std::size_t c = line.find(':');
      return c == std::string::npos ? trim(line) : trim(line.substr(c + 1));
    }
  return std::string();
}

std::string cpu_model() { const std::string m = read_first_line_with("/proc/cpuinfo", "model name"); return m.empty() ? "unknown" : m; }

std::string load_average()
{
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

// How many cores this process really gets: every core spins for `seconds`, and the CPU time
// of the process is divided by the wall time. On a shared machine this is below nproc.
double available_cores(double seconds = 0.5)
{
  const unsigned n = (std::max)(1u, std::thread::hardware_concurrency());
  std::atomic<bool> stop{false};
  std::vector<double> sink(n, 0.);
  CGAL::Real_timer wall;
  const std::clock_t cpu0 = std::clock();
  wall.start();
  std::vector<std::thread> threads;
  for(unsigned t = 0; t < n; ++t)
    threads.emplace_back([&stop, &sink, t]() {
      double x = 0;
      while(!stop.load(std::memory_order_relaxed))
        for(int j = 1; j < 100000; ++j) x += std::sqrt(double(j));
      sink[t] = x;
    });
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  stop = true;
  for(std::thread& t : threads) t.join();
  wall.stop();
  return double(std::clock() - cpu0) / CLOCKS_PER_SEC / wall.time();
}

std::string now_string()
{
  const std::time_t t = std::time(nullptr);
  char buffer[64];
  std::strftime(buffer, sizeof(buffer), "%Y-%m-%d %H:%M %Z", std::localtime(&t));
  return buffer;
}

// ---------------------------------------------------------------------------------------------
// input: a closed triangle mesh, sampled uniformly by area (test_support::sample_mesh), or the
// model `synthetic_tree`: the thin tree of the quality suite, a trunk and four levels of
// branches sampled directly (Ground_truth::sample_surface)

const std::string synthetic_tree = "thin-tree";

bool read_mesh(const std::string& path, Mesh& mesh)
{
  return CGAL::IO::read_polygon_mesh(path, mesh) && !mesh.is_empty();
}

// ---------------------------------------------------------------------------------------------
// the child: one configuration, results on stdout as "key value" lines

template <class ConcurrencyTag>
int run_ours(const std::vector<Point_3>& points, std::size_t orientation_step)
{
  typedef CGAL::Hybrid_feature_point_skeletonization<std::vector<Point_3>, K, CGAL::Default, ConcurrencyTag> Skeletonization;
  typename Skeletonization::Skeleton skeleton;
  Skeletonization skeletonization(points);
  skeletonization.set_options(CGAL::Point_set_skeletonization::Parameters().orientation_step(orientation_step));

  std::cout << "base_kb " << status_kb("VmRSS") << "\n";
  CGAL::Real_timer wall;
  const std::clock_t cpu0 = std::clock();
  wall.start();
  bool done = false;
  try
  {
    done = skeletonization(skeleton);
  }
  catch(const std::exception& e)
  {
    std::cout << "error " << e.what() << "\n";
    return EXIT_FAILURE;
  }
  wall.stop();
  const double cpu = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
  if(!done) { std::cout << "error cancelled\n"; return EXIT_FAILURE; }

  const auto& stats = skeletonization.statistics();
  std::cout << std::setprecision(17);
  for(const auto& s : stats.stage_seconds) std::cout << "stage " << s.second << " " << s.first << "\n";
  std::cout << "wall " << wall.time() << "\n"
            << "cpu " << cpu << "\n"
            << "feature_points " << stats.feature_points << "\n"
            << "centroids " << stats.centroids << "\n"
            << "skeletal_points " << stats.skeletal_points << "\n"
            << "vertices " << boost::num_vertices(skeleton) << "\n"
            << "edges " << boost::num_edges(skeleton) << "\n"
            << "cg_iterations " << stats.solver_iterations << "\n"
            << "outliers " << stats.outliers << "\n"
            << "points_smoothed " << stats.points_smoothed << "\n"
            << "peak_kb " << status_kb("VmHWM") << "\n";
  for(auto v : CGAL::make_range(boost::vertices(skeleton)))
  {
    const Point_3& p = skeleton[v].point;
    std::cout << "vertex " << std::hexfloat << p.x() << " " << p.y() << " " << p.z() << std::defaultfloat << "\n";
  }
  std::cout << "ok 1\n";
  return EXIT_SUCCESS;
}

int run_mcf(Mesh& mesh)
{
  typedef CGAL::Mean_curvature_flow_skeletonization<Mesh> Mcf;
  if(!CGAL::is_triangle_mesh(mesh) || !CGAL::is_closed(mesh))
  {
    std::cout << "error MCF needs a closed triangle mesh\n";
    return EXIT_FAILURE;
  }
  std::cout << "base_kb " << status_kb("VmRSS") << "\n";
  Mcf::Skeleton skeleton;
  CGAL::Real_timer wall;
  const std::clock_t cpu0 = std::clock();
  wall.start();
  try
  {
    Mcf mcs(mesh);
    mcs(skeleton);
  }
  catch(const std::exception& e)
  {
    std::cout << "error " << e.what() << "\n";
    return EXIT_FAILURE;
  }
  wall.stop();
  const double cpu = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
  std::cout << std::setprecision(17) << "wall " << wall.time() << "\n"
            << "cpu " << cpu << "\n"
            << "vertices " << boost::num_vertices(skeleton) << "\n"
            << "edges " << boost::num_edges(skeleton) << "\n"
            << "peak_kb " << status_kb("VmHWM") << "\n"
            << "ok 1\n";
  return EXIT_SUCCESS;
}

// argv: self --internal-child-run <mesh> <points> <seq|par|mcf> <seed> <timeout>
// `points` with Gaussian noise of standard deviation `fraction` times the box diagonal, each
// coordinate drawn with sigma / sqrt(3) (fixed seed)
std::vector<Point_3> with_noise(const std::vector<Point_3>& points, double fraction, unsigned seed)
{
  const CGAL::Bbox_3 box = CGAL::bbox_3(points.begin(), points.end());
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  std::mt19937 rng(seed + 1);
  std::normal_distribution<double> normal(0., fraction * diagonal / std::sqrt(3.));
  std::vector<Point_3> out;
  out.reserve(points.size());
  for(const Point_3& p : points)
  {
    const double dx = normal(rng), dy = normal(rng), dz = normal(rng);
    out.emplace_back(p.x() + dx, p.y() + dy, p.z() + dz);
  }
  return out;
}

int child_main(int argc, char** argv)
{
  if(argc < 9) { std::cout << "error bad child arguments\n"; return EXIT_FAILURE; }
  const std::string path = argv[2];
  std::size_t n = 0;
  parse_size(argv[3], n);
  const std::string method = argv[4];
  const unsigned seed = unsigned(std::atoi(argv[5]));
  const unsigned timeout = unsigned(std::atoi(argv[6]));
  const std::size_t orientation_step = std::size_t((std::max)(1, std::atoi(argv[7])));
  const double noise = std::atof(argv[8]);
  if(timeout > 0) ::alarm(timeout);  // SIGALRM ends a run that takes too long

  std::vector<Point_3> points;
  if(path == synthetic_tree)
  {
    if(method == "mcf") { std::cout << "error no mesh (a synthetic point sample)\n"; return EXIT_FAILURE; }
    points = Ground_truth::sample_surface(Ground_truth::thin_tree<K>(), n, seed).points;
  }
  else
  {
    Mesh mesh;
    if(!read_mesh(path, mesh)) { std::cout << "error cannot read " << path << "\n"; return EXIT_FAILURE; }
    if(method == "mcf") return run_mcf(mesh);
    points = test_support::sample_mesh(mesh, n, seed);
  }
  if(noise > 0) points = with_noise(points, noise, seed);
  if(method == "seq") return run_ours<CGAL::Sequential_tag>(points, orientation_step);
#ifdef CGAL_LINKED_WITH_TBB
  if(method == "par") return run_ours<CGAL::Parallel_tag>(points, orientation_step);
#endif
  std::cout << "error unknown or unavailable method " << method << "\n";
  return EXIT_FAILURE;
}

// ---------------------------------------------------------------------------------------------
// the parent: runs the children and reports

struct Run
{
  std::string model;        // file name without extension
  std::size_t points = 0;   // 0 for MCF (it runs on the mesh)
  std::string method;       // seq, par or mcf
  bool ok = false;
  std::string error;
  std::vector<std::pair<std::string, double> > stages;
  double wall = -1, cpu = -1;
  std::size_t feature_points = 0, centroids = 0, skeletal_points = 0, vertices = 0, edges = 0, cg_iterations = 0;
  std::size_t outliers = 0;
  bool points_smoothed = false;
  long peak_kb = 0, base_kb = 0;
  std::vector<std::array<double, 3> > positions;

  double stage(const std::string& name) const
  {
    double t = 0;
    for(const auto& s : stages) if(s.first == name) t += s.second;
    return t;
  }
  double sum_of(const std::set<std::string>& names) const
  {
    double t = 0;
    for(const auto& s : stages) if(names.count(s.first)) t += s.second;
    return t;
  }
  std::string dominant() const
  {
    std::string best;
    double t = -1;
    for(const auto& s : stages) if(s.second > t) { t = s.second; best = s.first; }
    return best;
  }
};

std::string self_path()
{
  char buffer[4096];
  const ssize_t len = ::readlink("/proc/self/exe", buffer, sizeof(buffer) - 1);
  if(len <= 0) return std::string();
  buffer[len] = 0;
  return buffer;
}

Run parse_child_output(const std::string& text)
{
  Run r;
  std::istringstream in(text);
  std::string line;
  while(std::getline(in, line))
  {
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if(key == "ok") r.ok = true;
    else if(key == "error") { std::getline(ls, r.error); r.error = trim(r.error); }
    else if(key == "stage") { double t; ls >> t; std::string name; std::getline(ls, name); r.stages.emplace_back(trim(name), t); }
    else if(key == "wall") ls >> r.wall;
    else if(key == "cpu") ls >> r.cpu;
    else if(key == "feature_points") ls >> r.feature_points;
    else if(key == "centroids") ls >> r.centroids;
    else if(key == "skeletal_points") ls >> r.skeletal_points;
    else if(key == "vertices") ls >> r.vertices;
    else if(key == "edges") ls >> r.edges;
    else if(key == "cg_iterations") ls >> r.cg_iterations;
    else if(key == "outliers") ls >> r.outliers;
    else if(key == "points_smoothed") ls >> r.points_smoothed;
    else if(key == "peak_kb") ls >> r.peak_kb;
    else if(key == "base_kb") ls >> r.base_kb;
    else if(key == "vertex")
    {
      std::array<double, 3> p;
      std::string x, y, z;
      ls >> x >> y >> z;
      p[0] = std::strtod(x.c_str(), nullptr);
      p[1] = std::strtod(y.c_str(), nullptr);
      p[2] = std::strtod(z.c_str(), nullptr);
      r.positions.push_back(p);
    }
  }
  return r;
}

Run spawn(const std::string& self, const std::string& mesh_path, std::size_t n, const std::string& method,
          unsigned seed, unsigned timeout, std::size_t orientation_step, double noise)
{
  Run failed;
  char name[] = "/tmp/bench_performance_XXXXXX";
  const int fd = ::mkstemp(name);
  if(fd < 0) { failed.error = std::string("mkstemp: ") + std::strerror(errno); return failed; }
  const std::string size = std::to_string(n), seed_s = std::to_string(seed), timeout_s = std::to_string(timeout),
                    step_s = std::to_string(orientation_step), noise_s = std::to_string(noise);
  std::vector<const char*> args = {self.c_str(), child_flag, mesh_path.c_str(), size.c_str(), method.c_str(),
                                   seed_s.c_str(), timeout_s.c_str(), step_s.c_str(), noise_s.c_str(), nullptr};
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = ::fork();
  if(pid < 0) { ::close(fd); ::unlink(name); failed.error = "fork failed"; return failed; }
  if(pid == 0)
  {
    ::dup2(fd, 1);
    ::close(fd);
    ::execv(self.c_str(), const_cast<char* const*>(args.data()));
    _exit(127);
  }
  ::close(fd);
  int status = 0;
  while(::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
  std::ifstream in(name);
  std::stringstream text;
  text << in.rdbuf();
  ::unlink(name);
  Run r = parse_child_output(text.str());
  if(WIFSIGNALED(status))
  {
    r.ok = false;
    r.error = WTERMSIG(status) == SIGALRM ? "timeout (" + timeout_s + " s)" : std::string("killed by signal ") + std::to_string(WTERMSIG(status));
  }
  else if(!r.ok && r.error.empty())
    r.error = "exit status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  return r;
}

bool same_skeleton(const Run& a, const Run& b)
{
  return a.ok && b.ok && a.vertices == b.vertices && a.positions == b.positions;
}

struct Options
{
  std::string data_dir;
  std::vector<std::string> models = {"man", "elephant"};
  std::vector<std::size_t> sizes = {10000, 20000, 80000, 320000, 1000000};
  std::string markdown, plot;
  unsigned repeat = 1, seed = 7, timeout = 900;
  std::size_t orientation_step = 1;  // Parameters::orientation_step()
  double noise = 0;                  // Gaussian noise added to the samples, relative to the box diagonal
  std::vector<std::size_t> noisy_sizes;  // sizes with an extra run on noisy samples
  double noisy_level = 0.01;             // the noise of those runs, relative to the box diagonal
  bool parallel = true, mcf = true;
  std::string command;
  double cores_before = 0, cores_after = 0;  // available_cores() at the start and at the end
  bool complete = false;                      // all runs done (the report is rewritten after each run)
};

void usage(const char* self)
{
  std::cout <<
    "usage: " << self << " [DATA_DIR] [options]\n"
    "  DATA_DIR            folder of the models (default: <repo>/test/Point_set_skeletonization/data)\n"
    "  --models a,b        model names or .off files, or thin-tree (the quality suite's synthetic tree)\n"
    "                      (default: man,elephant)\n"
    "  --sizes 10k,20k     numbers of points (default: 10k,20k,80k,320k,1M)\n"
    "  --quick             same as --sizes 10k,20k\n"
    "  --repeat N          run each configuration N times, keep the fastest (default 1)\n"
    "  --seed S            sampling seed (default 7)\n"
    "  --timeout SEC       per-run limit; larger sizes of that method are skipped after it (default 900)\n"
    "  --no-parallel       sequential runs only\n"
    "  --no-mcf            do not run Mean_curvature_flow_skeletonization\n"
    "  --orientation-step S  Parameters::orientation_step() of our runs (default 1)\n"
    "  --noise F           Gaussian noise of F x the box diagonal added to the samples (default 0)\n"
    "  --noisy-sizes 80k   at these sizes, one more run (parallel unless --no-parallel) on samples with\n"
    "                      Gaussian noise of --noisy-level x the box diagonal instead of --noise (default: none)\n"
    "  --noisy-level F     the noise of those runs (default 0.01)\n"
    "  --markdown FILE     write the report as Markdown\n"
    "  --plot FILE.svg     write a log-log plot of time against points\n";
}

// ---------------------------------------------------------------------------------------------
// reporting

struct Results
{
  std::vector<Run> runs;
  const Run* find(const std::string& model, std::size_t n, const std::string& method) const
  {
    for(const Run& r : runs) if(r.model == model && r.points == n && r.method == method) return &r;
    return nullptr;
  }
};

std::vector<std::string> stage_names(const Results& results)
{
  std::vector<std::string> names;
  for(const Run& r : results.runs)
    for(const auto& s : r.stages)
      if(std::find(names.begin(), names.end(), s.first) == names.end()) names.push_back(s.first);
  return names;
}

std::string mb(long kb) { return kb > 0 ? fixed(double(kb) / 1024., 0) : "-"; }

std::string status_cell(const Run* r)
{
  if(r == nullptr) return "-";
  if(!r->ok) return "failed: " + r->error;
  return seconds(r->wall);
}

// the title, the machine and the build, and the command
void write_report_header(std::ostream& out, const Options& options)
{
  out << "# Performance of Point_set_skeletonization\n\n"
      << "Generated by `bench_performance` (benchmark/Point_set_skeletonization) on " << now_string() << ".\n"
      << "Every configuration ran in its own process; times are wall-clock seconds unless marked CPU; "
      << "\"peak MB\" is that process's VmHWM (it includes the mesh and the sampled points).\n\n";

  out << "## Machine and build\n\n"
      << "- CPU: " << cpu_model() << ", `nproc` = " << ::sysconf(_SC_NPROCESSORS_ONLN) << "\n"
      << "- load average when the report was written: " << load_average() << "\n"
      << "- cores really available (" << ::sysconf(_SC_NPROCESSORS_ONLN) << " threads spinning, process CPU time / wall time): "
      << fixed(options.cores_before, 2) << " at the start, "
      << (options.complete ? fixed(options.cores_after, 2) : std::string("-")) << " at the end"
      << (options.cores_before < 0.8 * double(::sysconf(_SC_NPROCESSORS_ONLN)) || (options.complete && options.cores_after < 0.8 * double(::sysconf(_SC_NPROCESSORS_ONLN)))
            ? ". **The machine was shared: other jobs took cores, so parallel speedups (and, less so, all times) are understated.** The CPU/wall column of the parallel runs shows how many cores each run got."
            : "")
      << "\n"
      << "- CGAL " << CGAL_STR(CGAL_VERSION) << ", compiler " << __VERSION__
#ifdef NDEBUG
      << ", NDEBUG"
#else
      << ", assertions ON (not a Release build)"
#endif
#ifdef CGAL_LINKED_WITH_TBB
      << ", TBB linked (Parallel_tag uses all cores)\n"
#else
      << ", no TBB (sequential only)\n"
#endif
      << "- runs per configuration: " << options.repeat << " (fastest kept), sampling seed " << options.seed << "\n"
      << "- parameters: defaults" << (options.orientation_step != 1 ? ", orientation_step(" + std::to_string(options.orientation_step) + ")" : std::string())
      << (options.noise > 0 ? "; Gaussian noise of " + std::to_string(options.noise) + " x the box diagonal added to the samples" : std::string()) << "\n\n";

  out << "## Command\n\n```\n" << options.command << "\n```\n\n";
  if(!options.complete) out << "**Partial report: the run is still going on, or was interrupted.**\n\n";
}

// one row per model and size: the two tags side by side
void write_summary(std::ostream& out, const Options& options, const Results& results)
{
  out << "## Summary\n\n"
      << "| model | points | seq wall | par wall | speedup | per-point stages speedup | CGAL stages (seq) | our stages (seq) | MCF on mesh | peak MB seq / par | seq = par | dominant stage (seq) | dominant stage (par) |\n"
      << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---|---|\n";
  for(const std::string& model : options.models)
  {
    const Run* mcf = results.find(model, 0, "mcf");
    for(std::size_t n : options.sizes)
    {
      const Run* s = results.find(model, n, "seq");
      const Run* p = results.find(model, n, "par");
      if(s == nullptr && p == nullptr) continue;
      const bool sok = s && s->ok, pok = p && p->ok;
      out << "| " << model << " | " << size_label(n) << " | " << status_cell(s) << " | " << status_cell(p) << " | "
          << (sok && pok ? fixed(s->wall / p->wall, 2) + "x" : "-") << " | "
          << (sok && pok ? fixed(s->sum_of(per_point_stages) / p->sum_of(per_point_stages), 2) + "x" : "-") << " | "
          << (sok ? seconds(s->sum_of(cgal_stages)) : "-") << " | "
          << (sok ? seconds(s->wall - s->sum_of(cgal_stages)) : "-") << " | "
          << (mcf && mcf->ok ? seconds(mcf->wall) : "-") << " | "
          << (sok ? mb(s->peak_kb) : "-") << " / " << (pok ? mb(p->peak_kb) : "-") << " | "
          << (sok && pok ? (same_skeleton(*s, *p) ? "identical" : "**DIFFERENT**") : "-") << " | "
          << (sok ? s->dominant() + " (" + fixed(100 * s->stage(s->dominant()) / s->wall, 0) + "%)" : "-") << " | "
          << (pok ? p->dominant() + " (" + fixed(100 * p->stage(p->dominant()) / p->wall, 0) + "%)" : "-") << " |\n";
    }
  }
  out << "\n\"CGAL stages\" are the stages `normals` (PCA + MST orientation) and `features` (jet fitting, "
      << "plus our extremum search); \"our stages\" is the rest of the wall time. With the parallel tag, "
      << "the jet fits run alongside CGAL's sequential MST and count in `normals`; `features` then only "
      << "refits the patches that lose a neighbour (another sheet, or no oriented normal), so compare `normals` + `features`. "
      << "\"per-point stages\" are " ;
  {
    bool first = true;
    for(const std::string& s : per_point_stages) { out << (first ? "" : ", ") << "`" << s << "`"; first = false; }
  }
  out << ". MCF ran once per model on the mesh itself (same time in every row).\n\n";
}

void write_stage_table(std::ostream& out, const Options& options, const Results& results, const std::vector<std::string>& stages)
{
  out << "## Stages (wall seconds)\n\n| model | points | tag |";
  for(const std::string& s : stages) out << " " << s << " |";
  out << " total wall | CPU | CPU/wall | CG iterations | feature points | centroids | skeletal points | skeleton vertices | peak MB |\n|---|---:|---|";
  for(std::size_t i = 0; i < stages.size(); ++i) out << "---:|";
  out << "---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for(const std::string& model : options.models)
    for(std::size_t n : options.sizes)
      for(const char* method : {"seq", "par"})
      {
        const Run* r = results.find(model, n, method);
        if(r == nullptr) continue;
        out << "| " << model << " | " << size_label(n) << " | " << method << " |";
        if(!r->ok)
        {
          for(std::size_t i = 0; i < stages.size(); ++i) out << " |";
          out << " failed: " << r->error << " | | | | | | | | |\n";
          continue;
        }
        for(const std::string& s : stages) out << " " << seconds(r->stage(s)) << " |";
        out << " **" << seconds(r->wall) << "** | " << seconds(r->cpu) << " | " << fixed(r->cpu / r->wall, 2) << " | "
            << r->cg_iterations << " | " << r->feature_points << " | " << r->centroids << " | " << r->skeletal_points << " | " << r->vertices << " | "
            << mb(r->peak_kb) << " |\n";
      }
  out << "\n";
}

// the runs on noisy samples beside the clean run of the same size and tag
void write_noisy_table(std::ostream& out, const Options& options, const Results& results)
{
  if(options.noisy_sizes.empty()) return;
  const std::string tag = options.parallel ? "par" : "seq";
  out << "## Noisy input\n\n"
      << "The same samples with Gaussian noise of " << fixed(options.noisy_level, 4) << " x the box diagonal (" << tag
      << " tag). The `input` stage measures the noise and, when it calls for it, smooths the internal copy of the "
      << "points (CGAL's `jet_smooth_point_set()`): that is the cost in the `input` columns. The clean run is the "
      << tag << " run of the same size above.\n\n"
      << "| model | points | clean wall | noisy wall | noisy / clean | clean `input` | noisy `input` | smoothed | outliers | skeleton vertices clean / noisy |\n"
      << "|---|---:|---:|---:|---:|---:|---:|---|---:|---:|\n";
  for(const std::string& model : options.models)
    for(std::size_t n : options.noisy_sizes)
    {
      const Run* noisy = results.find(model, n, tag + " noisy");
      if(noisy == nullptr) continue;
      const Run* clean = results.find(model, n, tag);
      const bool cok = clean && clean->ok;
      out << "| " << model << " | " << size_label(n) << " | " << status_cell(clean) << " | " << status_cell(noisy) << " | ";
      if(!noisy->ok) { out << " | | | | | |\n"; continue; }
      out << (cok ? fixed(noisy->wall / clean->wall, 2) + "x" : "-") << " | "
          << (cok ? seconds(clean->stage("input")) : "-") << " | " << seconds(noisy->stage("input")) << " | "
          << (noisy->points_smoothed ? "yes" : "no") << " | " << noisy->outliers << " | "
          << (cok ? std::to_string(clean->vertices) : "-") << " / " << noisy->vertices << " |\n";
    }
  out << "\n";
}

void write_mcf_table(std::ostream& out, const Options& options, const Results& results)
{
  bool any_mcf = false;
  for(const Run& r : results.runs) any_mcf = any_mcf || r.method == "mcf";
  if(any_mcf)
  {
    out << "## CGAL::Mean_curvature_flow_skeletonization (default parameters, on the closed mesh)\n\n"
        << "| model | wall | CPU | skeleton vertices | peak MB |\n|---|---:|---:|---:|---:|\n";
    for(const std::string& model : options.models)
    {
      const Run* r = results.find(model, 0, "mcf");
      if(r == nullptr) continue;
      if(!r->ok) { out << "| " << model << " | failed: " << r->error << " | | | |\n"; continue; }
      out << "| " << model << " | " << seconds(r->wall) << " | " << seconds(r->cpu) << " | " << r->vertices << " | "
          << mb(r->peak_kb) << " |\n";
    }
    out << "\n";
  }
}

// the scaling exponents
void write_scaling(std::ostream& out, const Options& options, const Results& results, const std::vector<std::string>& stages)
{
  out << "## Scaling\n\nExponent b of time ~ n^b between consecutive sizes (1 = linear), sequential runs, per stage.\n\n"
      << "| model | sizes |";
  for(const std::string& s : stages) out << " " << s << " |";
  out << " total |\n|---|---|";
  for(std::size_t i = 0; i <= stages.size(); ++i) out << "---:|";
  out << "\n";
  auto exponent = [](double t0, double t1, double n0, double n1) -> std::string {
    if(!(t0 > 0.005) || !(t1 > 0)) return "-";  // too short to mean anything
    return fixed(std::log(t1 / t0) / std::log(n1 / n0), 2);
  };
  for(const std::string& model : options.models)
  {
    const Run* previous = nullptr;
    for(std::size_t n : options.sizes)
    {
      const Run* r = results.find(model, n, "seq");
      if(r == nullptr || !r->ok) continue;
      if(previous != nullptr)
      {
        out << "| " << model << " | " << size_label(previous->points) << " → " << size_label(n) << " |";
        for(const std::string& s : stages)
          out << " " << exponent(previous->stage(s), r->stage(s), double(previous->points), double(n)) << " |";
        out << " " << exponent(previous->wall, r->wall, double(previous->points), double(n)) << " |\n";
      }
      previous = r;
    }
  }
  out << "\n";
}

void write_targets(std::ostream& out, const Options& options, const Results& results)
{
  out << "## Targets\n\n";
  auto mark = [](bool ok) { return ok ? "met" : "**NOT met**"; };
  for(const std::string& model : options.models)
  {
    const Run* p80 = results.find(model, 80000, "par");
    if(p80 && p80->ok) out << "- " << model << " 80k, parallel wall ≤ 2 s: " << seconds(p80->wall) << " s, " << mark(p80->wall <= 2) << "\n";
  }
  {
    const Run* s20 = results.find("man", 20000, "seq");
    const Run* p20 = results.find("man", 20000, "par");
    const Run* mcf = results.find("man", 0, "mcf");
    for(const Run* r : {s20, p20})
      if(r && r->ok)
      {
        out << "- man 20k, " << r->method << " wall ≤ 1 s: " << seconds(r->wall) << " s, " << mark(r->wall <= 1);
        if(mcf && mcf->ok) out << "; faster than MCF on man.off (" << seconds(mcf->wall) << " s): " << mark(r->wall < mcf->wall);
        out << "\n";
      }
  }
  for(const std::string& model : options.models)
    for(const char* method : {"seq", "par"})
    {
      const Run* r1 = results.find(model, 1000000, method);
      const Run* r0 = results.find(model, 100000, method);
      if(r1 && !r1->ok) out << "- " << model << " 1M " << method << ": " << r1->error << "\n";
      if(r1 && r1->ok)
      {
        if(r0 && r0->ok)
          out << "- " << model << " 1M " << method << " ≤ 12 × 100k: " << seconds(r1->wall) << " s vs 12 × " << seconds(r0->wall)
              << " s (ratio " << fixed(r1->wall / r0->wall, 1) << "), " << mark(r1->wall <= 12 * r0->wall) << "\n";
        else
          out << "- " << model << " 1M " << method << " ≤ 12 × 100k: 100k not measured (add 100k to --sizes)\n";
        out << "- " << model << " 1M " << method << " peak ≤ 2 GB: " << mb(r1->peak_kb) << " MB, " << mark(r1->peak_kb <= 2L * 1024 * 1024) << "\n";
      }
    }
  for(const std::string& model : options.models)
    for(std::size_t n : options.sizes)
    {
      const Run* s = results.find(model, n, "seq");
      const Run* p = results.find(model, n, "par");
      if(!(s && s->ok && p && p->ok)) continue;
      const double speedup = s->sum_of(per_point_stages) / p->sum_of(per_point_stages);
      out << "- " << model << " " << size_label(n) << ", parallel ≥ 1.5× on the per-point stages: " << fixed(speedup, 2) << "×, "
          << mark(speedup >= 1.5) << " (";
      bool first = true;
      for(const std::string& st : per_point_stages)
      {
        if(!(p->stage(st) > 0)) continue;
        out << (first ? "" : ", ") << st << " " << fixed(s->stage(st) / p->stage(st), 2) << "×";
        first = false;
      }
      // the parallel run fits the jets of `features` during `normals`
      if(p->sum_of(cgal_stages) > 0)
        out << "; normals + features " << fixed(s->sum_of(cgal_stages) / p->sum_of(cgal_stages), 2) << "×";
      out << ")\n";
    }
  out << "\n";
}

void write_markdown(std::ostream& out, const Options& options, const Results& results, const std::string& plot_link)
{
  const std::vector<std::string> stages = stage_names(results);
  write_report_header(out, options);
  write_summary(out, options, results);
  write_stage_table(out, options, results, stages);
  write_noisy_table(out, options, results);
  write_mcf_table(out, options, results);
  write_scaling(out, options, results, stages);
  write_targets(out, options, results);
  if(!plot_link.empty())
    out << "## Plot\n\n![time against points, log-log](" << plot_link << ")\n\n"
        << "Wall time of the whole pipeline (sequential, parallel) and of the reused CGAL stages alone, "
        << "against the number of points; MCF is drawn at the mesh's vertex count.\n";
}

// ---------------------------------------------------------------------------------------------
// SVG plot, hand-written

struct Series
{
  std::string label, color, dash, marker;  // marker: circle, square or triangle
  std::vector<std::pair<double, double> > xy;
};

std::string svg_escape(const std::string& s)
{
  std::string out;
  for(char c : s)
  {
    if(c == '&') out += "&amp;";
    else if(c == '<') out += "&lt;";
    else if(c == '>') out += "&gt;";
    else out += c;
  }
  return out;
}

std::string decade_label(int e)
{
  if(e >= 0 && e <= 6)
  {
    static const char* const labels[] = {"1", "10", "100", "1k", "10k", "100k", "1M"};
    return labels[e];
  }
  if(e == -1) return "0.1";
  if(e == -2) return "0.01";
  if(e == -3) return "0.001";
  return "1e" + std::to_string(e);
}

// The log-log frame of the plot: decades ex0..ex1 of points, ey0..ey1 of seconds, and the
// page layout in px.
struct Plot_frame
{
  int ex0 = 0, ex1 = 1, ey0 = 0, ey1 = 1;
  double W = 900, H = 560, left = 80, right = 300, top = 50, bottom = 60;
  double pw = W - left - right, ph = H - top - bottom;

  double X(double x) const { return left + pw * (std::log10(x) - ex0) / double(ex1 - ex0); }
  double Y(double y) const { return top + ph * (1 - (std::log10(y) - ey0) / double(ey1 - ey0)); }
};

Plot_frame plot_frame(const std::vector<Series>& series,
                      const std::vector<std::pair<std::string, std::pair<double, double> > >& points)
{
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  auto extend = [&](double x, double y) {
    if(!(x > 0) || !(y > 0)) return;
    xmin = (std::min)(xmin, x); xmax = (std::max)(xmax, x);
    ymin = (std::min)(ymin, y); ymax = (std::max)(ymax, y);
  };
  for(const Series& s : series) for(const auto& p : s.xy) extend(p.first, p.second);
  for(const auto& p : points) extend(p.second.first, p.second.second);
  if(xmin > xmax) { xmin = 1e4; xmax = 1e6; ymin = 0.1; ymax = 10; }
  Plot_frame f;
  f.ex0 = int(std::floor(std::log10(xmin)));
  f.ex1 = (std::max)(f.ex0 + 1, int(std::ceil(std::log10(xmax))));
  f.ey0 = int(std::floor(std::log10(ymin)));
  f.ey1 = (std::max)(f.ey0 + 1, int(std::ceil(std::log10(ymax))));
  return f;
}

// the grid, the ticks and the labels of both axes, and the frame
void write_plot_axes(std::ostream& out, const Plot_frame& f)
{
  for(int e = f.ex0; e <= f.ex1; ++e)
  {
    const double x = f.X(std::pow(10., e));
    out << "<line x1=\"" << x << "\" y1=\"" << f.top << "\" x2=\"" << x << "\" y2=\"" << f.top + f.ph << "\" stroke=\"#cccccc\"/>\n"
        << "<line x1=\"" << x << "\" y1=\"" << f.top + f.ph << "\" x2=\"" << x << "\" y2=\"" << f.top + f.ph + 7 << "\" stroke=\"black\"/>\n"
        << "<text x=\"" << x << "\" y=\"" << f.top + f.ph + 22 << "\" text-anchor=\"middle\">" << decade_label(e) << "</text>\n";
    if(e < f.ex1)
      for(int m = 2; m <= 9; ++m)
      {
        const double xm = f.X(m * std::pow(10., e));
        out << "<line x1=\"" << xm << "\" y1=\"" << f.top << "\" x2=\"" << xm << "\" y2=\"" << f.top + f.ph << "\" stroke=\"#eeeeee\"/>\n"
            << "<line x1=\"" << xm << "\" y1=\"" << f.top + f.ph << "\" x2=\"" << xm << "\" y2=\"" << f.top + f.ph + 4 << "\" stroke=\"black\"/>\n";
      }
  }
  for(int e = f.ey0; e <= f.ey1; ++e)
  {
    const double y = f.Y(std::pow(10., e));
    out << "<line x1=\"" << f.left << "\" y1=\"" << y << "\" x2=\"" << f.left + f.pw << "\" y2=\"" << y << "\" stroke=\"#cccccc\"/>\n"
        << "<line x1=\"" << f.left - 7 << "\" y1=\"" << y << "\" x2=\"" << f.left << "\" y2=\"" << y << "\" stroke=\"black\"/>\n"
        << "<text x=\"" << f.left - 10 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">" << decade_label(e) << "</text>\n";
    if(e < f.ey1)
      for(int m = 2; m <= 9; ++m)
      {
        const double ym = f.Y(m * std::pow(10., e));
        out << "<line x1=\"" << f.left << "\" y1=\"" << ym << "\" x2=\"" << f.left + f.pw << "\" y2=\"" << ym << "\" stroke=\"#eeeeee\"/>\n"
            << "<line x1=\"" << f.left - 4 << "\" y1=\"" << ym << "\" x2=\"" << f.left << "\" y2=\"" << ym << "\" stroke=\"black\"/>\n";
      }
  }
  out << "<rect x=\"" << f.left << "\" y=\"" << f.top << "\" width=\"" << f.pw << "\" height=\"" << f.ph << "\" fill=\"none\" stroke=\"black\"/>\n"
      << "<text x=\"" << f.left + f.pw / 2 << "\" y=\"" << f.H - 15 << "\" text-anchor=\"middle\" font-size=\"13\">number of points</text>\n"
      << "<text transform=\"translate(22," << f.top + f.ph / 2 << ") rotate(-90)\" text-anchor=\"middle\" font-size=\"13\">wall time (s)</text>\n";
}

// a linear reference through the first point of the first series
void write_linear_reference(std::ostream& out, const Plot_frame& f, const std::vector<Series>& series)
{
  if(series.empty() || series[0].xy.empty()) return;
  const double x0 = series[0].xy.front().first, y0 = series[0].xy.front().second;
  const double xa = std::pow(10., f.ex0), xb = std::pow(10., f.ex1);
  double ya = y0 * xa / x0, yb = y0 * xb / x0;
  // clip to the y range
  const double ylo = std::pow(10., f.ey0), yhi = std::pow(10., f.ey1);
  double xs = xa, xe = xb;
  if(ya < ylo) { xs = x0 * ylo / y0; ya = ylo; }
  if(yb > yhi) { xe = x0 * yhi / y0; yb = yhi; }
  out << "<line x1=\"" << f.X(xs) << "\" y1=\"" << f.Y(ya) << "\" x2=\"" << f.X(xe) << "\" y2=\"" << f.Y(yb)
      << "\" stroke=\"#999999\" stroke-dasharray=\"2,4\"/>\n";
}

void write_marker(std::ostream& out, const std::string& kind, double x, double y, const std::string& color)
{
  if(kind == "square")
    out << "<rect x=\"" << x - 4 << "\" y=\"" << y - 4 << "\" width=\"8\" height=\"8\" fill=\"" << color << "\"/>\n";
  else if(kind == "triangle")
    out << "<path d=\"M " << x << " " << y - 5 << " L " << x + 5 << " " << y + 4 << " L " << x - 5 << " " << y + 4
        << " Z\" fill=\"" << color << "\"/>\n";
  else if(kind == "diamond")
    out << "<path d=\"M " << x << " " << y - 6 << " L " << x + 6 << " " << y << " L " << x << " " << y + 6 << " L " << x - 6 << " " << y
        << " Z\" fill=\"" << color << "\" stroke=\"black\" stroke-width=\"0.5\"/>\n";
  else
    out << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"4\" fill=\"" << color << "\"/>\n";
}

const char* const point_colors[] = {"#d62728", "#9467bd", "#8c564b"};

void write_plot_data(std::ostream& out, const Plot_frame& f, const std::vector<Series>& series,
                     const std::vector<std::pair<std::string, std::pair<double, double> > >& points)
{
  for(const Series& s : series)
  {
    if(s.xy.empty()) continue;
    out << "<polyline fill=\"none\" stroke=\"" << s.color << "\" stroke-width=\"2\"" << (s.dash.empty() ? "" : " stroke-dasharray=\"" + s.dash + "\"")
        << " points=\"";
    for(const auto& p : s.xy) out << f.X(p.first) << "," << f.Y(p.second) << " ";
    out << "\"/>\n";
    for(const auto& p : s.xy) write_marker(out, s.marker, f.X(p.first), f.Y(p.second), s.color);
  }
  for(std::size_t i = 0; i < points.size(); ++i) write_marker(out, "diamond", f.X(points[i].second.first), f.Y(points[i].second.second), point_colors[i % 3]);
}

void write_legend(std::ostream& out, const Plot_frame& f, const std::vector<Series>& series,
                  const std::vector<std::pair<std::string, std::pair<double, double> > >& points)
{
  double ly = f.top + 10;
  const double lx = f.left + f.pw + 20;
  out << "<rect x=\"" << lx - 8 << "\" y=\"" << ly - 8 << "\" width=\"" << f.right - 25 << "\" height=\""
      << 22 * (series.size() + points.size() + 1) + 10 << "\" fill=\"white\" stroke=\"#888888\"/>\n";
  for(const Series& s : series)
  {
    ly += 11;
    out << "<line x1=\"" << lx << "\" y1=\"" << ly << "\" x2=\"" << lx + 30 << "\" y2=\"" << ly << "\" stroke=\"" << s.color
        << "\" stroke-width=\"2\"" << (s.dash.empty() ? "" : " stroke-dasharray=\"" + s.dash + "\"") << "/>\n";
    write_marker(out, s.marker, lx + 15, ly, s.color);
    out << "<text x=\"" << lx + 38 << "\" y=\"" << ly + 4 << "\">" << svg_escape(s.label) << "</text>\n";
    ly += 11;
  }
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    ly += 11;
    write_marker(out, "diamond", lx + 15, ly, point_colors[i % 3]);
    out << "<text x=\"" << lx + 38 << "\" y=\"" << ly + 4 << "\">" << svg_escape(points[i].first) << "</text>\n";
    ly += 11;
  }
  ly += 11;
  out << "<line x1=\"" << lx << "\" y1=\"" << ly << "\" x2=\"" << lx + 30 << "\" y2=\"" << ly << "\" stroke=\"#999999\" stroke-dasharray=\"2,4\"/>\n"
      << "<text x=\"" << lx + 38 << "\" y=\"" << ly + 4 << "\">linear (time ∝ n)</text>\n";
}

void write_svg(std::ostream& out, const std::vector<Series>& series,
               const std::vector<std::pair<std::string, std::pair<double, double> > >& points, const std::string& title)
{
  const Plot_frame f = plot_frame(series, points);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << f.W << "\" height=\"" << f.H << "\" viewBox=\"0 0 " << f.W << " " << f.H
      << "\" font-family=\"DejaVu Sans, Arial, sans-serif\" font-size=\"12\">\n"
      << "<rect x=\"0\" y=\"0\" width=\"" << f.W << "\" height=\"" << f.H << "\" fill=\"white\"/>\n"
      << "<text x=\"" << f.left + f.pw / 2 << "\" y=\"28\" text-anchor=\"middle\" font-size=\"15\">" << svg_escape(title) << "</text>\n";
  out << std::fixed << std::setprecision(2);
  write_plot_axes(out, f);
  write_linear_reference(out, f, series);
  write_plot_data(out, f, series, points);
  write_legend(out, f, series, points);
  out << "</svg>\n";
}

void write_plot(const std::string& file, const Options& options, const Results& results,
                const std::map<std::string, std::size_t>& mesh_vertices)
{
  std::vector<Series> series;
  const char* const markers[] = {"circle", "square", "triangle"};
  const char* const dashes[] = {"", "7,4", "10,3,2,3"};
  std::vector<std::pair<std::string, std::pair<double, double> > > points;
  for(std::size_t m = 0; m < options.models.size(); ++m)
  {
    const std::string& model = options.models[m];
    Series seq{model + ": ours, sequential", "#1f77b4", dashes[m % 3], markers[m % 3], {}};
    Series par{model + ": ours, parallel", "#ff7f0e", dashes[m % 3], markers[m % 3], {}};
    Series cgal{model + ": CGAL stages only (seq)", "#2ca02c", dashes[m % 3], markers[m % 3], {}};
    for(std::size_t n : options.sizes)
    {
      const Run* s = results.find(model, n, "seq");
      const Run* p = results.find(model, n, "par");
      if(s && s->ok) { seq.xy.emplace_back(double(n), s->wall); cgal.xy.emplace_back(double(n), s->sum_of(cgal_stages)); }
      if(p && p->ok) par.xy.emplace_back(double(n), p->wall);
    }
    for(Series* s : {&seq, &par, &cgal}) if(!s->xy.empty()) series.push_back(*s);
    const Run* mcf = results.find(model, 0, "mcf");
    const auto it = mesh_vertices.find(model);
    if(mcf && mcf->ok && it != mesh_vertices.end())
      points.emplace_back("MCF on " + model + " mesh (" + std::to_string(it->second) + " V)",
                          std::make_pair(double(it->second), mcf->wall));
  }
  std::ofstream out(file);
  write_svg(out, series, points, "Point_set_skeletonization: wall time against points (" + std::to_string(::sysconf(_SC_NPROCESSORS_ONLN)) + " cores)");
  if(!out) std::cerr << "cannot write " << file << "\n";
}

// writes the plot and the Markdown report (when asked for) and returns the report
std::string write_reports(const Options& options, const Results& results,
                          const std::map<std::string, std::size_t>& mesh_vertices)
{
  std::string plot_link;
  if(!options.plot.empty())
  {
    write_plot(options.plot, options, results, mesh_vertices);
    plot_link = options.plot;
    if(!options.markdown.empty() && absolute_path(dir_name(options.plot)) == absolute_path(dir_name(options.markdown)))
      plot_link = base_name(options.plot);
  }
  std::ostringstream report;
  write_markdown(report, options, results, plot_link);
  if(!options.markdown.empty())
  {
    std::ofstream out(options.markdown);
    out << report.str();
    if(!out) std::cerr << "cannot write " << options.markdown << "\n";
  }
  return report.str();
}

std::string mesh_path_of(const Options& options, const std::string& model)
{
  if(model.find('/') != std::string::npos || (model.size() > 4 && model.compare(model.size() - 4, 4, ".off") == 0))
    return file_exists(model) ? model : options.data_dir + "/" + model;
  return options.data_dir + "/" + model + ".off";
}

std::string model_name(const std::string& model)
{
  std::string b = base_name(model);
  const std::size_t dot = b.find_last_of('.');
  return dot == std::string::npos ? b : b.substr(0, dot);
}

void print_run(const Run& r)
{
  std::cout << std::left << std::setw(10) << r.model << std::right << std::setw(6) << (r.points ? size_label(r.points) : "mesh")
            << "  " << r.method << "  ";
  if(!r.ok) { std::cout << "FAILED: " << r.error << std::endl; return; }
  std::cout << "wall " << seconds(r.wall) << " s, CPU " << seconds(r.cpu) << " s, peak " << mb(r.peak_kb) << " MB, vertices " << r.vertices;
  if(r.method != "mcf")
  {
    std::cout << ", centroids " << r.centroids << ", skeletal points " << r.skeletal_points << ", CG iterations "
              << r.cg_iterations << "\n      ";
    for(const auto& s : r.stages) std::cout << " " << s.first << " " << seconds(s.second);
  }
  std::cout << std::endl;
}

// a comma-separated list of sizes (10k, 1M, 2500), sorted and without repeats, into `out`
bool parse_sizes(const std::string& list, std::vector<std::size_t>& out)
{
  out.clear();
  for(const std::string& s : split(list, ','))
  {
    std::size_t n = 0;
    if(!parse_size(s, n)) { std::cerr << "bad size: " << s << "\n"; return false; }
    out.push_back(n);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return true;
}

} // namespace

// Reads the command line into `options`; returns -1 to go on, or the exit status.
int parse_options(int argc, char** argv, Options& options)
{
  options.data_dir = std::string(PSS_SOURCE_DIR) + "/test/Point_set_skeletonization/data";
  {
    std::ostringstream command;
    command << base_name(argv[0]);
    for(int i = 1; i < argc; ++i) command << " " << argv[i];
    options.command = command.str();
  }
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if(i + 1 >= argc) { std::cerr << a << " needs a value\n"; std::exit(EXIT_FAILURE); }
      return argv[++i];
    };
    if(a == "--help" || a == "-h") { usage(argv[0]); return EXIT_SUCCESS; }
    else if(a == "--quick") options.sizes = {10000, 20000};
    else if(a == "--sizes") { if(!parse_sizes(value(), options.sizes)) return EXIT_FAILURE; }
    else if(a == "--noisy-sizes") { if(!parse_sizes(value(), options.noisy_sizes)) return EXIT_FAILURE; }
    else if(a == "--noisy-level")
    {
      options.noisy_level = std::atof(value().c_str());
      if(!(options.noisy_level > 0)) { std::cerr << "--noisy-level: a positive fraction of the box diagonal\n"; return EXIT_FAILURE; }
    }
    else if(a == "--models") options.models = split(value(), ',');
    else if(a == "--markdown") options.markdown = value();
    else if(a == "--plot") options.plot = value();
    else if(a == "--repeat") options.repeat = unsigned((std::max)(1, std::atoi(value().c_str())));
    else if(a == "--seed") options.seed = unsigned(std::atoi(value().c_str()));
    else if(a == "--timeout") options.timeout = unsigned((std::max)(0, std::atoi(value().c_str())));
    else if(a == "--no-parallel") options.parallel = false;
    else if(a == "--no-mcf") options.mcf = false;
    else if(a == "--orientation-step") options.orientation_step = std::size_t((std::max)(1, std::atoi(value().c_str())));
    else if(a == "--noise") options.noise = (std::max)(0., std::atof(value().c_str()));
    else if(!a.empty() && a[0] == '-') { std::cerr << "unknown option " << a << "\n"; usage(argv[0]); return EXIT_FAILURE; }
    else options.data_dir = a;
  }
#ifndef CGAL_LINKED_WITH_TBB
  if(options.parallel) std::cerr << "TBB is not linked: sequential runs only\n";
  options.parallel = false;
#endif
  if(options.sizes.empty() || options.models.empty()) { std::cerr << "nothing to run\n"; return EXIT_FAILURE; }
  return -1;
}

// The models as names, with their mesh files and vertex counts; false if one cannot be read.
bool read_models(const Options& options, std::vector<std::string>& names, std::vector<std::string>& paths,
                 std::map<std::string, std::size_t>& mesh_vertices)
{
  for(const std::string& model : options.models)
  {
    if(model == synthetic_tree)
    {
      names.push_back(model);
      paths.push_back(model);
      std::cout << model << ": the thin tree of the quality suite (Ground_truth::thin_tree), sampled without a mesh"
                << " (MCF will be skipped)\n";
      continue;
    }
    const std::string path = mesh_path_of(options, model);
    Mesh mesh;
    if(!read_mesh(path, mesh)) { std::cerr << "cannot read " << path << " (give the data folder as first argument)\n"; return false; }
    names.push_back(model_name(model));
    paths.push_back(path);
    mesh_vertices[names.back()] = num_vertices(mesh);
    std::cout << names.back() << ": " << path << ", " << num_vertices(mesh) << " vertices, " << num_faces(mesh) << " faces"
              << (CGAL::is_closed(mesh) ? "" : " (not closed: MCF will be skipped)") << "\n";
  }
  return true;
}

// the fastest of `options.repeat` runs of one configuration (the first failure ends them)
// (`noisy`: on samples with `Options::noisy_level` noise, stored as "<method> noisy").
Run best_run(const std::string& self, const Options& options, const std::string& name, const std::string& path,
             std::size_t n, const std::string& method, bool noisy = false)
{
  const double noise = noisy ? options.noisy_level : options.noise;
  Run best;
  for(unsigned k = 0; k < options.repeat; ++k)
  {
    Run r = spawn(self, path, n, method, options.seed, options.timeout, options.orientation_step, noise);
    if(k == 0 || (r.ok && (!best.ok || r.wall < best.wall))) best = r;
    if(!r.ok) break;
  }
  best.model = name; best.points = n; best.method = noisy ? method + " noisy" : method;
  return best;
}

// a run left out because a smaller size of its method timed out
Run skipped_run(const std::string& name, std::size_t n, const std::string& method)
{
  Run r;
  r.model = name; r.points = n; r.method = method; r.error = "skipped (a smaller size timed out)";
  return r;
}

// Every size and tag of one model, then the noisy runs and MCF; the reports are rewritten after each run.
// Returns whether the sequential and parallel skeletons were identical at every size.
bool run_model(const std::string& self, const Options& options, const std::string& name, const std::string& path,
               Results& results, const std::map<std::string, std::size_t>& mesh_vertices)
{
  bool all_identical = true;
  std::vector<std::string> methods = {"seq"};
  if(options.parallel) methods.push_back("par");
  std::set<std::string> stopped;  // methods that timed out on a smaller size
  for(std::size_t n : options.sizes)
  {
    for(const std::string& method : methods)
    {
      Run r;
      if(stopped.count(method)) r = skipped_run(name, n, method);
      else
      {
        r = best_run(self, options, name, path, n, method);
        if(!r.ok && r.error.compare(0, 7, "timeout") == 0) stopped.insert(method);
      }
      results.runs.push_back(r);
      print_run(r);
      write_reports(options, results, mesh_vertices);
    }
    const Run* s = results.find(name, n, "seq");
    const Run* p = results.find(name, n, "par");
    if(s && p && s->ok && p->ok)
    {
      const bool same = same_skeleton(*s, *p);
      all_identical = all_identical && same;
      std::cout << "      sequential and parallel skeletons: " << (same ? "identical" : "DIFFERENT") << " ("
                << s->vertices << " / " << p->vertices << " vertices)" << std::endl;
    }
  }
  for(std::size_t n : options.noisy_sizes)
  {
    results.runs.push_back(stopped.count(methods.back()) ? skipped_run(name, n, methods.back() + " noisy")
                                                         : best_run(self, options, name, path, n, methods.back(), true));
    print_run(results.runs.back());
    write_reports(options, results, mesh_vertices);
  }
  if(options.mcf && path != synthetic_tree)
  {
    results.runs.push_back(best_run(self, options, name, path, 0, "mcf"));
    print_run(results.runs.back());
    write_reports(options, results, mesh_vertices);
  }
  return all_identical;
}

int main(int argc, char** argv)
{
  if(argc > 1 && std::string(argv[1]) == child_flag) return child_main(argc, argv);

  Options options;
  const int status = parse_options(argc, argv, options);
  if(status >= 0) return status;

  const std::string self = self_path();
  if(self.empty()) { std::cerr << "cannot find /proc/self/exe\n"; return EXIT_FAILURE; }

  options.cores_before = available_cores();
  std::cout << "bench_performance: CPU " << cpu_model() << ", " << ::sysconf(_SC_NPROCESSORS_ONLN) << " cores, load "
            << load_average() << ", cores available " << fixed(options.cores_before, 2) << "\n";

  Results results;
  std::map<std::string, std::size_t> mesh_vertices;
  std::vector<std::string> names, paths;
  if(!read_models(options, names, paths, mesh_vertices)) return EXIT_FAILURE;
  options.models = names;

  bool all_identical = true;
  for(std::size_t m = 0; m < names.size(); ++m)
    all_identical = run_model(self, options, names[m], paths[m], results, mesh_vertices) && all_identical;

  options.cores_after = available_cores();
  options.complete = true;
  const std::string report = write_reports(options, results, mesh_vertices);
  std::cout << "\n" << report;
  if(!options.plot.empty()) std::cout << "plot written to " << options.plot << "\n";
  if(!options.markdown.empty()) std::cout << "report written to " << options.markdown << "\n";
  return all_identical ? EXIT_SUCCESS : EXIT_FAILURE;
}
