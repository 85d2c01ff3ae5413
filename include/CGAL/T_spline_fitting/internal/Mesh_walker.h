// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Walking on the T-mesh of a rectangle complex: locating the cell at a point plus an
// infinitesimal offset (through glued sides, around corners), testing for edges, and marching
// along a knot line. Marching is the single primitive behind ray casting (local knot vectors),
// T-junction extensions and walks along cell sides: it reports the points where a perpendicular
// edge touches the line, from either side, and stops at clamped lines (boundary, creases).

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_MESH_WALKER_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_MESH_WALKER_H

#include <CGAL/T_spline_fitting/Rectangle_complex.h>
#include <CGAL/T_spline_fitting/internal/Cell_tree.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

struct Mesh_cell
{
  std::size_t rectangle = 0;
  Tick_box box;
  std::size_t node = 0;   ///< leaf of the rectangle's Cell_tree (while alive)
  std::size_t parent = 0; ///< the cell it was split from (itself for initial cells)
  bool alive = true;
};

/// A point of a rectangle, canonical over all the charts that contain it.
struct Point_key
{
  std::size_t rectangle = 0;
  std::int64_t x = 0, y = 0;
  friend bool operator==(const Point_key& a, const Point_key& b)
  {
    return a.rectangle == b.rectangle && a.x == b.x && a.y == b.y;
  }
  friend bool operator<(const Point_key& a, const Point_key& b)
  {
    return std::tie(a.rectangle, a.x, a.y) < std::tie(b.rectangle, b.x, b.y);
  }
};

struct Point_key_hash
{
  std::size_t operator()(const Point_key& k) const
  {
    std::uint64_t h = std::uint64_t(k.rectangle) * 0x9E3779B97F4A7C15ull;
    h ^= std::uint64_t(k.x) + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    h ^= std::uint64_t(k.y) + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    return std::size_t(h);
  }
};

inline Direction add(const Direction& a, const Direction& b) { return {a[0] + b[0], a[1] + b[1]}; }
inline Direction subtract(const Direction& a, const Direction& b) { return {a[0] - b[0], a[1] - b[1]}; }
inline Direction left_normal(const Direction& d) { return {-d[1], d[0]}; }
inline Lattice_point advance(const Lattice_point& p, const Direction& d, std::int64_t t)
{
  return {p[0] + d[0] * t, p[1] + d[1] * t};
}

/// The segment of the rectangle side through p (p on a side, not a layout vertex).
inline const Rectangle_complex::Segment& side_segment_through(const Rectangle_complex& c, std::size_t r,
                                                             const Lattice_point& p)
{
  typedef Rectangle_complex RC;
  if(p[1] == 0)
    return c.segment(c.segment_at(r, RC::BOTTOM, p[0], 1));
  if(p[1] == c.height(r))
    return c.segment(c.segment_at(r, RC::TOP, p[0], 1));
  if(p[0] == 0)
    return c.segment(c.segment_at(r, RC::LEFT, p[1], 1));
  return c.segment(c.segment_at(r, RC::RIGHT, p[1], 1));
}

/// All (rectangle, point) pairs that are the same point of the surface, smallest first.
inline std::vector<Point_key> point_incidences(const Rectangle_complex& c, std::size_t r, const Lattice_point& p)
{
  std::vector<Point_key> result;
  if(p[0] > 0 && p[0] < c.width(r) && p[1] > 0 && p[1] < c.height(r))
  {
    result.push_back(Point_key{r, p[0], p[1]});
    return result;
  }
  if(std::optional<std::size_t> lv = c.layout_vertex_at(r, p))
  {
    for(const Rectangle_complex::Incidence& inc : c.layout_vertices()[*lv].incidences)
      result.push_back(Point_key{inc.rectangle, inc.point[0], inc.point[1]});
    return result;
  }
  result.push_back(Point_key{r, p[0], p[1]});
  const Rectangle_complex::Segment& s = side_segment_through(c, r, p);
  if(s.glued)
  {
    const Lattice_point q = s.map(p);
    result.push_back(Point_key{c.segment(s.partner).rectangle, q[0], q[1]});
    if(result[1] < result[0])
      std::swap(result[0], result[1]);
  }
  return result;
}

/// The canonical representative of a point of the surface (the smallest of its incidences).
inline Point_key canonical_point(const Rectangle_complex& c, std::size_t r, const Lattice_point& p)
{
  if(p[0] > 0 && p[0] < c.width(r) && p[1] > 0 && p[1] < c.height(r))
    return Point_key{r, p[0], p[1]};
  return point_incidences(c, r, p).front();
}

class Mesh_walker
{
public:
  typedef Rectangle_complex::Length Length;
  static constexpr std::size_t none = std::size_t(-1);

  /// p + eps * bias expressed in the chart of the rectangle that contains it.
  struct Probe
  {
    bool ok = false;
    std::size_t rectangle = 0;
    Lattice_point p{{0, 0}};
    Direction bias{{1, 1}};
    Direction d{{1, 0}};     ///< a direction carried along (the marching direction)
    Chart_map map;           ///< from the starting chart to this one
    std::size_t cell = none; ///< filled by probe_cell
  };

