// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Exact order of the values of a circle-valued function y = phi_v + n (phi a double per vertex, n
// an exact integer lift), with simulation of simplicity on the vertex id: two values are equal only
// when they are the same vertex at the same lift. Every combinatorial decision on level sets of
// Im z (saddles, level crossings, leaf order) goes through this comparison.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_EXACT_LEVEL_ORDER_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_EXACT_LEVEL_ORDER_H

#include <CGAL/Exact_rational.h>

#include <cmath>
#include <cstddef>
#include <limits>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

/// Exact sign of a - b + n.
inline int sign_of_difference_plus_integer(double a, double b, long n)
{
  const double approx = (a - b) + double(n);
  // two roundings of terms bounded by |a| + |b| + |n|
  const double bound = 4.0 * std::numeric_limits<double>::epsilon() * (std::abs(a) + std::abs(b) + std::abs(double(n)));
  if(approx > bound) return 1;
  if(approx < -bound) return -1;
  const CGAL::Exact_rational exact = CGAL::Exact_rational(a) - CGAL::Exact_rational(b) + CGAL::Exact_rational(double(n));
  return CGAL::sign(exact) == CGAL::POSITIVE ? 1 : (CGAL::sign(exact) == CGAL::NEGATIVE ? -1 : 0);
}

/// A value phi + n of vertex `id` (or of the saddle `id` for a level).
struct Level_value
{
  double phi = 0;
  long n = 0;
  std::size_t id = 0;
};

/// -1, 0, +1 as a < b, a == b (same vertex, same lift), a > b.
inline int compare_levels(const Level_value& a, const Level_value& b)
{
  if(a.id == b.id)
    return a.n < b.n ? -1 : (a.n > b.n ? 1 : 0);
  const int s = sign_of_difference_plus_integer(a.phi, b.phi, a.n - b.n);
  if(s != 0)
    return s;
  return a.id < b.id ? -1 : 1;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_EXACT_LEVEL_ORDER_H
