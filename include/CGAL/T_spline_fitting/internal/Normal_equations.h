// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The sparse normal equations N P = b of a least-squares fit on a T-spline, assembled element by
// element. Every term of the objective (data and thin plate) is a quadratic form in the 16 Bezier
// points Q_e of an element, and Q_e = C_e^T P_e through the Bezier extraction C_e (one row per
// control point that does not vanish there), so an element adds C_e M_e C_e^T to N and C_e R_e
// to b. Per T-mesh: the extraction, the pattern (the pairs of control points sharing an element)
// and, per element, where its entries go in the compressed matrix. Per assembly: the element
// blocks in parallel, then one sequential scatter.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_NORMAL_EQUATIONS_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_NORMAL_EQUATIONS_H

#include <CGAL/T_spline_fitting/T_spline_surface.h>
#include <CGAL/T_spline_fitting/internal/for_each_index.h>
#include <CGAL/T_spline_fitting/internal/thin_plate_matrix.h>

#include <CGAL/tags.h>

#include <Eigen/Core>
#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

typedef Eigen::Matrix<double, 16, 3> Matrix16x3;
typedef Eigen::Matrix<double, Eigen::Dynamic, 16> Extraction_matrix;

class Normal_equations
{
public:
  typedef Eigen::SparseMatrix<double> Matrix;

  /// Extraction and pattern of the T-mesh of `surface`.
  template <typename GeomTraits>
  void set_mesh(const T_spline_surface<GeomTraits>& surface)
  {
    const std::size_t ne = surface.number_of_bezier_elements();
    n_ = surface.number_of_control_points();
    control_points_.assign(ne, std::vector<std::size_t>());
    extraction_.assign(ne, Extraction_matrix());
    for_each_index<CGAL::Parallel_if_available_tag>(ne, [&](std::size_t e) {
      std::vector<typename T_spline_surface<GeomTraits>::Extraction_row> rows;
      surface.extraction(e, rows);
      std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      control_points_[e].resize(rows.size());
      extraction_[e].resize(Eigen::Index(rows.size()), 16);
      for(std::size_t a = 0; a < rows.size(); ++a)
      {
        control_points_[e][a] = rows[a].first;
        for(int k = 0; k < 16; ++k)
          extraction_[e](Eigen::Index(a), k) = rows[a].second[std::size_t(k)];
      }
    });
    // Pattern: for every control point, the sorted control points it shares an element with.
    std::vector<std::vector<std::size_t>> columns(n_);
    for(std::size_t e = 0; e < ne; ++e)
      for(std::size_t a : control_points_[e])
        columns[a].insert(columns[a].end(), control_points_[e].begin(), control_points_[e].end());
    std::vector<Eigen::Index> outer(n_ + 1, 0);
    for(std::size_t c = 0; c < n_; ++c)
    {
      std::sort(columns[c].begin(), columns[c].end());
      columns[c].erase(std::unique(columns[c].begin(), columns[c].end()), columns[c].end());
      outer[c + 1] = outer[c] + Eigen::Index(columns[c].size());
    }
    matrix_ = Matrix(Eigen::Index(n_), Eigen::Index(n_));
    matrix_.resizeNonZeros(outer[n_]);
    std::copy(outer.begin(), outer.end(), matrix_.outerIndexPtr());
    for(std::size_t c = 0; c < n_; ++c)
      for(std::size_t k = 0; k < columns[c].size(); ++k)
      {
        matrix_.innerIndexPtr()[outer[c] + Eigen::Index(k)] = Eigen::Index(columns[c][k]);
        matrix_.valuePtr()[outer[c] + Eigen::Index(k)] = 0;
      }
    // Where entry (a, b) of every element block goes (column b, row a).
    slot_begin_.assign(ne + 1, 0);
    for(std::size_t e = 0; e < ne; ++e)
      slot_begin_[e + 1] = slot_begin_[e] + control_points_[e].size() * control_points_[e].size();
    slots_.resize(slot_begin_[ne]);
    for_each_index<CGAL::Parallel_if_available_tag>(ne, [&](std::size_t e) {
      const std::vector<std::size_t>& cp = control_points_[e];
      std::size_t s = slot_begin_[e];
      for(std::size_t b : cp)
      {
        const std::vector<std::size_t>& col = columns[b];
        for(std::size_t a : cp)
          slots_[s++] = std::size_t(outer[b]) + std::size_t(std::lower_bound(col.begin(), col.end(), a) - col.begin());
      }
    });
    blocks_.resize(slot_begin_[ne]);
    rhs_.setZero(Eigen::Index(n_), 3);
  }

