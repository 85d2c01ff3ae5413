// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A mesh of several connected components is converted one component at a time: each is copied
// out, fitted on its own (its own layout, its own loop), and the surfaces are joined into one
// (internal/disjoint_union.h). The position tolerance stays relative to the diagonal of the whole
// input, so every component is held to the same distance in model units.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_FIT_PER_COMPONENT_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_FIT_PER_COMPONENT_H

#include <CGAL/T_spline_fitting/Fitting_report.h>
#include <CGAL/T_spline_fitting/T_spline_surface.h>
#include <CGAL/T_spline_fitting/internal/disjoint_union.h>
#include <CGAL/T_spline_fitting/internal/face_components.h>

#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

/// The connected components of `tm` as Surface_mesh copies, numbered by their first face (as in
/// compute_topology_facts()); `input_vertex[k][i]` is the index (by `vim`) in `tm` of vertex i of
/// component k. Faces keep their orientation.
template <typename TriangleMesh, typename VertexPointMap, typename VertexIndexMap, typename Point>
void split_connected_components(const TriangleMesh& tm, VertexPointMap vpm, VertexIndexMap vim,
                                std::vector<CGAL::Surface_mesh<Point> >& parts,
                                std::vector<std::vector<std::size_t> >& input_vertex)
{
  typedef CGAL::Surface_mesh<Point> Mesh;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  const Face_components<TriangleMesh> fc = face_components(tm);
  const std::size_t nc = fc.count;
  parts.assign(nc, Mesh());
  input_vertex.assign(nc, std::vector<std::size_t>());
  std::vector<typename Mesh::Vertex_index> copy(num_vertices(tm));
  std::vector<bool> copied(num_vertices(tm), false);
  for(face_descriptor f : faces(tm))
  {
    const std::size_t c = get(fc.component, f);
    std::vector<typename Mesh::Vertex_index> corners;
    for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm))
    {
      const std::size_t v = get(vim, target(h, tm));
      if(!copied[v])
      {
        const auto& p = get(vpm, target(h, tm));
        copy[v] = parts[c].add_vertex(Point(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())));
        copied[v] = true;
        input_vertex[c].push_back(v);
      }
      corners.push_back(copy[v]);
    }
    parts[c].add_face(corners);
  }
}

