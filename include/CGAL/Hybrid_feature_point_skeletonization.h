// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_HYBRID_FEATURE_POINT_SKELETONIZATION_H
#define CGAL_HYBRID_FEATURE_POINT_SKELETONIZATION_H

#if !defined(CGAL_EIGEN3_ENABLED) && !defined(DOXYGEN_RUNNING)
#error "Hybrid_feature_point_skeletonization needs Eigen (link CGAL::Eigen3_support)"
#endif

#include <CGAL/Point_set_skeletonization/Parameters.h>
#include <CGAL/Point_set_skeletonization/Skeleton.h>
#include <CGAL/Point_set_skeletonization/Statistics.h>
#include <CGAL/Point_set_skeletonization/Exceptions.h>
#include <CGAL/Point_set_skeletonization/internal/named_parameters.h>
#include <CGAL/Point_set_skeletonization/internal/pipeline_data.h>
#include <CGAL/Point_set_skeletonization/internal/conversions.h>
#include <CGAL/Point_set_skeletonization/internal/parallel_for.h>
#include <CGAL/Point_set_skeletonization/internal/Neighbor_search.h>
#include <CGAL/Point_set_skeletonization/internal/Debug.h>
#include <CGAL/Point_set_skeletonization/internal/distance_field_substitution.h>
#include <CGAL/Point_set_skeletonization/internal/normal_estimation.h>
#include <CGAL/Point_set_skeletonization/internal/mean_curvature.h>
#include <CGAL/Point_set_skeletonization/internal/hybrid_feature_points.h>
#include <CGAL/Point_set_skeletonization/internal/normal_optimization.h>
#include <CGAL/Point_set_skeletonization/internal/relevant_points.h>
#include <CGAL/Point_set_skeletonization/internal/feature_point_shifting.h>
#include <CGAL/Point_set_skeletonization/internal/tensor_spectral_clustering.h>
#include <CGAL/Point_set_skeletonization/internal/region_growing_clustering.h>
#include <CGAL/Point_set_skeletonization/internal/Skeleton_graph.h>
#include <CGAL/Point_set_skeletonization/internal/Disjoint_sets.h>
#include <CGAL/Point_set_skeletonization/internal/skeleton_graph_construction.h>
#include <CGAL/Point_set_skeletonization/internal/skeleton_pruning.h>
#include <CGAL/Point_set_skeletonization/internal/junction_merging.h>
#include <CGAL/Point_set_skeletonization/internal/loop_closure.h>
#include <CGAL/Point_set_skeletonization/internal/skeleton_smoothing.h>

#include <CGAL/Default.h>
#include <CGAL/Iterator_range.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Real_timer.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <boost/graph/connected_components.hpp>

#include <array>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <numeric>
#include <queue>
#include <sstream>
#include <string>
#include <type_traits>
#include <set>
#include <map>
#include <vector>

namespace CGAL {

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief extracts the curve skeleton of a point cloud by hybrid feature point shifting and
/// clustering \cgalCite{cgal:skeleton-hybrid-feature-points}.
///
/// The function object runs the method's stages in sequence; each stage is also reachable on
/// its own (the low-level functions), so that its output can be inspected.
///
/// \tparam PointRange a random access range of points (for example `Point_set_3` or
///   `std::vector<Point_3>`)
/// \tparam GeomTraits_ a model of `PointSetSkeletonizationTraits`. <b>%Default:</b> the
///   kernel of the point type of the point map
/// \tparam PointMap_ a model of `ReadablePropertyMap` whose key is the value type of
///   `PointRange` and whose value is `GeomTraits::Point_3`. <b>%Default:</b> the identity for
///   a range of points, `point_map()` for a `Point_set_3`
/// \tparam ConcurrencyTag `Sequential_tag`, `Parallel_tag` or `Parallel_if_available_tag`.
///   <b>%Default:</b> `Parallel_if_available_tag`. The result does not depend on it.
template <class PointRange,
          class GeomTraits_ = Default,
          class PointMap_ = Default,
          class ConcurrencyTag = CGAL::Parallel_if_available_tag>
class Hybrid_feature_point_skeletonization
{
public:
  /// \name Types
  /// @{

#ifdef DOXYGEN_RUNNING
  /// the point map: `PointMap_`, or its default
  typedef unspecified_type Point_map;
  /// the geometric traits class: `GeomTraits_`, or its default
  typedef unspecified_type Geom_traits;
#else
  typedef typename Default::Lazy_get<PointMap_,
            Point_set_skeletonization::internal::Default_point_map<PointRange> >::type Point_map;
  typedef typename Default::Get<GeomTraits_,
            typename Kernel_traits<typename boost::property_traits<Point_map>::value_type>::Kernel>::type Geom_traits;
#endif
  /// the number type, `double`
  typedef typename Geom_traits::FT FT;
  /// the point type
  typedef typename Geom_traits::Point_3 Point_3;
  /// the vector type
  typedef typename Geom_traits::Vector_3 Vector_3;
  /// the output graph
  typedef Point_set_skeletonization::Skeleton<Geom_traits> Skeleton;
  /// the algorithm settings
  typedef Point_set_skeletonization::Parameters Parameters;
  /// the statistics of a run
  typedef Point_set_skeletonization::Statistics Statistics;
  /// the progress callback: receives the fraction done in [0,1], returns `false` to cancel
  typedef std::function<bool(double)> Callback;

  /// @}

private:
  typedef Point_set_skeletonization::internal::Vec3 Vec3;
  typedef Point_set_skeletonization::internal::Neighbor_search<Geom_traits> Search;
  static_assert(std::is_same<FT, double>::value, "the traits' FT must be double");

public:
  /// \name Constructor
  /// @{

  /// stores references to `points` (which must outlive the object and are never modified)
  /// and to its point map.
  Hybrid_feature_point_skeletonization(const PointRange& points, Point_map point_map,
                                       const Geom_traits& traits = Geom_traits())
    : m_range(points), m_point_map(point_map), m_traits(traits)
  {}

  /// same as above with the default point map of the range.
  explicit Hybrid_feature_point_skeletonization(const PointRange& points,
                                                const Geom_traits& traits = Geom_traits())
    : m_range(points),
      m_point_map(Point_set_skeletonization::internal::Named_parameters_helper<PointRange>::point_map(points)),
      m_traits(traits)
  {}