  /// One step of a march: the open segment from `from` to from + length * d in the base chart,
  /// with the cells on its two sides (cell_a on the left of d, cell_b on the right; none outside
  /// the surface). a and b give the same step in the charts of those cells.
  struct Step
  {
    std::size_t rectangle;
    Lattice_point from;
    Length length;
    Direction d;
    Probe a, b;
    /// Appends the cells on the two sides (what the step was read from).
    void add_cells_to(std::vector<std::size_t>& cells) const
    {
      for(const Probe* p : {&a, &b})
        if(p->ok)
          cells.push_back(p->cell);
    }
  };

  struct March_result
  {
    std::array<Length, 2> hits{{0, 0}}; ///< distances of the first two hits (repeated when clamped)
    int count = 0;                      ///< number of hits
    bool clamped = false;               ///< stopped at a clamped line
    Length length = 0;                  ///< distance marched
    std::size_t end_rectangle = 0;      ///< where it stopped (if clamped), in that rectangle's chart
    Lattice_point end_point{{0, 0}};
  };

  Mesh_walker(const Rectangle_complex& complex, const std::vector<Mesh_cell>& cells,
              const std::vector<Cell_tree>& trees)
    : complex_(complex), cells_(cells), trees_(trees)
  {}

  Length width(std::size_t r) const { return complex_.width(r); }
  Length height(std::size_t r) const { return complex_.height(r); }

  bool is_inside(std::size_t r, const Lattice_point& p, const Direction& q) const
  {
    return (q[0] > 0 ? p[0] < width(r) : p[0] > 0) && (q[1] > 0 ? p[1] < height(r) : p[1] > 0);
  }

  /// Moves the probe into the chart that contains p + eps * bias. Fails outside the surface.
  Probe normalize(std::size_t r, const Lattice_point& p, const Direction& bias, const Direction& d) const
  {
    Probe pr;
    pr.rectangle = r;
    pr.p = p;
    pr.bias = bias;
    pr.d = d;
    for(int iteration = 0; iteration < 8; ++iteration)
    {
      const bool in_x = pr.bias[0] > 0 ? pr.p[0] < width(pr.rectangle) : pr.p[0] > 0;
      const bool in_y = pr.bias[1] > 0 ? pr.p[1] < height(pr.rectangle) : pr.p[1] > 0;
      if(in_x && in_y)
      {
        pr.ok = true;
        return pr;
      }
      if(!in_x && !in_y)
      {
        // Around a corner: either way gives the same region at a regular point.
        if(!cross(pr, 0) && !cross(pr, 1))
          return pr;
      }
      else if(!cross(pr, in_x ? 1 : 0))
        return pr;
    }
    return pr;
  }

  Probe probe_cell(std::size_t r, const Lattice_point& p, const Direction& bias, const Direction& d = {1, 0}) const
  {
    Probe pr = normalize(r, p, bias, d);
    if(pr.ok)
      pr.cell = trees_[pr.rectangle].cell(trees_[pr.rectangle].locate(pr.p, pr.bias));
    return pr;
  }

  /// Is there a T-mesh edge from p in direction d?
  bool has_edge(std::size_t r, const Lattice_point& p, const Direction& d) const
  {
    const Direction n = left_normal(d);
    const Probe a = probe_cell(r, p, add(d, n), d), b = probe_cell(r, p, subtract(d, n), d);
    if(a.ok && b.ok)
      return a.cell != b.cell;
    return a.ok || b.ok;
  }

  /// Marches from p along d until `max_hits` perpendicular edges were met or `max_length` was
  /// covered, calling visit(step) for every step between consecutive hits. A ray stops where a
  /// clamped line meets it (also where a crease that ends on the ray's line touches it from one
  /// side: the knot line of multiplicity three); with `stop_at_clamped` false it only stops
  /// outside the surface (walks along cell sides, which may pass the end point of a crease).
  template <typename Visitor>
  March_result march(std::size_t r, Lattice_point p, Direction d, int max_hits, Length max_length,
                     Visitor&& visit, bool stop_at_clamped = true) const
  {
    March_result result;
    while(result.count < max_hits && result.length < max_length)
    {
      Direction n = left_normal(d);
      if(leaves(r, p, d))
      {
        // Into the chart ahead, from whichever side of the line is on the surface.
        Probe base = normalize(r, p, add(d, n), d);
        if(!base.ok)
          base = normalize(r, p, subtract(d, n), d);
        if(!base.ok)
        {
          stop(result, r, p);
          break;
        }
        r = base.rectangle;
        p = base.p;
        d = base.d;
        n = left_normal(d);
      }
      const Probe a = probe_cell(r, p, add(d, n), d), b = probe_cell(r, p, subtract(d, n), d);
      if(!a.ok && !b.ok)
      {
        stop(result, r, p);
        break;
      }
      Length step = max_length - result.length;
      if(a.ok)
        step = std::min(step, exit_distance(a));
      if(b.ok)
        step = std::min(step, exit_distance(b));
      visit(Step{r, p, step, d, a, b});
      result.length += step;
      p = advance(p, d, step);
      if(result.count < 2)
        result.hits[std::size_t(result.count)] = result.length;
      ++result.count;
      if(stop_at_clamped && ((a.ok && crosses_clamped_line(a, step)) || (b.ok && crosses_clamped_line(b, step))))
      {
        stop(result, r, p);
        break;
      }
    }
    return result;
  }