  std::size_t size() const { return n_; }
  std::size_t number_of_elements() const { return control_points_.size(); }
  const std::vector<std::size_t>& control_points(std::size_t e) const { return control_points_[e]; }
  const Extraction_matrix& extraction(std::size_t e) const { return extraction_[e]; }

  /// N = sum of C_e (M_e + K_e) C_e^T and b = sum of C_e R_e, with `element(e, M, R, w)` filling
  /// M_e and R_e and the weights w of the thin-plate term K_e = F^T diag(w) F (thin_plate_factor()).
  template <typename ElementTerms>
  void assemble(const ElementTerms& element)
  {
    const std::size_t ne = number_of_elements();
    std::vector<Eigen::MatrixXd> rhs_blocks(ne);
    for_each_index<CGAL::Parallel_if_available_tag>(ne, [&](std::size_t e) {
      Matrix16 m = Matrix16::Zero();
      Matrix16x3 r = Matrix16x3::Zero();
      std::array<double, 3> thin_plate{{0, 0, 0}};
      element(e, m, r, thin_plate);
      const Extraction_matrix& c = extraction_[e];
      Eigen::MatrixXd block = c * m * c.transpose();
      if(thin_plate[0] > 0 || thin_plate[1] > 0 || thin_plate[2] > 0)
        block += thin_plate_block(c, thin_plate); // symmetric and semidefinite on any element
      rhs_blocks[e] = c * r;
      const Eigen::Index k = block.rows();
      std::size_t s = slot_begin_[e];
      for(Eigen::Index b = 0; b < k; ++b)
        for(Eigen::Index a = 0; a < k; ++a)
          blocks_[s++] = block(a, b);
    });
    std::fill(matrix_.valuePtr(), matrix_.valuePtr() + matrix_.nonZeros(), 0.0);
    rhs_.setZero();
    double* values = matrix_.valuePtr();
    for(std::size_t e = 0; e < ne; ++e)
    {
      for(std::size_t s = slot_begin_[e]; s < slot_begin_[e + 1]; ++s)
        values[slots_[s]] += blocks_[s];
      const std::vector<std::size_t>& cp = control_points_[e];
      for(std::size_t a = 0; a < cp.size(); ++a)
        rhs_.row(Eigen::Index(cp[a])) += rhs_blocks[e].row(Eigen::Index(a));
    }
  }

  const Matrix& matrix() const { return matrix_; }
  const Eigen::MatrixXd& rhs() const { return rhs_; }

  /// The Bezier points (16 x 3) of element e for control points P (n x 3).
  Matrix16x3 bezier_points(std::size_t e, const Eigen::MatrixXd& p) const
  {
    const std::vector<std::size_t>& cp = control_points_[e];
    Eigen::MatrixXd pe(Eigen::Index(cp.size()), 3);
    for(std::size_t a = 0; a < cp.size(); ++a)
      pe.row(Eigen::Index(a)) = p.row(Eigen::Index(cp[a]));
    return extraction_[e].transpose() * pe;
  }

private:
  std::size_t n_ = 0;
  std::vector<std::vector<std::size_t>> control_points_;
  std::vector<Extraction_matrix> extraction_;
  std::vector<std::size_t> slot_begin_, slots_;
  std::vector<double> blocks_;
  Matrix matrix_;
  Eigen::MatrixXd rhs_;
};

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_NORMAL_EQUATIONS_H
