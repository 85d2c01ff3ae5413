// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A cheap estimate of the per-element errors from the fitting samples alone (no foot points, no
// AABB tree): the position error of an element is the largest normal component |(S - X) . n_S|
// of the residual at its vertex samples (the distance to the tangent plane, which is the foot
// point distance to first order; the raw residual also counts the tangential drift of the
// parameterization), except at boundary vertices: the surface ends there, so a drift along it
// is a real distance (an ear of the boundary that the surface does not reach) and the raw
// residual |S - X| is taken. Its normal error the mean |n_face - n_S| at its face samples and its normal
// bias the length of the mean of n_face - n_S. It guides refinement between honest measurements
// (and gives them the bias): convergence is always decided by those.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_ESTIMATE_ELEMENT_ERRORS_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_ESTIMATE_ELEMENT_ERRORS_H

#include <CGAL/T_spline_fitting/T_spline_surface.h>
#include <CGAL/T_spline_fitting/internal/Fitting_problem.h>
#include <CGAL/T_spline_fitting/internal/for_each_index.h>
#include <CGAL/T_spline_fitting/internal/refinement_marking.h>

#include <CGAL/tags.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

template <typename GeomTraits>
std::vector<Element_error> estimate_element_errors(const T_spline_surface<GeomTraits>& surface, const Fitting_problem& p)
{
  const std::size_t ne = surface.number_of_bezier_elements();
  std::vector<Element_error> errors(ne);
  for_each_index<CGAL::Parallel_if_available_tag>(ne, [&](std::size_t e) {
    const typename T_spline_surface<GeomTraits>::Bezier_element be = surface.bezier_element(e);
    Matrix16x3 q;
    for(int i = 0; i < 16; ++i)
      for(int k = 0; k < 3; ++k)
        q(i, k) = be.control_points[std::size_t(i)][std::size_t(k)];
    double b[16], bx[16], by[16];
    auto jet = [&](const Located_sample& s, Eigen::Vector3d& point, Eigen::Vector3d& normal) {
      bernstein_products(s.xi, s.eta, b, bx, by);
      point = q.transpose() * Eigen::Map<const Eigen::Matrix<double, 16, 1>>(b);
      const Eigen::Vector3d du = q.transpose() * Eigen::Map<const Eigen::Matrix<double, 16, 1>>(bx);
      const Eigen::Vector3d dv = q.transpose() * Eigen::Map<const Eigen::Matrix<double, 16, 1>>(by);
      normal = du.cross(dv);
      const double len = normal.norm();
      if(len > 0)
        normal /= len;
      return len > 0;
    };
    Element_error& err = errors[e];
    Eigen::Vector3d point, normal;
    for(const Located_sample* s = p.positions.first(e); s != p.positions.last(e); ++s)
    {
      const Position_sample& x = p.samples->positions[s->sample];
      const double d = jet(*s, point, normal) && !x.on_border ? std::abs((point - x.point).dot(normal))
                                                              : (point - x.point).norm();
      err.distance = std::max(err.distance, d);
    }
    double sum = 0;
    Eigen::Vector3d bias = Eigen::Vector3d::Zero();
    std::size_t count = 0;
    for(const Located_sample* s = p.tangents.first(e); s != p.tangents.last(e); ++s)
    {
      const Eigen::Vector3d d = jet(*s, point, normal) ? Eigen::Vector3d(p.samples->tangents[s->sample].normal - normal)
                                                       : Eigen::Vector3d(2 * p.samples->tangents[s->sample].normal);
      sum += d.norm();
      bias += d;
      ++count;
    }
    err.normal = count > 0 ? sum / double(count) : 0;
    err.normal_bias = count > 0 ? bias.norm() / double(count) : 0;
  });
  return errors;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_ESTIMATE_ELEMENT_ERRORS_H
