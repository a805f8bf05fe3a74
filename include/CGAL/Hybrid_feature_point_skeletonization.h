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
#include <CGAL/Point_set_skeletonization/internal/skeleton_graph_construction.h>
#include <CGAL/Point_set_skeletonization/internal/skeleton_pruning.h>
#include <CGAL/Point_set_skeletonization/internal/junction_merging.h>
#include <CGAL/Point_set_skeletonization/internal/loop_closure.h>
#include <CGAL/Point_set_skeletonization/internal/skeleton_smoothing.h>
#include <CGAL/Point_set_skeletonization/internal/constants.h>
#include <CGAL/Point_set_skeletonization/internal/input_filtering.h>
#include <CGAL/Point_set_skeletonization/internal/input_preparation.h>
#include <CGAL/Point_set_skeletonization/internal/objects.h>
#include <CGAL/Point_set_skeletonization/internal/inside_test.h>
#include <CGAL/Point_set_skeletonization/internal/correspondence.h>
#include <CGAL/Point_set_skeletonization/internal/level_set_skeleton.h>
#include <CGAL/Point_set_skeletonization/internal/thin_part_completion.h>

#include <CGAL/Default.h>
#include <CGAL/Iterator_range.h>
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
#include <string>
#include <type_traits>
#include <set>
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
  /// done, and returning `false` cancels the run. With a parallel tag, CGAL's normal
  /// estimation calls it from a thread of its own, which may overlap calls from the caller's
  /// thread, and may ignore its last answer: the callback must be thread-safe, and a
  /// cancellation is then honoured at the end of that stage.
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
        Point_set_skeletonization::internal::normal_inconsistency(estimation.normals, m_neighbors) >
        Point_set_skeletonization::internal::input_normal_disagreement;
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
    m_stats.orientation_seam_flips = estimation.seam_flips;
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
    const Point_set_skeletonization::internal::Relevant_point_settings settings(m_options, m_stats.average_spacing);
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
        case Pair_status::Nearest: ++m_stats.pairs_fallback; break;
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
    namespace psi = Point_set_skeletonization::internal;
    if(m_stage >= Stage_centroids) return;
    compute_relevant_points();
    begin_stage("shift");
    const std::size_t nf = m_features.indices.size();
    std::vector<char> valid(nf, 0);
    std::vector<Vec3> normals(nf);
    std::vector<double> curvatures(nf);
    for(std::size_t i = 0; i < nf; ++i)
    {
      const std::size_t f = m_features.indices[i];
      valid[i] = m_pairs.status[i] == Pair_status::On_ray || m_pairs.status[i] == Pair_status::Nearest;
      normals[i] = m_optimized_normals[f];
      curvatures[i] = m_curvature[f];
    }
    flag_thin_parts(valid);

    psi::Shifting_settings shifting(m_options);
    if(m_stats.noise_level > psi::gap_filling_noise_level) shifting.long_pair_gap_factor = 0;
    m_shift = psi::shift_feature_points<ConcurrencyTag>(*m_search, m_positions, m_pairs.pairs, valid, normals,
                                                        curvatures, candidate_normals(), shifting, m_traits);
    m_stats.pairs_rejected_long = m_shift.rejected_long;
    m_stats.pairs_kept_in_gaps = m_shift.long_kept_in_gaps;
    m_stats.pairs_rejected_ball = m_shift.rejected_ball;
    m_stats.pairs_rejected_skewed = m_shift.rejected_skewed;
    m_stats.pairs_rejected_outside = m_shift.rejected_outside;
    m_stats.centroids = m_shift.centroids.size();
    // Automatic: where the pairing failed on most of the surface, the level sets make the skeleton
    m_stats.level_sets = m_options.skeleton_method() == Point_set_skeletonization::Skeleton_method::Automatic &&
      (m_stats.thin_part_warning ||
       double(m_shift.centroids.size()) < psi::automatic_centroid_yield * double(m_features.indices.size()));
    if(m_stats.level_sets)
    {
      end_stage(Stage_centroids, 0.75);
      return;
    }
    m_surface_fallback = m_options.surface_fallback() && m_shift.centroids.empty() && m_stats.thin_part_warning;
    if(m_surface_fallback)
      m_shift = psi::ball_mean_centroids<ConcurrencyTag>(*m_search, m_positions, m_features.indices, normals,
                                                         curvatures,
                                                         psi::surface_fallback_radius_factor * m_stats.average_spacing,
                                                         m_traits);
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
    if(m_stats.level_sets) { m_stage = Stage_clusters; return; }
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
    const Point_set_skeletonization::internal::Spectral_clustering_settings spectral(m_options);
    m_spectral = Point_set_skeletonization::internal::cluster_centroids_spectrally<ConcurrencyTag>(
      positions, normals, curvatures, spectral, radii);
    m_stats.spectral_clusters = m_spectral.K;
    m_stats.groups = m_spectral.number_of_groups;
    m_stats.spectral_subsampled = m_spectral.sample_size < centroids.size() && m_spectral.sample_size > 0;
    checkpoint(0.8);

    const Point_set_skeletonization::internal::Region_growing_settings growing(
      m_options, (std::max)(m_frame.volume(), (std::numeric_limits<double>::min)()));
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
    if(m_options.skeleton_method() != Point_set_skeletonization::Skeleton_method::Level_sets)
      cluster_centroids();   // Level_sets needs none of the paper's stages
    if(m_options.skeleton_method() == Point_set_skeletonization::Skeleton_method::Level_sets || m_stats.level_sets)
    {
      build_level_set_skeleton();
      return;
    }
    begin_stage("graph");
    // A skeletal point outside the shape (the mean of centroids of two parts that pass close
    // to each other) would pull the tree through the air: it is left out.
    namespace psi = Point_set_skeletonization::internal;
    const psi::Inside_test<Geom_traits> test = inside_test();
    std::vector<psi::Skeletal_point> inside;
    m_graph_vertex_of_skeletal_point.assign(m_skeletal_points.size(), psi::no_index);
    for(std::size_t s = 0; s < m_skeletal_points.size(); ++s)
    {
      if(!m_surface_fallback && !test.point_is_inside(m_skeletal_points[s].position)) continue;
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
    const std::vector<std::size_t> point_object =
      psi::label_objects(m_positions, m_neighbors, m_spacing, m_options.object_link_factor());
    std::vector<std::size_t> vertex_object(inside.size());
    std::set<std::size_t> objects;
    for(std::size_t v = 0; v < inside.size(); ++v)
    {
      vertex_object[v] = psi::object_near(*m_search, m_traits, inside[v].position, point_object,
                                          m_options.number_of_neighbors());
      objects.insert(vertex_object[v]);
    }
    m_stats.objects = objects.size();
    // Without opposite sides the orientation says nothing of inside: every edge counts as
    // through the air, so that the edges still link vertices of one object only, shortest
    // first (no share outside to weigh).
    const psi::Segment_measure outside_share = m_surface_fallback ? psi::Segment_measure()
      : psi::Segment_measure([&](const Vec3& a, const Vec3& b) { return test.outside_share(a, b); });
    psi::connect_skeletal_points(
      m_graph, [&](const Vec3& a, const Vec3& b) { return !m_surface_fallback && test.segment_is_inside(a, b); },
      vertex_object, outside_share);
    end_stage(Stage_graph, 0.88);
  }

  /// prunes (Section 6.1), merges over-junctions (6.2), removes the branches inside the tubes
  /// of others, forms loops (6.4) and smooths (6.3).
  void refine_skeleton()
  {
    if(m_stage >= Stage_refined) return;
    build_skeleton_graph();
    begin_stage("refinement");
    const bool foliage = level_sets() && m_stats.level_set_fronts_cut > 0;
    m_stats.pruned_branches = Point_set_skeletonization::internal::prune_skeleton(
      m_graph, m_options.pruning_threshold() * (foliage ? Point_set_skeletonization::internal::foliage_pruning_factor : 1.),
      m_options.pruning_rule(), m_options.prune_needs_junction());
    // After the pruning: a short branch that the pruning removes would otherwise hide the thin branch it began.
    m_thin_part_vertex.clear();
    if(m_options.complete_thin_parts() && !level_sets() && !m_surface_fallback)
    {
      namespace psi = Point_set_skeletonization::internal;
      psi::Level_set_settings branch_settings(m_options, true, false);
      branch_settings.cut_fronts = false;   // a thin part is a branch, not foliage
      const psi::Thin_part_statistics thin = psi::add_thin_parts<ConcurrencyTag>(
        m_graph, m_positions, m_neighbors, m_spacing, m_stats.average_spacing, branch_settings,
        [this](const Vec3& x) { return (m_positions[m_search->nearest(psi::to_point(m_traits, x))] - x).norm(); },
        psi::Thin_part_settings(), m_thin_part_vertex);
      m_stats.thin_parts_added = thin.added;
    }
    m_stats.merged_junctions = Point_set_skeletonization::internal::merge_junctions(m_graph);
    // Where the input was noisy (smoothed) or had outliers: on clean input a short branch
    // against another part is a real one, a finger curled against the palm. Before loop
    // closing, so that a second strand beside a limb is not closed into a false loop; again
    // after it, for the spurs at the junctions that the new loops make. Only short branches in
    // the level sets, whose radii across a tree crown are those of whole clumps of twigs.
    const bool disturbed = m_stats.points_smoothed ||
      double(m_stats.outliers) >= Point_set_skeletonization::internal::disturbed_outlier_share * double(m_points.size() + m_stats.outliers);
    const bool prune_tubes = m_options.prune_inside_tubes() && disturbed;
    const bool alongside = !level_sets();
    m_stats.tube_pruned_branches =
      prune_tubes ? Point_set_skeletonization::internal::prune_branches_inside_tubes(m_graph, alongside) : 0;
    m_stats.loops_added = 0;
    const Point_set_skeletonization::internal::Inside_test<Geom_traits> test = inside_test();
    // no inside test to guard a loop; level sets have their cycles from the surface
    if(m_options.close_loops() && !m_surface_fallback && !level_sets())
      m_stats.loops_added = Point_set_skeletonization::internal::close_loops(
        m_graph, m_options.number_of_neighbors(), m_options.loop_distance_factor(), m_options.expected_genus(),
        [&test](const Vec3& a, const Vec3& b) { return test.segment_is_inside(a, b); }, touching_vertices(),
        [&test](const Vec3& a, const Vec3& b) { return test.outside_share(a, b); });
    if(prune_tubes && m_stats.loops_added > 0)
      m_stats.tube_pruned_branches += Point_set_skeletonization::internal::prune_branches_inside_tubes(m_graph, alongside);
    m_stats.smoothed_vertices = Point_set_skeletonization::internal::smooth_skeleton(m_graph, m_options.smoothing_passes());
    end_stage(Stage_refined, 0.92);
  }

  /// fills `skeleton` with the refined graph: each vertex gets its point, its radius and the
  /// input points it stands for (every input point goes to exactly one vertex).
  void convert_to_skeleton(Skeleton& skeleton)
  {
    namespace psi = Point_set_skeletonization::internal;
    refine_skeleton();
    begin_stage("correspondence");
    skeleton.clear();
    std::vector<std::size_t> old_to_new;
    psi::compact(m_graph, old_to_new);
    std::vector<std::size_t> live;
    std::vector<Vec3> vertex_positions;
    for(std::size_t v = 0; v < m_graph.vertices.size(); ++v)
      if(!m_graph.vertices[v].removed) { live.push_back(v); vertex_positions.push_back(m_graph.vertices[v].position); }
    for(std::size_t v : live)
    {
      typename Skeleton::vertex_descriptor d = boost::add_vertex(skeleton);
      skeleton[d].point = psi::to_point(m_traits, Vec3(m_graph.vertices[v].position + m_origin));
      skeleton[d].radius = m_graph.vertices[v].radius;
      skeleton[d].group = m_graph.vertices[v].group;
    }
    for(std::size_t v : live)
      for(std::size_t w : m_graph.adjacency[v])
        if(v < w) boost::add_edge(old_to_new[v], old_to_new[w], skeleton);
    fill_missing_radii(skeleton);

    // every input point, through its distinct point, to one vertex
    const std::vector<std::size_t> vertex_of_point = vertices_of_points(old_to_new, vertex_positions);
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

  /// the three axes (unit vectors) of the frame of the distance field substitution (Section 4.1)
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
    const Vec3 d = Point_set_skeletonization::internal::distance_field(m_frame, m_positions[m_input_to_internal[i]]);
    return {{d[0], d[1], d[2]}};
  }

  /// the mean curvature of input point `i` (negative on convex parts)
  FT mean_curvature(std::size_t i) const { return m_curvature[m_input_to_internal[i]]; }

  /// whether input point `i` has an oriented normal (points without one are not used)
  bool has_oriented_normal(std::size_t i) const { return m_oriented[m_input_to_internal[i]] != 0; }

  /// whether input point `i` was left out as an outlier (`Parameters::outlier_ratio()`); the
  /// accessors by input index then report the values of the nearest kept point
  bool is_outlier(std::size_t i) const { return m_is_outlier[i] != 0; }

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

  Point_set_skeletonization::internal::Inside_test<Geom_traits> inside_test() const
  {
    return Point_set_skeletonization::internal::Inside_test<Geom_traits>(
      *m_search, m_positions, candidate_normals(), m_stats.average_spacing, m_traits);
  }

  bool level_sets() const { return m_stats.level_sets; }

  // the rays of the pairing met an opposite side but for a few: a closed surface, where the
  // cycles of the level sets are handles rather than contacts between the parts of an open scan
  bool closed_surface() const
  {
    return m_options.relevant_point_rule() == Point_set_skeletonization::Relevant_point_rule::Ray_tube &&
           m_stats.feature_points > 0 &&
           double(m_stats.pairs_fallback) < Point_set_skeletonization::internal::closed_surface_fallback_share * double(m_stats.feature_points);
  }

  void build_level_set_skeleton()
  {
    namespace psi = Point_set_skeletonization::internal;
    prepare_input();
    m_stats.level_sets = true;
    begin_stage("level sets");
    psi::Level_set_statistics stats;
    psi::Level_set_settings settings(m_options, m_options.skeleton_method() == Point_set_skeletonization::Skeleton_method::Automatic,
                                     closed_surface());
    // Foliage is open: the fronts of a closed surface thicker than a slice (a plate, the
    // sparse vertices of a mesh) cover areas too, and smoothed noise leaves thick fronts.
    settings.cut_fronts = !m_stats.points_smoothed && !closed_surface();
    m_graph = psi::level_set_skeleton(m_positions, m_neighbors, m_spacing, m_stats.average_spacing, settings,
                                      m_band_vertex, stats);
    m_stats.objects = stats.objects;
    m_stats.level_set_pieces = stats.pieces;
    m_stats.level_set_cycles = stats.cycles_kept;
    m_stats.level_set_cycles_removed = stats.cycles_removed;
    m_stats.level_set_spurs = stats.spurs_removed;
    m_stats.level_set_fronts_cut = stats.fronts_cut;
    if(m_graph.number_of_live_vertices() == 0)
      throw Point_set_skeletonization::Invalid_input(Point_set_skeletonization::Invalid_input::No_skeleton,
                                                     "no object has enough points for a skeleton");
    end_stage(Stage_graph, 0.88);
  }

  /// the vertex of every distinct point, numbered by `old_to_new` (`compact()`), at
  /// `vertex_positions`
  std::vector<std::size_t> vertices_of_points(const std::vector<std::size_t>& old_to_new,
                                              const std::vector<Vec3>& vertex_positions) const
  {
    namespace psi = Point_set_skeletonization::internal;
    std::vector<std::size_t> vertex_of_point = level_sets() ? band_vertices(old_to_new, vertex_positions)
      : psi::assign_points_to_vertices(
      m_positions, m_neighbors, m_shift.centroids,
      psi::vertices_of_centroids(m_shift.centroids.size(), m_skeletal_points, m_graph_vertex_of_skeletal_point, old_to_new),
      vertex_positions);
    // the points of an added thin part belong to its vertices
    for(std::size_t i = 0; i < m_thin_part_vertex.size(); ++i)
      if(m_thin_part_vertex[i] != psi::no_index && old_to_new[m_thin_part_vertex[i]] != psi::no_index)
        vertex_of_point[i] = old_to_new[m_thin_part_vertex[i]];
    return vertex_of_point;
  }

  /// the pairs of live vertices of the graph whose points touch on the k-NN graph (none
  /// when the graph has fewer than two endpoints, and loop forming nothing to join)
  std::vector<Point_set_skeletonization::internal::Touching_vertices> touching_vertices() const
  {
    namespace psi = Point_set_skeletonization::internal;
    std::vector<psi::Touching_vertices> touching;
    const std::vector<std::size_t> live = m_graph.live_vertices();
    std::size_t endpoints = 0;
    for(std::size_t v : live) if(m_graph.degree(v) == 1) ++endpoints;
    if(endpoints < 2) return touching;
    std::vector<std::size_t> old_to_new;
    psi::compact(m_graph, old_to_new);
    std::vector<Vec3> vertex_positions;
    for(std::size_t v : live) vertex_positions.push_back(m_graph.vertices[v].position);
    const std::vector<std::size_t> vertex_of_point = vertices_of_points(old_to_new, vertex_positions);
    for(const psi::Band_contact& c : psi::band_contacts(m_positions, vertex_of_point, m_neighbors, live.size()))
      if(c.strength >= psi::band_touching_strength) touching.push_back(psi::Touching_vertices{live[c.a], live[c.b], c.centre});
    return touching;
  }

  // the vertex of each distinct point: its band's, or for the points of objects too small for a
  // skeleton, the nearest vertex
  std::vector<std::size_t> band_vertices(const std::vector<std::size_t>& old_to_new,
                                         const std::vector<Vec3>& vertex_positions) const
  {
    namespace psi = Point_set_skeletonization::internal;
    std::vector<std::size_t> vertex(m_positions.size(), psi::no_index);
    std::unique_ptr<psi::Position_search> search;
    for(std::size_t i = 0; i < m_positions.size(); ++i)
    {
      if(m_band_vertex[i] != psi::no_index) { vertex[i] = old_to_new[m_band_vertex[i]]; continue; }
      if(!search) search.reset(new psi::Position_search(vertex_positions));
      vertex[i] = search->nearest(m_positions[i]);
    }
    return vertex;
  }

  // Thin parts show either as short chords or, thinner than the reach of the orientation
  // (both sides get normals of one sign), as feature points that find no opposite side; so
  // do single-view scans and open sheets. `valid[i]`: feature i has a pair.
  void flag_thin_parts(const std::vector<char>& valid)
  {
    namespace psi = Point_set_skeletonization::internal;
    std::size_t thin = 0, with_pair = 0;
    for(std::size_t i = 0; i < valid.size(); ++i)
    {
      if(!valid[i]) continue;
      ++with_pair;
      if(m_pairs.pairs[i].length < psi::thin_pair_spacings * m_spacing[m_features.indices[i]]) ++thin;
    }
    m_stats.thin_pairs = thin;
    m_stats.thin_part_warning =
      (with_pair > 0 && double(thin) > psi::thin_pair_share * double(with_pair)) ||
      double(m_stats.pairs_without_relevant_point) > psi::unpaired_feature_share * double(valid.size());
  }

  // A vertex without a positive radius takes the mean of its neighbours' (three passes
  // reach three edges away), or else the average spacing.
  void fill_missing_radii(Skeleton& skeleton) const
  {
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
    namespace psi = Point_set_skeletonization::internal;
    m_stats = Statistics();
    m_stats.input_points = m_range.size();
    psi::Prepared_input prepared =
      psi::prepare_input<ConcurrencyTag>(m_range, m_point_map, m_traits, m_options.min_points());
    m_stats.merged_duplicates = prepared.merged_duplicates;
    m_input_to_internal = std::move(prepared.input_to_internal);
    m_internal_to_input = std::move(prepared.internal_to_input);
    m_origin = prepared.origin;
    m_positions = std::move(prepared.positions);
    m_points.resize(m_positions.size());
    for(std::size_t j = 0; j < m_positions.size(); ++j) m_points[j] = psi::to_point(m_traits, m_positions[j]);
    m_is_outlier.assign(m_range.size(), 0);

    // One Kd-tree and one neighbour cache serve every stage.
    m_search.reset(new Search(m_points, ConcurrencyTag()));
    cache_neighbors();
    const std::vector<std::size_t> outliers = psi::outliers(m_positions, m_neighbors, m_options.outlier_ratio());
    if(!outliers.empty()) leave_out(outliers);
    m_stats.noise_level = psi::noise_level<ConcurrencyTag>(m_positions, m_neighbors, m_spacing);
    const Point_set_skeletonization::Point_smoothing smoothing = m_options.point_smoothing();
    if(smoothing == Point_set_skeletonization::Point_smoothing::Always ||
       (smoothing == Point_set_skeletonization::Point_smoothing::Automatic && m_stats.noise_level > psi::noisy_level))
    {
      psi::smooth_points<ConcurrencyTag>(m_points, m_positions,
        psi::smoothing_neighbor_factor * m_options.number_of_geometry_neighbors(), m_traits);
      m_stats.points_smoothed = true;
      m_search.reset(new Search(m_points, ConcurrencyTag()));
      cache_neighbors();
    }
    m_frame = psi::compute_frame<Geom_traits>(m_options.frame(), m_points, m_positions);
    m_stats.average_spacing = std::accumulate(m_spacing.begin(), m_spacing.end(), 0.) / double(m_spacing.size());
  }

  void cache_neighbors()
  {
    const std::size_t k = (std::min)((std::max)({m_options.number_of_neighbors(),
                                                 m_options.number_of_geometry_neighbors() - 1, std::size_t(6)}),
                                     m_points.size() - 1);
    Point_set_skeletonization::internal::cache_neighbors<ConcurrencyTag>(*m_search, m_points, m_positions, k,
                                                                         m_neighbors, m_spacing);
  }

  // takes the distinct points `removed` (increasing) out; their input points take the values
  // and the skeleton vertex of the nearest kept point
  void leave_out(const std::vector<std::size_t>& removed)
  {
    namespace psi = Point_set_skeletonization::internal;
    const std::size_t n = m_positions.size();
    std::vector<char> keep(n, 1);
    for(std::size_t j : removed) keep[j] = 0;
    std::vector<std::size_t> new_index(n, psi::no_index);
    std::vector<Vec3> positions;
    std::vector<Point_3> points;
    std::vector<std::size_t> internal_to_input;
    for(std::size_t j = 0; j < n; ++j)
    {
      if(!keep[j]) continue;
      new_index[j] = positions.size();
      positions.push_back(m_positions[j]);
      points.push_back(m_points[j]);
      internal_to_input.push_back(m_internal_to_input[j]);
    }
    if(positions.size() < m_options.min_points())
      psi::throw_too_few("points apart from the outliers", positions.size(), m_options.min_points());
    std::vector<Point_3> removed_points;
    for(std::size_t j : removed) removed_points.push_back(m_points[j]);
    m_positions = std::move(positions);
    m_points = std::move(points);
    m_internal_to_input = std::move(internal_to_input);
    m_search.reset(new Search(m_points, ConcurrencyTag()));
    if(m_neighbors.k < m_points.size())
      psi::remove_from_neighbor_cache<ConcurrencyTag>(*m_search, m_points, m_positions, keep, new_index,
                                                      m_neighbors, m_spacing);
    else
      cache_neighbors();
    for(std::size_t r = 0; r < removed.size(); ++r) new_index[removed[r]] = m_search->nearest(removed_points[r]);
    for(std::size_t i = 0; i < m_input_to_internal.size(); ++i)
    {
      if(!keep[m_input_to_internal[i]]) m_is_outlier[i] = 1;
      m_input_to_internal[i] = new_index[m_input_to_internal[i]];
    }
    m_stats.outliers = removed.size();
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
  std::vector<char> m_is_outlier;                 // by input index
  std::unique_ptr<Search> m_search;
  Point_set_skeletonization::internal::Neighbor_lists m_neighbors;
  std::vector<double> m_spacing;         // mean distance of each point to its nearest (internal::spacing_neighbors)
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
  Point_set_skeletonization::internal::Spectral_clustering_result m_spectral;
  std::vector<Point_set_skeletonization::internal::Skeletal_point> m_skeletal_points;
  std::vector<std::size_t> m_graph_vertex_of_skeletal_point;   // no_index: left out
  std::vector<std::size_t> m_thin_part_vertex;   // per internal point: the graph vertex of its added thin part, or no_index
  Point_set_skeletonization::internal::Skeleton_graph m_graph;
  std::vector<std::size_t> m_band_vertex;   // level sets: the graph vertex of each distinct point
};

} // namespace CGAL

#endif // CGAL_HYBRID_FEATURE_POINT_SKELETONIZATION_H
