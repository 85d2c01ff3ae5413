// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Cotangent weights from edge lengths alone (so that they serve extrinsic and intrinsic
// triangulations alike), and the counts of what breaks the discrete maximum principle.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_COTANGENT_WEIGHTS_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_COTANGENT_WEIGHTS_H

#include <CGAL/T_spline_fitting/internal/Indexed_triangle_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

/// Area of a triangle from its side lengths (Kahan's ordering keeps it accurate for needles);
/// 0 when the lengths violate the triangle inequality.
inline double triangle_area_from_lengths(double a, double b, double c)
{
  if(a < b) std::swap(a, b);
  if(a < c) std::swap(a, c);
  if(b < c) std::swap(b, c);
  const double p = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return p > 0 ? 0.25 * std::sqrt(p) : 0.0;
}

/// Side lengths of face `f`, `l[i]` = length of edge `i` (from corner i to corner i+1).
inline std::array<double, 3> face_lengths(const Indexed_triangle_mesh& m, std::size_t f)
{
  return {{m.length[m.face_edge[f][0]], m.length[m.face_edge[f][1]], m.length[m.face_edge[f][2]]}};
}

/// cot of the angle opposite edge i, i.e. at corner i+2, for a triangle with side lengths l.
inline std::array<double, 3> opposite_cotangents(const std::array<double, 3>& l, double area)
{
  std::array<double, 3> cot;
  for(int i = 0; i < 3; ++i)
  {
    const double a = l[i], b = l[(i + 1) % 3], c = l[(i + 2) % 3];
    cot[i] = (b * b + c * c - a * a) / (4.0 * area);
  }
  return cot;
}

/// Interior angle at corner k (between edges k and k+2), from the lengths.
inline double corner_angle(const std::array<double, 3>& l, int k)
{
  const double a = l[(k + 1) % 3], b = l[k], c = l[(k + 2) % 3];
  const double x = std::max(-1.0, std::min(1.0, (b * b + c * c - a * a) / (2.0 * b * c)));
  return std::acos(x);
}

struct Cotangent_weights
{
  std::vector<double> weight;   ///< per edge, (cot a + cot b) / 2
  std::vector<double> area;     ///< per face
  std::size_t negative_weights = 0;   ///< below -1e-12
  std::size_t obtuse_faces = 0;
  std::size_t degenerate_face = no_index; ///< first face of zero area, if any
};

inline Cotangent_weights compute_cotangent_weights(const Indexed_triangle_mesh& m)
{
  Cotangent_weights w;
  w.weight.assign(m.ne, 0.0);
  w.area.assign(m.nf, 0.0);
  for(std::size_t f = 0; f < m.nf; ++f)
  {
    const std::array<double, 3> l = face_lengths(m, f);
    const double a = triangle_area_from_lengths(l[0], l[1], l[2]);
    w.area[f] = a;
    if(!(a > 0))
    {
      if(w.degenerate_face == no_index)
        w.degenerate_face = f;
      continue;
    }
    const std::array<double, 3> cot = opposite_cotangents(l, a);
    bool obtuse = false;
    for(int i = 0; i < 3; ++i)
    {
      w.weight[m.face_edge[f][i]] += 0.5 * cot[i];
      obtuse = obtuse || cot[i] < 0;
    }
    if(obtuse)
      ++w.obtuse_faces;
  }
  for(double x : w.weight)
    if(x < -1e-12) // cocircular quads of CAD grids sit at -1e-16
      ++w.negative_weights;
  return w;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_COTANGENT_WEIGHTS_H
