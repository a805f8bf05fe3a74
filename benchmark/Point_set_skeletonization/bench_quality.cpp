// Quality benchmark: runs the skeletonizer over the ground-truth suite (every shape under every
// perturbation) and over every model of a data folder (meshes sampled at 20 000 points, point
// sets as they are); on the meshes it also runs CGAL's Mean_curvature_flow_skeletonization and
// measures both skeletons' centredness on the same points; then every mesh again, given as its
// own vertices, and sampled at 5 000 points. Writes a Markdown table (RESULTS.md) and one SVG per
// case into the output folder.
//
// usage: bench_quality [data_folder [output_folder]] [--no-shapes] [--no-models] [--points N]
//                      [--sparse-points N] [--method level-sets|feature-points] [--outlier-ratio R]
//                      [--no-smoothing] [--long-pair-factor G] [--shape NAME]
//   --sparse-points  a second sampling of the meshes (default 5000 points; 0: none)
//   --shape          only the ground-truth shapes whose name contains NAME
//   data_folder      default: <source>/test/Point_set_skeletonization/data (the models bundled with the tests)
//   output_folder    default: quality_results

#include <CGAL/Hybrid_feature_point_skeletonization.h>
#include <CGAL/Point_set_skeletonization/centredness.h>
#include <CGAL/Point_set_skeletonization/IO/write_skeleton.h>
#include "ground_truth_measures.h"
#include "ground_truth_perturbations.h"
#include "ground_truth_shapes.h"
#include "mesh_sampling.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/Mean_curvature_flow_skeletonization.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Random.h>
#include <CGAL/Real_timer.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace PSS = CGAL::Point_set_skeletonization;
namespace fs = std::filesystem;
typedef CGAL::Epick K;
typedef K::Point_3 Point;
typedef std::vector<Point> Points;
typedef PSS::Skeleton<K> Skeleton;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef CGAL::Hybrid_feature_point_skeletonization<Points> Skeletonization;
typedef CGAL::Mean_curvature_flow_skeletonization<Mesh> Mcf;

