// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_POINT_SET_SKELETONIZATION_INTERNAL_FEATURE_POINT_SHIFTING_H
#define CGAL_POINT_SET_SKELETONIZATION_INTERNAL_FEATURE_POINT_SHIFTING_H

// Section 4.3: from pairs to cross-section centroids. A pair much longer than those of its
// neighbouring features (the "toe tip" case) is rejected, unless it is only a little longer
// and its centroid would fill a gap between the others; so is a centroid that lies closer
// to the surface than a fraction of its step (a true section centre is about `step` from
// the surface; a flat end cap paired with the other cap fails this). The survivors are
// shifted by half the pair length along the inward normal (or put at the pair midpoint).

#include <CGAL/Point_set_skeletonization/Parameters.h>
#include <CGAL/Point_set_skeletonization/internal/Neighbor_search.h>
#include <CGAL/Point_set_skeletonization/internal/parallel_for.h>
#include <CGAL/Point_set_skeletonization/internal/pipeline_data.h>
#include <CGAL/Point_set_skeletonization/internal/conversions.h>
#include <CGAL/Point_set_skeletonization/internal/pair_length_reference.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {
namespace internal {

struct Shifting_settings
{
  explicit Shifting_settings(const Parameters& p = Parameters())
    : k(p.number_of_neighbors()), long_pair_factor(p.long_pair_factor()), long_pair_gap_factor(p.long_pair_gap_factor()),
      ball_ratio(p.ball_ratio()),
      min_chord_cosine(std::cos(p.max_chord_angle() * 3.14159265358979323846 / 180.)), rule(p.centroid_rule())
  {}

