// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Stage 2 of the pipeline: Garland-Heckbert thinning of a large mesh for the parameterization,
// keeping a correspondence back to the input. The conformal structure and the layout are computed
// on the thinned mesh; the fit and the error measurement always use the full input, whose
// vertices are located on the thinned mesh through this correspondence.

#ifndef CGAL_T_SPLINE_FITTING_THIN_MESH_H
#define CGAL_T_SPLINE_FITTING_THIN_MESH_H

#include <CGAL/T_spline_fitting/Mesh_correspondence.h>
#include <CGAL/T_spline_fitting/named_parameters.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Edge_collapse_visitor_base.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Bounded_normal_change_filter.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_plane_policies.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <array>
#include <cstddef>
#include <limits>
#include <set>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {

/// Meshes with more vertices than this are thinned for the parameterization by default.
constexpr std::size_t default_thinning_threshold = 60000;
/// Vertex count the thinning aims at.
constexpr std::size_t default_thinning_target = 30000;

/// Where every input vertex lies on the thinned mesh: `location` is the closest point of the
/// thinned mesh near the vertex's surviving vertex.
template <typename Point>
struct Thinning_correspondence : Mesh_correspondence<Point>
{
  typedef CGAL::Surface_mesh<Point> Mesh;
  /// Per input vertex (by index): the thinned-mesh vertex its collapses ended in.
  std::vector<typename Mesh::Vertex_index> surviving_vertex;
};

namespace internal {

// Records which vertex absorbs which in every collapse (the visitor is copied: state by pointer).
template <typename Mesh>
struct Collapse_recorder : Surface_mesh_simplification::Edge_collapse_visitor_base<Mesh>
{
  typename Mesh::template Property_map<typename Mesh::Vertex_index, std::size_t>* original;
  std::vector<std::size_t>* parent;

  template <typename Profile, typename Vertex>
  void OnCollapsed(const Profile& profile, Vertex kept)
  {
    const Vertex removed = profile.v0() == kept ? profile.v1() : profile.v0();
    (*parent)[(*original)[removed]] = (*original)[kept];
  }
};

// Stops the collapses when the mesh has `target` vertices left.
struct Vertex_count_stop
{
  std::size_t target;
  template <typename FT, typename Profile>
  bool operator()(const FT&, const Profile& profile, std::size_t, std::size_t) const
  {
    return profile.surface_mesh().number_of_vertices() <= target;
  }
};

} // namespace internal

/// Thins `input` into `thinned` (Garland-Heckbert plane quadrics, with a bounded normal change
/// filter so no face flips) down to about `target_vertices` vertices, and locates every input
/// vertex on the thinned mesh. Edge collapses keep the topology (CGAL checks the link condition),
/// so genus and boundary loops are preserved.
///
/// The input must have no removed elements (`has_garbage()` false): input vertices are addressed by index.
/// \param input the mesh to thin
/// \param target_vertices the vertex count to stop at
/// \param thinned receives the thinned mesh
/// \param np optional named parameters: `geom_traits`
template <typename Point, typename NamedParameters = parameters::Default_named_parameters>
Thinning_correspondence<Point> thin_mesh(const CGAL::Surface_mesh<Point>& input, std::size_t target_vertices,
                                         CGAL::Surface_mesh<Point>& thinned,
                                         const NamedParameters& np = parameters::default_values())
{
  namespace SMS = Surface_mesh_simplification;
  typedef CGAL::Surface_mesh<Point> Mesh;
  typedef typename Mesh::Vertex_index Vertex;
  typedef typename Mesh::Face_index Face;
  typedef typename GetGeomTraits<Mesh, NamedParameters>::type GT;
  GT gt = parameters::choose_parameter<GT>(parameters::get_parameter(np, CGAL::internal_np::geom_traits));

  thinned = input;
  thinned.collect_garbage();
  auto original = thinned.template add_property_map<Vertex, std::size_t>("v:tsf_original", 0).first;
  for(Vertex v : vertices(thinned))
    original[v] = std::size_t(v);

  std::vector<std::size_t> parent(input.number_of_vertices());
  for(std::size_t i = 0; i < parent.size(); ++i)
    parent[i] = i;

  if(thinned.number_of_vertices() > target_vertices)
  {
    const internal::Vertex_count_stop stop{target_vertices};
    SMS::GarlandHeckbert_plane_policies<Mesh, GT> policies(thinned);
    internal::Collapse_recorder<Mesh> recorder;
    recorder.original = &original;
    recorder.parent = &parent;
    SMS::edge_collapse(thinned, stop,
                       CGAL::parameters::get_cost(policies.get_cost())
                         .get_placement(policies.get_placement())
                         .filter(SMS::Bounded_normal_change_filter<>())
                         .visitor(recorder)
                         .geom_traits(gt));
    thinned.collect_garbage();
  }

  // Resolve collapse chains to surviving original ids, then to thinned vertices.
  std::vector<Vertex> survivor_of_original(input.number_of_vertices(), Vertex());
  for(Vertex v : vertices(thinned))
    survivor_of_original[original[v]] = v;
  Thinning_correspondence<Point> result;
  result.surviving_vertex.resize(input.number_of_vertices());
  for(std::size_t i = 0; i < parent.size(); ++i)
  {
    std::size_t r = i;
    while(parent[r] != r)
      r = parent[r];
    parent[i] = r; // path compression keeps long chains linear
    result.surviving_vertex[i] = survivor_of_original[r];
  }
  thinned.remove_property_map(original);

  // Locate each input vertex on the faces within two rings of its survivor; if a global search
  // finds a point far closer (the neighbourhood moved more than two rings), take that instead.
  typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<GT, Primitive> > Tree;
  Tree tree(faces(thinned).first, faces(thinned).second, thinned);
  tree.accelerate_distance_queries();
  result.location.resize(input.number_of_vertices());
  std::set<Face> ring;
  for(Vertex v : vertices(input))
  {
    const Point& p = input.point(v);
    const Vertex s = result.surviving_vertex[std::size_t(v)];
    ring.clear();
    for(Face f : faces_around_target(thinned.halfedge(s), thinned))
      if(f != Mesh::null_face())
        for(Vertex w : vertices_around_face(thinned.halfedge(f), thinned))
          for(Face g : faces_around_target(thinned.halfedge(w), thinned))
            if(g != Mesh::null_face())
              ring.insert(g);
    double best = std::numeric_limits<double>::infinity();
    Face best_face;
    Point best_point = p;
    for(Face f : ring)
    {
      const auto h = thinned.halfedge(f);
      const typename GT::Triangle_3 t(thinned.point(thinned.source(h)), thinned.point(thinned.target(h)),
                                      thinned.point(thinned.target(thinned.next(h))));
      const Point q = gt.construct_projected_point_3_object()(t, p);
      const double d = CGAL::to_double(CGAL::squared_distance(p, q));
      if(d < best)
      {
        best = d;
        best_face = f;
        best_point = q;
      }
    }
    const auto global = tree.closest_point_and_primitive(p);
    if(CGAL::to_double(CGAL::squared_distance(p, global.first)) < 0.25 * best)
    {
      best_face = global.second;
      best_point = global.first;
      best = CGAL::to_double(CGAL::squared_distance(p, global.first));
    }
    result.location[std::size_t(v)] = internal::clamped_face_location(best_point, best_face, thinned, gt);
    result.max_distance = (std::max)(result.max_distance, std::sqrt(best));
  }
  return result;
}

} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_THIN_MESH_H
