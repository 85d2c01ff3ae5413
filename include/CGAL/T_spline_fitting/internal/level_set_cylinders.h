// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Cylinder decomposition of a circle-valued PL function y (Im z of a form in an integral class):
// the critical leaves (level sets through the saddles) are traced face by face with exact level
// comparisons; they cut every face into y-slabs ("pieces"); pieces glued across edges form the
// flat cylinders. A cylinder's height is the difference of its bounding critical levels, its
// circumference is its flat area divided by its height (the flux of y across it).

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_LEVEL_SET_CYLINDERS_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_LEVEL_SET_CYLINDERS_H

#include <CGAL/T_spline_fitting/internal/Indexed_triangle_mesh.h>
#include <CGAL/T_spline_fitting/internal/exact_level_order.h>

#include <algorithm>
#include <array>
#include <complex>
#include <string>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

/// A circle-valued function on the cut disk: y at corner c of face f is phi[v] + lift[3 f + c].
struct Corner_function
{
  const std::vector<double>* phi = nullptr;
  const std::vector<long>* lift = nullptr;

  Level_value at(const Indexed_triangle_mesh& m, std::size_t f, int c) const
  {
    Level_value x;
    x.id = m.face_vertex[f][c];
    x.phi = (*phi)[x.id];
    x.n = (*lift)[3 * f + c];
    return x;
  }
  double value(const Indexed_triangle_mesh& m, std::size_t f, int c) const
  {
    const Level_value x = at(m, f, c);
    return x.phi + double(x.n);
  }
};

/// One critical leaf: a closed level curve leaving saddle `saddle` and returning to it; it crosses
/// `faces[i]` at level phi[saddle] + lifts[i] in that face's chart.
struct Critical_leaf
{
  std::size_t saddle = 0;
  std::vector<std::size_t> faces;
  std::vector<long> lifts;
};

struct Flat_cylinder
{
  std::size_t bottom_saddle = no_index, top_saddle = no_index;
  double height = 0, area = 0, circumference = 0;
  double modulus() const { return circumference > 0 ? height / circumference : 0.0; }
};

struct Level_set_cylinders
{
  std::vector<Critical_leaf> leaves;
  std::vector<Flat_cylinder> cylinders;
  std::size_t caps = 0;                       ///< components bounded on one side only (around extrema)
  std::vector<std::vector<Level_value> > face_levels; ///< sorted leaf levels crossing each face
  std::vector<std::size_t> piece_begin;       ///< pieces of face f: piece_begin[f] .. piece_begin[f+1]
  std::vector<std::size_t> piece_component;   ///< per piece: cylinder index, or no_index for caps
  bool ok = false;
  std::string problem;

  double smallest_modulus() const
  {
    double s = std::numeric_limits<double>::infinity();
    for(const Flat_cylinder& c : cylinders)
      s = std::min(s, c.modulus());
    return s;
  }
};

namespace level_set_detail {

// Fraction of the flat area of a triangle below level t, given its corner values y.
inline double area_fraction_below(std::array<double, 3> y, double t)
{
  std::sort(y.begin(), y.end());
  if(t <= y[0]) return 0.0;
  if(t >= y[2]) return 1.0;
  const double span = y[2] - y[0];
  if(t <= y[1])
    return (t - y[0]) * (t - y[0]) / (span * (y[1] - y[0]));
  return 1.0 - (y[2] - t) * (y[2] - t) / (span * (y[2] - y[1]));
}

// Union-find of pieces with the integer lift of each piece's chart relative to its root's chart.
struct Lifted_union_find
{
  std::vector<std::size_t> parent;
  std::vector<long> offset; // value in root chart = value in own chart + offset
  explicit Lifted_union_find(std::size_t n) : parent(n), offset(n, 0)
  {
    for(std::size_t i = 0; i < n; ++i) parent[i] = i;
  }
  std::size_t find(std::size_t p)
  {
    std::size_t r = p;
    long total = 0; // offset from p to the root
    while(parent[r] != r) { total += offset[r]; r = parent[r]; }
    while(parent[p] != r && parent[p] != p) // compress: every node on the path points to the root
    {
      const std::size_t next = parent[p];
      const long own = offset[p];
      parent[p] = r;
      offset[p] = total;
      total -= own;
      p = next;
    }
    return r;
  }
  long lift_to_root(std::size_t p) { find(p); return parent[p] == p ? 0 : offset[p]; }
  /// value in q's chart = value in p's chart + d; false if this contradicts earlier unions
  bool unite(std::size_t p, std::size_t q, long d)
  {
    const std::size_t rp = find(p), rq = find(q);
    const long op = lift_to_root(p), oq = lift_to_root(q);
    if(rp == rq)
      return op == d + oq;
    parent[rq] = rp;
    offset[rq] = op - d - oq;
    return true;
  }
};

} // namespace level_set_detail

