// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The initial T-mesh of a fit, sized on the SURFACE rather than in the flat chart (the conformal
// factor of a global map varies by factors of thousands on protrusions, DESIGN section 7).
//
// It starts from about square cells, one across the short side of every rectangle, made
// analysis-suitable (or from one cell per rectangle when that closure does not stay local), and
// then 4-splits (with the AS closure of T_mesh::refine) every cell whose face samples say it is
// too large for the tolerance: with s = sqrt(surface area of the cell) and theta the
// area-weighted RMS angle between the face samples' normals and their mean, a cubic spline
// element of size s on a surface of curvature k ~ 3.5 theta / s has an error of about
// 0.02 k^3 s^4 ~ 0.8 theta^3 s, so the cell is split when theta^3 s > factor * tolerance, or when
// theta exceeds `max_angle` whatever its size. Cells with fewer than `min_samples` faces are
// left alone: the data cannot tell more, and the adaptive loop finishes the job.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_INITIAL_T_MESH_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_INITIAL_T_MESH_H

#include <CGAL/T_spline_fitting/Check_result.h>
#include <CGAL/T_spline_fitting/Chart_point.h>
#include <CGAL/T_spline_fitting/Rectangle_complex.h>
#include <CGAL/T_spline_fitting/standard_complexes.h>
#include <CGAL/T_spline_fitting/T_mesh.h>
#include <CGAL/T_spline_fitting/internal/Fitting_samples.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

/// A torus layout (one rectangle W x H, left glued to right, bottom glued to top shifted by t)
/// whose shift is incommensurate with the knot lines makes every refinement closure wrap around
/// the surface (a vertical line continued across the seam lands beside itself). The fit then runs
/// on a sheared chart: u' = a u + b v, with W' = m d and t' = k d (d the base column width, m
/// the base column count), chosen so that |b| <= max_shear; any grid of a multiple of m columns
/// and its dyadic refinements are then closed under the gluing. The shear is a mild affine change
/// of the parameterization (the chart stays a parameterization, no longer exactly conformal).
struct Commensurate_layout
{
  bool changed = false;
  Rectangle_complex complex;
  std::vector<Chart_point> chart;
  std::vector<Rectangle_complex::Length> column_multiple; ///< per rectangle: grids need a multiple of it
  double shear = 0;                                        ///< b
};

inline Commensurate_layout commensurate_layout(const Rectangle_complex& c, const std::vector<Chart_point>& chart,
                                               double max_shear = 0.1)
{
  typedef Rectangle_complex RC;
  typedef RC::Length Length;
  Commensurate_layout out;
  out.column_multiple.assign(c.number_of_rectangles(), 1);
  if(c.number_of_rectangles() != 1 || !c.extraordinary_points().empty())
    return out;
  const Length W = c.width(0), H = c.height(0);
  bool left_right = false, bottom_top = false;
  Length shift = 0;
  for(const RC::Segment& s : c.segments())
  {
    if(!s.glued || s.crease || s.map.quarter_turns != 0)
      return out;
    if(s.side == RC::LEFT || s.side == RC::RIGHT)
    {
      if(s.map.ty != 0 || std::abs(s.map.tx) != W)
        return out;
      left_right = true;
    }
    else if(s.side == RC::BOTTOM && std::abs(s.map.ty) == H)
    {
      if(s.map.ty != H)
        return out;
      if(s.lo == 0)
        shift = s.map.tx;
      bottom_top = true;
    }
  }
  if(!left_right || !bottom_top)
    return out;
  shift = ((shift % W) + W) % W;
  if(shift == 0)
    return out;
  const Length m = std::max<Length>(1, Length(std::ceil(double(W) / (2 * max_shear * double(H)))));
  // Base column width d: rounded to a multiple of 2^10 ticks when that is a small change, so that
  // dyadic splits stay exact for ten levels.
  Length d = std::max<Length>(1, Length(std::llround(double(W) / double(m))));
  if(d > (Length(1) << 16))
    d = ((d + 512) >> 10) << 10;
  const Length Wp = m * d;
  const Length k = Length(std::llround(double(shift) * double(m) / double(W)));
  const double unit = c.unit();
  const double a = double(Wp) / double(W);
  const double b = (double(k * d) - a * double(shift)) / double(H);
  out.complex = RC(unit);
  if(!make_twisted_torus_complex(Wp, H, (k % m) * d, out.complex).ok)
    return out;
  const double w = double(Wp) * unit;
  out.chart.resize(chart.size());
  for(std::size_t i = 0; i < chart.size(); ++i)
  {
    Chart_point p = chart[i];
    double u = a * p.u + b * p.v;
    u = std::fmod(u, w);
    if(u < 0)
      u += w;
    p.u = u;
    out.chart[i] = p;
  }
  out.column_multiple[0] = m;
  out.shear = b;
  out.changed = true;
  return out;
}

