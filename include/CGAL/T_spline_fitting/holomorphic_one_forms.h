// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Stage 3a of the pipeline on closed surfaces of genus g >= 1: a basis of the holomorphic 1-forms
// (tree-cotree homology basis, integer cocycles, harmonic projection with one factorization,
// conjugates through the wedge matrix) and the period matrix.

#ifndef CGAL_T_SPLINE_FITTING_HOLOMORPHIC_ONE_FORMS_H
#define CGAL_T_SPLINE_FITTING_HOLOMORPHIC_ONE_FORMS_H

#include <CGAL/T_spline_fitting/Conformal_status.h>
#include <CGAL/T_spline_fitting/named_parameters.h>
#include <CGAL/T_spline_fitting/internal/Indexed_triangle_mesh.h>
#include <CGAL/T_spline_fitting/internal/closed_cocycles.h>
#include <CGAL/T_spline_fitting/internal/cotangent_weights.h>
#include <CGAL/T_spline_fitting/internal/harmonic_projection.h>
#include <CGAL/T_spline_fitting/internal/intrinsic_delaunay.h>
#include <CGAL/T_spline_fitting/internal/sparse_laplacian_solver.h>
#include <CGAL/T_spline_fitting/internal/tree_cotree.h>
#include <CGAL/T_spline_fitting/internal/wedge_product.h>

#include <CGAL/Real_timer.h>
#include <CGAL/Surface_mesh/Surface_mesh_fwd.h>
#include <CGAL/boost/graph/helpers.h>

#include <Eigen/Dense>

#include <cmath>
#include <complex>
#include <iostream>
#include <string>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {

/// \ingroup PkgTSplineFittingClasses
/// A basis of the harmonic and holomorphic 1-forms of a closed triangle mesh, with the facts that
/// certify it. Cochains are stored per edge index of `mesh` (for the input mesh: the order of
/// `indexing.edges`, on the orientation of `halfedge(e)`); potentials per vertex index (the order
/// of `indexing.vertices`). With `intrinsic` set, `mesh` is the intrinsic Delaunay triangulation of
/// the input (same vertices, other edges and faces) and `holomorphic_on_input()` gives the forms on
/// the input edges.
template <typename TriangleMesh>
struct Holomorphic_basis
{
  typedef typename boost::graph_traits<TriangleMesh>::edge_descriptor edge_descriptor;

  Conformal_status status;
  std::size_t genus = 0;

  // --- the basis --------------------------------------------------------------------------
  std::vector<internal::Integer_cochain> cocycles;   ///< theta_i, integer, exactly closed
  std::vector<std::vector<double> > potentials;      ///< phi_i, with h_i = theta_i + d phi_i
  std::vector<std::vector<double> > harmonic;        ///< h_i per edge
  Eigen::MatrixXd wedge;          ///< W_ij = integral of h_i ^ h_j (integer, unimodular)
  Eigen::MatrixXd inner_product;  ///< G_ij = <h_i, h_j> (SPD)
  Eigen::MatrixXd conjugate;      ///< C = W^-1 G: *h_i = sum_j C_ji h_j
  Eigen::MatrixXd conjugate_L2;   ///< C' = -G^-1 W, the L2-best conjugate (quality control)
  Eigen::MatrixXcd period_matrix; ///< P_ji = integral over loop j of omega_i = h_i + i *h_i

  // --- certificates -----------------------------------------------------------------------
  std::size_t leftover_edges = 0;          ///< |L| of the tree-cotree decomposition (2g)
  std::vector<edge_descriptor> generator_edges;
  long cocycle_face_defect = 0;            ///< max |d1 theta_i| (0: exactly closed)
  double max_wedge_rounding_error = 0;     ///< max |W - round(W)|
  long wedge_determinant = 0;              ///< det round(W) (+-1)
  double max_coclosedness_residual = 0;    ///< max_i |d0^T M1 h_i| / |d0^T M1 theta_i|
  double conjugate_square_defect = 0;      ///< max |C^2 + I| (discretization error)
  double conjugate_discrepancy = 0;        ///< max |C - C'| (discretization error)
  std::size_t negative_cotangent_weights = 0;       ///< of `mesh` (below -1e-12)
  std::size_t input_negative_cotangent_weights = 0; ///< of the input mesh
  std::size_t obtuse_faces = 0;                     ///< of the input mesh
  bool intrinsic = false;                           ///< `mesh` is the intrinsic Delaunay triangulation
  std::vector<internal::Intrinsic_flip> intrinsic_flips; ///< input -> `mesh`

