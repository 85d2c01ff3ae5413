// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The connected component of every face, numbered by the first face of each component in
// faces(tm), so that the numbering does not depend on CGAL internals and every stage (the facts,
// the checks, the split into components) names a component the same way.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_FACE_COMPONENTS_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_FACE_COMPONENTS_H

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/boost/graph/properties.h>

#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

template <typename TriangleMesh>
struct Face_components
{
  typedef decltype(get(CGAL::dynamic_face_property_t<std::size_t>(), std::declval<const TriangleMesh&>())) Map;
  Map component; ///< per face, in [0, count)
  std::size_t count = 0;
};

template <typename TriangleMesh>
Face_components<TriangleMesh> face_components(const TriangleMesh& tm)
{
  Face_components<TriangleMesh> c{get(CGAL::dynamic_face_property_t<std::size_t>(), tm), 0};
  c.count = Polygon_mesh_processing::connected_components(tm, c.component);
  std::vector<std::size_t> order(c.count, std::size_t(-1));
  std::size_t next = 0;
  for(auto f : faces(tm))
    if(order[get(c.component, f)] == std::size_t(-1))
      order[get(c.component, f)] = next++;
  for(auto f : faces(tm))
    put(c.component, f, order[get(c.component, f)]);
  return c;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_FACE_COMPONENTS_H