  /// @}

  /// \name Options
  /// @{

  /// the settings; they change only through `set_options()`
  const Parameters& options() const { return m_options; }
  /// replaces the settings and discards the results of every stage
  void set_options(const Parameters& options) { reset(); m_options = options; }

  /// sets the progress callback; it is called between and inside stages with the fraction
  /// done, and returning `false` cancels the run.
  void set_callback(const Callback& callback) { m_callback = callback; }

  /// uses the given oriented normals instead of estimating them (Section 4.2 (a) is skipped,
  /// the optimisation still runs). `normal_map` maps the range's value type to `Vector_3`;
  /// zero-length normals mark points that are not used.
  template <class NormalMap>
  void set_input_normals(NormalMap normal_map)
  {
    reset();
    m_input_normals.clear();
    m_input_normals.reserve(m_range.size());
    for(const auto& element : m_range)
      m_input_normals.push_back(Point_set_skeletonization::internal::to_vec3(m_traits, get(normal_map, element)));
  }

  /// @}

  /// \name High Level Function
  /// @{

  /// runs every stage and fills `skeleton` (cleared first) with the curve skeleton.
  /// Returns `false`, with `skeleton` empty, when the callback cancelled the run.
  /// Throws `Point_set_skeletonization::Invalid_input` when the input cannot give a skeleton.
  bool operator()(Skeleton& skeleton)
  {
    skeleton.clear();
    try
    {
      convert_to_skeleton(skeleton);
    }
    catch(const Point_set_skeletonization::Cancelled&)
    {
      skeleton.clear();
      return false;
    }
    return true;
  }

  /// @}

  /// \name Low Level Functions
  /// \cgalAdvancedBegin
  /// Each function runs the stages before it when they have not run yet.
  /// \cgalAdvancedEnd
  /// @{

  /// checks and copies the input; throws `Point_set_skeletonization::Invalid_input`.
  void prepare_input()
  {
    if(m_stage >= Stage_input) return;
    begin_stage("input");
    copy_and_check_input();
    end_stage(Stage_input, 0.03);
  }

  /// estimates the normals with PCA and orients them with a minimum spanning tree
  /// (or takes the input normals) (Section 4.2 (a)).
  void estimate_normals()
  {
    if(m_stage >= Stage_normals) return;
    prepare_input();
    begin_stage("normals");
    Point_set_skeletonization::internal::Normal_estimation_result estimation;
    if(!m_input_normals.empty())
    {
      m_stats.normals_from_input = true;
      estimation.normals.resize(m_points.size());
      estimation.oriented.assign(m_points.size(), 1);
      for(std::size_t i = 0; i < m_points.size(); ++i)
      {
        const Vec3 v = m_input_normals[m_internal_to_input[i]];
        const double len = v.norm();
        if(std::isfinite(len) && len > 0) estimation.normals[i] = v / len;
        else { estimation.normals[i] = Vec3::Zero(); estimation.oriented[i] = 0; }
      }
      // Scans often come with normals of arbitrary sign: orient them as ours when more than
      // a few neighbours disagree, and in any case make them point outwards.
      m_stats.input_normals_reoriented =
        Point_set_skeletonization::internal::normal_inconsistency(estimation.normals, m_neighbors) > 0.05;
      if(m_stats.input_normals_reoriented)
      {
        Point_set_skeletonization::internal::orient_normals<ConcurrencyTag>(
          m_points, m_positions, m_neighbors, m_options.number_of_geometry_neighbors(),
          m_options.orientation_step(), m_options.max_orientation_points(), m_traits, fit_jets_alongside(),
          estimation);
        m_stats.normals_flipped = estimation.flipped_globally;
      }
      else
        m_stats.normals_flipped = Point_set_skeletonization::internal::orient_outwards(
          m_positions, estimation.oriented, estimation.normals);
    }
    else
    {
      const std::function<bool(double)> forward = m_callback
        ? std::function<bool(double)>([this](double f) { return m_callback(0.03 + 0.15 * f); })
        : std::function<bool(double)>();
      if(!Point_set_skeletonization::internal::estimate_oriented_normals<ConcurrencyTag>(
           m_points, m_positions, m_neighbors, m_options.number_of_geometry_neighbors(),
           m_options.orientation_step(), m_options.max_orientation_points(), m_traits, forward,
           fit_jets_alongside(), estimation))
        throw Point_set_skeletonization::Cancelled();
      m_stats.normals_flipped = estimation.flipped_globally;
    }
    m_normals = std::move(estimation.normals);
    m_oriented = std::move(estimation.oriented);
    m_stats.unoriented_normals = std::size_t(std::count(m_oriented.begin(), m_oriented.end(), 0));
    if(m_stats.unoriented_normals == m_points.size())
      throw Point_set_skeletonization::Invalid_input(Point_set_skeletonization::Invalid_input::No_oriented_normal,
                                                     "no normal could be oriented");
    end_stage(Stage_normals, 0.2);
  }

  /// computes the mean curvatures (jet fitting), the distance field substitution and the
  /// hybrid feature points, the local extremes of both (Section 4.1).
  void compute_hybrid_feature_points()
  {
    if(m_stage >= Stage_features) return;
    estimate_normals();
    begin_stage("features");
    Point_set_skeletonization::internal::compute_mean_curvatures<ConcurrencyTag>(
      m_points, m_normals, m_oriented, m_neighbors, m_options.number_of_geometry_neighbors(), m_traits,
      m_jet_prefits, m_curvature, m_curvature_valid);
    m_jet_prefits = Jet_prefits();
    m_features = Point_set_skeletonization::internal::find_hybrid_feature_points<ConcurrencyTag>(
      m_positions, m_frame, m_curvature, m_curvature_valid, m_oriented, m_neighbors,
      m_options.number_of_neighbors());
    m_stats.feature_points = m_features.indices.size();
    m_stats.distance_feature_points = m_stats.curvature_feature_points = 0;
    for(std::uint16_t kind : m_features.kinds)
    {
      if(kind & Point_set_skeletonization::internal::D_kinds) ++m_stats.distance_feature_points;
      if(kind & Point_set_skeletonization::internal::H_kinds) ++m_stats.curvature_feature_points;
    }
    end_stage(Stage_features, 0.35);
  }

