// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Conformal map of an annulus onto a flat cylinder (algorithms.md 6.3): the harmonic height y,
// 0 on one boundary and 1 on the other, and its conjugate x with period the flux P of y, obtained
// as the harmonic (Neumann) 1-form with that period. The cylinder has height 1 and circumference
// P; the Dirichlet energy of x / P is 1/P in the continuum, so |P E - 1| is the accuracy estimate.

#ifndef CGAL_T_SPLINE_FITTING_CYLINDER_MAP_H
#define CGAL_T_SPLINE_FITTING_CYLINDER_MAP_H

#include <CGAL/T_spline_fitting/Conformal_status.h>
#include <CGAL/T_spline_fitting/Flat_chart.h>
#include <CGAL/T_spline_fitting/named_parameters.h>
#include <CGAL/T_spline_fitting/internal/annulus_cut.h>
#include <CGAL/T_spline_fitting/internal/cut_disk.h>
#include <CGAL/T_spline_fitting/internal/disk_like_mesh.h>
#include <CGAL/T_spline_fitting/internal/harmonic_projection.h>
#include <CGAL/T_spline_fitting/internal/sparse_laplacian_solver.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Real_timer.h>

#include <complex>
#include <iostream>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {

/// \ingroup PkgTSplineFittingClasses
template <typename TriangleMesh>
struct Cylinder_map
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::edge_descriptor edge_descriptor;

  Conformal_status status;
  double circumference = 0;   ///< P, the flux of the height function
  double height = 1;          ///< the height function runs from 0 to 1
  double reciprocal_error = 0;///< |P E(x / P) - 1|
  vertex_descriptor bottom;   ///< a vertex of the boundary at height 0 (the shorter loop)
  std::vector<double> height_function;  ///< y per input vertex
  /// z = x + i y per corner of every face of the working mesh (the input with its ear chords
  /// split), cut along `cut_path`; x jumps by P across it.
  Flat_chart chart;
  std::vector<std::array<std::size_t, 3> > chart_faces; ///< vertex triples of the working mesh (midpoints after the input vertices)
  std::vector<vertex_descriptor> cut_path;              ///< from the bottom boundary to the top one
  std::vector<edge_descriptor> split_edges;             ///< input edges whose midpoint is a working-mesh vertex
  std::size_t negative_cotangent_weights = 0;
  double solve_seconds = 0;
  internal::Mesh_indexing<TriangleMesh> indexing;

  double modulus() const { return circumference > 0 ? height / circumference : 0.0; }
};