namespace {

std::string fixed(double x, int digits)
{
  if(!std::isfinite(x)) return "inf";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x;
  return s.str();
}

std::string file_stem(const std::string& text)
{
  std::string s;
  for(char c : text)
  {
    if(std::isalnum(static_cast<unsigned char>(c))) s += char(std::tolower(static_cast<unsigned char>(c)));
    else if(c == '%') s += "pc";
    else if(c == '.') s += "_";
    else if(!s.empty() && s.back() != '_') s += '_';
  }
  while(!s.empty() && s.back() == '_') s.pop_back();
  return s;
}

bool write_svg(const fs::path& path, const Points& points, const Skeleton& skeleton, const std::string& caption)
{
  std::ofstream out(path);
  return out && PSS::IO::write_SVG(out, points, CGAL::Identity_property_map<Point>(), skeleton, caption);
}

std::string raw_topology(const Skeleton& skeleton)
{
  return Ground_truth::to_string(Ground_truth::skeleton_topology<K>(skeleton, std::function<double(const Point&)>()));
}

// the raw topology, marked when its cycles differ from the genus of a closed mesh (genus < 0: unknown)
std::string topology_against_genus(const Skeleton& skeleton, long genus)
{
  const Ground_truth::Topology t = Ground_truth::skeleton_topology<K>(skeleton, std::function<double(const Point&)>());
  std::string s = Ground_truth::to_string(t);
  if(genus >= 0) s += long(t.cycles) == genus ? " (L = genus)" : " (**L ≠ genus**)";
  if(t.components != 1) s += " (**" + std::to_string(t.components) + " components**)";
  return s;
}

struct Our_run
{
  bool ok = false;
  std::string error;
  double seconds = 0;
  Skeleton skeleton;
  PSS::Statistics statistics;
};

// what each stage produced, to find the stage at fault
std::string describe(const PSS::Statistics& s)
{
  std::ostringstream o;
  o << "outliers " << s.outliers << ", noise level " << fixed(s.noise_level, 3) << (s.points_smoothed ? " (smoothed)" : "") << ", features " << s.feature_points << ", pairs on ray/fallback " << s.pairs_on_ray << "/" << s.pairs_fallback
    << ", no facet " << s.pairs_without_facet << ", no relevant point " << s.pairs_without_relevant_point
    << ", rejected long/skewed/outside/ball " << s.pairs_rejected_long << "/" << s.pairs_rejected_skewed << "/"
    << s.pairs_rejected_outside << "/" << s.pairs_rejected_ball
    << ", centroids " << s.centroids << ", K " << s.spectral_clusters << ", groups " << s.groups
    << ", skeletal points " << s.skeletal_points << " (" << s.skeletal_points_outside << " outside), pruned " << s.pruned_branches << " (+" << s.tube_pruned_branches << " in tubes), merged junctions "
    << s.merged_junctions << ", loops added " << s.loops_added << (s.thin_part_warning ? ", thin parts" : "") << "; stages:";
  for(const auto& t : s.stage_seconds) o << ' ' << t.first << ' ' << fixed(t.second, 2);
  return o.str();
}

// the settings of every run of ours (--method, --outlier-ratio, --no-smoothing and --long-pair-factor change them)
PSS::Parameters& our_parameters()
{
  static PSS::Parameters parameters;
  return parameters;
}

Our_run run_ours(const Points& points)
{
  Our_run run;
  CGAL::Real_timer timer;
  timer.start();
  try
  {
    Skeletonization skeletonization(points);
    skeletonization.set_options(our_parameters());
    try
    {
      run.ok = skeletonization(run.skeleton);
    }
    catch(const std::exception& e)
    {
      run.error = e.what();
    }
    run.statistics = skeletonization.statistics();
  }
  catch(const std::exception& e)
  {
    run.error = e.what();
  }
  timer.stop();
  run.seconds = timer.time();
  return run;
}

void print_row(std::ostream& os, const std::vector<std::string>& cells)
{
  os << "|";
  for(const std::string& c : cells) os << ' ' << c << " |";
  os << '\n';
}

struct Options
{
#ifdef PSS_SOURCE_DIR
  std::string data_folder = std::string(PSS_SOURCE_DIR) + "/test/Point_set_skeletonization/data";
#else
  std::string data_folder = "test/Point_set_skeletonization/data";
#endif
  std::string output_folder = "quality_results";
  bool shapes = true, models = true;
  std::size_t number_of_points = 20000;
  std::size_t sparse_points = 5000;   // the meshes sampled a second time, more sparsely (0: not)
  std::string shape_filter;  // only the shapes whose name contains it
};

Options parse_options(int argc, char** argv)
{
  Options options;
  std::vector<std::string> positional;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "--no-shapes") options.shapes = false;
    else if(a == "--no-models") options.models = false;
    else if(a == "--points" && i + 1 < argc) options.number_of_points = std::size_t(std::atol(argv[++i]));
    else if(a == "--sparse-points" && i + 1 < argc) options.sparse_points = std::size_t(std::atol(argv[++i]));
    else if(a == "--method" && i + 1 < argc)
    {
      const std::string m = argv[++i];
      if(m != "level-sets" && m != "feature-points") { std::cerr << "--method: level-sets or feature-points\n"; std::exit(1); }
      our_parameters().skeleton_method(m == "level-sets" ? PSS::Skeleton_method::Level_sets : PSS::Skeleton_method::Feature_points);
    }
    else if(a == "--shape" && i + 1 < argc) options.shape_filter = argv[++i];
    else if(a == "--no-smoothing") our_parameters().point_smoothing(PSS::Point_smoothing::Never);
    else if(a == "--outlier-ratio" && i + 1 < argc)
    {
      try { our_parameters().outlier_ratio(std::atof(argv[++i])); }
      catch(const std::exception& e) { std::cerr << "--outlier-ratio: " << e.what() << "\n"; std::exit(1); }
    }
    else if(a == "--long-pair-factor" && i + 1 < argc)
    {
      try { our_parameters().long_pair_factor(std::atof(argv[++i])); }
      catch(const std::exception& e) { std::cerr << "--long-pair-factor: " << e.what() << "\n"; std::exit(1); }
    }
    else positional.push_back(a);
  }
  if(positional.size() > 0) options.data_folder = positional[0];
  if(positional.size() > 1) options.output_folder = positional[1];
  return options;
}

