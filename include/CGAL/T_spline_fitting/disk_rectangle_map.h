// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Conformal map of a topological disk onto a rectangle with four boundary corners (algorithms.md
// 6.2): u harmonic, 0 on side A and 1 on side C, Neumann on B and D; v likewise across B and D.
// The image is u + i M v on [0,1] x [0,M], M = the Dirichlet energy of u (the modulus); the
// Dirichlet energy of v is 1/M in the continuum, so |M M~ - 1| is the map's accuracy estimate.

#ifndef CGAL_T_SPLINE_FITTING_DISK_RECTANGLE_MAP_H
#define CGAL_T_SPLINE_FITTING_DISK_RECTANGLE_MAP_H

#include <CGAL/T_spline_fitting/Conformal_status.h>
#include <CGAL/T_spline_fitting/named_parameters.h>
#include <CGAL/T_spline_fitting/internal/disk_like_mesh.h>
#include <CGAL/T_spline_fitting/internal/monotone_side.h>
#include <CGAL/T_spline_fitting/internal/rectangle_corners.h>
#include <CGAL/T_spline_fitting/internal/sparse_laplacian_solver.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Real_timer.h>

#include <algorithm>
#include <array>
#include <complex>
#include <iostream>
#include <string>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {

/// \ingroup PkgTSplineFittingClasses
/// How the corners of a rectangle map were chosen.
enum class Corner_rule
{
  GEOMETRIC,  ///< four corners of the boundary (smoothed turning angle above pi/3)
  COMPLETED,  ///< one to three geometric corners, the others in the middle of the longest gaps
  ARC_LENGTH, ///< a smooth boundary: equal arc length from its most turning point
  USER        ///< given with the `rectangle_corners` named parameter
};

/// \ingroup PkgTSplineFittingClasses
template <typename TriangleMesh>
struct Disk_rectangle_map
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::edge_descriptor edge_descriptor;

  Conformal_status status;
  std::array<vertex_descriptor, 4> corners; ///< ccw; side A runs from corners[0] to corners[1] (u = 0)
  Corner_rule corner_rule = Corner_rule::ARC_LENGTH;
  double modulus = 0;            ///< M: the image is [0,1] x [0,M]
  double reciprocal_modulus = 0; ///< M~, the modulus across the other pair of sides
  double reciprocal_error = 0;   ///< |M M~ - 1|
  std::vector<std::complex<double> > uv; ///< per input vertex (order of `indexing.vertices`): u + i M v
  std::size_t ear_triangles = 0;                    ///< input faces with 3 boundary vertices
  std::vector<edge_descriptor> split_edges;         ///< their chords (interior edges between boundary vertices), split at the midpoint
  std::vector<std::complex<double> > midpoint_uv;   ///< image of the midpoint of each split edge
  std::size_t flipped_faces = 0;                    ///< image triangles not positively oriented (exact test)
  std::size_t flipped_faces_off_boundary = 0;       ///< of those, faces without a boundary vertex
  std::size_t negative_cotangent_weights = 0;
  std::size_t clamped_vertices = 0; ///< vertices whose image overshot the rectangle, put back on its sides
  std::size_t reordered_side_vertices = 0; ///< border vertices moved along their side to put it in order
  double solve_seconds = 0;
  internal::Mesh_indexing<TriangleMesh> indexing;
};

