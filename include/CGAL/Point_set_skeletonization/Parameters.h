// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_POINT_SET_SKELETONIZATION_PARAMETERS_H
#define CGAL_POINT_SET_SKELETONIZATION_PARAMETERS_H

#include <CGAL/Point_set_skeletonization/Exceptions.h>
#include <CGAL/Point_set_skeletonization/version.h>

#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>

namespace CGAL {
namespace Point_set_skeletonization {
namespace internal {

// Setters check their value in every build type: a bad setting must not run silently or hang.
template <class T>
void check_setting(bool valid, const char* setting, T value, const char* range)
{
  if(valid) return;
  std::ostringstream message;
  message << "invalid setting " << setting << " = " << value << ": allowed " << range;
  throw Invalid_parameter(setting, message.str());
}

} // namespace internal

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief the frame whose box defines the distance field substitution of Eq.\ (1).
enum class Frame {
  Principal_axes, ///< axes of the covariance of the points (default; rotation invariant)
  World_AABB,     ///< the world axes, as in the paper
  Optimal_OBB     ///< the axes of CGAL's optimal oriented bounding box
};

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief how the skeleton-guided normal optimisation of Eq.\ (2)-(3) is solved.
enum class Normal_optimization {
  Coupled, ///< one sparse SPD system over all points (default)
  Local,   ///< the literal Eq. (3): neighbours keep their original normals, feature points only
  None     ///< no optimisation
};

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief which opposite point is the relevant point of a feature point (Section 4.3).
enum class Relevant_point_rule {
  Ray_tube,      ///< the nearest admissible point close to the ray along the inward normal (default)
  Paper_nearest  ///< the nearest admissible point, as in the paper
};

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief where the cross-section centroid of a pair lies.
enum class Centroid_rule {
  Shift,    ///< the feature point shifted by half the pair length along its inward normal (Section 4.3, default)
  Midpoint  ///< the midpoint of the pair (Sections 3 and 7.1)
};

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief how the affinity tensor of Section 5.1 is decomposed.
enum class Tensor_reading {
  Slices,         ///< each frontal slice separately (default)
  Mode1_unfolding ///< the mode-1 unfolding of the tensor
};

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief how the number of clusters is read from the eigenvalues.
enum class Eigengap_rule {
  Largest_gap,            ///< the largest gap of the pooled spectrum (default)
  Paper_second_difference ///< the first local maximum of the difference of gaps, as in the paper
};

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief where region growing (Section 5.2) starts in each group.
enum class Region_seed_rule {
  Principal_axis, ///< the extreme point along the group's principal axis (default; rotation invariant)
  Max_z           ///< the point of largest z, as in the paper
};

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief when region growing (Section 5.2) stops coarsening a group.
enum class Region_growing_stop {
  Spacing, ///< once its points are `skeletal_point_spacing()` local radii apart (default; scale-free)
  Density  ///< once the density of Eq. (4) falls below tau, or the group has at most k points (paper)
};

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief which terminal branches the pruning of Section 6.1 removes.
enum class Pruning_rule {
  Terminal_branches, ///< terminal branches shorter than alpha times the skeleton diameter (default)
  Paper              ///< the paper's rules on one- and two-edge tips, one pass
};

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief how the skeletal points and their graph are made.
enum class Skeleton_method {
  Automatic,      ///< the paper's feature points, or the level sets where the paper's pairing fails (`Statistics::level_sets`; default)
  Feature_points, ///< the paper: cross-section centroids of feature point pairs, clustered, joined by a spanning tree (Sections 4-6)
  Level_sets      ///< the pieces of slices of geodesic distance on the points' neighbourhood graph, joined where their pieces touch; for thin parts (branches, leaves) and one-sided scans
};

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief when the points are smoothed (CGAL's `jet_smooth_point_set()`) before the skeleton is made.
enum class Point_smoothing {
  Automatic, ///< when `Statistics::noise_level` exceeds 0.45 spacings: noise larger than the spacing (default)
  Always,    ///< always
  Never      ///< never (the paper)
};

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief the algorithm settings of `Hybrid_feature_point_skeletonization`.
///
/// Each getter returns the value, and the setter of the same name sets it and returns
/// `*this`, so settings chain: `Parameters().number_of_neighbors(8).pruning_threshold(0.1)`.
/// The defaults are those of Table 1 of the paper where it gives one. Each setter checks its
/// value in every build type and throws `Invalid_parameter`, which names the setting and its
/// allowed range, for a value outside the range given with the setting (NaN and infinities
/// included).
class Parameters
{
public:
  /// \name Paper settings (Table 1)
  /// @{

  /// the number of neighbours of the method.
  /// It is the size of each region of region growing (Section 5.2), and of every k-nearest-neighbour
  /// set whose size the paper leaves open: the neighbourhoods in which feature points are extreme
  /// (Section 4.1), the normal Laplacian (Section 4.2), the mean pair length of the long-pair rule
  /// (Section 4.3) and the neighbourhood of loop forming (Section 6.4).
  /// This parameter corresponds to k in Table 1 of the paper.
  /// %Default: 8. Range: at least 3.
  std::size_t number_of_neighbors() const { return m_k; }
  /// sets `number_of_neighbors()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& number_of_neighbors(std::size_t k) { internal::check_setting(k >= 3, "number_of_neighbors", k, "at least 3"); m_k = k; return *this; }

  /// the weight of the Laplacian term of the normal optimisation.
  /// This parameter corresponds to λ in Eq. (2) of the paper; 0 keeps the estimated normals.
  /// %Default: 1.2. Range: [0, 2] in Table 1 of the paper; any non-negative value is accepted.
  double normal_smoothing_weight() const { return m_lambda; }
  /// sets `normal_smoothing_weight()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& normal_smoothing_weight(double v) { internal::check_setting(std::isfinite(v) && v >= 0, "normal_smoothing_weight", v, "finite, at least 0"); m_lambda = v; return *this; }

  /// the cosine below which two normals are opposite.
  /// A point is a candidate relevant point of a feature point when the cosine of the angle between
  /// their normals is below this threshold. This parameter corresponds to θ in Section 4.3 of the paper.
  /// %Default: −0.5 (more than 120°). Range: [−1, 0].
  double opposite_normal_threshold() const { return m_theta; }
  /// sets `opposite_normal_threshold()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& opposite_normal_threshold(double v) { internal::check_setting(std::isfinite(v) && v >= -1 && v <= 0, "opposite_normal_threshold", v, "[-1, 0]"); m_theta = v; return *this; }

  /// the density below which region growing stops coarsening a group.
  /// It is used with `Region_growing_stop::Density` only.
  /// This parameter corresponds to τ in Eq. (4) of the paper.
  /// %Default: 20. Range: positive.
  double density_threshold() const { return m_tau; }
  /// sets `density_threshold()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& density_threshold(double v) { internal::check_setting(std::isfinite(v) && v > 0, "density_threshold", v, "finite, positive"); m_tau = v; return *this; }

  /// the weight of the Euclidean distance slice of the affinity tensor.
  /// This parameter corresponds to ω(1) in Section 5.1 of the paper.
  /// %Default: 0.7. Range: [0.6, 1] in Table 1 of the paper; any non-negative value is accepted.
  double distance_weight() const { return m_omega[0]; }
  /// sets `distance_weight()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& distance_weight(double v) { internal::check_setting(std::isfinite(v) && v >= 0, "distance_weight", v, "finite, at least 0"); m_omega[0] = v; return *this; }

  /// the weight of the normal angle slice of the affinity tensor.
  /// This parameter corresponds to ω(2) in Section 5.1 of the paper.
  /// %Default: 0.3. Range: [0, 0.4] in Table 1 of the paper; any non-negative value is accepted.
  double normal_variation_weight() const { return m_omega[1]; }
  /// sets `normal_variation_weight()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& normal_variation_weight(double v) { internal::check_setting(std::isfinite(v) && v >= 0, "normal_variation_weight", v, "finite, at least 0"); m_omega[1] = v; return *this; }

  /// the weight of the mean curvature slice of the affinity tensor.
  /// This parameter corresponds to ω(3) in Section 5.1 of the paper.
  /// %Default: 0.3. Range: [0, 0.4] in Table 1 of the paper; any non-negative value is accepted.
  double curvature_weight() const { return m_omega[2]; }
  /// sets `curvature_weight()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& curvature_weight(double v) { internal::check_setting(std::isfinite(v) && v >= 0, "curvature_weight", v, "finite, at least 0"); m_omega[2] = v; return *this; }

  /// the relative length below which terminal branches are pruned.
  /// A terminal branch shorter than this fraction of the diameter of the skeleton is removed.
  /// This parameter corresponds to α in Section 6.1 of the paper. On a level-set skeleton that
  /// cut fronts through a volume of points (the foliage of a crown,
  /// `Statistics::level_set_fronts_cut`), half of it is used: the twigs are each shorter than
  /// a tenth of the tree. Not in the paper.
  /// %Default: 0.1. Range: [0, 1).
  double pruning_threshold() const { return m_alpha; }
  /// sets `pruning_threshold()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& pruning_threshold(double v) { internal::check_setting(std::isfinite(v) && v >= 0 && v < 1, "pruning_threshold", v, "[0, 1)"); m_alpha = v; return *this; }

  /// @}

  /// \name Further settings
  /// @{

  /// the number of neighbours used for PCA normals, MST orientation and jet fitting.
  /// Not in the paper (its Table 1 has a single k).
  /// %Default: 18. Range: at least 6.
  std::size_t number_of_geometry_neighbors() const { return m_k_geom; }
  /// sets `number_of_geometry_neighbors()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& number_of_geometry_neighbors(std::size_t k) { internal::check_setting(k >= 6, "number_of_geometry_neighbors", k, "at least 6"); m_k_geom = k; return *this; }

  /// the frame whose box defines the distance field substitution (Section 4.1).
  /// Not a setting of the paper, which uses the axis-aligned box, `Frame::World_AABB`.
  /// %Default: `Frame::Principal_axes`. Range: the values of `Frame`.
  Point_set_skeletonization::Frame frame() const { return m_frame; }
  /// sets `frame()` and returns `*this`.
  Parameters& frame(Point_set_skeletonization::Frame f) { m_frame = f; return *this; }

  /// how the skeleton-guided normal optimisation of Eq.\ (2)-(3) is solved.
  /// Not a setting of the paper, whose literal Eq. (3) is `Normal_optimization::Local`.
  /// %Default: `Normal_optimization::Coupled`. Range: the values of `Normal_optimization`.
  Point_set_skeletonization::Normal_optimization normal_optimization() const { return m_normal_optimization; }
  /// sets `normal_optimization()` and returns `*this`.
  Parameters& normal_optimization(Point_set_skeletonization::Normal_optimization v) { m_normal_optimization = v; return *this; }

  /// the rule that picks the relevant point of a feature point among the admissible points.
  /// This is condition (3) of Section 4.3 of the paper, whose literal rule is
  /// `Relevant_point_rule::Paper_nearest`.
  /// %Default: `Relevant_point_rule::Ray_tube`. Range: the values of `Relevant_point_rule`.
  Point_set_skeletonization::Relevant_point_rule relevant_point_rule() const { return m_relevant_point_rule; }
  /// sets `relevant_point_rule()` and returns `*this`.
  Parameters& relevant_point_rule(Point_set_skeletonization::Relevant_point_rule v) { m_relevant_point_rule = v; return *this; }

  /// the radius of the ray tube of `Relevant_point_rule::Ray_tube`, in units of the average point spacing h.
  /// Not in the paper.
  /// %Default: 2. Range: positive.
  double tube_radius_factor() const { return m_tube_factor; }
  /// sets `tube_radius_factor()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& tube_radius_factor(double v) { internal::check_setting(std::isfinite(v) && v > 0, "tube_radius_factor", v, "finite, positive"); m_tube_factor = v; return *this; }

  /// where the cross-section centroid of a pair lies (Section 4.3).
  /// %Default: `Centroid_rule::Shift`, as in Section 4.3 of the paper; `Centroid_rule::Midpoint`
  /// follows Sections 3 and 7.1. Range: the values of `Centroid_rule`.
  Point_set_skeletonization::Centroid_rule centroid_rule() const { return m_centroid_rule; }
  /// sets `centroid_rule()` and returns `*this`.
  Parameters& centroid_rule(Point_set_skeletonization::Centroid_rule v) { m_centroid_rule = v; return *this; }

  /// the smallest absolute value of a normal component that yields a relevant facet (Proposition 1).
  /// Not in the paper; 0 is the paper's rule.
  /// %Default: 0.05. Range: [0, 0.5).
  double facet_dead_zone() const { return m_facet_dead_zone; }
  /// sets `facet_dead_zone()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& facet_dead_zone(double v) { internal::check_setting(std::isfinite(v) && v >= 0 && v < 0.5, "facet_dead_zone", v, "[0, 0.5)"); m_facet_dead_zone = v; return *this; }

  /// the factor of the long-pair ("toe tip") rule of Section 4.3.
  /// A pair longer than this factor times the mean pair length of its k nearest feature points is
  /// rejected; the paper compares with the mean itself, a factor of 1.
  /// %Default: 1. Range: positive.
  double long_pair_factor() const { return m_gamma; }
  /// sets `long_pair_factor()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& long_pair_factor(double v) { internal::check_setting(std::isfinite(v) && v > 0, "long_pair_factor", v, "finite, positive"); m_gamma = v; return *this; }

  /// the largest factor of a long pair that still gives a centroid where it fills a gap.
  /// A pair that the long-pair rule rejects (`long_pair_factor()`), but no longer than this
  /// factor times its neighbours' mean, still gives a centroid when it passes the other checks
  /// and no kept centroid lies within its step (half its length, about the local radius). With
  /// the paper's factor of 1, about half of the pairs of a uniform tube are rejected; on a tube
  /// a few point spacings thick, the other half leaves gaps that break the skeleton. Not applied
  /// to noisy input (`Statistics::noise_level` above a quarter of the spacing), where the noise
  /// scatters the pair lengths and the longer pairs are more often wrong chords. A value not
  /// above `long_pair_factor()` switches it off (`Statistics::pairs_kept_in_gaps`). Not in the paper.
  /// %Default: 1.5 (0 in `paper_mode()`). Range: 0, or finite and positive.
  double long_pair_gap_factor() const { return m_gap_gamma; }
  /// sets `long_pair_gap_factor()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& long_pair_gap_factor(double v) { internal::check_setting(std::isfinite(v) && v >= 0, "long_pair_gap_factor", v, "0, or finite and positive"); m_gap_gamma = v; return *this; }

  /// the ratio of the check that rejects centroids too close to the surface.
  /// A centroid whose nearest input point is closer than this ratio times its step (half its pair
  /// length) is rejected. Not in the paper.
  /// %Default: 0.5. Range: [0, 1]; 0 switches the check off.
  double ball_ratio() const { return m_beta; }
  /// sets `ball_ratio()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& ball_ratio(double v) { internal::check_setting(std::isfinite(v) && v >= 0 && v <= 1, "ball_ratio", v, "[0, 1]"); m_beta = v; return *this; }

  /// the largest angle, in degrees, between a pair's chord and the normal at its relevant point.
  /// The chord of a cross-section through its centre is normal to the surface at both ends; a more
  /// oblique pair is rejected. Not in the paper, which has no such check.
  /// %Default: 20. Range: (0, 180]; 180 switches the check off.
  double max_chord_angle() const { return m_max_chord_angle; }
  /// sets `max_chord_angle()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& max_chord_angle(double v) { internal::check_setting(std::isfinite(v) && v > 0 && v <= 180, "max_chord_angle", v, "(0, 180]"); m_max_chord_angle = v; return *this; }

  /// how far apart two objects must be. Two input points belong to one object when a chain of
  /// k-nearest-neighbour links joins them, each link shorter than this factor times the smaller
  /// mean distance of its two ends to their 6 nearest neighbours. The skeleton links two objects
  /// only by segments inside the shape, never through the air. A hole in a surface leaves it
  /// connected, so that missing data inside one object does not split it. Not in the paper,
  /// which merges all components into one.
  /// %Default: 3. Range: positive.
  double object_link_factor() const { return m_object_link_factor; }
  /// sets `object_link_factor()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& object_link_factor(double v) { internal::check_setting(std::isfinite(v) && v > 0, "object_link_factor", v, "finite, positive"); m_object_link_factor = v; return *this; }

  /// how the affinity tensor of Section 5.1 is decomposed.
  /// Not a setting of the paper, whose reading of its mode-n unfoldings is ambiguous.
  /// %Default: `Tensor_reading::Slices`. Range: the values of `Tensor_reading`.
  Point_set_skeletonization::Tensor_reading tensor_reading() const { return m_tensor_reading; }
  /// sets `tensor_reading()` and returns `*this`.
  Parameters& tensor_reading(Point_set_skeletonization::Tensor_reading v) { m_tensor_reading = v; return *this; }

  /// how the number K of spectral clusters is chosen from the eigenvalues (Section 5.1).
  /// The paper's literal rule is `Eigengap_rule::Paper_second_difference`.
  /// %Default: `Eigengap_rule::Largest_gap`. Range: the values of `Eigengap_rule`.
  Point_set_skeletonization::Eigengap_rule eigengap_rule() const { return m_eigengap_rule; }
  /// sets `eigengap_rule()` and returns `*this`.
  Parameters& eigengap_rule(Point_set_skeletonization::Eigengap_rule v) { m_eigengap_rule = v; return *this; }

  /// the ratio σ(1) / (mean distance): the width of the Gaussian kernel of the distance
  /// slice, in units of the mean distance between centroids. Section 5.1 takes the mean
  /// itself, a kernel so wide that it resolves only three or four parts (a 5-arm star gives
  /// K = 3). Not in the paper. %Default: 0.5. Range: positive; 1 is the paper.
  double distance_sigma_ratio() const { return m_sigma_ratio; }
  /// sets `distance_sigma_ratio()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& distance_sigma_ratio(double v) { internal::check_setting(std::isfinite(v) && v > 0, "distance_sigma_ratio", v, "finite, positive"); m_sigma_ratio = v; return *this; }

  /// the smallest number K_min of spectral clusters.
  /// Not in the paper. %Default: 2. Range: at least 1 (2 skips the always largest first gap).
  std::size_t min_clusters() const { return m_K_min; }
  /// sets `min_clusters()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& min_clusters(std::size_t v) { internal::check_setting(v >= 1, "min_clusters", v, "at least 1"); m_K_min = v; return *this; }

  /// the largest number K_max of spectral clusters.
  /// K is also at most the number of centroids divided by k. Not in the paper.
  /// %Default: 30. Range: at least 1; a value below `min_clusters()` counts as `min_clusters()`.
  std::size_t max_clusters() const { return m_K_max; }
  /// sets `max_clusters()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& max_clusters(std::size_t v) { internal::check_setting(v >= 1, "max_clusters", v, "at least 1"); m_K_max = v; return *this; }

  /// the number of k-means++ restarts of the spectral clustering.
  /// The clustering with the lowest inertia is kept. Not in the paper.
  /// %Default: 10. Range: at least 1.
  std::size_t kmeans_restarts() const { return m_restarts; }
  /// sets `kmeans_restarts()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& kmeans_restarts(std::size_t v) { internal::check_setting(v >= 1, "kmeans_restarts", v, "at least 1"); m_restarts = v; return *this; }

  /// the seed of every random choice (the k-means++ initialisations).
  /// The result is deterministic for a given seed. Not in the paper.
  /// %Default: 0. Range: any value.
  unsigned int random_seed() const { return m_seed; }
  /// sets `random_seed()` and returns `*this`.
  Parameters& random_seed(unsigned int v) { m_seed = v; return *this; }

  /// where region growing starts in each group (Section 5.2).
  /// The paper's literal rule is `Region_seed_rule::Max_z`, which depends on the orientation of the input.
  /// %Default: `Region_seed_rule::Principal_axis`. Range: the values of `Region_seed_rule`.
  Point_set_skeletonization::Region_seed_rule region_seed_rule() const { return m_seed_rule; }
  /// sets `region_seed_rule()` and returns `*this`.
  Parameters& region_seed_rule(Point_set_skeletonization::Region_seed_rule v) { m_seed_rule = v; return *this; }

  /// when region growing stops coarsening a group (Section 5.2).
  /// The paper's density rule, `Region_growing_stop::Density`, ends almost every group at k points
  /// or fewer, which leaves a skeleton of a few points per part.
  /// %Default: `Region_growing_stop::Spacing`. Range: the values of `Region_growing_stop`.
  Point_set_skeletonization::Region_growing_stop region_growing_stop() const { return m_stop_rule; }
  /// sets `region_growing_stop()` and returns `*this`.
  Parameters& region_growing_stop(Point_set_skeletonization::Region_growing_stop v) { m_stop_rule = v; return *this; }

  /// the spacing of skeletal points at which region growing stops, in units of the local radius.
  /// It is used with `Region_growing_stop::Spacing` only; a larger value gives fewer skeleton vertices.
  /// Not in the paper. %Default: 0.5. Range: positive.
  double skeletal_point_spacing() const { return m_spacing_factor; }
  /// sets `skeletal_point_spacing()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& skeletal_point_spacing(double v) { internal::check_setting(std::isfinite(v) && v > 0, "skeletal_point_spacing", v, "finite, positive"); m_spacing_factor = v; return *this; }

  /// the smallest number of regions of a region-growing pass.
  /// A pass that would give fewer regions is not started. Not in the paper.
  /// %Default: 2. Range: any value; 0 is the paper's rule.
  std::size_t min_regions_per_pass() const { return m_min_regions; }
  /// sets `min_regions_per_pass()` and returns `*this`.
  Parameters& min_regions_per_pass(std::size_t v) { m_min_regions = v; return *this; }

  /// which terminal branches the pruning of Section 6.1 removes.
  /// The paper's literal rules are `Pruning_rule::Paper`.
  /// %Default: `Pruning_rule::Terminal_branches`. Range: the values of `Pruning_rule`.
  Point_set_skeletonization::Pruning_rule pruning_rule() const { return m_pruning_rule; }
  /// sets `pruning_rule()` and returns `*this`.
  Parameters& pruning_rule(Point_set_skeletonization::Pruning_rule v) { m_pruning_rule = v; return *this; }

  /// whether only branches that end at a junction are pruned.
  /// Without this guard, pruning repeated on the ends of a simple chain erodes it. Not in the paper.
  /// %Default: `true`.
  bool prune_needs_junction() const { return m_prune_needs_junction; }
  /// sets `prune_needs_junction()` and returns `*this`.
  Parameters& prune_needs_junction(bool v) { m_prune_needs_junction = v; return *this; }

  /// whether, on input that was smoothed (`point_smoothing()`) or had outliers (at least 0.2%
  /// of the points, `outlier_ratio()`), a terminal branch goes when its tip lies inside the
  /// tube of another part of the skeleton (within the radius of that part): one at most three
  /// radii of its junction long, or a longer one that runs alongside that part, a second
  /// strand that noise split off a limb. Applied after the pruning and again after loop
  /// forming; in the level sets (`Skeleton_method`), to short branches only. Clean input is
  /// left alone: there such a branch is a real part (a finger curled against the palm).
  /// Not in the paper.
  /// %Default: `true`.
  bool prune_inside_tubes() const { return m_prune_inside_tubes; }
  /// sets `prune_inside_tubes()` and returns `*this`.
  Parameters& prune_inside_tubes(bool v) { m_prune_inside_tubes = v; return *this; }

  /// whether the parts of the input that the paper's skeleton does not reach get a skeleton of
  /// their own, made from level sets of their points and joined to it by one edge where their
  /// points touch the reached ones: branches too thin for cross-section centroids (a spacing or
  /// two in radius) on a shape that is thick elsewhere. A part counts when its points lie
  /// farther than three local radii (plus two spacings) from the skeleton, there are at least
  /// 50 of them, and their skeleton is at least four of its radii long and goes away from the
  /// skeleton by half its length. Applied after the pruning, when the paper's stages make the
  /// skeleton (not with the level sets or the surface fallback; `Statistics::thin_parts_added`).
  /// Not in the paper.
  /// %Default: `true` (`false` in paper mode).
  bool complete_thin_parts() const { return m_complete_thin_parts; }
  /// sets `complete_thin_parts()` and returns `*this`.
  Parameters& complete_thin_parts(bool v) { m_complete_thin_parts = v; return *this; }

  /// how the skeleton is made: from the paper's feature points, or from level sets of the
  /// geodesic distance on the points (pruning, junction merging and smoothing follow in both).
  /// `Automatic` runs the paper's stages up to the centroids and takes the level sets when the
  /// pairing failed: the thin-part warning, or fewer than 5% of the feature points giving a
  /// centroid (thin branches, one-sided scans, strong noise). Not in the paper.
  /// %Default: `Skeleton_method::Automatic` (`Feature_points` in `paper_mode()`).
  Point_set_skeletonization::Skeleton_method skeleton_method() const { return m_method; }
  /// sets `skeleton_method()` and returns `*this`.
  Parameters& skeleton_method(Point_set_skeletonization::Skeleton_method v) { m_method = v; return *this; }

  /// whether loops are formed (Section 6.4).
  /// %Default: `true`.
  bool close_loops() const { return m_close_loops; }
  /// sets `close_loops()` and returns `*this`.
  Parameters& close_loops(bool v) { m_close_loops = v; return *this; }

  /// whether a shape with the thin-part warning and no cross-section centroid at all (a plate
  /// thinner than the normal orientation's reach, a single-view scan) still gets a skeleton:
  /// the means of the points around the feature points, joined without inside tests
  /// (`Statistics::surface_fallback`). It spans the thin part instead of following its
  /// cross-sections. With `false`, such inputs throw `Invalid_input` (`No_skeleton`), as in
  /// the paper. Not in the paper.
  /// %Default: `true` (`false` in `paper_mode()`).
  bool surface_fallback() const { return m_surface_fallback; }
  /// sets `surface_fallback()` and returns `*this`.
  Parameters& surface_fallback(bool v) { m_surface_fallback = v; return *this; }

  /// the factor of the loop-forming distance.
  /// An endpoint and another vertex are joined when closer than this factor times the local
  /// mean edge length (the "twice the average edge length" of Section 6.4 of the paper) or
  /// twice their radius, whichever is larger.
  /// %Default: 2. Range: positive.
  double loop_distance_factor() const { return m_loop_factor; }
  /// sets `loop_distance_factor()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& loop_distance_factor(double v) { internal::check_setting(std::isfinite(v) && v > 0, "loop_distance_factor", v, "finite, positive"); m_loop_factor = v; return *this; }

  /// the genus of the shape when it is known, or −1 when it is unknown.
  /// When it is known, at most that many loops are formed (Section 6.4). Not a setting of the paper.
  /// %Default: −1. Range: at least −1.
  int expected_genus() const { return m_expected_genus; }
  /// sets `expected_genus()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& expected_genus(int v) { internal::check_setting(v >= -1, "expected_genus", v, "at least -1"); m_expected_genus = v; return *this; }

  /// the number of passes of the Laplacian smoothing of Eq.\ (5) (Section 6.3).
  /// The paper does not say; 0 switches the smoothing off.
  /// %Default: 1. Range: any value.
  std::size_t smoothing_passes() const { return m_smoothing_passes; }
  /// sets `smoothing_passes()` and returns `*this`.
  Parameters& smoothing_passes(std::size_t v) { m_smoothing_passes = v; return *this; }

  /// the smallest number of input points.
  /// Inputs with fewer (distinct) points are rejected with `Invalid_input::Too_few_points`.
  /// Below about 50 points a part has too few points for its cross-sections: a Y of 90 points
  /// still gets its three arms, one of 60 not always, one of 30 a single vertex. Not in the paper.
  /// %Default: 50. Range: at least 20.
  std::size_t min_points() const { return m_min_points; }
  /// sets `min_points()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& min_points(std::size_t v) { internal::check_setting(v >= 20, "min_points", v, "at least 20"); m_min_points = v; return *this; }

  /// the ratio above which a point is an outlier and is left out of the computation.
  /// A point's score is that of CGAL's `remove_outliers()`: the root of the mean squared
  /// distance to itself and its 6 nearest neighbours. A point whose score exceeds this ratio
  /// times the median score of its neighbours, or 5 times the median score of all points, is
  /// left out of the internal copy of the input (`Statistics::outliers`); the input itself is
  /// not modified. An outlier belongs to the skeleton vertex of its nearest kept point, and
  /// the accessors by input index report that point's values. 0 keeps every point. Not in the paper.
  /// %Default: 3 (0 in `paper_mode()`). Range: 0, or at least 2.
  double outlier_ratio() const { return m_outlier_ratio; }
  /// sets `outlier_ratio()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& outlier_ratio(double v) { internal::check_setting(v == 0 || (std::isfinite(v) && v >= 2), "outlier_ratio", v, "0, or finite and at least 2"); m_outlier_ratio = v; return *this; }

  /// when the internal copy of the points is smoothed: CGAL's `jet_smooth_point_set()` with
  /// 3 x `number_of_geometry_neighbors()` neighbours projects every point onto the 2-jet fitted
  /// to its neighbours (`Statistics::points_smoothed`). Noise larger than the spacing makes
  /// spurious feature points and breaks the cross-sections; milder noise is better left alone,
  /// as smoothing also thins narrow parts. `Automatic` smooths when the measured noise level
  /// calls for it, so that clean samples are left as they are. Not in the paper.
  /// %Default: `Point_smoothing::Automatic` (`Never` in `paper_mode()`).
  Point_set_skeletonization::Point_smoothing point_smoothing() const { return m_point_smoothing; }
  /// sets `point_smoothing()` and returns `*this`.
  Parameters& point_smoothing(Point_set_skeletonization::Point_smoothing v) { m_point_smoothing = v; return *this; }

  /// @}

  /// \name Advanced settings
  /// Caps on the work and memory of single stages, for very large or unusual inputs; the
  /// defaults suit every input of the test and benchmark suites.
  /// @{

  /// the largest number of points read by the paper's nearest-point scan of one feature
  /// point (the points of the orthant behind the feature, condition (2), nearest first, whose
  /// normals may be opposite).
  /// Not in the paper; it bounds the running time on large, fat parts.
  /// %Default: 50000. Range: positive.
  std::size_t max_relevant_point_visits() const { return m_max_visits; }
  /// sets `max_relevant_point_visits()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& max_relevant_point_visits(std::size_t v) { internal::check_setting(v > 0, "max_relevant_point_visits", v, "at least 1"); m_max_visits = v; return *this; }

  /// which points CGAL's minimum spanning tree orients (Section 4.2 (a)): with 1, every point
  /// (up to `max_orientation_points()`); with s > 1 and at least 10 000 points, every s-th
  /// point of an internal order along a space-filling curve, an evenly spread subset, and
  /// every other point takes the sign of its nearest oriented neighbour with a similar normal.
  /// Not in the paper. The tree is sequential code and takes about 1.8 kB per point: 2 makes
  /// the normal stage 1.6 times as fast and lowers the peak memory by 25% (elephant, 100 000
  /// points), but the skeletons change. On the quality suite as many ground-truth
  /// topologies are right (84 of 108) and the mean centredness is 0.837 instead of 0.840,
  /// but the man model at 20 000 points loses its head branch.
  /// %Default: 1. Range: positive.
  std::size_t orientation_step() const { return m_orientation_step; }
  /// sets `orientation_step()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& orientation_step(std::size_t v) { internal::check_setting(v >= 1, "orientation_step", v, "at least 1"); m_orientation_step = v; return *this; }

  /// the largest number of points oriented by CGAL's minimum spanning tree (Section 4.2 (a)).
  /// Beyond it, the tree orients an evenly spread subset of that many points and every other
  /// point takes the sign of its nearest oriented neighbour with a similar normal. Not in the
  /// paper; the tree's graph takes about 1.8 kB per point (1.8 GB at a million points).
  /// %Default: 250000. Range: at least 1000.
  std::size_t max_orientation_points() const { return m_max_orientation_points; }
  /// sets `max_orientation_points()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& max_orientation_points(std::size_t v) { internal::check_setting(v >= 1000, "max_orientation_points", v, "at least 1000"); m_max_orientation_points = v; return *this; }

  /// the largest number m_max of centroids clustered directly.
  /// Beyond it, the spectral clustering runs on a farthest-point subsample of this size, and every
  /// other centroid takes the label of its nearest sample. Not in the paper. Memory: the three
  /// affinity matrices are built in turn in one matrix of 8 m_max^2 bytes (72 MB at 3000);
  /// `Tensor_reading::Mode1_unfolding` keeps the three at once.
  /// %Default: 3000. Range: at least 10.
  std::size_t max_spectral_points() const { return m_m_max; }
  /// sets `max_spectral_points()` and returns `*this`; throws `Invalid_parameter` outside the range
  Parameters& max_spectral_points(std::size_t v) { internal::check_setting(v >= 10, "max_spectral_points", v, "at least 10"); m_m_max = v; return *this; }

  /// @}

  /// returns the settings with every literal rule of the paper selected.
  static Parameters paper_mode()
  {
    Parameters p;
    p.frame(Point_set_skeletonization::Frame::World_AABB)
     .normal_optimization(Point_set_skeletonization::Normal_optimization::Local)
     .relevant_point_rule(Point_set_skeletonization::Relevant_point_rule::Paper_nearest)
     .facet_dead_zone(0).long_pair_gap_factor(0).ball_ratio(0).max_chord_angle(180)
     .eigengap_rule(Point_set_skeletonization::Eigengap_rule::Paper_second_difference)
     .distance_sigma_ratio(1)
     .region_seed_rule(Point_set_skeletonization::Region_seed_rule::Max_z)
     .min_regions_per_pass(0)
     .region_growing_stop(Point_set_skeletonization::Region_growing_stop::Density)
     .pruning_rule(Point_set_skeletonization::Pruning_rule::Paper)
     .prune_needs_junction(false)
     .prune_inside_tubes(false)
     .complete_thin_parts(false)
     .surface_fallback(false)
     .outlier_ratio(0)
     .point_smoothing(Point_set_skeletonization::Point_smoothing::Never)
     .skeleton_method(Point_set_skeletonization::Skeleton_method::Feature_points);
    return p;
  }

private:
  std::size_t m_k = 8;
  std::size_t m_k_geom = 18;
  double m_lambda = 1.2;
  double m_theta = -0.5;
  double m_tau = 20;
  double m_omega[3] = {0.7, 0.3, 0.3};
  double m_alpha = 0.1;
  Point_set_skeletonization::Frame m_frame = Point_set_skeletonization::Frame::Principal_axes;
  Point_set_skeletonization::Normal_optimization m_normal_optimization = Point_set_skeletonization::Normal_optimization::Coupled;
  Point_set_skeletonization::Relevant_point_rule m_relevant_point_rule = Point_set_skeletonization::Relevant_point_rule::Ray_tube;
  double m_tube_factor = 2;
  Point_set_skeletonization::Centroid_rule m_centroid_rule = Point_set_skeletonization::Centroid_rule::Shift;
  double m_facet_dead_zone = 0.05;
  double m_gamma = 1.0;
  double m_gap_gamma = 1.5;
  double m_beta = 0.5;
  double m_max_chord_angle = 20;
  std::size_t m_max_visits = 50000;
  Point_set_skeletonization::Tensor_reading m_tensor_reading = Point_set_skeletonization::Tensor_reading::Slices;
  Point_set_skeletonization::Eigengap_rule m_eigengap_rule = Point_set_skeletonization::Eigengap_rule::Largest_gap;
  double m_sigma_ratio = 0.5;
  std::size_t m_K_min = 2;
  std::size_t m_K_max = 30;
  std::size_t m_m_max = 3000;
  std::size_t m_restarts = 10;
  unsigned int m_seed = 0;
  Point_set_skeletonization::Region_seed_rule m_seed_rule = Point_set_skeletonization::Region_seed_rule::Principal_axis;
  std::size_t m_min_regions = 2;
  Point_set_skeletonization::Region_growing_stop m_stop_rule = Point_set_skeletonization::Region_growing_stop::Spacing;
  double m_spacing_factor = 0.5;
  Point_set_skeletonization::Pruning_rule m_pruning_rule = Point_set_skeletonization::Pruning_rule::Terminal_branches;
  bool m_prune_needs_junction = true;
  bool m_prune_inside_tubes = true;
  bool m_complete_thin_parts = true;
  Point_set_skeletonization::Skeleton_method m_method = Point_set_skeletonization::Skeleton_method::Automatic;
  bool m_close_loops = true;
  bool m_surface_fallback = true;
  double m_loop_factor = 2;
  int m_expected_genus = -1;
  std::size_t m_smoothing_passes = 1;
  std::size_t m_min_points = 50;
  double m_outlier_ratio = 3;
  Point_set_skeletonization::Point_smoothing m_point_smoothing = Point_set_skeletonization::Point_smoothing::Automatic;
  std::size_t m_orientation_step = 1;
  std::size_t m_max_orientation_points = 250000;
  double m_object_link_factor = 3;
};

} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_PARAMETERS_H
