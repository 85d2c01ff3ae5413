// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Intrinsic Delaunay triangulation by edge flips on edge lengths (Bobenko-Springborn): the same
// surface metric and vertices, re-triangulated until every cotangent weight is >= 0. Closed
// integer cochains are carried along exactly (the flipped diagonal gets the sum over a path of two
// old edges). CGAL 5.5 has the same flips in Heat_method_3/internal, but it flips a copy of the
// whole FaceGraph and exposes no cochains; this works on the indexed mesh the stages use.
// Flips that would leave a vertex of degree < 3 or create a loop edge are refused and counted.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_INTRINSIC_DELAUNAY_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_INTRINSIC_DELAUNAY_H

#include <CGAL/T_spline_fitting/internal/Indexed_triangle_mesh.h>
#include <CGAL/T_spline_fitting/internal/closed_cocycles.h>
#include <CGAL/T_spline_fitting/internal/cotangent_weights.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

/// One flip, enough to undo it on a cochain: the old edge a -> b (canonical) of `edge` is the path
/// a -> d -> b through the edges it left behind.
struct Intrinsic_flip
{
  std::size_t edge = 0, edge_ad = 0, edge_db = 0;
  int sign_ad = 1, sign_db = 1;
};

struct Intrinsic_delaunay_report
{
  std::vector<Intrinsic_flip> log;
  std::size_t flips = 0;
  std::size_t refused_flips = 0;       ///< non-Delaunay edges left because flipping them would degenerate a vertex
  std::size_t negative_weights_after = 0;
};

namespace idt_detail {

// cot of the angle opposite the edge of length a in a triangle with sides a, b, c
inline double cot_opposite(double a, double b, double c)
{
  const double area = triangle_area_from_lengths(a, b, c);
  return area > 0 ? (b * b + c * c - a * a) / (4 * area) : -std::numeric_limits<double>::infinity();
}

inline double edge_weight(const Indexed_triangle_mesh& m, std::size_t e)
{
  double w = 0;
  for(int s = 0; s < 2; ++s)
  {
    const std::size_t f = m.edge_face[e][s];
    if(f == no_index) continue;
    const int i = m.edge_local[e][s];
    w += 0.5 * cot_opposite(m.length[e], m.length[m.face_edge[f][(i + 1) % 3]], m.length[m.face_edge[f][(i + 2) % 3]]);
  }
  return w;
}

} // namespace idt_detail

