// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The thin-plate energy of a bicubic Bezier element, int |S_uu|^2 + 2 |S_uv|^2 + |S_vv|^2 du dv
// over [0, hx] x [0, hy], as a 16 x 16 matrix on its Bezier points (index i + 4 j, i along u).
// It is a sum of tensor products of the 1D Gram matrices of the cubic Bernstein polynomials and
// their derivatives on [0, 1], computed once by 4-point Gauss quadrature (exact for degree 7).
//
// The fit assembles it as a sum of squares instead (thin_plate_factor()): on an element one tick
// wide, hy / hx^3 reaches 1e25 while the blending functions are affine across it, so C K C^T
// (C the element's extraction) is a difference of huge numbers that round-off leaves indefinite
// and asymmetric. (C F^T) diag(w) (C F^T)^T, with F made of exact difference operators, has
// small entries computed accurately before they are scaled, and is positive semidefinite.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_THIN_PLATE_MATRIX_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_THIN_PLATE_MATRIX_H

#include <CGAL/T_spline_fitting/internal/cubic_bspline.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

typedef Eigen::Matrix<double, 16, 16> Matrix16;

/// gram[r](i, k) = int_0^1 B_i^(r) B_k^(r) dt for r = 0, 1, 2.
inline const std::array<Eigen::Matrix4d, 3>& bernstein_gram_matrices()
{
  static const std::array<Eigen::Matrix4d, 3> gram = [] {
    std::array<Eigen::Matrix4d, 3> g;
    for(Eigen::Matrix4d& m : g)
      m.setZero();
    const double a = std::sqrt(3.0 / 7 - 2.0 / 7 * std::sqrt(6.0 / 5)), b = std::sqrt(3.0 / 7 + 2.0 / 7 * std::sqrt(6.0 / 5));
    const double wa = (18 + std::sqrt(30.0)) / 36, wb = (18 - std::sqrt(30.0)) / 36;
    const double x[4] = {-b, -a, a, b}, w[4] = {wb, wa, wa, wb};
    for(int q = 0; q < 4; ++q)
    {
      double basis[4][4];
      bernstein_basis(0.5 * (x[q] + 1), 2, basis);
      for(int r = 0; r < 3; ++r)
        for(int i = 0; i < 4; ++i)
          for(int k = 0; k < 4; ++k)
            g[std::size_t(r)](i, k) += 0.5 * w[q] * basis[r][i] * basis[r][k];
    }
    return g;
  }();
  return gram;
}

/// The thin-plate matrix of an element of flat size hx x hy.
inline Matrix16 thin_plate_matrix(double hx, double hy)
{
  const std::array<Eigen::Matrix4d, 3>& g = bernstein_gram_matrices();
  const double cuu = hy / (hx * hx * hx), cuv = 2 / (hx * hy), cvv = hx / (hy * hy * hy);
  Matrix16 k;
  for(int j = 0; j < 4; ++j)
    for(int i = 0; i < 4; ++i)
      for(int l = 0; l < 4; ++l)
        for(int m = 0; m < 4; ++m)
          k(i + 4 * j, m + 4 * l) = cuu * g[2](i, m) * g[0](j, l) + cuv * g[1](i, m) * g[1](j, l) + cvv * g[0](i, m) * g[2](j, l);
  return k;
}

