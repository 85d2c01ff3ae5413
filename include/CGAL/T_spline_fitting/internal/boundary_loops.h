// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The boundary loops of an indexed triangle mesh as vertex cycles, each oriented with the surface
// on its left (the direction of the border faces' edges), with arc lengths.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_BOUNDARY_LOOPS_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_BOUNDARY_LOOPS_H

#include <CGAL/T_spline_fitting/internal/Indexed_triangle_mesh.h>

#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

struct Boundary_loop
{
  std::vector<std::size_t> vertices; ///< v_0 .. v_{n-1}; edge i goes from v_i to v_{i+1 mod n}
  std::vector<double> arc;           ///< arc length at v_i from v_0
  double length = 0;
};

/// The vertex after v along the boundary: the border edge leaving v is edge c of its first ring corner.
inline std::size_t next_boundary_vertex(const Indexed_triangle_mesh& m, std::size_t v)
{
  const std::pair<std::size_t, int> fc = m.ring_corner(v, 0);
  return m.face_vertex[fc.first][(fc.second + 1) % 3];
}

inline double boundary_edge_length(const Indexed_triangle_mesh& m, std::size_t v)
{
  const std::pair<std::size_t, int> fc = m.ring_corner(v, 0);
  return m.length[m.face_edge[fc.first][fc.second]];
}

inline std::vector<Boundary_loop> boundary_loops(const Indexed_triangle_mesh& m)
{
  std::vector<Boundary_loop> loops;
  std::vector<bool> seen(m.nv, false);
  for(std::size_t s = 0; s < m.nv; ++s)
  {
    if(!m.on_border[s] || seen[s])
      continue;
    Boundary_loop loop;
    std::size_t v = s;
    do
    {
      seen[v] = true;
      loop.vertices.push_back(v);
      loop.arc.push_back(loop.length);
      loop.length += boundary_edge_length(m, v);
      v = next_boundary_vertex(m, v);
    } while(v != s && !seen[v]);
    loops.push_back(std::move(loop));
  }
  return loops;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_BOUNDARY_LOOPS_H