  /// optimises the normals (Section 4.2 (b), Eq. (2)-(3)).
  void optimize_normals()
  {
    if(m_stage >= Stage_optimization) return;
    compute_hybrid_feature_points();
    begin_stage("normal optimization");
    Point_set_skeletonization::internal::Normal_optimization_result result =
      Point_set_skeletonization::internal::optimize_normals<ConcurrencyTag>(
        m_positions, m_normals, m_oriented, m_features.indices, m_neighbors,
        m_options.number_of_neighbors(), m_options.normal_smoothing_weight(), m_options.normal_optimization());
    m_optimized_normals = std::move(result.normals);
    m_stats.optimization_kept = result.kept;
    m_stats.solver_iterations = result.iterations;
    end_stage(Stage_optimization, 0.45);
  }

  /// finds the relevant point of each feature point (Section 4.3, Prop. 1-2).
  void compute_relevant_points()
  {
    if(m_stage >= Stage_relevant_points) return;
    optimize_normals();
    begin_stage("relevant points");
    Point_set_skeletonization::internal::Relevant_point_settings settings;
    settings.theta = m_options.opposite_normal_threshold();
    settings.dead_zone = m_options.facet_dead_zone();
    settings.spacing = m_stats.average_spacing;
    settings.tube_radius = m_options.tube_radius_factor() * m_stats.average_spacing;
    settings.max_visits = m_options.max_relevant_point_visits();
    settings.rule = m_options.relevant_point_rule();
    settings.long_pair_factor = m_options.long_pair_factor();
    settings.reference_neighbors = m_options.number_of_neighbors();
    std::vector<Vec3> feature_normals(m_features.indices.size());
    for(std::size_t i = 0; i < feature_normals.size(); ++i)
      feature_normals[i] = m_optimized_normals[m_features.indices[i]];
    m_pairs = Point_set_skeletonization::internal::compute_relevant_points<ConcurrencyTag>(
      *m_search, m_positions, candidate_normals(), m_oriented, m_features.indices, feature_normals,
      m_frame, settings, m_traits);
    m_stats.pairs_on_ray = m_stats.pairs_fallback = m_stats.pairs_without_facet = m_stats.pairs_without_relevant_point = 0;
    for(auto s : m_pairs.status)
    {
      switch(s)
      {
        case Pair_status::On_ray: ++m_stats.pairs_on_ray; break;
        case Pair_status::Fallback: ++m_stats.pairs_fallback; break;
        case Pair_status::No_facet: ++m_stats.pairs_without_facet; break;
        default: ++m_stats.pairs_without_relevant_point; break;
      }
    }
    end_stage(Stage_relevant_points, 0.7);
  }

  /// rejects implausible pairs and shifts the feature points to the cross-section centroids
  /// (Section 4.3); throws `Invalid_input` (`No_skeleton`) when no centroid survives.
  void shift_feature_points()
  {
    if(m_stage >= Stage_centroids) return;
    compute_relevant_points();
    begin_stage("shift");
    const std::size_t nf = m_features.indices.size();
    std::vector<char> valid(nf, 0);
    std::vector<Vec3> normals(nf);
    std::vector<double> curvatures(nf);
    std::size_t thin = 0, with_pair = 0;
    for(std::size_t i = 0; i < nf; ++i)
    {
      const std::size_t f = m_features.indices[i];
      valid[i] = m_pairs.status[i] == Pair_status::On_ray || m_pairs.status[i] == Pair_status::Fallback;
      normals[i] = m_optimized_normals[f];
      curvatures[i] = m_curvature[f];
      if(valid[i])
      {
        ++with_pair;
        if(m_pairs.pairs[i].length < 3 * m_stats.average_spacing) ++thin;
      }
    }
    m_stats.thin_pairs = thin;
    // Thin parts show either as short chords or, thinner than the reach of the orientation
    // (both sides get normals of one sign), as feature points that find no opposite side;
    // so do single-view scans and open sheets.
    m_stats.thin_part_warning = (with_pair > 0 && double(thin) > 0.2 * double(with_pair)) ||
                                2 * m_stats.pairs_without_relevant_point > nf;

    Point_set_skeletonization::internal::Shifting_settings settings;
    settings.k = m_options.number_of_neighbors();
    settings.long_pair_factor = m_options.long_pair_factor();
    settings.ball_ratio = m_options.ball_ratio();
    settings.min_chord_cosine = std::cos(m_options.max_chord_angle() * 3.14159265358979323846 / 180.);
    settings.rule = m_options.centroid_rule();
    m_shift = Point_set_skeletonization::internal::shift_feature_points<ConcurrencyTag>(
      *m_search, m_positions, m_pairs.pairs, valid, normals, curvatures, candidate_normals(), settings, m_traits);
    m_stats.pairs_rejected_long = m_shift.rejected_long;
    m_stats.pairs_rejected_ball = m_shift.rejected_ball;
    m_stats.pairs_rejected_skewed = m_shift.rejected_skewed;
    m_stats.pairs_rejected_outside = m_shift.rejected_outside;
    m_surface_fallback = m_options.surface_fallback() && m_shift.centroids.empty() && m_stats.thin_part_warning;
    if(m_surface_fallback)
      m_shift = Point_set_skeletonization::internal::ball_mean_centroids<ConcurrencyTag>(
        *m_search, m_positions, m_features.indices, normals, curvatures,
        surface_fallback_radius_factor * m_stats.average_spacing, m_traits);
    m_stats.surface_fallback = m_surface_fallback;
    m_stats.centroids = m_shift.centroids.size();
    if(m_shift.centroids.empty())
      throw Point_set_skeletonization::Invalid_input(Point_set_skeletonization::Invalid_input::No_skeleton,
                                                     "no cross-section centroid was found");
    end_stage(Stage_centroids, 0.75);
  }