/// The thin-plate energy as a sum of squares, K(hx, hy) = F^T diag(w) F: F (25 x 16) maps the
/// Bezier points to the Bezier coefficients of S_uu (rows 0-7), S_uv (8-16) and S_vv (17-24) on
/// [0, 1]^2, times the Cholesky factors of the Gram matrices of the Bernstein polynomials of the
/// lower degrees, so that |F_k q|^2 is the integral of |S_k|^2; w (thin_plate_row_weights())
/// carries the element's size.
inline const Eigen::Matrix<double, 25, 16>& thin_plate_factor()
{
  static const Eigen::Matrix<double, 25, 16> factor = [] {
    // d^r/dt^r of a cubic Bezier: 3!/(3-r)! times its r-th differences, in the Bernstein basis of
    // degree 3 - r; operators[r] is that, times L^T, L the Cholesky factor of that basis's Gram
    // matrix on [0, 1].
    std::array<Eigen::Matrix4d, 3> operators;
    for(int r = 0; r < 3; ++r)
    {
      const int n = 3 - r;
      Eigen::Matrix4d difference = Eigen::Matrix4d::Zero(), lt = Eigen::Matrix4d::Zero();
      Eigen::Matrix4d gram = Eigen::Matrix4d::Zero();
      auto binomial = [](int a, int b) {
        double v = 1;
        for(int i = 1; i <= b; ++i)
          v = v * double(a - b + i) / double(i);
        return v;
      };
      for(int i = 0; i <= n; ++i)
        for(int k = 0; k <= n; ++k)
          gram(i, k) = binomial(n, i) * binomial(n, k) / (double(2 * n + 1) * binomial(2 * n, i + k));
      const Eigen::MatrixXd l = gram.topLeftCorner(n + 1, n + 1).llt().matrixL();
      lt.topLeftCorner(n + 1, n + 1) = l.transpose();
      const double falling = r == 0 ? 1 : r == 1 ? 3 : 6;
      for(int i = 0; i <= n; ++i)
        for(int k = 0; k <= r; ++k) // r-th forward difference: sum_k (-1)^(r-k) C(r, k) p_(i+k)
          difference(i, i + k) = falling * ((r - k) % 2 ? -1 : 1) * binomial(r, k);
      operators[std::size_t(r)] = lt * difference;
    }
    // Row blocks: (r_u, r_v) = (2, 0), (1, 1), (0, 2); a row (a, b) of block k is the tensor
    // product of row a of the u operator and row b of the v operator (index i + 4 j of Bezier points).
    Eigen::Matrix<double, 25, 16> f = Eigen::Matrix<double, 25, 16>::Zero();
    const int orders[3][2] = {{2, 0}, {1, 1}, {0, 2}};
    int row = 0;
    for(const auto& o : orders)
    {
      const Eigen::Matrix4d& du = operators[std::size_t(o[0])];
      const Eigen::Matrix4d& dv = operators[std::size_t(o[1])];
      for(int b = 0; b <= 3 - o[1]; ++b)
        for(int a = 0; a <= 3 - o[0]; ++a, ++row)
          for(int j = 0; j < 4; ++j)
            for(int i = 0; i < 4; ++i)
              f(row, i + 4 * j) = du(a, i) * dv(b, j);
    }
    return f;
  }();
  return factor;
}

/// The weights of the three row blocks of thin_plate_factor() on an element of flat size hx x hy
/// (the chain rule on [0, hx] x [0, hy], and the 2 of the mixed term).
inline std::array<double, 3> thin_plate_row_weights(double hx, double hy)
{
  return {{hy / (hx * hx * hx), 2 / (hx * hy), hx / (hy * hy * hy)}};
}

/// The square roots of the row-block weights w, one per row of thin_plate_factor() (blocks of 8,
/// 9 and 8 rows): K = F^T diag(s)^2 F.
inline Eigen::Matrix<double, 25, 1> thin_plate_row_scales(const std::array<double, 3>& w)
{
  Eigen::Matrix<double, 25, 1> s;
  s.segment<8>(0).setConstant(std::sqrt(std::max(0.0, w[0])));
  s.segment<9>(8).setConstant(std::sqrt(std::max(0.0, w[1])));
  s.segment<8>(17).setConstant(std::sqrt(std::max(0.0, w[2])));
  return s;
}

/// The thin-plate energy sum_k w_k |F_k q|^2 of an element with Bezier points q (one column per
/// coordinate).
inline double thin_plate_energy(const Eigen::Matrix<double, 16, 3>& q, const std::array<double, 3>& w)
{
  return (thin_plate_row_scales(w).asDiagonal() * (thin_plate_factor() * q)).squaredNorm();
}

/// C K C^T for the extraction C (a row per control point, a column per Bezier point) and the
/// thin-plate term K = F^T diag(w) F with the row-block weights w, as (C F^T) diag(w) (C F^T)^T.
inline Eigen::MatrixXd thin_plate_block(const Eigen::Matrix<double, Eigen::Dynamic, 16>& c, const std::array<double, 3>& w)
{
  const Eigen::MatrixXd g = (c * thin_plate_factor().transpose()) * thin_plate_row_scales(w).asDiagonal();
  return g * g.transpose();
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_THIN_PLATE_MATRIX_H
