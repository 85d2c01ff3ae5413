// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The consistency check that the STEP and IGES writers run before writing anything: a complex
// that passes it is a valid B-rep (indices in range, curves ending exactly at their vertices,
// closed loops, every edge used once on the boundary or twice in opposite directions, every loop
// running along the 4 sides of its patch), so CAD systems read the files as sewn shells.

#ifndef CGAL_T_SPLINE_FITTING_IO_INTERNAL_VALIDATE_PATCH_COMPLEX_H
#define CGAL_T_SPLINE_FITTING_IO_INTERNAL_VALIDATE_PATCH_COMPLEX_H

#include <CGAL/T_spline_fitting/IO/Bezier_patch_complex.h>
#include <CGAL/T_spline_fitting/IO/internal/Patch_complex_facts.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace IO {
namespace internal {

typedef std::array<Bezier_patch_complex::Point, 4> Cubic_Bezier_3;

inline double distance(const Bezier_patch_complex::Point& a, const Bezier_patch_complex::Point& b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/// The blossom of a cubic Bezier curve at (t1, t2, t3): de Casteljau with one parameter per level.
inline Bezier_patch_complex::Point blossom(const Cubic_Bezier_3& b, double t1, double t2, double t3)
{
  Cubic_Bezier_3 q = b;
  const double t[3] = {t1, t2, t3};
  for(int level = 0; level < 3; ++level)
    for(int i = 0; i + level < 3; ++i)
      for(int k = 0; k < 3; ++k)
        q[i][k] = (1. - t[level]) * q[i][k] + t[level] * q[i + 1][k];
  return q[0];
}

/// The control points of the piece of `b` over [t0, t1].
inline Cubic_Bezier_3 sub_curve(const Cubic_Bezier_3& b, double t0, double t1)
{
  return {{blossom(b, t0, t0, t0), blossom(b, t0, t0, t1), blossom(b, t0, t1, t1), blossom(b, t1, t1, t1)}};
}

/// The parameter in [lo, 1] of the point of `b` closest to `p`: coarse sampling, then Newton.
inline double closest_parameter(const Cubic_Bezier_3& b, const Bezier_patch_complex::Point& p, double lo)
{
  const int samples = 32;
  double best = lo, best_distance = HUGE_VAL;
  for(int i = 0; i <= samples; ++i)
  {
    const double t = lo + (1. - lo) * i / samples;
    const double d = distance(blossom(b, t, t, t), p);
    if(d < best_distance)
    {
      best_distance = d;
      best = t;
    }
  }
  for(int iteration = 0; iteration < 20; ++iteration)
  {
    const double t = best, s = 1. - t;
    double g = 0., dg = 0.;
    for(int k = 0; k < 3; ++k)
    {
      const double c = s * s * s * b[0][k] + 3 * s * s * t * b[1][k] + 3 * s * t * t * b[2][k] + t * t * t * b[3][k];
      const double d1 = 3 * (s * s * (b[1][k] - b[0][k]) + 2 * s * t * (b[2][k] - b[1][k]) + t * t * (b[3][k] - b[2][k]));
      const double d2 = 6 * (s * (b[2][k] - 2 * b[1][k] + b[0][k]) + t * (b[3][k] - 2 * b[2][k] + b[1][k]));
      g += (c - p[k]) * d1;
      dg += d1 * d1 + (c - p[k]) * d2;
    }
    if(!(dg > 0.))
      break;
    best = (std::min)(1., (std::max)(lo, t - g / dg));
  }
  return best;
}

/// Side 0..3 of a patch, counter-clockwise in (u, v) as the loops run: v = 0, u = 1, v = 1, u = 0.
inline Cubic_Bezier_3 patch_side(const Bezier_patch_complex::Face& face, int side)
{
  static const int index[4][4] = {{0, 1, 2, 3}, {3, 7, 11, 15}, {15, 14, 13, 12}, {12, 8, 4, 0}};
  Cubic_Bezier_3 s;
  for(int i = 0; i < 4; ++i)
    s[i] = face.control_points[index[side][i]];
  return s;
}

inline const char* patch_side_name(int side)
{
  static const char* const names[4] = {"v = 0", "u = 1", "v = 1", "u = 0"};
  return names[side];
}

inline std::size_t start_vertex(const Bezier_patch_complex& c, const Bezier_patch_complex::Oriented_edge& oe)
{
  return oe.forward ? c.edges[oe.edge].source : c.edges[oe.edge].target;
}

inline std::size_t end_vertex(const Bezier_patch_complex& c, const Bezier_patch_complex::Oriented_edge& oe)
{
  return oe.forward ? c.edges[oe.edge].target : c.edges[oe.edge].source;
}

/// The curve of an edge in the direction the loop runs through it.
inline Cubic_Bezier_3 oriented_curve(const Bezier_patch_complex& c, const Bezier_patch_complex::Oriented_edge& oe)
{
  Cubic_Bezier_3 curve = c.edges[oe.edge].curve;
  if(!oe.forward)
    std::reverse(curve.begin(), curve.end());
  return curve;
}

/// Whether the loop of face `f`, from the vertex at the corner (0, 0), is a run of pieces of the
/// side v = 0, then of u = 1, v = 1 and u = 0, each side covered from its start to its end.
inline bool loop_follows_patch_sides(const Bezier_patch_complex& c, std::size_t f, double tolerance,
                                     std::string& message)
{
  const Bezier_patch_complex::Face& face = c.faces[f];
  const std::size_t n = face.loop.size();
  std::size_t start = n;
  for(std::size_t k = 0; k < n && start == n; ++k)
    if(distance(c.vertices[start_vertex(c, face.loop[k])], face.control_points[0]) <= tolerance)
      start = k;
  std::ostringstream why;
  why << "face " << f << ": ";
  if(start == n)
  {
    message = why.str() + "no vertex of its loop is at the corner (u, v) = (0, 0) of its patch";
    return false;
  }
  int side = 0;
  double t = 0.;
  for(std::size_t i = 0; i < n; ++i)
  {
    const std::size_t k = (start + i) % n;
    const std::size_t e = face.loop[k].edge;
    if(side == 4)
    {
      why << "edge " << e << " (loop position " << k << ") comes after the loop has gone round the 4 sides of the patch";
      message = why.str();
      return false;
    }
    const Cubic_Bezier_3 s = patch_side(face, side);
    const Cubic_Bezier_3 curve = oriented_curve(c, face.loop[k]);
    const double t_end = distance(curve[3], s[3]) <= tolerance ? 1. : closest_parameter(s, curve[3], t);
    const Cubic_Bezier_3 piece = sub_curve(s, t, t_end);
    double gap = 0.;
    for(int j = 0; j < 4; ++j)
      gap = (std::max)(gap, distance(piece[j], curve[j]));
    if(!(t_end > t) || gap > tolerance)
    {
      why << "edge " << e << " (loop position " << k << ") is not the next piece of the side " << patch_side_name(side)
          << " of the patch (control points off by " << gap << ", tolerance " << tolerance << ")";
      message = why.str();
      return false;
    }
    t = t_end;
    if(t_end == 1.)
    {
      ++side;
      t = 0.;
    }
  }
  if(side != 4)
  {
    why << "the loop ends on the side " << patch_side_name(side) << " before it has gone round the patch";
    message = why.str();
    return false;
  }
  return true;
}

inline bool is_finite(const Bezier_patch_complex::Point& p)
{
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

/// Checks that `c` is a consistent B-rep; otherwise returns false and says what is wrong, with
/// the index of the vertex, edge or face, in `message`.
inline bool validate_patch_complex(const Bezier_patch_complex& c, std::string& message)
{
  std::ostringstream why;
  auto fail = [&]() {
    message = why.str();
    return false;
  };
  if(c.faces.empty())
  {
    why << "the patch complex has no faces";
    return fail();
  }
  for(std::size_t v = 0; v < c.vertices.size(); ++v)
    if(!is_finite(c.vertices[v]))
    {
      why << "vertex " << v << " has a coordinate that is not a finite number";
      return fail();
    }
  for(std::size_t e = 0; e < c.edges.size(); ++e)
    if(!std::all_of(c.edges[e].curve.begin(), c.edges[e].curve.end(), is_finite))
    {
      why << "edge " << e << " has a control point that is not a finite number";
      return fail();
    }
  for(std::size_t f = 0; f < c.faces.size(); ++f)
    if(!std::all_of(c.faces[f].control_points.begin(), c.faces[f].control_points.end(), is_finite))
    {
      why << "face " << f << " has a control point that is not a finite number";
      return fail();
    }
  const double tolerance = patch_complex_scale(c).tolerance;

  std::vector<bool> vertex_used(c.vertices.size(), false);
  for(std::size_t e = 0; e < c.edges.size(); ++e)
  {
    const Bezier_patch_complex::Edge& edge = c.edges[e];
    if(edge.source >= c.vertices.size() || edge.target >= c.vertices.size())
    {
      why << "edge " << e << " refers to vertex " << (std::max)(edge.source, edge.target) << ", but there are only "
          << c.vertices.size() << " vertices";
      return fail();
    }
    if(edge.curve[0] != c.vertices[edge.source] || edge.curve[3] != c.vertices[edge.target])
    {
      why << "edge " << e << ": its curve does not start and end exactly at its vertices " << edge.source << " and "
          << edge.target;
      return fail();
    }
    if(std::all_of(edge.curve.begin(), edge.curve.end(),
                   [&](const Bezier_patch_complex::Point& p) { return distance(p, edge.curve[0]) <= tolerance; }))
    {
      why << "edge " << e << " has zero length (a collapsed patch side); the CAD writers do not support degenerate edges";
      return fail();
    }
    vertex_used[edge.source] = vertex_used[edge.target] = true;
  }
  for(std::size_t v = 0; v < c.vertices.size(); ++v)
    if(!vertex_used[v])
    {
      why << "vertex " << v << " is used by no edge";
      return fail();
    }

  // Per edge: the faces that use it and in which direction.
  struct Use
  {
    std::size_t face;
    bool forward;
  };
  std::vector<std::vector<Use>> uses(c.edges.size());
  for(std::size_t f = 0; f < c.faces.size(); ++f)
  {
    const std::vector<Bezier_patch_complex::Oriented_edge>& loop = c.faces[f].loop;
    if(loop.empty())
    {
      why << "face " << f << " has an empty loop";
      return fail();
    }
    for(std::size_t k = 0; k < loop.size(); ++k)
      if(loop[k].edge >= c.edges.size())
      {
        why << "face " << f << ": loop position " << k << " refers to edge " << loop[k].edge << ", but there are only "
            << c.edges.size() << " edges";
        return fail();
      }
    for(std::size_t k = 0; k < loop.size(); ++k)
    {
      const Bezier_patch_complex::Oriented_edge& next = loop[(k + 1) % loop.size()];
      if(end_vertex(c, loop[k]) != start_vertex(c, next))
      {
        why << "face " << f << ": the loop is not closed: edge " << loop[k].edge << " ends at vertex "
            << end_vertex(c, loop[k]) << " but the next edge " << next.edge << " starts at vertex "
            << start_vertex(c, next);
        return fail();
      }
      uses[loop[k].edge].push_back(Use{f, loop[k].forward});
    }
  }
  for(std::size_t e = 0; e < c.edges.size(); ++e)
  {
    const std::vector<Use>& u = uses[e];
    if(u.empty())
      why << "edge " << e << " is used by no face";
    else if(u.size() > 2)
      why << "edge " << e << " is used " << u.size() << " times (a non-manifold edge)";
    else if(u.size() == 2 && u[0].face == u[1].face)
      why << "edge " << e << " is used twice by face " << u[0].face << " (a seam); split the face in two";
    else if(u.size() == 2 && u[0].forward == u[1].forward)
      why << "edge " << e << " is run through in the same direction by faces " << u[0].face << " and " << u[1].face
          << ": their orientations disagree";
    else
      continue;
    return fail();
  }

  for(std::size_t f = 0; f < c.faces.size(); ++f)
    if(!loop_follows_patch_sides(c, f, tolerance, message))
      return false;
  return true;
}

} // namespace internal
} // namespace IO
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_IO_INTERNAL_VALIDATE_PATCH_COMPLEX_H
