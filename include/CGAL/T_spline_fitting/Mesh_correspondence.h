// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Where every vertex of the input lies on the mesh the parameterization was computed on (a
// thinned or a remeshed copy), so that the chart of that copy can be carried back to the input.

#ifndef CGAL_T_SPLINE_FITTING_MESH_CORRESPONDENCE_H
#define CGAL_T_SPLINE_FITTING_MESH_CORRESPONDENCE_H

#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {

/// Where every input vertex lies on the parameterization's copy of the input.
template <typename Point>
struct Mesh_correspondence
{
  typedef CGAL::Surface_mesh<Point> Mesh;
  /// Per input vertex (by index): its closest point on the copy, as a face and barycentric coordinates.
  std::vector<Polygon_mesh_processing::Face_location<Mesh, double> > location;
  /// Largest distance between an input vertex and its location (in model units).
  double max_distance = 0;
};

namespace internal {

/// The location of `q`, a point projected into the triangle `f` of `mesh`, with the round-off
/// of its barycentric coordinates clamped so that it lies inside the face.
template <typename Point, typename GeomTraits>
Polygon_mesh_processing::Face_location<CGAL::Surface_mesh<Point>, double>
clamped_face_location(const Point& q, typename CGAL::Surface_mesh<Point>::Face_index f,
                      const CGAL::Surface_mesh<Point>& mesh, const GeomTraits& gt)
{
  auto location = Polygon_mesh_processing::locate_in_face(q, f, mesh, CGAL::parameters::geom_traits(gt));
  double sum = 0;
  for(auto& b : location.second)
    sum += (b = (std::max)(b, 0.0));
  for(auto& b : location.second)
    b /= sum;
  return location;
}

} // namespace internal

} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_MESH_CORRESPONDENCE_H
