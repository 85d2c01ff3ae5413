// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The disjoint union of T-spline surfaces: one surface whose rectangle complex holds the
// rectangles of every part, glued only within their part. A mesh of several connected components
// is fitted one component at a time and handed back as one surface, so that every writer and
// every check sees one object (the CAD writers give one shell per connected component).

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_DISJOINT_UNION_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_DISJOINT_UNION_H

#include <CGAL/T_spline_fitting/Check_result.h>
#include <CGAL/T_spline_fitting/T_spline_surface.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

/// Sets `result` to the disjoint union of `parts` (in that order: the control points of part 0
/// come first). The charts of all parts are brought to the finest unit among them; units are
/// powers of two, so this multiplies tick counts by powers of two and changes no surface.
template <typename GeomTraits>
Check_result disjoint_union(const std::vector<const T_spline_surface<GeomTraits>*>& parts,
                            T_spline_surface<GeomTraits>& result)
{
  typedef Rectangle_complex::Length Length;
  if(parts.empty())
    return Check_result::failure("the union of no surfaces is empty");
  double unit = parts.front()->mesh().complex().unit();
  for(const T_spline_surface<GeomTraits>* p : parts)
    unit = std::min(unit, p->mesh().complex().unit());
  constexpr Length max_ticks = Length(1) << 40;

  Rectangle_complex complex(unit);
  int euler_characteristic = 0;
  std::vector<std::pair<std::size_t, T_mesh::Box> > cells;
  // Anchor, quadrant and variants of the first piece identify a control point (tspline_format.h).
  typedef std::tuple<std::size_t, Length, Length, int, int, int, int> Key;
  std::map<Key, std::array<double, 3> > points;
  for(std::size_t k = 0; k < parts.size(); ++k)
  {
    const T_mesh& mesh = parts[k]->mesh();
    const Rectangle_complex& c = mesh.complex();
    const double ratio = c.unit() / unit;
    const Length scale = Length(std::llround(ratio));
    if(scale < 1 || double(scale) != ratio || (scale & (scale - 1)) != 0)
      return Check_result::failure("part " + std::to_string(k) + " has a unit that is not a power of two times the finest");
    const std::size_t offset = complex.number_of_rectangles();
    for(std::size_t r = 0; r < c.number_of_rectangles(); ++r)
    {
      if(c.width(r) > max_ticks / scale || c.height(r) > max_ticks / scale)
        return Check_result::failure("part " + std::to_string(k) + " is too long in the finest unit of the parts");
      complex.add_rectangle(c.width(r) * scale, c.height(r) * scale);
    }
    for(const Rectangle_complex::Gluing& g : c.gluings())
    {
      Rectangle_complex::Side_interval a = g.a, b = g.b;
      a.rectangle += offset;
      b.rectangle += offset;
      a.lo *= scale, a.hi *= scale, b.lo *= scale, b.hi *= scale;
      complex.glue(a, b, Chart_map(g.map.quarter_turns, g.map.tx * scale, g.map.ty * scale));
    }
    euler_characteristic += c.euler_characteristic();
    for(std::size_t id : mesh.cells())
    {
      T_mesh::Box box = mesh.cell(id).box;
      box.x0 *= scale, box.y0 *= scale, box.x1 *= scale, box.y1 *= scale;
      cells.emplace_back(mesh.cell(id).rectangle + offset, box);
    }
    for(std::size_t i = 0; i < mesh.number_of_control_points(); ++i)
    {
      const T_mesh::Piece& p = mesh.pieces()[mesh.control_points()[i].pieces[0]];
      points[Key(p.rectangle + offset, p.anchor[0] * scale, p.anchor[1] * scale, p.quadrant[0], p.quadrant[1],
                 int(p.variant[0]), int(p.variant[1]))] = parts[k]->control_point_coordinates()[i];
    }
  }
  const Check_result layout = complex.finalize(euler_characteristic);
  if(!layout)
    return Check_result::failure("the union of the layouts is invalid: " + layout.message);
  T_mesh mesh;
  const Check_result built = mesh.initialize_from_cells(complex, cells);
  if(!built)
    return Check_result::failure("the union of the T-meshes is invalid: " + built.message);
  if(mesh.number_of_control_points() != points.size())
    return Check_result::failure("the union has " + std::to_string(mesh.number_of_control_points()) +
                                 " control points, its parts " + std::to_string(points.size()));
  std::vector<std::array<double, 3> > coordinates(points.size());
  for(std::size_t i = 0; i < coordinates.size(); ++i)
  {
    const T_mesh::Piece& p = mesh.pieces()[mesh.control_points()[i].pieces[0]];
    const auto found = points.find(Key(p.rectangle, p.anchor[0], p.anchor[1], p.quadrant[0], p.quadrant[1],
                                       int(p.variant[0]), int(p.variant[1])));
    if(found == points.end())
      return Check_result::failure("control point " + std::to_string(i) + " of the union belongs to no part");
    coordinates[i] = found->second;
  }
  T_spline_surface<GeomTraits> u(mesh);
  u.set_control_points(coordinates);
  result = std::move(u);
  return Check_result();
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_DISJOINT_UNION_H