/// n rounded up to a multiple of `multiple`.
inline Rectangle_complex::Length round_up_to_multiple(Rectangle_complex::Length n, Rectangle_complex::Length multiple)
{
  return multiple <= 1 ? n : ((n + multiple - 1) / multiple) * multiple;
}

struct Initial_mesh_options
{
  std::vector<Rectangle_complex::Length> column_multiple; ///< per rectangle (empty: 1)
  double tolerance = 0;         ///< position tolerance, model units
  double factor = 1;            ///< split when theta^3 s > factor * tolerance
  double max_angle = 0.5;       ///< radians (RMS): split whatever the size
  std::size_t min_samples = 16; ///< faces a cell needs before it is split
  std::size_t max_control_points = std::size_t(-1);
  int max_rounds = 40;
};

/// The cells of `mesh` that the face samples say are too large.
inline std::vector<std::size_t> cells_too_large(const T_mesh& mesh, const Fitting_samples& samples,
                                                const Initial_mesh_options& options)
{
  struct Stats
  {
    double area = 0;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    std::size_t count = 0;
  };
  const double unit = mesh.complex().unit();
  std::vector<Stats> stats;
  for(const Tangent_sample& t : samples.tangents)
  {
    const std::size_t c = mesh.locate_cell(t.patch, std::array<double, 2>{{t.u / unit, t.v / unit}}, Direction{{1, 1}});
    if(c >= stats.size())
      stats.resize(c + 1);
    stats[c].area += t.weight;
    stats[c].normal += t.weight * t.normal;
    ++stats[c].count;
  }
  std::vector<std::size_t> marked;
  for(std::size_t c : mesh.cells())
  {
    if(c >= stats.size() || stats[c].count < options.min_samples || !(stats[c].area > 0))
      continue;
    const Stats& s = stats[c];
    const double coherence = std::min(1.0, s.normal.norm() / s.area);
    const double theta = std::sqrt(2 * (1 - coherence));
    if(theta > options.max_angle || theta * theta * theta * std::sqrt(s.area) > options.factor * options.tolerance)
      marked.push_back(c);
  }
  return marked;
}

/// Builds the initial T-mesh of a fit on `complex` from the face samples.
inline Check_result initial_T_mesh(const Rectangle_complex& complex, const Fitting_samples& samples,
                                   const Initial_mesh_options& options, T_mesh& mesh)
{
  typedef Rectangle_complex::Length Length;
  const std::size_t n = complex.number_of_rectangles();
  // About square cells, or (square = false) one cell per rectangle (and the column multiple).
  auto grid = [&](bool square) {
    std::vector<std::vector<Length>> xs(n), ys(n);
    for(std::size_t r = 0; r < n; ++r)
    {
      const Length w = complex.width(r), h = complex.height(r);
      Length side = square ? std::min(w, h) : w;
      Length nx = std::max<Length>(1, Length(std::llround(double(w) / double(side))));
      if(r < options.column_multiple.size() && options.column_multiple[r] > 1)
      {
        nx = round_up_to_multiple(nx, options.column_multiple[r]);
        side = std::max<Length>(1, w / nx);
      }
      const Length ny = square ? std::max<Length>(1, Length(std::llround(double(h) / double(side)))) : 1;
      for(Length i = 1; i < nx; ++i)
        xs[r].push_back(i * w / nx);
      for(Length j = 1; j < ny; ++j)
        ys[r].push_back(j * h / ny);
    }
    Check_result c = mesh.initialize(complex, xs, ys);
    if(c && !mesh.is_analysis_suitable())
    {
      // Rectangles of different sizes glued side by side meet at T-junctions: close them.
      const T_mesh::Refinement_report r = mesh.refine({});
      if(!r.ok)
        c = Check_result::failure("the initial T-mesh cannot be made analysis-suitable: " + r.message);
    }
    return c;
  };
  // The square cells of long rectangles glued along their long sides meet at T-junctions all
  // along the seams, and on genus >= 2 layouts their closure can run through the seams' shifts
  // around the surface (3holes: 160 cells would need some 60000 control points). One cell per
  // rectangle keeps only the layout's own T-junctions; the sizing below refines from there.
  Check_result c = grid(true);
  if(!c && n > 1)
    c = grid(false);
  if(!c)
    return c;
  for(int round = 0; round < options.max_rounds; ++round)
  {
    if(mesh.number_of_control_points() >= options.max_control_points)
      break;
    const std::vector<std::size_t> marked = cells_too_large(mesh, samples, options);
    if(marked.empty())
      break;
    const T_mesh before = mesh;
    const T_mesh::Refinement_report r = mesh.refine(marked);
    if(!r.ok)
      return Check_result::failure("refining the initial T-mesh failed: " + r.message);
    if(r.requested == 0)
      break;
    if(mesh.number_of_control_points() > options.max_control_points)
    {
      mesh = before; // the round that crosses the cap is undone
      break;
    }
  }
  return Check_result::success();
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_INITIAL_T_MESH_H
