// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An opt-in repair of the input: every spike (mesh_faceting.h: a vertex standing steeply out of
// the plane of its nearly planar neighbours) is moved onto that plane. A spike higher than the
// position tolerance keeps both tolerances from holding near it (a smooth surface within the
// tolerance of its tip bends as steeply as the spike, while the vertex normals say the surface is
// flat there), so the user may choose to treat it as the defect it usually is. It changes the
// geometry the surface is measured against, which is why it is never applied unasked.

#ifndef CGAL_T_SPLINE_FITTING_FLATTEN_SPIKES_H
#define CGAL_T_SPLINE_FITTING_FLATTEN_SPIKES_H

#include <CGAL/T_spline_fitting/mesh_faceting.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {

struct Spike_flattening
{
  std::size_t flattened = 0;
  double largest_move = 0; ///< relative to the bounding-box diagonal
};

/// Moves every spike of `mesh` (Mesh_faceting::Spike) onto the least-squares plane of its
/// neighbours. The spikes are found first and then moved, so that the order does not matter;
/// the topology does not change.
/// \tparam TriangleMesh a model of `MutableFaceGraph` whose faces are triangles
/// \param vpm its vertex point map (read and written)
template <typename TriangleMesh, typename VertexPointMap>
Spike_flattening flatten_spikes(TriangleMesh& mesh, VertexPointMap vpm)
{
  typedef typename boost::property_traits<VertexPointMap>::value_type Point_3;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  Spike_flattening result;
  const Bbox_3 box = Polygon_mesh_processing::bbox(mesh, CGAL::parameters::vertex_point_map(vpm));
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  if(num_vertices(mesh) == 0 || !(diagonal > 0))
    return result;
  std::vector<std::pair<vertex_descriptor, Point_3>> moves;
  for(vertex_descriptor v : vertices(mesh))
  {
    Eigen::Vector3d foot;
    if(const auto spike = internal::spike_at(v, mesh, vpm, diagonal, &foot))
    {
      moves.emplace_back(v, Point_3(foot[0], foot[1], foot[2]));
      result.largest_move = (std::max)(result.largest_move, spike->height);
    }
  }
  for(const auto& m : moves)
    put(vpm, m.first, m.second);
  result.flattened = moves.size();
  return result;
}

} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_FLATTEN_SPIKES_H