/// Flips `m` in place into an intrinsic Delaunay triangulation (rings are rebuilt at the end);
/// every cochain in `cochains` is transferred exactly. Weights above -1e-12 count as non-negative
/// (cocircular quads of CAD grids sit at -1e-16).
inline Intrinsic_delaunay_report make_intrinsic_delaunay(Indexed_triangle_mesh& m, std::vector<Integer_cochain>& cochains)
{
  using namespace idt_detail;
  Intrinsic_delaunay_report r;
  std::vector<int> degree(m.nv, 0);
  for(std::size_t e = 0; e < m.ne; ++e)
  {
    ++degree[m.edge_vertex[e][0]];
    ++degree[m.edge_vertex[e][1]];
  }
  std::vector<std::size_t> stack;
  std::vector<bool> queued(m.ne, true);
  for(std::size_t e = m.ne; e-- > 0;) stack.push_back(e);
  const std::size_t flip_limit = 50 * m.ne + 100;
  while(!stack.empty() && r.flips < flip_limit)
  {
    const std::size_t e = stack.back();
    stack.pop_back();
    queued[e] = false;
    if(m.is_border_edge(e) || !(edge_weight(m, e) < -1e-12))
      continue;
    const std::size_t f0 = m.edge_face[e][0], f1 = m.edge_face[e][1];
    const int i0 = m.edge_local[e][0], i1 = m.edge_local[e][1];
    // f0 = (a, b, c) with edge i0 = a -> b; f1 = (b, a, d) with edge i1 = b -> a
    const std::size_t a = m.face_vertex[f0][i0], b = m.face_vertex[f0][(i0 + 1) % 3], c = m.face_vertex[f0][(i0 + 2) % 3];
    const std::size_t d = m.face_vertex[f1][(i1 + 2) % 3];
    if(c == d || degree[a] <= 3 || degree[b] <= 3)
    {
      ++r.refused_flips;
      continue;
    }
    const std::size_t e_bc = m.face_edge[f0][(i0 + 1) % 3], e_ca = m.face_edge[f0][(i0 + 2) % 3];
    const std::size_t e_ad = m.face_edge[f1][(i1 + 1) % 3], e_db = m.face_edge[f1][(i1 + 2) % 3];
    const int s_bc = m.face_sign[f0][(i0 + 1) % 3], s_ca = m.face_sign[f0][(i0 + 2) % 3];
    const int s_ad = m.face_sign[f1][(i1 + 1) % 3], s_db = m.face_sign[f1][(i1 + 2) % 3];
    // new length |c d| in the unfolded quad: a at 0, b on the x axis, c above, d below
    const double lab = m.length[e], lbc = m.length[e_bc], lca = m.length[e_ca], lad = m.length[e_ad], ldb = m.length[e_db];
    const double cx = (lab * lab + lca * lca - lbc * lbc) / (2 * lab), cy = std::sqrt(std::max(0.0, lca * lca - cx * cx));
    const double dx = (lab * lab + lad * lad - ldb * ldb) / (2 * lab), dy = -std::sqrt(std::max(0.0, lad * lad - dx * dx));
    // cochains: (c -> d) = (c -> a) + (a -> d)
    for(Integer_cochain& theta : cochains)
      theta[e] = s_ca * theta[e_ca] + s_ad * theta[e_ad];
    r.log.push_back(Intrinsic_flip{e, e_ad, e_db, s_ad, s_db});
    m.length[e] = std::sqrt((cx - dx) * (cx - dx) + (cy - dy) * (cy - dy));
    m.edge_vertex[e] = {{c, d}};
    // new faces: f0 = (c, a, d), f1 = (d, b, c)
    m.face_vertex[f0] = {{c, a, d}};
    m.face_edge[f0] = {{e_ca, e_ad, e}};
    m.face_sign[f0] = {{s_ca, s_ad, -1}};
    m.face_vertex[f1] = {{d, b, c}};
    m.face_edge[f1] = {{e_db, e_bc, e}};
    m.face_sign[f1] = {{s_db, s_bc, 1}};
    auto attach = [&](std::size_t f, int i) {
      const std::size_t x = m.face_edge[f][i];
      const int side = m.face_sign[f][i] > 0 ? 0 : 1;
      m.edge_face[x][side] = f;
      m.edge_local[x][side] = i;
    };
    for(int i = 0; i < 3; ++i) { attach(f0, i); attach(f1, i); }
    --degree[a]; --degree[b]; ++degree[c]; ++degree[d];
    ++r.flips;
    for(std::size_t x : {e_bc, e_ca, e_ad, e_db})
      if(!queued[x]) { queued[x] = true; stack.push_back(x); }
  }
  std::size_t bad = 0;
  m.build_rings(bad);
  for(std::size_t e = 0; e < m.ne; ++e)
    if(edge_weight(m, e) < -1e-12) ++r.negative_weights_after;
  return r;
}

/// Carries a closed cochain of the flipped triangulation back to the original edges (exact for
/// integer cochains, to round-off for real closed ones).
template <typename Cochain>
void undo_intrinsic_flips(const std::vector<Intrinsic_flip>& log, Cochain& c)
{
  for(auto it = log.rbegin(); it != log.rend(); ++it)
  {
    typedef typename Cochain::value_type Value;
    c[it->edge] = Value(it->sign_ad) * c[it->edge_ad] + Value(it->sign_db) * c[it->edge_db];
  }
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_INTRINSIC_DELAUNAY_H
