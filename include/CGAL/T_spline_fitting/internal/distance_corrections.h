// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Position samples taken from an honest measurement (measure_fitting_error.h) where the surface
// is farther from the mesh than the tolerance: in every such patch, the farthest mesh sample at
// the parameter of its foot point, and the farthest grid point of the patch with its closest mesh
// point as target. The fit's own samples are the vertices at their chart points; the
// measurement also asks for edge midpoints and face centroids, and for every point of the
// surface, including elements smaller than the mesh's faces that no vertex holds. There the
// surface drifts away from the mesh while every vertex is within the tolerance. A sample at the
// parameter where the surface is (its foot point, not an interpolated chart point) asks the next
// fit for exactly the distance that was measured, and the samples stay for the later rounds, so a
// place that stays far gets more of them.
//
// At the mesh's boundary only the surface side is corrected. A farthest mesh sample on the
// boundary is a boundary vertex or edge midpoint, a fitting sample already, and a second sample
// there folds the thin cells along the surface's edge (face_scan at 0.2%: 15 cells with a mean
// normal error above 1, none without). But the boundary samples do not hold the surface's edge
// between them: where the border kinks, the edge can loop out beyond the mesh (face_scan: 2.1%
// surface to mesh), and a grid point there with its closest point on the border as target pulls
// the loop back (0.18%) without folding anything.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_DISTANCE_CORRECTIONS_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_DISTANCE_CORRECTIONS_H

#include <CGAL/T_spline_fitting/Fitting_error.h>
#include <CGAL/T_spline_fitting/T_spline_surface.h>
#include <CGAL/T_spline_fitting/internal/Fitting_samples.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

/// Which mesh samples of the measurement lie on the mesh's boundary: vertices and edges on it,
/// faces with a vertex on it (numbered as in Fitting_error).
struct Mesh_border_flags
{
  std::vector<char> vertex, edge, face;

  bool has(const Fitting_error::Mesh_sample& s) const
  {
    const std::vector<char>& flags = s.kind == Fitting_error::VERTEX ? vertex
                                     : s.kind == Fitting_error::EDGE_MIDPOINT ? edge : face;
    return s.index < flags.size() && flags[s.index] != 0;
  }
};

template <typename TriangleMesh, typename VertexIndexMap, typename FaceIndexMap>
Mesh_border_flags mesh_border_flags(const TriangleMesh& mesh, const VertexIndexMap& vim, const FaceIndexMap& fim)
{
  Mesh_border_flags b;
  b.vertex.assign(num_vertices(mesh), 0);
  b.face.assign(num_faces(mesh), 0);
  for(auto v : vertices(mesh))
    b.vertex[get(vim, v)] = CGAL::is_border(v, mesh) ? 1 : 0;
  for(auto e : edges(mesh))
    b.edge.push_back(CGAL::is_border(e, mesh) ? 1 : 0);
  for(auto f : faces(mesh))
    for(auto h : CGAL::halfedges_around_face(halfedge(f, mesh), mesh))
      if(b.vertex[get(vim, target(h, mesh))])
        b.face[get(fim, f)] = 1;
  return b;
}

/// Appends to `samples` the corrections of every patch of `e` (measured on `surface`, patch i
/// being Bezier element i) farther than `threshold` in either direction, each weighted
/// `weight`; returns how many.
template <typename GeomTraits>
std::size_t add_distance_corrections(const T_spline_surface<GeomTraits>& surface, const Fitting_error& e,
                                     double threshold, double weight, const Mesh_border_flags& border,
                                     Fitting_samples& samples)
{
  const T_mesh& mesh = surface.mesh();
  if(e.patches.size() != mesh.number_of_elements())
    return 0;
  std::size_t added = 0;
  auto add = [&](std::size_t element, double xi, double eta, const Fitting_error::Point& target) {
    const T_mesh::Element& el = mesh.elements()[element];
    Position_sample p;
    p.patch = el.rectangle;
    p.u = (double(el.box.x0) + xi * double(el.box.x1 - el.box.x0)) * surface.unit();
    p.v = (double(el.box.y0) + eta * double(el.box.y1 - el.box.y0)) * surface.unit();
    p.point = Eigen::Vector3d(target[0], target[1], target[2]);
    p.weight = weight;
    p.vertex = false;
    samples.positions.push_back(p);
    ++added;
  };
  for(std::size_t i = 0; i < e.patches.size(); ++i)
  {
    const Fitting_error::Patch_error& pe = e.patches[i];
    const Fitting_error::Mesh_sample& m = pe.farthest_mesh_sample;
    const Fitting_error::Surface_sample& s = pe.farthest_surface_sample;
    if(pe.mesh_samples > 0 && pe.max_distance_mesh_to_surface > threshold && !border.has(m))
      add(i, m.u, m.v, m.point);
    if(pe.max_distance_surface_to_mesh > threshold)
      add(i, s.u, s.v, s.closest_point);
  }
  return added;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_DISTANCE_CORRECTIONS_H
