// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Two remeshings for a mesh whose own triangles defeat the parameterization (slivers and fans of
// CAD exports, whose negative cotangent weights fold every candidate form):
// - refine_within_faces() subdivides every face into small, well-shaped triangles inside it: the
//   same surface, point for point, with enough vertices to hold a fit; it replaces a coarse input
//   for the whole conversion, the measurement included;
// - remesh_for_parameterization() remeshes freely (edges may cross the faces), keeping a
//   correspondence back to the input. As with thinning, only the conformal structure and the
//   layout are computed on that copy; the fit and the measurement use the input, whose vertices
//   are located on the copy through the correspondence.

#ifndef CGAL_T_SPLINE_FITTING_REMESH_FOR_PARAMETERIZATION_H
#define CGAL_T_SPLINE_FITTING_REMESH_FOR_PARAMETERIZATION_H

#include <CGAL/T_spline_fitting/Mesh_correspondence.h>
#include <CGAL/T_spline_fitting/named_parameters.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {

/// The fewest vertices a refined or remeshed copy for the parameterization is given.
constexpr std::size_t default_remeshing_vertices = 10000;
/// Meshes of higher genus are not remeshed: the layout's cost grows with the genus (2g forms and a
/// lattice of dimension 2g): on a refined copy of cheese.off (genus 133) it had not finished after 4
/// minutes.
constexpr long remeshing_max_genus = 16;
/// Dihedral angle (degrees) above which an edge is a crease the remeshing keeps.
constexpr double remeshing_crease_angle = 60;

/// The edge length at which equilateral triangles cover the area of `mesh` with about
/// `vertex_count` vertices (a closed triangle mesh has about twice as many faces as vertices).
template <typename Point>
double remeshing_edge_length(const CGAL::Surface_mesh<Point>& mesh, std::size_t vertex_count)
{
  const double area = CGAL::to_double(Polygon_mesh_processing::area(mesh));
  return std::sqrt(2 * area / (std::sqrt(3.0) * double((std::max)(vertex_count, std::size_t(1)))));
}

/// No edge longer than this many times the target edge length is refined or remeshed. Such an
/// edge is cut into as many pieces, and the thin faces beside it into needles, whose isotropic
/// remeshing takes time and memory without bound. A torus of 288 vertices with one vertex moved
/// 10^4 diameters away (longest edge 12000 target lengths) ran out of 4 GB, and out of the
/// machine's memory without a limit; moved 10^3 away (3750 lengths) it took 18 s and 0.5 GB. The
/// meshes of CGAL's datasets stay below 70 (boeing.off, the longest: 68).
constexpr double longest_remeshed_edge = 512;

/// Why `mesh` is not refined or remeshed at `edge_length`, or "": its longest edge is more than
/// `longest_remeshed_edge` times as long (a vertex far from the others, or needle faces).
template <typename Point>
std::string remeshing_refusal(const CGAL::Surface_mesh<Point>& mesh, double edge_length)
{
  typename CGAL::Surface_mesh<Point>::Edge_index longest;
  double longest_length = 0;
  for(auto e : edges(mesh))
  {
    const double l = std::sqrt(CGAL::to_double(CGAL::squared_distance(mesh.point(source(halfedge(e, mesh), mesh)),
                                                                        mesh.point(target(halfedge(e, mesh), mesh)))));
    if(l > longest_length)
    {
      longest_length = l;
      longest = e;
    }
  }
  if(!(longest_length > longest_remeshed_edge * edge_length))
    return std::string();
  const auto h = halfedge(longest, mesh);
  std::ostringstream out;
  out << std::setprecision(3) << "its longest edge, from (" << mesh.point(source(h, mesh)) << ") to ("
      << mesh.point(target(h, mesh)) << "), is " << longest_length / edge_length
      << " times the target edge length (" << edge_length << "), and refining it would cut the faces beside it "
      << "into needles; is that a vertex far from the others, or a spike? Fix or remove it";
  return out.str();
}