// the columns V/E, topology and centredness of a skeleton, or of the error that stopped its run
void push_skeleton_columns(std::vector<std::string>& row, bool ok, const std::string& error, const Skeleton& skeleton,
                           long genus, double centredness)
{
  if(!ok)
  {
    row.push_back("-");
    row.push_back("error: " + error);
    row.push_back("-");
    return;
  }
  row.push_back(std::to_string(boost::num_vertices(skeleton)) + "/" + std::to_string(boost::num_edges(skeleton)));
  row.push_back(topology_against_genus(skeleton, genus));
  row.push_back(fixed(centredness, 3));
}

// one shape under one perturbation: a row of the table, an SVG and a line on std::cerr
bool run_shape_case(std::ostream& md, const Options& options, const Ground_truth::Shape<K>& shape,
                    const Ground_truth::Sample<K>& clean, const Ground_truth::Perturbation& perturbation)
{
  const Ground_truth::Sample<K> input = Ground_truth::perturb(shape, clean, perturbation);
  const Our_run run = run_ours(input.points);
  const std::string name = shape.name() + ", " + perturbation.name();
  const std::string expected = Ground_truth::to_string(shape.expected_topology());
  if(!run.ok)
  {
    print_row(md, {shape.name(), perturbation.name(), std::to_string(input.points.size()), fixed(run.seconds, 2),
                   "-", "error: " + run.error + " (" + expected + ")", "no", "-", "-", "-", "-"});
    std::cerr << name << ": " << run.error << "; " << describe(run.statistics) << std::endl;
    return false;
  }
  const Ground_truth::Skeleton_errors errors = Ground_truth::compare_to_ground_truth(shape, run.skeleton);
  const double c = PSS::centredness(clean.points, CGAL::Identity_property_map<Point>(), run.skeleton);
  const std::pair<std::size_t, std::size_t> found = Ground_truth::tubes_found(
    shape, errors, 2 * Ground_truth::internal::average_spacing<K>(clean.points));
  std::string topology = Ground_truth::to_string(errors.topology) + " (" + expected + ")";
  if(errors.junction_vertices != errors.topology.junctions)
    topology += ", " + std::to_string(errors.junction_vertices) + " junction vertices";
  print_row(md, {shape.name(), perturbation.name(), std::to_string(input.points.size()), fixed(run.seconds, 2),
                 std::to_string(boost::num_vertices(run.skeleton)) + "/" + std::to_string(boost::num_edges(run.skeleton)),
                 topology, errors.topology_matches ? "yes" : "**no**", fixed(c, 3),
                 fixed(errors.mean_skeleton_to_curves, 3) + " / " + fixed(errors.max_skeleton_to_curves, 2),
                 fixed(errors.mean_curves_to_skeleton, 3) + " / " + fixed(errors.max_curves_to_skeleton, 2),
                 std::to_string(found.first) + "/" + std::to_string(found.second)});
  write_svg(fs::path(options.output_folder) / (file_stem(name) + ".svg"), input.points, run.skeleton,
            name + ": " + Ground_truth::to_string(errors.topology) + ", centredness " + fixed(c, 3));
  std::cerr << name << ": " << fixed(run.seconds, 2) << " s, " << Ground_truth::to_string(errors.topology)
            << " (" << expected << "), centredness " << fixed(c, 3) << "; " << describe(run.statistics) << std::endl;
  return errors.topology_matches;
}

