// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Stage 1 of the pipeline: read and check the input, repair what can be repaired safely, refuse
// the rest with a located message, and report the topology of every component.

#ifndef CGAL_T_SPLINE_FITTING_MESH_CHECKS_H
#define CGAL_T_SPLINE_FITTING_MESH_CHECKS_H

#include <CGAL/T_spline_fitting/Input_problem.h>
#include <CGAL/T_spline_fitting/Polygon_soup.h>
#include <CGAL/T_spline_fitting/Topology_facts.h>
#include <CGAL/T_spline_fitting/flatten_spikes.h>
#include <CGAL/T_spline_fitting/named_parameters.h>
#include <CGAL/T_spline_fitting/IO/read_polygon_soup.h>
#include <CGAL/T_spline_fitting/internal/Signed_volume.h>
#include <CGAL/T_spline_fitting/internal/repair_polygon_soup.h>
#include <CGAL/T_spline_fitting/internal/face_components.h>
#include <CGAL/T_spline_fitting/internal/split_short_boundary.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Surface_mesh/Surface_mesh_fwd.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {

namespace internal {

// Removed elements of a Surface_mesh stay in memory until collected; other graphs delete at once.
template <typename P>
void collect_garbage_if_any(CGAL::Surface_mesh<P>& sm) { sm.collect_garbage(); }
template <typename Graph>
void collect_garbage_if_any(Graph&) {}

} // namespace internal

/// Result of the input checks: the facts, and the problem when the input was refused.
struct Mesh_check_result
{
  Topology_facts facts;
  Input_problem problem;
  bool is_valid() const { return !problem.has_problem(); }
};

/// Computes the topology of every edge-connected component of a triangle mesh: V, E, F, Euler
/// characteristic, genus, boundary loops, orientation (closed: sign of the enclosed volume) and
/// bounding-box diagonal; fills `facts.vertices/edges/faces/components/bbox_diagonal`.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \param tm the mesh (manifold by construction, as every halfedge graph)
/// \param facts receives the topology; the other members are left as they are
/// \param np optional named parameters among `vertex_point_map`, `geom_traits`
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
void compute_topology_facts(const TriangleMesh& tm, Topology_facts& facts,
                            const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type VPM;
  VPM vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_const_property_map(vertex_point, tm));

  const internal::Face_components<TriangleMesh> fc = internal::face_components(tm);
  const std::size_t nc = fc.count;
  auto comp = [&](face_descriptor f) { return get(fc.component, f); };

  std::vector<Component_facts> cf(nc);
  std::vector<CGAL::Bbox_3> box(nc);
  std::vector<internal::Signed_volume> volume(nc);

  auto vcomp = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
  for(vertex_descriptor v : vertices(tm))
    put(vcomp, v, std::size_t(-1));
  auto coords = [&](vertex_descriptor v) {
    const auto& p = get(vpm, v);
    return std::array<double, 3>{{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
  };

  for(face_descriptor f : faces(tm))
  {
    const std::size_t c = comp(f);
    ++cf[c].faces;
    std::array<std::array<double, 3>, 3> q;
    int k = 0;
    for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm))
    {
      const vertex_descriptor v = target(h, tm);
      const auto p = coords(v);
      if(get(vcomp, v) == std::size_t(-1))
      {
        put(vcomp, v, c);
        ++cf[c].vertices;
        box[c] += CGAL::Bbox_3(p[0], p[1], p[2], p[0], p[1], p[2]);
      }
      if(k < 3)
        q[k++] = p;
    }
    volume[c].add_triangle(q[0], q[1], q[2]);
  }

  // Edges and boundary loops (a loop is a cycle of border halfedges).
  auto visited = get(CGAL::dynamic_halfedge_property_t<bool>(), tm);
  for(halfedge_descriptor h : halfedges(tm))
    put(visited, h, false);
  for(halfedge_descriptor h : halfedges(tm))
  {
    const bool border = is_border(h, tm);
    const halfedge_descriptor inner = border ? opposite(h, tm) : h;
    const std::size_t c = comp(face(inner, tm));
    if(!border && (is_border(opposite(h, tm), tm) || h < opposite(h, tm)))
      ++cf[c].edges;
    if(border && !get(visited, h))
    {
      ++cf[c].boundary_loops;
      for(halfedge_descriptor b : halfedges_around_face(h, tm))
        put(visited, b, true);
    }
  }

  facts.components.clear();
  facts.vertices = facts.edges = facts.faces = 0;
  CGAL::Bbox_3 all;
  for(std::size_t c = 0; c < nc; ++c)
  {
    Component_facts& x = cf[c];
    x.euler_characteristic = long(x.vertices) - long(x.edges) + long(x.faces);
    x.genus = (2 - x.euler_characteristic - long(x.boundary_loops)) / 2;
    const CGAL::Bbox_3& bb = box[c];
    x.bbox_diagonal = std::sqrt(CGAL::square(bb.xmax() - bb.xmin()) + CGAL::square(bb.ymax() - bb.ymin()) +
                                CGAL::square(bb.zmax() - bb.zmin()));
    x.orientation = x.boundary_loops > 0 ? Orientation_class::OPEN : volume[c].orientation();
    facts.vertices += x.vertices;
    facts.edges += x.edges;
    facts.faces += x.faces;
    all += bb;
    facts.components.push_back(x);
  }
  facts.bbox_diagonal = nc == 0 ? 0.0 : std::sqrt(CGAL::square(all.xmax() - all.xmin()) + CGAL::square(all.ymax() - all.ymin()) +
                                                  CGAL::square(all.zmax() - all.zmin()));
}

