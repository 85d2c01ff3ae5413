// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The global step of the fitting (paper section 5.3, notes/algorithms.md 8.1-8.3): with the
// T-mesh fixed, the control points minimise
//
//   sum_vertices w |S - X|^2 + sum_faces lambda w l^2 (|S_u - X_u|^2 + |S_v - X_v|^2) + mu E_TP,
//
// w the vertex or face area, l^2 = hx hy the flat size of the sample's element (so that both data
// terms are squared lengths), lambda = L0 exp(-E^2 / h^2) the paper's weight at the current
// position error E of the face centroid (h = 1% of the bounding-box diagonal), solved by
// iteratively reweighted least squares.
//
// mu E_TP is the thin-plate energy of every element divided by its squared conformal scale, which
// turns the flat second derivatives into metric ones (int |S_uu|^2 du dv = sigma^2 int |S_ss|^2 dA;
// without the division, regions where the conformal factor is large, such as protrusions, would
// be smoothed thousands of times more than flat ones), times mu = (c d)^4: the data term is a
// length^4 and the metric thin plate dimensionless, so mu is the fourth power of a smoothing
// length, c times the local vertex spacing d. It damps what the data cannot see (elements
// smaller than the mesh's faces) and biases the rest by about mu / rho^3 on curvature radius rho.
// Tied to the data spacing rather than to traces of the assembled matrices, it does not fade as
// refinement adds small elements.
//
// IRLS stops after `iterations` solves, or earlier when no lambda changes by more than 1% of L0.
// Every solve is the exact minimiser of its own objective, so objective_after <= objective_before
// at every iteration (both recorded); across iterations the objective itself changes with lambda.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_FIT_CONTROL_POINTS_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_FIT_CONTROL_POINTS_H

#include <CGAL/T_spline_fitting/T_spline_surface.h>
#include <CGAL/T_spline_fitting/internal/Fitting_problem.h>
#include <CGAL/T_spline_fitting/internal/for_each_index.h>
#include <CGAL/T_spline_fitting/internal/thin_plate_matrix.h>

#include <CGAL/tags.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

struct Global_fit_options
{
  double derivative_weight = 0.1; ///< L0
  double smoothing = 0.3;         ///< c, smoothing length in vertex spacings
  double lambda_length = 0;       ///< h (model units); 0: 1% of the bounding-box diagonal
  int iterations = 3;             ///< IRLS solves at most
};

struct Irls_step
{
  double objective_before = 0; ///< the new weights' objective at the previous control points
  double objective_after = 0;  ///< and at its minimiser
};

struct Global_fit_report
{
  bool ok = true;
  std::string message;
  std::vector<Irls_step> steps;
  double ridge = 0; ///< the diagonal added when the normal equations were not positive definite (0: none)
};

/// Per-element terms of the objective, for the current weights.
class Fitting_objective
{
public:
  Fitting_objective(const Fitting_problem& p, const std::vector<double>& lambda, double smoothing)
    : p_(p), lambda_(lambda), c4_(smoothing * smoothing * smoothing * smoothing)
  {}

  /// Adds the data terms of element e to M and R, and gives the weights of its thin-plate term.
  void operator()(std::size_t e, Matrix16& m, Matrix16x3& r, std::array<double, 3>& thin_plate) const
  {
    const double hx = p_.element_size[e][0], hy = p_.element_size[e][1], l2 = hx * hy;
    double b[16], bx[16], by[16];
    for(const Located_sample* s = p_.positions.first(e); s != p_.positions.last(e); ++s)
    {
      const Position_sample& q = p_.samples->positions[s->sample];
      bernstein_products(s->xi, s->eta, b);
      const Eigen::Map<const Eigen::Matrix<double, 16, 1>> v(b);
      m.noalias() += q.weight * v * v.transpose();
      r.noalias() += q.weight * v * q.point.transpose();
    }
    for(const Located_sample* s = p_.tangents.first(e); s != p_.tangents.last(e); ++s)
    {
      const Tangent_sample& q = p_.samples->tangents[s->sample];
      const double w = lambda_[s->sample] * q.weight;
      if(!(w > 0))
        continue;
      bernstein_products(s->xi, s->eta, b, bx, by);
      const Eigen::Map<const Eigen::Matrix<double, 16, 1>> dx(bx), dy(by);
      // S_u = S_xi / hx: l^2 |S_u - X_u|^2 = (l / hx)^2 |S_xi - hx X_u|^2.
      const double wx = w * l2 / (hx * hx), wy = w * l2 / (hy * hy);
      m.noalias() += wx * dx * dx.transpose() + wy * dy * dy.transpose();
      r.noalias() += wx * dx * (hx * q.du).transpose() + wy * dy * (hy * q.dv).transpose();
    }
    if(c4_ > 0)
      thin_plate = thin_plate_weights(e);
  }