  /// clusters the centroids by tensor-based spectral clustering (Section 5.1), then grows
  /// regions in each group into skeletal points (Section 5.2).
  void cluster_centroids()
  {
    if(m_stage >= Stage_clusters) return;
    shift_feature_points();
    begin_stage("clustering");
    const std::vector<Point_set_skeletonization::internal::Centroid>& centroids = m_shift.centroids;
    std::vector<Vec3> positions, normals;
    std::vector<double> curvatures, radii;
    for(const auto& c : centroids)
    {
      positions.push_back(c.position);
      normals.push_back(c.normal);
      curvatures.push_back(c.curvature);
      radii.push_back(c.step);
    }
    Point_set_skeletonization::internal::Spectral_clustering_settings spectral;
    spectral.weights[0] = m_options.distance_weight();
    spectral.weights[1] = m_options.normal_variation_weight();
    spectral.weights[2] = m_options.curvature_weight();
    spectral.min_clusters = m_options.min_clusters();
    spectral.max_clusters = m_options.max_clusters();
    spectral.number_of_neighbors = m_options.number_of_neighbors();
    spectral.max_points = m_options.max_spectral_points();
    spectral.restarts = m_options.kmeans_restarts();
    spectral.seed = m_options.random_seed();
    spectral.reading = m_options.tensor_reading();
    spectral.rule = m_options.eigengap_rule();
    spectral.distance_sigma_scale = m_options.distance_sigma_ratio();
    m_spectral = Point_set_skeletonization::internal::cluster_centroids_spectrally<ConcurrencyTag>(
      positions, normals, curvatures, spectral, radii);
    m_stats.spectral_clusters = m_spectral.K;
    m_stats.groups = m_spectral.number_of_groups;
    m_stats.spectral_subsampled = m_spectral.sample_size < centroids.size() && m_spectral.sample_size > 0;
    checkpoint(0.8);

    Point_set_skeletonization::internal::Region_growing_settings growing;
    growing.number_of_neighbors = m_options.number_of_neighbors();
    growing.density_threshold = m_options.density_threshold();
    growing.seed_rule = m_options.region_seed_rule();
    growing.min_regions_per_pass = m_options.min_regions_per_pass();
    growing.box_volume = (std::max)(m_frame.volume(), (std::numeric_limits<double>::min)());
    growing.stop_rule = m_options.region_growing_stop();
    growing.spacing_factor = m_options.skeletal_point_spacing();
    Point_set_skeletonization::internal::Region_growing_statistics growing_stats;
    m_skeletal_points = Point_set_skeletonization::internal::grow_regions(centroids, m_spectral.labels, growing, &growing_stats);
    m_stats.skeletal_points = m_skeletal_points.size();
    m_stats.region_growing_passes = growing_stats.passes;
    end_stage(Stage_clusters, 0.85);
  }

  /// connects the skeletal points into their Euclidean minimum spanning tree, the paper's
  /// nearest-neighbour graph with closest-component merging (Section 6); edges whose segment
  /// leaves the shape are taken only when nothing else connects.
  void build_skeleton_graph()
  {
    if(m_stage >= Stage_graph) return;
    cluster_centroids();
    begin_stage("graph");
    // A skeletal point outside the shape (the mean of centroids of two parts that pass close
    // to each other) would pull the tree through the air: it is left out.
    std::vector<Point_set_skeletonization::internal::Skeletal_point> inside;
    m_graph_vertex_of_skeletal_point.assign(m_skeletal_points.size(), Point_set_skeletonization::internal::no_index);
    for(std::size_t s = 0; s < m_skeletal_points.size(); ++s)
    {
      if(!m_surface_fallback && !point_is_inside(m_skeletal_points[s].position)) continue;
      m_graph_vertex_of_skeletal_point[s] = inside.size();
      inside.push_back(m_skeletal_points[s]);
    }
    m_stats.skeletal_points_outside = m_skeletal_points.size() - inside.size();
    if(inside.empty())
      throw Point_set_skeletonization::Invalid_input(Point_set_skeletonization::Invalid_input::No_skeleton,
                                                     "no skeletal point lies inside the shape");
    m_graph = Point_set_skeletonization::internal::make_skeleton_graph(inside);
    // Edges through the air (between touching limbs) join the tree only as a last resort,
    // and never between two objects.
    const std::vector<std::size_t> point_object = label_objects();
    std::vector<std::size_t> vertex_object(inside.size());
    std::set<std::size_t> objects;
    for(std::size_t v = 0; v < inside.size(); ++v)
    {
      vertex_object[v] = object_near(inside[v].position, point_object);
      objects.insert(vertex_object[v]);
    }
    m_stats.objects = objects.size();
    // Without opposite sides the orientation says nothing of inside: every edge counts as
    // through the air, so that the edges still link vertices of one object only.
    Point_set_skeletonization::internal::connect_skeletal_points(
      m_graph, [this](const Vec3& a, const Vec3& b) { return !m_surface_fallback && segment_is_inside(a, b); },
      vertex_object);
    end_stage(Stage_graph, 0.88);
  }

  /// prunes (Section 6.1), merges over-junctions (6.2), forms loops (6.4) and smooths (6.3).
  void refine_skeleton()
  {
    if(m_stage >= Stage_refined) return;
    build_skeleton_graph();
    begin_stage("refinement");
    m_stats.pruned_branches = Point_set_skeletonization::internal::prune_skeleton(
      m_graph, m_options.pruning_threshold(), m_options.pruning_rule(), m_options.prune_needs_junction());
    m_stats.merged_junctions = Point_set_skeletonization::internal::merge_junctions(m_graph);
    m_stats.loops_added = 0;
    if(m_options.close_loops() && !m_surface_fallback)  // no inside test to guard a loop
      m_stats.loops_added = Point_set_skeletonization::internal::close_loops(
        m_graph, m_options.number_of_neighbors(), m_options.loop_distance_factor(), m_options.expected_genus(),
        [this](const Vec3& a, const Vec3& b) { return segment_is_inside(a, b); });
    m_stats.smoothed_vertices = Point_set_skeletonization::internal::smooth_skeleton(m_graph, m_options.smoothing_passes());
    end_stage(Stage_refined, 0.92);
  }