/// Refines a copy of `input` into `refined` with PMP isotropic remeshing at `edge_length` in which
/// every edge and vertex of `input` is constrained: edges are split but never flipped or
/// collapsed, and the input's vertices stay where they are. Every new triangle lies inside a face
/// of `input`, so `refined` is the same surface. Returns, per input vertex (by index), its vertex
/// of `refined`. The input must have no removed elements.
template <typename Point, typename NamedParameters = parameters::Default_named_parameters>
std::vector<typename CGAL::Surface_mesh<Point>::Vertex_index>
refine_within_faces(const CGAL::Surface_mesh<Point>& input, double edge_length, CGAL::Surface_mesh<Point>& refined,
                    const NamedParameters& np = parameters::default_values())
{
  typedef CGAL::Surface_mesh<Point> Mesh;
  typedef typename Mesh::Vertex_index Vertex;
  typedef typename GetGeomTraits<Mesh, NamedParameters>::type GT;
  GT gt = parameters::choose_parameter<GT>(parameters::get_parameter(np, CGAL::internal_np::geom_traits));

  refined = input;
  refined.collect_garbage();
  const std::size_t none = std::size_t(-1);
  // New elements get the default values: not an input vertex, not constrained.
  auto original = refined.template add_property_map<Vertex, std::size_t>("v:tsf_input", none).first;
  auto fixed_vertex = refined.template add_property_map<Vertex, bool>("v:tsf_fixed", false).first;
  auto fixed_edge = refined.template add_property_map<typename Mesh::Edge_index, bool>("e:tsf_fixed", false).first;
  for(Vertex v : vertices(refined))
  {
    original[v] = std::size_t(v);
    fixed_vertex[v] = true;
  }
  for(auto e : edges(refined))
    fixed_edge[e] = true;
  Polygon_mesh_processing::isotropic_remeshing(faces(refined), edge_length, refined,
                                               CGAL::parameters::number_of_iterations(5)
                                                   .edge_is_constrained_map(fixed_edge)
                                                   .vertex_is_constrained_map(fixed_vertex)
                                                   .collapse_constraints(false)
                                                   .geom_traits(gt));
  refined.collect_garbage();
  std::vector<Vertex> of_input(input.number_of_vertices());
  for(Vertex v : vertices(refined))
    if(original[v] != none)
      of_input[original[v]] = v;
  refined.remove_property_map(original);
  refined.remove_property_map(fixed_edge);
  refined.remove_property_map(fixed_vertex);
  return of_input;
}

/// Remeshes a copy of `input` into `remeshed` with PMP isotropic remeshing at `edge_length`
/// (5 iterations, new vertices projected onto the input), keeping its border and its creases
/// (dihedral angle above `remeshing_crease_angle`) as polylines, and locates every input vertex at
/// its closest point on `remeshed`. The input must have no removed elements.
/// \param input the mesh to remesh
/// \param edge_length the target edge length, in model units
/// \param remeshed receives the remeshed copy
/// \param np optional named parameters: `geom_traits`
template <typename Point, typename NamedParameters = parameters::Default_named_parameters>
Mesh_correspondence<Point> remesh_for_parameterization(const CGAL::Surface_mesh<Point>& input, double edge_length,
                                                       CGAL::Surface_mesh<Point>& remeshed,
                                                       const NamedParameters& np = parameters::default_values())
{
  namespace PMP = Polygon_mesh_processing;
  typedef CGAL::Surface_mesh<Point> Mesh;
  typedef typename Mesh::Edge_index Edge;
  typedef typename GetGeomTraits<Mesh, NamedParameters>::type GT;
  GT gt = parameters::choose_parameter<GT>(parameters::get_parameter(np, CGAL::internal_np::geom_traits));

  remeshed = input;
  remeshed.collect_garbage();
  auto crease = remeshed.template add_property_map<Edge, bool>("e:tsf_crease", false).first;
  PMP::detect_sharp_edges(remeshed, remeshing_crease_angle, crease, CGAL::parameters::geom_traits(gt));
  PMP::isotropic_remeshing(faces(remeshed), edge_length, remeshed,
                           CGAL::parameters::number_of_iterations(5).edge_is_constrained_map(crease).geom_traits(gt));
  remeshed.remove_property_map(crease);
  remeshed.collect_garbage();

  typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<GT, Primitive> > Tree;
  Tree tree(faces(remeshed).first, faces(remeshed).second, remeshed);
  tree.accelerate_distance_queries();
  Mesh_correspondence<Point> result;
  result.location.resize(input.number_of_vertices());
  for(typename Mesh::Vertex_index v : vertices(input))
  {
    const Point& p = input.point(v);
    const auto closest = tree.closest_point_and_primitive(p);
    result.location[std::size_t(v)] = internal::clamped_face_location(closest.first, closest.second, remeshed, gt);
    result.max_distance =
        (std::max)(result.max_distance, std::sqrt(CGAL::to_double(CGAL::squared_distance(p, closest.first))));
  }
  return result;
}

} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_REMESH_FOR_PARAMETERIZATION_H
