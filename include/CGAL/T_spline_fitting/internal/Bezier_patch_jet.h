// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Evaluation of one bicubic Bezier face of a Bezier_patch_complex with its first and second
// derivatives, by the Bernstein basis. It is what the error measurement sees of the surface, so
// it reads the exported control points and nothing else. On a side (u or v equal to 0 or 1) the
// weights of the other rows are exactly 0, so two faces that share a side evaluate to the same bits.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_BEZIER_PATCH_JET_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_BEZIER_PATCH_JET_H

#include <CGAL/T_spline_fitting/IO/Bezier_patch_complex.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

typedef std::array<IO::Bezier_patch_complex::Point, 16> Bezier_control_points;

/// Point, first and second derivatives of a patch at one (u, v).
struct Bezier_patch_jet
{
  Eigen::Vector3d point, du, dv, duu, duv, dvv;
};

/// The cubic Bernstein polynomials at t and their first and second derivatives.
inline void cubic_Bernstein(double t, double b[4], double d1[4], double d2[4])
{
  const double s = 1. - t;
  b[0] = s * s * s;
  b[1] = 3. * s * s * t;
  b[2] = 3. * s * t * t;
  b[3] = t * t * t;
  d1[0] = -3. * s * s;
  d1[1] = 3. * s * (s - 2. * t);
  d1[2] = 3. * t * (2. * s - t);
  d1[3] = 3. * t * t;
  d2[0] = 6. * s;
  d2[1] = 6. * (3. * t - 2.);
  d2[2] = 6. * (1. - 3. * t);
  d2[3] = 6. * t;
}

/// The jet of the patch with control points `cp` (cp[i + 4 * j], i along u) at (u, v).
inline Bezier_patch_jet evaluate_Bezier_patch(const Bezier_control_points& cp, double u, double v)
{
  double bu[4], du[4], ddu[4], bv[4], dv[4], ddv[4];
  cubic_Bernstein(u, bu, du, ddu);
  cubic_Bernstein(v, bv, dv, ddv);
  Bezier_patch_jet jet;
  jet.point.setZero();
  jet.du.setZero();
  jet.dv.setZero();
  jet.duu.setZero();
  jet.duv.setZero();
  jet.dvv.setZero();
  for(int j = 0; j < 4; ++j)
  {
    // The row j evaluated in u first: this order makes shared sides evaluate identically.
    Eigen::Vector3d row = Eigen::Vector3d::Zero(), row_u = row, row_uu = row;
    for(int i = 0; i < 4; ++i)
    {
      const Eigen::Vector3d p(cp[i + 4 * j][0], cp[i + 4 * j][1], cp[i + 4 * j][2]);
      row += bu[i] * p;
      row_u += du[i] * p;
      row_uu += ddu[i] * p;
    }
    jet.point += bv[j] * row;
    jet.du += bv[j] * row_u;
    jet.dv += dv[j] * row;
    jet.duu += bv[j] * row_uu;
    jet.duv += dv[j] * row_u;
    jet.dvv += ddv[j] * row;
  }
  return jet;
}

/// The unit normal du x dv (the orientation of the face's loop); false where it is degenerate.
inline bool Bezier_unit_normal(const Bezier_patch_jet& jet, Eigen::Vector3d& normal)
{
  const Eigen::Vector3d n = jet.du.cross(jet.dv);
  const double length = n.norm();
  if(!(length > 1e-14 * jet.du.norm() * jet.dv.norm()))
    return false;
  normal = n / length;
  return true;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_BEZIER_PATCH_JET_H
