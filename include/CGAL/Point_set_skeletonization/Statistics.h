// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_POINT_SET_SKELETONIZATION_STATISTICS_H
#define CGAL_POINT_SET_SKELETONIZATION_STATISTICS_H

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief what each stage of a run found, counted, rejected and how long it took.
struct Statistics
{
  /// \name Input
  /// @{
  std::size_t input_points = 0;          ///< points in the input range
  std::size_t merged_duplicates = 0;     ///< points merged into an (almost) identical one
  std::size_t outliers = 0;              ///< distinct points left out as outliers (`Parameters::outlier_ratio()`)
  double average_spacing = 0;            ///< h: mean distance to the 6 nearest neighbours
  /// the noise of the points in units of h: the median over the points of the residual of the
  /// quadric fitted to their neighbours, divided by their spacing (measured before any smoothing).
  /// Clean samples and meshes measure below 0.15, noisy scans 0.3 and more.
  double noise_level = 0;
  bool points_smoothed = false;          ///< the points were smoothed (`Parameters::point_smoothing()`)
  /// @}

  /// \name Normals (Section 4.2)
  /// @{
  bool normals_from_input = false;       ///< the normals came through `normal_map`
  bool input_normals_reoriented = false; ///< the input normals were not consistently oriented and were oriented again
  std::size_t unoriented_normals = 0;    ///< points the orientation did not reach (not used further)
  bool normals_flipped = false;          ///< all normals were flipped to point outwards
  std::size_t orientation_seam_flips = 0; ///< normals flipped where the orientation had hopped between two parts close together
  std::size_t optimization_kept = 0;     ///< points whose optimised normal degenerated (input normal kept)
  std::size_t solver_iterations = 0;     ///< conjugate gradient iterations of the coupled system
  /// @}

  /// \name Feature points (Section 4.1)
  /// @{
  std::size_t feature_points = 0;        ///< hybrid feature points
  std::size_t distance_feature_points = 0;  ///< of which extremes of the distance field substitution
  std::size_t curvature_feature_points = 0; ///< of which extremes of the mean curvature
  /// @}

  /// \name Pairs and centroids (Section 4.3)
  /// @{
  std::size_t pairs_on_ray = 0;          ///< relevant point found in the ray tube (`Relevant_point_rule::Ray_tube` only)
  std::size_t pairs_fallback = 0;        ///< relevant point by the paper's nearest rule: every pair with `Relevant_point_rule::Paper_nearest`, the pairs without a tube point with `Ray_tube`
  std::size_t pairs_without_facet = 0;   ///< feature points whose normal gives no relevant facet
  std::size_t pairs_without_relevant_point = 0; ///< feature points with no admissible opposite point
  std::size_t pairs_rejected_long = 0;   ///< pairs longer than their neighbours' mean (toe-tip rule)
  std::size_t pairs_kept_in_gaps = 0;    ///< long pairs that still gave a centroid, far from the others (`Parameters::long_pair_gap_factor()`)
  std::size_t pairs_rejected_skewed = 0; ///< pairs whose chord meets the surface obliquely at the relevant point
  std::size_t pairs_rejected_outside = 0; ///< centroids outside the shape (chords through the air between parts)
  std::size_t pairs_rejected_ball = 0;   ///< centroids too close to the surface
  std::size_t thin_pairs = 0;            ///< pairs shorter than 3 spacings at their feature point: chords across a thin or flat part
  /// thin pairs exceed 20% of the pairs, or more than half of the feature points find no
  /// opposite side: the shape has thin or flat parts (or is an open, single-view scan), where
  /// the skeleton is unreliable
  bool thin_part_warning = false;
  /// no cross-section centroid on a shape with the thin-part warning: the skeleton was built
  /// from the means of the points within 4 spacings of each feature point instead, a connected
  /// graph over the extent of the thin part rather than a curve skeleton
  bool surface_fallback = false;
  std::size_t centroids = 0;             ///< cross-section centroids
  /// @}

  /// \name Level sets (not in the paper)
  /// @{
  bool level_sets = false;               ///< the skeleton was made from level sets (with `Skeleton_method::Level_sets`, or with `Automatic` after the paper's pairing failed), not from the centroids
  std::size_t level_set_pieces = 0;      ///< connected pieces of the slices, after merging ring fragments and cutting the fronts through a volume
  std::size_t level_set_fronts_cut = 0;  ///< pieces that crossed a volume of points (the foliage of a crown), cut into chunks about a slice wide
  std::size_t level_set_cycles = 0;      ///< cycles kept: long, strong and spanning a range of the geodesic distance
  std::size_t level_set_cycles_removed = 0; ///< cycles of the pieces' adjacency left out: round a tube, weak contacts
  std::size_t level_set_spurs = 0;       ///< terminal chains shorter than twice the radius of their junction, removed
  /// @}

  /// \name Clustering (Section 5)
  /// @{
  std::size_t spectral_clusters = 0;     ///< K, from the eigengap
  std::size_t groups = 0;                ///< groups after the spatial split of the clusters
  bool spectral_subsampled = false;      ///< clustering ran on a farthest-point subsample
  std::size_t skeletal_points = 0;       ///< skeletal points after region growing
  std::size_t region_growing_passes = 0; ///< region-growing passes over all groups
  std::size_t skeletal_points_outside = 0; ///< skeletal points outside the shape, left out of the graph
  /// @}

  /// \name Skeleton (Section 6)
  /// @{
  std::size_t pruned_branches = 0;       ///< terminal branches removed
  std::size_t tube_pruned_branches = 0;  ///< terminal branches removed because their tip lies inside the tube of another part
  std::size_t thin_parts_added = 0;      ///< parts that the skeleton did not reach, given a skeleton of their own (`Parameters::complete_thin_parts()`)
  std::size_t merged_junctions = 0;      ///< over-junction merges
  std::size_t loops_added = 0;           ///< loops formed by loop forming (each one edge, or two through a new vertex)
  std::size_t smoothed_vertices = 0;     ///< vertices moved by smoothing
  std::size_t skeleton_vertices = 0;     ///< vertices of the result
  std::size_t skeleton_edges = 0;        ///< edges of the result
  std::size_t skeleton_components = 0;   ///< connected components of the result
  std::size_t objects = 0;               ///< objects (components of the points at the sampling scale) with a skeleton
  /// @}

  /// wall-clock seconds per stage, in the order the stages ran. With the parallel tag, most
  /// jet fits of the curvature (`features`) run during `normals`, alongside the sequential
  /// minimum spanning tree, and count there.
  std::vector<std::pair<std::string, double> > stage_seconds;
};

} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_STATISTICS_H