  /// fills `skeleton` with the refined graph: each vertex gets its point, its radius and the
  /// input points it stands for (every input point goes to exactly one vertex).
  void convert_to_skeleton(Skeleton& skeleton)
  {
    refine_skeleton();
    begin_stage("correspondence");
    skeleton.clear();
    std::vector<std::size_t> old_to_new;
    Point_set_skeletonization::internal::compact(m_graph, old_to_new);
    std::vector<std::size_t> live;
    for(std::size_t v = 0; v < m_graph.vertices.size(); ++v)
      if(!m_graph.vertices[v].removed) live.push_back(v);
    for(std::size_t v : live)
    {
      typename Skeleton::vertex_descriptor d = boost::add_vertex(skeleton);
      skeleton[d].point = Point_set_skeletonization::internal::to_point(m_traits, Vec3(m_graph.vertices[v].position + m_origin));
      skeleton[d].radius = m_graph.vertices[v].radius;
      skeleton[d].group = m_graph.vertices[v].group;
    }
    for(std::size_t v : live)
      for(std::size_t w : m_graph.adjacency[v])
        if(v < w) boost::add_edge(old_to_new[v], old_to_new[w], skeleton);

    // radii: a vertex without a positive radius takes the mean of its neighbours'
    for(std::size_t pass = 0; pass < 3; ++pass)
      for(auto v : CGAL::make_range(boost::vertices(skeleton)))
      {
        if(skeleton[v].radius > 0) continue;
        double sum = 0; std::size_t count = 0;
        for(auto w : CGAL::make_range(boost::adjacent_vertices(v, skeleton)))
          if(skeleton[w].radius > 0) { sum += skeleton[w].radius; ++count; }
        if(count > 0) skeleton[v].radius = sum / double(count);
      }
    for(auto v : CGAL::make_range(boost::vertices(skeleton)))
      if(!(skeleton[v].radius > 0)) skeleton[v].radius = m_stats.average_spacing;

    // correspondence: every input point, through its distinct point, to one vertex
    const std::vector<std::size_t> vertex_of_point = assign_points_to_vertices(old_to_new);
    for(std::size_t i = 0; i < m_input_to_internal.size(); ++i)
      skeleton[vertex_of_point[m_input_to_internal[i]]].correspondence.push_back(i);

    m_stats.skeleton_vertices = boost::num_vertices(skeleton);
    m_stats.skeleton_edges = boost::num_edges(skeleton);
    std::vector<std::size_t> component(boost::num_vertices(skeleton));
    m_stats.skeleton_components = component.empty() ? 0 : std::size_t(boost::connected_components(skeleton, component.data()));
    end_stage(Stage_refined, 1.0);
  }

  /// @}

  /// \name Access to the Results of the Stages
  /// Indices of points are positions in the input range.
  /// @{

  /// the statistics of the stages run so far
  const Statistics& statistics() const { return m_stats; }

  /// the number of input points
  std::size_t number_of_input_points() const { return m_range.size(); }

  /// the origin and the three axes of the frame of the distance field substitution
  std::array<Vector_3, 3> frame_axes() const
  {
    std::array<Vector_3, 3> axes;
    for(int a = 0; a < 3; ++a)
      axes[a] = Point_set_skeletonization::internal::to_vector(m_traits, Vec3(m_frame.axes.col(a)));
    return axes;
  }

  /// the distance field substitution (D_1, D_2, D_3) of Eq. (1) of input point `i`
  std::array<FT, 3> distance_field(std::size_t i) const
  {
    const Vec3 u = m_frame.coordinates(m_positions[m_input_to_internal[i]]) - m_frame.lo;
    const Vec3 e = m_frame.hi - m_frame.lo;
    std::array<FT, 3> d;
    for(int a = 0; a < 3; ++a) d[a] = e[a] > 0 ? u[a] / e[a] : 0.;
    return d;
  }

  /// the mean curvature of input point `i` (negative on convex parts)
  FT mean_curvature(std::size_t i) const { return m_curvature[m_input_to_internal[i]]; }

  /// whether input point `i` has an oriented normal (points without one are not used)
  bool has_oriented_normal(std::size_t i) const { return m_oriented[m_input_to_internal[i]] != 0; }

  /// the estimated (or input) unit normal of input point `i`, oriented outwards
  Vector_3 normal(std::size_t i) const
  { return Point_set_skeletonization::internal::to_vector(m_traits, m_normals[m_input_to_internal[i]]); }

  /// the optimised normal of input point `i`
  Vector_3 optimized_normal(std::size_t i) const
  { return Point_set_skeletonization::internal::to_vector(m_traits, m_optimized_normals[m_input_to_internal[i]]); }

  /// the number of hybrid feature points
  std::size_t number_of_feature_points() const { return m_features.indices.size(); }

  /// the input index of feature point `f`
  std::size_t feature_point(std::size_t f) const { return m_internal_to_input[m_features.indices[f]]; }

  /// the kinds of feature point `f`, a bit mask: bit 2a (2a+1) marks a local minimum
  /// (maximum) of D_(a+1), bit 6 (7) a local minimum (maximum) of the mean curvature.
  unsigned int feature_point_kinds(std::size_t f) const { return m_features.kinds[f]; }

  /// the input index of the relevant point of feature point `f`, or `std::size_t(-1)` if none
  std::size_t relevant_point(std::size_t f) const
  {
    const std::size_t r = m_pairs.pairs[f].relevant;
    return r == Point_set_skeletonization::internal::no_index ? r : m_internal_to_input[r];
  }

  /// whether the relevant point of feature point `f` lies in the ray tube (Ray_tube rule)
  bool relevant_point_on_ray(std::size_t f) const { return m_pairs.pairs[f].on_ray; }

  /// the number of cross-section centroids
  std::size_t number_of_centroids() const { return m_shift.centroids.size(); }

  /// the position of centroid `c`
  Point_3 centroid(std::size_t c) const
  { return Point_set_skeletonization::internal::to_point(m_traits, Vec3(m_shift.centroids[c].position + m_origin)); }

  /// the local radius of centroid `c`: half the length of its pair (with the surface
  /// fallback, `Statistics::surface_fallback`: half the radius of the balls, two spacings)
  FT centroid_radius(std::size_t c) const { return m_shift.centroids[c].step; }