/// \ingroup PkgTSplineFittingFunctions
/// Maps an annulus (genus 0, two boundary loops) conformally onto a cylinder of height 1.
///
/// \tparam TriangleMesh a model of `FaceListGraph` (triangles)
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDefault{a \cgal Kernel deduced from the point type}
///   \cgalParamNEnd
///   \cgalParamNBegin{sparse_linear_solver}
///     \cgalParamDescription{a model of `SparseLinearAlgebraWithFactorTraits_d` (SPD solves)}
///     \cgalParamDefault{CHOLMOD when `CGAL_T_SPLINE_FITTING_USE_CHOLMOD` is defined, `Eigen::SimplicialLDLT` otherwise}
///   \cgalParamNEnd
///   \cgalParamNBegin{verbose}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Cylinder_map<TriangleMesh> cylinder_map(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type GT;
  typedef typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type VPM;
  typedef typename GetSolver<NamedParameters, internal::Default_sparse_solver>::type Solver;
  typedef CGAL::Exact_predicates_inexact_constructions_kernel EPICK;
  GT gt = choose_parameter<GT>(get_parameter(np, CGAL::internal_np::geom_traits));
  VPM vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_const_property_map(vertex_point, tm));
  const Solver solver = choose_parameter<Solver>(get_parameter(np, CGAL::internal_np::sparse_linear_solver));
  const bool verbose = choose_parameter(get_parameter(np, CGAL::internal_np::verbose), false);

  Cylinder_map<TriangleMesh> r;
  internal::Disk_like_mesh<TriangleMesh> d = internal::make_disk_like_mesh(tm, vpm, gt, 2, "the cylinder map");
  r.indexing = d.indexing;
  if(!d.status.is_ok())
  {
    r.status = d.status;
    return r;
  }
  const internal::Indexed_triangle_mesh& m = d.mesh;
  const std::vector<double>& w = d.weights.weight;
  r.negative_cotangent_weights = d.weights.negative_weights;
  const int bottom_loop = d.loops[0].length <= d.loops[1].length ? 0 : 1;
  r.bottom = d.indexing.vertices[d.loops[bottom_loop].vertices.front()];

  CGAL::Real_timer timer;
  timer.start();
  // height: 0 on the bottom loop, 1 on the top loop
  std::vector<int> loop_of(m.nv, -1);
  std::vector<double> y(m.nv, 0.0);
  std::vector<bool> fixed(m.nv, false);
  for(int l = 0; l < 2; ++l)
    for(std::size_t v : d.loops[l].vertices)
    {
      loop_of[v] = l == bottom_loop ? 0 : 1;
      fixed[v] = true;
      y[v] = l == bottom_loop ? 0.0 : 1.0;
    }
  if(!internal::solve_dirichlet(m, w, fixed, y, solver))
  {
    r.status = Conformal_status::failure(Conformal_status::SOLVER_FAILED, "the Dirichlet solve failed");
    return r;
  }
  r.circumference = internal::dirichlet_energy(m, w, y);

  // conjugate: the harmonic Neumann 1-form with period 1 around the annulus, times P
  const internal::Annulus_cut cut = internal::cut_annulus(m, loop_of);
  if(cut.path.empty() || internal::max_face_defect(m, cut.cocycle) != 0)
  {
    r.status = Conformal_status::failure(Conformal_status::INCONSISTENT, "no valid cut path between the two boundary loops");
    return r;
  }
  const internal::Harmonic_projection hp =
    internal::project_to_harmonic(m, w, std::vector<internal::Integer_cochain>(1, cut.cocycle), solver, cut.path.front());
  if(!hp.ok)
  {
    r.status = Conformal_status::failure(Conformal_status::SOLVER_FAILED, "the Neumann solve failed");
    return r;
  }
  r.solve_seconds = timer.time();
  const std::vector<double>& psi = hp.potential.front();
  double energy = 0;
  for(std::size_t e = 0; e < m.ne; ++e)
  {
    const double h = double(cut.cocycle[e]) + psi[m.edge_vertex[e][1]] - psi[m.edge_vertex[e][0]];
    energy += w[e] * h * h;
  }
  r.reciprocal_error = std::abs(r.circumference * energy - 1);

  // chart on the annulus cut along the path
  const internal::Cut_disk disk = internal::develop_on_cut_disk(m, cut.is_cut, std::vector<internal::Integer_cochain>(1, cut.cocycle));
  r.chart.z.resize(m.nf);
  r.chart.y_lift.assign(m.nf, {{0, 0, 0}});
  r.chart.flipped.assign(m.nf, false);
  double signed_area = 0;
  for(std::size_t f = 0; f < m.nf; ++f)
  {
    for(int c = 0; c < 3; ++c)
    {
      const std::size_t v = m.face_vertex[f][c];
      r.chart.z[f][c] = std::complex<double>(r.circumference * (psi[v] + disk.corner_offset(f, c, 0)), y[v]);
    }
    signed_area += r.chart.area(f);
  }
  const double orientation = signed_area < 0 ? -1.0 : 1.0; // reverse x if the cut's side convention mirrored it
  for(std::size_t f = 0; f < m.nf; ++f)
  {
    for(int c = 0; c < 3; ++c)
      r.chart.z[f][c] = std::complex<double>(orientation * r.chart.z[f][c].real(), r.chart.z[f][c].imag());
    const std::array<std::complex<double>, 3>& z = r.chart.z[f];
    if(CGAL::orientation(EPICK::Point_2(z[0].real(), z[0].imag()), EPICK::Point_2(z[1].real(), z[1].imag()),
                         EPICK::Point_2(z[2].real(), z[2].imag())) != CGAL::LEFT_TURN)
    {
      r.chart.flipped[f] = true;
      ++r.chart.flipped_faces;
    }
  }
  for(std::size_t e = 0; e < m.ne; ++e)
    if(cut.is_cut[e])
    {
      r.chart.cut_edges.push_back(e);
      r.chart.cut_translations.push_back(std::complex<double>(orientation * r.circumference * disk.translation(m, e)[0], 0));
    }
  r.chart_faces = m.face_vertex;
  for(std::size_t v : cut.path)
    r.cut_path.push_back(d.indexing.vertices[v]);
  r.height_function.assign(y.begin(), y.begin() + long(d.input_vertices));
  for(std::size_t e : d.split_edges)
    r.split_edges.push_back(d.indexing.edges[e]);
  if(verbose)
    std::cerr << "cylinder map: circumference " << r.circumference << " (height 1), |P E - 1| = " << r.reciprocal_error
              << ", " << r.chart.flipped_faces << " folded triangles, solves " << r.solve_seconds << " s" << std::endl;
  return r;
}

} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_CYLINDER_MAP_H