/// The measurement of the whole input from those of its components: maxima over the components,
/// per-vertex values back in the input's numbering, cells in component order.
inline Fitting_error merge_component_errors(const std::vector<const Fitting_error*>& parts,
                                            const std::vector<std::vector<std::size_t> >& input_vertex,
                                            std::size_t input_vertices, double bbox_diagonal)
{
  Fitting_error all;
  all.bbox_diagonal = bbox_diagonal;
  all.vertex_distances.assign(input_vertices, 0.);
  all.vertex_normal_errors.assign(input_vertices, 0.);
  double squares = 0;
  for(std::size_t k = 0; k < parts.size(); ++k)
  {
    const Fitting_error& e = *parts[k];
    if(e.max_distance_mesh_to_surface >= all.max_distance_mesh_to_surface)
    {
      all.max_distance_mesh_to_surface = e.max_distance_mesh_to_surface;
      all.worst_mesh_sample = e.worst_mesh_sample;
    }
    if(e.max_distance_surface_to_mesh >= all.max_distance_surface_to_mesh)
    {
      all.max_distance_surface_to_mesh = e.max_distance_surface_to_mesh;
      all.worst_surface_sample = e.worst_surface_sample;
    }
    all.Hausdorff_distance = std::max(all.Hausdorff_distance, e.Hausdorff_distance);
    squares += e.rms_distance_mesh_to_surface * e.rms_distance_mesh_to_surface * double(e.number_of_mesh_samples);
    if(e.max_cell_normal_error >= all.max_cell_normal_error)
    {
      all.max_cell_normal_error = e.max_cell_normal_error;
      all.worst_normal_cell = all.patches.size() + e.worst_normal_cell;
    }
    if(e.max_normal_error >= all.max_normal_error)
    {
      all.max_normal_error = e.max_normal_error;
      all.max_normal_error_patch = all.patches.size() + e.max_normal_error_patch;
      all.max_normal_error_u = e.max_normal_error_u;
      all.max_normal_error_v = e.max_normal_error_v;
    }
    all.max_normal_jump = std::max(all.max_normal_jump, e.max_normal_jump);
    all.number_of_mesh_samples += e.number_of_mesh_samples;
    all.number_of_surface_samples += e.number_of_surface_samples;
    all.number_of_normal_samples += e.number_of_normal_samples;
    all.patches.insert(all.patches.end(), e.patches.begin(), e.patches.end());
    for(std::size_t i = 0; i < input_vertex[k].size() && i < e.vertex_distances.size(); ++i)
      all.vertex_distances[input_vertex[k][i]] = e.vertex_distances[i];
    for(std::size_t i = 0; i < input_vertex[k].size() && i < e.vertex_normal_errors.size(); ++i)
      all.vertex_normal_errors[input_vertex[k][i]] = e.vertex_normal_errors[i];
  }
  all.rms_distance_mesh_to_surface =
      all.number_of_mesh_samples == 0 ? 0. : std::sqrt(squares / double(all.number_of_mesh_samples));
  const double d = bbox_diagonal > 0 ? bbox_diagonal : 1.;
  all.relative_max_distance_mesh_to_surface = all.max_distance_mesh_to_surface / d;
  all.relative_max_distance_surface_to_mesh = all.max_distance_surface_to_mesh / d;
  all.relative_rms_distance_mesh_to_surface = all.rms_distance_mesh_to_surface / d;
  all.relative_Hausdorff_distance = all.Hausdorff_distance / d;
  return all;
}

/// The summary of the whole input from those of its components (distances relative to the whole
/// input's diagonal `bbox_diagonal`; `diagonals[k]` is the diagonal of component k).
inline Result_summary merge_component_summaries(const std::vector<Result_summary>& parts,
                                                const std::vector<double>& diagonals, double bbox_diagonal)
{
  Result_summary all;
  all.converged = true;
  double largest = -1;
  for(std::size_t k = 0; k < parts.size(); ++k)
  {
    const Result_summary& s = parts[k];
    const double to_whole = bbox_diagonal > 0 ? diagonals[k] / bbox_diagonal : 1.;
    all.control_points += s.control_points;
    all.bezier_patches += s.bezier_patches;
    all.max_distance_mesh_to_surface = std::max(all.max_distance_mesh_to_surface, s.max_distance_mesh_to_surface * to_whole);
    all.max_distance_surface_to_mesh = std::max(all.max_distance_surface_to_mesh, s.max_distance_surface_to_mesh * to_whole);
    const double distance = std::max(s.max_distance_mesh_to_surface, s.max_distance_surface_to_mesh) * to_whole;
    if(distance > largest)
    {
      largest = distance;
      all.largest_distance_point = s.largest_distance_point;
    }
    all.max_cell_normal_error = std::max(all.max_cell_normal_error, s.max_cell_normal_error);
    all.max_normal_error = std::max(all.max_normal_error, s.max_normal_error);
    all.cells_over_normal_tolerance += s.cells_over_normal_tolerance;
    all.crumpled_cells_over_normal_tolerance += s.crumpled_cells_over_normal_tolerance;
    all.converged = all.converged && s.converged;
  }
  return all;
}

/// How component k of n is named in messages: "component 2 of 3 (1200 vertices)".
inline std::string component_name(std::size_t k, std::size_t n, std::size_t vertices)
{
  return "component " + std::to_string(k + 1) + " of " + std::to_string(n) + " (" + std::to_string(vertices) +
         " vertices)";
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_FIT_PER_COMPONENT_H
