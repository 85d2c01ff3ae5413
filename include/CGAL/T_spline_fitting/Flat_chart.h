// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The flat coordinates z = integral of omega on a surface cut open into a disk: one z per face
// corner, the translation between the two sides of every cut edge, and which image triangles are
// folded. This is the coordinate system of every later stage (DESIGN section 3).

#ifndef CGAL_T_SPLINE_FITTING_FLAT_CHART_H
#define CGAL_T_SPLINE_FITTING_FLAT_CHART_H

#include <array>
#include <complex>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {

/// \ingroup PkgTSplineFittingClasses
/// Faces and edges are numbered as in the `indexing` of the structure that holds the chart; corner
/// c of a face is the source of the c-th halfedge from `halfedge(f)`.
struct Flat_chart
{
  std::vector<std::array<std::complex<double>, 3> > z; ///< per face, z at its three corners
  std::vector<std::array<long, 3> > y_lift;            ///< exact integer part of Im z at the corners (integral classes)
  std::vector<std::size_t> cut_edges;                  ///< edges across which the chart jumps
  std::vector<std::complex<double> > cut_translations; ///< z on the right face minus z on the left face
  std::vector<bool> flipped;                           ///< image triangle not positively oriented (exact test)
  std::size_t flipped_faces = 0;

  /// Signed flat area of face f.
  double area(std::size_t f) const
  {
    const std::complex<double> a = z[f][1] - z[f][0], b = z[f][2] - z[f][0];
    return 0.5 * (std::conj(a) * b).imag();
  }
};

} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_FLAT_CHART_H