/// Applies the repair policy (DESIGN section 9) to a polygon soup and builds the triangle mesh.
/// A disk whose boundary has fewer than 4 vertices gets its longest boundary edges split at their
/// midpoints (its rectangle map needs one boundary vertex per corner; the geometry does not change).
/// On success `tm` holds the repaired mesh and `result.facts` what was found and done; otherwise
/// `result.problem` says what is wrong, where, and what the user can do, and `tm` is left empty.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` (e.g. `CGAL::Surface_mesh<Point_3>`)
/// \param soup the points and polygons as read, with their source lines for messages
/// \param tm receives the repaired triangle mesh (cleared first)
/// \param np optional named parameters among `vertex_point_map`, `geom_traits` and
///        `flatten_spikes` (bool, default false: move every spike onto the plane of its
///        neighbours, see flatten_spikes.h; it changes the geometry, so it is applied only when asked)
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Mesh_check_result check_and_repair_polygon_soup(Polygon_soup soup, TriangleMesh& tm,
                                                const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type GT;
  typedef typename GT::Point_3 Point_3;
  typedef typename GetVertexPointMap<TriangleMesh, NamedParameters>::type VPM;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  GT gt = choose_parameter<GT>(get_parameter(np, CGAL::internal_np::geom_traits));
  VPM vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_property_map(vertex_point, tm));

  Mesh_check_result result;
  Topology_facts& facts = result.facts;
  facts.file_name = soup.file_name;
  facts.format = soup.format;
  facts.input_vertices = soup.points.size();
  facts.input_faces = soup.polygons.size();
  clear(tm);

  internal::Soup_repair_report report;
  const bool ok = internal::repair_polygon_soup(soup, report, result.problem);
  facts.defects = report.defects;
  facts.repairs = report.repairs;
  facts.input_manifold = report.input_manifold;
  facts.input_orientation = report.input_orientation;
  if(!ok)
    return result;

  std::vector<Point_3> points;
  points.reserve(soup.points.size());
  for(const auto& p : soup.points)
    points.emplace_back(p[0], p[1], p[2]);
  Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, soup.polygons, tm, CGAL::parameters::default_values(),
                                                        CGAL::parameters::vertex_point_map(vpm));
  if(num_faces(tm) != soup.polygons.size())
  {
    result.problem = make_input_problem(Input_problem::REFUSED, "internal error: the repaired faces do not form a surface",
                                        soup.file_name, "Please report this input to the developers");
    clear(tm);
    return result;
  }

  if(facts.defects.polygons > 0)
  {
    facts.repairs.triangulated_polygons = facts.defects.polygons;
    if(!Polygon_mesh_processing::triangulate_faces(tm, CGAL::parameters::vertex_point_map(vpm).geom_traits(gt)))
    {
      result.problem = make_input_problem(Input_problem::REFUSED, "a polygon with more than 3 vertices cannot be triangulated "
                                          "(it is degenerate or strongly non-planar)", soup.file_name,
                                          "Triangulate the mesh in a mesh editor and try again");
      clear(tm);
      return result;
    }
  }

  // Zero-area triangles (exact test) are removed by edge collapses and flips, which keep the topology.
  std::size_t degenerate = 0;
  for(face_descriptor f : faces(tm))
    if(Polygon_mesh_processing::is_degenerate_triangle_face(f, tm, CGAL::parameters::vertex_point_map(vpm).geom_traits(gt)))
      ++degenerate;
  if(degenerate > 0)
  {
    const std::size_t before = num_faces(tm);
    const bool all_removed =
      Polygon_mesh_processing::remove_degenerate_faces(tm, CGAL::parameters::vertex_point_map(vpm).geom_traits(gt));
    internal::collect_garbage_if_any(tm);
    facts.repairs.removed_degenerate_faces += before - num_faces(tm);
    if(!all_removed || num_faces(tm) == 0)
    {
      result.problem = make_input_problem(Input_problem::REFUSED, std::to_string(degenerate) +
                                          " zero-area face(s) could not be removed without changing the topology",
                                          soup.file_name, "Remove the degenerate faces in a mesh editor and try again");
      clear(tm);
      return result;
    }
  }

  if(choose_parameter(get_parameter(np, internal_np::flatten_spikes), false))
  {
    const Spike_flattening flattening = flatten_spikes(tm, vpm);
    facts.repairs.flattened_spikes = flattening.flattened;
    facts.repairs.largest_spike_move = flattening.largest_move;
  }

  compute_topology_facts(tm, facts, CGAL::parameters::vertex_point_map(vpm).geom_traits(gt));
  facts.repairs.split_boundary_edges = internal::split_short_disk_boundaries(tm, vpm, gt, facts);
  if(facts.repairs.split_boundary_edges > 0)
    compute_topology_facts(tm, facts, CGAL::parameters::vertex_point_map(vpm).geom_traits(gt));
  return result;
}

