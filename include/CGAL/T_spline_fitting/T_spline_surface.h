// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A bicubic T-spline surface on a T_mesh: one control point (weight 1) per control point of
// the mesh. Evaluation goes through Bezier extraction: every Bezier element keeps its 16 Bezier
// points (recomputed when control points change), so a point with derivatives costs one cell
// location and one bicubic evaluation. A direct evaluation by the blending functions is kept as
// an independent reference and for the basis values a fitting needs.
//
// Parameters (patch, u, v): patch is a rectangle of the complex, u in [0, width], v in
// [0, height] in flat units (ticks times the unit). Refinement keeps the surface: the new
// control points are the dual functionals (blossoms at the local knots) of the old surface.

#ifndef CGAL_T_SPLINE_FITTING_T_SPLINE_SURFACE_H
#define CGAL_T_SPLINE_FITTING_T_SPLINE_SURFACE_H

#include <CGAL/T_spline_fitting/Check_result.h>
#include <CGAL/T_spline_fitting/T_mesh.h>
#include <CGAL/T_spline_fitting/internal/cubic_bspline.h>
#include <CGAL/T_spline_fitting/internal/for_each_index.h>

#include <CGAL/assertions.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {

template <typename GeomTraits>
class T_spline_surface
{
public:
  typedef GeomTraits Geom_traits;
  typedef typename Geom_traits::Point_3 Point_3;
  typedef typename Geom_traits::Vector_3 Vector_3;
  typedef std::array<double, 3> Coordinates;
  typedef T_mesh::Length Length;

  /// Point and partial derivatives with respect to the flat parameters u and v.
  struct Derivatives
  {
    Point_3 point;
    Vector_3 du, dv, duu, duv, dvv;
  };

  struct Parameter
  {
    std::size_t patch = 0;
    double u = 0, v = 0;
  };

  /// A blending function at a parameter: value and derivatives in u and v.
  struct Basis_value
  {
    std::size_t control_point;
    double value, du, dv;
  };

  /// A Bezier element: its parameter box and its 16 Bezier points (index i + 4 * j, i along u).
  struct Bezier_element
  {
    std::size_t patch;
    double u0, u1, v0, v1;
    std::array<Coordinates, 16> control_points;
  };

  /// The extraction row of one control point on one element: the Bernstein coefficients of its
  /// blending function (index i + 4 * j).
  typedef std::pair<std::size_t, std::array<double, 16>> Extraction_row;

  T_spline_surface() {}

  /// A surface on `mesh` with all control points at the origin.
  explicit T_spline_surface(const T_mesh& mesh) : mesh_(mesh)
  {
    control_points_.assign(mesh_.number_of_control_points(), Coordinates{{0, 0, 0}});
    // All Bezier points are at the origin too: no extraction to compute.
    std::array<Coordinates, 16> origin;
    origin.fill(Coordinates{{0, 0, 0}});
    bezier_points_.assign(mesh_.number_of_elements(), origin);
  }

  const T_mesh& mesh() const { return mesh_; }
  const Rectangle_complex& complex() const { return mesh_.complex(); }
  double unit() const { return mesh_.complex().unit(); }

  // --- control points -------------------------------------------------------------------------
  std::size_t number_of_control_points() const { return control_points_.size(); }
  Point_3 control_point(std::size_t i) const
  {
    const Coordinates& c = control_points_[i];
    return Point_3(c[0], c[1], c[2]);
  }
  const std::vector<Coordinates>& control_point_coordinates() const { return control_points_; }

