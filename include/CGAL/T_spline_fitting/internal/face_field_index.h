// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Index at every vertex of the per-face gradient field of a function given by its edge
// differences (algorithms.md 3(C)): transport by unfolding across the edges around the vertex,
// plus the angle defect. Used to cross-check the saddles found by counting sign changes.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_FACE_FIELD_INDEX_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_FACE_FIELD_INDEX_H

#include <CGAL/T_spline_fitting/internal/Indexed_triangle_mesh.h>
#include <CGAL/T_spline_fitting/internal/cotangent_weights.h>

#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

struct Face_field_index
{
  std::vector<int> index;              ///< per vertex; 0 where undefined
  std::vector<bool> defined;           ///< false next to a face with a zero gradient
  std::size_t faces_without_gradient = 0;
};

/// `difference[e]` = y(target) - y(source) on the canonical orientation of edge e.
inline Face_field_index compute_face_field_index(const Indexed_triangle_mesh& m, const std::vector<double>& difference)
{
  const double two_pi = 2 * M_PI;
  // per face: angle of the gradient in the frame where corner 0 is the origin and edge 0 the x axis,
  // and the direction angle of every corner's outgoing edges in that frame
  std::vector<double> field_angle(m.nf, 0.0);
  std::vector<bool> has_field(m.nf, true);
  std::vector<std::array<double, 3> > corner_angle_in_frame(m.nf); // angle of corner c's "next" edge
  std::vector<std::array<double, 3> > interior(m.nf);
  Face_field_index r;
  for(std::size_t f = 0; f < m.nf; ++f)
  {
    const std::array<double, 3> l = face_lengths(m, f);
    for(int c = 0; c < 3; ++c)
      interior[f][c] = corner_angle(l, c);
    const double a0 = interior[f][0], a1 = interior[f][1];
    // corner 0 at origin, corner 1 at (l0, 0), corner 2 at l2 (cos a0, sin a0)
    const double x1 = l[0], x2 = l[2] * std::cos(a0), y2 = l[2] * std::sin(a0);
    const double d1 = m.along_face(difference, f, 0), d2 = -m.along_face(difference, f, 2);
    const double gx = d1 / x1, gy = (d2 - gx * x2) / y2;
    if(gx == 0 && gy == 0)
    {
      has_field[f] = false;
      ++r.faces_without_gradient;
    }
    field_angle[f] = std::atan2(gy, gx);
    // direction of edge c (corner c -> c+1): edge 0 at 0, edge 1 at pi - a1, edge 2 at pi + a0
    corner_angle_in_frame[f] = {{0.0, M_PI - a1, M_PI + a0}};
  }
  auto wrap = [&](double a) {
    while(a > M_PI) a -= two_pi;
    while(a <= -M_PI) a += two_pi;
    return a;
  };
  r.index.assign(m.nv, 0);
  r.defined.assign(m.nv, true);
  for(std::size_t v = 0; v < m.nv; ++v)
  {
    const std::size_t k = m.ring_size(v);
    double defect = two_pi, transport = 0;
    for(std::size_t j = 0; j < k; ++j)
    {
      const std::pair<std::size_t, int> fc = m.ring_corner(v, j), gc = m.ring_corner(v, (j + 1) % k);
      const std::size_t f = fc.first, g = gc.first;
      defect -= interior[f][fc.second];
      if(!has_field[f])
        r.defined[v] = false;
      // shared edge: v -> prev vertex of f, i.e. edge (c+2) of f reversed, and edge c' of g
      const double in_f = field_angle[f] - (corner_angle_in_frame[f][(fc.second + 2) % 3] + M_PI);
      const double in_g = field_angle[g] - corner_angle_in_frame[g][gc.second];
      transport += wrap(in_g - in_f);
    }
    if(m.on_border[v])
      r.defined[v] = false;
    r.index[v] = int(std::lround((defect + transport) / two_pi));
  }
  return r;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_FACE_FIELD_INDEX_H
