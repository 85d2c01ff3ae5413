// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Harmonic projection of closed cochains: h = theta + d phi with L phi = -d0^T M1 theta, one
// factorization of the (pinned) cotangent Laplacian for all right-hand sides. Because h - theta is
// exact, the periods of theta are kept exactly.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_HARMONIC_PROJECTION_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_HARMONIC_PROJECTION_H

#include <CGAL/T_spline_fitting/internal/Indexed_triangle_mesh.h>
#include <CGAL/T_spline_fitting/internal/sparse_laplacian_solver.h>

#include <CGAL/Real_timer.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

struct Harmonic_projection
{
  std::vector<std::vector<double> > potential; ///< phi_i per vertex (0 at the pinned vertex)
  std::vector<double> relative_residual;       ///< |d0^T M1 h_i| / |d0^T M1 theta_i|
  double factorization_seconds = 0, solve_seconds = 0;
  bool ok = false;
};

inline double norm2(const std::vector<double>& x)
{
  double s = 0;
  for(double v : x) s += v * v;
  return std::sqrt(s);
}

template <typename Solver, typename Cochain>
Harmonic_projection project_to_harmonic(const Indexed_triangle_mesh& m, const std::vector<double>& weight,
                                        const std::vector<Cochain>& cochains, const Solver& solver,
                                        std::size_t pinned_vertex = 0)
{
  Harmonic_projection r;
  CGAL::Real_timer timer;
  timer.start();
  Sparse_laplacian_solver<Solver> laplacian(solver);
  std::vector<bool> fixed(m.nv, false);
  fixed[pinned_vertex] = true;
  if(!laplacian.factor(m, weight, fixed))
    return r;
  r.factorization_seconds = timer.time();
  timer.reset();
  for(const Cochain& theta : cochains)
  {
    std::vector<double> rhs = codifferential(m, weight, theta);
    const double rhs_norm = norm2(rhs);
    for(double& x : rhs) x = -x;
    std::vector<double> phi(m.nv, 0.0);
    if(!laplacian.solve(rhs, phi))
      return r;
    // residual of co-closedness: d0^T M1 (theta + d phi) = d0^T M1 theta + L phi
    std::vector<double> res = codifferential(m, weight, theta);
    const std::vector<double> lphi = apply_laplacian(m, weight, phi);
    for(std::size_t v = 0; v < m.nv; ++v) res[v] += lphi[v];
    r.relative_residual.push_back(rhs_norm > 0 ? norm2(res) / rhs_norm : norm2(res));
    r.potential.push_back(std::move(phi));
  }
  r.solve_seconds = timer.time();
  r.ok = true;
  return r;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_HARMONIC_PROJECTION_H
