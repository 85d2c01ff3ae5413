// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The flat chart of a holomorphic form is singular at its zeros: around a zero of order k - 1
// (an interior EP of valence 4k) the flat coordinate is w = z^k in a smooth coordinate z of the
// surface, so the surface grows like |w|^(1/k) from the zero, which no bicubic patch follows, and
// the chart squeezes the mesh there (few samples hold the surface). This moves the chart points
// near each such zero radially, |w| = rho * phi(|t| / rho) with phi(s) ~ s^k at 0 and phi = id
// from s = 1 on (C2 there): in t the surface has bounded derivatives and the samples are spread
// evenly. The move is radial about the zero in every chart that holds it, so it commutes with
// the gluings; rho stays short of the other layout vertices and of the sides not through the
// zero, so every rectangle is mapped onto itself and the layout is unchanged (design notes,
// "Easing the chart at the zeros").
//
// The boundary has the same singularity where it is sharp: a boundary vertex whose faces span the
// angle theta on the surface and the angle phi in the chart (pi on a side, a quarter turn at a
// rectangle corner) is mapped like w = z^(phi / theta). At a corner of 30 degrees on a rectangle
// corner, or an ear of 45 degrees on a side, the neighbours come 3 or 4 orders of magnitude closer
// to it in the chart than on the surface, and the surface cannot reach them. Those vertices get the
// same radial move, with k = phi / theta, on a half or quarter disk that stays in their rectangle.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_EASE_CHART_AT_ZEROS_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_EASE_CHART_AT_ZEROS_H

#include <CGAL/T_spline_fitting/Chart_point.h>
#include <CGAL/T_spline_fitting/Rectangle_complex.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

/// phi(s) = s^k (a + b s + c s^2) on [0, 1] with phi(1) = 1, phi'(1) = 1, phi''(1) = 0, which
/// give a = k (k + 1) / 2, b = 1 - k^2, c = k (k - 1) / 2.
class Zero_easing_profile
{
public:
  explicit Zero_easing_profile(double k) : k_(k), a_(0.5 * k * (k + 1)), b_(1 - k * k), c_(0.5 * k * (k - 1)) {}
  double phi(double s) const { return s >= 1 ? s : std::pow(s, k_) * (a_ + s * (b_ + s * c_)); }
  /// phi^-1 by bisection. phi increases on [0, 1] for every k > 1: phi'(s) = s^(k-1) q(s) with
  /// q(1) = 1 and the quadratic q decreasing up to s = (k + 1)^2 / (k (k + 2)) > 1.
  double inverse(double r) const
  {
    if(r >= 1)
      return r;
    double lo = 0, hi = 1;
    for(int i = 0; i < 60; ++i)
    {
      const double m = 0.5 * (lo + hi);
      (phi(m) < r ? lo : hi) = m;
    }
    return 0.5 * (lo + hi);
  }

private:
  double k_, a_, b_, c_;
};

struct Eased_zero
{
  std::size_t layout_vertex = 0;
  int valence = 0;
  double radius = 0; ///< rho, flat
};

/// The zeros to ease (interior EPs of valence > 4) and their radii.
inline std::vector<Eased_zero> zeros_to_ease(const Rectangle_complex& c)
{
  const double unit = c.unit();
  const std::vector<Rectangle_complex::Layout_vertex>& vertices = c.layout_vertices();
  auto is_zero = [](const Rectangle_complex::Layout_vertex& v) { return !v.on_boundary && v.valence > 4; };
  // Every layout-vertex occurrence on each rectangle's boundary, and whether it is a zero.
  struct Occurrence
  {
    double x, y;
    bool zero;
  };
  std::vector<std::vector<Occurrence>> occurrences(c.number_of_rectangles());
  for(const Rectangle_complex::Layout_vertex& v : vertices)
    for(const Rectangle_complex::Incidence& i : v.incidences)
      occurrences[i.rectangle].push_back(Occurrence{double(i.point[0]) * unit, double(i.point[1]) * unit, is_zero(v)});
  std::vector<Eased_zero> zeros;
  for(std::size_t z = 0; z < vertices.size(); ++z)
  {
    const Rectangle_complex::Layout_vertex& v = vertices[z];
    if(!is_zero(v))
      continue;
    // The disk stays inside every rectangle around the zero (sides not through it), short of the
    // other layout vertices (fixed, so the gluings beyond them are untouched), and apart from the
    // disks of other zeros.
    double radius = HUGE_VAL;
    for(const Rectangle_complex::Incidence& i : v.incidences)
    {
      const double x = double(i.point[0]) * unit, y = double(i.point[1]) * unit;
      const double w = double(c.width(i.rectangle)) * unit, h = double(c.height(i.rectangle)) * unit;
      for(double d : {x, w - x, y, h - y})
        if(d > 0)
          radius = std::min(radius, 0.9 * d);
      for(const Occurrence& o : occurrences[i.rectangle])
      {
        const double d = std::hypot(o.x - x, o.y - y);
        if(d > 0)
          radius = std::min(radius, (o.zero ? 0.45 : 0.9) * d);
      }
    }
    if(radius < HUGE_VAL)
      zeros.push_back(Eased_zero{z, v.valence, radius});
  }
  return zeros;
}

