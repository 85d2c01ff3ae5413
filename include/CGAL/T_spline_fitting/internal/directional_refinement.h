// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Refinement that splits a cell only across the direction that needs it. A conformal chart makes
// the metric isotropic, but not the curvature: along a tube, the curvature around it is several
// times the curvature along it, and the error of a bicubic element comes from the direction
// where k^3 L^4 is largest (k the normal curvature along a parameter line, L the element's
// length on the surface in that direction; the cubic error of an arc scales so). Halving the
// other direction only adds control points. So a marked element asks for a split across u, v or
// both: both unless one direction's indicator is below a quarter of the other's.
//
// T_mesh::refine only makes 4-splits; the one-way splits are made together by
// T_mesh::split_cells_at_midpoints (one update for all) and the T-mesh is then closed to
// analysis-suitability by T_mesh::refine of no cell. That closure does
// not make the new spline space contain the old one (the 4-split refinement does), so the
// surface is refitted rather than transferred, which the global step does anyway.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_DIRECTIONAL_REFINEMENT_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_DIRECTIONAL_REFINEMENT_H

#include <CGAL/T_spline_fitting/Check_result.h>
#include <CGAL/T_spline_fitting/T_mesh.h>
#include <CGAL/T_spline_fitting/T_spline_surface.h>
#include <CGAL/T_spline_fitting/internal/Element_samples.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

enum Split_axes { SPLIT_U = 1, SPLIT_V = 2, SPLIT_BOTH = 3 };

/// Which directions of element e of `surface` to split, from its curvature at four interior points.
template <typename GeomTraits>
int split_axes(const T_spline_surface<GeomTraits>& surface, std::size_t e)
{
  const typename T_spline_surface<GeomTraits>::Bezier_element be = surface.bezier_element(e);
  Eigen::Matrix<double, 16, 3> q;
  for(int i = 0; i < 16; ++i)
    for(int k = 0; k < 3; ++k)
      q(i, k) = be.control_points[std::size_t(i)][std::size_t(k)];
  double indicator[2] = {0, 0};
  for(double xi : {0.25, 0.75})
    for(double eta : {0.25, 0.75})
    {
      double bu[4][4], bv[4][4];
      bernstein_basis(xi, 2, bu);
      bernstein_basis(eta, 2, bv);
      Eigen::Matrix<double, 16, 1> du, dv, duu, dvv;
      for(int j = 0; j < 4; ++j)
        for(int i = 0; i < 4; ++i)
        {
          du[i + 4 * j] = bu[1][i] * bv[0][j];
          dv[i + 4 * j] = bu[0][i] * bv[1][j];
          duu[i + 4 * j] = bu[2][i] * bv[0][j];
          dvv[i + 4 * j] = bu[0][i] * bv[2][j];
        }
      // Derivatives in the element's local coordinates: L = |S_xi|, k L^2 = |S_xixi . n|.
      const Eigen::Vector3d su = q.transpose() * du, sv = q.transpose() * dv;
      const Eigen::Vector3d n = su.cross(sv).normalized();
      const double lu = su.norm(), lv = sv.norm();
      if(!(lu > 0) || !(lv > 0) || !n.allFinite())
        return SPLIT_BOTH;
      const double ku = std::abs(n.dot(q.transpose() * duu)) / (lu * lu), kv = std::abs(n.dot(q.transpose() * dvv)) / (lv * lv);
      indicator[0] = std::max(indicator[0], ku * ku * ku * lu * lu * lu * lu);
      indicator[1] = std::max(indicator[1], kv * kv * kv * lv * lv * lv * lv);
    }
  if(indicator[1] < 0.25 * indicator[0])
    return SPLIT_U;
  if(indicator[0] < 0.25 * indicator[1])
    return SPLIT_V;
  return SPLIT_BOTH;
}

struct Directional_refinement_report
{
  Check_result status;
  std::size_t splits = 0; ///< cells split as asked (one or two ways)
};

/// `mesh` with every given cell split across the given axes at its integer midpoints, then
/// closed to analysis-suitability.
inline Directional_refinement_report refine_directionally(T_mesh& mesh, const std::map<std::size_t, int>& cells)
{
  Directional_refinement_report report;
  report.splits = mesh.split_cells_at_midpoints(std::vector<std::pair<std::size_t, int>>(cells.begin(), cells.end()));
  const T_mesh::Refinement_report r = mesh.refine({});
  if(!r.ok)
    report.status = Check_result::failure(r.message);
  return report;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_DIRECTIONAL_REFINEMENT_H
