// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What both CAD writers need to know about a Bezier_patch_complex besides its entities: its
// size (for the resolution written in the file) and its shells, the connected components of the
// face-adjacency through shared edges, each closed or with boundary.

#ifndef CGAL_T_SPLINE_FITTING_IO_INTERNAL_PATCH_COMPLEX_FACTS_H
#define CGAL_T_SPLINE_FITTING_IO_INTERNAL_PATCH_COMPLEX_FACTS_H

#include <CGAL/T_spline_fitting/IO/Bezier_patch_complex.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace IO {
namespace internal {

struct Patch_complex_scale
{
  double max_coordinate = 0.; ///< largest |x|, |y| or |z| of any control point
  double bbox_diagonal = 0.;
  /// Two points closer than this are the same point: 1e-9 of the model's size (its diagonal or,
  /// far from the origin, its coordinates, where round-off is larger). Written to the files as
  /// the uncertainty / minimum resolution, never below OCCT's confusion distance 1e-7.
  double tolerance = 0.;
  double resolution = 0.;
};

template <typename Function>
void for_each_point(const Bezier_patch_complex& c, const Function& f)
{
  for(const Bezier_patch_complex::Point& p : c.vertices)
    f(p);
  for(const Bezier_patch_complex::Edge& e : c.edges)
    for(const Bezier_patch_complex::Point& p : e.curve)
      f(p);
  for(const Bezier_patch_complex::Face& face : c.faces)
    for(const Bezier_patch_complex::Point& p : face.control_points)
      f(p);
}

/// The scale of the complex; its points must be finite.
inline Patch_complex_scale patch_complex_scale(const Bezier_patch_complex& c)
{
  Patch_complex_scale s;
  Bezier_patch_complex::Point lo{{HUGE_VAL, HUGE_VAL, HUGE_VAL}}, hi{{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}};
  bool any = false;
  for_each_point(c, [&](const Bezier_patch_complex::Point& p) {
    any = true;
    for(int k = 0; k < 3; ++k)
    {
      lo[k] = (std::min)(lo[k], p[k]);
      hi[k] = (std::max)(hi[k], p[k]);
      s.max_coordinate = (std::max)(s.max_coordinate, std::abs(p[k]));
    }
  });
  if(any)
    s.bbox_diagonal = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                (hi[2] - lo[2]) * (hi[2] - lo[2]));
  s.tolerance = 1e-9 * (std::max)(s.bbox_diagonal, s.max_coordinate);
  s.resolution = (std::max)(1e-7, s.tolerance);
  return s;
}

struct Patch_complex_shell
{
  std::vector<std::size_t> faces; ///< increasing
  bool closed = true;             ///< every edge of the shell is used by two of its faces
};

/// The shells of a valid complex (see validate_patch_complex), ordered by their first face.
inline std::vector<Patch_complex_shell> patch_complex_shells(const Bezier_patch_complex& c)
{
  // Union-find over faces; an edge joins the faces that use it.
  std::vector<std::size_t> parent(c.faces.size());
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto find = [&](std::size_t f) {
    while(parent[f] != f)
      f = parent[f] = parent[parent[f]];
    return f;
  };
  const std::size_t none = std::size_t(-1);
  std::vector<std::size_t> first_face(c.edges.size(), none);
  std::vector<int> uses(c.edges.size(), 0);
  for(std::size_t f = 0; f < c.faces.size(); ++f)
    for(const Bezier_patch_complex::Oriented_edge& oe : c.faces[f].loop)
    {
      ++uses[oe.edge];
      if(first_face[oe.edge] == none)
        first_face[oe.edge] = f;
      else
        parent[find(f)] = find(first_face[oe.edge]);
    }

  std::vector<Patch_complex_shell> shells;
  std::vector<std::size_t> shell_of_root(c.faces.size(), none);
  for(std::size_t f = 0; f < c.faces.size(); ++f)
  {
    std::size_t& s = shell_of_root[find(f)];
    if(s == none)
    {
      s = shells.size();
      shells.emplace_back();
    }
    shells[s].faces.push_back(f);
    for(const Bezier_patch_complex::Oriented_edge& oe : c.faces[f].loop)
      if(uses[oe.edge] != 2)
        shells[s].closed = false;
  }
  return shells;
}

} // namespace internal
} // namespace IO
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_IO_INTERNAL_PATCH_COMPLEX_FACTS_H