/// A disk of the chart whose points are moved radially: the chart behaves like w = z^power
/// around its centre, which lies in rectangle `patch`.
struct Easing_disk
{
  std::size_t patch = 0;
  double x = 0, y = 0, radius = 0;
  double power = 1;
};

/// The angle that the faces of every boundary vertex of `mesh` span at it (0 at interior
/// vertices), indexed by `vim`.
template <typename TriangleMesh, typename VertexPointMap, typename VertexIndexMap>
std::vector<double> boundary_vertex_angles(const TriangleMesh& mesh, VertexPointMap vpm, VertexIndexMap vim)
{
  auto point = [&](auto v) {
    const auto& p = get(vpm, v);
    return Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  };
  std::vector<double> angle(num_vertices(mesh), 0.0);
  for(auto h : halfedges(mesh))
  {
    if(is_border(h, mesh) || !is_border(target(h, mesh), mesh))
      continue;
    const Eigen::Vector3d o = point(target(h, mesh));
    const Eigen::Vector3d a = point(source(h, mesh)) - o, b = point(target(next(h, mesh), mesh)) - o;
    angle[get(vim, target(h, mesh))] += std::atan2(a.cross(b).norm(), a.dot(b));
  }
  return angle;
}

/// The smallest power w = z^k at a sharp boundary vertex that is eased: boundary angles above
/// 120 degrees on a side (60 at a corner) squeeze the chart too little to matter.
constexpr double min_boundary_easing_power = 1.5;

/// The sharp boundary vertices to ease (see the top of this file). `boundary_angle[i]` is the
/// angle that the faces of vertex i span on the surface, or 0 if it is not on the boundary.
/// Each disk stays in the rectangle of its vertex (short of the sides not through it and of the
/// layout vertices), off the zeros' disks, and apart from the other such disks.
inline std::vector<Easing_disk> boundary_vertices_to_ease(const Rectangle_complex& c,
                                                          const std::vector<Chart_point>& chart,
                                                          const std::vector<double>& boundary_angle,
                                                          const std::vector<Easing_disk>& zero_disks)
{
  const double unit = c.unit(), pi = 3.14159265358979323846;
  const double touching = 4 * unit; // chart points within a few ticks of a side or vertex lie on it
  struct Occurrence
  {
    double x, y;
    int corners; // rectangle corners at the layout vertex, or 0 if the vertex has several rectangles
  };
  std::vector<std::vector<Occurrence>> occurrences(c.number_of_rectangles());
  for(const Rectangle_complex::Layout_vertex& v : c.layout_vertices())
    for(const Rectangle_complex::Incidence& i : v.incidences)
      occurrences[i.rectangle].push_back(Occurrence{double(i.point[0]) * unit, double(i.point[1]) * unit,
                                                    v.incidences.size() == 1 ? v.valence : 0});
  std::vector<Easing_disk> disks;
  for(std::size_t i = 0; i < chart.size() && i < boundary_angle.size(); ++i)
  {
    const Chart_point& p = chart[i];
    if(!(boundary_angle[i] > 0) || p.patch >= c.number_of_rectangles())
      continue;
    double chart_angle = pi; // on a side
    double radius = HUGE_VAL;
    for(const Occurrence& o : occurrences[p.patch])
    {
      const double d = std::hypot(o.x - p.u, o.y - p.v);
      if(d <= touching)
        chart_angle = o.corners * 0.5 * pi; // 0 at a layout vertex shared by rectangles: not eased
      else
        radius = std::min(radius, 0.9 * d);
    }
    const double power = chart_angle / boundary_angle[i];
    if(power < min_boundary_easing_power)
      continue;
    const double w = double(c.width(p.patch)) * unit, h = double(c.height(p.patch)) * unit;
    for(double d : {p.u, w - p.u, p.v, h - p.v})
      if(d > touching)
        radius = std::min(radius, 0.9 * d);
    for(const Easing_disk& z : zero_disks)
      if(z.patch == p.patch)
        radius = std::min(radius, 0.9 * std::max(0.0, std::hypot(z.x - p.u, z.y - p.v) - z.radius));
    if(radius < HUGE_VAL && radius > touching)
      disks.push_back(Easing_disk{p.patch, p.u, p.v, radius, power});
  }
  // Sharp vertices next to each other (a ragged rim) share the room between them.
  for(Easing_disk& a : disks)
    for(const Easing_disk& b : disks)
      if(&a != &b && a.patch == b.patch)
        a.radius = std::min(a.radius, 0.45 * std::hypot(a.x - b.x, a.y - b.y));
  disks.erase(std::remove_if(disks.begin(), disks.end(), [&](const Easing_disk& d) { return !(d.radius > touching); }),
              disks.end());
  return disks;
}

