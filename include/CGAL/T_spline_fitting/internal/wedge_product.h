// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Exact L2 product and wedge product of face-closed (Whitney) 1-cochains: <a,b> = a^T M1 b with
// the cotangent weights, and the integral of a^b = sum over faces of (a(h1) b(h2) - a(h2) b(h1)) / 2
// for two consecutive ccw halfedges h1, h2 of the face.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_WEDGE_PRODUCT_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_WEDGE_PRODUCT_H

#include <CGAL/T_spline_fitting/internal/Indexed_triangle_mesh.h>

#include <Eigen/Dense>

#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

template <typename Cochain>
Eigen::MatrixXd wedge_matrix(const Indexed_triangle_mesh& m, const std::vector<Cochain>& forms)
{
  const std::size_t n = forms.size();
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(n, n);
  std::vector<double> a1(n), a2(n);
  for(std::size_t f = 0; f < m.nf; ++f)
  {
    for(std::size_t i = 0; i < n; ++i)
    {
      a1[i] = double(m.along_face(forms[i], f, 0));
      a2[i] = double(m.along_face(forms[i], f, 1));
    }
    for(std::size_t i = 0; i < n; ++i)
      for(std::size_t j = i + 1; j < n; ++j)
        w(i, j) += 0.5 * (a1[i] * a2[j] - a2[i] * a1[j]);
  }
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t j = 0; j < i; ++j)
      w(i, j) = -w(j, i);
  return w;
}

template <typename Cochain>
Eigen::MatrixXd inner_product_matrix(const Indexed_triangle_mesh& m, const std::vector<double>& weight,
                                     const std::vector<Cochain>& forms)
{
  const std::size_t n = forms.size();
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(n, n);
  for(std::size_t e = 0; e < m.ne; ++e)
    for(std::size_t i = 0; i < n; ++i)
      for(std::size_t j = i; j < n; ++j)
        g(i, j) += weight[e] * double(forms[i][e]) * double(forms[j][e]);
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t j = 0; j < i; ++j)
      g(i, j) = g(j, i);
  return g;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_WEDGE_PRODUCT_H
