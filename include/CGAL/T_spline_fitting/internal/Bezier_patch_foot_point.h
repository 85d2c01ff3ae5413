// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The foot point of a point p on one bicubic Bezier patch restricted to [0,1]^2 (Piegl-Tiller
// point inversion): minimise |S(u, v) - p|^2 by Newton's method on the free coordinates, with
// Levenberg-Marquardt damping where the Hessian is not positive definite, steps projected onto
// the square and a backtracking line search. Steps only go downhill (near the minimum, within
// round-off), so it ends no farther from p than its start; the locator makes that exact.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_BEZIER_PATCH_FOOT_POINT_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_BEZIER_PATCH_FOOT_POINT_H

#include <CGAL/T_spline_fitting/internal/Bezier_patch_jet.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

struct Bezier_foot_point
{
  double u = 0., v = 0.;
  double squared_distance = std::numeric_limits<double>::infinity();
  Bezier_patch_jet jet; ///< of the patch at (u, v)

  /// Whether (u, v) is on a side of the square, where a neighbouring patch may be closer.
  bool is_on_side() const { return u == 0. || u == 1. || v == 0. || v == 1.; }
};

/// The candidate (u, v) of the patch `cp` for the point p.
inline Bezier_foot_point Bezier_patch_candidate(const Bezier_control_points& cp, const Eigen::Vector3d& p, double u,
                                                double v)
{
  Bezier_foot_point fp;
  fp.u = u;
  fp.v = v;
  fp.jet = evaluate_Bezier_patch(cp, u, v);
  fp.squared_distance = (fp.jet.point - p).squaredNorm();
  return fp;
}

/// The local minimum of |S - p|^2 on the patch `cp` reached from (u0, v0) (clamped to [0,1]^2).
inline Bezier_foot_point Bezier_patch_foot_point(const Bezier_control_points& cp, const Eigen::Vector3d& p,
                                                 double u0, double v0)
{
  const double eps = std::numeric_limits<double>::epsilon();
  auto clamp = [](double t) { return (std::min)(1., (std::max)(0., t)); };
  Bezier_foot_point x = Bezier_patch_candidate(cp, p, clamp(u0), clamp(v0));
  for(int iteration = 0; iteration < 64 && x.squared_distance > 0.; ++iteration)
  {
    const Bezier_patch_jet& s = x.jet;
    const Eigen::Vector3d r = s.point - p;
    const double g[2] = {s.du.dot(r), s.dv.dot(r)};
    const double su2 = s.du.squaredNorm(), sv2 = s.dv.squaredNorm();
    double h00 = su2 + s.duu.dot(r), h01 = s.du.dot(s.dv) + s.duv.dot(r), h11 = sv2 + s.dvv.dot(r);

    // A coordinate on a side whose gradient points out of the square stays there. The gradient
    // is known up to the round-off of r, about eps (|S| + |p|) |S_u|: below that, x is the foot point.
    const bool free_u = !((x.u == 0. && g[0] > 0.) || (x.u == 1. && g[0] < 0.));
    const bool free_v = !((x.v == 0. && g[1] > 0.) || (x.v == 1. && g[1] < 0.));
    const double rn = std::sqrt(x.squared_distance);
    const double noise = 8. * eps * (p.lpNorm<Eigen::Infinity>() + s.point.lpNorm<Eigen::Infinity>() + rn);
    const bool small_u = !free_u || std::abs(g[0]) <= noise * std::sqrt(su2);
    const bool small_v = !free_v || std::abs(g[1]) <= noise * std::sqrt(sv2);
    if(small_u && small_v)
      break;

    // Newton direction on the free coordinates, damped until the reduced Hessian is positive definite.
    if(!free_u)
      h01 = 0., h00 = 1.;
    if(!free_v)
      h01 = 0., h11 = 1.;
    const bool positive = h00 > 0. && h11 > 0. && h00 * h11 - h01 * h01 > 0.;
    if(!positive)
    {
      const double mean = 0.5 * (h00 + h11), radius = std::sqrt(0.25 * (h00 - h11) * (h00 - h11) + h01 * h01);
      const double lambda = (radius - mean) + 1e-3 * (su2 + sv2) + std::numeric_limits<double>::min();
      h00 += lambda;
      h11 += lambda;
    }
    const double det = h00 * h11 - h01 * h01;
    const double gu = free_u ? g[0] : 0., gv = free_v ? g[1] : 0.;
    const double newton[2] = {-(h11 * gu - h01 * gv) / det, -(h00 * gv - h01 * gu) / det};
    // The fallback when the projected Newton step fails: gradient scaled by the metric diagonal.
    const double gradient[2] = {su2 > 0. ? -gu / su2 : 0., sv2 > 0. ? -gv / sv2 : 0.};
    // Near the minimum |r|^2 only changes by round-off, yet the full Newton step still makes the
    // residual more orthogonal to the surface: accept it within that round-off.
    const double slack = 2. * noise * rn;

    bool accepted = false;
    for(int attempt = 0; attempt < 2 && !accepted; ++attempt)
    {
      const double* d = attempt == 0 ? newton : gradient;
      double t = 1.;
      for(int halving = 0; halving < 30 && !accepted; ++halving, t *= 0.5)
      {
        const double u = clamp(x.u + t * d[0]), v = clamp(x.v + t * d[1]);
        if(u == x.u && v == x.v)
          break; // shorter steps do not move either
        Bezier_foot_point y = Bezier_patch_candidate(cp, p, u, v);
        if(y.squared_distance < x.squared_distance ||
           (attempt == 0 && halving == 0 && positive && y.squared_distance <= x.squared_distance + slack))
        {
          x = y;
          accepted = true;
        }
      }
    }
    if(!accepted)
      break;
  }
  return x;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_BEZIER_PATCH_FOOT_POINT_H
