// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Discrete critical points of a circle-valued PL function y = phi + (integer cochain): the number
// of sign changes of y_u - y_v around the link of every vertex, decided exactly with simulation of
// simplicity (Banchoff 1967). s_v = 2: regular, 2(m+1): saddle of order m, 0: extremum.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_DISCRETE_SADDLES_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_DISCRETE_SADDLES_H

#include <CGAL/T_spline_fitting/internal/Indexed_triangle_mesh.h>
#include <CGAL/T_spline_fitting/internal/exact_level_order.h>

#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

/// Sign of y_u - y_v along the canonical orientation of edge e (v = source, u = target).
inline int edge_sign(const Indexed_triangle_mesh& m, const std::vector<double>& phi, const std::vector<long>& jump,
                     std::size_t e)
{
  const std::size_t v = m.edge_vertex[e][0], u = m.edge_vertex[e][1];
  Level_value a, b;
  a.phi = phi[u]; a.n = jump[e]; a.id = u;
  b.phi = phi[v]; b.n = 0; b.id = v;
  return compare_levels(a, b);
}

/// Sign changes around every vertex; on a border vertex the open fan is counted without closing it.
inline std::vector<int> count_sign_changes(const Indexed_triangle_mesh& m, const std::vector<double>& phi,
                                           const std::vector<long>& jump)
{
  std::vector<int> sign(m.ne);
  for(std::size_t e = 0; e < m.ne; ++e)
    sign[e] = edge_sign(m, phi, jump, e);
  std::vector<int> changes(m.nv, 0);
  for(std::size_t v = 0; v < m.nv; ++v)
  {
    const std::size_t k = m.ring_size(v);
    std::vector<int> s;
    s.reserve(k + 1);
    for(std::size_t j = 0; j < k; ++j)
    {
      const std::pair<std::size_t, int> fc = m.ring_corner(v, j);
      s.push_back(m.along_face(sign, fc.first, fc.second)); // edge v -> next vertex
    }
    if(m.on_border[v])
    {
      const std::pair<std::size_t, int> last = m.ring_corner(v, k - 1);
      s.push_back(-m.along_face(sign, last.first, (last.second + 2) % 3)); // v -> prev vertex of the last face
      for(std::size_t j = 0; j + 1 < s.size(); ++j)
        changes[v] += s[j] != s[j + 1];
    }
    else
      for(std::size_t j = 0; j < k; ++j)
        changes[v] += s[j] != s[(j + 1) % k];
  }
  return changes;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_DISCRETE_SADDLES_H