  /// The objective on element e at its Bezier points q.
  double value(std::size_t e, const Matrix16x3& q) const
  {
    const double hx = p_.element_size[e][0], hy = p_.element_size[e][1], l2 = hx * hy;
    double b[16], bx[16], by[16], sum = 0;
    for(const Located_sample* s = p_.positions.first(e); s != p_.positions.last(e); ++s)
    {
      const Position_sample& x = p_.samples->positions[s->sample];
      bernstein_products(s->xi, s->eta, b);
      const Eigen::Map<const Eigen::Matrix<double, 16, 1>> v(b);
      sum += x.weight * (q.transpose() * v - x.point).squaredNorm();
    }
    for(const Located_sample* s = p_.tangents.first(e); s != p_.tangents.last(e); ++s)
    {
      const Tangent_sample& x = p_.samples->tangents[s->sample];
      const double w = lambda_[s->sample] * x.weight;
      if(!(w > 0))
        continue;
      bernstein_products(s->xi, s->eta, b, bx, by);
      const Eigen::Map<const Eigen::Matrix<double, 16, 1>> dx(bx), dy(by);
      sum += w * l2 / (hx * hx) * (q.transpose() * dx - hx * x.du).squaredNorm();
      sum += w * l2 / (hy * hy) * (q.transpose() * dy - hy * x.dv).squaredNorm();
    }
    if(c4_ > 0)
      sum += thin_plate_energy(q, thin_plate_weights(e));
    return sum;
  }

private:
  // mu / sigma^2 with mu = (c d)^4, d^2 the mean vertex area, times the element's row weights
  // and its stiffness (larger where the surface folded, fold_corrections.h).
  std::array<double, 3> thin_plate_weights(std::size_t e) const
  {
    const Cell_statistics::Value& v = p_.element_statistics[e];
    const double mu = c4_ * v.spacing2 * v.spacing2 / v.scale2 * p_.stiffness[e];
    std::array<double, 3> w = thin_plate_row_weights(p_.element_size[e][0], p_.element_size[e][1]);
    for(double& x : w)
      x *= mu;
    return w;
  }

  const Fitting_problem& p_;
  const std::vector<double>& lambda_;
  double c4_;
};

/// The objective at control points P (n x 3).
inline double total_objective(const Fitting_problem& p, const Fitting_objective& f, const Eigen::MatrixXd& points)
{
  const std::size_t ne = p.system.number_of_elements();
  std::vector<double> per_element(ne, 0);
  for_each_index<CGAL::Parallel_if_available_tag>(ne, [&](std::size_t e) {
    per_element[e] = f.value(e, p.system.bezier_points(e, points));
  });
  double sum = 0;
  for(double v : per_element)
    sum += v;
  return sum;
}

/// lambda of every tangent sample at control points P.
inline void update_lambda(const Fitting_problem& p, const Eigen::MatrixXd& points, double l0, double h,
                          std::vector<double>& lambda)
{
  const std::size_t ne = p.system.number_of_elements();
  lambda.assign(p.samples->tangents.size(), 0);
  for_each_index<CGAL::Parallel_if_available_tag>(ne, [&](std::size_t e) {
    const Matrix16x3 q = p.system.bezier_points(e, points);
    double b[16];
    for(const Located_sample* s = p.tangents.first(e); s != p.tangents.last(e); ++s)
    {
      bernstein_products(s->xi, s->eta, b);
      const Eigen::Map<const Eigen::Matrix<double, 16, 1>> v(b);
      const double err2 = (q.transpose() * v - p.samples->tangents[s->sample].point).squaredNorm();
      lambda[s->sample] = l0 * std::exp(-err2 / (h * h));
    }
  });
}

