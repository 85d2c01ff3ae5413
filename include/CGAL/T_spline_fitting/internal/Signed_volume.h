// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Signed volume enclosed by the triangles of a closed component, accumulated relative to the
// component's first point (which limits cancellation far from the origin), and the orientation it
// implies: positive = outward, negative = inward, zero to round-off = undetermined.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_SIGNED_VOLUME_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_SIGNED_VOLUME_H

#include <CGAL/T_spline_fitting/Topology_facts.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

class Signed_volume
{
public:
  typedef std::array<double, 3> Point;

  void add_triangle(const Point& p, const Point& q, const Point& r)
  {
    if(!has_origin_)
    {
      origin_ = p;
      has_origin_ = true;
    }
    const Point a = relative(p), b = relative(q), d = relative(r);
    volume_ += (a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0]) +
                a[2] * (b[0] * d[1] - b[1] * d[0])) / 6.0;
    for(const Point& x : {a, b, d})
      for(double c : x)
        scale_ = std::max(scale_, std::abs(c));
  }

  double volume() const { return volume_; }

  /// The orientation of a closed component with these triangles.
  Orientation_class orientation() const
  {
    if(std::abs(volume_) <= 1e-12 * scale_ * scale_ * scale_)
      return Orientation_class::UNDETERMINED;
    return volume_ > 0 ? Orientation_class::OUTWARD : Orientation_class::INWARD;
  }

private:
  Point relative(const Point& p) const { return {{p[0] - origin_[0], p[1] - origin_[1], p[2] - origin_[2]}}; }

  Point origin_{{0, 0, 0}};
  bool has_origin_ = false;
  double volume_ = 0, scale_ = 0;
};

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_SIGNED_VOLUME_H
