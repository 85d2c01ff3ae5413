// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The baseline of the fitting tests and benchmarks: a uniform tensor-product fit. Tensor grids
// of square flat cells, each finer than the last by a factor of about 1.19 in size (a factor of
// 2 in cell count every four steps), are fitted with the same global step as the adaptive fit
// and measured honestly, until both tolerances hold: the smallest uniform grid that does. The
// grids are refined until `max_control_points`; the result says whether one converged.

#ifndef CGAL_T_SPLINE_FITTING_TEST_UNIFORM_FIT_BASELINE_H
#define CGAL_T_SPLINE_FITTING_TEST_UNIFORM_FIT_BASELINE_H

#include <CGAL/T_spline_fitting/bezier_patch_complex_from_T_spline.h>
#include <CGAL/T_spline_fitting/internal/Fitting_problem.h>
#include <CGAL/T_spline_fitting/internal/Fitting_samples.h>
#include <CGAL/T_spline_fitting/internal/fit_control_points.h>
#include <CGAL/T_spline_fitting/internal/initial_T_mesh.h>
#include <CGAL/T_spline_fitting/measure_fitting_error.h>

#include "parameterized_meshes.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>

namespace tsf_test {

struct Uniform_fit
{
  bool converged = false;
  std::size_t control_points = 0;
  double position_error = 0, normal_error = 0; ///< honest, of the last grid tried
  double seconds = 0;                           ///< all grids tried, fits and measurements
  /// The grid with the smallest product max(1, position error / tolerance) * max(1, normal error /
  /// tolerance), the score by which the adaptive fit keeps its best surface.
  std::size_t best_control_points = 0;
  double best_position_error = 0, best_normal_error = 0;
};

inline Uniform_fit uniform_fit_baseline(const Parameterized_mesh& p, double position_tolerance, double normal_tolerance,
                                        std::size_t max_control_points = 20000)
{
  namespace I = TSF::internal;
  typedef TSF::Rectangle_complex::Length Length;
  const auto start = std::chrono::steady_clock::now();
  // The same chart as the adaptive fit: a twisted torus is sheared to a commensurate shift and
  // then gridded by a multiple of its column count (see commensurate_layout()).
  const I::Commensurate_layout adjusted = I::commensurate_layout(p.complex, p.chart);
  const TSF::Rectangle_complex& complex = adjusted.changed ? adjusted.complex : p.complex;
  const std::vector<TSF::Chart_point>& chart = adjusted.changed ? adjusted.chart : p.chart;
  const I::Fitting_samples samples =
      I::make_fitting_samples(p.mesh, get(CGAL::vertex_point, p.mesh), get(CGAL::vertex_index, p.mesh), complex, chart);
  Length longest = 0;
  for(std::size_t r = 0; r < complex.number_of_rectangles(); ++r)
    longest = std::max({longest, complex.width(r), complex.height(r)});
  Uniform_fit result;
  I::Global_fit_options options;
  for(double interval = double(longest); interval >= 1; interval /= std::pow(2.0, 0.25))
  {
    TSF::T_mesh mesh;
    if(complex.number_of_rectangles() == 1)
    {
      // One rectangle: a grid of about square cells (columns a multiple of the required one).
      const Length w = complex.width(0), h = complex.height(0);
      const Length nx = I::round_up_to_multiple(std::max<Length>(1, Length(std::ceil(double(w) / interval))),
                                                adjusted.column_multiple[0]);
      const Length ny = std::max<Length>(1, Length(std::ceil(double(h) * double(nx) / double(w))));
      std::vector<std::vector<Length>> xs(1), ys(1);
      for(Length i = 1; i < nx; ++i)
        xs[0].push_back(i * w / nx);
      for(Length j = 1; j < ny; ++j)
        ys[0].push_back(j * h / ny);
      if(!mesh.initialize(complex, xs, ys).ok)
        break;
    }
    else if(!mesh.initialize_uniform(complex, Length(std::ceil(interval))).ok)
      break;
    if(mesh.number_of_control_points() > max_control_points)
      break;
    if(mesh.number_of_control_points() == result.control_points)
      continue;
    TSF::T_spline_surface<Fit_kernel> surface(mesh);
    I::Fitting_problem problem;
    I::Cell_statistics statistics;
    problem.set_mesh(surface, samples, statistics);
    if(!I::fit_control_points(surface, problem, options).ok)
      continue;
    const TSF::Fitting_error e = TSF::measure_fitting_error(p.mesh, TSF::make_bezier_patch_complex(surface));
    result.control_points = surface.number_of_control_points();
    result.position_error = e.relative_Hausdorff_distance;
    result.normal_error = e.max_cell_normal_error;
    const auto score = [&](double position, double normal) {
      return std::max(1.0, position / position_tolerance) * std::max(1.0, normal / normal_tolerance);
    };
    if(result.best_control_points == 0 ||
       score(result.position_error, result.normal_error) < score(result.best_position_error, result.best_normal_error))
    {
      result.best_control_points = result.control_points;
      result.best_position_error = result.position_error;
      result.best_normal_error = result.normal_error;
    }
    if(e.relative_Hausdorff_distance <= position_tolerance && e.max_cell_normal_error <= normal_tolerance)
    {
      result.converged = true;
      break;
    }
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

} // namespace tsf_test

#endif // CGAL_T_SPLINE_FITTING_TEST_UNIFORM_FIT_BASELINE_H
