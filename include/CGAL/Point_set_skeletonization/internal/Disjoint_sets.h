// Copyright (c) 2026 Point_set_skeletonization contributors.
// All rights reserved.
// This file is part of Point_set_skeletonization, a CGAL-style package (not part of CGAL).
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s) : Point_set_skeletonization developers

#ifndef CGAL_POINT_SET_SKELETONIZATION_INTERNAL_DISJOINT_SETS_H
#define CGAL_POINT_SET_SKELETONIZATION_INTERNAL_DISJOINT_SETS_H

// Union-find over indices 0..n-1 (path halving, union by size). The representative of a
// set does not depend on anything but the order of the unions.

#include <cstddef>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Point_set_skeletonization {
namespace internal {

class Disjoint_sets
{
public:
  explicit Disjoint_sets(std::size_t n) : m_parent(n), m_size(n, 1)
  {
    std::iota(m_parent.begin(), m_parent.end(), std::size_t(0));
  }

  std::size_t find(std::size_t i)
  {
    while(m_parent[i] != i)
    {
      m_parent[i] = m_parent[m_parent[i]];
      i = m_parent[i];
    }
    return i;
  }

  // joins the sets of a and b; returns false when they were already one
  bool unite(std::size_t a, std::size_t b)
  {
    a = find(a);
    b = find(b);
    if(a == b) return false;
    if(m_size[a] < m_size[b] || (m_size[a] == m_size[b] && b < a)) std::swap(a, b);
    m_parent[b] = a;
    m_size[a] += m_size[b];
    return true;
  }

private:
  std::vector<std::size_t> m_parent, m_size;
};

} // namespace internal
} // namespace Point_set_skeletonization
} // namespace CGAL

#endif // CGAL_POINT_SET_SKELETONIZATION_INTERNAL_DISJOINT_SETS_H
