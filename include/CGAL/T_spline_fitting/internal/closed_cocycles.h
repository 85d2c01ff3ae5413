// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Integer closed cochains dual to the tree-cotree loops, built by peeling the dual tree from its
// leaves: cocycle i is 1 on leftover edge i, 0 on the primal tree and the other leftover edges, and
// closed on every face, so that its integral over loop j is exactly delta_ij.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_CLOSED_COCYCLES_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_CLOSED_COCYCLES_H

#include <CGAL/T_spline_fitting/internal/Indexed_triangle_mesh.h>
#include <CGAL/T_spline_fitting/internal/tree_cotree.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

typedef std::vector<int> Integer_cochain;

inline std::vector<Integer_cochain> compute_closed_cocycles(const Indexed_triangle_mesh& m, const Tree_cotree& tc)
{
  std::vector<Integer_cochain> cocycles;
  for(std::size_t leftover : tc.leftover)
  {
    Integer_cochain theta(m.ne, 0);
    theta[leftover] = 1;
    // leaves first: every non-root face has exactly one undetermined edge, the one to its parent
    for(std::size_t k = tc.face_order.size(); k-- > 1;)
    {
      const std::size_t f = tc.face_order[k];
      const std::size_t p = tc.face_parent_edge[f];
      int sum = 0, sign_p = 0;
      for(int i = 0; i < 3; ++i)
      {
        if(m.face_edge[f][i] == p)
          sign_p = m.face_sign[f][i];
        else
          sum += m.along_face(theta, f, i);
      }
      theta[p] = -sign_p * sum;
    }
    cocycles.push_back(std::move(theta));
  }
  return cocycles;
}

/// Largest |d1 c| over the faces (0 for a closed cochain).
template <typename Cochain>
double max_face_defect(const Indexed_triangle_mesh& m, const Cochain& c)
{
  double worst = 0;
  for(std::size_t f = 0; f < m.nf; ++f)
  {
    typename Cochain::value_type s = 0;
    for(int i = 0; i < 3; ++i)
      s += m.along_face(c, f, i);
    worst = std::max(worst, double(std::abs(s)));
  }
  return worst;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_CLOSED_COCYCLES_H
