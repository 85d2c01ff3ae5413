// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The boundary representation that the CAD writers (STEP, IGES) consume: bicubic Bezier faces
// that share vertices and edges. It is what Bezier extraction of a T-spline produces; the writers
// do not know about T-splines. Edges are split at T-vertices, so a long side of one face may be
// made of several edges, each of which is the whole side of a smaller neighbour.

#ifndef CGAL_T_SPLINE_FITTING_IO_BEZIER_PATCH_COMPLEX_H
#define CGAL_T_SPLINE_FITTING_IO_BEZIER_PATCH_COMPLEX_H

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace IO {

struct Bezier_patch_complex
{
  typedef std::array<double, 3> Point;

  /// A cubic Bezier edge from vertices[source] to vertices[target]; curve[0] and curve[3] equal
  /// those vertices exactly.
  struct Edge
  {
    std::size_t source = 0, target = 0;
    std::array<Point, 4> curve;
  };

  struct Oriented_edge
  {
    std::size_t edge = 0;
    bool forward = true; ///< traversed from source to target
  };

  /// A bicubic Bezier face over [0,1]^2. control_points[i + 4 * j]: i along u, j along v.
  /// The loop runs counter-clockwise in (u, v): the side v = 0 (u increasing), u = 1 (v increasing),
  /// v = 1 (u decreasing), u = 0 (v decreasing); a side may consist of several edges.
  struct Face
  {
    std::array<Point, 16> control_points;
    std::vector<Oriented_edge> loop;
  };

  std::vector<Point> vertices;
  std::vector<Edge> edges;
  std::vector<Face> faces;
};

} // namespace IO
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_IO_BEZIER_PATCH_COMPLEX_H
