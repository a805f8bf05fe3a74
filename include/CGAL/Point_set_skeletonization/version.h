// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_POINT_SET_SKELETONIZATION_VERSION_H
#define CGAL_POINT_SET_SKELETONIZATION_VERSION_H

// The one place of the version: CMakeLists.txt reads these three lines for project(VERSION)
// and the package configuration's version file; package_info/Point_set_skeletonization/version
// is checked against them by a test.

/// \ingroup PkgPointSetSkeletonizationRef
/// the major version of the package
#define POINT_SET_SKELETONIZATION_VERSION_MAJOR 1
/// \ingroup PkgPointSetSkeletonizationRef
/// the minor version of the package
#define POINT_SET_SKELETONIZATION_VERSION_MINOR 0
/// \ingroup PkgPointSetSkeletonizationRef
/// the patch version of the package
#define POINT_SET_SKELETONIZATION_VERSION_PATCH 0

#ifndef DOXYGEN_RUNNING
#define POINT_SET_SKELETONIZATION_STRINGIZE_(x) #x
#define POINT_SET_SKELETONIZATION_STRINGIZE(x) POINT_SET_SKELETONIZATION_STRINGIZE_(x)
#endif

/// \ingroup PkgPointSetSkeletonizationRef
/// the version as a string, "major.minor.patch"
#define POINT_SET_SKELETONIZATION_VERSION_STRING \
  POINT_SET_SKELETONIZATION_STRINGIZE(POINT_SET_SKELETONIZATION_VERSION_MAJOR) "." \
  POINT_SET_SKELETONIZATION_STRINGIZE(POINT_SET_SKELETONIZATION_VERSION_MINOR) "." \
  POINT_SET_SKELETONIZATION_STRINGIZE(POINT_SET_SKELETONIZATION_VERSION_PATCH)

/// \ingroup PkgPointSetSkeletonizationRef
/// the version as one number, 10000 major + 100 minor + patch, for preprocessor comparisons
#define POINT_SET_SKELETONIZATION_VERSION_NR \
  (10000 * POINT_SET_SKELETONIZATION_VERSION_MAJOR + 100 * POINT_SET_SKELETONIZATION_VERSION_MINOR + \
   POINT_SET_SKELETONIZATION_VERSION_PATCH)

#endif // CGAL_POINT_SET_SKELETONIZATION_VERSION_H