void run_shape_suite(std::ostream& md, const Options& options)
{
  md << "## Ground-truth suite (" << options.number_of_points << " points before perturbation)\n\n";
  md << "Topology is C/E/J/L = components / endpoints / junctions / independent cycles; junctions joined by a branch "
        "shorter than twice the local radius count as one (`Ground_truth::skeleton_topology`). "
        "Distances are relative to the local tube radius r. \"Tubes found\" counts the tubes at least two point "
        "spacings in radius (spacing of the clean sample) with three quarters of their centre curve within r of "
        "the skeleton (`Ground_truth::tubes_found`). Centredness (Section 7.2 of the paper, "
        "`PSS::centredness` with default options) is measured against the clean sample.\n\n";
  print_row(md, {"shape", "perturbation", "points", "time (s)", "V/E", "topology (expected)", "ok", "centredness",
                 "skel→curve mean/max (r)", "curve→skel mean/max (r)", "tubes found"});
  print_row(md, {"---", "---", "---:", "---:", "---:", "---", "---", "---:", "---:", "---:", "---:"});
  std::size_t matches = 0, total = 0;
  for(const Ground_truth::Shape<K>& shape : Ground_truth::all_shapes<K>())
  {
    if(shape.name().find(options.shape_filter) == std::string::npos) continue;
    const Ground_truth::Sample<K> clean = Ground_truth::sample_surface(shape, options.number_of_points, 1);
    for(const Ground_truth::Perturbation& perturbation : Ground_truth::all_perturbations())
    {
      ++total;
      matches += run_shape_case(md, options, shape, clean, perturbation);
    }
  }
  md << "\nTopology right in " << matches << " of " << total << " cases.\n\n";
}

// A model of the data folder: a mesh (sampled, with its genus when closed) or a point set.
struct Model
{
  Mesh mesh;
  bool is_mesh = false;
  Points points;
  std::string kind;
  long genus = -1;  // unknown
};

bool read_model(const fs::path& file, std::size_t number_of_points, Model& model)
{
  const std::string ext = file.extension().string();
  if(ext == ".off" || ext == ".obj" || ext == ".ply" || ext == ".stl")
    model.is_mesh = CGAL::IO::read_polygon_mesh(file.string(), model.mesh, CGAL::parameters::verbose(false)) &&
                    num_faces(model.mesh) > 0;
  if(model.is_mesh)
  {
    const Mesh& mesh = model.mesh;
    model.points = test_support::sample_mesh(mesh, number_of_points);
    const long chi = long(num_vertices(mesh)) - long(num_edges(mesh)) + long(num_faces(mesh));
    std::vector<std::size_t> component(num_faces(mesh));
    const std::size_t components = CGAL::Polygon_mesh_processing::connected_components(
      mesh, CGAL::make_property_map(component));
    if(CGAL::is_closed(mesh))
    {
      model.genus = (2 * long(components) - chi) / 2;
      model.kind = "mesh (genus " + std::to_string(model.genus) + ")";
    }
    else
      model.kind = "mesh (open)";
    return true;
  }
  CGAL::Point_set_3<Point> point_set;
  if(!CGAL::IO::read_point_set(file.string(), point_set) || point_set.empty())
  {
    std::cerr << "cannot read " << file << std::endl;
    return false;
  }
  for(auto i : point_set) model.points.push_back(point_set.point(i));
  model.kind = "point set";
  return true;
}

// CGAL's Mean_curvature_flow_skeletonization of a mesh, as a Skeleton
struct Mcf_run
{
  Skeleton skeleton;
  double seconds = 0;
  std::string error;
};

