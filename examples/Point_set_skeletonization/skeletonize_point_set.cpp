// skeletonize_point_set: the command-line program of the package. It reads a point cloud
// (PLY, XYZ, OFF or PWN, with or without normals), extracts its curve skeleton and writes
// the skeleton and, on request, the intermediate results.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/Hybrid_feature_point_skeletonization.h>
#include <CGAL/Point_set_skeletonization/IO/read_point_set.h>
#include <CGAL/Point_set_skeletonization/IO/write_skeleton.h>
#include <CGAL/Point_set_skeletonization/version.h>
#include <CGAL/version_macros.h>

#include <boost/program_options.hpp>

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace po = boost::program_options;
namespace PSS = CGAL::Point_set_skeletonization;

typedef CGAL::Epick K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef CGAL::Point_set_3<Point, Vector> Point_set;
typedef CGAL::Hybrid_feature_point_skeletonization<Point_set> Skeletonization;

#ifndef PSS_SAMPLE_FILE
#define PSS_SAMPLE_FILE "data/ring_with_arms.xyz"
#endif

namespace {

struct Usage_error : std::runtime_error { using std::runtime_error::runtime_error; };

// One command-line option per setting: its name, its help (with the paper's symbol), its
// default (read from Parameters) and how a value given as text is applied. The setters of
// Parameters check the ranges (PSS::Invalid_parameter); the program only parses the text.
struct Setting
{
  std::string name, help, default_value;
  std::function<void(PSS::Parameters&, const std::string&)> apply;
  bool advanced = false;  // listed under "Advanced settings" in --help
};

template <class T> T parse_number(const std::string& name, const std::string& text)
{
  std::istringstream in(text);
  T value;
  if(!(in >> value) || !(in >> std::ws).eof()) throw Usage_error("--" + name + ": not a number: '" + text + "'");
  return value;
}

bool parse_bool(const std::string& name, const std::string& text)
{
  if(text == "true" || text == "1" || text == "on" || text == "yes") return true;
  if(text == "false" || text == "0" || text == "off" || text == "no") return false;
  throw Usage_error("--" + name + ": expected true or false, got '" + text + "'");
}

template <class E> std::string enum_name(const std::map<std::string, E>& names, E value)
{
  for(const auto& n : names) if(n.second == value) return n.first;
  return "?";
}

template <class E> E parse_enum(const std::string& name, const std::map<std::string, E>& names, const std::string& text)
{
  auto it = names.find(text);
  if(it == names.end())
  {
    std::string choices;
    for(const auto& n : names) choices += (choices.empty() ? "" : ", ") + n.first;
    throw Usage_error("--" + name + ": unknown value '" + text + "' (choose among " + choices + ")");
  }
  return it->second;
}

std::string text_of(double v) { std::ostringstream s; s << v; return s.str(); }
std::string text_of(std::size_t v) { return std::to_string(v); }

std::vector<Setting> settings()
{
  const PSS::Parameters d;
  std::vector<Setting> s;
  auto number = [&](const std::string& name, const std::string& help, double def,
                    std::function<void(PSS::Parameters&, double)> set)
  {
    s.push_back({name, help, text_of(def), [name, set](PSS::Parameters& p, const std::string& t) { set(p, parse_number<double>(name, t)); }});
  };
  auto count = [&](const std::string& name, const std::string& help, std::size_t def,
                   std::function<void(PSS::Parameters&, std::size_t)> set)
  {
    s.push_back({name, help, text_of(def), [name, set](PSS::Parameters& p, const std::string& t)
      {
        const long long v = parse_number<long long>(name, t);
        if(v < 0) throw Usage_error("--" + name + ": must not be negative");
        set(p, std::size_t(v));
      }});
  };
  auto flag = [&](const std::string& name, const std::string& help, bool def, std::function<void(PSS::Parameters&, bool)> set)
  {
    s.push_back({name, help, def ? "true" : "false", [name, set](PSS::Parameters& p, const std::string& t) { set(p, parse_bool(name, t)); }});
  };
  auto choice = [&](const std::string& name, const std::string& help, auto names, auto def, auto set)
  {
    std::string choices;
    for(const auto& n : names) choices += (choices.empty() ? "" : "|") + n.first;
    s.push_back({name, help + " (" + choices + ")", enum_name(names, def),
                 [name, names, set](PSS::Parameters& p, const std::string& t) { set(p, parse_enum(name, names, t)); }});
  };

  count("number-of-neighbors", "k (Table 1): region size and every k-NN of the method", d.number_of_neighbors(),
        [](PSS::Parameters& p, std::size_t v) { p.number_of_neighbors(v); });
  count("number-of-geometry-neighbors", "k-NN for PCA normals, MST orientation and jet fitting", d.number_of_geometry_neighbors(),
        [](PSS::Parameters& p, std::size_t v) { p.number_of_geometry_neighbors(v); });
  number("normal-smoothing-weight", "lambda, Eq. (2): weight of the normal Laplacian, in [0,2]", d.normal_smoothing_weight(),
         [](PSS::Parameters& p, double v) { p.normal_smoothing_weight(v); });
  number("opposite-normal-threshold", "theta, Sec. 4.3: cosine below which normals are opposite", d.opposite_normal_threshold(),
         [](PSS::Parameters& p, double v) { p.opposite_normal_threshold(v); });
  number("density-threshold", "tau, Eq. (4): density stop of region growing", d.density_threshold(),
         [](PSS::Parameters& p, double v) { p.density_threshold(v); });
  number("distance-weight", "omega(1), Sec. 5.1: weight of the distance slice", d.distance_weight(),
         [](PSS::Parameters& p, double v) { p.distance_weight(v); });
  number("normal-variation-weight", "omega(2), Sec. 5.1: weight of the normal slice", d.normal_variation_weight(),
         [](PSS::Parameters& p, double v) { p.normal_variation_weight(v); });
  number("curvature-weight", "omega(3), Sec. 5.1: weight of the curvature slice", d.curvature_weight(),
         [](PSS::Parameters& p, double v) { p.curvature_weight(v); });
  number("pruning-threshold", "alpha, Sec. 6.1: branch length / skeleton diameter below which it is pruned", d.pruning_threshold(),
         [](PSS::Parameters& p, double v) { p.pruning_threshold(v); });
  choice("frame", "frame of the distance field substitution, Sec. 4.1",
         std::map<std::string, PSS::Frame>{{"principal-axes", PSS::Frame::Principal_axes}, {"world-aabb", PSS::Frame::World_AABB}, {"optimal-obb", PSS::Frame::Optimal_OBB}},
         d.frame(), [](PSS::Parameters& p, PSS::Frame v) { p.frame(v); });
  choice("normal-optimization", "solution of Eq. (2)-(3), Sec. 4.2",
         std::map<std::string, PSS::Normal_optimization>{{"coupled", PSS::Normal_optimization::Coupled}, {"local", PSS::Normal_optimization::Local}, {"none", PSS::Normal_optimization::None}},
         d.normal_optimization(), [](PSS::Parameters& p, PSS::Normal_optimization v) { p.normal_optimization(v); });
  choice("relevant-point-rule", "condition (3) of Sec. 4.3",
         std::map<std::string, PSS::Relevant_point_rule>{{"ray-tube", PSS::Relevant_point_rule::Ray_tube}, {"paper-nearest", PSS::Relevant_point_rule::Paper_nearest}},
         d.relevant_point_rule(), [](PSS::Parameters& p, PSS::Relevant_point_rule v) { p.relevant_point_rule(v); });
  number("tube-radius-factor", "rho / h: radius of the ray tube in average spacings", d.tube_radius_factor(),
         [](PSS::Parameters& p, double v) { p.tube_radius_factor(v); });
  choice("centroid-rule", "where a centroid lies, Sec. 4.3",
         std::map<std::string, PSS::Centroid_rule>{{"shift", PSS::Centroid_rule::Shift}, {"midpoint", PSS::Centroid_rule::Midpoint}},
         d.centroid_rule(), [](PSS::Parameters& p, PSS::Centroid_rule v) { p.centroid_rule(v); });
  number("facet-dead-zone", "epsilon_f: normal components below it give no relevant facet (Prop. 1)", d.facet_dead_zone(),
         [](PSS::Parameters& p, double v) { p.facet_dead_zone(v); });
  number("long-pair-factor", "gamma, Sec. 4.3: reject pairs longer than gamma x the local mean", d.long_pair_factor(),
         [](PSS::Parameters& p, double v) { p.long_pair_factor(v); });
  number("long-pair-gap-factor", "a long pair up to this x the local mean still fills a gap between centroids (0: off)",
         d.long_pair_gap_factor(), [](PSS::Parameters& p, double v) { p.long_pair_gap_factor(v); });
  number("ball-ratio", "beta: reject centroids closer to the surface than beta x step (0: off)", d.ball_ratio(),
         [](PSS::Parameters& p, double v) { p.ball_ratio(v); });
  number("max-chord-angle", "largest angle (degrees) between a chord and the normal at its relevant point (180: off)", d.max_chord_angle(),
         [](PSS::Parameters& p, double v) { p.max_chord_angle(v); });
  number("object-link-factor", "links between points of one object are shorter than this x their spacing",
       d.object_link_factor(), [](PSS::Parameters& p, double v) { p.object_link_factor(v); });
  const std::size_t first_advanced = s.size();
  count("orientation-step", "n > 1: from 10 000 points on, CGAL's MST orients every n-th point, propagation the rest",
        d.orientation_step(), [](PSS::Parameters& p, std::size_t v) { p.orientation_step(v); });
  count("max-orientation-points", "points oriented by CGAL's MST; beyond, a spread subset and propagation",
        d.max_orientation_points(), [](PSS::Parameters& p, std::size_t v) { p.max_orientation_points(v); });
  count("max-relevant-point-visits", "points visited at most by one nearest-first search", d.max_relevant_point_visits(),
        [](PSS::Parameters& p, std::size_t v) { p.max_relevant_point_visits(v); });
  count("max-spectral-points", "m_max: centroids clustered at most (farthest-point subsample beyond)", d.max_spectral_points(),
        [](PSS::Parameters& p, std::size_t v) { p.max_spectral_points(v); });
  for(std::size_t i = first_advanced; i < s.size(); ++i) s[i].advanced = true;
  choice("tensor-reading", "decomposition of the affinity tensor, Sec. 5.1",
         std::map<std::string, PSS::Tensor_reading>{{"slices", PSS::Tensor_reading::Slices}, {"mode1-unfolding", PSS::Tensor_reading::Mode1_unfolding}},
         d.tensor_reading(), [](PSS::Parameters& p, PSS::Tensor_reading v) { p.tensor_reading(v); });
  choice("eigengap-rule", "choice of K from the spectrum, Sec. 5.1",
         std::map<std::string, PSS::Eigengap_rule>{{"largest-gap", PSS::Eigengap_rule::Largest_gap}, {"paper-second-difference", PSS::Eigengap_rule::Paper_second_difference}},
         d.eigengap_rule(), [](PSS::Parameters& p, PSS::Eigengap_rule v) { p.eigengap_rule(v); });
  number("distance-sigma-ratio", "sigma(1) / mean distance: width of the distance kernel, Sec. 5.1 (1: paper)", d.distance_sigma_ratio(),
         [](PSS::Parameters& p, double v) { p.distance_sigma_ratio(v); });
  count("min-clusters", "K_min: fewest spectral clusters", d.min_clusters(), [](PSS::Parameters& p, std::size_t v) { p.min_clusters(v); });
  count("max-clusters", "K_max: most spectral clusters", d.max_clusters(), [](PSS::Parameters& p, std::size_t v) { p.max_clusters(v); });
  count("kmeans-restarts", "k-means++ restarts", d.kmeans_restarts(), [](PSS::Parameters& p, std::size_t v) { p.kmeans_restarts(v); });
  count("random-seed", "seed of every random choice", d.random_seed(), [](PSS::Parameters& p, std::size_t v) { p.random_seed(static_cast<unsigned int>(v)); });
  choice("region-seed-rule", "start of region growing, Sec. 5.2",
         std::map<std::string, PSS::Region_seed_rule>{{"principal-axis", PSS::Region_seed_rule::Principal_axis}, {"max-z", PSS::Region_seed_rule::Max_z}},
         d.region_seed_rule(), [](PSS::Parameters& p, PSS::Region_seed_rule v) { p.region_seed_rule(v); });
  choice("region-growing-stop", "when region growing stops, Sec. 5.2",
         std::map<std::string, PSS::Region_growing_stop>{{"spacing", PSS::Region_growing_stop::Spacing}, {"density", PSS::Region_growing_stop::Density}},
         d.region_growing_stop(), [](PSS::Parameters& p, PSS::Region_growing_stop v) { p.region_growing_stop(v); });
  number("skeletal-point-spacing", "spacing of skeletal points in local radii (spacing stop)", d.skeletal_point_spacing(),
         [](PSS::Parameters& p, double v) { p.skeletal_point_spacing(v); });
  count("min-regions-per-pass", "a region-growing pass giving fewer regions is not started (0: paper)", d.min_regions_per_pass(),
        [](PSS::Parameters& p, std::size_t v) { p.min_regions_per_pass(v); });
  choice("pruning-rule", "which branches are pruned, Sec. 6.1",
         std::map<std::string, PSS::Pruning_rule>{{"terminal-branches", PSS::Pruning_rule::Terminal_branches}, {"paper", PSS::Pruning_rule::Paper}},
         d.pruning_rule(), [](PSS::Parameters& p, PSS::Pruning_rule v) { p.pruning_rule(v); });
  flag("prune-needs-junction", "prune only branches that end at a junction", d.prune_needs_junction(),
       [](PSS::Parameters& p, bool v) { p.prune_needs_junction(v); });
  flag("prune-inside-tubes", "remove branches whose tip lies inside the tube of another part", d.prune_inside_tubes(),
       [](PSS::Parameters& p, bool v) { p.prune_inside_tubes(v); });
  flag("complete-thin-parts", "give the parts that the skeleton does not reach (thin branches) a skeleton of their own", d.complete_thin_parts(),
       [](PSS::Parameters& p, bool v) { p.complete_thin_parts(v); });
  choice("skeleton-method", "how the skeleton is made: the paper's feature points, level sets of geodesic distance (thin parts, one-sided scans), or automatic: level sets where the paper's pairing fails",
         std::map<std::string, PSS::Skeleton_method>{{"automatic", PSS::Skeleton_method::Automatic}, {"feature-points", PSS::Skeleton_method::Feature_points}, {"level-sets", PSS::Skeleton_method::Level_sets}},
         d.skeleton_method(), [](PSS::Parameters& p, PSS::Skeleton_method v) { p.skeleton_method(v); });
  flag("close-loops", "form loops, Sec. 6.4", d.close_loops(), [](PSS::Parameters& p, bool v) { p.close_loops(v); });
  flag("surface-fallback", "a thin or open shape without any centroid still gets a skeleton (the means of the points around the feature points)",
       d.surface_fallback(), [](PSS::Parameters& p, bool v) { p.surface_fallback(v); });
  number("loop-distance-factor", "Sec. 6.4: join endpoints closer than this x the local mean edge length", d.loop_distance_factor(),
         [](PSS::Parameters& p, double v) { p.loop_distance_factor(v); });
  s.push_back({"expected-genus", "genus of the shape if known, -1 if unknown (Sec. 6.4)", std::to_string(d.expected_genus()),
               [](PSS::Parameters& p, const std::string& t) { p.expected_genus(parse_number<int>("expected-genus", t)); }});
  count("smoothing-passes", "passes of the smoothing of Eq. (5)", d.smoothing_passes(), [](PSS::Parameters& p, std::size_t v) { p.smoothing_passes(v); });
  count("min-points", "inputs with fewer points are rejected (at least 20)", d.min_points(),
        [](PSS::Parameters& p, std::size_t v) { p.min_points(v); });
  choice("point-smoothing", "jet smoothing of the points: automatic (when the noise level exceeds 0.45 spacings), always or never",
         std::map<std::string, PSS::Point_smoothing>{{"automatic", PSS::Point_smoothing::Automatic}, {"always", PSS::Point_smoothing::Always}, {"never", PSS::Point_smoothing::Never}},
         d.point_smoothing(), [](PSS::Parameters& p, PSS::Point_smoothing v) { p.point_smoothing(v); });
  number("outlier-ratio", "points whose outlier score exceeds this x the median score are left out (0: keep all)",
         d.outlier_ratio(), [](PSS::Parameters& p, double v) { p.outlier_ratio(v); });
  return s;
}

// A progress bar on stderr, drawn only when stderr is a terminal.
class Progress_bar
{
public:
  Progress_bar() : m_enabled(isatty(STDERR_FILENO) != 0) {}
  bool operator()(double fraction)
  {
    if(!m_enabled) return true;
    const int width = 40, filled = int(fraction * width + 0.5);
    std::cerr << "\r[" << std::string(std::size_t(filled), '#') << std::string(std::size_t(width - filled), ' ') << "] "
              << std::setw(3) << int(fraction * 100 + 0.5) << "%" << std::flush;
    return true;
  }
  void finish() { if(m_enabled) std::cerr << "\r" << std::string(50, ' ') << "\r" << std::flush; }
private:
  bool m_enabled;
};

bool write_output(const std::string& path, const std::function<bool(std::ostream&)>& writer)
{
  if(!PSS::IO::write_file_atomically(path, writer))
  {
    std::cerr << "error: cannot write '" << path << "'" << std::endl;
    return false;
  }
  std::cout << "wrote " << path << std::endl;
  return true;
}

std::string base_name(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

void print_statistics(const PSS::Statistics& st)
{
  std::cout << "stage                  seconds\n";
  double total = 0;
  for(const auto& s : st.stage_seconds)
  {
    std::cout << "  " << std::left << std::setw(20) << s.first << std::right << std::fixed << std::setprecision(3)
              << std::setw(8) << s.second << "\n";
    total += s.second;
  }
  std::cout << "  " << std::left << std::setw(20) << "total" << std::right << std::setw(8) << total << std::defaultfloat << "\n";
  std::cout << "points " << st.input_points << " (merged duplicates " << st.merged_duplicates << ", outliers " << st.outliers
            << "), spacing " << st.average_spacing << ", noise level " << st.noise_level << " spacings"
            << (st.points_smoothed ? " (points smoothed)" : "") << "\n"
            << "normals: " << (st.normals_from_input ? (st.input_normals_reoriented ? "from the input, oriented again" : "from the input") : "estimated")
            << ", unoriented " << st.unoriented_normals << ", flipped at seams " << st.orientation_seam_flips
            << ", optimisation kept " << st.optimization_kept << "\n"
            << "feature points " << st.feature_points << " (distance " << st.distance_feature_points << ", curvature " << st.curvature_feature_points << ")\n"
            << "pairs: on ray " << st.pairs_on_ray << ", fallback " << st.pairs_fallback << ", no facet " << st.pairs_without_facet
            << ", no relevant point " << st.pairs_without_relevant_point << "; long pairs kept in gaps " << st.pairs_kept_in_gaps
            << "; rejected long " << st.pairs_rejected_long
            << ", skewed " << st.pairs_rejected_skewed << ", outside " << st.pairs_rejected_outside
            << ", ball " << st.pairs_rejected_ball << "\n"
            << "centroids " << st.centroids << "\n"
            << (st.level_sets ? "level sets: pieces " + std::to_string(st.level_set_pieces) + " (fronts cut " +
                                std::to_string(st.level_set_fronts_cut) + "), cycles kept " +
                                std::to_string(st.level_set_cycles) + ", removed " + std::to_string(st.level_set_cycles_removed) +
                                ", spurs removed " + std::to_string(st.level_set_spurs) + "\n" : std::string())
            << "spectral clusters K = " << st.spectral_clusters << ", groups " << st.groups
            << (st.spectral_subsampled ? " (subsampled)" : "") << ", skeletal points " << st.skeletal_points << "\n"
            << "graph: pruned branches " << st.pruned_branches << ", inside other tubes " << st.tube_pruned_branches
            << ", thin parts added " << st.thin_parts_added
            << ", merged junctions " << st.merged_junctions
            << ", loops added " << st.loops_added << ", smoothed vertices " << st.smoothed_vertices << "\n"
            << "skeleton: " << st.skeleton_vertices << " vertices, " << st.skeleton_edges << " edges, "
            << st.skeleton_components << " component(s), " << st.objects << " object(s)" << std::endl;
}

} // namespace

int main(int argc, char** argv)
{
  const std::vector<Setting> all_settings = settings();
  po::options_description general("Usage: skeletonize_point_set [options] [input]\n"
                                  "Extracts the curve skeleton of a point cloud (PLY, XYZ, OFF, PWN).\n"
                                  "Without input, runs on the bundled sample.\n\nOptions");
  general.add_options()
    ("help,h", "print this help")
    ("version", "print the versions of the package and of CGAL")
    ("input", po::value<std::string>(), "input point cloud")
    ("output,o", po::value<std::string>()->default_value("skeleton.ply"), "skeleton as PLY: vertices x y z radius, edges vertex1 vertex2")
    ("polylines", po::value<std::string>(), "skeleton as CGAL polylines (.polylines.txt)")
    ("correspondence", po::value<std::string>(), "input points as PLY with the int property skeleton_vertex")
    ("svg", po::value<std::string>(), "picture of the points and the skeleton in three views")
    ("centroids", po::value<std::string>(), "cross-section centroids as PLY (x y z radius)")
    ("features", po::value<std::string>(), "hybrid feature points as PLY (x y z nx ny nz kind), with optimised normals")
    ("skeletal-points", po::value<std::string>(), "skeletal points as PLY (x y z radius group)")
    ("ignore-normals", "estimate the normals even when the file has some")
    ("paper-mode", "select every literal rule of the paper (explicit settings still apply)");
  po::options_description algorithm("Algorithm settings (default in parentheses)");
  po::options_description advanced("Advanced settings: caps on the work and memory of single stages");
  for(const Setting& s : all_settings)
    (s.advanced ? advanced : algorithm).add_options()(s.name.c_str(), po::value<std::string>()->default_value(s.default_value), s.help.c_str());
  po::options_description all;
  all.add(general).add(algorithm).add(advanced);
  po::positional_options_description positional;
  positional.add("input", 1);

  po::variables_map vm;
  PSS::Parameters options;
  try
  {
    po::store(po::command_line_parser(argc, argv).options(all).positional(positional).run(), vm);
    po::notify(vm);
    if(vm.count("help")) { std::cout << all << std::endl; return EXIT_SUCCESS; }
    if(vm.count("version"))
    {
      std::cout << "skeletonize_point_set " << POINT_SET_SKELETONIZATION_VERSION_STRING << " (Point_set_skeletonization), built with CGAL "
                << CGAL_VERSION_MAJOR << "." << CGAL_VERSION_MINOR << std::endl;
      return EXIT_SUCCESS;
    }
    if(vm.count("paper-mode")) options = PSS::Parameters::paper_mode();
    for(const Setting& s : all_settings)
    {
      if(vm[s.name].defaulted()) continue;
      try { s.apply(options, vm[s.name].as<std::string>()); }
      catch(const PSS::Invalid_parameter& e) { throw Usage_error("--" + s.name + ": " + e.what()); }
    }
  }
  catch(const std::exception& e)
  {
    std::cerr << "error: " << e.what() << "\n(see --help)" << std::endl;
    return EXIT_FAILURE;
  }

  const std::string input = vm.count("input") ? vm["input"].as<std::string>() : std::string(PSS_SAMPLE_FILE);
  Point_set points;
  {
    std::ifstream probe(input, std::ios::binary);
    if(!probe) { std::cerr << "error: cannot open '" << input << "'" << std::endl; return EXIT_FAILURE; }
  }
  // not CGAL::IO::read_point_set(): CGAL 5.5's PLY reader crashes on some malformed headers
  std::string read_error;
  if(!PSS::IO::read_point_set(input, points, read_error))
  {
    std::cerr << "error: cannot read '" << input << "': " << read_error << std::endl;
    return EXIT_FAILURE;
  }
  if(points.has_garbage()) points.collect_garbage();
  if(points.empty()) { std::cerr << "error: '" << input << "' holds no point" << std::endl; return EXIT_FAILURE; }
  std::cout << "read " << points.size() << " points from " << input
            << (points.has_normal_map() ? " (with normals)" : "") << std::endl;

  Skeletonization skeletonization(points);
  skeletonization.set_options(options);
  const bool use_normals = points.has_normal_map() && !vm.count("ignore-normals");
  if(use_normals) skeletonization.set_input_normals(points.normal_map());
  Progress_bar progress;
  skeletonization.set_callback(std::ref(progress));

  Skeletonization::Skeleton skeleton;
  try
  {
    skeletonization(skeleton);
  }
  catch(const PSS::Invalid_input& e)
  {
    progress.finish();
    if(e.code() == PSS::Invalid_input::No_skeleton) print_statistics(skeletonization.statistics());
    std::cerr << "error: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
  catch(const std::exception& e)
  {
    progress.finish();
    std::cerr << "error: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
  progress.finish();

  const PSS::Statistics& st = skeletonization.statistics();
  print_statistics(st);
  if(st.thin_part_warning)
    std::cerr << "warning: the shape has thin or flat parts, or is an open scan (" << st.thin_pairs
              << " pairs shorter than 3 point spacings, " << st.pairs_without_relevant_point << " of "
              << st.feature_points << " feature points without an opposite side)"
              << (st.level_sets ? ": the skeleton was made from level sets" : ": the skeleton is unreliable there")
              << std::endl;
  if(st.surface_fallback)
    std::cerr << "warning: no cross-section centroid: the skeleton joins the means of the points around the feature "
                 "points, it spans the thin part rather than following its cross-sections" << std::endl;

  bool ok = write_output(vm["output"].as<std::string>(), [&](std::ostream& os) { return PSS::IO::write_PLY(os, skeleton); });
  if(vm.count("polylines"))
    ok = write_output(vm["polylines"].as<std::string>(), [&](std::ostream& os) { return PSS::IO::write_polylines(os, skeleton); }) && ok;
  if(vm.count("correspondence"))
    ok = write_output(vm["correspondence"].as<std::string>(), [&](std::ostream& os)
         { return PSS::IO::write_correspondence_PLY(os, points, points.point_map(), skeleton); }) && ok;
  if(vm.count("svg"))
  {
    std::ostringstream caption;
    caption << base_name(input) << ": " << points.size() << " points, skeleton of " << boost::num_vertices(skeleton)
            << " vertices and " << boost::num_edges(skeleton) << " edges";
    ok = write_output(vm["svg"].as<std::string>(), [&](std::ostream& os)
         { return PSS::IO::write_SVG(os, points, points.point_map(), skeleton, caption.str()); }) && ok;
  }
  if(vm.count("centroids"))
    ok = write_output(vm["centroids"].as<std::string>(), [&](std::ostream& os)
    {
      os << "ply\nformat ascii 1.0\nelement vertex " << skeletonization.number_of_centroids()
         << "\nproperty double x\nproperty double y\nproperty double z\nproperty double radius\nend_header\n" << std::setprecision(17);
      for(std::size_t c = 0; c < skeletonization.number_of_centroids(); ++c)
        os << skeletonization.centroid(c) << " " << skeletonization.centroid_radius(c) << "\n";
      return bool(os);
    }) && ok;
  if(vm.count("features"))
    ok = write_output(vm["features"].as<std::string>(), [&](std::ostream& os)
    {
      os << "ply\nformat ascii 1.0\nelement vertex " << skeletonization.number_of_feature_points()
         << "\nproperty double x\nproperty double y\nproperty double z\nproperty double nx\nproperty double ny\nproperty double nz\n"
            "property int kind\nend_header\n" << std::setprecision(17);
      for(std::size_t f = 0; f < skeletonization.number_of_feature_points(); ++f)
      {
        const std::size_t i = skeletonization.feature_point(f);
        os << points.point(points.begin()[std::ptrdiff_t(i)]) << " " << skeletonization.optimized_normal(i) << " "
           << skeletonization.feature_point_kinds(f) << "\n";
      }
      return bool(os);
    }) && ok;
  if(vm.count("skeletal-points"))
    ok = write_output(vm["skeletal-points"].as<std::string>(), [&](std::ostream& os)
    {
      os << "ply\nformat ascii 1.0\nelement vertex " << skeletonization.number_of_skeletal_points()
         << "\nproperty double x\nproperty double y\nproperty double z\nproperty double radius\nproperty int group\nend_header\n"
         << std::setprecision(17);
      for(std::size_t s = 0; s < skeletonization.number_of_skeletal_points(); ++s)
        os << skeletonization.skeletal_point(s) << " " << skeletonization.skeletal_point_radius(s) << " "
           << skeletonization.skeletal_point_group(s) << "\n";
      return bool(os);
    }) && ok;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
