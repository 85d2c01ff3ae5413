// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Lagrange-Gauss reduction of a lattice of periods in the complex plane (genus 1): the shortest
// period w1 and a second one w2 with |Re(w2/w1)| <= 1/2, i.e. tau = w2/w1 in the modular
// fundamental domain, together with the integer change of basis.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_LATTICE_REDUCTION_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_LATTICE_REDUCTION_H

#include <array>
#include <cmath>
#include <complex>
#include <utility>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

struct Reduced_lattice
{
  std::complex<double> w1, w2;          ///< w1 shortest, Im(w2/w1) > 0
  std::array<std::array<long, 2>, 2> basis{}; ///< w1 = basis[0] . (a, b), w2 = basis[1] . (a, b)
  std::complex<double> tau() const { return w2 / w1; }
};

/// Reduces the lattice spanned by the periods a and b (linearly independent over R).
inline Reduced_lattice reduce_lattice(std::complex<double> a, std::complex<double> b)
{
  Reduced_lattice r;
  r.w1 = a;
  r.w2 = b;
  r.basis = {{{{1, 0}}, {{0, 1}}}};
  for(int iteration = 0; iteration < 200; ++iteration)
  {
    if(std::norm(r.w2) < std::norm(r.w1))
    {
      std::swap(r.w1, r.w2);
      std::swap(r.basis[0], r.basis[1]);
    }
    const long q = std::lround((r.w2 / r.w1).real());
    if(q == 0)
      break;
    r.w2 -= double(q) * r.w1;
    r.basis[1][0] -= q * r.basis[0][0];
    r.basis[1][1] -= q * r.basis[0][1];
  }
  if((r.w2 / r.w1).imag() < 0)
  {
    r.w2 = -r.w2;
    r.basis[1][0] = -r.basis[1][0];
    r.basis[1][1] = -r.basis[1][1];
  }
  return r;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_LATTICE_REDUCTION_H