/// \ingroup PkgTSplineFittingFunctions
/// Maps a disk conformally onto a rectangle whose corners are four boundary vertices, chosen
/// automatically (see `Corner_rule`) unless given. Ear triangles (three boundary vertices) are split
/// first, at the midpoints of their chords; the images of those midpoints are returned so that
/// every input face has a piecewise linear image.
///
/// \tparam TriangleMesh a model of `FaceListGraph` (triangles, one boundary loop, genus 0)
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDefault{a \cgal Kernel deduced from the point type}
///   \cgalParamNEnd
///   \cgalParamNBegin{sparse_linear_solver}
///     \cgalParamDescription{a model of `SparseLinearAlgebraWithFactorTraits_d` (two SPD solves)}
///     \cgalParamDefault{CHOLMOD when `CGAL_T_SPLINE_FITTING_USE_CHOLMOD` is defined, `Eigen::SimplicialLDLT` otherwise}
///   \cgalParamNEnd
///   \cgalParamNBegin{rectangle_corners}
///     \cgalParamDescription{four boundary vertices, in ccw order along the boundary}
///     \cgalParamType{`std::array<boost::graph_traits<TriangleMesh>::vertex_descriptor, 4>`}
///     \cgalParamDefault{chosen automatically}
///   \cgalParamNEnd
///   \cgalParamNBegin{verbose}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Disk_rectangle_map<TriangleMesh> disk_rectangle_map(const TriangleMesh& tm,
                                                    const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type GT;
  typedef typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type VPM;
  typedef typename GetSolver<NamedParameters, internal::Default_sparse_solver>::type Solver;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef CGAL::Exact_predicates_inexact_constructions_kernel EPICK;
  GT gt = choose_parameter<GT>(get_parameter(np, CGAL::internal_np::geom_traits));
  VPM vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_const_property_map(vertex_point, tm));
  const Solver solver = choose_parameter<Solver>(get_parameter(np, CGAL::internal_np::sparse_linear_solver));
  const bool verbose = choose_parameter(get_parameter(np, CGAL::internal_np::verbose), false);

  Disk_rectangle_map<TriangleMesh> r;
  internal::Disk_like_mesh<TriangleMesh> d = internal::make_disk_like_mesh(tm, vpm, gt, 1, "the rectangle map");
  r.indexing = d.indexing;
  if(!d.status.is_ok())
  {
    r.status = d.status;
    return r;
  }
  const internal::Indexed_triangle_mesh& m = d.mesh;
  const internal::Boundary_loop& loop = d.loops.front();
  const std::size_t n = loop.vertices.size();
  if(n < 4)
  {
    r.status = Conformal_status::failure(Conformal_status::WRONG_TOPOLOGY, "the boundary has fewer than 4 vertices");
    return r;
  }
  r.negative_cotangent_weights = d.weights.negative_weights;

  std::array<std::size_t, 4> p; // corner positions in the loop, increasing
  if(is_default_parameter<NamedParameters, internal_np::rectangle_corners_t>::value)
  {
    const internal::Chosen_corners c = internal::choose_rectangle_corners(m, loop);
    p = c.position;
    r.corner_rule = c.rule == internal::Chosen_corners::GEOMETRIC ? Corner_rule::GEOMETRIC
                    : c.rule == internal::Chosen_corners::COMPLETED ? Corner_rule::COMPLETED : Corner_rule::ARC_LENGTH;
  }
  else
  {
    const std::array<vertex_descriptor, 4> given =
      choose_parameter<std::array<vertex_descriptor, 4> >(get_parameter(np, internal_np::rectangle_corners));
    std::vector<std::size_t> where(m.nv, internal::no_index);
    for(std::size_t i = 0; i < n; ++i) where[loop.vertices[i]] = i;
    for(int k = 0; k < 4; ++k)
    {
      std::size_t v = internal::no_index;
      for(std::size_t i = 0; i < d.input_vertices; ++i)
        if(d.indexing.vertices[i] == given[k]) v = i;
      if(v == internal::no_index || where[v] == internal::no_index)
      {
        r.status = Conformal_status::failure(Conformal_status::WRONG_TOPOLOGY, "a given corner is not a boundary vertex");
        return r;
      }
      p[k] = where[v];
    }
    // keep their cyclic order, starting from the first given corner
    for(int k = 1; k < 4; ++k)
      if((p[k] + n - p[0]) % n <= (p[k - 1] + n - p[0]) % n)
      {
        r.status = Conformal_status::failure(Conformal_status::WRONG_TOPOLOGY,
          "the given corners are not distinct and in ccw order along the boundary");
        return r;
      }
    r.corner_rule = Corner_rule::USER;
  }
  for(int k = 0; k < 4; ++k)
    r.corners[k] = d.indexing.vertices[loop.vertices[p[k]]];

  // side k runs from corner k to corner k+1, both included
  std::array<std::vector<std::size_t>, 4> sides;
  for(std::size_t k = 0; k < 4; ++k)
    for(std::size_t i = p[k];; i = (i + 1) % n)
    {
      sides[k].push_back(loop.vertices[i]);
      if(i == p[(k + 1) % 4]) break;
    }
  CGAL::Real_timer timer;
  timer.start();
  std::vector<double> u(m.nv, 0.0), v(m.nv, 0.0);
  std::vector<bool> fixed_u(m.nv, false), fixed_v(m.nv, false);
  for(std::size_t x : sides[0]) { fixed_u[x] = true; u[x] = 0; }
  for(std::size_t x : sides[2]) { fixed_u[x] = true; u[x] = 1; }
  for(std::size_t x : sides[1]) { fixed_v[x] = true; v[x] = 0; }
  for(std::size_t x : sides[3]) { fixed_v[x] = true; v[x] = 1; }
  if(!internal::solve_dirichlet(m, d.weights.weight, fixed_u, u, solver) ||
     !internal::solve_dirichlet(m, d.weights.weight, fixed_v, v, solver))
  {
    r.status = Conformal_status::failure(Conformal_status::SOLVER_FAILED, "the Dirichlet-Neumann solve failed");
    return r;
  }
  r.solve_seconds = timer.time();
  r.modulus = internal::dirichlet_energy(m, d.weights.weight, u);
  r.reciprocal_modulus = internal::dirichlet_energy(m, d.weights.weight, v);
  r.reciprocal_error = std::abs(r.modulus * r.reciprocal_modulus - 1);
  // A negative cotangent weight on a boundary edge (an obtuse angle across it; no intrinsic flip
  // removes it) voids the maximum principle there, and a free boundary vertex may overshoot its
  // side. It is put back on the side, so that every vertex has a chart point in the rectangle; the
  // triangles this folds are counted with the other folded ones.
  for(std::size_t x = 0; x < m.nv; ++x)
    if(!(u[x] >= 0 && u[x] <= 1 && v[x] >= 0 && v[x] <= 1))
    {
      u[x] = std::min(1., std::max(0., u[x]));
      v[x] = std::min(1., std::max(0., v[x]));
      ++r.clamped_vertices;
    }
  // Along each side the free coordinate (v on sides A and C, u on B and D) is put in order
  // (internal/monotone_side.h).
  for(int k = 0; k < 4; ++k)
  {
    std::vector<double>& free = k % 2 == 0 ? v : u;
    const std::vector<std::size_t>& side = sides[std::size_t(k)];
    std::vector<double> t;
    for(std::size_t x : side)
      t.push_back(free[x]);
    r.reordered_side_vertices += internal::make_side_monotone(t);
    for(std::size_t i = 0; i < side.size(); ++i)
      free[side[i]] = t[i];
  }

  std::vector<std::complex<double> > image(m.nv);
  for(std::size_t x = 0; x < m.nv; ++x)
    image[x] = std::complex<double>(u[x], r.modulus * v[x]);
  for(std::size_t f = 0; f < m.nf; ++f)
  {
    const std::complex<double>& a = image[m.face_vertex[f][0]];
    const std::complex<double>& b = image[m.face_vertex[f][1]];
    const std::complex<double>& c = image[m.face_vertex[f][2]];
    if(CGAL::orientation(EPICK::Point_2(a.real(), a.imag()), EPICK::Point_2(b.real(), b.imag()),
                         EPICK::Point_2(c.real(), c.imag())) != CGAL::LEFT_TURN)
    {
      ++r.flipped_faces;
      const std::array<std::size_t, 3>& t = m.face_vertex[f];
      if(!m.on_border[t[0]] && !m.on_border[t[1]] && !m.on_border[t[2]])
        ++r.flipped_faces_off_boundary;
    }
  }
  r.uv.assign(image.begin(), image.begin() + long(d.input_vertices));
  r.ear_triangles = d.ear_faces;
  for(std::size_t i = 0; i < d.split_edges.size(); ++i)
  {
    r.split_edges.push_back(d.indexing.edges[d.split_edges[i]]);
    r.midpoint_uv.push_back(image[d.input_vertices + i]);
  }
  if(verbose)
    std::cerr << "disk rectangle map: modulus " << r.modulus << ", |M M~ - 1| = " << r.reciprocal_error << ", "
              << r.ear_triangles << " ears split, " << r.flipped_faces << " folded triangles, solves "
              << r.solve_seconds << " s" << std::endl;
  return r;
}

} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_DISK_RECTANGLE_MAP_H