Mcf_run run_mcf(const Mesh& mesh)
{
  Mcf_run run;
  Mesh triangles = mesh;
  CGAL::Polygon_mesh_processing::triangulate_faces(triangles);
  CGAL::Real_timer timer;
  timer.start();
  try
  {
    Mcf mcf(triangles);
    Mcf::Skeleton raw;
    mcf(raw);
    for(auto v : CGAL::make_range(boost::vertices(raw)))
    {
      const auto w = boost::add_vertex(run.skeleton);
      run.skeleton[w].point = raw[v].point;
    }
    for(auto e : CGAL::make_range(boost::edges(raw)))
      boost::add_edge(boost::source(e, raw), boost::target(e, raw), run.skeleton);
  }
  catch(const std::exception& e)
  {
    run.error = e.what();
  }
  timer.stop();
  run.seconds = timer.time();
  return run;
}

// our skeleton of `points` (the model's samples, or with a `label` such as " vertices" other
// points of its mesh, whose SVG name gets `tag`): the first cells of its row, its SVG and a line
// on std::cerr
std::vector<std::string> our_cells(const Options& options, const std::string& name, const std::string& label,
                                   const std::string& tag, const Model& model, const Points& points)
{
  const Our_run ours = run_ours(points);
  std::vector<std::string> row = {name, model.kind, std::to_string(points.size()), fixed(ours.seconds, 2)};
  double c = -1;
  if(ours.ok)
  {
    c = PSS::centredness(points, CGAL::Identity_property_map<Point>(), ours.skeleton);
    const std::string suffix = (tag.empty() ? "" : "_" + tag) + "_ours.svg";
    write_svg(fs::path(options.output_folder) / (file_stem(name) + suffix), points, ours.skeleton,
              name + label + " (ours): " + raw_topology(ours.skeleton) + ", centredness " + fixed(c, 3));
  }
  push_skeleton_columns(row, ours.ok, ours.error, ours.skeleton, model.genus, c);
  std::cerr << name << label << ": " << (ours.ok ? raw_topology(ours.skeleton) : ours.error) << "; "
            << describe(ours.statistics) << std::endl;
  return row;
}

// one model: a row of the table, the SVGs and a line on std::cerr
void run_model(std::ostream& md, const Options& options, const fs::path& file, const Model& model)
{
  const std::string name = file.filename().string();
  const Points& points = model.points;
  std::vector<std::string> row = our_cells(options, name, "", "", model, points);

  if(model.is_mesh)
  {
    const Mcf_run mcf = run_mcf(model.mesh);
    row.push_back(fixed(mcf.seconds, 2));
    double c = -1;
    if(mcf.error.empty())
    {
      c = PSS::centredness(points, CGAL::Identity_property_map<Point>(), mcf.skeleton);
      write_svg(fs::path(options.output_folder) / (file_stem(name) + "_mcf.svg"), points, mcf.skeleton,
                name + " (MCF): " + raw_topology(mcf.skeleton) + ", centredness " + fixed(c, 3));
    }
    push_skeleton_columns(row, mcf.error.empty(), mcf.error, mcf.skeleton, model.genus, c);
  }
  else
    for(int k = 0; k < 4; ++k) row.push_back("-");
  print_row(md, row);
}

// the heading, text and header of a table with our columns only
void begin_table_of_ours(std::ostream& md, const std::string& title, const std::string& text)
{
  md << "\n## " << title << "\n\n" << text << "\n\n";
  print_row(md, {"model", "kind (genus)", "points", "ours: time (s)", "V/E", "C/E/J/L", "centredness"});
  print_row(md, {"---", "---", "---:", "---:", "---:", "---", "---:"});
}

