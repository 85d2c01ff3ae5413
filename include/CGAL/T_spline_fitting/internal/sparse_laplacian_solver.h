// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The weighted graph Laplacian of a triangle mesh with some vertices removed (pinned or
// Dirichlet), factorized once and solved for many right-hand sides through any model of
// `SparseLinearAlgebraWithFactorTraits_d` (CGAL::Eigen_solver_traits by default).

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_SPARSE_LAPLACIAN_SOLVER_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_SPARSE_LAPLACIAN_SOLVER_H

#include <CGAL/T_spline_fitting/internal/Indexed_triangle_mesh.h>

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Eigen_sparse_matrix.h>
#include <CGAL/Eigen_vector.h>
#include <Eigen/SparseCholesky>
#ifdef CGAL_T_SPLINE_FITTING_USE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include <memory>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

/// The package's default SPD solver: CHOLMOD when it is available, Eigen's SimplicialLDLT otherwise
/// (both with a fill-reducing ordering; an LU is 100x slower here). CholmodDecomposition picks a
/// simplicial or supernodal factorization by size; the always-supernodal CholmodSupernodalLLT was
/// 1.4-3x slower on these Laplacians (design_notes_conformal.md).
#ifdef CGAL_T_SPLINE_FITTING_USE_CHOLMOD
typedef CGAL::Eigen_solver_traits<Eigen::CholmodDecomposition<CGAL::Eigen_sparse_matrix<double>::EigenType> >
  Default_sparse_solver;
#else
typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::EigenType> >
  Default_sparse_solver;
#endif

/// L restricted to the free vertices, where L = d0^T diag(w) d0. The matrix lives on the heap
/// because the solver traits keep a pointer to it.
template <typename Solver>
class Sparse_laplacian_solver
{
public:
  typedef typename Solver::Matrix Matrix;
  typedef typename Solver::Vector Vector;

  Sparse_laplacian_solver(const Solver& solver) : m_solver(solver) {}

  /// `fixed[v]` removes vertex v from the unknowns. Returns false if the factorization fails.
  bool factor(const Indexed_triangle_mesh& m, const std::vector<double>& weight, const std::vector<bool>& fixed)
  {
    m_row.assign(m.nv, no_index);
    m_n = 0;
    for(std::size_t v = 0; v < m.nv; ++v)
      if(!fixed[v])
        m_row[v] = m_n++;
    if(m_n == 0)
      return false;
    m_matrix.reset(new Matrix(static_cast<int>(m_n), static_cast<int>(m_n)));
    std::vector<double> diagonal(m_n, 0.0);
    for(std::size_t e = 0; e < m.ne; ++e)
    {
      const std::size_t a = m_row[m.edge_vertex[e][0]], b = m_row[m.edge_vertex[e][1]];
      if(a != no_index) diagonal[a] += weight[e];
      if(b != no_index) diagonal[b] += weight[e];
      if(a != no_index && b != no_index)
      {
        m_matrix->add_coef(static_cast<int>(a), static_cast<int>(b), -weight[e]);
        m_matrix->add_coef(static_cast<int>(b), static_cast<int>(a), -weight[e]);
      }
    }
    for(std::size_t i = 0; i < m_n; ++i)
      m_matrix->add_coef(static_cast<int>(i), static_cast<int>(i), diagonal[i]);
    double d = 1;
    return m_solver.factor(*m_matrix, d);
  }

  /// Solves L_ff x_f = rhs_f; `rhs` and `x` are indexed by vertex; fixed entries of x are left alone.
  bool solve(const std::vector<double>& rhs, std::vector<double>& x)
  {
    Vector b(static_cast<int>(m_n)), y(static_cast<int>(m_n));
    for(std::size_t v = 0; v < m_row.size(); ++v)
      if(m_row[v] != no_index)
        b[static_cast<int>(m_row[v])] = rhs[v];
    if(!m_solver.linear_solver(b, y))
      return false;
    x.resize(m_row.size(), 0.0);
    for(std::size_t v = 0; v < m_row.size(); ++v)
      if(m_row[v] != no_index)
        x[v] = y[static_cast<int>(m_row[v])];
    return true;
  }

private:
  Solver m_solver;
  std::unique_ptr<Matrix> m_matrix;
  std::vector<std::size_t> m_row;
  std::size_t m_n = 0;
};

/// (L x)_v for all vertices, with the full Laplacian of weights `w`.
inline std::vector<double> apply_laplacian(const Indexed_triangle_mesh& m, const std::vector<double>& w,
                                           const std::vector<double>& x)
{
  std::vector<double> y(m.nv, 0.0);
  for(std::size_t e = 0; e < m.ne; ++e)
  {
    const std::size_t a = m.edge_vertex[e][0], b = m.edge_vertex[e][1];
    const double flow = w[e] * (x[b] - x[a]);
    y[a] -= flow;
    y[b] += flow;
  }
  return y;
}

/// d0^T diag(w) c for a cochain c: the discrete co-differential (a vertex vector).
template <typename Cochain>
std::vector<double> codifferential(const Indexed_triangle_mesh& m, const std::vector<double>& w, const Cochain& c)
{
  std::vector<double> y(m.nv, 0.0);
  for(std::size_t e = 0; e < m.ne; ++e)
  {
    const double flow = w[e] * double(c[e]);
    y[m.edge_vertex[e][0]] -= flow;
    y[m.edge_vertex[e][1]] += flow;
  }
  return y;
}

/// Harmonic extension: L x = 0 at the vertices that are not `fixed`, x given at the fixed ones.
template <typename Solver>
bool solve_dirichlet(const Indexed_triangle_mesh& m, const std::vector<double>& weight, const std::vector<bool>& fixed,
                     std::vector<double>& x, const Solver& solver)
{
  std::vector<double> boundary(m.nv, 0.0);
  for(std::size_t v = 0; v < m.nv; ++v)
    if(fixed[v]) boundary[v] = x[v];
  std::vector<double> rhs = apply_laplacian(m, weight, boundary);
  for(double& r : rhs) r = -r;
  Sparse_laplacian_solver<Solver> laplacian(solver);
  return laplacian.factor(m, weight, fixed) && laplacian.solve(rhs, x);
}

/// Dirichlet energy x^T L x = sum over edges of w (x_b - x_a)^2.
inline double dirichlet_energy(const Indexed_triangle_mesh& m, const std::vector<double>& w, const std::vector<double>& x)
{
  double s = 0;
  for(std::size_t e = 0; e < m.ne; ++e)
  {
    const double d = x[m.edge_vertex[e][1]] - x[m.edge_vertex[e][0]];
    s += w[e] * d * d;
  }
  return s;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_SPARSE_LAPLACIAN_SOLVER_H
