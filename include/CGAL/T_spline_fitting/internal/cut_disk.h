// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The surface cut open into a disk along a cut graph, and integer closed cochains developed on it:
// one integer per face corner, so that a multivalued primitive becomes a value per corner and the
// jump across every cut edge is an exact integer vector (the translation between its two sides).

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_CUT_DISK_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_CUT_DISK_H

#include <CGAL/T_spline_fitting/internal/Indexed_triangle_mesh.h>
#include <CGAL/T_spline_fitting/internal/closed_cocycles.h>
#include <CGAL/T_spline_fitting/internal/tree_cotree.h>

#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

struct Cut_disk
{
  std::vector<bool> is_cut;               ///< per edge
  std::vector<std::size_t> face_order;    ///< BFS order across the uncut edges
  std::size_t cochains = 0;
  std::vector<int> offset;                ///< offset[(3 f + c) * cochains + l]
  bool consistent = false;                ///< every uncut edge sees equal values from both sides

  int corner_offset(std::size_t f, int c, std::size_t l) const { return offset[(3 * f + c) * cochains + l]; }

  /// Offsets on the right face of edge e minus those on its left face, at its source (cut edges).
  std::vector<int> translation(const Indexed_triangle_mesh& m, std::size_t e) const
  {
    std::vector<int> t(cochains, 0);
    const std::size_t fl = m.edge_face[e][0], fr = m.edge_face[e][1];
    if(fl == no_index || fr == no_index)
      return t;
    const int cl = m.edge_local[e][0];            // corner of the source in the left face
    const int cr = (m.edge_local[e][1] + 1) % 3;  // the same vertex in the right face
    for(std::size_t l = 0; l < cochains; ++l)
      t[l] = corner_offset(fr, cr, l) - corner_offset(fl, cl, l);
    return t;
  }
};

/// Cut graph of a closed surface: primal tree plus leftover edges, with the tree branches that
/// lead nowhere pruned, so that its complement is one disk.
inline std::vector<bool> closed_surface_cut_graph(const Indexed_triangle_mesh& m, const Tree_cotree& tc)
{
  std::vector<bool> cut(m.ne, false);
  std::vector<int> degree(m.nv, 0);
  for(std::size_t e = 0; e < m.ne; ++e)
    if(tc.kind[e] != Tree_cotree::DUAL_TREE)
    {
      cut[e] = true;
      ++degree[m.edge_vertex[e][0]];
      ++degree[m.edge_vertex[e][1]];
    }
  std::vector<std::size_t> stack;
  for(std::size_t v = 0; v < m.nv; ++v)
    if(degree[v] == 1)
      stack.push_back(v);
  while(!stack.empty())
  {
    const std::size_t v = stack.back();
    stack.pop_back();
    if(degree[v] != 1)
      continue;
    for(std::size_t j = 0; j < m.ring_size(v); ++j)
    {
      const std::pair<std::size_t, int> fc = m.ring_corner(v, j);
      const std::size_t e = m.face_edge[fc.first][fc.second];
      if(!cut[e])
        continue;
      cut[e] = false;
      --degree[v];
      const std::size_t u = m.face_vertex[fc.first][(fc.second + 1) % 3];
      if(--degree[u] == 1)
        stack.push_back(u);
      break;
    }
  }
  return cut;
}

/// Develops the cochains on the faces reached across uncut edges from `root_face`.
inline Cut_disk develop_on_cut_disk(const Indexed_triangle_mesh& m, const std::vector<bool>& is_cut,
                                    const std::vector<Integer_cochain>& cochains, std::size_t root_face = 0)
{
  Cut_disk d;
  d.is_cut = is_cut;
  d.cochains = cochains.size();
  const std::size_t n = d.cochains;
  d.offset.assign(3 * m.nf * n, 0);
  std::vector<bool> reached(m.nf, false);
  reached[root_face] = true;
  d.face_order.push_back(root_face);
  for(std::size_t l = 0; l < n; ++l)
  {
    d.offset[(3 * root_face + 1) * n + l] = m.along_face(cochains[l], root_face, 0);
    d.offset[(3 * root_face + 2) * n + l] = d.offset[(3 * root_face + 1) * n + l] + m.along_face(cochains[l], root_face, 1);
  }
  d.consistent = true;
  for(std::size_t k = 0; k < d.face_order.size(); ++k)
  {
    const std::size_t f = d.face_order[k];
    for(int i = 0; i < 3; ++i)
    {
      const std::size_t e = m.face_edge[f][i];
      const std::size_t g = m.opposite_face(f, i);
      if(is_cut[e] || g == no_index)
        continue;
      const int j = m.edge_local[e][0] == i && m.edge_face[e][0] == f ? m.edge_local[e][1] : m.edge_local[e][0];
      // corner i of f is corner j+1 of g, corner i+1 of f is corner j of g
      if(reached[g])
      {
        for(std::size_t l = 0; l < n; ++l)
          if(d.offset[(3 * g + (j + 1) % 3) * n + l] != d.offset[(3 * f + i) * n + l] ||
             d.offset[(3 * g + j) * n + l] != d.offset[(3 * f + (i + 1) % 3) * n + l])
            d.consistent = false;
        continue;
      }
      reached[g] = true;
      d.face_order.push_back(g);
      for(std::size_t l = 0; l < n; ++l)
      {
        d.offset[(3 * g + (j + 1) % 3) * n + l] = d.offset[(3 * f + i) * n + l];
        d.offset[(3 * g + j) * n + l] = d.offset[(3 * f + (i + 1) % 3) * n + l];
        d.offset[(3 * g + (j + 2) % 3) * n + l] =
          d.offset[(3 * g + (j + 1) % 3) * n + l] + m.along_face(cochains[l], g, (j + 1) % 3);
      }
    }
  }
  if(d.face_order.size() != m.nf)
    d.consistent = false;
  return d;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_CUT_DISK_H