void run_models(std::ostream& md, const Options& options)
{
  std::vector<fs::path> files;
  if(fs::is_directory(options.data_folder))
    for(const auto& entry : fs::directory_iterator(options.data_folder))
      if(entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());

  md << "## Models of the data folder\n\n";
  md << "Meshes are sampled uniformly by area at " << options.number_of_points << " points (fixed seed); point sets are used as they are. "
        "On meshes, CGAL's `Mean_curvature_flow_skeletonization` (default settings, on the triangulated mesh) runs on the "
        "same model, and both skeletons' centredness is measured on the same sampled points. Topology is the raw "
        "C/E/J/L of the graph (every vertex of degree ≥ 3 is a junction); genus is that of the closed mesh "
        "(V − E + F), \"open\" for meshes with a boundary; \"L ≠ genus\" marks a skeleton whose independent cycles differ from it "
        "(`elephant.off` has three tiny handles that the visible shape does not show). Our columns are the same in every "
        "run; MCF's V/E, topology and centredness vary from run to run (214 to 248 vertices on knot.off over five runs of the same build), "
        "so compare them loosely.\n\n";
  print_row(md, {"model", "kind (genus)", "points", "ours: time (s)", "V/E", "C/E/J/L", "centredness",
                 "MCF: time (s)", "V/E", "C/E/J/L", "centredness"});
  print_row(md, {"---", "---", "---:", "---:", "---:", "---", "---:", "---:", "---:", "---", "---:"});
  std::vector<std::pair<fs::path, Model> > meshes;   // for the table of their vertices
  for(const fs::path& file : files)
  {
    const std::string ext = file.extension().string();
    if(ext != ".off" && ext != ".obj" && ext != ".ply" && ext != ".xyz" && ext != ".pwn" && ext != ".stl") continue;
    Model model;
    if(!read_model(file, options.number_of_points, model)) continue;
    run_model(md, options, file, model);
    if(model.is_mesh) meshes.emplace_back(file, std::move(model));
  }

  begin_table_of_ours(md, "Mesh vertices as points",
                      "The same meshes, each given as its own vertices: sparse and, on most models, far from uniform "
                      "(fine where the mesh is curved, coarse elsewhere). Topology and genus as above; centredness on the vertices.");
  for(const auto& [file, model] : meshes)
  {
    Points vertices;
    for(auto v : model.mesh.vertices()) vertices.push_back(model.mesh.point(v));
    print_row(md, our_cells(options, file.filename().string(), " vertices", "vertices", model, vertices));
  }

  if(options.sparse_points == 0) return;
  begin_table_of_ours(md, "Meshes sampled at " + std::to_string(options.sparse_points) + " points",
                      "The same meshes sampled as above, with fewer points: thin tubes are a few spacings thick. "
                      "Topology and genus as above; centredness on these samples.");
  for(const auto& [file, model] : meshes)
  {
    const Points samples = test_support::sample_mesh(model.mesh, options.sparse_points);
    const std::string count = std::to_string(options.sparse_points);
    print_row(md, our_cells(options, file.filename().string(), " at " + count + " points", count, model, samples));
  }
}

} // namespace

int main(int argc, char** argv)
{
  const Options options = parse_options(argc, argv);
  fs::create_directories(options.output_folder);

  std::ostringstream md;
  md << "# Quality results\n\n";
  md << "Produced by `benchmark/Point_set_skeletonization/bench_quality.cpp`. Reproduce from the repository root with\n\n";
  md << "```\ncmake -S . -B build-bench -DCMAKE_BUILD_TYPE=Release && cmake --build build-bench --target bench_quality\n";
  md << "build-bench/benchmark/Point_set_skeletonization/bench_quality DATA quality_results\n```\n\n"
        "where DATA is a folder of models of CGAL's data set (without it, the models bundled with the tests).\n\n";
  md << "Default `Parameters`, `Parallel_if_available_tag`; times are wall-clock seconds of the whole run "
        "(input checks to correspondence) on a shared 2-core machine, so they are indicative only. "
        "SVGs of every case are written to the output folder.\n\n";
  if(options.shapes) run_shape_suite(md, options);
  if(options.models) run_models(md, options);

  const std::string text = md.str();
  std::cout << text;
  std::ofstream(fs::path(options.output_folder) / "RESULTS.md") << text;
  return EXIT_SUCCESS;
}