  // --- timings (seconds) ------------------------------------------------------------------
  double tree_cotree_seconds = 0, factorization_seconds = 0, solve_seconds = 0, conjugate_seconds = 0;

  // --- the mesh the basis lives on ----------------------------------------------------------
  internal::Indexed_triangle_mesh mesh;
  internal::Mesh_indexing<TriangleMesh> indexing;
  internal::Tree_cotree tree_cotree;
  std::vector<double> cotangent_weights;

  /// omega_i on edge index e: h_i + i sum_j C_ji h_j.
  std::complex<double> holomorphic(std::size_t i, std::size_t e) const
  {
    double im = 0;
    for(std::size_t j = 0; j < harmonic.size(); ++j)
      im += conjugate(j, i) * harmonic[j][e];
    return std::complex<double>(harmonic[i][e], im);
  }

  /// omega_i on every edge of the input mesh (order of `indexing.edges`, on `halfedge(e)`).
  std::vector<std::complex<double> > holomorphic_on_input(std::size_t i) const
  {
    std::vector<std::complex<double> > w(mesh.ne);
    for(std::size_t e = 0; e < mesh.ne; ++e)
      w[e] = holomorphic(i, e);
    internal::undo_intrinsic_flips(intrinsic_flips, w);
    return w;
  }
};

namespace internal {

template <typename TriangleMesh, typename Solver>
void compute_holomorphic_basis_on_indexed_mesh(Holomorphic_basis<TriangleMesh>& b, const Solver& solver)
{
  const Indexed_triangle_mesh& m = b.mesh;
  CGAL::Real_timer timer;
  timer.start();
  b.tree_cotree = compute_tree_cotree(m);
  if(!b.tree_cotree.connected)
  {
    b.status = Conformal_status::failure(Conformal_status::WRONG_TOPOLOGY,
      "the mesh has several connected components; process them one at a time");
    return;
  }
  b.leftover_edges = b.tree_cotree.leftover.size();
  if(b.leftover_edges != 2 * b.genus)
  {
    b.status = Conformal_status::failure(Conformal_status::INCONSISTENT,
      "the tree-cotree decomposition left " + std::to_string(b.leftover_edges) + " edges instead of 2g = " +
      std::to_string(2 * b.genus));
    return;
  }
  if(!b.intrinsic)
    for(std::size_t e : b.tree_cotree.leftover)
      b.generator_edges.push_back(b.indexing.edges[e]);
  b.cocycles = compute_closed_cocycles(m, b.tree_cotree);
  for(const Integer_cochain& theta : b.cocycles)
    b.cocycle_face_defect = std::max(b.cocycle_face_defect, long(max_face_defect(m, theta)));
  b.tree_cotree_seconds = timer.time();

  Harmonic_projection hp = project_to_harmonic(m, b.cotangent_weights, b.cocycles, solver, b.tree_cotree.root_vertex);
  b.factorization_seconds = hp.factorization_seconds;
  b.solve_seconds = hp.solve_seconds;
  if(!hp.ok)
  {
    b.status = Conformal_status::failure(Conformal_status::SOLVER_FAILED,
      "the factorization of the cotangent Laplacian failed (" + std::to_string(m.nv) + " vertices)");
    return;
  }
  b.potentials = std::move(hp.potential);
  for(double r : hp.relative_residual)
    b.max_coclosedness_residual = std::max(b.max_coclosedness_residual, r);

  timer.reset();
  const std::size_t n = 2 * b.genus;
  b.harmonic.assign(n, std::vector<double>(m.ne));
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t e = 0; e < m.ne; ++e)
      b.harmonic[i][e] = b.cocycles[i][e] + b.potentials[i][m.edge_vertex[e][1]] - b.potentials[i][m.edge_vertex[e][0]];