/// lambda of every tangent sample on the surface `previous` (any T-mesh).
template <typename GeomTraits>
void lambda_on_surface(const T_spline_surface<GeomTraits>& previous, const Fitting_samples& samples, double l0,
                       double h, std::vector<double>& lambda)
{
  lambda.assign(samples.tangents.size(), 0);
  for_each_index<CGAL::Parallel_if_available_tag>(samples.tangents.size(), [&](std::size_t i) {
    const Tangent_sample& t = samples.tangents[i];
    const typename GeomTraits::Point_3 s = previous.point(t.patch, t.u, t.v);
    const double err2 = (Eigen::Vector3d(CGAL::to_double(s.x()), CGAL::to_double(s.y()), CGAL::to_double(s.z())) - t.point)
                            .squaredNorm();
    lambda[i] = l0 * std::exp(-err2 / (h * h));
  });
}

/// The global step on the T-mesh of `surface` (whose system and solver `p` holds, analysed):
/// replaces its control points by the IRLS fit. The weights start from `previous` if given
/// (the surface before a refinement that did not transfer it), else from `surface`.
template <typename GeomTraits>
Global_fit_report fit_control_points(T_spline_surface<GeomTraits>& surface, Fitting_problem& p,
                                     const Global_fit_options& options,
                                     const T_spline_surface<GeomTraits>* previous = nullptr)
{
  Global_fit_report report;
  const std::size_t n = surface.number_of_control_points();
  const double h = options.lambda_length > 0 ? options.lambda_length : 0.01 * p.samples->bbox_diagonal;
  Eigen::MatrixXd points(Eigen::Index(n), 3);
  for(std::size_t i = 0; i < n; ++i)
    for(int k = 0; k < 3; ++k)
      points(Eigen::Index(i), k) = surface.control_point_coordinates()[i][std::size_t(k)];
  std::vector<double> lambda, next;
  if(previous)
    lambda_on_surface(*previous, *p.samples, options.derivative_weight, h, lambda);
  else
    update_lambda(p, points, options.derivative_weight, h, lambda);
  for(int it = 0; it < std::max(1, options.iterations); ++it)
  {
    const Fitting_objective objective(p, lambda, options.smoothing);
    p.system.assemble([&](std::size_t e, Matrix16& m, Matrix16x3& r, std::array<double, 3>& thin_plate) {
      objective(e, m, r, thin_plate);
    });
    Eigen::MatrixXd solution;
    bool solved = p.solver.factorize(p.system.matrix()) && p.solver.solve(p.system.rhs(), solution);
    for(double ridge = 1e-10; !solved && ridge <= 1e-4; ridge *= 100)
    {
      // Round-off made the matrix indefinite along control points that the data barely sees (an
      // element with one sample and a tiny thin-plate weight): a ridge toward the current control
      // points (the previous surface, transferred exactly) pins those and leaves the rest.
      Eigen::SparseMatrix<double> m = p.system.matrix();
      Eigen::MatrixXd rhs = p.system.rhs();
      const double scale = ridge * m.diagonal().cwiseAbs().maxCoeff();
      for(Eigen::Index i = 0; i < m.rows(); ++i)
      {
        m.coeffRef(i, i) += scale;
        rhs.row(i) += scale * points.row(i);
      }
      solved = p.solver.factorize(m) && p.solver.solve(rhs, solution);
      report.ridge = scale;
    }
    if(!solved)
    {
      report.ok = false;
      report.message = "the normal equations are not positive definite, even with a ridge of 1e-4 of their diagonal";
      return report;
    }
    Irls_step step;
    step.objective_before = total_objective(p, objective, points);
    step.objective_after = total_objective(p, objective, solution);
    report.steps.push_back(step);
    points = solution;
    update_lambda(p, points, options.derivative_weight, h, next);
    double change = 0;
    for(std::size_t i = 0; i < next.size(); ++i)
      change = std::max(change, std::abs(next[i] - lambda[i]));
    lambda.swap(next);
    if(change <= 0.01 * options.derivative_weight)
      break;
  }
  std::vector<std::array<double, 3>> cps(n);
  for(std::size_t i = 0; i < n; ++i)
    cps[i] = {{points(Eigen::Index(i), 0), points(Eigen::Index(i), 1), points(Eigen::Index(i), 2)}};
  surface.set_control_points(cps);
  return report;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_FIT_CONTROL_POINTS_H