/// The chart with the points near every zero, and near every sharp boundary vertex when
/// `boundary_angle` is given (see boundary_vertices_to_ease()), moved (see the top of this file);
/// `chart` itself when there is nothing to ease. `eased_zeros` and `eased_boundary_vertices`, if
/// given, receive the counts.
inline std::vector<Chart_point> ease_chart_at_zeros(const Rectangle_complex& c, const std::vector<Chart_point>& chart,
                                                    std::size_t* eased_zeros = nullptr,
                                                    const std::vector<double>& boundary_angle = std::vector<double>(),
                                                    std::size_t* eased_boundary_vertices = nullptr)
{
  const std::vector<Eased_zero> zeros = zeros_to_ease(c);
  if(eased_zeros)
    *eased_zeros = zeros.size();
  std::vector<Easing_disk> disks;
  for(const Eased_zero& z : zeros)
    for(const Rectangle_complex::Incidence& i : c.layout_vertices()[z.layout_vertex].incidences)
      disks.push_back(Easing_disk{i.rectangle, double(i.point[0]) * c.unit(), double(i.point[1]) * c.unit(), z.radius,
                                  0.25 * z.valence});
  const std::vector<Easing_disk> sharp = boundary_vertices_to_ease(c, chart, boundary_angle, disks);
  if(eased_boundary_vertices)
    *eased_boundary_vertices = sharp.size();
  disks.insert(disks.end(), sharp.begin(), sharp.end());
  if(disks.empty())
    return chart;
  std::vector<Zero_easing_profile> profiles;
  profiles.reserve(disks.size());
  for(const Easing_disk& d : disks)
    profiles.emplace_back(d.power);
  std::vector<std::vector<std::size_t>> in_patch(c.number_of_rectangles());
  for(std::size_t k = 0; k < disks.size(); ++k)
    in_patch[disks[k].patch].push_back(k);
  std::vector<Chart_point> eased = chart;
  for(Chart_point& p : eased)
  {
    if(p.patch >= in_patch.size())
      continue;
    for(std::size_t k : in_patch[p.patch])
    {
      const Easing_disk& z = disks[k];
      const double dx = p.u - z.x, dy = p.v - z.y, r = std::hypot(dx, dy);
      if(r >= z.radius || r == 0)
        continue;
      const double scale = z.radius * profiles[k].inverse(r / z.radius) / r;
      p.u = z.x + scale * dx;
      p.v = z.y + scale * dy;
      break; // the disks do not overlap
    }
  }
  return eased;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_EASE_CHART_AT_ZEROS_H