  void set_control_point(std::size_t i, const Point_3& p)
  {
    control_points_[i] = Coordinates{{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
    for(std::size_t e : elements_of_control_point(i))
      compute_bezier_points(e);
  }

  /// Sets all control points at once (in the order of the mesh's control points).
  void set_control_points(const std::vector<Coordinates>& points)
  {
    CGAL_precondition(points.size() == control_points_.size());
    control_points_ = points;
    compute_all_bezier_points();
  }

  // --- evaluation -----------------------------------------------------------------------------
  Point_3 point(std::size_t patch, double u, double v) const
  {
    Coordinates d[6];
    evaluate(patch, u, v, 0, d);
    return Point_3(d[0][0], d[0][1], d[0][2]);
  }

  Derivatives derivatives(std::size_t patch, double u, double v) const
  {
    Coordinates d[6];
    evaluate(patch, u, v, 2, d);
    return make_derivatives(d);
  }

  /// Point and first derivatives only (the fast path of Newton steps and fitting).
  void evaluate_first_derivatives(std::size_t patch, double u, double v, Coordinates& p, Coordinates& du,
                                  Coordinates& dv) const
  {
    Coordinates d[6];
    evaluate(patch, u, v, 1, d);
    p = d[0];
    du = d[1];
    dv = d[2];
  }

  /// The unit normal S_u x S_v / |S_u x S_v| (the zero vector where it is undefined).
  Vector_3 normal(std::size_t patch, double u, double v) const
  {
    Coordinates d[6];
    evaluate(patch, u, v, 1, d);
    const Coordinates n = cross(d[1], d[2]);
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if(!(len > 0))
      return Vector_3(0, 0, 0);
    return Vector_3(n[0] / len, n[1] / len, n[2] / len);
  }

  /// The same through the blending functions (reference path, slower).
  Derivatives derivatives_by_blending_functions(std::size_t patch, double u, double v) const
  {
    std::vector<Full_value> values;
    blending_values(patch, u, v, values);
    Coordinates d[6] = {};
    for(const Full_value& f : values)
      for(int k = 0; k < 6; ++k)
        for(int c = 0; c < 3; ++c)
          d[k][std::size_t(c)] += f.d[k] * control_points_[f.control_point][std::size_t(c)];
    return make_derivatives(d);
  }

  /// The blending functions that do not vanish at (patch, u, v), with value and first
  /// derivatives; one entry per control point.
  void basis(std::size_t patch, double u, double v, std::vector<Basis_value>& out) const
  {
    std::vector<Full_value> values;
    blending_values(patch, u, v, values);
    out.clear();
    for(const Full_value& f : values)
    {
      auto it = std::find_if(out.begin(), out.end(), [&](const Basis_value& b) { return b.control_point == f.control_point; });
      if(it == out.end())
        out.push_back(Basis_value{f.control_point, f.d[0], f.d[1], f.d[2]});
      else
      {
        it->value += f.d[0];
        it->du += f.d[1];
        it->dv += f.d[2];
      }
    }
  }

  /// Moves a parameter outside its patch into the patch that contains it, across glued sides;
  /// false (and the parameter clamped to its patch) where it leaves the surface.
  bool move_into_domain(Parameter& p) const
  {
    typedef Rectangle_complex RC;
    for(int iteration = 0; iteration < 64; ++iteration)
    {
      const double w = double(complex().width(p.patch)) * unit(), h = double(complex().height(p.patch)) * unit();
      RC::Side side;
      double along;
      if(p.u < 0 || p.u > w)
      {
        side = p.u < 0 ? RC::LEFT : RC::RIGHT;
        along = std::min(std::max(p.v, 0.0), h);
      }
      else if(p.v < 0 || p.v > h)
      {
        side = p.v < 0 ? RC::BOTTOM : RC::TOP;
        along = p.u;
      }
      else
        return true;
      const Length tick = Length(std::floor(along / unit()));
      const Length len = complex().side_length(p.patch, side);
      const RC::Segment& s = complex().segment(complex().segment_at(p.patch, side, std::min(std::max<Length>(tick, 0), len - 1), 1));
      if(!s.glued)
      {
        p.u = std::min(std::max(p.u, 0.0), w);
        p.v = std::min(std::max(p.v, 0.0), h);
        return false;
      }
      const std::array<double, 2> q = apply(s.map, std::array<double, 2>{p.u / unit(), p.v / unit()});
      p.patch = complex().segment(s.partner).rectangle;
      p.u = q[0] * unit();
      p.v = q[1] * unit();
    }
    return false;
  }

  // --- Bezier elements ------------------------------------------------------------------------
  std::size_t number_of_bezier_elements() const { return mesh_.number_of_elements(); }

  Bezier_element bezier_element(std::size_t e) const
  {
    const T_mesh::Element& el = mesh_.elements()[e];
    Bezier_element b;
    b.patch = el.rectangle;
    b.u0 = double(el.box.x0) * unit();
    b.u1 = double(el.box.x1) * unit();
    b.v0 = double(el.box.y0) * unit();
    b.v1 = double(el.box.y1) * unit();
    b.control_points = bezier_points_[e];
    return b;
  }

  /// The element that contains (patch, u, v) (on element lines: the one above and to the right,
  /// except at the far sides of the patch).
  std::size_t locate_element(std::size_t patch, double u, double v) const
  {
    std::array<double, 2> x;
    Direction bias;
    to_ticks(patch, u, v, x, bias);
    return mesh_.locate_element(patch, x, bias);
  }

  /// Bezier extraction of element e: the Bernstein coefficients of every blending function that
  /// does not vanish on it (one row per control point).
  void extraction(std::size_t e, std::vector<Extraction_row>& rows) const
  {
    rows.clear();
    for(const T_mesh::Support* s = mesh_.supports(e).first; s != mesh_.supports(e).second; ++s)
    {
      std::array<double, 16> c;
      support_coefficients(*s, e, c);
      const std::size_t cp = mesh_.pieces()[s->piece].control_point;
      auto it = std::find_if(rows.begin(), rows.end(), [&](const Extraction_row& r) { return r.first == cp; });
      if(it == rows.end())
        rows.emplace_back(cp, c);
      else
        for(int i = 0; i < 16; ++i)
          it->second[std::size_t(i)] += c[std::size_t(i)];
    }
  }

  /// The Greville point of a control point (the averages of the inner knots of its
  /// representative blending function), where interpolation conditions are natural.
  Parameter greville_point(std::size_t cp) const
  {
    const T_mesh::Piece& p = mesh_.pieces()[mesh_.control_points()[cp].pieces[0]];
    const std::array<double, 2> g{(double(p.knots[0][1]) + double(p.knots[0][2]) + double(p.knots[0][3])) / 3,
                                  (double(p.knots[1][1]) + double(p.knots[1][2]) + double(p.knots[1][3])) / 3};
    for(std::size_t s = p.first_sheet; s < p.first_sheet + p.sheet_count; ++s)
    {
      const T_mesh::Sheet& sh = mesh_.sheets()[s];
      const std::array<double, 2> q = apply(sh.map, g);
      if(q[0] >= double(sh.box.x0) && q[0] <= double(sh.box.x1) && q[1] >= double(sh.box.y0) && q[1] <= double(sh.box.y1))
        return Parameter{sh.rectangle, q[0] * unit(), q[1] * unit()};
    }
    return Parameter{p.rectangle, double(p.anchor[0]) * unit(), double(p.anchor[1]) * unit()};
  }

  // --- refinement -----------------------------------------------------------------------------
  /// Splits the given cells (ids of mesh().cells()) into four with the analysis-suitable and
  /// nested closure, and inserts the knots: the surface does not change (to round-off).
  T_mesh::Refinement_report refine(const std::vector<std::size_t>& cells)
  {
    const T_spline_surface old = *this;
    T_mesh::Refinement_report r = mesh_.refine(cells);
    transfer_from(old);
    return r;
  }

  T_mesh::Refinement_report refine_uniformly() { return refine(mesh_.cells()); }

private:
  struct Full_value
  {
    std::size_t control_point;
    double d[6]; // value, du, dv, duu, duv, dvv
  };

  static Coordinates cross(const Coordinates& a, const Coordinates& b)
  {
    return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
  }

  static std::array<double, 2> apply(const Chart_map& m, const std::array<double, 2>& p)
  {
    const std::array<double, 2> r = m.rotate(p);
    return {r[0] + double(m.tx), r[1] + double(m.ty)};
  }

  Derivatives make_derivatives(const Coordinates d[6]) const
  {
    auto vec = [](const Coordinates& c) { return Vector_3(c[0], c[1], c[2]); };
    return Derivatives{Point_3(d[0][0], d[0][1], d[0][2]), vec(d[1]), vec(d[2]), vec(d[3]), vec(d[4]), vec(d[5])};
  }

  // Parameter to ticks, clamped to the patch, with the bias that picks a cell inside it.
  void to_ticks(std::size_t patch, double u, double v, std::array<double, 2>& x, Direction& bias) const
  {
    const double w = double(complex().width(patch)), h = double(complex().height(patch));
    x[0] = std::min(std::max(u / unit(), 0.0), w);
    x[1] = std::min(std::max(v / unit(), 0.0), h);
    bias = Direction{x[0] < w ? 1 : -1, x[1] < h ? 1 : -1};
  }

  // d[0] point, d[1] du, d[2] dv, d[3] duu, d[4] duv, d[5] dvv (up to `order`).
  void evaluate(std::size_t patch, double u, double v, int order, Coordinates d[6]) const
  {
    std::array<double, 2> x;
    Direction bias;
    to_ticks(patch, u, v, x, bias);
    const std::size_t e = mesh_.locate_element(patch, x, bias);
    const T_mesh::Box& b = mesh_.elements()[e].box;
    const double hx = double(b.x1 - b.x0), hy = double(b.y1 - b.y0);
    double bu[4][4], bv[4][4];
    internal::bernstein_basis((x[0] - double(b.x0)) / hx, order, bu);
    internal::bernstein_basis((x[1] - double(b.y0)) / hy, order, bv);
    const std::array<Coordinates, 16>& q = bezier_points_[e];
    static const int du[6] = {0, 1, 0, 2, 1, 0}, dv[6] = {0, 0, 1, 0, 1, 2};
    const int count = order == 0 ? 1 : (order == 1 ? 3 : 6);
    const double su = 1 / (hx * unit()), sv = 1 / (hy * unit());
    for(int k = 0; k < count; ++k)
    {
      Coordinates acc{{0, 0, 0}};
      for(int j = 0; j < 4; ++j)
      {
        Coordinates row{{0, 0, 0}};
        for(int i = 0; i < 4; ++i)
        {
          const double w = bu[du[k]][i];
          const Coordinates& c = q[std::size_t(i + 4 * j)];
          row[0] += w * c[0];
          row[1] += w * c[1];
          row[2] += w * c[2];
        }
        const double w = bv[dv[k]][j];
        acc[0] += w * row[0];
        acc[1] += w * row[1];
        acc[2] += w * row[2];
      }
      const double scale = std::pow(su, du[k]) * std::pow(sv, dv[k]);
      d[k] = Coordinates{{acc[0] * scale, acc[1] * scale, acc[2] * scale}};
    }
  }

  // Bernstein coefficients of one piece (through one sheet) on element e, in the element's
  // orientation.
  void support_coefficients(const T_mesh::Support& s, std::size_t e, std::array<double, 16>& c) const
  {
    const T_mesh::Piece& p = mesh_.pieces()[s.piece];
    const T_mesh::Sheet& sh = mesh_.sheets()[s.sheet];
    T_mesh::Box pre;
    std::array<std::array<double, 4>, 2> rows;
    for(int axis = 0; axis < 2; ++axis)
    {
      const std::size_t span = mesh_.span_of(s, e, axis, &pre);
      if(span == T_mesh::none)
      {
        rows[std::size_t(axis)] = {{0, 0, 0, 0}};
        continue;
      }
      // Shift the knots so that the element starts at 0: integers, exact in double.
      const Length origin = pre.lo(axis);
      std::array<double, 5> k;
      for(std::size_t i = 0; i < 5; ++i)
        k[i] = double(p.knots[std::size_t(axis)][i] - origin);
      rows[std::size_t(axis)] = internal::bernstein_row(k, span, 0.0, double(pre.hi(axis) - origin));
    }
    // Element index (i, j) to the piece's index (i', j'): rotate the centred index offsets.
    const Chart_map back = sh.map.inverse();
    for(int j = 0; j < 4; ++j)
      for(int i = 0; i < 4; ++i)
      {
        const Direction o = back.rotate(Direction{2 * i - 3, 2 * j - 3});
        c[std::size_t(i + 4 * j)] = rows[0][std::size_t((o[0] + 3) / 2)] * rows[1][std::size_t((o[1] + 3) / 2)];
      }
  }

  void compute_bezier_points(std::size_t e)
  {
    std::array<Coordinates, 16>& q = bezier_points_[e];
    for(Coordinates& c : q)
      c = Coordinates{{0, 0, 0}};
    for(const T_mesh::Support* s = mesh_.supports(e).first; s != mesh_.supports(e).second; ++s)
    {
      std::array<double, 16> c;
      support_coefficients(*s, e, c);
      const Coordinates& p = control_points_[mesh_.pieces()[s->piece].control_point];
      for(std::size_t i = 0; i < 16; ++i)
        for(std::size_t k = 0; k < 3; ++k)
          q[i][k] += c[i] * p[k];
    }
  }

  void compute_all_bezier_points()
  {
    bezier_points_.assign(mesh_.number_of_elements(), std::array<Coordinates, 16>());
    internal::for_each_index<CGAL::Parallel_if_available_tag>(mesh_.number_of_elements(),
                                                              [&](std::size_t e) { compute_bezier_points(e); });
  }

  // Elements on which a control point does not vanish (built on first use).
  std::vector<std::size_t> elements_of_control_point(std::size_t cp)
  {
    if(element_of_cp_begin_.empty())
    {
      std::vector<std::pair<std::size_t, std::size_t>> pairs;
      for(std::size_t e = 0; e < mesh_.number_of_elements(); ++e)
        for(const T_mesh::Support* s = mesh_.supports(e).first; s != mesh_.supports(e).second; ++s)
          pairs.emplace_back(mesh_.pieces()[s->piece].control_point, e);
      std::sort(pairs.begin(), pairs.end());
      pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
      element_of_cp_begin_.assign(control_points_.size() + 1, 0);
      element_of_cp_.clear();
      for(const auto& pr : pairs)
      {
        ++element_of_cp_begin_[pr.first + 1];
        element_of_cp_.push_back(pr.second);
      }
      for(std::size_t i = 0; i < control_points_.size(); ++i)
        element_of_cp_begin_[i + 1] += element_of_cp_begin_[i];
    }
    return std::vector<std::size_t>(element_of_cp_.begin() + std::ptrdiff_t(element_of_cp_begin_[cp]),
                                    element_of_cp_.begin() + std::ptrdiff_t(element_of_cp_begin_[cp + 1]));
  }

  void blending_values(std::size_t patch, double u, double v, std::vector<Full_value>& out) const
  {
    out.clear();
    std::array<double, 2> x;
    Direction bias;
    to_ticks(patch, u, v, x, bias);
    const std::size_t e = mesh_.locate_element(patch, x, bias);
    const T_mesh::Box& eb = mesh_.elements()[e].box;
    // Offsets from the element corner are exact; evaluating near the origin keeps them so.
    const std::array<double, 2> offset{{x[0] - double(eb.x0), x[1] - double(eb.y0)}};
    for(const T_mesh::Support* s = mesh_.supports(e).first; s != mesh_.supports(e).second; ++s)
    {
      const T_mesh::Piece& p = mesh_.pieces()[s->piece];
      const Chart_map back = mesh_.sheets()[s->sheet].map.inverse();
      const std::array<double, 2> d = back.rotate(offset);
      const Lattice_point corner = back(Lattice_point{eb.x0, eb.y0});
      double f[2][3];
      for(int axis = 0; axis < 2; ++axis)
      {
        T_mesh::Box pre;
        const std::size_t span = mesh_.span_of(*s, e, axis, &pre);
        const Length origin = pre.lo(axis);
        std::array<double, 5> k;
        for(std::size_t i = 0; i < 5; ++i)
          k[i] = double(p.knots[std::size_t(axis)][i] - origin);
        if(span == T_mesh::none)
          f[axis][0] = f[axis][1] = f[axis][2] = 0;
        else
          internal::cubic_bspline(k, span, double(corner[std::size_t(axis)] - origin) + d[std::size_t(axis)], f[axis]);
      }
      // Derivatives in the piece's chart, then turned into the patch's chart.
      const double gx = f[0][1] * f[1][0], gy = f[0][0] * f[1][1];
      const double hxx = f[0][2] * f[1][0], hxy = f[0][1] * f[1][1], hyy = f[0][0] * f[1][2];
      const Chart_map& m = mesh_.sheets()[s->sheet].map;
      const std::array<double, 2> g = m.rotate(std::array<double, 2>{gx, gy});
      const std::array<double, 2> c0 = m.rotate(std::array<double, 2>{hxx, hxy}),
                                  c1 = m.rotate(std::array<double, 2>{hxy, hyy});
      // H_patch = R H R^T: rotate the columns, then the rows.
      const std::array<double, 2> r0 = m.rotate(std::array<double, 2>{c0[0], c1[0]}),
                                  r1 = m.rotate(std::array<double, 2>{c0[1], c1[1]});
      const double u1 = 1 / unit(), u2 = u1 * u1;
      out.push_back(Full_value{p.control_point,
                               {f[0][0] * f[1][0], g[0] * u1, g[1] * u1, r0[0] * u2, r0[1] * u2, r1[1] * u2}});
    }
  }

  // New control points from an old surface whose space is nested in this one: the dual
  // functional of a blending function is the blossom, at its inner knots, of the polynomial
  // piece of the old surface on any old element that overlaps its support. Elements can be
  // thin (T-junction extensions close to a line), so the one that needs the least
  // extrapolation of the blossom arguments is used.
  // A blending function that did not change keeps its coefficient exactly (same functional).
  void transfer_from(const T_spline_surface& old)
  {
    typedef std::tuple<std::size_t, Length, Length, int, int, int, int> Key;
    auto key_of = [](const T_mesh::Piece& p) {
      return Key(p.rectangle, p.anchor[0], p.anchor[1], p.quadrant[0], p.quadrant[1], int(p.variant[0]), int(p.variant[1]));
    };
    std::map<Key, std::size_t> old_piece;
    for(std::size_t i = 0; i < old.mesh_.pieces().size(); ++i)
      old_piece.emplace(key_of(old.mesh_.pieces()[i]), i);
    control_points_.assign(mesh_.number_of_control_points(), Coordinates{{0, 0, 0}});
    for(std::size_t cp = 0; cp < control_points_.size(); ++cp)
    {
      const T_mesh::Piece& p = mesh_.pieces()[mesh_.control_points()[cp].pieces[0]];
      auto same = old_piece.find(key_of(p));
      if(same != old_piece.end() && old.mesh_.pieces()[same->second].knots == p.knots)
      {
        control_points_[cp] = old.control_points_[old.mesh_.pieces()[same->second].control_point];
        continue;
      }
      double best = std::numeric_limits<double>::max(), tx[3] = {0, 0, 0}, ty[3] = {0, 0, 0};
      std::size_t best_element = 0;
      for(std::size_t s = p.first_sheet; s < p.first_sheet + p.sheet_count; ++s)
      {
        const T_mesh::Sheet& sh = mesh_.sheets()[s];
        Lattice_point a[3];
        for(std::size_t i = 0; i < 3; ++i)
          a[i] = sh.map(Lattice_point{p.knots[0][i + 1], p.knots[1][i + 1]});
        old.mesh_.for_each_element_overlapping(sh.rectangle, sh.box, [&](std::size_t e) {
          const T_mesh::Box& b = old.mesh_.elements()[e].box;
          double ux[3], uy[3], ex = 0, ey = 0;
          for(std::size_t i = 0; i < 3; ++i)
          {
            ux[i] = double(a[i][0] - b.x0) / double(b.x1 - b.x0);
            uy[i] = double(a[i][1] - b.y0) / double(b.y1 - b.y0);
            ex = std::max(ex, std::abs(2 * ux[i] - 1));
            ey = std::max(ey, std::abs(2 * uy[i] - 1));
          }
          const double cost = std::max(ex, 1.0) * std::max(ey, 1.0);
          if(cost < best)
          {
            best = cost;
            best_element = e;
            std::copy(ux, ux + 3, tx);
            std::copy(uy, uy + 3, ty);
          }
        });
      }
      const std::array<Coordinates, 16>& q = old.bezier_points_[best_element];
      std::array<Coordinates, 4> column;
      for(std::size_t j = 0; j < 4; ++j)
      {
        std::array<Coordinates, 4> row;
        for(std::size_t i = 0; i < 4; ++i)
          row[i] = q[i + 4 * j];
        column[j] = blossom(row, tx);
      }
      control_points_[cp] = blossom(column, ty);
    }
    // The surface did not change: an element that existed before keeps its Bezier points.
    std::map<std::tuple<std::size_t, Length, Length, Length, Length>, std::size_t> old_element;
    for(std::size_t e = 0; e < old.mesh_.number_of_elements(); ++e)
    {
      const T_mesh::Element& el = old.mesh_.elements()[e];
      old_element.emplace(std::make_tuple(el.rectangle, el.box.x0, el.box.y0, el.box.x1, el.box.y1), e);
    }
    bezier_points_.assign(mesh_.number_of_elements(), std::array<Coordinates, 16>());
    element_of_cp_begin_.clear();
    for(std::size_t e = 0; e < mesh_.number_of_elements(); ++e)
    {
      const T_mesh::Element& el = mesh_.elements()[e];
      auto same = old_element.find(std::make_tuple(el.rectangle, el.box.x0, el.box.y0, el.box.x1, el.box.y1));
      if(same != old_element.end())
        bezier_points_[e] = old.bezier_points_[same->second];
      else
        compute_bezier_points(e);
    }
  }

  static Coordinates blossom(const std::array<Coordinates, 4>& q, const double t[3])
  {
    Coordinates r;
    for(std::size_t k = 0; k < 3; ++k)
      r[k] = internal::bezier_blossom(std::array<double, 4>{{q[0][k], q[1][k], q[2][k], q[3][k]}}, t[0], t[1], t[2]);
    return r;
  }

  T_mesh mesh_;
  std::vector<Coordinates> control_points_;
  std::vector<std::array<Coordinates, 16>> bezier_points_;
  std::vector<std::size_t> element_of_cp_begin_, element_of_cp_;
};

} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_T_SPLINE_SURFACE_H
