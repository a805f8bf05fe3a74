// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers


#ifndef CGAL_POINT_SET_SKELETONIZATION_INTERNAL_CONSTANTS_H
#define CGAL_POINT_SET_SKELETONIZATION_INTERNAL_CONSTANTS_H

// The fixed constants that decide behaviour without being settings, each with the reason
// for its value. Lengths are in average point spacings where they say so.

#include <cstddef>

namespace CGAL {
namespace Point_set_skeletonization {
namespace internal {

// Input

/// near duplicates are points in one cell of a grid of this fraction of the box diagonal:
/// far below any sampling, yet enough to keep 1/|p_j - p_i| of Eq. (3) finite
constexpr double duplicate_cell_fraction = 1e-9;
/// a cloud is flat (no volume, no cross-section) when its smallest covariance eigenvalue is
/// below this fraction of the largest
constexpr double flatness_ratio = 1e-8;
/// the local spacing of a point is its mean distance to this many nearest points
constexpr std::size_t spacing_neighbors = 6;

// A point whose outlier score exceeds this times the median score of all points is an outlier
// whatever its neighbours: above the largest score of every uniformly sampled model measured
// (3.3), and only the sparsest returns (under 1%) of a LiDAR tree.
constexpr double far_outlier_ratio = 5;

// Above this noise level (in spacings) `Point_smoothing::Automatic` smooths the points. The
// measure grows with the noise up to about 0.5, where the noise exceeds the spacing and the
// neighbourhoods become blobs: the ground-truth shapes with noise of 1% and 2% of the diagonal
// measure 0.48-0.53 and are smoothed to advantage (torus, genus 2 and star exact); noise of
// 0.3% (0.29-0.41), noisy mesh vertices (a horse, 0.37) and LiDAR trees (0.29-0.43) lose
// branches when smoothed; clean samples and meshes measure under 0.15.
constexpr double noisy_level = 0.45;
// Above this noise level (in spacings) a long pair does not fill a gap between centroids
// (`Parameters::long_pair_gap_factor()`): the noise scatters the pair lengths, and the long
// ones are more often wrong chords (a spur into the densely sampled eye of a noisy horse,
// 0.37; the stick human at 1% noise, 0.51, loses its hip junction). Clean samples and
// meshes measure under 0.15, misaligned scans of a statue 0.27.
constexpr double gap_filling_noise_level = 0.25;

// The neighbours of the jet fits of the smoothing, as a multiple of the geometry neighbours:
// noise of several spacings needs fits wider than those of the normals (measured: 1x loses 3
// of the 9 ground-truth shapes at 1% noise, 3x gains 3 and 5x loses a 2% case).
constexpr std::size_t smoothing_neighbor_factor = 3;

// Normals

/// given normals are oriented again when more than this share of neighbour pairs point to
/// opposite sides: scans often come with normals of arbitrary sign
constexpr double input_normal_disagreement = 0.05;
/// propagation takes the sign of a neighbour whose normal is within this angle (degrees)
/// of its own line, which keeps it on its own sheet where two sheets are close
constexpr double propagation_similar_angle = 30;
/// a link between two neighbours lies along the surface when the cosine of its angle with
/// both normals is at most this (a link across a gap or a thin part runs along them)
constexpr double seam_link_tangential = 0.3;
/// neighbours side by side on a sheet whose normals have a cosine above this lie on one
/// patch of consistent orientation
constexpr double seam_patch_agreement = 0.8;
/// two neighbours side by side on a sheet whose normals have a cosine below this lie on the
/// two sides of an orientation seam
constexpr double seam_link_opposite = -0.5;
/// two patches are joined by at least this many more links of one kind than of the other:
/// fewer are noise
constexpr std::size_t seam_min_links = 10;
/// the Laplacian weight h / |p_q - p_i| of the normal optimisation is capped here: random
/// sampling puts some neighbours at a tiny distance, and one of them would dominate
constexpr double laplacian_weight_cap = 4;

// Thin parts

/// a pair shorter than this many spacings (at its feature point: a mesh's rings of vertices
/// along a limb, dense along each ring, are not a thin part) crosses a part a few points thick
constexpr double thin_pair_spacings = 3;
/// the shape is flagged as thin when more than this share of the pairs are thin ...
constexpr double thin_pair_share = 0.2;
/// ... or when more than this share of the feature points find no opposite side
constexpr double unpaired_feature_share = 0.5;
/// the surface fallback's balls have this radius in spacings: wider than a plate that the
/// orientation cannot resolve (about 3 spacings thick with the default neighbourhood)
constexpr double surface_fallback_radius_factor = 4;

// Skeleton_method::Automatic: below this share of feature points with a centroid, the pairing
// failed on most of the surface (measured: at most 4.7% on the one-sided, 1%-noise and thin
// test shapes where the level sets do better, at least 8% on the clean ones)
constexpr double automatic_centroid_yield = 0.05;
/// a surface whose feature points' rays end without an opposite side less often than this
/// share is closed (measured: at most 4% on sparse mesh vertices, 11-32% on laser-scanned
/// trees and plants)
constexpr double closed_surface_fallback_share = 0.08;

// Clustering

/// the spectral clustering first computes this many top eigenpairs of each affinity slice,
/// and all `max_clusters() + 1` only when the eigengap rule needs more of the spectrum
constexpr std::size_t first_eigenpairs_per_slice = 12;
/// the eigenvalues of a positive semidefinite slice are taken as at least minus this, for
/// rounding
constexpr double eigenvalue_margin = 1e-9;
/// the squared Frobenius norm of a slice is taken as this share larger when it bounds the
/// eigenvalues not computed: the computed ones are only within the solver's tolerance (1e-10,
/// relative)
constexpr double frobenius_margin = 1e-8;

/// two centroids of one spectral cluster are in one group when closer than this many times
/// the median nearest-neighbour distance of the centroids (or than their local radius)
constexpr double group_link_factor = 3;
/// a region this many times wider than the median region spans a gap (the two sides of a
/// U), and region growing restarts elsewhere
constexpr double region_jump_factor = 3;

// Graph

/// on a crown full of foliage (level sets that cut fronts through a volume of points), the
/// pruning threshold is this share of `pruning_threshold()`: the twigs and clumps of leaves
/// are each shorter than a tenth of the tree, and hold its points
constexpr double foliage_pruning_factor = 0.5;
/// a loop is closed only where the way round through the graph is this many times longer
/// than the gap: a real handle, not a fold between two tips of one junction or a fingertip
/// against the palm
constexpr double loop_graph_distance_ratio = 8;
/// the same where the points of the two vertices touch on the surface (the next slice of a
/// tube): this many times
constexpr double loop_touching_graph_distance_ratio = 4;
/// the points of two vertices touch when their contact strength (neighbour pairs across over
/// k times the mean size of the two sets) is at least this
constexpr double band_touching_strength = 0.05;
/// where both ways between two touching vertices leave the shape, the one with the smaller
/// share of its samples outside still joins them if that share is at most this: the inside
/// test fails on a few samples where the normals of a thin or noisy tube flip (CGAL's knot at
/// 5 000 points, a tube a few spacings thick: 0.17-0.22 on two samplings; misaligned scans of
/// a statue: 0.08), while the way across the gap between two limbs is about half outside (0.44
/// and more measured)
constexpr double touching_outside_share = 0.25;
/// two corners of a cycle are twins (two strands side by side) when the way between them
/// along the cycle is at least this many times their distance: never on a circle (pi / 2 at
/// most), all along two strands that run side by side
constexpr double cycle_shortcut_ratio = 3;
/// where no edge inside connects two parts of the spanning tree, the edges through the air
/// are ranked by their length with the stretch outside counted this many times: the way along
/// a noisy limb whose chain has a gap (a tenth of it outside) goes before the shorter way
/// across to the next limb (half outside); measured: 7 to 11 give the same ground-truth
/// topologies, 13 loses the stick human at 1% noise, 5 keeps an edge between two hooves
constexpr double outside_length_weight = 9;
/// a terminal branch whose tip lies inside the tube of another part of the skeleton (noise
/// and outliers make these: a second strand beside a limb, a fork at its end) goes when it
/// is at most this many radii of its junction long, whatever its direction
constexpr double tube_spur_radii = 3;
/// or, longer, when it runs alongside that part: its direction near the tip within about 45
/// degrees of the part's (|cos| >= this), the tip beside it, not at one of its free ends
constexpr double tube_alongside_cosine = 0.7;
/// those branches are looked for only on input that was smoothed or had at least this share
/// of outliers (clean samples have at most a few, 1% in the box leaves 0.5-0.9% found)
constexpr double disturbed_outlier_share = 0.002;

} // namespace internal
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_INTERNAL_CONSTANTS_H
