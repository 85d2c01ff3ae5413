// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The rectangle map of a disk puts its four corners at boundary vertices, so a disk whose
// boundary has only three (a single triangle, a tetrahedron without a face) has no rectangle map.
// Splitting its longest boundary edge at the midpoint gives it a fourth vertex without changing
// the geometry that the surface is fitted to and measured against.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_SPLIT_SHORT_BOUNDARY_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_SPLIT_SHORT_BOUNDARY_H

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <cstddef>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

/// The fewest boundary vertices the rectangle map of a disk needs: one per corner.
constexpr std::size_t rectangle_map_boundary_vertices = 4;

/// The number of border halfedges of `tm` (on a disk, the number of its boundary vertices).
template <typename TriangleMesh>
std::size_t border_halfedge_count(const TriangleMesh& tm)
{
  std::size_t n = 0;
  for(auto h : halfedges(tm))
    if(is_border(h, tm))
      ++n;
  return n;
}

/// Splits the longest border edge of `tm` at its midpoint and the face on it in two, until the
/// boundary has `rectangle_map_boundary_vertices` vertices; `tm` must be a disk. Returns the
/// number of edges split.
template <typename TriangleMesh, typename VertexPointMap, typename GeomTraits>
std::size_t split_short_disk_boundary(TriangleMesh& tm, VertexPointMap vpm, const GeomTraits& gt)
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  std::size_t splits = 0;
  while(border_halfedge_count(tm) < rectangle_map_boundary_vertices)
  {
    halfedge_descriptor longest = boost::graph_traits<TriangleMesh>::null_halfedge();
    double longest_length = -1;
    for(halfedge_descriptor h : halfedges(tm))
    {
      if(!is_border(h, tm))
        continue;
      const double l = CGAL::to_double(gt.compute_squared_distance_3_object()(get(vpm, source(h, tm)),
                                                                            get(vpm, target(h, tm))));
      if(l > longest_length)
      {
        longest_length = l;
        longest = h;
      }
    }
    if(longest == boost::graph_traits<TriangleMesh>::null_halfedge())
      break;
    const halfedge_descriptor inner = opposite(longest, tm);
    const auto mid = gt.construct_midpoint_3_object()(get(vpm, source(inner, tm)), get(vpm, target(inner, tm)));
    // split_edge returns the halfedge into the new vertex, followed in its face by `inner`.
    const halfedge_descriptor into_new = Euler::split_edge(inner, tm);
    put(vpm, target(into_new, tm), mid);
    Euler::split_face(into_new, next(inner, tm), tm);
    ++splits;
  }
  return splits;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_SPLIT_SHORT_BOUNDARY_H