  b.wedge = wedge_matrix(m, b.harmonic);
  b.inner_product = inner_product_matrix(m, b.cotangent_weights, b.harmonic);
  Eigen::MatrixXd rounded = b.wedge.array().round().matrix();
  b.max_wedge_rounding_error = (b.wedge - rounded).cwiseAbs().maxCoeff();
  b.wedge_determinant = std::lround(rounded.determinant());
  if(std::abs(b.wedge_determinant) != 1)
  {
    b.status = Conformal_status::failure(Conformal_status::INCONSISTENT,
      "the wedge matrix of the cohomology basis is not unimodular (det = " + std::to_string(b.wedge_determinant) + ")");
    return;
  }
  // W is exactly the intersection form, so its rounded value is used: C = W^-1 G, C' = -G^-1 W
  b.conjugate = rounded.fullPivLu().solve(b.inner_product);
  b.conjugate_L2 = -b.inner_product.ldlt().solve(rounded);
  b.conjugate_square_defect = (b.conjugate * b.conjugate + Eigen::MatrixXd::Identity(n, n)).cwiseAbs().maxCoeff();
  b.conjugate_discrepancy = (b.conjugate - b.conjugate_L2).cwiseAbs().maxCoeff();

  // periods measured along the loops (not taken from the formula I + iC)
  b.period_matrix = Eigen::MatrixXcd::Zero(n, n);
  for(std::size_t j = 0; j < n; ++j)
    for(const Oriented_edge& oe : b.tree_cotree.loops[j])
      for(std::size_t i = 0; i < n; ++i)
        b.period_matrix(j, i) += double(oe.second) * b.holomorphic(i, oe.first);
  b.conjugate_seconds = timer.time();
}

} // namespace internal

