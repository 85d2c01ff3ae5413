// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The sparse symmetric positive definite solver of the fitting: the pattern is analysed once per
// T-mesh, the values factorized once per reweighting, and the three coordinates solved as three
// right-hand sides. CHOLMOD's supernodal Cholesky when CGAL_T_SPLINE_FITTING_USE_CHOLMOD is
// defined (the package's CMake defines it when CHOLMOD is found), Eigen's SimplicialLDLT otherwise.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_SPARSE_SPD_SOLVER_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_SPARSE_SPD_SOLVER_H

#include <Eigen/Core>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#ifdef CGAL_T_SPLINE_FITTING_USE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include <memory>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

class Sparse_SPD_solver
{
public:
  typedef Eigen::SparseMatrix<double> Matrix;
#ifdef CGAL_T_SPLINE_FITTING_USE_CHOLMOD
  typedef Eigen::CholmodSupernodalLLT<Matrix, Eigen::Lower> Solver;
  static const char* name() { return "CHOLMOD supernodal LLT"; }
#else
  typedef Eigen::SimplicialLDLT<Matrix, Eigen::Lower> Solver;
  static const char* name() { return "Eigen SimplicialLDLT"; }
#endif

  /// Analyses the pattern of `a` (only its lower triangle is read); call again when it changes.
  void analyze(const Matrix& a)
  {
    solver_.reset(new Solver());
#ifdef CGAL_T_SPLINE_FITTING_USE_CHOLMOD
    solver_->cholmod().print = 0; // an indefinite matrix is reported by factorize(), not on stderr
#endif
    solver_->analyzePattern(a);
  }

  /// Factorizes `a`, which has the analysed pattern; false if it is not positive definite.
  bool factorize(const Matrix& a)
  {
    solver_->factorize(a);
    return solver_->info() == Eigen::Success;
  }

  /// Solves for every column of `b`; false on failure or non-finite results.
  bool solve(const Eigen::MatrixXd& b, Eigen::MatrixXd& x) const
  {
    x = solver_->solve(b);
    return solver_->info() == Eigen::Success && x.allFinite();
  }

private:
  // Held by pointer: the CHOLMOD wrapper can be neither copied nor re-analysed in place safely.
  std::unique_ptr<Solver> solver_;
};

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_SPARSE_SPD_SOLVER_H
