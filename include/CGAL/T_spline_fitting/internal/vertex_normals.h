// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The normal field of a triangulation that the normal tolerance is measured against (the paper's
// n_T, "normals of the triangulation", taken at its vertices): angle-weighted vertex normals
// (Thuermer and Wuethrich 1998: independent of how a face fan is triangulated), interpolated
// linearly across each face and normalised. The face normals themselves are not the surface the
// mesh samples: a smooth surface through the vertices of a coarse mesh differs from them by half
// the dihedral angles everywhere, which would put a floor under every normal tolerance.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_VERTEX_NORMALS_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_VERTEX_NORMALS_H

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

/// Unit angle-weighted vertex normals; zero for a vertex whose faces are all degenerate.
inline std::vector<Eigen::Vector3d> angle_weighted_vertex_normals(const std::vector<Eigen::Vector3d>& points,
                                                                  const std::vector<std::array<std::size_t, 3>>& faces)
{
  std::vector<Eigen::Vector3d> n(points.size(), Eigen::Vector3d::Zero());
  for(const auto& f : faces)
  {
    const Eigen::Vector3d fn = (points[f[1]] - points[f[0]]).cross(points[f[2]] - points[f[0]]);
    const double len = fn.norm();
    if(!(len > 0))
      continue;
    for(int k = 0; k < 3; ++k)
    {
      const Eigen::Vector3d a = points[f[std::size_t((k + 1) % 3)]] - points[f[std::size_t(k)]];
      const Eigen::Vector3d b = points[f[std::size_t((k + 2) % 3)]] - points[f[std::size_t(k)]];
      const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
      n[f[std::size_t(k)]] += angle / len * fn;
    }
  }
  for(Eigen::Vector3d& v : n)
  {
    const double len = v.norm();
    v = len > 0 ? Eigen::Vector3d(v / len) : Eigen::Vector3d::Zero();
  }
  return n;
}

/// The interpolated unit normal at barycentric (b0, b1, b2) of a face with vertex normals
/// n0, n1, n2; false where they cancel (a fold), then `n` is unchanged.
inline bool interpolated_normal(const Eigen::Vector3d& n0, const Eigen::Vector3d& n1, const Eigen::Vector3d& n2,
                                double b0, double b1, double b2, Eigen::Vector3d& n)
{
  const Eigen::Vector3d m = b0 * n0 + b1 * n1 + b2 * n2;
  const double len = m.norm();
  if(!(len > 1e-12))
    return false;
  n = m / len;
  return true;
}

/// Barycentric coordinates of the point of triangle (a, b, c) nearest to p, clamped to the
/// triangle; the centroid's for a degenerate triangle.
inline std::array<double, 3> barycentric_coordinates(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                                     const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d e1 = b - a, e2 = c - a, d = p - a;
  const double d11 = e1.dot(e1), d12 = e1.dot(e2), d22 = e2.dot(e2), det = d11 * d22 - d12 * d12;
  if(!(det > 1e-300))
    return {{1. / 3, 1. / 3, 1. / 3}};
  double s = (d22 * e1.dot(d) - d12 * e2.dot(d)) / det, t = (d11 * e2.dot(d) - d12 * e1.dot(d)) / det;
  s = (std::max)(0., s);
  t = (std::max)(0., t);
  const double sum = s + t;
  if(sum > 1)
  {
    s /= sum;
    t /= sum;
  }
  return {{1 - s - t, s, t}};
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_VERTEX_NORMALS_H
