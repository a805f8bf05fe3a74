// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_POINT_SET_SKELETONIZATION_EXCEPTIONS_H
#define CGAL_POINT_SET_SKELETONIZATION_EXCEPTIONS_H

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Point_set_skeletonization {

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief thrown, before any work, when the input cannot give a skeleton; `code()` says why.
class Invalid_input : public std::runtime_error
{
public:
  /// the reasons
  enum Code {
    Too_few_points,         ///< fewer points than `Parameters::min_points()`
    Non_finite_coordinate,  ///< a coordinate is NaN or infinite
    Degenerate_point_set,   ///< all points (nearly) collinear or coplanar: no volume to skeletonize
    No_oriented_normal,     ///< no normal could be oriented
    No_skeleton,            ///< no feature point found a relevant point: nothing to build on
    Coordinate_range        ///< the extent of the points is beyond 1e150 or below 1e-150: squared distances would overflow or underflow
  };
  /// creates the exception with its reason and its message (returned by `what()`)
  Invalid_input(Code code, const std::string& message) : std::runtime_error(message), m_code(code) {}
  /// returns the reason
  Code code() const { return m_code; }
private:
  Code m_code;
};

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief thrown by the setters of `Parameters` when a value is outside the allowed range
/// of the setting (in every build type). `what()` names the setting, the value and the range.
class Invalid_parameter : public std::invalid_argument
{
public:
  /// creates the exception for the setting named `setting` (for example `"number_of_neighbors"`)
  Invalid_parameter(const std::string& setting, const std::string& message)
    : std::invalid_argument(message), m_setting(setting) {}
  /// returns the name of the setting, the name of its getter in `Parameters`
  const std::string& setting() const { return m_setting; }
private:
  std::string m_setting;
};

/// \ingroup PkgPointSetSkeletonizationRef
/// \brief thrown by the low-level steps when the progress callback returned `false`.
/// `operator()` catches it, leaves the skeleton empty and returns `false`.
class Cancelled : public std::runtime_error
{
public:
  /// creates the exception
  Cancelled() : std::runtime_error("skeletonization cancelled by the callback") {}
};

} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_EXCEPTIONS_H
