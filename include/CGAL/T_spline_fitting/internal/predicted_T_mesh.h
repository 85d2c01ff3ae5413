// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A T-mesh sized from the errors of a fit on a coarser one. Bicubic approximation errors scale
// like h^4, so an element of flat size h with error E needs cells of size h (target / E)^(1/4).
// 4-splits only reach the sizes b / 2^k of a base cell size b; refining an element whose error
// is just above the target divides its error by 16 and multiplies its control points by 4. So
// the base grid (cells of at most b per side in every rectangle) is chosen among base sizes a
// quarter octave apart, from the longest rectangle side down `octaves` octaves, as the one whose
// dyadic cells fit the targets with the fewest predicted cells (which also favours base grids of
// nearly square cells); then every cell larger than the smallest target it overlaps is 4-split
// (with the analysis-suitable closure of T_mesh::refine).
//
// The refinement stops as soon as the T-mesh has more control points than the fit may use: the
// targets follow the coarse fit's elements, and where they are all small the splits cover the
// whole complex, each round with four times the cells. A planar grid of 441 vertices with its
// centre raised 10^4 above it had 29290 coarse elements, and the sixth round of its prediction
// ran out of memory (137417 control points before it); the fit then starts from the coarse T-mesh.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_PREDICTED_T_MESH_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_PREDICTED_T_MESH_H

#include <CGAL/T_spline_fitting/Check_result.h>
#include <CGAL/T_spline_fitting/T_mesh.h>
#include <CGAL/T_spline_fitting/internal/refinement_marking.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

/// The flat cell size (ticks) that element e of `mesh` needs for its error to reach `target`;
/// extrapolated by at most a factor `reach` either way.
inline std::vector<double> target_cell_sizes(const T_mesh& mesh, const std::vector<Element_error>& errors,
                                             double target, double reach = 4)
{
  std::vector<double> size(mesh.number_of_elements());
  for(std::size_t e = 0; e < size.size(); ++e)
  {
    const T_mesh::Box& b = mesh.elements()[e].box;
    const double h = double(std::max(b.x1 - b.x0, b.y1 - b.y0));
    const double ratio = errors[e].distance > 0 ? std::pow(target / errors[e].distance, 0.25) : reach;
    size[e] = h * std::min(reach, std::max(1 / reach, ratio));
  }
  return size;
}

/// The base cell grid of rectangle r for the base size b (ticks): cells per side.
/// `column_multiple[r]` (if given) is the multiple of columns rectangle r needs (see
/// commensurate_layout() in initial_T_mesh.h).
inline std::array<Rectangle_complex::Length, 2> base_grid(const Rectangle_complex& c, std::size_t r, double b,
                                                          const std::vector<Rectangle_complex::Length>& column_multiple = {})
{
  typedef Rectangle_complex::Length Length;
  Length nx = std::max<Length>(1, Length(std::ceil(double(c.width(r)) / b)));
  if(r < column_multiple.size() && column_multiple[r] > 1)
  {
    nx = ((nx + column_multiple[r] - 1) / column_multiple[r]) * column_multiple[r];
    b = std::min(b, double(c.width(r)) / double(nx)); // keep the cells about square
  }
  return {{nx, std::max<Length>(1, Length(std::ceil(double(c.height(r)) / b)))}};
}

/// A T-mesh on the complex of `coarse` whose cells are no larger than the targets of the
/// elements of `coarse` they overlap; a failure when it would have more than
/// `max_control_points` control points.
inline Check_result predicted_T_mesh(const T_mesh& coarse, const std::vector<double>& targets, T_mesh& mesh,
                                     const std::vector<Rectangle_complex::Length>& column_multiple = {},
                                     std::size_t max_control_points = std::numeric_limits<std::size_t>::max(),
                                     int octaves = 6)
{
  typedef Rectangle_complex::Length Length;
  const Rectangle_complex& complex = coarse.complex();
  const std::size_t n = complex.number_of_rectangles();
  double longest = 0;
  for(std::size_t r = 0; r < n; ++r)
    longest = std::max({longest, double(complex.width(r)), double(complex.height(r))});

  // Predicted cells for a base size: every coarse element covered by cells of the largest dyadic
  // size of its rectangle's base cell that meets its target.
  auto predicted = [&](double b) {
    double cells = 0;
    for(std::size_t e = 0; e < coarse.number_of_elements(); ++e)
    {
      const T_mesh::Element& el = coarse.elements()[e];
      const std::array<Length, 2> g = base_grid(complex, el.rectangle, b, column_multiple);
      double w = double(complex.width(el.rectangle)) / double(g[0]), h = double(complex.height(el.rectangle)) / double(g[1]);
      while(std::max(w, h) > targets[e] && std::max(w, h) >= 2)
      {
        w /= 2;
        h /= 2;
      }
      cells += double(el.box.x1 - el.box.x0) * double(el.box.y1 - el.box.y0) / (w * h);
    }
    return cells;
  };
  double best = longest, fewest = std::numeric_limits<double>::infinity();
  for(int j = 0; j < 4 * octaves; ++j)
  {
    const double b = longest * std::pow(2.0, -0.25 * j);
    const double p = predicted(b);
    if(p < fewest)
    {
      fewest = p;
      best = b;
    }
  }

  std::vector<std::vector<Length>> xs(n), ys(n);
  for(std::size_t r = 0; r < n; ++r)
  {
    const std::array<Length, 2> g = base_grid(complex, r, best, column_multiple);
    for(Length i = 1; i < g[0]; ++i)
      xs[r].push_back(i * complex.width(r) / g[0]);
    for(Length j = 1; j < g[1]; ++j)
      ys[r].push_back(j * complex.height(r) / g[1]);
  }
  Check_result c = mesh.initialize(complex, xs, ys);
  if(!c)
    return c;
  if(!mesh.is_analysis_suitable())
  {
    const T_mesh::Refinement_report r = mesh.refine({});
    if(!r.ok)
      return Check_result::failure("the predicted T-mesh cannot be made analysis-suitable: " + r.message);
  }
  for(int round = 0; round < 64 && mesh.number_of_control_points() <= max_control_points; ++round)
  {
    std::vector<std::size_t> marked;
    for(std::size_t cell : mesh.cells())
    {
      const T_mesh::Cell& cl = mesh.cell(cell);
      const double size = double(std::max(cl.box.x1 - cl.box.x0, cl.box.y1 - cl.box.y0));
      double target = std::numeric_limits<double>::infinity();
      coarse.for_each_element_overlapping(cl.rectangle, cl.box, [&](std::size_t e) { target = std::min(target, targets[e]); });
      if(size > target && size >= 2)
        marked.push_back(cell);
    }
    if(marked.empty())
      break;
    const T_mesh::Refinement_report r = mesh.refine(marked);
    if(!r.ok)
      return Check_result::failure("refining the predicted T-mesh failed: " + r.message);
    if(r.requested == 0)
      break;
  }
  if(mesh.number_of_control_points() > max_control_points)
    return Check_result::failure("the predicted T-mesh has more than " + std::to_string(max_control_points) +
                                 " control points");
  return Check_result::success();
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_PREDICTED_T_MESH_H
