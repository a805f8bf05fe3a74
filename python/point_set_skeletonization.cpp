// The Python module point_set_skeletonization: CGAL::Hybrid_feature_point_skeletonization
// for numpy arrays. Points go in as an (n, 3) array, the skeleton comes out as arrays; the
// input is a Point_set_3, as in the program skeletonize_point_set, so that both give the
// same skeleton.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Hybrid_feature_point_skeletonization.h>
#include <CGAL/exceptions.h>

#include <pybind11/pybind11.h>
#include <pybind11/numpy.h>

#include <climits>
#include <cmath>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace py = pybind11;
namespace PSS = CGAL::Point_set_skeletonization;

namespace {

typedef CGAL::Epick K;
typedef CGAL::Point_set_3<K::Point_3, K::Vector_3> Point_set;
typedef PSS::Parameters Parameters;

// ---------------------------------------------------------------------------------------
// Settings: one keyword argument per setting of Parameters, under the same name.

template <class E> struct Enum_names;
#define PSS_ENUM_NAMES(E, ...) \
  template <> struct Enum_names<PSS::E> { \
    static const std::vector<std::pair<const char*, PSS::E> >& get() { \
      static const std::vector<std::pair<const char*, PSS::E> > names = {__VA_ARGS__}; \
      return names; } };
PSS_ENUM_NAMES(Frame, {"Principal_axes", PSS::Frame::Principal_axes}, {"World_AABB", PSS::Frame::World_AABB},
               {"Optimal_OBB", PSS::Frame::Optimal_OBB})
PSS_ENUM_NAMES(Normal_optimization, {"Coupled", PSS::Normal_optimization::Coupled},
               {"Local", PSS::Normal_optimization::Local}, {"None", PSS::Normal_optimization::None})
PSS_ENUM_NAMES(Relevant_point_rule, {"Ray_tube", PSS::Relevant_point_rule::Ray_tube},
               {"Paper_nearest", PSS::Relevant_point_rule::Paper_nearest})
PSS_ENUM_NAMES(Centroid_rule, {"Shift", PSS::Centroid_rule::Shift}, {"Midpoint", PSS::Centroid_rule::Midpoint})
PSS_ENUM_NAMES(Tensor_reading, {"Slices", PSS::Tensor_reading::Slices},
               {"Mode1_unfolding", PSS::Tensor_reading::Mode1_unfolding})
PSS_ENUM_NAMES(Eigengap_rule, {"Largest_gap", PSS::Eigengap_rule::Largest_gap},
               {"Paper_second_difference", PSS::Eigengap_rule::Paper_second_difference})
PSS_ENUM_NAMES(Region_seed_rule, {"Principal_axis", PSS::Region_seed_rule::Principal_axis},
               {"Max_z", PSS::Region_seed_rule::Max_z})
PSS_ENUM_NAMES(Region_growing_stop, {"Spacing", PSS::Region_growing_stop::Spacing},
               {"Density", PSS::Region_growing_stop::Density})
PSS_ENUM_NAMES(Pruning_rule, {"Terminal_branches", PSS::Pruning_rule::Terminal_branches},
               {"Paper", PSS::Pruning_rule::Paper})
PSS_ENUM_NAMES(Skeleton_method, {"Automatic", PSS::Skeleton_method::Automatic},
               {"Feature_points", PSS::Skeleton_method::Feature_points}, {"Level_sets", PSS::Skeleton_method::Level_sets})
PSS_ENUM_NAMES(Point_smoothing, {"Automatic", PSS::Point_smoothing::Automatic},
               {"Always", PSS::Point_smoothing::Always}, {"Never", PSS::Point_smoothing::Never})
#undef PSS_ENUM_NAMES

std::string type_name(py::handle value) { return py::str(py::type::handle_of(value).attr("__name__")); }

bool is_bool(py::handle value)
{
  return PyBool_Check(value.ptr()) || py::isinstance(value, py::module_::import("numpy").attr("bool_"));
}

// Python ints and numpy integers (anything with __index__), never bools.
long long to_integer(const std::string& name, py::handle value, long long lo, long long hi)
{
  if(is_bool(value) || !PyIndex_Check(value.ptr()))
    throw py::type_error(name + ": expected an integer, got " + type_name(value));
  const py::int_ number = py::reinterpret_steal<py::int_>(PyNumber_Index(value.ptr()));
  if(!number) throw py::error_already_set();
  int overflow = 0;
  const long long v = PyLong_AsLongLongAndOverflow(number.ptr(), &overflow);
  if(overflow != 0 || v < lo || v > hi)
    throw py::value_error(name + ": " + std::string(py::repr(number)) + " is out of range [" +
                          std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

template <class T> T from_python(const std::string& name, py::handle value);

template <> std::size_t from_python<std::size_t>(const std::string& name, py::handle value)
{ return std::size_t(to_integer(name, value, 0, LLONG_MAX)); }

template <> unsigned int from_python<unsigned int>(const std::string& name, py::handle value)
{ return static_cast<unsigned int>(to_integer(name, value, 0, UINT_MAX)); }

template <> int from_python<int>(const std::string& name, py::handle value)
{ return int(to_integer(name, value, INT_MIN, INT_MAX)); }

template <> double from_python<double>(const std::string& name, py::handle value)
{
  if(is_bool(value) || PyUnicode_Check(value.ptr()) || PyBytes_Check(value.ptr()))
    throw py::type_error(name + ": expected a number, got " + type_name(value));
  const double v = PyFloat_AsDouble(value.ptr());
  if(v == -1.0 && PyErr_Occurred())
  {
    PyErr_Clear();
    throw py::type_error(name + ": expected a number, got " + type_name(value));
  }
  return v;
}

template <> bool from_python<bool>(const std::string& name, py::handle value)
{
  if(!is_bool(value)) throw py::type_error(name + ": expected True or False, got " + type_name(value));
  return PyObject_IsTrue(value.ptr()) == 1;
}

template <class E> E from_enum_name(const std::string& name, py::handle value)
{
  const auto& names = Enum_names<E>::get();
  std::string choices;
  for(const auto& n : names) choices += (choices.empty() ? "'" : ", '") + std::string(n.first) + "'";
  if(!PyUnicode_Check(value.ptr()))
    throw py::type_error(name + ": expected one of " + choices + ", got " + type_name(value));
  const std::string text = value.cast<std::string>();
  for(const auto& n : names)
    if(text == n.first) return n.second;
  throw py::value_error(name + ": unknown value '" + text + "' (choose among " + choices + ")");
}

template <class T> py::object to_python(T v) { return py::cast(v); }

template <class E> py::object enum_to_python(E v)
{
  for(const auto& n : Enum_names<E>::get())
    if(n.second == v) return py::str(n.first);
  throw std::logic_error("an enumerator without a name");
}

struct Setting
{
  std::string name;
  std::function<void(Parameters&, py::handle)> set;
  std::function<py::object(const Parameters&)> get;
};

// A setting whose getter and setter are the overloads of one member of Parameters.
template <class T>
Setting value_setting(const std::string& name, T (Parameters::*get)() const, Parameters& (Parameters::*set)(T))
{
  return {name, [name, set](Parameters& p, py::handle v) { (p.*set)(from_python<T>(name, v)); },
          [get](const Parameters& p) { return to_python((p.*get)()); }};
}

template <class E>
Setting enum_setting(const std::string& name, E (Parameters::*get)() const, Parameters& (Parameters::*set)(E))
{
  return {name, [name, set](Parameters& p, py::handle v) { (p.*set)(from_enum_name<E>(name, v)); },
          [get](const Parameters& p) { return enum_to_python((p.*get)()); }};
}

const std::vector<Setting>& settings()
{
  typedef Parameters P;
  static const std::vector<Setting> all = {
    value_setting<std::size_t>("number_of_neighbors", &P::number_of_neighbors, &P::number_of_neighbors),
    value_setting<double>("normal_smoothing_weight", &P::normal_smoothing_weight, &P::normal_smoothing_weight),
    value_setting<double>("opposite_normal_threshold", &P::opposite_normal_threshold, &P::opposite_normal_threshold),
    value_setting<double>("density_threshold", &P::density_threshold, &P::density_threshold),
    value_setting<double>("distance_weight", &P::distance_weight, &P::distance_weight),
    value_setting<double>("normal_variation_weight", &P::normal_variation_weight, &P::normal_variation_weight),
    value_setting<double>("curvature_weight", &P::curvature_weight, &P::curvature_weight),
    value_setting<double>("pruning_threshold", &P::pruning_threshold, &P::pruning_threshold),
    value_setting<std::size_t>("number_of_geometry_neighbors", &P::number_of_geometry_neighbors, &P::number_of_geometry_neighbors),
    enum_setting<PSS::Frame>("frame", &P::frame, &P::frame),
    enum_setting<PSS::Normal_optimization>("normal_optimization", &P::normal_optimization, &P::normal_optimization),
    enum_setting<PSS::Relevant_point_rule>("relevant_point_rule", &P::relevant_point_rule, &P::relevant_point_rule),
    value_setting<double>("tube_radius_factor", &P::tube_radius_factor, &P::tube_radius_factor),
    enum_setting<PSS::Centroid_rule>("centroid_rule", &P::centroid_rule, &P::centroid_rule),
    value_setting<double>("facet_dead_zone", &P::facet_dead_zone, &P::facet_dead_zone),
    value_setting<double>("long_pair_factor", &P::long_pair_factor, &P::long_pair_factor),
    value_setting<double>("long_pair_gap_factor", &P::long_pair_gap_factor, &P::long_pair_gap_factor),
    value_setting<double>("ball_ratio", &P::ball_ratio, &P::ball_ratio),
    value_setting<double>("max_chord_angle", &P::max_chord_angle, &P::max_chord_angle),
    value_setting<std::size_t>("max_relevant_point_visits", &P::max_relevant_point_visits, &P::max_relevant_point_visits),
    value_setting<std::size_t>("orientation_step", &P::orientation_step, &P::orientation_step),
    value_setting<std::size_t>("max_orientation_points", &P::max_orientation_points, &P::max_orientation_points),
    value_setting<double>("object_link_factor", &P::object_link_factor, &P::object_link_factor),
    enum_setting<PSS::Tensor_reading>("tensor_reading", &P::tensor_reading, &P::tensor_reading),
    enum_setting<PSS::Eigengap_rule>("eigengap_rule", &P::eigengap_rule, &P::eigengap_rule),
    value_setting<double>("distance_sigma_ratio", &P::distance_sigma_ratio, &P::distance_sigma_ratio),
    value_setting<std::size_t>("min_clusters", &P::min_clusters, &P::min_clusters),
    value_setting<std::size_t>("max_clusters", &P::max_clusters, &P::max_clusters),
    value_setting<std::size_t>("max_spectral_points", &P::max_spectral_points, &P::max_spectral_points),
    value_setting<std::size_t>("kmeans_restarts", &P::kmeans_restarts, &P::kmeans_restarts),
    value_setting<unsigned int>("random_seed", &P::random_seed, &P::random_seed),
    enum_setting<PSS::Region_seed_rule>("region_seed_rule", &P::region_seed_rule, &P::region_seed_rule),
    enum_setting<PSS::Region_growing_stop>("region_growing_stop", &P::region_growing_stop, &P::region_growing_stop),
    value_setting<double>("skeletal_point_spacing", &P::skeletal_point_spacing, &P::skeletal_point_spacing),
    value_setting<std::size_t>("min_regions_per_pass", &P::min_regions_per_pass, &P::min_regions_per_pass),
    enum_setting<PSS::Pruning_rule>("pruning_rule", &P::pruning_rule, &P::pruning_rule),
    value_setting<bool>("prune_needs_junction", &P::prune_needs_junction, &P::prune_needs_junction),
    value_setting<bool>("prune_inside_tubes", &P::prune_inside_tubes, &P::prune_inside_tubes),
    value_setting<bool>("complete_thin_parts", &P::complete_thin_parts, &P::complete_thin_parts),
    enum_setting<PSS::Skeleton_method>("skeleton_method", &P::skeleton_method, &P::skeleton_method),
    value_setting<bool>("close_loops", &P::close_loops, &P::close_loops),
    value_setting<bool>("surface_fallback", &P::surface_fallback, &P::surface_fallback),
    value_setting<double>("loop_distance_factor", &P::loop_distance_factor, &P::loop_distance_factor),
    value_setting<int>("expected_genus", &P::expected_genus, &P::expected_genus),
    value_setting<std::size_t>("smoothing_passes", &P::smoothing_passes, &P::smoothing_passes),
    value_setting<double>("outlier_ratio", &P::outlier_ratio, &P::outlier_ratio),
    enum_setting<PSS::Point_smoothing>("point_smoothing", &P::point_smoothing, &P::point_smoothing),
    // as in the program: with fewer than 20 the input checks themselves would not be safe
    {"min_points",
     [](Parameters& p, py::handle v)
     {
       const std::size_t n = from_python<std::size_t>("min_points", v);
       if(n < 20) throw py::value_error("min_points: at least 20, got " + std::to_string(n));
       p.min_points(n);
     },
     [](const Parameters& p) { return to_python(p.min_points()); }}
  };
  return all;
}

// The settings of the keyword arguments: paper_mode=True starts from Parameters::paper_mode(),
// every other given setting then applies, whatever the order of the arguments.
Parameters parameters_from(const py::dict& kwargs)
{
  Parameters p;
  if(kwargs.contains("paper_mode") && from_python<bool>("paper_mode", kwargs["paper_mode"]))
    p = Parameters::paper_mode();
  for(const auto& item : kwargs)
  {
    const std::string name = py::str(item.first);
    if(name == "paper_mode") continue;
    const Setting* setting = nullptr;
    for(const Setting& s : settings())
      if(s.name == name) { setting = &s; break; }
    if(setting == nullptr)
      throw py::type_error("skeletonize() got an unexpected keyword argument '" + name +
                           "' (default_settings() lists the settings)");
    try
    {
      setting->set(p, item.second);
    }
    catch(const std::invalid_argument& e)  // the setters' checks
    {
      throw py::value_error(name + ": " + e.what());
    }
    catch(const CGAL::Precondition_exception&)  // CGAL's preconditions of builds without NDEBUG
    {
      throw py::value_error(name + ": value out of range: " + std::string(py::repr(item.second)));
    }
  }
  return p;
}

py::dict default_settings(bool paper_mode)
{
  const Parameters p = paper_mode ? Parameters::paper_mode() : Parameters();
  py::dict d;
  for(const Setting& s : settings()) d[py::str(s.name)] = s.get(p);
  return d;
}

// ---------------------------------------------------------------------------------------
// Arrays

typedef py::array_t<double, py::array::c_style | py::array::forcecast> Double_array;

std::string shape_of(const py::array& a)
{
  std::string s = "(";
  for(py::ssize_t d = 0; d < a.ndim(); ++d) s += (d ? ", " : "") + std::to_string(a.shape(d));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// an (n, 3) array of numbers of any dtype and layout as C-contiguous doubles
Double_array coordinates(const char* name, py::handle object)
{
  const py::array raw = py::module_::import("numpy").attr("asarray")(object);
  const char kind = raw.dtype().kind();
  if(kind != 'f' && kind != 'i' && kind != 'u')
    throw py::type_error(std::string(name) + ": expected an array of real numbers, got dtype " +
                         std::string(py::str(raw.dtype())));
  if(raw.ndim() != 2 || raw.shape(1) != 3)
    throw py::value_error(std::string(name) + ": expected an array of shape (n, 3), got shape " + shape_of(raw));
  Double_array converted = Double_array::ensure(raw);
  if(!converted)
    throw py::type_error(std::string(name) + ": cannot convert dtype " + std::string(py::str(raw.dtype())) +
                         " to float64");
  return converted;
}

Point_set point_set_from(const Double_array& points, const Double_array* normals)
{
  const py::ssize_t n = points.shape(0);
  Point_set set(normals != nullptr);
  set.reserve(std::size_t(n));
  const auto p = points.unchecked<2>();
  for(py::ssize_t i = 0; i < n; ++i)
  {
    const auto it = set.insert(K::Point_3(p(i, 0), p(i, 1), p(i, 2)));
    if(normals != nullptr)
    {
      const auto v = normals->unchecked<2>();
      set.normal(*it) = K::Vector_3(v(i, 0), v(i, 1), v(i, 2));
    }
  }
  return set;
}

// ---------------------------------------------------------------------------------------
// Progress

// The callback of the library, around the Python one. The library calls it from the thread
// that runs the skeletonization, and CGAL's parallel normal estimation from a thread of its
// own (a polling thread): every call takes the GIL, and calls are serialised. The Python
// callback runs at most once per 0.1% of progress (the sequential normal estimation reports
// every point). Once it has said stop it is not called again, and every later call says stop
// (CGAL ignores the answer to the last call of its polling thread). Its exceptions cannot
// cross the library: they stop the run too and are raised again once the run has returned.
class Progress
{
public:
  explicit Progress(py::object callback) : m_callback(std::move(callback)) {}

  bool operator()(double fraction)
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    if(m_error || m_cancelled) return false;
    if(fraction < 1 && fraction - m_last < 1e-3) return true;
    m_last = fraction;
    py::gil_scoped_acquire gil;
    try
    {
      const py::object answer = m_callback(fraction);
      const int truth = answer.is_none() ? 1 : PyObject_IsTrue(answer.ptr());
      if(truth < 0) throw py::error_already_set();
      m_cancelled = truth == 0;
    }
    catch(...)
    {
      m_error = std::current_exception();
    }
    return !m_error && !m_cancelled;
  }

  // raises the exception of the Python callback, if it raised one
  void raise_error() const
  {
    if(m_error) std::rethrow_exception(m_error);
  }

private:
  py::object m_callback;
  std::mutex m_mutex;
  double m_last = -1;
  bool m_cancelled = false;
  std::exception_ptr m_error;
};

// ---------------------------------------------------------------------------------------
// The result

struct Result
{
  py::array_t<double> vertices;
  py::array_t<std::int64_t> edges;
  py::array_t<double> radii;
  py::array_t<std::int64_t> correspondence;
  py::dict statistics;
};

py::dict statistics_dict(const PSS::Statistics& st)
{
  py::dict d;
  d["input_points"] = st.input_points;
  d["merged_duplicates"] = st.merged_duplicates;
  d["average_spacing"] = st.average_spacing;
  d["outliers"] = st.outliers;
  d["noise_level"] = st.noise_level;
  d["points_smoothed"] = st.points_smoothed;
  d["normals_from_input"] = st.normals_from_input;
  d["input_normals_reoriented"] = st.input_normals_reoriented;
  d["unoriented_normals"] = st.unoriented_normals;
  d["orientation_seam_flips"] = st.orientation_seam_flips;
  d["normals_flipped"] = st.normals_flipped;
  d["optimization_kept"] = st.optimization_kept;
  d["solver_iterations"] = st.solver_iterations;
  d["feature_points"] = st.feature_points;
  d["distance_feature_points"] = st.distance_feature_points;
  d["curvature_feature_points"] = st.curvature_feature_points;
  d["pairs_on_ray"] = st.pairs_on_ray;
  d["pairs_fallback"] = st.pairs_fallback;
  d["pairs_without_facet"] = st.pairs_without_facet;
  d["pairs_without_relevant_point"] = st.pairs_without_relevant_point;
  d["pairs_rejected_long"] = st.pairs_rejected_long;
  d["pairs_kept_in_gaps"] = st.pairs_kept_in_gaps;
  d["pairs_rejected_skewed"] = st.pairs_rejected_skewed;
  d["pairs_rejected_outside"] = st.pairs_rejected_outside;
  d["pairs_rejected_ball"] = st.pairs_rejected_ball;
  d["thin_pairs"] = st.thin_pairs;
  d["thin_part_warning"] = st.thin_part_warning;
  d["surface_fallback"] = st.surface_fallback;
  d["centroids"] = st.centroids;
  d["level_sets"] = st.level_sets;
  d["level_set_pieces"] = st.level_set_pieces;
  d["level_set_cycles"] = st.level_set_cycles;
  d["level_set_cycles_removed"] = st.level_set_cycles_removed;
  d["level_set_spurs"] = st.level_set_spurs;
  d["level_set_fronts_cut"] = st.level_set_fronts_cut;
  d["spectral_clusters"] = st.spectral_clusters;
  d["groups"] = st.groups;
  d["spectral_subsampled"] = st.spectral_subsampled;
  d["skeletal_points"] = st.skeletal_points;
  d["region_growing_passes"] = st.region_growing_passes;
  d["skeletal_points_outside"] = st.skeletal_points_outside;
  d["pruned_branches"] = st.pruned_branches;
  d["tube_pruned_branches"] = st.tube_pruned_branches;
  d["thin_parts_added"] = st.thin_parts_added;
  d["merged_junctions"] = st.merged_junctions;
  d["loops_added"] = st.loops_added;
  d["smoothed_vertices"] = st.smoothed_vertices;
  d["skeleton_vertices"] = st.skeleton_vertices;
  d["skeleton_edges"] = st.skeleton_edges;
  d["skeleton_components"] = st.skeleton_components;
  d["objects"] = st.objects;
  py::dict seconds;
  for(const auto& s : st.stage_seconds) seconds[py::str(s.first)] = s.second;
  d["stage_seconds"] = seconds;
  // the program's warnings, in its words
  py::list warnings;
  if(st.thin_part_warning)
    warnings.append("the shape has thin or flat parts, or is an open scan (" + std::to_string(st.thin_pairs) +
                    " pairs shorter than 3 point spacings, " + std::to_string(st.pairs_without_relevant_point) +
                    " of " + std::to_string(st.feature_points) +
                    " feature points without an opposite side)" +
                    (st.level_sets ? ": the skeleton was made from level sets" : ": the skeleton is unreliable there"));
  if(st.surface_fallback)
    warnings.append("no cross-section centroid: the skeleton joins the means of the points around the feature "
                    "points, it spans the thin part rather than following its cross-sections");
  d["warnings"] = warnings;
  return d;
}

template <class Skeleton>
Result result_of(const Skeleton& skeleton, std::size_t number_of_points, const PSS::Statistics& st)
{
  const std::size_t m = boost::num_vertices(skeleton), e = boost::num_edges(skeleton);
  Result r;
  r.vertices = py::array_t<double>({py::ssize_t(m), py::ssize_t(3)});
  r.radii = py::array_t<double>(py::ssize_t(m));
  r.edges = py::array_t<std::int64_t>({py::ssize_t(e), py::ssize_t(2)});
  r.correspondence = py::array_t<std::int64_t>(py::ssize_t(number_of_points));
  auto vertices = r.vertices.mutable_unchecked<2>();
  auto radii = r.radii.mutable_unchecked<1>();
  auto edges = r.edges.mutable_unchecked<2>();
  auto correspondence = r.correspondence.mutable_unchecked<1>();
  for(std::size_t i = 0; i < number_of_points; ++i) correspondence(py::ssize_t(i)) = -1;
  for(std::size_t v = 0; v < m; ++v)
  {
    const py::ssize_t row = py::ssize_t(v);
    vertices(row, 0) = skeleton[v].point.x();
    vertices(row, 1) = skeleton[v].point.y();
    vertices(row, 2) = skeleton[v].point.z();
    radii(row) = skeleton[v].radius;
    for(std::size_t i : skeleton[v].correspondence) correspondence(py::ssize_t(i)) = std::int64_t(v);
  }
  py::ssize_t row = 0;
  for(const auto& edge : CGAL::make_range(boost::edges(skeleton)))  // in the order of the program's PLY
  {
    edges(row, 0) = std::int64_t(boost::source(edge, skeleton));
    edges(row, 1) = std::int64_t(boost::target(edge, skeleton));
    ++row;
  }
  r.statistics = statistics_dict(st);
  return r;
}

// ---------------------------------------------------------------------------------------
// skeletonize()

struct Cancelled_error : std::runtime_error { using std::runtime_error::runtime_error; };

template <class ConcurrencyTag>
Result run(const Point_set& points, const Parameters& parameters, const py::object& callback)
{
  typedef CGAL::Hybrid_feature_point_skeletonization<Point_set, CGAL::Default, CGAL::Default, ConcurrencyTag>
    Skeletonization;
  Skeletonization skeletonization(points);
  skeletonization.set_options(parameters);
  if(points.has_normal_map()) skeletonization.set_input_normals(points.normal_map());
  std::unique_ptr<Progress> progress;
  if(!callback.is_none())
  {
    progress.reset(new Progress(callback));
    skeletonization.set_callback(std::ref(*progress));
  }
  typename Skeletonization::Skeleton skeleton;
  bool done = false;
  try
  {
    py::gil_scoped_release release;
    done = skeletonization(skeleton);
  }
  catch(...)
  {
    if(progress) progress->raise_error();
    throw;
  }
  if(progress) progress->raise_error();
  if(!done) throw Cancelled_error(PSS::Cancelled().what());
  return result_of(skeleton, points.size(), skeletonization.statistics());
}

Result skeletonize(py::handle points, py::handle normals, bool parallel, py::object callback, py::kwargs kwargs)
{
  const Parameters parameters = parameters_from(kwargs);
  if(!callback.is_none() && !PyCallable_Check(callback.ptr()))
    throw py::type_error("callback: expected a callable or None, got " + type_name(callback));
  const Double_array xyz = coordinates("points", points);
  std::unique_ptr<Double_array> normal_array;
  if(!normals.is_none())
  {
    normal_array.reset(new Double_array(coordinates("normals", normals)));
    if(normal_array->shape(0) != xyz.shape(0))
      throw py::value_error("normals: " + std::to_string(normal_array->shape(0)) + " rows for " +
                            std::to_string(xyz.shape(0)) + " points");
    const auto v = normal_array->unchecked<2>();
    for(py::ssize_t i = 0; i < v.shape(0); ++i)
      if(!std::isfinite(v(i, 0)) || !std::isfinite(v(i, 1)) || !std::isfinite(v(i, 2)))
        throw py::value_error("normals: row " + std::to_string(i) + " is not finite");
  }
  const Point_set set = point_set_from(xyz, normal_array.get());
  return parallel ? run<CGAL::Parallel_if_available_tag>(set, parameters, callback)
                  : run<CGAL::Sequential_tag>(set, parameters, callback);
}

} // namespace

PYBIND11_MODULE(point_set_skeletonization, m)
{
  m.doc() = "Curve skeletons of 3D point clouds by hybrid feature point shifting and clustering "
            "(the C++ library Point_set_skeletonization, for numpy arrays).";

  // The module holds the exception types; the translator's handles are never released (a
  // static Python object would be released after the interpreter has finished).
  static const py::handle invalid_input = py::exception<PSS::Invalid_input>(m, "InvalidInput", PyExc_ValueError).release();
  static const py::handle cancelled = py::exception<Cancelled_error>(m, "Cancelled", PyExc_RuntimeError).release();
  invalid_input.attr("__doc__") = "The input cannot give a skeleton (too few points, a non-finite coordinate, a flat "
                                  "cloud, ...): a ValueError with the library's message.";
  cancelled.attr("__doc__") = "The callback returned False: the run stopped and there is no skeleton.";
  py::register_exception_translator([](std::exception_ptr error)
  {
    try
    {
      if(error) std::rethrow_exception(error);
    }
    catch(const PSS::Invalid_input& e) { PyErr_SetString(invalid_input.ptr(), e.what()); }
    catch(const Cancelled_error& e) { PyErr_SetString(cancelled.ptr(), e.what()); }
    catch(const std::invalid_argument& e) { PyErr_SetString(PyExc_ValueError, e.what()); }
  });

  py::class_<Result>(m, "Skeleton", "The curve skeleton returned by skeletonize().")
    .def_readonly("vertices", &Result::vertices, "(m, 3) float64: the positions of the skeleton vertices")
    .def_readonly("edges", &Result::edges, "(e, 2) int64: the edges, as pairs of vertex indices")
    .def_readonly("radii", &Result::radii, "(m,) float64: the local radius of each vertex")
    .def_readonly("correspondence", &Result::correspondence,
                  "(n,) int64: the vertex that each input point goes to (every point has one)")
    .def_readonly("statistics", &Result::statistics,
                  "dict: the counts of every stage (the fields of the C++ Statistics), 'stage_seconds' "
                  "(stage name -> seconds) and 'warnings' (a list of messages)")
    .def("__repr__", [](const Result& r)
    {
      return "<point_set_skeletonization.Skeleton: " + std::to_string(r.vertices.shape(0)) + " vertices, " +
             std::to_string(r.edges.shape(0)) + " edges, " + std::to_string(r.correspondence.shape(0)) + " points>";
    });

  m.def("skeletonize", &skeletonize, py::arg("points"), py::arg("normals") = py::none(), py::kw_only(),
        py::arg("parallel") = true, py::arg("callback") = py::none(),
        R"doc(skeletonize(points, normals=None, *, parallel=True, callback=None, **settings) -> Skeleton

Extracts the curve skeleton of a point cloud.

points: an (n, 3) array of real numbers (any dtype and memory layout; converted to float64).
normals: None (they are estimated), or an (n, 3) array of oriented normals; a zero row
    marks a point without a normal.
parallel: run the per-point loops with TBB when it is available (the result is the same).
callback: None, or callback(fraction) called with the fraction done in [0, 1] (at most once
    per 0.1%, possibly from another thread); returning False cancels the run, which raises
    Cancelled; an exception it raises cancels the run and is raised again.
settings: the settings of the C++ Parameters, by name (default_settings() lists them with
    their defaults), e.g. number_of_neighbors=10, pruning_threshold=0.05, frame="World_AABB";
    paper_mode=True starts from the paper's literal rules, the other settings then apply.

Raises InvalidInput (a ValueError) when the input cannot give a skeleton, ValueError for a
bad array or a bad setting value, TypeError for an unknown setting or a value of the wrong type.
The GIL is released while the skeleton is computed.)doc");

  m.def("default_settings", &default_settings, py::kw_only(), py::arg("paper_mode") = false,
        "default_settings(*, paper_mode=False) -> dict: every setting of skeletonize() with its default "
        "(with paper_mode=True, the values of the paper's literal rules).");
}
