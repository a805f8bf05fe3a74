// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers


#ifndef CGAL_POINT_SET_SKELETONIZATION_INTERNAL_INPUT_PREPARATION_H
#define CGAL_POINT_SET_SKELETONIZATION_INTERNAL_INPUT_PREPARATION_H

// The input stage: the user's points are copied in double precision and checked, points that
// (nearly) coincide are merged into one distinct point, the distinct points are put in Morton
// order and made relative to the lowest corner of their box; then the k-nearest-neighbour
// cache that every stage shares is filled.
//
// Two numberings follow: the input index of a point is its position in the user's range; the
// internal index numbers the distinct points in internal order. Every stage works on
// internal indices; the results are reported by input index.

#include <CGAL/Point_set_skeletonization/Exceptions.h>
#include <CGAL/Point_set_skeletonization/internal/Neighbor_search.h>
#include <CGAL/Point_set_skeletonization/internal/conversions.h>
#include <CGAL/Point_set_skeletonization/internal/parallel_for.h>
#include <CGAL/Point_set_skeletonization/internal/pipeline_data.h>
#include <CGAL/Point_set_skeletonization/internal/constants.h>
#include <CGAL/Point_set_skeletonization/internal/principal_components.h>

#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {
namespace internal {

struct Prepared_input
{
  std::vector<Vec3> positions;                 // by internal index, relative to `origin`
  std::vector<std::size_t> input_to_internal;  // the distinct point of every input point
  std::vector<std::size_t> internal_to_input;  // the first input point of every distinct point
  Vec3 origin = Vec3::Zero();                  // the lowest corner of the box of the input
  std::size_t merged_duplicates = 0;
};

/// throws `Invalid_input::Too_few_points`: "too few `what`: `n` (at least `min_points` are needed)".
inline void throw_too_few(const char* what, std::size_t n, std::size_t min_points)
{
  std::ostringstream s;
  s << "too few " << what << ": " << n << " (at least " << min_points << " are needed)";
  throw Invalid_input(Invalid_input::Too_few_points, s.str());
}

namespace input_preparation_impl {

template <class PointRange, class PointMap, class GT>
std::vector<Vec3> copy_finite_points(const PointRange& range, const PointMap& point_map, const GT& traits)
{
  std::vector<Vec3> input(range.size());
  std::size_t non_finite = 0, first_non_finite = 0, i = 0;
  for(const auto& element : range)
  {
    input[i] = to_vec3(traits, get(point_map, element));
    if(!input[i].allFinite() && non_finite++ == 0) first_non_finite = i;
    ++i;
  }
  if(non_finite > 0)
  {
    std::ostringstream s;
    s << non_finite << " point(s) with a non-finite coordinate, the first at index " << first_non_finite;
    throw Invalid_input(Invalid_input::Non_finite_coordinate, s.str());
  }
  return input;
}

// Squared distances must stay within double arithmetic; all points identical is left to
// the count of distinct points.
inline void check_coordinate_range(double extent)
{
  if(!(extent <= 1e150) || (extent > 0 && extent < 1e-150))
  {
    std::ostringstream s;
    s << "the points span " << extent << " along an axis: beyond 1e150 or below 1e-150, squared distances "
      << "overflow or underflow; rescale the points";
    throw Invalid_input(Invalid_input::Coordinate_range, s.str());
  }
}

// The representative of every point: the first (by input index) of the points in its cell of
// a grid of 1e-9 box diagonals. Such near duplicates would make 1/|p_j - p_i| of Eq. (3)
// infinite.
template <class ConcurrencyTag>
std::vector<std::size_t> duplicate_representatives(const std::vector<Vec3>& input, const Vec3& lo, const Vec3& hi)
{
  const std::size_t n = input.size();
  const double cell = duplicate_cell_fraction * (hi - lo).norm();
  std::vector<std::array<std::int64_t, 3> > keys(n);
  for(std::size_t i = 0; i < n; ++i)
    for(int a = 0; a < 3; ++a)
      keys[i][a] = cell > 0 ? std::int64_t(std::floor((input[i][a] - lo[a]) / cell)) : 0;
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  sort_totally<ConcurrencyTag>(order.begin(), order.end(),
    [&](std::size_t a, std::size_t b) { return keys[a] < keys[b] || (keys[a] == keys[b] && a < b); });
  std::vector<std::size_t> representative(n);
  for(std::size_t r = 0; r < n; ++r)
  {
    const std::size_t i = order[r];
    representative[i] = (r > 0 && keys[order[r - 1]] == keys[i]) ? representative[order[r - 1]] : i;
  }
  return representative;
}

// Internal order: along a Morton curve, ties by coordinates. Neighbours then sit close in
// memory (every stage walks neighbour lists), and the order does not depend on the order of
// the input.
template <class ConcurrencyTag>
void sort_along_morton_curve(const std::vector<Vec3>& input, const Vec3& lo, double extent,
                             std::vector<std::size_t>& distinct)
{
  std::vector<std::uint64_t> code(input.size(), 0);
  for(std::size_t i : distinct) code[i] = morton_code(input[i], lo, extent);
  // distinct points differ in a coordinate: a total order
  sort_totally<ConcurrencyTag>(distinct.begin(), distinct.end(), [&](std::size_t a, std::size_t b)
  {
    if(code[a] != code[b]) return code[a] < code[b];
    return std::lexicographical_compare(input[a].data(), input[a].data() + 3, input[b].data(), input[b].data() + 3);
  });
}

// the mean distance from point i to the first `spacing_neighbors` of its neighbours `row`
inline double mean_distance(const std::vector<Vec3>& positions, std::size_t i, const std::size_t* row)
{
  double sum = 0;
  for(std::size_t j = 0; j < spacing_neighbors; ++j) sum += (positions[row[j]] - positions[i]).norm();
  return sum / double(spacing_neighbors);
}

// A flat or linear cloud has no volume and no cross-sections.
inline void check_volume(const std::vector<Vec3>& positions)
{
  const Vec3 values = principal_components(positions).values;
  if(!(values[0] > flatness_ratio * values[2]))
    throw Invalid_input(Invalid_input::Degenerate_point_set,
                        "the points are (nearly) coplanar or collinear: there is no volume to skeletonize");
}

} // namespace input_preparation_impl

/// copies and checks the input; throws `Invalid_input` with the reason.
template <class ConcurrencyTag, class PointRange, class PointMap, class GT>
Prepared_input prepare_input(const PointRange& range, const PointMap& point_map, const GT& traits,
                             std::size_t min_points)
{
  namespace impl = input_preparation_impl;
  const std::size_t n = range.size();
  if(n < min_points) throw_too_few("points", n, min_points);
  const std::vector<Vec3> input = impl::copy_finite_points(range, point_map, traits);

  Vec3 lo = input[0], hi = input[0];
  for(const Vec3& p : input) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  const double extent = (hi - lo).maxCoeff();
  impl::check_coordinate_range(extent);

  Prepared_input prepared;
  const std::vector<std::size_t> representative = impl::duplicate_representatives<ConcurrencyTag>(input, lo, hi);
  for(std::size_t i = 0; i < n; ++i)
    if(representative[i] == i) prepared.internal_to_input.push_back(i);
  impl::sort_along_morton_curve<ConcurrencyTag>(input, lo, extent, prepared.internal_to_input);
  const std::size_t m = prepared.internal_to_input.size();
  std::vector<std::size_t> internal_of(n, no_index);
  for(std::size_t j = 0; j < m; ++j) internal_of[prepared.internal_to_input[j]] = j;
  prepared.input_to_internal.resize(n);
  for(std::size_t i = 0; i < n; ++i) prepared.input_to_internal[i] = internal_of[representative[i]];
  prepared.merged_duplicates = n - m;
  if(m < min_points) throw_too_few("distinct points", m, min_points);

  // Internal coordinates are relative to the lowest corner of the box, so that a cloud far
  // from the origin (coordinates around 1e12, ulp 1e-4) keeps the precision of one near it:
  // p - lo is exact for coordinates within a factor 2 of the corner (Sterbenz), and the
  // result does not depend on where the cloud is.
  prepared.origin = lo;
  prepared.positions.resize(m);
  for(std::size_t j = 0; j < m; ++j) prepared.positions[j] = input[prepared.internal_to_input[j]] - lo;
  impl::check_volume(prepared.positions);
  return prepared;
}

/// fills `neighbors` with the `k` nearest other points of every point (`k` below the number
/// of points) and `spacing` with the mean distance of every point to its `spacing_neighbors` nearest.
template <class ConcurrencyTag, class GT>
void cache_neighbors(const Neighbor_search<GT>& search, const std::vector<typename GT::Point_3>& points,
                     const std::vector<Vec3>& positions, std::size_t k,
                     Neighbor_lists& neighbors, std::vector<double>& spacing)
{
  neighbors.k = k;
  neighbors.indices.assign(points.size() * k, 0);
  spacing.assign(points.size(), 0.);
  parallel_for<ConcurrencyTag>(points.size(), [&](std::size_t i)
  {
    std::size_t* row = neighbors.indices.data() + i * k;
    search.k_nearest(points[i], k, row, i);  // k < n: the row is full
    spacing[i] = input_preparation_impl::mean_distance(positions, i, row);
  });
}

/// updates the cache of `cache_neighbors()` after some points were removed: `keep` marks the
/// points kept, `new_index` numbers them (in the same order), `search`, `points` and
/// `positions` hold them, and `neighbors.k` stays below their number. A row whose neighbours
/// were all kept holds the same neighbours, renumbered (no point came nearer, and ties keep
/// their order); the other rows are searched again. The result is that of `cache_neighbors()`.
template <class ConcurrencyTag, class GT>
void remove_from_neighbor_cache(const Neighbor_search<GT>& search, const std::vector<typename GT::Point_3>& points,
                                const std::vector<Vec3>& positions, const std::vector<char>& keep,
                                const std::vector<std::size_t>& new_index,
                                Neighbor_lists& neighbors, std::vector<double>& spacing)
{
  const std::size_t k = neighbors.k;
  const Neighbor_lists old = std::move(neighbors);
  const std::vector<double> old_spacing = std::move(spacing);
  std::vector<std::size_t> old_index(points.size());
  for(std::size_t j = 0; j < keep.size(); ++j)
    if(keep[j]) old_index[new_index[j]] = j;
  neighbors.k = k;
  neighbors.indices.assign(points.size() * k, 0);
  spacing.assign(points.size(), 0.);
  parallel_for<ConcurrencyTag>(points.size(), [&](std::size_t i)
  {
    std::size_t* row = neighbors.indices.data() + i * k;
    const std::size_t* old_row = old.begin(old_index[i]);
    if(std::all_of(old_row, old_row + k, [&](std::size_t j) { return keep[j] != 0; }))
    {
      for(std::size_t t = 0; t < k; ++t) row[t] = new_index[old_row[t]];
      spacing[i] = old_spacing[old_index[i]];
      return;
    }
    search.k_nearest(points[i], k, row, i);
    spacing[i] = input_preparation_impl::mean_distance(positions, i, row);
  });
}

} // namespace internal
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_INTERNAL_INPUT_PREPARATION_H
