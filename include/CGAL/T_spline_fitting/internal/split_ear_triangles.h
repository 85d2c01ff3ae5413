// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Triangles whose three vertices lie on the boundary ("ears" of scanned meshes) are mapped onto a
// segment by a map that sends each side of the boundary onto a line. Every such triangle has an
// interior edge with both ends on the boundary (a chord); splitting the chords at their midpoints
// gives every triangle an interior vertex. A centroid split would not do: the chord itself would
// still map onto the boundary line and fold the triangles on its two sides. Input vertices keep
// their indices; the midpoints follow, so maps back to the input are trivial.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_SPLIT_EAR_TRIANGLES_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_SPLIT_EAR_TRIANGLES_H

#include <CGAL/T_spline_fitting/internal/Indexed_triangle_mesh.h>

#include <array>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

struct Ear_split
{
  std::vector<std::array<std::size_t, 3> > faces;   ///< faces of the split mesh, ccw
  std::vector<std::array<double, 3> > points;       ///< input points, then one midpoint per split edge
  std::vector<std::size_t> split_edges;             ///< input edge of the added vertex input_vertices + i
  std::size_t ear_faces = 0;                        ///< input faces with three boundary vertices
};

inline Ear_split split_ear_triangles(const Indexed_triangle_mesh& m, const std::vector<std::array<double, 3> >& points)
{
  Ear_split s;
  s.points = points;
  std::vector<std::size_t> midpoint(m.ne, no_index);
  for(std::size_t e = 0; e < m.ne; ++e)
  {
    const std::size_t a = m.edge_vertex[e][0], b = m.edge_vertex[e][1];
    if(m.is_border_edge(e) || !m.on_border[a] || !m.on_border[b])
      continue;
    midpoint[e] = s.points.size();
    s.points.push_back({{0.5 * (points[a][0] + points[b][0]), 0.5 * (points[a][1] + points[b][1]),
                         0.5 * (points[a][2] + points[b][2])}});
    s.split_edges.push_back(e);
  }
  for(std::size_t f = 0; f < m.nf; ++f)
  {
    const std::array<std::size_t, 3>& v = m.face_vertex[f];
    s.ear_faces += m.on_border[v[0]] && m.on_border[v[1]] && m.on_border[v[2]];
    std::array<std::size_t, 3> mid;
    int split = 0, unsplit = 0;
    for(int i = 0; i < 3; ++i)
    {
      mid[i] = midpoint[m.face_edge[f][i]];
      if(mid[i] != no_index) ++split;
      else unsplit = i;
    }
    if(split == 0)
      s.faces.push_back(v);
    else if(split == 1)
    {
      int i = 0;
      while(mid[i] == no_index) ++i;
      s.faces.push_back({{v[i], mid[i], v[(i + 2) % 3]}});
      s.faces.push_back({{mid[i], v[(i + 1) % 3], v[(i + 2) % 3]}});
    }
    else if(split == 2)
    {
      const int i = (unsplit + 1) % 3, j = (unsplit + 2) % 3; // split edges i and j = i + 1
      s.faces.push_back({{mid[i], v[j], mid[j]}});
      s.faces.push_back({{v[i], mid[i], mid[j]}});
      s.faces.push_back({{v[i], mid[j], v[unsplit]}});
    }
    else
    {
      s.faces.push_back({{v[0], mid[0], mid[2]}});
      s.faces.push_back({{mid[0], v[1], mid[1]}});
      s.faces.push_back({{mid[2], mid[1], v[2]}});
      s.faces.push_back({{mid[0], mid[1], mid[2]}});
    }
  }
  return s;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_SPLIT_EAR_TRIANGLES_H