/// \ingroup PkgTSplineFittingFunctions
/// Computes a basis h_1..h_2g of the harmonic 1-forms of a closed, connected triangle mesh of
/// genus g >= 1 and the holomorphic basis omega_i = h_i + i *h_i.
///
/// Method: shortest-path tree-cotree decomposition; integer closed cocycles by peeling the dual
/// tree; harmonic projection with one factorization of the cotangent Laplacian and 2g right-hand
/// sides; conjugates from the wedge matrix, C = W^-1 G. On failure `status` says why and the
/// remaining fields are partial.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `EdgeListGraph` (triangles only)
/// \tparam NamedParameters a sequence of named parameters
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{an instance of a geometric traits class (squared distance of points)}
///     \cgalParamDefault{a \cgal Kernel deduced from the point type}
///   \cgalParamNEnd
///   \cgalParamNBegin{sparse_linear_solver}
///     \cgalParamDescription{a model of `SparseLinearAlgebraWithFactorTraits_d` for the SPD Laplacian}
///     \cgalParamDefault{`CGAL::Eigen_solver_traits` over `Eigen::CholmodDecomposition` when
///                       `CGAL_T_SPLINE_FITTING_USE_CHOLMOD` is defined, over `Eigen::SimplicialLDLT` otherwise}
///   \cgalParamNEnd
///   \cgalParamNBegin{intrinsic_delaunay}
///     \cgalParamDescription{compute the basis on the intrinsic Delaunay triangulation of the input
///       (non-negative cotangent weights); everything measured on the basis afterwards (zeros,
///       charts, cylinders) then lives on that triangulation, never on the input's links}
///     \cgalParamDefault{`false` (design_notes_conformal.md: the chosen form is the same on every
///       development mesh, and the later stages trace on the input mesh)}
///   \cgalParamNEnd
///   \cgalParamNBegin{verbose}
///     \cgalParamDescription{print the stage timings and certificates to `std::cerr`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Holomorphic_basis<TriangleMesh> compute_holomorphic_basis(const TriangleMesh& tm,
                                                          const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type GT;
  typedef typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type VPM;
  typedef typename GetSolver<NamedParameters, internal::Default_sparse_solver>::type Solver;
  GT gt = choose_parameter<GT>(get_parameter(np, CGAL::internal_np::geom_traits));
  VPM vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_const_property_map(vertex_point, tm));
  Solver solver = choose_parameter<Solver>(get_parameter(np, CGAL::internal_np::sparse_linear_solver));
  const bool verbose = choose_parameter(get_parameter(np, CGAL::internal_np::verbose), false);
  const bool intrinsic = choose_parameter(get_parameter(np, internal_np::intrinsic_delaunay), false);

  Holomorphic_basis<TriangleMesh> b;
  const std::string problem = internal::build_indexed_triangle_mesh(tm, vpm, gt, b.mesh, b.indexing);
  if(!problem.empty())
  {
    b.status = Conformal_status::failure(Conformal_status::NOT_A_TRIANGLE_MESH, problem);
    return b;
  }
  internal::Indexed_triangle_mesh& m = b.mesh;
  for(std::size_t e = 0; e < m.ne; ++e)
    if(m.is_border_edge(e))
    {
      b.status = Conformal_status::failure(Conformal_status::WRONG_TOPOLOGY,
        "the mesh has a boundary: holomorphic 1-forms are computed on closed surfaces "
        "(use disk_rectangle_map or cylinder_map for disks and annuli)");
      return b;
    }
  const long chi = long(m.nv) - long(m.ne) + long(m.nf);
  if(chi > 0 || chi % 2 != 0)
  {
    b.status = Conformal_status::failure(Conformal_status::WRONG_TOPOLOGY,
      "Euler characteristic " + std::to_string(chi) + ": a closed connected surface of genus >= 1 is required "
      "(genus 0 has no holomorphic 1-form; several components must be processed one at a time)");
    return b;
  }
  b.genus = std::size_t((2 - chi) / 2);

  internal::Cotangent_weights cw = internal::compute_cotangent_weights(m);
  if(cw.degenerate_face != internal::no_index)
  {
    b.status = Conformal_status::failure(Conformal_status::DEGENERATE_FACE,
      "face " + std::to_string(cw.degenerate_face) + " has zero area; remove degenerate faces first");
    return b;
  }
  b.input_negative_cotangent_weights = b.negative_cotangent_weights = cw.negative_weights;
  b.obtuse_faces = cw.obtuse_faces;
  if(intrinsic)
  {
    std::vector<internal::Integer_cochain> none;
    b.intrinsic_flips = internal::make_intrinsic_delaunay(m, none).log;
    b.intrinsic = true;
    cw = internal::compute_cotangent_weights(m);
    b.negative_cotangent_weights = cw.negative_weights;
  }
  b.cotangent_weights = std::move(cw.weight);

  internal::compute_holomorphic_basis_on_indexed_mesh(b, solver);

  if(verbose)
    std::cerr << "holomorphic basis: genus " << b.genus << ", |L| = " << b.leftover_edges
              << ", det W = " << b.wedge_determinant << ", max|W - round W| = " << b.max_wedge_rounding_error
              << ", co-closedness " << b.max_coclosedness_residual << ", |C^2+I| = " << b.conjugate_square_defect
              << ", negative weights " << b.input_negative_cotangent_weights
              << (b.intrinsic ? " (" + std::to_string(b.intrinsic_flips.size()) + " intrinsic flips, " +
                                  std::to_string(b.negative_cotangent_weights) + " left)" : std::string())
              << "; tree-cotree " << b.tree_cotree_seconds
              << " s, factorization " << b.factorization_seconds << " s, solves " << b.solve_seconds
              << " s, conjugates " << b.conjugate_seconds << " s" << (b.status.is_ok() ? "" : "; ")
              << b.status.message << std::endl;
  return b;
}

/// \ingroup PkgTSplineFittingFunctions
/// Stores the holomorphic basis as edge property maps "e:omega_0", "e:omega_1", ... of value
/// `std::complex<double>` on `sm`: the value is omega_i on `sm.halfedge(e, 0)` (which is
/// `halfedge(e, sm)` for the `e` of `edges(sm)`); the opposite halfedge reads minus it. `b` must
/// have been computed on `sm`.
template <typename Point>
void store_holomorphic_basis(CGAL::Surface_mesh<Point>& sm, const Holomorphic_basis<CGAL::Surface_mesh<Point> >& b)
{
  typedef typename CGAL::Surface_mesh<Point>::Edge_index Edge_index;
  for(std::size_t i = 0; i < b.harmonic.size(); ++i)
  {
    const std::string name = "e:omega_" + std::to_string(i);
    auto pm = sm.template add_property_map<Edge_index, std::complex<double> >(name, std::complex<double>(0, 0)).first;
    const std::vector<std::complex<double> > w = b.holomorphic_on_input(i);
    for(std::size_t e = 0; e < b.indexing.edges.size(); ++e)
      pm[b.indexing.edges[e]] = w[e];
  }
}

} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_HOLOMORPHIC_ONE_FORMS_H