  /// the input indices of the feature point and of the relevant point of centroid `c` (with
  /// the surface fallback, which has no pairs: the feature point twice)
  std::pair<std::size_t, std::size_t> centroid_pair(std::size_t c) const
  {
    return std::make_pair(m_internal_to_input[m_shift.centroids[c].feature],
                          m_internal_to_input[m_shift.centroids[c].relevant]);
  }

  /// the number of skeletal points (Section 5.2)
  std::size_t number_of_skeletal_points() const { return m_skeletal_points.size(); }

  /// the position of skeletal point `s`
  Point_3 skeletal_point(std::size_t s) const
  { return Point_set_skeletonization::internal::to_point(m_traits, Vec3(m_skeletal_points[s].position + m_origin)); }

  /// the radius of skeletal point `s`: the median radius of its centroids
  FT skeletal_point_radius(std::size_t s) const { return m_skeletal_points[s].radius; }

  /// the group (spectral cluster, split into connected pieces) of skeletal point `s`
  std::size_t skeletal_point_group(std::size_t s) const { return m_skeletal_points[s].group; }

  /// the group of centroid `c`
  std::size_t centroid_group(std::size_t c) const { return m_spectral.labels[c]; }

  /// @}

private:
  typedef Point_set_skeletonization::internal::Pair_status Pair_status;

  void checkpoint(double fraction)
  {
    if(m_callback && !m_callback(fraction)) throw Point_set_skeletonization::Cancelled();
  }

  // Objects (ALGORITHM.md, several objects): the connected components of the input points,
  // two points being linked when one is among the k nearest of the other and they are
  // closer than object_link_factor x the smaller of their spacings. A hole in a surface
  // (missing data) leaves the surface connected around it; two shapes further apart than a
  // few spacings are two objects, and the skeleton never links them through the air.
  std::vector<std::size_t> label_objects() const
  {
    const std::size_t n = m_positions.size();
    Point_set_skeletonization::internal::Disjoint_sets sets(n);
    const double factor = m_options.object_link_factor();
    for(std::size_t i = 0; i < n; ++i)
      for(const std::size_t* it = m_neighbors.begin(i); it != m_neighbors.end(i); ++it)
        if((m_positions[*it] - m_positions[i]).norm() <= factor * (std::min)(m_spacing[i], m_spacing[*it]))
          sets.unite(i, *it);
    std::vector<std::size_t> object(n);
    for(std::size_t i = 0; i < n; ++i) object[i] = sets.find(i);
    return object;
  }

  // the object of a point of the skeleton: the most frequent among its k nearest input
  // points (ties: the smaller label), so that a stray point inside a tube does not decide
  std::size_t object_near(const Vec3& p, const std::vector<std::size_t>& object) const
  {
    std::vector<std::size_t> nb;
    m_search->k_nearest(Point_set_skeletonization::internal::to_point(m_traits, p), m_options.number_of_neighbors(), nb);
    std::map<std::size_t, std::size_t> count;
    for(std::size_t q : nb) ++count[object[q]];
    std::size_t best = object[nb.front()], best_count = 0;
    for(const auto& c : count)
      if(c.second > best_count) { best = c.first; best_count = c.second; }
    return best;
  }

  // a point is inside when it lies behind the oriented surface seen from its nearest point
  bool point_is_inside(const Vec3& p) const
  {
    const std::size_t q = m_search->nearest(Point_set_skeletonization::internal::to_point(m_traits, p));
    return (p - m_positions[q]).dot(candidate_normals()[q]) <= 0;
  }

  // Section 6.4 guard: a segment is inside the shape when all its samples (one per spacing)
  // lie behind the oriented surface, seen from their nearest input point. The samples are
  // visited coarse to fine (0, m, m/2, 3m/4, ...) so that an outside stretch shows up
  // after few queries.
  bool segment_is_inside(const Vec3& a, const Vec3& b) const
  {
    const double length = (b - a).norm();
    const std::size_t samples = (std::max)(std::size_t(2), std::size_t(std::ceil(length / m_stats.average_spacing)) + 1);
    const std::size_t last = samples - 1;
    std::size_t top = 1;
    while(top < last) top *= 2;
    auto inside_at = [&](std::size_t j)
    { return point_is_inside(a + (double(j) / double(last)) * (b - a)); };
    if(!inside_at(0) || !inside_at(last)) return false;
    for(std::size_t stride = top; stride >= 2; stride /= 2)
      for(std::size_t j = stride / 2; j < last; j += stride)  // the odd multiples of stride / 2
        if(!inside_at(j)) return false;
    return true;
  }

  // ALGORITHM.md section 10: a multi-source Dijkstra on the k-NN graph, from the feature and
  // relevant points of every kept pair, labelled with the final vertex of their centroid.
  // Points it cannot reach get the vertex nearest to them.
  std::vector<std::size_t> assign_points_to_vertices(const std::vector<std::size_t>& old_to_new) const
  {
    const std::size_t n = m_points.size();
    const std::size_t none = Point_set_skeletonization::internal::no_index;
    std::vector<std::size_t> centroid_vertex(m_shift.centroids.size(), none);
    for(std::size_t s = 0; s < m_skeletal_points.size(); ++s)
    {
      const std::size_t g = m_graph_vertex_of_skeletal_point[s];
      if(g == none) continue;
      for(std::size_t c : m_skeletal_points[s].members) centroid_vertex[c] = old_to_new[g];
    }

    std::vector<std::size_t> label(n, none);
    std::vector<double> distance(n, (std::numeric_limits<double>::max)());
    typedef std::pair<double, std::size_t> Entry;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > queue;
    for(std::size_t c = 0; c < m_shift.centroids.size(); ++c)
    {
      if(centroid_vertex[c] == none) continue;
      for(std::size_t p : {m_shift.centroids[c].feature, m_shift.centroids[c].relevant})
        if(label[p] == none) { label[p] = centroid_vertex[c]; distance[p] = 0; queue.emplace(0., p); }
    }
    while(!queue.empty())
    {
      const Entry top = queue.top();
      queue.pop();
      if(top.first > distance[top.second]) continue;
      const std::size_t i = top.second;
      for(const std::size_t* it = m_neighbors.begin(i); it != m_neighbors.end(i); ++it)
      {
        const double d = top.first + (m_positions[*it] - m_positions[i]).norm();
        if(d < distance[*it] || (d == distance[*it] && label[i] < label[*it]))
        {
          distance[*it] = d;
          label[*it] = label[i];
          queue.emplace(d, *it);
        }
      }
    }
    std::vector<std::size_t> unreached;
    for(std::size_t i = 0; i < n; ++i) if(label[i] == none) unreached.push_back(i);
    if(!unreached.empty())
    {
      typedef CGAL::Simple_cartesian<double> Local_kernel;
      std::vector<Local_kernel::Point_3> vertices;
      std::vector<std::size_t> vertex_index;
      for(std::size_t v = 0; v < m_graph.vertices.size(); ++v)
      {
        if(m_graph.vertices[v].removed) continue;
        const Vec3& p = m_graph.vertices[v].position;
        vertices.emplace_back(p[0], p[1], p[2]);
        vertex_index.push_back(old_to_new[v]);
      }
      const Point_set_skeletonization::internal::Neighbor_search<Local_kernel> search(vertices);
      for(std::size_t i : unreached)
      {
        const Vec3& p = m_positions[i];
        label[i] = vertex_index[search.nearest(Local_kernel::Point_3(p[0], p[1], p[2]))];
      }
    }
    return label;
  }

