// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_EXTRACT_HYBRID_FEATURE_POINT_SKELETON_H
#define CGAL_EXTRACT_HYBRID_FEATURE_POINT_SKELETON_H

#if !defined(CGAL_EIGEN3_ENABLED) && !defined(DOXYGEN_RUNNING)
#error "extract_hybrid_feature_point_skeleton needs Eigen (link CGAL::Eigen3_support)"
#endif

#include <CGAL/Hybrid_feature_point_skeletonization.h>
#include <CGAL/Point_set_skeletonization/internal/named_parameters.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/tags.h>

#include <functional>
#include <type_traits>

namespace CGAL {

namespace Point_set_skeletonization {

namespace internal_np {

// the tags of the package's own named parameters (CGAL's list of tags is closed)
enum settings_t { settings };
enum statistics_t { statistics };

} // namespace internal_np

/// \brief the named parameters of `extract_hybrid_feature_point_skeleton()` that \cgal does not have.
///
/// Each takes, as an optional last argument, the chain of named parameters to append to, so
/// that they combine with \cgal's: `settings(p, CGAL::parameters::point_map(pm))`, or
/// `settings(p).point_map(pm)` (\cgal's named parameters chain behind them).
namespace parameters {

/// \ingroup PkgPointSetSkeletonizationRef
/// the algorithm settings
inline Named_function_parameters<Parameters, internal_np::settings_t>
settings(const Parameters& p)
{
  return Named_function_parameters<Parameters, internal_np::settings_t>(p);
}

/// \ingroup PkgPointSetSkeletonizationRef
/// the algorithm settings, appended to the named parameters `np`
template <class T, class Tag, class Base>
Named_function_parameters<Parameters, internal_np::settings_t, Named_function_parameters<T, Tag, Base> >
settings(const Parameters& p, const Named_function_parameters<T, Tag, Base>& np)
{
  return Named_function_parameters<Parameters, internal_np::settings_t, Named_function_parameters<T, Tag, Base> >(p, np);
}

/// \ingroup PkgPointSetSkeletonizationRef
/// where to copy the statistics of the run
inline Named_function_parameters<Statistics*, internal_np::statistics_t>
statistics(Statistics& s)
{
  return Named_function_parameters<Statistics*, internal_np::statistics_t>(&s);
}

/// \ingroup PkgPointSetSkeletonizationRef
/// where to copy the statistics of the run, appended to the named parameters `np`
template <class T, class Tag, class Base>
Named_function_parameters<Statistics*, internal_np::statistics_t, Named_function_parameters<T, Tag, Base> >
statistics(Statistics& s, const Named_function_parameters<T, Tag, Base>& np)
{
  return Named_function_parameters<Statistics*, internal_np::statistics_t, Named_function_parameters<T, Tag, Base> >(&s, np);
}

} // namespace parameters

namespace internal {

template <class T> struct Is_point_set_3 : std::false_type {};
template <class P, class V> struct Is_point_set_3<CGAL::Point_set_3<P, V> > : std::true_type {};

// Normals: those of the normal_map named parameter; else, for a Point_set_3, its normal
// property when it has one (as in Point_set_processing_3); else they are estimated.
template <class Skeletonization, class PointRange, class NamedParameters>
void set_input_normals(Skeletonization& skeletonization, const PointRange& points, const NamedParameters& np)
{
  typedef Named_parameters_helper<PointRange, NamedParameters> Helper;
  if constexpr(Helper::has_normal_map())
    skeletonization.set_input_normals(Helper::normal_map(points, np));
  else if constexpr(Is_point_set_3<PointRange>::value)
  {
    if(points.has_normal_map())
      skeletonization.set_input_normals(points.normal_map());
  }
}

} // namespace internal
} // namespace Point_set_skeletonization

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief extracts the curve skeleton of the point cloud `points` into `skeleton`, with the
/// method of hybrid feature point shifting and clustering.
///
/// \tparam ConcurrencyTag `Sequential_tag`, `Parallel_tag` or `Parallel_if_available_tag`;
///   the result does not depend on it. <b>%Default:</b> `Parallel_if_available_tag`
/// \tparam PointRange a random access range of points (for example `Point_set_3`)
/// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
///
/// \param points the input points; never modified
/// \param skeleton the output, cleared first
/// \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{point_map}
///     \cgalParamDescription{a property map associating points to the elements of the point set `points`}
///     \cgalParamType{a model of `ReadablePropertyMap` whose key type is the value type of the iterator of `PointRange` and whose value type is `geom_traits::Point_3`}
///     \cgalParamDefault{`CGAL::Identity_property_map<geom_traits::Point_3>`, or `points.point_map()` for a `Point_set_3`}
///   \cgalParamNEnd
///   \cgalParamNBegin{normal_map}
///     \cgalParamDescription{a property map associating oriented unit normals to the elements of the point set `points`; if given, the normals are not estimated}
///     \cgalParamType{a model of `ReadablePropertyMap` whose key type is the value type of the iterator of `PointRange` and whose value type is `geom_traits::Vector_3`}
///     \cgalParamDefault{for a `Point_set_3` with a normal property, `points.normal_map()` (as in Point_set_processing_3); otherwise the normals are estimated}
///   \cgalParamNEnd
///   \cgalParamNBegin{Point_set_skeletonization::parameters::settings}
///     \cgalParamDescription{the algorithm settings}
///     \cgalParamType{`Point_set_skeletonization::Parameters`}
///     \cgalParamDefault{`Point_set_skeletonization::Parameters()`}
///   \cgalParamNEnd
///   \cgalParamNBegin{Point_set_skeletonization::parameters::statistics}
///     \cgalParamDescription{where to copy the statistics of the run (the thin-part warning, the counts of every stage, the times), also when the run is cancelled or throws `Invalid_input`}
///     \cgalParamType{`Point_set_skeletonization::Statistics&`}
///     \cgalParamDefault{unused}
///   \cgalParamNEnd
///   \cgalParamNBegin{random_seed}
///     \cgalParamDescription{the seed of the k-means restarts; overrides `Parameters::random_seed()` of the settings}
///     \cgalParamType{unsigned int}
///     \cgalParamDefault{the seed of the settings}
///   \cgalParamNEnd
///   \cgalParamNBegin{callback}
///     \cgalParamDescription{a mechanism to get feedback on the advancement of the algorithm while it's running and to interrupt it if needed}
///     \cgalParamType{an instance of `std::function<bool(double)>`.}
///     \cgalParamDefault{unused}
///     \cgalParamExtra{It is called regularly with the fraction done in [0,1]. If it returns `false`, the algorithm stops, the skeleton is left empty and the function returns `false`.}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{an instance of a geometric traits class}
///     \cgalParamType{a model of `PointSetSkeletonizationTraits`}
///     \cgalParamDefault{a \cgal Kernel deduced from the point type, using `CGAL::Kernel_traits`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// `Point_set_skeletonization::parameters::settings()` and
/// `Point_set_skeletonization::parameters::statistics()` take the rest of the chain as their
/// last argument, for example
/// `statistics(stats, settings(Parameters().pruning_threshold(0.2), CGAL::parameters::point_map(pm)))`.
///
/// \returns `false` if the callback cancelled the run, `true` otherwise.
/// \throws Point_set_skeletonization::Invalid_input when the input cannot give a skeleton
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class PointRange,
          class T = bool, class Tag = internal_np::all_default_t, class Base = internal_np::No_property>
bool extract_hybrid_feature_point_skeleton(
  const PointRange& points,
  Point_set_skeletonization::Skeleton<typename Point_set_skeletonization::internal::Named_parameters_helper<PointRange, Named_function_parameters<T, Tag, Base> >::Geom_traits>& skeleton,
  const Named_function_parameters<T, Tag, Base>& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  namespace PSS = Point_set_skeletonization;
  typedef PSS::internal::Named_parameters_helper<PointRange, Named_function_parameters<T, Tag, Base> > Helper;
  typedef typename Helper::Point_map Point_map;
  typedef typename Helper::Geom_traits Geom_traits;
  typedef Hybrid_feature_point_skeletonization<PointRange, Geom_traits, Point_map, ConcurrencyTag> Skeletonization;

  Skeletonization skeletonization(points, Helper::point_map(points, np), Helper::geom_traits(points, np));
  PSS::Parameters settings = choose_parameter(get_parameter(np, PSS::internal_np::settings), PSS::Parameters());
  settings.random_seed(choose_parameter(get_parameter(np, internal_np::random_seed), settings.random_seed()));
  skeletonization.set_options(settings);
  skeletonization.set_callback(choose_parameter(get_parameter(np, internal_np::callback), std::function<bool(double)>()));
  PSS::internal::set_input_normals(skeletonization, points, np);

  PSS::Statistics* statistics = choose_parameter(get_parameter(np, PSS::internal_np::statistics), static_cast<PSS::Statistics*>(nullptr));
  bool done = false;
  try
  {
    done = skeletonization(skeleton);
  }
  catch(const PSS::Invalid_input&)
  {
    if(statistics != nullptr) *statistics = skeletonization.statistics();
    throw;
  }
  if(statistics != nullptr) *statistics = skeletonization.statistics();
  return done;
}

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief same as above with the settings `options`, as the named parameter
/// `Point_set_skeletonization::parameters::settings(options)` would give them.
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class PointRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
bool extract_hybrid_feature_point_skeleton(
  const PointRange& points,
  Point_set_skeletonization::Skeleton<typename Point_set_skeletonization::internal::Named_parameters_helper<PointRange, NamedParameters>::Geom_traits>& skeleton,
  const Point_set_skeletonization::Parameters& options,
  const NamedParameters& np = CGAL::parameters::default_values())
{
  return extract_hybrid_feature_point_skeleton<ConcurrencyTag>(
    points, skeleton, Point_set_skeletonization::parameters::settings(options, np));
}

} // namespace CGAL

#endif // CGAL_EXTRACT_HYBRID_FEATURE_POINT_SKELETON_H
