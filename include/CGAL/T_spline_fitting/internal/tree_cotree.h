// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tree-cotree decomposition (Eppstein 2003): a shortest-path primal spanning tree, a dual spanning
// tree of the remaining edges, the 2g leftover edges and the homology loops they close.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_TREE_COTREE_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_TREE_COTREE_H

#include <CGAL/T_spline_fitting/internal/Indexed_triangle_mesh.h>

#include <algorithm>
#include <functional>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

/// A halfedge as (edge, +1 along the canonical orientation / -1 against it).
typedef std::pair<std::size_t, int> Oriented_edge;

struct Tree_cotree
{
  enum Edge_kind { PRIMAL_TREE, DUAL_TREE, LEFTOVER };
  std::size_t root_vertex = 0, root_face = 0;
  bool connected = true;                       ///< false: some vertex is not reached (and nothing else is filled)
  std::vector<Edge_kind> kind;                 ///< per edge
  std::vector<std::size_t> vertex_parent_edge; ///< per vertex, no_index at the root
  std::vector<std::size_t> face_parent_edge;   ///< per face, no_index at the root
  std::vector<std::size_t> face_order;         ///< faces in BFS order of the dual tree
  std::vector<std::size_t> leftover;           ///< the leftover edges, in increasing index
  std::vector<std::vector<Oriented_edge> > loops; ///< loop i: tree path + leftover[i] (canonical direction) + tree path
};

/// Requires a closed mesh with rings built. Ties in the Dijkstra distances are broken by index,
/// so the result is deterministic.
inline Tree_cotree compute_tree_cotree(const Indexed_triangle_mesh& m, std::size_t root_vertex = 0)
{
  Tree_cotree tc;
  tc.root_vertex = root_vertex;
  tc.kind.assign(m.ne, Tree_cotree::LEFTOVER);
  tc.vertex_parent_edge.assign(m.nv, no_index);

  // primal shortest-path tree
  std::vector<double> dist(m.nv, std::numeric_limits<double>::infinity());
  std::vector<bool> done(m.nv, false);
  typedef std::pair<double, std::size_t> Item;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item> > queue;
  dist[root_vertex] = 0;
  queue.push(Item(0.0, root_vertex));
  while(!queue.empty())
  {
    const std::size_t v = queue.top().second;
    queue.pop();
    if(done[v])
      continue;
    done[v] = true;
    for(std::size_t j = 0; j < m.ring_size(v); ++j)
    {
      const std::pair<std::size_t, int> fc = m.ring_corner(v, j);
      const std::size_t e = m.face_edge[fc.first][fc.second];
      const std::size_t u = m.face_vertex[fc.first][(fc.second + 1) % 3];
      const double d = dist[v] + m.length[e];
      if(!done[u] && d < dist[u])
      {
        dist[u] = d;
        tc.vertex_parent_edge[u] = e;
        queue.push(Item(d, u));
      }
    }
  }
  for(std::size_t v = 0; v < m.nv; ++v)
  {
    if(!done[v])
    {
      tc.connected = false;
      return tc;
    }
    if(tc.vertex_parent_edge[v] != no_index)
      tc.kind[tc.vertex_parent_edge[v]] = Tree_cotree::PRIMAL_TREE;
  }

  // dual BFS tree over the edges not in the primal tree
  tc.face_parent_edge.assign(m.nf, no_index);
  std::vector<bool> reached(m.nf, false);
  tc.face_order.reserve(m.nf);
  tc.face_order.push_back(tc.root_face);
  reached[tc.root_face] = true;
  for(std::size_t k = 0; k < tc.face_order.size(); ++k)
  {
    const std::size_t f = tc.face_order[k];
    for(int i = 0; i < 3; ++i)
    {
      const std::size_t e = m.face_edge[f][i];
      if(tc.kind[e] == Tree_cotree::PRIMAL_TREE)
        continue;
      const std::size_t g = m.opposite_face(f, i);
      if(g == no_index || reached[g])
        continue;
      reached[g] = true;
      tc.face_parent_edge[g] = e;
      tc.kind[e] = Tree_cotree::DUAL_TREE;
      tc.face_order.push_back(g);
    }
  }

  for(std::size_t e = 0; e < m.ne; ++e)
    if(tc.kind[e] == Tree_cotree::LEFTOVER)
      tc.leftover.push_back(e);

  // loops: path from the lowest common ancestor down to a, the leftover edge a->b, path b up to it
  std::vector<std::size_t> depth(m.nv, 0);
  {
    std::vector<std::size_t> order(m.nv);
    for(std::size_t v = 0; v < m.nv; ++v) order[v] = v;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return dist[a] < dist[b]; });
    for(std::size_t v : order)
      if(tc.vertex_parent_edge[v] != no_index)
      {
        const std::size_t e = tc.vertex_parent_edge[v];
        const std::size_t p = m.edge_vertex[e][0] == v ? m.edge_vertex[e][1] : m.edge_vertex[e][0];
        depth[v] = depth[p] + 1;
      }
  }
  auto parent = [&](std::size_t v) {
    const std::size_t e = tc.vertex_parent_edge[v];
    return m.edge_vertex[e][0] == v ? m.edge_vertex[e][1] : m.edge_vertex[e][0];
  };
  auto step_to_parent = [&](std::size_t v) { // oriented edge v -> parent(v)
    const std::size_t e = tc.vertex_parent_edge[v];
    return Oriented_edge(e, m.edge_vertex[e][0] == v ? 1 : -1);
  };
  for(std::size_t e : tc.leftover)
  {
    std::size_t a = m.edge_vertex[e][0], b = m.edge_vertex[e][1];
    std::vector<Oriented_edge> up_from_a, up_from_b; // a -> lca, b -> lca
    while(a != b)
    {
      if(depth[a] >= depth[b]) { up_from_a.push_back(step_to_parent(a)); a = parent(a); }
      else { up_from_b.push_back(step_to_parent(b)); b = parent(b); }
    }
    std::vector<Oriented_edge> loop;
    for(auto it = up_from_a.rbegin(); it != up_from_a.rend(); ++it) // lca -> a
      loop.push_back(Oriented_edge(it->first, -it->second));
    loop.push_back(Oriented_edge(e, 1));
    loop.insert(loop.end(), up_from_b.begin(), up_from_b.end()); // b -> lca
    tc.loops.push_back(std::move(loop));
  }
  return tc;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_TREE_COTREE_H
