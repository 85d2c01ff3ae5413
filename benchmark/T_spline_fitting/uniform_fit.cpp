// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// uniform_fit MESH POSITION_TOLERANCE NORMAL_TOLERANCE: the baseline of the end-to-end table. The
// same checks and conformal net as tspline_fit, then uniform tensor-product grids (no T-junction,
// no adaptivity), each finer than the last, fitted by the same global step and measured by the
// same honest measurement until both tolerances hold. Prints one JSON object on stdout: the last
// grid tried (the converged one, if any) and, under "best", the grid that came closest.

#include <CGAL/T_spline_fitting.h>

#include "../../test/T_spline_fitting/uniform_fit_baseline.h"

#include <cstdlib>
#include <iostream>

namespace TSF = CGAL::T_spline_fitting;

int main(int argc, char** argv)
{
  if(argc != 4 && argc != 5)
  {
    std::cerr << "Usage: uniform_fit MESH POSITION_TOLERANCE NORMAL_TOLERANCE [MAX_CONTROL_POINTS]\n";
    return 1;
  }
  tsf_test::Parameterized_mesh p;
  const TSF::Mesh_check_result checked = TSF::read_and_check_mesh(argv[1], p.mesh);
  if(!checked.is_valid())
  {
    std::cerr << "uniform_fit: " << checked.problem.message() << "\n";
    return 2;
  }
  const std::string unsupported = TSF::unsupported_topology(checked.facts);
  if(!unsupported.empty())
  {
    std::cerr << "uniform_fit: " << unsupported << "\n";
    return 2;
  }
  const double position = std::atof(argv[2]), normal = std::atof(argv[3]);
  const std::size_t cap = argc == 5 ? std::size_t(std::atol(argv[4])) : std::size_t(200000);
  const auto net = TSF::compute_conformal_net(p.mesh, TSF::parameters::position_tolerance(position));
  if(!net.is_valid())
  {
    std::cerr << "uniform_fit: no layout: " << net.status.message << "\n";
    return 4;
  }
  p.complex = net.complex;
  p.chart = net.chart;
  const tsf_test::Uniform_fit u = tsf_test::uniform_fit_baseline(p, position, normal, cap);
  std::cout << "{\"converged\": " << (u.converged ? "true" : "false") << ", \"control_points\": " << u.control_points
            << ", \"position_error\": " << u.position_error << ", \"normal_error\": " << u.normal_error
            << ", \"best\": {\"control_points\": " << u.best_control_points << ", \"position_error\": " << u.best_position_error
            << ", \"normal_error\": " << u.best_normal_error << "}"
            << ", \"seconds\": " << u.seconds << "}\n";
  return 0;
}