  enum Stage_id { Stage_none, Stage_input, Stage_normals, Stage_features, Stage_optimization,
                  Stage_relevant_points, Stage_centroids, Stage_clusters, Stage_graph, Stage_refined };

  // the Local mode optimises feature points only: candidates keep their estimated normals
  const std::vector<Vec3>& candidate_normals() const
  {
    return m_options.normal_optimization() == Point_set_skeletonization::Normal_optimization::Coupled
             ? m_optimized_normals : m_normals;
  }

  // With the parallel tag, the jet fits of the curvature stage run while CGAL's minimum
  // spanning tree, which is sequential, orients the normals: they need no normal where no
  // neighbour is dropped (internal::compute_mean_curvatures). Their time counts in the
  // normals stage.
  std::function<void()> fit_jets_alongside()
  {
    if(!Point_set_skeletonization::internal::runs_in_parallel<ConcurrencyTag>()) return std::function<void()>();
    return [this]
    {
      Point_set_skeletonization::internal::fit_jets_on_full_patches<ConcurrencyTag>(
        m_points, m_neighbors, m_options.number_of_geometry_neighbors(), m_jet_prefits);
    };
  }

  void reset()
  {
    m_jet_prefits = Jet_prefits();
    m_stage = Stage_none;
    m_surface_fallback = false;
    m_stats = Statistics();
  }

  void begin_stage(const char* name)
  {
    m_stage_name = name;
    m_timer.reset();
    m_timer.start();
  }

  void end_stage(Stage_id stage, double fraction)
  {
    m_timer.stop();
    m_stats.stage_seconds.emplace_back(m_stage_name, m_timer.time());
    CGAL_PSS_TRACE(m_stage_name << ": " << m_timer.time() << " s");
    m_stage = stage;
    if(m_callback && !m_callback(fraction)) throw Point_set_skeletonization::Cancelled();
  }

  void copy_and_check_input()
  {
    typedef Point_set_skeletonization::Invalid_input Invalid_input;
    const std::size_t n = m_range.size();
    m_stats = Statistics();
    m_stats.input_points = n;
    if(n < m_options.min_points())
    {
      std::ostringstream s;
      s << "too few points: " << n << " (at least " << m_options.min_points() << " are needed)";
      throw Invalid_input(Invalid_input::Too_few_points, s.str());
    }
    std::vector<Vec3> input(n);
    std::size_t non_finite = 0, first_non_finite = 0;
    {
      std::size_t i = 0;
      for(const auto& element : m_range)
      {
        input[i] = Point_set_skeletonization::internal::to_vec3(m_traits, get(m_point_map, element));
        if(!input[i].allFinite() && non_finite++ == 0) first_non_finite = i;
        ++i;
      }
    }
    if(non_finite > 0)
    {
      std::ostringstream s;
      s << non_finite << " point(s) with a non-finite coordinate, the first at index " << first_non_finite;
      throw Invalid_input(Invalid_input::Non_finite_coordinate, s.str());
    }

    // Merge exact and near duplicates (closer than 1e-9 of the box diagonal, on a grid of that
    // cell size): they would make 1/|p_j - p_i| of Eq. (3) infinite.
    Vec3 lo = input[0], hi = input[0];
    for(const Vec3& p : input) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
    // Squared distances must stay within double arithmetic; all points identical is left to
    // the duplicate check below.
    const double extent = (hi - lo).maxCoeff();
    if(!(extent <= 1e150) || (extent > 0 && extent < 1e-150))
    {
      std::ostringstream s;
      s << "the points span " << extent << " along an axis: beyond 1e150 or below 1e-150, squared distances "
        << "overflow or underflow; rescale the points";
      throw Invalid_input(Invalid_input::Coordinate_range, s.str());
    }
    const double cell = 1e-9 * (hi - lo).norm();
    std::vector<std::array<std::int64_t, 3> > keys(n);
    for(std::size_t i = 0; i < n; ++i)
      for(int a = 0; a < 3; ++a)
        keys[i][a] = cell > 0 ? std::int64_t(std::floor((input[i][a] - lo[a]) / cell)) : 0;
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t(0));
    Point_set_skeletonization::internal::sort_totally<ConcurrencyTag>(order.begin(), order.end(),
      [&](std::size_t a, std::size_t b) { return keys[a] < keys[b] || (keys[a] == keys[b] && a < b); });
    m_input_to_internal.assign(n, 0);
    std::vector<std::size_t> representative(n);
    for(std::size_t r = 0; r < n; ++r)
    {
      const std::size_t i = order[r];
      representative[i] = (r > 0 && keys[order[r - 1]] == keys[i]) ? representative[order[r - 1]] : i;
    }
    m_internal_to_input.clear();
    for(std::size_t i = 0; i < n; ++i)
      if(representative[i] == i) m_internal_to_input.push_back(i);
    // Internal order: along a Morton curve, ties by coordinates. Neighbours then sit close in
    // memory (every stage walks neighbour lists), and the order does not depend on the
    // order of the input.
    {
      std::vector<std::uint64_t> code(n, 0);
      for(std::size_t i : m_internal_to_input)
        code[i] = Point_set_skeletonization::internal::morton_code(input[i], lo, extent);
      // distinct points differ in a coordinate: a total order
      Point_set_skeletonization::internal::sort_totally<ConcurrencyTag>(m_internal_to_input.begin(), m_internal_to_input.end(),
        [&](std::size_t a, std::size_t b)
      {
        if(code[a] != code[b]) return code[a] < code[b];
        return std::lexicographical_compare(input[a].data(), input[a].data() + 3, input[b].data(), input[b].data() + 3);
      });
    }
    std::vector<std::size_t> internal_of(n, Point_set_skeletonization::internal::no_index);
    for(std::size_t j = 0; j < m_internal_to_input.size(); ++j) internal_of[m_internal_to_input[j]] = j;
    for(std::size_t i = 0; i < n; ++i) m_input_to_internal[i] = internal_of[representative[i]];
    m_stats.merged_duplicates = n - m_internal_to_input.size();
    if(m_internal_to_input.size() < m_options.min_points())
    {
      std::ostringstream s;
      s << "too few distinct points: " << m_internal_to_input.size() << " (at least "
        << m_options.min_points() << " are needed)";
      throw Invalid_input(Invalid_input::Too_few_points, s.str());
    }

