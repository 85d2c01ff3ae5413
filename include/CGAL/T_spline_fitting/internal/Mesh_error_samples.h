// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The mesh side of the error measurement, copied once into flat arrays (doubles, by index) so
// that the per-sample work runs on any FaceGraph and any kernel: the samples (every vertex, edge
// midpoint and face centroid, in that order), the unit face normals and the bounding box.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_MESH_ERROR_SAMPLES_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_MESH_ERROR_SAMPLES_H

#include <CGAL/T_spline_fitting/Fitting_error.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

struct Mesh_error_samples
{
  std::vector<Eigen::Vector3d> points;       ///< vertices, edge midpoints, face centroids
  std::vector<Eigen::Vector3d> face_normals; ///< unit, by face index
  std::vector<char> has_face_normal;         ///< false for zero-area faces
  std::size_t vertices = 0, edges = 0, faces = 0;
  double bbox_diagonal = 0.;

  Fitting_error::Sample_kind kind(std::size_t s) const
  {
    return s < vertices ? Fitting_error::VERTEX : s < vertices + edges ? Fitting_error::EDGE_MIDPOINT
                                                                        : Fitting_error::FACE_CENTROID;
  }
  /// The vertex, edge or face index of sample s.
  std::size_t element(std::size_t s) const
  {
    return s < vertices ? s : s < vertices + edges ? s - vertices : s - vertices - edges;
  }
  /// The face of a centroid sample, or faces (none) for the others.
  std::size_t face_of(std::size_t s) const { return s < vertices + edges ? faces : s - vertices - edges; }
};

/// The samples of a triangle mesh; the index maps must number the elements 0..n-1. Edges are
/// numbered in the order of edges(mesh), which needs no edge index (Polyhedron_3 without ids).
template <typename TriangleMesh, typename VertexPointMap, typename VertexIndexMap, typename FaceIndexMap>
Mesh_error_samples mesh_error_samples(const TriangleMesh& mesh, const VertexPointMap& vpm, const VertexIndexMap& vim,
                                      const FaceIndexMap& fim)
{
  Mesh_error_samples s;
  s.vertices = num_vertices(mesh);
  s.edges = num_edges(mesh);
  s.faces = num_faces(mesh);
  s.points.resize(s.vertices + s.edges + s.faces);
  s.face_normals.assign(s.faces, Eigen::Vector3d::Zero());
  s.has_face_normal.assign(s.faces, 0);

  Eigen::Vector3d lo = Eigen::Vector3d::Constant(HUGE_VAL), hi = -lo;
  for(auto v : vertices(mesh))
  {
    const auto& p = get(vpm, v);
    const Eigen::Vector3d q(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    s.points[get(vim, v)] = q;
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  if(s.vertices > 0)
    s.bbox_diagonal = (hi - lo).norm();
  auto vertex_point = [&](auto v) { return s.points[get(vim, v)]; };
  std::size_t edge = 0;
  for(auto e : edges(mesh))
    s.points[s.vertices + edge++] = 0.5 * (vertex_point(source(e, mesh)) + vertex_point(target(e, mesh)));
  for(auto f : faces(mesh))
  {
    const auto h = halfedge(f, mesh);
    const Eigen::Vector3d a = vertex_point(source(h, mesh)), b = vertex_point(target(h, mesh)),
                          c = vertex_point(target(next(h, mesh), mesh));
    const std::size_t i = get(fim, f);
    s.points[s.vertices + s.edges + i] = (a + b + c) / 3.;
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if(n.norm() > 0.)
    {
      s.face_normals[i] = n.normalized();
      s.has_face_normal[i] = 1;
    }
  }
  return s;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_MESH_ERROR_SAMPLES_H