/// Reads `file_name` (OFF, OBJ, PLY or STL), checks and repairs it, and builds `tm`.
/// `result.problem.kind` is UNREADABLE when the file cannot be parsed, REFUSED when it cannot be repaired.
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Mesh_check_result read_and_check_mesh(const std::string& file_name, TriangleMesh& tm,
                                      const NamedParameters& np = parameters::default_values())
{
  Polygon_soup soup;
  Mesh_check_result result;
  if(!IO::read_polygon_soup(file_name, soup, result.problem))
  {
    result.facts.file_name = file_name;
    result.facts.format = soup.format;
    clear(tm);
    return result;
  }
  return check_and_repair_polygon_soup(std::move(soup), tm, np);
}

/// Checks and repairs a mesh the user already has (any `FaceListGraph`), writing the repaired
/// triangle mesh to `out`.
template <typename PolygonMesh, typename TriangleMesh,
          typename NamedParameters1 = parameters::Default_named_parameters,
          typename NamedParameters2 = parameters::Default_named_parameters>
Mesh_check_result check_and_repair_mesh(const PolygonMesh& in, TriangleMesh& out,
                                        const NamedParameters1& np_in = parameters::default_values(),
                                        const NamedParameters2& np_out = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename GetVertexPointMap<PolygonMesh, NamedParameters1>::const_type VPM;
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::face_descriptor face_descriptor;
  VPM vpm = choose_parameter(get_parameter(np_in, CGAL::internal_np::vertex_point), get_const_property_map(vertex_point, in));

  Polygon_soup soup;
  soup.format = "in-memory mesh";
  auto index = get(CGAL::dynamic_vertex_property_t<std::size_t>(), in);
  for(vertex_descriptor v : vertices(in))
  {
    put(index, v, soup.points.size());
    const auto& p = get(vpm, v);
    soup.points.push_back({{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}});
  }
  for(face_descriptor f : faces(in))
  {
    std::vector<std::size_t> poly;
    for(vertex_descriptor v : vertices_around_face(halfedge(f, in), in))
      poly.push_back(get(index, v));
    soup.polygons.push_back(std::move(poly));
  }
  return check_and_repair_polygon_soup(std::move(soup), out, np_out);
}

} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_MESH_CHECKS_H