/// `chart[f][c]` is z at corner c of face f (used for the flat areas); y = Im z exactly as given by
/// `y`. `saddles` are the vertices with more than 2 sign changes.
inline Level_set_cylinders compute_level_set_cylinders(const Indexed_triangle_mesh& m, const Corner_function& y,
                                                       const std::vector<std::array<std::complex<double>, 3> >& chart,
                                                       const std::vector<std::size_t>& saddles,
                                                       bool has_extrema)
{
  using namespace level_set_detail;
  Level_set_cylinders r;
  r.face_levels.assign(m.nf, std::vector<Level_value>());
  auto has_level = [&](std::size_t f, const Level_value& l) {
    for(const Level_value& x : r.face_levels[f])
      if(x.id == l.id && x.n == l.n)
        return true;
    return false;
  };
  const std::size_t step_limit = 3 * m.nf + 16;

  // 1. trace every prong; a prong whose first face already has its level belongs to a traced leaf
  for(std::size_t z : saddles)
    for(std::size_t j = 0; j < m.ring_size(z); ++j)
    {
      const std::pair<std::size_t, int> fc = m.ring_corner(z, j);
      const std::size_t f0 = fc.first;
      const int c0 = fc.second;
      Level_value level = y.at(m, f0, c0);
      const int sa = compare_levels(y.at(m, f0, (c0 + 1) % 3), level);
      const int sb = compare_levels(y.at(m, f0, (c0 + 2) % 3), level);
      if(sa == sb || has_level(f0, level))
        continue;
      Critical_leaf leaf;
      leaf.saddle = z;
      leaf.faces.push_back(f0);
      leaf.lifts.push_back(level.n);
      r.face_levels[f0].push_back(level);
      std::size_t cur = f0;
      int exit = (c0 + 1) % 3;
      bool closed = false;
      for(std::size_t step = 0; step < step_limit; ++step)
      {
        const std::size_t e = m.face_edge[cur][exit];
        const std::size_t g = m.opposite_face(cur, exit);
        if(g == no_index)
        {
          r.problem = "a critical leaf reached the border";
          return r;
        }
        const int jg = (m.edge_face[e][0] == cur && m.edge_local[e][0] == exit) ? m.edge_local[e][1] : m.edge_local[e][0];
        // corner `exit` of cur is corner jg+1 of g
        level.n += y.at(m, g, (jg + 1) % 3).n - y.at(m, cur, exit).n;
        const int s_w = compare_levels(y.at(m, g, (jg + 2) % 3), level);
        if(has_level(g, level))
        {
          r.problem = "a critical leaf crossed itself";
          return r;
        }
        r.face_levels[g].push_back(level);
        leaf.faces.push_back(g);
        leaf.lifts.push_back(level.n);
        if(s_w == 0)
        {
          closed = true;
          break;
        }
        const int s_b = compare_levels(y.at(m, g, jg), level);
        exit = (s_w == s_b) ? (jg + 1) % 3 : (jg + 2) % 3;
        cur = g;
      }
      if(!closed)
      {
        r.problem = "a critical leaf did not close";
        return r;
      }
      r.leaves.push_back(std::move(leaf));
    }

  // 2. pieces: y-slabs of every face between consecutive leaf levels
  r.piece_begin.assign(m.nf + 1, 0);
  if(saddles.empty() && !has_extrema)
  {
    // genus 1: no critical leaf; the whole torus is one cylinder whose height is one period of y
    Flat_cylinder cyl;
    for(std::size_t f = 0; f < m.nf; ++f)
    {
      const std::complex<double> d1 = chart[f][1] - chart[f][0], d2 = chart[f][2] - chart[f][0];
      cyl.area += 0.5 * (std::conj(d1) * d2).imag();
      r.piece_begin[f + 1] = f + 1;
    }
    cyl.height = 1.0;
    cyl.circumference = cyl.area;
    r.cylinders.push_back(cyl);
    r.piece_component.assign(m.nf, 0);
    r.ok = true;
    return r;
  }
  for(std::size_t f = 0; f < m.nf; ++f)
  {
    std::sort(r.face_levels[f].begin(), r.face_levels[f].end(),
              [](const Level_value& a, const Level_value& b) { return compare_levels(a, b) < 0; });
    r.piece_begin[f + 1] = r.piece_begin[f] + r.face_levels[f].size() + 1;
  }
  const std::size_t pieces = r.piece_begin[m.nf];
  Lifted_union_find uf(pieces);
  // index of the slab just above the lower end of edge i of f, and the number of levels crossing it
  auto edge_slabs = [&](std::size_t f, int i, bool& source_is_lower) {
    const Level_value a = y.at(m, f, i), b = y.at(m, f, (i + 1) % 3);
    source_is_lower = compare_levels(a, b) < 0;
    const Level_value& lo = source_is_lower ? a : b;
    const Level_value& hi = source_is_lower ? b : a;
    std::size_t base = 0, crossing = 0;
    for(const Level_value& l : r.face_levels[f])
    {
      if(compare_levels(l, lo) <= 0) ++base;
      else if(compare_levels(l, hi) < 0) ++crossing;
    }
    return std::make_pair(base, crossing);
  };
  for(std::size_t e = 0; e < m.ne; ++e)
  {
    const std::size_t fl = m.edge_face[e][0], fr = m.edge_face[e][1];
    if(fl == no_index || fr == no_index)
      continue;
    const int il = m.edge_local[e][0], ir = m.edge_local[e][1];
    bool lower_l = false, lower_r = false;
    const std::pair<std::size_t, std::size_t> sl = edge_slabs(fl, il, lower_l), sr = edge_slabs(fr, ir, lower_r);
    if(sl.second != sr.second)
    {
      r.problem = "the two sides of an edge see different leaves";
      return r;
    }
    // lift of fr's chart minus fl's chart, at the source of e (corner il of fl, corner ir+1 of fr)
    const long d = y.at(m, fr, (ir + 1) % 3).n - y.at(m, fl, il).n;
    for(std::size_t k = 0; k <= sl.second; ++k)
      if(!uf.unite(r.piece_begin[fl] + sl.first + k, r.piece_begin[fr] + sr.first + k, d))
      {
        r.problem = "a region between critical leaves has a non-zero vertical period";
        return r;
      }
  }

  // 3. components: area, bounding levels lifted to the root chart
  struct Component
  {
    double area = 0;
    bool has_bottom = false, has_top = false, consistent = true;
    Level_value bottom, top;
  };
  std::vector<Component> comp(pieces);
  for(std::size_t f = 0; f < m.nf; ++f)
  {
    std::array<double, 3> yc;
    for(int c = 0; c < 3; ++c)
      yc[c] = y.value(m, f, c);
    const std::complex<double> d1 = chart[f][1] - chart[f][0], d2 = chart[f][2] - chart[f][0];
    const double signed_area = 0.5 * (std::conj(d1) * d2).imag();
    const std::vector<Level_value>& lv = r.face_levels[f];
    for(std::size_t j = 0; j <= lv.size(); ++j)
    {
      const std::size_t p = r.piece_begin[f] + j;
      const std::size_t root = uf.find(p);
      const long lift = uf.lift_to_root(p);
      Component& c = comp[root];
      const double lo = j == 0 ? -std::numeric_limits<double>::infinity() : lv[j - 1].phi + double(lv[j - 1].n);
      const double hi = j == lv.size() ? std::numeric_limits<double>::infinity() : lv[j].phi + double(lv[j].n);
      c.area += signed_area * (area_fraction_below(yc, hi) - area_fraction_below(yc, lo));
      if(j > 0)
      {
        Level_value b = lv[j - 1];
        b.n += lift;
        if(c.has_bottom && compare_levels(b, c.bottom) != 0) c.consistent = false;
        c.bottom = b;
        c.has_bottom = true;
      }
      if(j < lv.size())
      {
        Level_value t = lv[j];
        t.n += lift;
        if(c.has_top && compare_levels(t, c.top) != 0) c.consistent = false;
        c.top = t;
        c.has_top = true;
      }
    }
  }
  r.piece_component.assign(pieces, no_index);
  std::vector<std::size_t> cylinder_of_root(pieces, no_index);
  for(std::size_t p = 0; p < pieces; ++p)
  {
    const std::size_t root = uf.find(p);
    if(cylinder_of_root[root] == no_index && root == p)
    {
      const Component& c = comp[root];
      if(!c.consistent)
      {
        r.problem = "a cylinder is bounded by two different critical levels on one side";
        return r;
      }
      if(!c.has_bottom || !c.has_top)
      {
        ++r.caps;
        continue;
      }
      Flat_cylinder cyl;
      cyl.area = c.area;
      cyl.bottom_saddle = c.bottom.id;
      cyl.top_saddle = c.top.id;
      cyl.height = (c.top.phi - c.bottom.phi) + double(c.top.n - c.bottom.n);
      cyl.circumference = cyl.height > 0 ? cyl.area / cyl.height : 0.0;
      cylinder_of_root[root] = r.cylinders.size();
      r.cylinders.push_back(cyl);
    }
  }
  for(std::size_t p = 0; p < pieces; ++p)
    r.piece_component[p] = cylinder_of_root[uf.find(p)];
  r.ok = true;
  return r;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_LEVEL_SET_CYLINDERS_H