  std::size_t k;                   // features whose mean pair length is the reference
  double long_pair_factor;         // gamma
  double long_pair_gap_factor;     // a longer pair up to this factor fills a gap (0 = off)
  double ball_ratio;               // beta (0 = off)
  double min_chord_cosine;         // cosine of the largest angle between chord and N_r (-1 = off)
  Point_set_skeletonization::Centroid_rule rule;
};

struct Shifting_result
{
  std::vector<Centroid> centroids;
  std::size_t rejected_long = 0;
  std::size_t long_kept_in_gaps = 0;
  std::size_t rejected_ball = 0;
  std::size_t rejected_skewed = 0;
  std::size_t rejected_outside = 0;
};

// `pairs[i]` is valid when `valid[i]`; `normals[i]` and `curvatures[i]` are those of the
// feature of pair i; `point_normals` are the normals of all points (for the relevant points).
template <class ConcurrencyTag, class GT>
Shifting_result shift_feature_points(const Neighbor_search<GT>& search,
                                     const std::vector<Vec3>& positions,
                                     const std::vector<Feature_pair>& pairs,
                                     const std::vector<char>& valid,
                                     const std::vector<Vec3>& normals,
                                     const std::vector<double>& curvatures,
                                     const std::vector<Vec3>& point_normals,
                                     const Shifting_settings& settings,
                                     const GT& traits)
{
  Shifting_result result;

  std::vector<std::size_t> with_pair;
  for(std::size_t i = 0; i < pairs.size(); ++i) if(valid[i]) with_pair.push_back(i);
  if(with_pair.empty()) return result;

  // the reference length of each pair: the mean over the k nearest other features with pairs
  std::vector<Vec3> feature_positions;
  std::vector<double> lengths;
  for(std::size_t i : with_pair)
  {
    feature_positions.push_back(positions[pairs[i].feature]);
    lengths.push_back(pairs[i].length);
  }
  const Pair_length_reference reference(feature_positions, lengths);

  enum Verdict : char { Kept, Long, Gap_candidate, Gap_kept, Skewed, Outside, Ball };
  std::vector<char> verdict(with_pair.size(), Kept);
  std::vector<Centroid> candidates(with_pair.size());
  parallel_for<ConcurrencyTag>(with_pair.size(), [&](std::size_t w)
  {
    const Feature_pair& pair = pairs[with_pair[w]];
    double mean;
    bool long_pair = false;
    if(reference.mean_near_pair(w, settings.k, mean) && pair.length > settings.long_pair_factor * mean)
    {
      long_pair = true;
      if(!(pair.length <= settings.long_pair_gap_factor * mean)) { verdict[w] = Long; return; }
    }
    // a long pair that fails another check counts as long, as without the gaps
    auto reject = [&](Verdict v) { verdict[w] = long_pair ? Long : v; };
    const Vec3 chord = (positions[pair.relevant] - positions[pair.feature]) / pair.length;
    if(chord.dot(point_normals[pair.relevant]) < settings.min_chord_cosine) { reject(Skewed); return; }
    Centroid c;
    c.feature = pair.feature;
    c.relevant = pair.relevant;
    c.normal = normals[with_pair[w]];
    c.curvature = curvatures[with_pair[w]];
    c.step = 0.5 * pair.length;
    if(settings.rule == Point_set_skeletonization::Centroid_rule::Midpoint)
      c.position = 0.5 * (positions[pair.feature] + positions[pair.relevant]);
    else
      c.position = positions[pair.feature] - c.step * c.normal;
    // A centroid outside the shape (a chord through the air between two parts) faces the
    // outward normal of its nearest surface point.
    const std::size_t q = search.nearest(to_point(traits, c.position));
    if((c.position - positions[q]).dot(point_normals[q]) > 0) { reject(Outside); return; }
    if(settings.ball_ratio > 0 && (positions[q] - c.position).norm() < settings.ball_ratio * c.step)
    {
      reject(Ball);
      return;
    }
    candidates[w] = c;
    if(long_pair) verdict[w] = Gap_candidate;
  });

  // A long pair that passes the other tests still gives a centroid where no kept centroid
  // lies within its step (about the local radius): with the factor of the paper, about half
  // of the pairs of a uniform tube are longer than their neighbours' mean, and a thin part
  // is left with gaps between its centroids.
  std::vector<Vec3> kept_positions;
  bool gap_candidates = false;
  for(std::size_t w = 0; w < with_pair.size(); ++w)
  {
    if(verdict[w] == Kept) kept_positions.push_back(candidates[w].position);
    gap_candidates = gap_candidates || verdict[w] == Gap_candidate;
  }
  if(gap_candidates && !kept_positions.empty())
  {
    const Position_search kept(kept_positions);
    parallel_for<ConcurrencyTag>(with_pair.size(), [&](std::size_t w)
    {
      if(verdict[w] != Gap_candidate) return;
      const Centroid& c = candidates[w];
      verdict[w] = (kept_positions[kept.nearest(c.position)] - c.position).norm() > c.step ? Gap_kept : Long;
    });
  }
  for(std::size_t w = 0; w < with_pair.size(); ++w)
  {
    // a candidate left over (no centroid was kept at all) stays long
    if(verdict[w] == Long || verdict[w] == Gap_candidate) { ++result.rejected_long; continue; }
    if(verdict[w] == Skewed) { ++result.rejected_skewed; continue; }
    if(verdict[w] == Outside) { ++result.rejected_outside; continue; }
    if(verdict[w] == Ball) { ++result.rejected_ball; continue; }
    if(verdict[w] == Gap_kept) ++result.long_kept_in_gaps;
    result.centroids.push_back(candidates[w]);
  }
  return result;
}

// The fallback of a shape without opposite sides at the sampling scale: a plate thinner than
// the reach of the normal orientation (both sheets get normals of one sign), a single-view
// scan, an open sheet. No chord crosses such a part, so there is no cross-section centroid;
// the mean of the points within `radius` of each seed, shifted a few times, stands in for it
// (near the mid-surface of a plate thinner than `radius`), with the local radius radius / 2.
// The result spans the part's extent instead of following its cross-sections: the caller
// flags it.
template <class ConcurrencyTag, class GT>
Shifting_result ball_mean_centroids(const Neighbor_search<GT>& search,
                                    const std::vector<Vec3>& positions,
                                    const std::vector<std::size_t>& seeds,
                                    const std::vector<Vec3>& normals,
                                    const std::vector<double>& curvatures,
                                    double radius,
                                    const GT& traits)
{
  Shifting_result result;
  result.centroids.resize(seeds.size());
  parallel_for<ConcurrencyTag>(seeds.size(), [&](std::size_t s)
  {
    // A ball about a surface point holds more of its own side than of the other: a few
    // mean-shift steps (each ball about the last mean) make the two sides balance.
    std::vector<std::size_t> ball;
    Vec3 centre = positions[seeds[s]];
    for(int step = 0; step < 4; ++step)
    {
      search.within_radius(to_point(traits, centre), radius, ball);
      if(ball.empty()) break;
      Vec3 mean = Vec3::Zero();
      for(std::size_t q : ball) mean += positions[q];
      centre = mean / double(ball.size());
    }
    Centroid& c = result.centroids[s];
    c.position = centre;
    c.feature = c.relevant = seeds[s];
    c.normal = normals[s];
    c.curvature = curvatures[s];
    c.step = 0.5 * radius;  // the half-thickness of a part that the ball spans, at most
  });
  return result;
}

} // namespace internal
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_INTERNAL_FEATURE_POINT_SHIFTING_H
