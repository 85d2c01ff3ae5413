// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The colour scale of the error maps: blue at distance 0, green at half the tolerance, red at the
// tolerance, and magenta above it (or for a distance that is not a number), so that every point
// that breaks the contract stands out whatever the viewer's lighting.

#ifndef CGAL_T_SPLINE_FITTING_IO_INTERNAL_ERROR_COLOUR_H
#define CGAL_T_SPLINE_FITTING_IO_INTERNAL_ERROR_COLOUR_H

#include <array>
#include <cmath>

namespace CGAL {
namespace T_spline_fitting {
namespace IO {
namespace internal {

/// RGB of a distance, both relative to the same unit (e.g. the bounding-box diagonal).
inline std::array<unsigned char, 3> error_colour(double distance, double tolerance)
{
  const double t = distance / tolerance;
  if(!(t <= 1.))
    return {{255, 0, 255}};
  auto byte = [](double x) { return static_cast<unsigned char>(std::lround(255. * (x < 0. ? 0. : x))); };
  if(t <= 0.5)
    return {{0, byte(2. * t), byte(1. - 2. * t)}};
  return {{byte(2. * t - 1.), byte(2. - 2. * t), 0}};
}

} // namespace internal
} // namespace IO
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_IO_INTERNAL_ERROR_COLOUR_H
