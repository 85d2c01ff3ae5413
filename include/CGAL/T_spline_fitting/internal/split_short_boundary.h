// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The rectangle map of a disk puts its four corners at boundary vertices, so a disk whose
// boundary has only three (a single triangle, a tetrahedron without a face) has no rectangle map.
// Splitting its longest boundary edge at the midpoint gives it a fourth vertex without changing
// the geometry that the surface is fitted to and measured against.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_SPLIT_SHORT_BOUNDARY_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_SPLIT_SHORT_BOUNDARY_H

#include <CGAL/T_spline_fitting/Topology_facts.h>
#include <CGAL/T_spline_fitting/internal/face_components.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <cstddef>
#include <vector>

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

/// Splits the longest border edge of every disk component of `tm` whose boundary has fewer than
/// `rectangle_map_boundary_vertices` vertices at its midpoint (and the face on it in two), until
/// it has that many. `facts` are the topology facts of `tm` (compute_topology_facts()). Returns the
/// number of edges split.
template <typename TriangleMesh, typename VertexPointMap, typename GeomTraits>
std::size_t split_short_disk_boundaries(TriangleMesh& tm, VertexPointMap vpm, const GeomTraits& gt,
                                        const Topology_facts& facts)
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  const Face_components<TriangleMesh> fc = face_components(tm); // numbered as in the facts
  std::vector<halfedge_descriptor> short_loops;
  auto seen = get(CGAL::dynamic_halfedge_property_t<bool>(), tm);
  for(halfedge_descriptor h : halfedges(tm))
    put(seen, h, false);
  for(halfedge_descriptor h : halfedges(tm))
  {
    if(!is_border(h, tm) || get(seen, h))
      continue;
    std::size_t length = 0;
    for(halfedge_descriptor b : halfedges_around_face(h, tm))
    {
      put(seen, b, true);
      ++length;
    }
    const std::size_t c = get(fc.component, face(opposite(h, tm), tm));
    if(length < rectangle_map_boundary_vertices && c < facts.components.size() &&
       facts.components[c].genus == 0 && facts.components[c].boundary_loops == 1)
      short_loops.push_back(h);
  }
  std::size_t splits = 0;
  for(const halfedge_descriptor loop : short_loops)
    for(;;)
    {
      std::size_t length = 0;
      halfedge_descriptor longest = loop;
      double longest_length = -1;
      for(halfedge_descriptor b : halfedges_around_face(loop, tm))
      {
        ++length;
        const double l = CGAL::to_double(gt.compute_squared_distance_3_object()(get(vpm, source(b, tm)),
                                                                              get(vpm, target(b, tm))));
        if(l > longest_length)
        {
          longest_length = l;
          longest = b;
        }
      }
      if(length >= rectangle_map_boundary_vertices)
        break;
      const halfedge_descriptor inner = opposite(longest, tm);
      const auto mid = gt.construct_midpoint_3_object()(get(vpm, source(inner, tm)), get(vpm, target(inner, tm)));
      // split_edge returns the halfedge into the new vertex, followed in its face by `inner`; the
      // border halfedges stay on the loop.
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