  March_result march(std::size_t r, const Lattice_point& p, const Direction& d, int max_hits) const
  {
    return march(r, p, d, max_hits, std::numeric_limits<Length>::max() / 4, [](const Step&) {});
  }

  /// Walks `length` along a line of cells (a cell side), through the end points of creases.
  template <typename Visitor>
  March_result walk(std::size_t r, const Lattice_point& p, const Direction& d, Length length, Visitor&& visit) const
  {
    return march(r, p, d, 1 << 30, length, std::forward<Visitor>(visit), false);
  }

  /// The canonical representative of a point (the smallest of its incidences).
  Point_key canonical(std::size_t r, const Lattice_point& p) const { return canonical_point(complex_, r, p); }

  /// All (rectangle, point) pairs that are the same point of the surface, smallest first.
  std::vector<Point_key> incidences(std::size_t r, const Lattice_point& p) const { return point_incidences(complex_, r, p); }

  const Rectangle_complex::Segment& side_segment_at(std::size_t r, const Lattice_point& p) const
  {
    return side_segment_through(complex_, r, p);
  }

  Length exit_distance(const Probe& pr) const
  {
    const Tick_box& b = cells_[pr.cell].box;
    if(pr.d[0] > 0)
      return b.x1 - pr.p[0];
    if(pr.d[0] < 0)
      return pr.p[0] - b.x0;
    if(pr.d[1] > 0)
      return b.y1 - pr.p[1];
    return pr.p[1] - b.y0;
  }

private:
  bool leaves(std::size_t r, const Lattice_point& p, const Direction& d) const
  {
    return (d[0] > 0 && p[0] == width(r)) || (d[0] < 0 && p[0] == 0) || (d[1] > 0 && p[1] == height(r)) ||
           (d[1] < 0 && p[1] == 0);
  }

  static void stop(March_result& result, std::size_t r, const Lattice_point& p)
  {
    result.clamped = true;
    result.end_rectangle = r;
    result.end_point = p;
    for(int i = result.count; i < 2; ++i)
      result.hits[std::size_t(i)] = result.length;
  }

  // Crosses the side of the probe's rectangle that is perpendicular to `axis`; false at the
  // boundary of the surface.
  bool cross(Probe& pr, int axis) const
  {
    typedef Rectangle_complex RC;
    const RC::Side side = axis == 0 ? (pr.bias[0] > 0 ? RC::RIGHT : RC::LEFT) : (pr.bias[1] > 0 ? RC::TOP : RC::BOTTOM);
    const Length along = pr.p[1 - axis];
    int along_bias = pr.bias[1 - axis];
    const Length length = complex_.side_length(pr.rectangle, side);
    if((along == 0 && along_bias < 0) || (along == length && along_bias > 0))
      along_bias = -along_bias;
    const RC::Segment& s = complex_.segment(complex_.segment_at(pr.rectangle, side, along, along_bias));
    if(!s.glued)
      return false;
    pr.p = s.map(pr.p);
    pr.bias = s.map.rotate(pr.bias);
    pr.d = s.map.rotate(pr.d);
    pr.map = pr.map.then(s.map);
    pr.rectangle = complex_.segment(s.partner).rectangle;
    return true;
  }

  // Does the step of `pr` end on a clamped side of the probe's rectangle?
  bool crosses_clamped_line(const Probe& pr, Length step) const
  {
    typedef Rectangle_complex RC;
    const Lattice_point q = advance(pr.p, pr.d, step);
    const int axis = pr.d[0] != 0 ? 0 : 1;
    const Length end = axis == 0 ? width(pr.rectangle) : height(pr.rectangle);
    RC::Side side;
    if(pr.d[axis] > 0 && q[axis] == end)
      side = axis == 0 ? RC::RIGHT : RC::TOP;
    else if(pr.d[axis] < 0 && q[axis] == 0)
      side = axis == 0 ? RC::LEFT : RC::BOTTOM;
    else
      return false;
    return complex_.segment(complex_.segment_at(pr.rectangle, side, q[1 - axis], pr.bias[1 - axis])).is_clamped();
  }

  const Rectangle_complex& complex_;
  const std::vector<Mesh_cell>& cells_;
  const std::vector<Cell_tree>& trees_;
};

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_MESH_WALKER_H
