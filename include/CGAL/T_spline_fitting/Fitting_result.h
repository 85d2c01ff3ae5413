// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What fit_T_spline_on_layout() did: whether both tolerances hold on the returned surface (by the
// honest measurement), the measurement itself, and the history of the adaptive loop (size, errors
// and time of every round), from which benchmarks and reports are made.

#ifndef CGAL_T_SPLINE_FITTING_FITTING_RESULT_H
#define CGAL_T_SPLINE_FITTING_FITTING_RESULT_H

#include <CGAL/T_spline_fitting/Fitting_error.h>
#include <CGAL/T_spline_fitting/Fitting_report.h>

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {

struct Fitting_result
{
  bool converged = false;  ///< both tolerances hold on the returned surface (honest measurement)
  std::string message;     ///< why the fit stopped, or what went wrong (empty on convergence)
  std::size_t control_points = 0;
  std::size_t bezier_elements = 0;
  Fitting_error error;     ///< the honest measurement of the returned surface
  std::vector<Fitting_round> rounds;
  std::size_t initial_control_points = 0; ///< of the surface-sized initial T-mesh
  /// Faces of the mesh that gave no derivative target (see fit_T_spline_on_layout()).
  std::size_t faces_without_derivative_target = 0;
  /// Nonzero when the layout was a twisted torus whose shift is incommensurate with the knot
  /// grids: the surface is then fitted on a sheared chart u' = a u + shear v of an adjusted
  /// complex (the surface's own complex(), no longer the one passed in).
  double chart_shear = 0;
  /// The zeros of the form (interior EPs of valence > 4) around which the chart points were
  /// moved radially before the fit (internal/ease_chart_at_zeros.h).
  std::size_t eased_zeros = 0;
  /// The boundary vertices sharper than the chart's angle at them (a corner of 30 degrees on a
  /// rectangle corner, an ear on a side), around which the chart points were moved the same way.
  std::size_t eased_boundary_vertices = 0;
  double seconds = 0;

  /// The "result" section of the report; `normal_tolerance` counts the cells that miss it.
  Result_summary summary(double normal_tolerance) const
  {
    Result_summary s;
    s.control_points = control_points;
    s.bezier_patches = bezier_elements;
    s.max_distance_mesh_to_surface = error.relative_max_distance_mesh_to_surface;
    s.max_distance_surface_to_mesh = error.relative_max_distance_surface_to_mesh;
    s.largest_distance_point = error.largest_distance_point();
    s.max_cell_normal_error = error.max_cell_normal_error;
    s.max_normal_error = error.max_normal_error;
    s.converged = converged;
    for(const Fitting_error::Patch_error& p : error.patches)
      if(p.mean_normal_error > normal_tolerance)
      {
        ++s.cells_over_normal_tolerance;
        s.crumpled_cells_over_normal_tolerance += p.mean_facet_deviation > normal_tolerance ? 1 : 0;
      }
    return s;
  }
};

} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_FITTING_RESULT_H
