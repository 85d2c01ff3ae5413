// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The working mesh of the disk and annulus maps: the input FaceGraph copied to an indexed mesh,
// the chords of its ear triangles split at their midpoints (input vertices keep their indices),
// its boundary loops, and its cotangent weights.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_DISK_LIKE_MESH_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_DISK_LIKE_MESH_H

#include <CGAL/T_spline_fitting/Conformal_status.h>
#include <CGAL/T_spline_fitting/internal/Indexed_triangle_mesh.h>
#include <CGAL/T_spline_fitting/internal/boundary_loops.h>
#include <CGAL/T_spline_fitting/internal/cotangent_weights.h>
#include <CGAL/T_spline_fitting/internal/split_ear_triangles.h>

#include <string>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

template <typename TriangleMesh>
struct Disk_like_mesh
{
  Conformal_status status;
  Mesh_indexing<TriangleMesh> indexing; ///< descriptors of the input
  std::size_t input_vertices = 0;
  Indexed_triangle_mesh mesh;           ///< after the ear split
  std::vector<std::size_t> split_edges; ///< input edge of every added vertex
  std::size_t ear_faces = 0;
  std::vector<Boundary_loop> loops;
  Cotangent_weights weights;
};

template <typename TriangleMesh, typename VertexPointMap, typename GeomTraits>
Disk_like_mesh<TriangleMesh> make_disk_like_mesh(const TriangleMesh& tm, VertexPointMap vpm, const GeomTraits& gt,
                                                 std::size_t expected_loops, const std::string& what)
{
  Disk_like_mesh<TriangleMesh> d;
  Indexed_triangle_mesh input;
  std::string problem = build_indexed_triangle_mesh(tm, vpm, gt, input, d.indexing);
  if(!problem.empty())
  {
    d.status = Conformal_status::failure(Conformal_status::NOT_A_TRIANGLE_MESH, problem);
    return d;
  }
  const std::vector<Boundary_loop> loops = boundary_loops(input);
  const long chi = long(input.nv) - long(input.ne) + long(input.nf);
  if(loops.size() != expected_loops || chi != 2 - long(expected_loops))
  {
    d.status = Conformal_status::failure(Conformal_status::WRONG_TOPOLOGY,
      what + " needs a connected surface of genus 0 with " + std::to_string(expected_loops) +
      " boundary loop(s); this one has " + std::to_string(loops.size()) + " loop(s) and Euler characteristic " +
      std::to_string(chi));
    return d;
  }
  std::vector<std::array<double, 3> > points(input.nv);
  for(std::size_t v = 0; v < input.nv; ++v)
  {
    const auto& p = get(vpm, d.indexing.vertices[v]);
    points[v] = {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
  }
  const Ear_split split = split_ear_triangles(input, points);
  d.input_vertices = input.nv;
  d.split_edges = split.split_edges;
  d.ear_faces = split.ear_faces;
  problem = build_indexed_triangle_mesh(split.faces, split.points, d.mesh);
  if(!problem.empty())
  {
    d.status = Conformal_status::failure(Conformal_status::INCONSISTENT, "splitting the ear triangles failed: " + problem);
    return d;
  }
  d.loops = boundary_loops(d.mesh);
  d.weights = compute_cotangent_weights(d.mesh);
  if(d.weights.degenerate_face != no_index)
    d.status = Conformal_status::failure(Conformal_status::DEGENERATE_FACE, "a face has zero area; remove degenerate faces first");
  return d;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_DISK_LIKE_MESH_H
