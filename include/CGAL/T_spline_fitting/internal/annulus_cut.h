// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An annulus cut open along a shortest edge path between its two boundary loops, and the integer
// closed cochain dual to that cut (-1 on the edges leaving the path to its left, 0 elsewhere): its
// period around the annulus is 1.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_ANNULUS_CUT_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_ANNULUS_CUT_H

#include <CGAL/T_spline_fitting/internal/Indexed_triangle_mesh.h>
#include <CGAL/T_spline_fitting/internal/closed_cocycles.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

struct Annulus_cut
{
  std::vector<std::size_t> path;  ///< vertices from the first loop to the second
  std::vector<bool> is_cut;       ///< per edge: on the path
  Integer_cochain cocycle;        ///< closed, period 1 around the annulus
};

/// `loop_of[v]`: 0 or 1 on the two boundary loops, -1 inside.
inline Annulus_cut cut_annulus(const Indexed_triangle_mesh& m, const std::vector<int>& loop_of)
{
  Annulus_cut c;
  std::vector<double> dist(m.nv, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> parent(m.nv, no_index), parent_edge(m.nv, no_index);
  typedef std::pair<double, std::size_t> Item;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item> > queue;
  for(std::size_t v = 0; v < m.nv; ++v)
    if(loop_of[v] == 0) { dist[v] = 0; queue.push(Item(0.0, v)); }
  std::size_t end = no_index;
  while(!queue.empty() && end == no_index)
  {
    const std::size_t v = queue.top().second;
    const double dv = queue.top().first;
    queue.pop();
    if(dv > dist[v]) continue;
    if(loop_of[v] == 1) { end = v; break; }
    for(std::size_t j = 0; j < m.ring_size(v); ++j)
    {
      const std::pair<std::size_t, int> fc = m.ring_corner(v, j);
      for(int side = 0; side < 2; ++side) // both edges of v in this face (covers border fans)
      {
        const int i = side == 0 ? fc.second : (fc.second + 2) % 3;
        const std::size_t e = m.face_edge[fc.first][i];
        const std::size_t u = m.edge_vertex[e][0] == v ? m.edge_vertex[e][1] : m.edge_vertex[e][0];
        if(loop_of[u] == 0) continue;
        if(dist[v] + m.length[e] < dist[u])
        {
          dist[u] = dist[v] + m.length[e];
          parent[u] = v;
          parent_edge[u] = e;
          queue.push(Item(dist[u], u));
        }
      }
    }
  }
  c.is_cut.assign(m.ne, false);
  c.cocycle.assign(m.ne, 0);
  if(end == no_index)
    return c;
  for(std::size_t v = end; v != no_index; v = parent[v])
  {
    c.path.push_back(v);
    if(parent_edge[v] != no_index) c.is_cut[parent_edge[v]] = true;
  }
  std::reverse(c.path.begin(), c.path.end());

  // at every path vertex, the ring neighbours to the left of the path (ccw after the forward edge,
  // before the backward edge; an end vertex's fan stops at the boundary) get -1 on v -> u
  const std::size_t k = c.path.size();
  for(std::size_t i = 0; i < k; ++i)
  {
    const std::size_t v = c.path[i];
    const std::size_t forward = i + 1 < k ? c.path[i + 1] : no_index, backward = i > 0 ? c.path[i - 1] : no_index;
    const std::size_t r = m.ring_size(v);
    // the ring's outgoing neighbours in ccw order (a border fan has one more than it has faces)
    std::vector<std::pair<std::size_t, std::size_t> > out; // (neighbour, edge)
    for(std::size_t j = 0; j < r; ++j)
    {
      const std::pair<std::size_t, int> fc = m.ring_corner(v, j);
      out.push_back({m.face_vertex[fc.first][(fc.second + 1) % 3], m.face_edge[fc.first][fc.second]});
    }
    if(m.on_border[v])
    {
      const std::pair<std::size_t, int> fc = m.ring_corner(v, r - 1);
      out.push_back({m.face_vertex[fc.first][(fc.second + 2) % 3], m.face_edge[fc.first][(fc.second + 2) % 3]});
    }
    // rotate so that the walk starts right after the forward edge (or at the fan start for the last vertex)
    std::size_t start = 0;
    if(forward != no_index)
      for(std::size_t j = 0; j < out.size(); ++j)
        if(out[j].first == forward) start = j + 1;
    for(std::size_t s = 0; s < out.size(); ++s)
    {
      const std::size_t j = start + s;
      if(j >= out.size() && m.on_border[v]) break; // a fan does not wrap around
      const std::pair<std::size_t, std::size_t>& x = out[j % out.size()];
      if(x.first == backward || x.first == forward) break;
      c.cocycle[x.second] = m.edge_vertex[x.second][0] == v ? -1 : 1;
    }
  }
  return c;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_ANNULUS_CUT_H