    // Internal coordinates are relative to the lowest corner of the box, so that a cloud far
    // from the origin (coordinates around 1e12, ulp 1e-4) keeps the precision of one near it:
    // p - lo is exact for coordinates within a factor 2 of the corner (Sterbenz), and the
    // result does not depend on where the cloud is.
    m_origin = lo;
    m_positions.resize(m_internal_to_input.size());
    m_points.resize(m_internal_to_input.size());
    for(std::size_t j = 0; j < m_internal_to_input.size(); ++j)
    {
      m_positions[j] = input[m_internal_to_input[j]] - m_origin;
      m_points[j] = Point_set_skeletonization::internal::to_point(m_traits, m_positions[j]);
    }

    // A flat or linear cloud has no volume and no cross-sections.
    Vec3 c = Vec3::Zero();
    for(const Vec3& p : m_positions) c += p;
    c /= double(m_positions.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for(const Vec3& p : m_positions) cov += (p - c) * (p - c).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(cov);
    if(!(eigen.eigenvalues()[0] > 1e-8 * eigen.eigenvalues()[2]))
      throw Invalid_input(Invalid_input::Degenerate_point_set,
                          "the points are (nearly) coplanar or collinear: there is no volume to skeletonize");

    m_frame = Point_set_skeletonization::internal::compute_frame<Geom_traits>(m_options.frame(), m_points, m_positions);

    // One Kd-tree and one neighbour cache serve every stage.
    m_search.reset(new Search(m_points, ConcurrencyTag()));
    m_neighbors.k = (std::max)({m_options.number_of_neighbors(), m_options.number_of_geometry_neighbors() - 1, std::size_t(6)});
    m_neighbors.k = (std::min)(m_neighbors.k, m_points.size() - 1);
    m_neighbors.indices.assign(m_points.size() * m_neighbors.k, 0);
    m_spacing.assign(m_points.size(), 0.);
    Point_set_skeletonization::internal::parallel_for<ConcurrencyTag>(m_points.size(), [&](std::size_t i)
    {
      std::size_t* row = m_neighbors.indices.data() + i * m_neighbors.k;
      m_search->k_nearest(m_points[i], m_neighbors.k, row, i);  // k < n: the row is full
      double sum = 0;
      for(std::size_t j = 0; j < 6; ++j) sum += (m_positions[row[j]] - m_positions[i]).norm();
      m_spacing[i] = sum / 6.;
    });
    m_stats.average_spacing = std::accumulate(m_spacing.begin(), m_spacing.end(), 0.) / double(m_spacing.size());
  }

  // input
  const PointRange& m_range;
  Point_map m_point_map;
  Geom_traits m_traits;
  Parameters m_options;
  Callback m_callback;
  std::vector<Vec3> m_input_normals;     // by input index, when given

  // state of the run
  Stage_id m_stage = Stage_none;
  Statistics m_stats;
  CGAL::Real_timer m_timer;
  std::string m_stage_name;

  std::vector<Point_3> m_points;                  // distinct points, internal order
  std::vector<Vec3> m_positions;
  std::vector<std::size_t> m_input_to_internal;
  std::vector<std::size_t> m_internal_to_input;   // the first input point of each distinct point
  std::unique_ptr<Search> m_search;
  Point_set_skeletonization::internal::Neighbor_lists m_neighbors;
  std::vector<double> m_spacing;         // mean distance of each point to its 6 nearest
  Vec3 m_origin = Vec3::Zero();          // lowest corner of the input box: internal coordinates are relative to it
  Point_set_skeletonization::internal::Frame_box m_frame;

  std::vector<Vec3> m_normals;
  std::vector<char> m_oriented;
  typedef Point_set_skeletonization::internal::Full_patch_jet_fits<Geom_traits> Jet_prefits;
  Jet_prefits m_jet_prefits;             // from the normals stage to the features stage only
  std::vector<double> m_curvature;
  std::vector<char> m_curvature_valid;
  Point_set_skeletonization::internal::Hybrid_feature_points m_features;
  std::vector<Vec3> m_optimized_normals;
  Point_set_skeletonization::internal::Relevant_point_result m_pairs;
  Point_set_skeletonization::internal::Shifting_result m_shift;
  bool m_surface_fallback = false;  // no centroid on a thin or open shape: ball means instead
  // the radius of the fallback's balls, in spacings: wider than a plate that the orientation
  // cannot resolve (about 3 spacings thick with the default neighbourhood)
  static constexpr double surface_fallback_radius_factor = 4;
  Point_set_skeletonization::internal::Spectral_clustering_result m_spectral;
  std::vector<Point_set_skeletonization::internal::Skeletal_point> m_skeletal_points;
  std::vector<std::size_t> m_graph_vertex_of_skeletal_point;   // no_index: left out
  Point_set_skeletonization::internal::Skeleton_graph m_graph;
};

} // namespace CGAL

#endif // CGAL_HYBRID_FEATURE_POINT_SKELETONIZATION_H
