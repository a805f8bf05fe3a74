// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_POINT_SET_SKELETONIZATION_INTERNAL_MEAN_CURVATURE_H
#define CGAL_POINT_SET_SKELETONIZATION_INTERNAL_MEAN_CURVATURE_H

// Section 4.1: the mean curvature H of every point, from CGAL's jet fitting
// (Monge_via_jet_fitting) on the point and its nearest neighbours, signed by the oriented
// normal. With outward normals, convex parts get H < 0 (a sphere of radius R: -1/R).

#include <CGAL/Point_set_skeletonization/internal/Neighbor_search.h>
#include <CGAL/Point_set_skeletonization/internal/parallel_for.h>
#include <CGAL/Point_set_skeletonization/internal/pipeline_data.h>
#include <CGAL/Point_set_skeletonization/internal/conversions.h>
#include <CGAL/Monge_via_jet_fitting.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {
namespace internal {

// Jet fits made before the normals are oriented, on the full patch of each point (the point
// and its `k_geom - 1` nearest neighbours): the patch that compute_mean_curvatures fits
// wherever no neighbour is dropped, which is nearly everywhere. `h` is the mean curvature
// with respect to the fit's own normal `normal`.
template <class GT>
struct Full_patch_jet_fits
{
  std::vector<double> h;
  std::vector<typename GT::Vector_3> normal;
  bool empty() const { return h.empty(); }
};

inline std::size_t patch_neighbor_count(const Neighbor_lists& neighbors, std::size_t k_geom)
{
  return (std::min)(k_geom - 1, neighbors.k);
}

// The jet fit (degree 2, Monge degree 2) of point i and those of its `used` first
// neighbours that `keep` accepts, in that order: writes the mean curvature with respect to
// the fit's own normal to `h` and that normal to `normal`. Returns false (no fit) for fewer
// than 6 points.
template <class GT, class Keep>
bool fit_jet(const std::vector<typename GT::Point_3>& points, std::size_t i, const std::size_t* nb,
             std::size_t used, const Keep& keep, double& h, typename GT::Vector_3& normal)
{
  thread_local std::vector<typename GT::Point_3> patch;  // no allocation per point
  patch.clear();
  patch.push_back(points[i]);
  for(std::size_t j = 0; j < used; ++j)
    if(keep(nb[j])) patch.push_back(points[nb[j]]);
  if(patch.size() < 6) return false;
  typedef CGAL::Monge_via_jet_fitting<GT> Monge_fitting;
  Monge_fitting fitting;
  const typename Monge_fitting::Monge_form form = fitting(patch.begin(), patch.end(), 2, 2);
  normal = form.normal_direction();
  h = 0.5 * (CGAL::to_double(form.principal_curvatures(0)) + CGAL::to_double(form.principal_curvatures(1)));
  return true;
}

// Fills `fits` for every point. It needs no normal, so it can run while the normals are
// being oriented (Hybrid_feature_point_skeletonization runs it alongside CGAL's sequential
// minimum spanning tree).
template <class ConcurrencyTag, class GT>
void fit_jets_on_full_patches(const std::vector<typename GT::Point_3>& points, const Neighbor_lists& neighbors,
                              std::size_t k_geom, Full_patch_jet_fits<GT>& fits)
{
  const std::size_t n = points.size();
  const std::size_t used = patch_neighbor_count(neighbors, k_geom);
  fits.h.clear();
  fits.normal.clear();
  if(used + 1 < 6) return; // too few points for any fit: no prefit
  fits.h.assign(n, 0.);
  fits.normal.assign(n, typename GT::Vector_3(0, 0, 0));
  parallel_for<ConcurrencyTag>(n, [&](std::size_t i)
  {
    fit_jet<GT>(points, i, neighbors.begin(i), used, [](std::size_t) { return true; }, fits.h[i], fits.normal[i]);
  });
}

// `neighbors` holds at least `k_geom - 1` neighbours per point. Points whose fit is not
// possible (unoriented, or fewer than 6 same-sheet points) get H = 0 and valid = 0. Where
// `prefits` is not empty (fit_jets_on_full_patches) and no neighbour is dropped, its fit is
// taken instead of fitting again: the same patch in the same order gives the same numbers.
template <class ConcurrencyTag, class GT>
void compute_mean_curvatures(const std::vector<typename GT::Point_3>& points,
                             const std::vector<Vec3>& normals,
                             const std::vector<char>& oriented,
                             const Neighbor_lists& neighbors, std::size_t k_geom,
                             const GT& traits, const Full_patch_jet_fits<GT>& prefits,
                             std::vector<double>& curvature, std::vector<char>& valid)
{
  const std::size_t n = points.size();
  const std::size_t used = patch_neighbor_count(neighbors, k_geom);
  curvature.assign(n, 0.);
  valid.assign(n, 0);
  parallel_for<ConcurrencyTag>(n, [&](std::size_t i)
  {
    if(!oriented[i]) return;
    // neighbours on the other sheet of a thin part would spoil the fit
    const std::size_t* nb = neighbors.begin(i);
    auto same_sheet = [&](std::size_t j) { return oriented[j] && normals[j].dot(normals[i]) > 0; };
    double h = 0;
    typename GT::Vector_3 fit_normal;
    if(!prefits.empty() && std::all_of(nb, nb + used, same_sheet))
    {
      h = prefits.h[i];
      fit_normal = prefits.normal[i];
    }
    else if(!fit_jet<GT>(points, i, nb, used, same_sheet, h, fit_normal))
      return;
    // the sign CGAL's Monge_form::comply_wrt_given_normal() gives: it swaps the two
    // principal curvatures and negates them, which negates their mean exactly
    if(to_vector(traits, normals[i]) * fit_normal < 0) h = -h;
    if(!std::isfinite(h)) return;
    curvature[i] = h;
    valid[i] = 1;
  });
}

} // namespace internal
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_INTERNAL_MEAN_CURVATURE_H
