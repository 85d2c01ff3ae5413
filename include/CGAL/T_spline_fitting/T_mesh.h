// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// One global T-mesh of bicubic T-splines over all rectangles of a Rectangle_complex.
//
// Exactness. Every rectangle chart uses integer tick coordinates; a cell is a box of integers
// and a knot interval is the integer difference of two coordinates of one chart. Gluings map
// integers to integers, so the intervals on both sides of a seam agree, Rule 1 holds by
// construction and no floating-point knot value is ever summed. Ticks convert to flat lengths
// exactly (the unit is a power of two).
//
// Blending functions. Anchors sit at vertices. The neighbourhood of a vertex is cut into sectors
// by the clamped lines through it (boundary sides and creases). A sector that is a quadrant or a
// half-plane is clamped in the direction(s) across its clamped sides: there it carries two
// anchors per clamped direction, REAL (knots c,c,c,c,k1: interpolates the clamped line) and
// PHANTOM (c,c,c,k1,k2), as with an open knot vector. Each (sector, variant) is a Piece: a
// tensor-product cubic B-spline in the chart of the sector, with local knot vectors found by
// ray casting that runs through glued sides (developing the charts) and stops, repeating its
// last knot, at clamped lines. Pieces that are REAL across a crease and have the same variant
// along it are one control point on both sides: the EP rings are clamped patches joined C0 by
// shared boundary control points, elsewhere the T-spline is C2 across seams.
//
// Crease ends. A crease may end at a T-junction of the layout (Rectangle_complex::finalize():
// its continuation would cross a rectangle). It is then a knot line of multiplicity three whose
// two extra lines end at the end point P: the pieces anchored at P are clamped on both sides of
// the crease's line and of its continuation (two half-plane sectors, REAL shared, PHANTOM on each
// side), rays along the side through P stop there (they touch the extra lines), rays along the
// crease's line pass P, supports of functions whose rays pass beside P may cross the crease near
// P (they are smooth across it), and the extensions of the extra lines' T-junctions at P (face
// extension two bays along the continuation, edge extension one bay back) take part in
// analysis-suitability and cut the Bezier elements, whether or not the T-mesh has an edge along
// the continuation. The C0 kink fades out over those two bays; the surface stays C0 everywhere.
// Refining cells next to P is not exactly nested: the pieces anchored at P have a double or
// triple knot on the continuation, and their children anchored in the fading zone are no
// blending functions of the finer mesh (nesting_fix leaves them); elsewhere refinement is nested.
//
// Bezier elements are the faces of the extended T-mesh (T-mesh plus T-junction face
// extensions); every cell is cut by the extension chords that cross it. Derived data is rebuilt
// by update(); local knot vectors are cached and only those whose support meets a refined cell
// are cast again.

#ifndef CGAL_T_SPLINE_FITTING_T_MESH_H
#define CGAL_T_SPLINE_FITTING_T_MESH_H

#include <CGAL/T_spline_fitting/Check_result.h>
#include <CGAL/T_spline_fitting/Rectangle_complex.h>
#include <CGAL/T_spline_fitting/internal/Cell_tree.h>
#include <CGAL/T_spline_fitting/internal/Mesh_walker.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {

class T_mesh
{
public:
  typedef Rectangle_complex::Length Length;
  typedef internal::Tick_box Box;
  typedef internal::Mesh_cell Cell;
  typedef internal::Point_key Point_key;
  static constexpr std::size_t none = std::size_t(-1);

  enum Variant : std::uint8_t { PLAIN = 0, REAL = 1, PHANTOM = 2 };

  struct Vertex
  {
    Point_key point;           ///< canonical incidence
    bool interior_regular;     ///< not on the boundary and not an EP
  };

  /// A tensor-product cubic B-spline in the chart of `rectangle`, anchored at `anchor`, on the
  /// side `quadrant` of its clamped directions.
  struct Piece
  {
    std::size_t vertex = none, control_point = none;
    std::size_t rectangle = 0;
    Lattice_point anchor{{0, 0}};
    Direction quadrant{{1, 1}};
    std::array<Variant, 2> variant{{PLAIN, PLAIN}};
    std::array<std::array<Length, 5>, 2> knots; ///< knots[0] along x, knots[1] along y, in the chart
    std::size_t first_sheet = 0, sheet_count = 0;
  };

  /// The part of a piece's support that lies in one rectangle, with the map from the piece's
  /// chart to that rectangle's chart.
  struct Sheet
  {
    std::size_t piece = 0, rectangle = 0;
    Chart_map map;
    Box box;
  };

  struct Control_point
  {
    std::vector<std::size_t> pieces; ///< pieces[0] is the representative
  };

  struct T_junction
  {
    std::size_t vertex = 0, rectangle = 0;
    Lattice_point point{{0, 0}};
    Direction missing{{1, 0}}; ///< direction of the missing edge, in the rectangle's chart
    /// The end of the extra lines of a crease that ends at a T-junction of the layout (a knot
    /// line of multiplicity three): recorded whether or not the T-mesh continues the line there,
    /// so that the extensions of those lines take part in analysis-suitability. The closure never
    /// extends it (the crease stays where the layout ends it); it extends the other T-junction.
    bool crease_end = false;
  };

  /// A straight piece of a T-junction extension in one chart: along x (axis 0, at
  /// y = coordinate) or along y (axis 1, at x = coordinate), over [lo, hi].
  struct Extension_segment
  {
    std::size_t rectangle = 0;
    int axis = 0;
    Length coordinate = 0, lo = 0, hi = 0;
    std::size_t t_junction = 0;
    bool face = true; ///< face extension (else edge extension)
  };

  struct Element
  {
    std::size_t rectangle = 0, cell = 0;
    Box box;
  };

  /// A piece restricted to an element, through one of its sheets.
  struct Support
  {
    std::size_t piece = 0, sheet = 0;
  };

  struct Refinement_report
  {
    bool ok = true;
    std::string message;
    std::size_t requested = 0;      ///< cells split as asked
    std::size_t refused = 0;        ///< cells too small (1 tick) to be split
    std::size_t closure_splits = 0; ///< extra splits for analysis-suitability and nesting
    std::size_t closure_passes = 0; ///< rounds of the closure
  };

  T_mesh() {}

  /// A T-mesh whose cells are the tensor grids of the given interior knot lines (ticks, strictly
  /// inside (0, width) and (0, height)) in every rectangle.
  Check_result initialize(const Rectangle_complex& complex, const std::vector<std::vector<Length>>& x_lines,
                          const std::vector<std::vector<Length>>& y_lines);

  /// Tensor grids with intervals of at most `max_interval` ticks, as even as integers allow.
  Check_result initialize_uniform(const Rectangle_complex& complex, Length max_interval)
  {
    std::vector<std::vector<Length>> xs(complex.number_of_rectangles()), ys(complex.number_of_rectangles());
    for(std::size_t r = 0; r < complex.number_of_rectangles(); ++r)
      for(int axis = 0; axis < 2; ++axis)
      {
        const Length len = axis == 0 ? complex.width(r) : complex.height(r);
        const Length n = std::max<Length>(1, (len + max_interval - 1) / std::max<Length>(1, max_interval));
        for(Length i = 1; i < n; ++i)
          (axis == 0 ? xs : ys)[r].push_back(i * len / n);
      }
    return initialize(complex, xs, ys);
  }

  /// A T-mesh from its cells (each rectangle must be tiled by them; any rectangular partition,
  /// pinwheels included).
  Check_result initialize_from_cells(const Rectangle_complex& complex,
                                     const std::vector<std::pair<std::size_t, Box>>& cells);

  const Rectangle_complex& complex() const { return complex_; }

  // --- cells ----------------------------------------------------------------------------------
  std::size_t number_of_cells() const { return alive_cells_.size(); }
  /// The ids of the cells (sorted); ids of split cells are not reused.
  const std::vector<std::size_t>& cells() const { return alive_cells_; }
  const Cell& cell(std::size_t c) const { return cells_[c]; }

  /// The cell containing p + eps * bias (p in ticks of the chart of `rectangle`).
  template <typename T>
  std::size_t locate_cell(std::size_t rectangle, const std::array<T, 2>& p, const Direction& bias) const
  {
    return trees_[rectangle].cell(trees_[rectangle].locate(p, bias));
  }

  // --- editing --------------------------------------------------------------------------------
  /// Splits a cell by the line coordinate[axis] == at (axis 0: a vertical line x = at), without
  /// any closure (with initialize_from_cells, any T-mesh can be built).
  Check_result split_cell(std::size_t c, int axis, Length at)
  {
    Check_result r = split_cell_raw(c, axis, at);
    if(r)
    {
      invalidate_cache_around({c});
      update();
    }
    return r;
  }

  /// Splits every given cell (by id) at the integer midpoint of x (axes bit 1), of y (bit 2) or of
  /// both, where its side is more than one tick, without any closure; one update for all of them
  /// (an update per split made refinements quadratic in the mesh size). Returns the cells split.
  std::size_t split_cells_at_midpoints(const std::vector<std::pair<std::size_t, int>>& cells)
  {
    std::vector<std::size_t> split;
    for(const auto& [c, axes] : cells)
      if(c < cells_.size() && cells_[c].alive && split_at_midpoints(c, axes))
        split.push_back(c);
    if(!split.empty())
    {
      invalidate_cache_around(split);
      update();
    }
    return split.size();
  }

  /// Splits every given cell into four (at the integer midpoints), then adds the edges that keep
  /// the T-mesh analysis-suitable and its spline space nested over the previous one.
  Refinement_report refine(const std::vector<std::size_t>& cells);
  Refinement_report refine_uniformly() { return refine(alive_cells_); }

  // --- derived data (valid after any edit) -----------------------------------------------------
  const std::vector<Vertex>& vertices() const { return vertices_; }
  const std::vector<Piece>& pieces() const { return pieces_; }
  const std::vector<Sheet>& sheets() const { return sheets_; }
  const std::vector<Control_point>& control_points() const { return control_points_; }
  std::size_t number_of_control_points() const { return control_points_.size(); }
  const std::vector<T_junction>& t_junctions() const { return t_junctions_; }
  const std::vector<Extension_segment>& extensions() const { return extensions_; }
  const std::vector<Element>& elements() const { return elements_; }
  std::size_t number_of_elements() const { return elements_.size(); }

  /// The pieces that are not zero on element e.
  std::pair<const Support*, const Support*> supports(std::size_t e) const
  {
    return {supports_.data() + support_begin_[e], supports_.data() + support_begin_[e + 1]};
  }

  /// The element containing p + eps * bias (p in ticks, inside the rectangle): one bucket of
  /// the rectangle's element grid, then a short scan.
  template <typename T>
  std::size_t locate_element(std::size_t rectangle, const std::array<T, 2>& p, const Direction& bias) const
  {
    const Element_grid& g = grids_[rectangle];
    const std::size_t b = g.bucket(p[0], bias[0], 0) + g.columns * g.bucket(p[1], bias[1], 1);
    for(std::size_t k = g.begin[b]; k < g.begin[b + 1]; ++k)
    {
      const Box& e = elements_[g.ids[k]].box;
      if(inside(T(e.x0), T(e.x1), p[0], bias[0]) && inside(T(e.y0), T(e.y1), p[1], bias[1]))
        return g.ids[k];
    }
    // Not reached for points of the rectangle; the cells answer anyway.
    const std::size_t c = locate_cell(rectangle, p, bias);
    return cell_element_begin_[c];
  }

  /// Calls f(e) for every element of `rectangle` that overlaps `box` with positive area.
  template <typename F>
  void for_each_element_overlapping(std::size_t rectangle, const Box& box, F&& f) const
  {
    trees_[rectangle].for_each_overlapping(box, [&](std::size_t c) {
      const std::size_t first = cell_element_begin_[c];
      const std::size_t count = (chords_[c][1].size() + 1) * (chords_[c][0].size() + 1);
      for(std::size_t e = first; e < first + count; ++e)
        if(elements_[e].box.overlaps(box))
          f(e);
    });
  }

  /// Problems found by the last update (supports that cross a crease, inconsistent sectors).
  const Check_result& status() const { return status_; }

  /// No horizontal T-junction extension meets a vertical one.
  bool is_analysis_suitable(std::string* why = nullptr) const;

  /// The number of blending functions whose support overlaps itself (it wraps around a periodic
  /// direction with fewer than four knot intervals). Analysis-suitability does not guarantee
  /// linear independence for those; give periodic directions at least four intervals.
  std::size_t number_of_self_overlapping_supports() const
  {
    std::size_t count = 0;
    for(const Piece& p : pieces_)
    {
      bool overlap = false;
      for(std::size_t a = p.first_sheet; a < p.first_sheet + p.sheet_count && !overlap; ++a)
        for(std::size_t b = a + 1; b < p.first_sheet + p.sheet_count && !overlap; ++b)
          overlap = sheets_[a].rectangle == sheets_[b].rectangle && sheets_[a].box.overlaps(sheets_[b].box);
      count += overlap ? 1 : 0;
    }
    return count;
  }

  /// Rule 1 (opposite sides of every cell have equal sums of knot intervals) and Rule 2 (no two
  /// T-junctions on opposite sides of a cell face each other without the edge between them).
  Check_result check_rules() const;

  /// Every piece is one polynomial on every element (its knot lines are element lines), which
  /// makes Bezier extraction exact.
  Check_result check_element_spans() const;

  /// The span of the piece's knot vector (along `axis`, in its chart) that contains the
  /// preimage of element e through the sheet; none if the element straddles a knot.
  std::size_t span_of(const Support& s, std::size_t e, int axis, Box* preimage = nullptr) const
  {
    const Piece& p = pieces_[s.piece];
    const Box pre = internal::map_box(sheets_[s.sheet].map.inverse(), elements_[e].box);
    if(preimage)
      *preimage = pre;
    const std::array<Length, 5>& k = p.knots[std::size_t(axis)];
    for(std::size_t i = 0; i < 4; ++i)
      if(k[i] < k[i + 1] && k[i] <= pre.lo(axis) && pre.hi(axis) <= k[i + 1])
        return i;
    return none;
  }

  /// The element next to the anchor of piece p, inside its sector (where its dual functional is
  /// evaluated).
  std::size_t anchor_element(std::size_t piece) const
  {
    const Piece& p = pieces_[piece];
    return locate_element(p.rectangle, p.anchor, p.quadrant);
  }

  /// The number of pieces whose local knot vectors were cast during the last update (the rest
  /// came from the cache).
  std::size_t number_of_cast_pieces() const { return cast_pieces_; }

  /// Forgets the cached knot vectors (the next update casts every ray again).
  void clear_knot_cache() { knot_cache_.clear(); }

  void update();

private:
  typedef internal::Mesh_walker Walker;

  // Buckets of a power-of-two number of ticks: bucket arithmetic on ticks is exact.
  struct Element_grid
  {
    int shift = 0;
    std::size_t columns = 1, rows = 1;
    std::vector<std::size_t> begin, ids;

    template <typename T>
    std::size_t bucket(T x, int bias, int axis) const
    {
      const double scale = std::ldexp(1.0, -shift);
      double t = double(x) * scale;
      double b = std::floor(t);
      if(t == b && bias < 0)
        b -= 1;
      const double last = double((axis == 0 ? columns : rows) - 1);
      return std::size_t(b < 0 ? 0 : (b > last ? last : b));
    }
  };

  template <typename T>
  static bool inside(T lo, T hi, T x, int bias)
  {
    return (lo < x || (lo == x && bias > 0)) && (x < hi || (x == hi && bias < 0));
  }
  void build_element_grids();
  struct Quadrant;
  struct Piece_key
  {
    std::size_t rectangle;
    Length x, y;
    int qx, qy, vx, vy;
    friend bool operator==(const Piece_key& a, const Piece_key& b)
    {
      return a.rectangle == b.rectangle && a.x == b.x && a.y == b.y && a.qx == b.qx && a.qy == b.qy &&
             a.vx == b.vx && a.vy == b.vy;
    }
  };
  struct Piece_key_hash
  {
    std::size_t operator()(const Piece_key& k) const
    {
      internal::Point_key_hash h;
      return h(Point_key{k.rectangle, k.x, k.y}) ^ std::size_t((k.qx + 2) * 7 + (k.qy + 2) * 31 + k.vx * 101 + k.vy * 307);
    }
  };
  struct Cached_piece
  {
    std::array<std::array<Length, 5>, 2> knots;
    std::vector<Sheet> sheets;
  };

  Walker walker() const { return Walker(complex_, cells_, trees_); }
  static Piece_key key_of(const Piece& p)
  {
    return Piece_key{p.rectangle, p.anchor[0], p.anchor[1], p.quadrant[0], p.quadrant[1], int(p.variant[0]),
                     int(p.variant[1])};
  }

  Check_result split_cell_raw(std::size_t c, int axis, Length at)
  {
    if(c >= cells_.size() || !cells_[c].alive)
      return Check_result::failure("split_cell: there is no cell " + std::to_string(c));
    const Box b = cells_[c].box;
    if(axis < 0 || axis > 1 || at <= b.lo(axis) || at >= b.hi(axis))
      return Check_result::failure("split_cell: the line does not cross cell " + std::to_string(c));
    const std::size_t r = cells_[c].rectangle;
    const std::size_t low = cells_.size(), high = low + 1;
    Cell a = cells_[c], d = cells_[c];
    a.parent = d.parent = c;
    if(axis == 0)
      a.box.x1 = d.box.x0 = at;
    else
      a.box.y1 = d.box.y0 = at;
    const std::array<std::size_t, 2> nodes = trees_[r].split(cells_[c].node, axis, at, low, high);
    a.node = nodes[0];
    d.node = nodes[1];
    cells_[c].alive = false;
    cells_.push_back(a);
    cells_.push_back(d);
    return Check_result::success();
  }

  // Replaces cell c by the given boxes if they tile it exactly (inside it, no two overlapping,
  // areas summing to its area); false otherwise.
  bool tile_cell_raw(std::size_t c, std::vector<Box> boxes)
  {
    const Box b = cells_[c].box;
    std::sort(boxes.begin(), boxes.end(), [](const Box& x, const Box& y) { return x.x0 < y.x0; });
    double area = 0;
    for(std::size_t i = 0; i < boxes.size(); ++i)
    {
      if(!b.contains(boxes[i]))
        return false;
      for(std::size_t j = i + 1; j < boxes.size() && boxes[j].x0 < boxes[i].x1; ++j)
        if(boxes[i].overlaps(boxes[j]))
          return false;
      area += double(boxes[i].x1 - boxes[i].x0) * double(boxes[i].y1 - boxes[i].y0);
    }
    if(boxes.size() < 2 || area != double(b.x1 - b.x0) * double(b.y1 - b.y0))
      return false;
    const std::size_t first = cells_.size();
    const std::vector<std::size_t> nodes = trees_[cells_[c].rectangle].tile(cells_[c].node, boxes, first);
    cells_[c].alive = false;
    for(std::size_t i = 0; i < boxes.size(); ++i)
    {
      Cell t = cells_[c];
      t.box = boxes[i];
      t.node = nodes[i];
      t.parent = first + i;
      t.alive = true;
      cells_.push_back(t);
    }
    return true;
  }

  // Splits into four (or two when one side is a single tick); false if nothing could be split.
  bool split_in_four(std::size_t c) { return split_at_midpoints(c, 3); }

  // The integer midpoint of cell c along `axis`, moved onto a knot line that a cell next to it
  // (same rectangle) already has within 1/64 of its side. Midpoints of odd sides are rounded,
  // and the hierarchies of neighbouring columns round differently: botijo got a line at
  // x = 15436969 beside one at 15436970, elements 2^-31 wide that the thin plate could not
  // weigh and no CAD file can carry.
  Length snapped_midpoint(std::size_t c, int axis) const
  {
    const Box& b = cells_[c].box;
    const Length lo = b.lo(axis), hi = b.hi(axis), mid = lo + (hi - lo) / 2;
    Length best = mid, gap = std::max<Length>(1, (hi - lo) / 64) + 1;
    auto consider = [&](Length x) {
      if(x > lo && x < hi && std::abs(x - mid) < gap)
      {
        best = x;
        gap = std::abs(x - mid);
      }
    };
    for(std::size_t d : cells_next_to({c}))
      if(d != c && cells_[d].alive && cells_[d].rectangle == cells_[c].rectangle)
        for(const Length x : {cells_[d].box.lo(axis), cells_[d].box.hi(axis)})
          consider(x);
    for(const Length x : layout_vertices_along_line(cells_[c].rectangle, axis, mid))
      consider(x);
    return best;
  }

  // Where the line {p[axis] = at} of rectangle r, continued across glued sides in both
  // directions, passes by layout vertices: their coordinates along `axis` in r's chart. The
  // closure extends a line through the gluings, so a split line far from a layout vertex of
  // another rectangle can land one tick beside it there (eight at 0.1%: a midpoint in rectangle 10
  // ran on through rectangle 6 to one tick from a vertex on the far side of rectangle 5), and the
  // element between them is a sliver whose edges CAD readers merge.
  std::vector<Length> layout_vertices_along_line(std::size_t r, int axis, Length at) const
  {
    typedef Rectangle_complex Rc;
    std::vector<Length> result;
    const int across = axis, along = 1 - axis;
    for(const int sign : {1, -1})
    {
      std::size_t rect = r;
      Chart_map to_r;
      Lattice_point p{{0, 0}};
      p[across] = at;
      Direction d{{0, 0}};
      d[along] = sign;
      for(int hop = 0; hop < 16; ++hop)
      {
        const int a = d[0] != 0 ? 0 : 1, x = 1 - a; // travel and line coordinates in rect's chart
        const Rc::Side exit = a == 1 ? (d[1] > 0 ? Rc::TOP : Rc::BOTTOM) : (d[0] > 0 ? Rc::RIGHT : Rc::LEFT);
        const Rc::Side entry = Rc::Side((int(exit) + 2) % 4);
        auto side_level = [&](Rc::Side s) -> Length {
          return s == Rc::TOP ? complex_.height(rect) : s == Rc::RIGHT ? complex_.width(rect) : 0;
        };
        for(const Rc::Side side : {entry, exit})
          for(std::size_t g : complex_.side_segments(rect, side))
            for(const Length e : {complex_.segment(g).lo, complex_.segment(g).hi})
            {
              Lattice_point q;
              q[x] = e;
              q[a] = side_level(side);
              result.push_back(to_r(q)[across]);
            }
        Lattice_point out = p;
        out[a] = side_level(exit);
        const Rc::Segment* crossed = nullptr;
        for(std::size_t g : complex_.side_segments(rect, exit))
          if(complex_.segment(g).lo < out[x] && out[x] < complex_.segment(g).hi)
            crossed = &complex_.segment(g);
        if(crossed == nullptr || !crossed->glued)
          break;
        p = crossed->map(out);
        d = crossed->map.rotate(d);
        to_r = crossed->map.inverse().then(to_r);
        rect = complex_.segment(crossed->partner).rectangle;
        if(rect == r)
          break;
      }
    }
    return result;
  }

  // Splits cell c at the (snapped) midpoint of x (axes bit 1: by a vertical line), of y (bit 2)
  // or of both, where its side is more than one tick; false if nothing could be split.
  bool split_at_midpoints(std::size_t c, int axes)
  {
    const Box b = cells_[c].box;
    const bool sx = (axes & 1) && b.x1 - b.x0 >= 2, sy = (axes & 2) && b.y1 - b.y0 >= 2;
    const Length mx = sx ? snapped_midpoint(c, 0) : 0, my = sy ? snapped_midpoint(c, 1) : 0;
    if(sx)
    {
      split_cell_raw(c, 0, mx);
      if(sy)
      {
        const std::size_t first = cells_.size() - 2;
        split_cell_raw(first, 1, my);
        split_cell_raw(first + 1, 1, my);
      }
      return true;
    }
    if(sy)
    {
      split_cell_raw(c, 1, my);
      return true;
    }
    return false;
  }

  void build_tree(std::size_t r, const std::vector<Length>& xs, const std::vector<Length>& ys);
  // The T-junctions at one vertex and their extensions, with the cells their marches read: the
  // closure of a refinement looks at them again only when one of those cells was split.
  struct Vertex_junctions
  {
    std::vector<std::size_t> cells_read;     ///< the cells on both sides of every march step
    std::vector<T_junction> t_junctions;     ///< the vertex's own T-junction first (if any), then crease ends
    std::vector<Extension_segment> segments; ///< t_junction indexes t_junctions
  };
  typedef std::unordered_map<Point_key, Vertex_junctions, internal::Point_key_hash> Junction_map; ///< vertices with T-junctions
  typedef std::unordered_map<std::size_t, std::vector<Point_key>> Junction_readers; ///< cell -> vertices whose marches read it

  void compute_vertices();
  bool is_interior_regular(const Point_key& k) const;
  void compute_extensions();
  std::array<Point_key, 4> corner_keys(const Walker& w, std::size_t c) const;
  void find_t_junctions(const Walker& w, const Point_key& k, bool interior_regular, Vertex_junctions& out,
                        std::vector<std::array<std::vector<Length>, 2>>* chords) const;
  void append_t_junctions(const Vertex_junctions& found, std::size_t vertex, bool crease_ends);
  void refresh_t_junctions(const Walker& w, Junction_map& junctions, Junction_readers& readers,
                           const std::vector<std::size_t>& just_split, std::size_t& cells_seen);
  void compute_pieces();
  void compute_elements();
  void record_extension(const Walker& w, const Walker::Step& s, std::size_t t, bool face, Vertex_junctions& out,
                        std::vector<std::array<std::vector<Length>, 2>>* chords) const;
  Check_result develop(Piece& p, std::vector<Sheet>& out) const;
  std::vector<std::pair<std::size_t, std::size_t>> extension_conflicts() const;
  typedef std::tuple<std::size_t, int, Length> Split; // cell, axis, coordinate
  std::set<std::size_t> cells_next_to(const std::vector<std::size_t>& cells) const;
  std::vector<std::size_t> pieces_on_old_cells(const std::set<std::size_t>& old_cells) const;
  bool nesting_fix(const Piece& old_piece, Split& split, std::vector<std::size_t>& cells_read) const;
  bool rule_2_fix(std::size_t c, Split& split, std::vector<std::size_t>& cells_read) const;
  void invalidate_cache_around(const std::vector<std::size_t>& split_old_cells);
  bool is_crease_end(std::size_t r, const Lattice_point& p) const
  {
    const std::optional<std::size_t> v = complex_.layout_vertex_at(r, p);
    return v && complex_.layout_vertices()[*v].crease_end;
  }
  std::size_t old_ancestor(std::size_t c) const
  {
    while(c >= cells_at_last_update_)
      c = cells_[c].parent;
    return c;
  }

  Rectangle_complex complex_;
  std::vector<Cell> cells_;
  std::vector<internal::Cell_tree> trees_;

  std::vector<std::size_t> alive_cells_;
  std::vector<Vertex> vertices_;
  std::unordered_map<Point_key, std::size_t, internal::Point_key_hash> vertex_index_;
  std::vector<Piece> pieces_;
  std::vector<Sheet> sheets_;
  std::vector<Control_point> control_points_;
  std::vector<T_junction> t_junctions_;
  std::vector<Extension_segment> extensions_;
  std::vector<std::array<std::vector<Length>, 2>> chords_; ///< per cell: [0] y of chords along x, [1] x of chords along y
  std::vector<Element> elements_;
  std::vector<std::size_t> cell_element_begin_;
  std::vector<Element_grid> grids_;
  std::vector<Support> supports_;
  std::vector<std::size_t> support_begin_;
  std::unordered_map<Piece_key, Cached_piece, Piece_key_hash> knot_cache_;
  Check_result status_;
  std::size_t cells_at_last_update_ = 0;
  std::size_t cast_pieces_ = 0;
};

// --- construction ----------------------------------------------------------------------------

inline void T_mesh::build_tree(std::size_t r, const std::vector<Length>& xs, const std::vector<Length>& ys)
{
  // Balanced cuts of the tensor grid: the tree depth grows like log(cells).
  struct Region
  {
    std::size_t node, i0, i1, j0, j1;
  };
  trees_[r].reset(Box{xs.front(), ys.front(), xs.back(), ys.back()}, cells_.size());
  Cell root;
  root.rectangle = r;
  root.box = Box{xs.front(), ys.front(), xs.back(), ys.back()};
  root.node = 0;
  root.parent = cells_.size();
  cells_.push_back(root);
  std::vector<Region> stack{Region{cells_.size() - 1, 0, xs.size() - 1, 0, ys.size() - 1}};
  while(!stack.empty())
  {
    const Region g = stack.back();
    stack.pop_back();
    const bool cut_x = (g.i1 - g.i0) >= (g.j1 - g.j0);
    if((cut_x ? g.i1 - g.i0 : g.j1 - g.j0) < 2)
      continue;
    const std::size_t mid = cut_x ? (g.i0 + g.i1) / 2 : (g.j0 + g.j1) / 2;
    split_cell_raw(g.node, cut_x ? 0 : 1, cut_x ? xs[mid] : ys[mid]);
    const std::size_t low = cells_.size() - 2, high = low + 1;
    // Initial cells are their own parents: no cell of the first grid is a refinement.
    cells_[low].parent = low;
    cells_[high].parent = high;
    if(cut_x)
    {
      stack.push_back(Region{low, g.i0, mid, g.j0, g.j1});
      stack.push_back(Region{high, mid, g.i1, g.j0, g.j1});
    }
    else
    {
      stack.push_back(Region{low, g.i0, g.i1, g.j0, mid});
      stack.push_back(Region{high, g.i0, g.i1, mid, g.j1});
    }
  }
}

inline Check_result T_mesh::initialize(const Rectangle_complex& complex, const std::vector<std::vector<Length>>& x_lines,
                                       const std::vector<std::vector<Length>>& y_lines)
{
  if(!complex.is_finalized())
    return Check_result::failure("the rectangle complex is not finalized (call finalize() and check its result)");
  const std::size_t n = complex.number_of_rectangles();
  if(x_lines.size() != n || y_lines.size() != n)
    return Check_result::failure("initialize: give knot lines for each of the " + std::to_string(n) + " rectangles");
  complex_ = complex;
  cells_.clear();
  trees_.assign(n, internal::Cell_tree());
  knot_cache_.clear();
  for(std::size_t r = 0; r < n; ++r)
  {
    std::vector<Length> xs{0}, ys{0};
    for(int axis = 0; axis < 2; ++axis)
    {
      const Length len = axis == 0 ? complex.width(r) : complex.height(r);
      std::vector<Length> lines = axis == 0 ? x_lines[r] : y_lines[r];
      std::sort(lines.begin(), lines.end());
      lines.erase(std::unique(lines.begin(), lines.end()), lines.end());
      for(Length l : lines)
      {
        if(l <= 0 || l >= len)
          return Check_result::failure("initialize: the knot line " + std::to_string(l) + " of rectangle " +
                                       std::to_string(r) + " is not inside (0, " + std::to_string(len) + ")");
        (axis == 0 ? xs : ys).push_back(l);
      }
      (axis == 0 ? xs : ys).push_back(len);
    }
    build_tree(r, xs, ys);
  }
  cells_at_last_update_ = 0;
  update();
  return status_;
}

inline Check_result T_mesh::initialize_from_cells(const Rectangle_complex& complex,
                                                  const std::vector<std::pair<std::size_t, Box>>& cells)
{
  if(!complex.is_finalized())
    return Check_result::failure("the rectangle complex is not finalized (call finalize() and check its result)");
  const std::size_t n = complex.number_of_rectangles();
  std::vector<std::vector<Box>> per_rect(n);
  for(std::size_t i = 0; i < cells.size(); ++i)
  {
    const std::size_t r = cells[i].first;
    const Box& b = cells[i].second;
    if(r >= n)
      return Check_result::failure("cell " + std::to_string(i) + " names rectangle " + std::to_string(r) +
                                   ", but there are " + std::to_string(n));
    if(!b.has_area() || b.x0 < 0 || b.y0 < 0 || b.x1 > complex.width(r) || b.y1 > complex.height(r))
      return Check_result::failure("cell " + std::to_string(i) + " is empty or leaves rectangle " + std::to_string(r));
    per_rect[r].push_back(b);
  }
  complex_ = complex;
  cells_.clear();
  trees_.assign(n, internal::Cell_tree());
  knot_cache_.clear();
  for(std::size_t r = 0; r < n; ++r)
  {
    const Box whole{0, 0, complex.width(r), complex.height(r)};
    trees_[r].reset(whole, cells_.size());
    Cell root;
    root.rectangle = r;
    root.box = whole;
    root.parent = cells_.size();
    cells_.push_back(root);
    // Recursive guillotine cuts: a line that crosses no cell splits the region in two.
    struct Region
    {
      std::size_t cell;
      std::vector<Box> boxes;
    };
    std::vector<Region> stack{Region{cells_.size() - 1, per_rect[r]}};
    while(!stack.empty())
    {
      Region g = std::move(stack.back());
      stack.pop_back();
      const Box region = cells_[g.cell].box;
      if(g.boxes.size() == 1 && g.boxes[0] == region)
        continue;
      bool found = false;
      for(int axis = 0; axis < 2 && !found; ++axis)
      {
        std::set<Length> candidates;
        for(const Box& b : g.boxes)
          if(b.lo(axis) > region.lo(axis))
            candidates.insert(b.lo(axis));
        for(Length at : candidates)
        {
          bool crosses = false;
          for(const Box& b : g.boxes)
            if(b.lo(axis) < at && at < b.hi(axis))
              crosses = true;
          if(crosses)
            continue;
          split_cell_raw(g.cell, axis, at);
          const std::size_t low = cells_.size() - 2, high = low + 1;
          cells_[low].parent = low;
          cells_[high].parent = high;
          Region a{low, {}}, b{high, {}};
          for(const Box& x : g.boxes)
            (x.hi(axis) <= at ? a : b).boxes.push_back(x);
          stack.push_back(std::move(a));
          stack.push_back(std::move(b));
          found = true;
          break;
        }
      }
      // No straight cut (a pinwheel): the boxes become the children of one node, if they tile it.
      if(!found && !tile_cell_raw(g.cell, g.boxes))
      {
        std::ostringstream m;
        m << "the cells of rectangle " << r << " do not tile the region [" << region.x0 << ", " << region.x1 << "] x ["
          << region.y0 << ", " << region.y1 << "] (overlapping or missing cells)";
        return Check_result::failure(m.str());
      }
    }
  }
  cells_at_last_update_ = 0;
  update();
  return status_;
}

// --- derived data ----------------------------------------------------------------------------

inline void T_mesh::compute_vertices()
{
  const Walker w = walker();
  alive_cells_.clear();
  std::vector<Point_key> keys;
  for(std::size_t c = 0; c < cells_.size(); ++c)
  {
    if(!cells_[c].alive)
      continue;
    alive_cells_.push_back(c);
    for(const Point_key& k : corner_keys(w, c))
      keys.push_back(k);
  }
  {
    std::unordered_set<Point_key, internal::Point_key_hash> unique(keys.begin(), keys.end());
    keys.assign(unique.begin(), unique.end());
  }
  std::sort(keys.begin(), keys.end());
  vertices_.clear();
  vertex_index_.clear();
  vertices_.reserve(keys.size());
  for(const Point_key& k : keys)
  {
    vertex_index_.emplace(k, vertices_.size());
    vertices_.push_back(Vertex{k, is_interior_regular(k)});
  }
}

inline bool T_mesh::is_interior_regular(const Point_key& k) const
{
  const Lattice_point p{k.x, k.y};
  if(p[0] > 0 && p[0] < complex_.width(k.rectangle) && p[1] > 0 && p[1] < complex_.height(k.rectangle))
    return true;
  if(std::optional<std::size_t> lv = complex_.layout_vertex_at(k.rectangle, p))
  {
    const Rectangle_complex::Layout_vertex& l = complex_.layout_vertices()[*lv];
    return !l.on_boundary && l.valence == 4;
  }
  return internal::side_segment_through(complex_, k.rectangle, p).glued;
}

inline void T_mesh::record_extension(const Walker& w, const Walker::Step& s, std::size_t t, bool face,
                                     Vertex_junctions& out, std::vector<std::array<std::vector<Length>, 2>>* chords) const
{
  typedef Rectangle_complex RC;
  s.add_cells_to(out.cells_read);
  const int axis = s.d[0] != 0 ? 0 : 1;
  const Lattice_point q = internal::advance(s.from, s.d, s.length);
  Extension_segment e;
  e.rectangle = s.rectangle;
  e.axis = axis;
  e.coordinate = s.from[1 - axis];
  e.lo = std::min(s.from[axis], q[axis]);
  e.hi = std::max(s.from[axis], q[axis]);
  e.t_junction = t;
  e.face = face;
  out.segments.push_back(e);
  // On a rectangle side: also in the glued charts, so that intersections are found per chart.
  const Length end = axis == 0 ? w.height(s.rectangle) : w.width(s.rectangle);
  if(e.coordinate == 0 || e.coordinate == end)
  {
    const RC::Side side = axis == 0 ? (e.coordinate == 0 ? RC::BOTTOM : RC::TOP) : (e.coordinate == 0 ? RC::LEFT : RC::RIGHT);
    for(std::size_t si : complex_.side_segments(s.rectangle, side))
    {
      const RC::Segment& seg = complex_.segment(si);
      const Length lo = std::max(seg.lo, e.lo), hi = std::min(seg.hi, e.hi);
      if(!seg.glued || lo >= hi)
        continue;
      Lattice_point a = axis == 0 ? Lattice_point{lo, e.coordinate} : Lattice_point{e.coordinate, lo};
      Lattice_point b = axis == 0 ? Lattice_point{hi, e.coordinate} : Lattice_point{e.coordinate, hi};
      a = seg.map(a);
      b = seg.map(b);
      Extension_segment m = e;
      m.rectangle = complex_.segment(seg.partner).rectangle;
      m.axis = a[1] == b[1] ? 0 : 1;
      m.coordinate = a[1 - m.axis];
      m.lo = std::min(a[m.axis], b[m.axis]);
      m.hi = std::max(a[m.axis], b[m.axis]);
      out.segments.push_back(m);
    }
  }
  // A face extension through the inside of a cell cuts it into Bezier elements.
  if(chords && face && s.a.ok && s.b.ok && s.a.cell == s.b.cell)
  {
    const int cell_axis = s.a.d[0] != 0 ? 0 : 1;
    (*chords)[s.a.cell][std::size_t(cell_axis)].push_back(s.a.p[1 - cell_axis]);
  }
}

inline std::array<T_mesh::Point_key, 4> T_mesh::corner_keys(const Walker& w, std::size_t c) const
{
  const Box& b = cells_[c].box;
  const std::size_t r = cells_[c].rectangle;
  return {{w.canonical(r, {b.x0, b.y0}), w.canonical(r, {b.x1, b.y0}), w.canonical(r, {b.x0, b.y1}),
           w.canonical(r, {b.x1, b.y1})}};
}

inline void T_mesh::find_t_junctions(const Walker& w, const Point_key& k, bool interior_regular, Vertex_junctions& out,
                                     std::vector<std::array<std::vector<Length>, 2>>* chords) const
{
  out.cells_read.clear();
  out.t_junctions.clear();
  out.segments.clear();
  // A face extension runs two bays into the missing edge's direction, an edge extension one bay
  // the other way.
  auto extend = [&](std::size_t r, const Lattice_point& p, const Direction& d) {
    const std::size_t t = out.t_junctions.size() - 1;
    w.march(r, p, d, 2, std::numeric_limits<Length>::max() / 4,
            [&](const Walker::Step& s) { record_extension(w, s, t, true, out, chords); });
    w.march(r, p, Direction{-d[0], -d[1]}, 1, std::numeric_limits<Length>::max() / 4,
            [&](const Walker::Step& s) { record_extension(w, s, t, false, out, chords); });
  };
  static const Direction directions[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  const std::size_t r = k.rectangle;
  const Lattice_point p{k.x, k.y};
  if(interior_regular)
  {
    // The cells in the four quadrants; an edge runs between two neighbouring ones that differ.
    std::size_t q[4];
    static const Direction quadrant[4] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
    for(int i = 0; i < 4; ++i)
    {
      const Walker::Probe pr = w.probe_cell(r, p, quadrant[i]);
      q[i] = pr.ok ? pr.cell : none;
    }
    int edges = 0, missing = 0;
    for(int i = 0; i < 4; ++i)
    {
      // directions[i] runs between quadrant[i] and quadrant[i - 1].
      if(q[i] != q[(i + 3) % 4])
        ++edges;
      else
        missing = i;
    }
    if(edges == 3)
    {
      out.t_junctions.push_back(T_junction{none, r, p, directions[missing]});
      extend(r, p, directions[missing]);
      return;
    }
  }
  // Crease ends (Rectangle_complex::Layout_vertex::crease_end): the extra lines of the crease end
  // at the point, their missing edge runs into the rectangle whose side carries the point.
  const std::optional<std::size_t> lv = complex_.layout_vertex_at(r, p);
  if(!lv || !complex_.layout_vertices()[*lv].crease_end)
    return;
  for(const Rectangle_complex::Incidence& inc : complex_.layout_vertices()[*lv].incidences)
  {
    const Length wd = complex_.width(inc.rectangle), ht = complex_.height(inc.rectangle);
    const bool on_x = inc.point[0] == 0 || inc.point[0] == wd, on_y = inc.point[1] == 0 || inc.point[1] == ht;
    if(on_x == on_y)
      continue; // a corner
    const Direction d = on_x ? Direction{inc.point[0] == 0 ? 1 : -1, 0} : Direction{0, inc.point[1] == 0 ? 1 : -1};
    T_junction tj{none, inc.rectangle, inc.point, d};
    tj.crease_end = true;
    out.t_junctions.push_back(tj);
    extend(inc.rectangle, inc.point, d);
  }
}

inline void T_mesh::append_t_junctions(const Vertex_junctions& found, std::size_t vertex, bool crease_ends)
{
  for(std::size_t i = 0; i < found.t_junctions.size(); ++i)
  {
    if(found.t_junctions[i].crease_end != crease_ends)
      continue;
    const std::size_t t = t_junctions_.size();
    t_junctions_.push_back(found.t_junctions[i]);
    t_junctions_.back().vertex = vertex;
    for(const Extension_segment& s : found.segments)
      if(s.t_junction == i)
      {
        extensions_.push_back(s);
        extensions_.back().t_junction = t;
      }
  }
}

inline void T_mesh::compute_extensions()
{
  const Walker w = walker();
  t_junctions_.clear();
  extensions_.clear();
  chords_.assign(cells_.size(), std::array<std::vector<Length>, 2>());
  // The vertices' own T-junctions first, then the crease ends.
  std::vector<std::pair<std::size_t, Vertex_junctions>> crease_ends;
  Vertex_junctions found;
  for(std::size_t v = 0; v < vertices_.size(); ++v)
  {
    find_t_junctions(w, vertices_[v].point, vertices_[v].interior_regular, found, &chords_);
    append_t_junctions(found, v, false);
    if(!found.t_junctions.empty() && found.t_junctions.back().crease_end)
      crease_ends.emplace_back(v, found);
  }
  for(const auto& c : crease_ends)
    append_t_junctions(c.second, c.first, true);
  for(std::array<std::vector<Length>, 2>& c : chords_)
    for(std::vector<Length>& v : c)
    {
      std::sort(v.begin(), v.end());
      v.erase(std::unique(v.begin(), v.end()), v.end());
    }
}

inline void T_mesh::refresh_t_junctions(const Walker& w, Junction_map& junctions, Junction_readers& readers,
                                        const std::vector<std::size_t>& just_split, std::size_t& cells_seen)
{
  // A split adds edges only at the ends of its line, which are corners of the two new cells: only
  // there can a vertex become or stop being a T-junction. Extensions change where their marches
  // read a cell that is split now. The first pass looks at every vertex.
  const bool first = cells_seen == 0;
  if(first)
    vertex_index_.clear();
  std::vector<Point_key> look;
  for(std::size_t c = first ? 0 : cells_seen; c < cells_.size(); ++c)
  {
    if(first && !cells_[c].alive)
      continue;
    // nesting_fix asks whether a point is a vertex: the closure keeps the set of vertices only.
    for(const Point_key& k : corner_keys(w, c))
      if(vertex_index_.emplace(k, none).second || !first)
        look.push_back(k);
  }
  cells_seen = cells_.size();
  for(std::size_t c : just_split)
  {
    auto it = readers.find(c);
    if(it == readers.end())
      continue;
    look.insert(look.end(), it->second.begin(), it->second.end());
    readers.erase(it);
  }
  if(!first)
  {
    std::sort(look.begin(), look.end());
    look.erase(std::unique(look.begin(), look.end()), look.end());
  }
  Vertex_junctions found;
  for(const Point_key& k : look)
  {
    find_t_junctions(w, k, is_interior_regular(k), found, nullptr);
    if(found.t_junctions.empty())
    {
      junctions.erase(k);
      continue;
    }
    for(std::size_t c : found.cells_read)
      readers[c].push_back(k);
    junctions[k] = found;
  }
  t_junctions_.clear();
  extensions_.clear();
  for(bool crease_ends : {false, true})
    for(const auto& entry : junctions)
      append_t_junctions(entry.second, none, crease_ends);
}

struct T_mesh::Quadrant
{
  Quadrant(std::size_t r, const Lattice_point& point, const Direction& quadrant) : rectangle(r), p(point), q(quadrant) {}

  std::size_t rectangle;
  Lattice_point p;
  Direction q;
  std::array<std::size_t, 2> neighbour{{none, none}}; ///< across the half-line along x (0) / y (1)
  std::array<bool, 2> clamped{{false, false}};
  std::array<Chart_map, 2> map;                        ///< this chart to the neighbour's
  std::size_t sector = none;
  Chart_map from_rep;                                  ///< sector representative's chart to this one
  bool operator<(const Quadrant& o) const
  {
    return std::tie(rectangle, p[0], p[1], q[0], q[1]) < std::tie(o.rectangle, o.p[0], o.p[1], o.q[0], o.q[1]);
  }
};

inline Check_result T_mesh::develop(Piece& piece, std::vector<Sheet>& out) const
{
  typedef Rectangle_complex RC;
  const Box support{piece.knots[0][0], piece.knots[1][0], piece.knots[0][4], piece.knots[1][4]};
  std::vector<std::pair<std::size_t, Chart_map>> queue{{piece.rectangle, Chart_map()}};
  std::set<std::tuple<std::size_t, int, Length, Length>> seen{{piece.rectangle, 0, 0, 0}};
  for(std::size_t k = 0; k < queue.size(); ++k)
  {
    const std::size_t r = queue[k].first;
    const Chart_map m = queue[k].second;
    const Box b = internal::map_box(m, support);
    const Box clip = b.intersection(Box{0, 0, complex_.width(r), complex_.height(r)});
    if(!clip.has_area())
      continue;
    out.push_back(Sheet{0, r, m, clip});
    for(int s = 0; s < 4; ++s)
    {
      const int axis = (s == RC::BOTTOM || s == RC::TOP) ? 1 : 0; // axis across the side
      const bool beyond = (s == RC::BOTTOM || s == RC::LEFT) ? b.lo(axis) < 0 : b.hi(axis) > clip.hi(axis);
      if(!beyond)
        continue;
      for(std::size_t si : complex_.side_segments(r, RC::Side(s)))
      {
        const RC::Segment& seg = complex_.segment(si);
        if(std::min(seg.hi, clip.hi(1 - axis)) <= std::max(seg.lo, clip.lo(1 - axis)))
          continue;
        // Rays stop at creases, so a support crosses a crease only near the point where the
        // crease ends at a T-junction (its rays pass beside the end point): the function is a
        // B-spline of the knot line of multiplicity three that ends there, smooth across it.
        if(!seg.glued)
        {
          std::ostringstream msg;
          msg << "the support of the blending function anchored at (" << piece.anchor[0] << ", " << piece.anchor[1]
              << ") of rectangle " << piece.rectangle << " crosses the boundary on the "
              << RC::side_name(RC::Side(s)) << " side of rectangle " << r;
          return Check_result::failure(msg.str());
        }
        const Chart_map next = m.then(seg.map);
        const std::size_t r2 = complex_.segment(seg.partner).rectangle;
        if(seen.insert(std::make_tuple(r2, next.quarter_turns, next.tx, next.ty)).second)
          queue.emplace_back(r2, next);
      }
    }
  }
  return Check_result::success();
}

inline void T_mesh::compute_pieces()
{
  const Walker w = walker();
  pieces_.clear();
  sheets_.clear();
  control_points_.clear();
  cast_pieces_ = 0;
  std::vector<std::size_t> parent;
  auto find = [&](std::size_t x) {
    while(parent[x] != x)
      x = parent[x] = parent[parent[x]];
    return x;
  };
  auto unite = [&](std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if(a != b)
      parent[std::max(a, b)] = std::min(a, b);
  };
  auto fail = [&](const std::string& m) {
    if(status_.ok)
      status_ = Check_result::failure(m);
  };

  for(std::size_t v = 0; v < vertices_.size(); ++v)
  {
    const Point_key& key = vertices_[v].point;
    // Quadrants around the vertex, over all its incidences.
    std::vector<Quadrant> quads;
    for(const Point_key& inc : w.incidences(key.rectangle, Lattice_point{key.x, key.y}))
      for(int qx : {-1, 1})
        for(int qy : {-1, 1})
          if(w.is_inside(inc.rectangle, Lattice_point{inc.x, inc.y}, Direction{qx, qy}))
            quads.push_back(Quadrant(inc.rectangle, Lattice_point{inc.x, inc.y}, Direction{qx, qy}));
    std::sort(quads.begin(), quads.end());
    auto find_quadrant = [&](std::size_t r, const Lattice_point& p, const Direction& q) {
      for(std::size_t i = 0; i < quads.size(); ++i)
        if(quads[i].rectangle == r && quads[i].p == p && quads[i].q == q)
          return i;
      return none;
    };
    typedef Rectangle_complex RC;
    for(Quadrant& Q : quads)
      for(int h = 0; h < 2; ++h)
      {
        // The half-line along axis h; the quadrant on its other side differs in the other axis.
        Direction other = Q.q;
        other[1 - h] = -other[1 - h];
        if(w.is_inside(Q.rectangle, Q.p, other))
        {
          Q.neighbour[h] = find_quadrant(Q.rectangle, Q.p, other);
          continue;
        }
        const RC::Side side = h == 0 ? (other[1] < 0 ? RC::BOTTOM : RC::TOP) : (other[0] < 0 ? RC::LEFT : RC::RIGHT);
        const RC::Segment& seg = complex_.segment(complex_.segment_at(Q.rectangle, side, Q.p[h], Q.q[h]));
        Q.clamped[h] = seg.is_clamped();
        if(!seg.glued)
          continue;
        Q.map[h] = seg.map;
        Q.neighbour[h] = find_quadrant(complex_.segment(seg.partner).rectangle, seg.map(Q.p), seg.map.rotate(other));
        if(Q.neighbour[h] == none)
          fail("inconsistent quadrants around a layout vertex");
      }
    // A crease that ends at this vertex (a T-junction of the layout, Rectangle_complex): the
    // crease is a knot line of multiplicity three whose extra lines end here, so the pieces
    // anchored here are clamped on both sides of the line and of its continuation (REAL across
    // it shared, PHANTOM on each side), exactly as on the crease itself. Their knots along the
    // line, and the knots of the neighbouring pieces, come from ordinary ray casting through the
    // end point; the kink fades out over the face extension of the end point's T-junction.
    if(quads.size() == 4)
    {
      // The half-line opposite to a clamped one is clamped too (snapshot first: only the
      // layout's clamped lines are continued, by zero length). With a crease along the side
      // that the ended crease meets (a T of creases) all four quadrants become sectors.
      std::vector<std::array<bool, 2>> was(quads.size());
      for(std::size_t i = 0; i < quads.size(); ++i)
        was[i] = quads[i].clamped;
      for(std::size_t i = 0; i < quads.size(); ++i)
        for(int h = 0; h < 2; ++h)
        {
          if(!was[i][std::size_t(h)] || quads[i].neighbour[std::size_t(h)] == none ||
             quads[i].neighbour[std::size_t(1 - h)] == none)
            continue;
          const std::size_t n = quads[i].neighbour[std::size_t(h)], m = quads[i].neighbour[std::size_t(1 - h)];
          for(int k = 0; k < 2; ++k)
          {
            const std::size_t x = quads[m].neighbour[std::size_t(k)];
            if(x == none || x == i || x == n || was[m][std::size_t(k)])
              continue;
            // The half-line between m and x is opposite to the clamped one.
            for(int l = 0; l < 2; ++l)
              if(quads[x].neighbour[std::size_t(l)] == m)
                quads[x].clamped[std::size_t(l)] = true;
            quads[m].clamped[std::size_t(k)] = true;
          }
        }
    }
    // Sectors: quadrants connected across half-lines that are not clamped.
    struct Sector
    {
      std::size_t rep;
      std::vector<std::size_t> quads;
      std::size_t first_piece, piece_count;
    };
    std::vector<Sector> sectors;
    for(std::size_t s = 0; s < quads.size(); ++s)
    {
      if(quads[s].sector != none)
        continue;
      Sector sec{s, {s}, 0, 0};
      quads[s].sector = sectors.size();
      quads[s].from_rep = Chart_map(); // from the start for now
      for(std::size_t k = 0; k < sec.quads.size(); ++k)
      {
        const Quadrant& Q = quads[sec.quads[k]];
        for(int h = 0; h < 2; ++h)
          if(!Q.clamped[h] && Q.neighbour[h] != none && quads[Q.neighbour[h]].sector == none)
          {
            Quadrant& N = quads[Q.neighbour[h]];
            N.sector = sectors.size();
            N.from_rep = Q.from_rep.then(Q.map[h]);
            sec.quads.push_back(Q.neighbour[h]);
          }
      }
      sec.rep = *std::min_element(sec.quads.begin(), sec.quads.end()); // quads are sorted
      const Chart_map to_rep = quads[sec.rep].from_rep.inverse();
      for(std::size_t i : sec.quads)
        quads[i].from_rep = to_rep.then(quads[i].from_rep);
      sectors.push_back(sec);
    }
    // Pieces of each sector, and their local knot vectors.
    for(Sector& sec : sectors)
    {
      const Quadrant& rep = quads[sec.rep];
      std::array<bool, 2> clamped_axis{{false, false}};
      if(sec.quads.size() == 1)
        clamped_axis = {{true, true}};
      else if(sec.quads.size() == 2)
      {
        // The half-line inside the sector is along axis h; the sector is clamped across the other.
        // The half-line inside the sector runs along axis h: the sector lies on one side of the
        // clamped line across h, so it is clamped in direction h.
        const int h = (rep.neighbour[0] != none && !rep.clamped[0] && quads[rep.neighbour[0]].sector == rep.sector) ? 0 : 1;
        clamped_axis[std::size_t(h)] = true;
      }
      else if(sec.quads.size() == 4)
      {
        for(std::size_t i : sec.quads)
          if(quads[i].clamped[0] || quads[i].clamped[1])
            fail("a crease ends at the vertex (" + std::to_string(key.x) + ", " + std::to_string(key.y) +
                 ") of rectangle " + std::to_string(key.rectangle));
      }
      else
      {
        fail("a sector of " + std::to_string(sec.quads.size()) + " quadrants at vertex (" + std::to_string(key.x) +
             ", " + std::to_string(key.y) + ") of rectangle " + std::to_string(key.rectangle) +
             " (a crease ends inside the surface)");
        continue;
      }
      sec.first_piece = pieces_.size();
      std::vector<std::array<Variant, 2>> variants;
      for(Variant vx : clamped_axis[0] ? std::vector<Variant>{REAL, PHANTOM} : std::vector<Variant>{PLAIN})
        for(Variant vy : clamped_axis[1] ? std::vector<Variant>{REAL, PHANTOM} : std::vector<Variant>{PLAIN})
          variants.push_back({{vx, vy}});
      std::array<std::array<Length, 5>, 2> plain_or_phantom, real;
      bool cast = false;
      for(const std::array<Variant, 2>& var : variants)
      {
        Piece p;
        p.vertex = v;
        p.rectangle = rep.rectangle;
        p.anchor = rep.p;
        p.quadrant = rep.q;
        p.variant = var;
        auto cached = knot_cache_.find(key_of(p));
        std::vector<Sheet> sheets;
        if(cached != knot_cache_.end())
        {
          p.knots = cached->second.knots;
          sheets = cached->second.sheets;
        }
        else
        {
          if(!cast)
          {
            // Ray casting, once per sector and axis.
            for(int a = 0; a < 2; ++a)
            {
              const Length x = rep.p[std::size_t(a)];
              Direction e{0, 0};
              e[std::size_t(a)] = 1;
              if(!clamped_axis[std::size_t(a)])
              {
                const Walker::March_result plus = w.march(rep.rectangle, rep.p, e, 2);
                const Walker::March_result minus = w.march(rep.rectangle, rep.p, Direction{-e[0], -e[1]}, 2);
                plain_or_phantom[std::size_t(a)] = {{x - minus.hits[1], x - minus.hits[0], x, x + plus.hits[0], x + plus.hits[1]}};
                real[std::size_t(a)] = plain_or_phantom[std::size_t(a)];
              }
              else
              {
                const int sigma = rep.q[std::size_t(a)];
                e[std::size_t(a)] = sigma;
                const Walker::March_result in = w.march(rep.rectangle, rep.p, e, 2);
                if(sigma > 0)
                {
                  plain_or_phantom[std::size_t(a)] = {{x, x, x, x + in.hits[0], x + in.hits[1]}};
                  real[std::size_t(a)] = {{x, x, x, x, x + in.hits[0]}};
                }
                else
                {
                  plain_or_phantom[std::size_t(a)] = {{x - in.hits[1], x - in.hits[0], x, x, x}};
                  real[std::size_t(a)] = {{x - in.hits[0], x, x, x, x}};
                }
              }
            }
            cast = true;
          }
          for(int a = 0; a < 2; ++a)
            p.knots[std::size_t(a)] = var[std::size_t(a)] == REAL ? real[std::size_t(a)] : plain_or_phantom[std::size_t(a)];
          Check_result d = develop(p, sheets);
          if(!d)
            fail(d.message);
          knot_cache_[key_of(p)] = Cached_piece{p.knots, sheets};
          ++cast_pieces_;
        }
        p.first_sheet = sheets_.size();
        p.sheet_count = sheets.size();
        for(Sheet s : sheets)
        {
          s.piece = pieces_.size();
          sheets_.push_back(s);
        }
        pieces_.push_back(p);
        parent.push_back(parent.size());
      }
      sec.piece_count = pieces_.size() - sec.first_piece;
    }
    // Sharing across creases: REAL across the crease, same variant along it.
    for(const Quadrant& Q : quads)
      for(int h = 0; h < 2; ++h)
      {
        if(!Q.clamped[h] || Q.neighbour[h] == none)
          continue;
        const Quadrant& N = quads[Q.neighbour[h]];
        Direction along{0, 0};
        along[std::size_t(h)] = Q.q[std::size_t(h)];
        const Direction in_rep = Q.from_rep.inverse().rotate(along);
        const Direction in_rep_n = N.from_rep.inverse().rotate(Q.map[h].rotate(along));
        const std::size_t a_along = in_rep[0] != 0 ? 0 : 1, n_along = in_rep_n[0] != 0 ? 0 : 1;
        const Sector& S = sectors[Q.sector];
        const Sector& T = sectors[N.sector];
        for(std::size_t i = S.first_piece; i < S.first_piece + S.piece_count; ++i)
        {
          if(pieces_[i].variant[1 - a_along] != REAL)
            continue;
          bool matched = false;
          for(std::size_t j = T.first_piece; j < T.first_piece + T.piece_count; ++j)
            if(pieces_[j].variant[1 - n_along] == REAL && pieces_[j].variant[n_along] == pieces_[i].variant[a_along])
            {
              unite(i, j);
              matched = true;
            }
          if(!matched)
            fail("the sectors on both sides of a crease at vertex (" + std::to_string(key.x) + ", " +
                 std::to_string(key.y) + ") of rectangle " + std::to_string(key.rectangle) + " do not match");
        }
      }
  }
  // Control points: classes of shared pieces, in the order of their first piece.
  std::vector<std::size_t> cp_of_root(pieces_.size(), none);
  for(std::size_t i = 0; i < pieces_.size(); ++i)
  {
    const std::size_t root = find(i);
    if(cp_of_root[root] == none)
    {
      cp_of_root[root] = control_points_.size();
      control_points_.push_back(Control_point());
    }
    pieces_[i].control_point = cp_of_root[root];
    control_points_[cp_of_root[root]].pieces.push_back(i);
  }
}

inline void T_mesh::compute_elements()
{
  elements_.clear();
  cell_element_begin_.assign(cells_.size(), none);
  // Elements in a canonical order (by rectangle, then row, then column), whatever the history.
  std::vector<std::size_t> order = alive_cells_;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::make_tuple(cells_[a].rectangle, cells_[a].box.y0, cells_[a].box.x0) <
           std::make_tuple(cells_[b].rectangle, cells_[b].box.y0, cells_[b].box.x0);
  });
  for(std::size_t c : order)
  {
    cell_element_begin_[c] = elements_.size();
    const Box& b = cells_[c].box;
    std::vector<Length> xs{b.x0}, ys{b.y0};
    xs.insert(xs.end(), chords_[c][1].begin(), chords_[c][1].end());
    ys.insert(ys.end(), chords_[c][0].begin(), chords_[c][0].end());
    xs.push_back(b.x1);
    ys.push_back(b.y1);
    for(std::size_t i = 0; i + 1 < xs.size(); ++i)
      for(std::size_t j = 0; j + 1 < ys.size(); ++j)
        elements_.push_back(Element{cells_[c].rectangle, c, Box{xs[i], ys[j], xs[i + 1], ys[j + 1]}});
  }
  // Supports: every sheet of every piece, on the elements it covers (counting sort by element).
  auto for_each_covered = [&](std::size_t s, auto&& f) {
    for_each_element_overlapping(sheets_[s].rectangle, sheets_[s].box, f);
  };
  support_begin_.assign(elements_.size() + 1, 0);
  for(std::size_t s = 0; s < sheets_.size(); ++s)
    for_each_covered(s, [&](std::size_t e) { ++support_begin_[e + 1]; });
  std::partial_sum(support_begin_.begin(), support_begin_.end(), support_begin_.begin());
  supports_.assign(support_begin_.back(), Support());
  std::vector<std::size_t> fill(support_begin_.begin(), support_begin_.end() - 1);
  for(std::size_t s = 0; s < sheets_.size(); ++s)
    for_each_covered(s, [&](std::size_t e) { supports_[fill[e]++] = Support{sheets_[s].piece, s}; });
  build_element_grids();
}

inline void T_mesh::build_element_grids()
{
  const std::size_t n = complex_.number_of_rectangles();
  std::vector<std::size_t> count(n, 0);
  for(const Element& e : elements_)
    ++count[e.rectangle];
  grids_.assign(n, Element_grid());
  for(std::size_t r = 0; r < n; ++r)
  {
    // About two buckets per element.
    Element_grid& g = grids_[r];
    const Length w = complex_.width(r), h = complex_.height(r);
    g.shift = 0;
    while(double((w >> g.shift) + 1) * double((h >> g.shift) + 1) > 2.0 * double(count[r]) + 4)
      ++g.shift;
    g.columns = std::size_t(((w - 1) >> g.shift) + 1);
    g.rows = std::size_t(((h - 1) >> g.shift) + 1);
    g.begin.assign(g.columns * g.rows + 1, 0);
  }
  auto for_each_bucket = [&](const Element& e, auto&& f) {
    const Element_grid& g = grids_[e.rectangle];
    const std::size_t i0 = std::size_t(e.box.x0 >> g.shift), i1 = std::min(g.columns - 1, std::size_t((e.box.x1 - 1) >> g.shift));
    const std::size_t j0 = std::size_t(e.box.y0 >> g.shift), j1 = std::min(g.rows - 1, std::size_t((e.box.y1 - 1) >> g.shift));
    for(std::size_t j = j0; j <= j1; ++j)
      for(std::size_t i = i0; i <= i1; ++i)
        f(i + g.columns * j);
  };
  for(const Element& e : elements_)
    for_each_bucket(e, [&](std::size_t b) { ++grids_[e.rectangle].begin[b + 1]; });
  for(Element_grid& g : grids_)
  {
    std::partial_sum(g.begin.begin(), g.begin.end(), g.begin.begin());
    g.ids.assign(g.begin.back(), 0);
  }
  std::vector<std::vector<std::size_t>> fill(n);
  for(std::size_t r = 0; r < n; ++r)
    fill[r].assign(grids_[r].begin.begin(), grids_[r].begin.end() - 1);
  for(std::size_t e = 0; e < elements_.size(); ++e)
    for_each_bucket(elements_[e], [&](std::size_t b) { grids_[elements_[e].rectangle].ids[fill[elements_[e].rectangle][b]++] = e; });
}

inline void T_mesh::update()
{
  status_ = Check_result::success();
  compute_vertices();
  compute_extensions();
  compute_pieces();
  compute_elements();
  cells_at_last_update_ = cells_.size();
}

// --- checks ----------------------------------------------------------------------------------

inline std::vector<std::pair<std::size_t, std::size_t>> T_mesh::extension_conflicts() const
{
  // Per chart: horizontal pieces against vertical pieces sorted by x.
  std::vector<std::vector<std::size_t>> horizontal(complex_.number_of_rectangles()),
    vertical(complex_.number_of_rectangles());
  for(std::size_t i = 0; i < extensions_.size(); ++i)
    (extensions_[i].axis == 0 ? horizontal : vertical)[extensions_[i].rectangle].push_back(i);
  std::vector<std::pair<std::size_t, std::size_t>> conflicts;
  for(std::size_t r = 0; r < complex_.number_of_rectangles(); ++r)
  {
    std::vector<std::size_t>& v = vertical[r];
    std::sort(v.begin(), v.end(), [&](std::size_t a, std::size_t b) { return extensions_[a].coordinate < extensions_[b].coordinate; });
    for(std::size_t hi : horizontal[r])
    {
      const Extension_segment& h = extensions_[hi];
      auto it = std::lower_bound(v.begin(), v.end(), h.lo,
                                 [&](std::size_t a, Length x) { return extensions_[a].coordinate < x; });
      for(; it != v.end() && extensions_[*it].coordinate <= h.hi; ++it)
      {
        const Extension_segment& e = extensions_[*it];
        if(e.t_junction != h.t_junction && e.lo <= h.coordinate && h.coordinate <= e.hi)
          conflicts.emplace_back(hi, *it);
      }
    }
  }
  return conflicts;
}

inline bool T_mesh::is_analysis_suitable(std::string* why) const
{
  const std::vector<std::pair<std::size_t, std::size_t>> c = extension_conflicts();
  if(c.empty())
    return true;
  if(why)
  {
    const T_junction& a = t_junctions_[extensions_[c[0].first].t_junction];
    const T_junction& b = t_junctions_[extensions_[c[0].second].t_junction];
    std::ostringstream m;
    m << c.size() << " intersections of T-junction extensions, e.g. the horizontal extension of the T-junction at ("
      << a.point[0] << ", " << a.point[1] << ") of rectangle " << a.rectangle
      << " meets the vertical extension of the T-junction at (" << b.point[0] << ", " << b.point[1]
      << ") of rectangle " << b.rectangle;
    *why = m.str();
  }
  return false;
}

inline Check_result T_mesh::check_rules() const
{
  const Walker w = walker();
  for(std::size_t c : alive_cells_)
  {
    const Box& b = cells_[c].box;
    const std::size_t r = cells_[c].rectangle;
    // Knot intervals along the four sides, walking counter-clockwise from each corner.
    std::array<std::vector<Length>, 4> intervals;
    const Lattice_point corners[4] = {{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}};
    const Direction dirs[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    for(int s = 0; s < 4; ++s)
    {
      const Length len = (s % 2 == 0) ? b.x1 - b.x0 : b.y1 - b.y0;
      Length last = 0;
      w.walk(r, corners[s], dirs[s], len, [&](const Walker::Step& st) {
        if(st.length <= 0)
          return;
        last += st.length;
        intervals[std::size_t(s)].push_back(st.length);
      });
      if(last != len)
        return Check_result::failure("Rule 1: the side of cell " + std::to_string(c) + " could not be walked");
    }
    auto sum = [](const std::vector<Length>& v) { return std::accumulate(v.begin(), v.end(), Length(0)); };
    if(sum(intervals[0]) != sum(intervals[2]) || sum(intervals[1]) != sum(intervals[3]))
      return Check_result::failure("Rule 1 is violated on cell " + std::to_string(c) +
                                   ": opposite sides have different sums of knot intervals");
    for(const std::vector<Length>& v : intervals)
      for(Length l : v)
        if(l <= 0)
          return Check_result::failure("cell " + std::to_string(c) + " has a knot interval " + std::to_string(l));
    // Rule 2: T-junctions facing each other across the cell, at the same coordinate.
    for(int axis = 0; axis < 2; ++axis)
    {
      const std::vector<Length>& low = intervals[axis == 0 ? 0 : 3];
      const std::vector<Length>& high = intervals[axis == 0 ? 2 : 1];
      std::set<Length> positions;
      Length pos = axis == 0 ? b.x0 : b.y1;
      for(std::size_t i = 0; i + 1 < low.size(); ++i)
        positions.insert(pos += (axis == 0 ? low[i] : -low[i]));
      pos = axis == 0 ? b.x1 : b.y0;
      for(std::size_t i = 0; i + 1 < high.size(); ++i)
      {
        pos += (axis == 0 ? -high[i] : high[i]);
        if(positions.count(pos))
          return Check_result::failure("Rule 2 is violated on cell " + std::to_string(c) + " of rectangle " +
                                       std::to_string(r) + ": T-junctions on opposite sides at " +
                                       (axis == 0 ? "x = " : "y = ") + std::to_string(pos) +
                                       " could be joined by an edge");
      }
    }
  }
  return Check_result::success();
}

inline Check_result T_mesh::check_element_spans() const
{
  for(std::size_t e = 0; e < elements_.size(); ++e)
    for(const Support* s = supports(e).first; s != supports(e).second; ++s)
      for(int axis = 0; axis < 2; ++axis)
        if(span_of(*s, e, axis) == none)
        {
          const Piece& p = pieces_[s->piece];
          std::ostringstream m;
          m << "element " << e << " [" << elements_[e].box.x0 << ", " << elements_[e].box.x1 << "] x ["
            << elements_[e].box.y0 << ", " << elements_[e].box.y1 << "] of rectangle " << elements_[e].rectangle
            << " straddles a knot of the blending function anchored at (" << p.anchor[0] << ", " << p.anchor[1]
            << ") of rectangle " << p.rectangle << " (the T-mesh is not analysis-suitable?)";
          return Check_result::failure(m.str());
        }
  return Check_result::success();
}

// --- refinement ------------------------------------------------------------------------------

inline std::set<std::size_t> T_mesh::cells_next_to(const std::vector<std::size_t>& cells) const
{
  // The cells met by walking around each given cell (both sides of its boundary).
  const Walker w = walker();
  std::set<std::size_t> result;
  for(std::size_t c : cells)
  {
    const Box& b = cells_[c].box;
    const Lattice_point corners[4] = {{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}};
    const Direction dirs[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    for(int s = 0; s < 4; ++s)
    {
      const Length len = (s % 2 == 0) ? b.x1 - b.x0 : b.y1 - b.y0;
      w.walk(cells_[c].rectangle, corners[s], dirs[s], len, [&](const Walker::Step& st) {
        if(st.a.ok)
          result.insert(st.a.cell);
        if(st.b.ok)
          result.insert(st.b.cell);
      });
    }
  }
  return result;
}

inline std::vector<std::size_t> T_mesh::pieces_on_old_cells(const std::set<std::size_t>& old_cells) const
{
  std::set<std::size_t> result;
  for(std::size_t c : old_cells)
  {
    if(c >= cell_element_begin_.size() || cell_element_begin_[c] == none)
      continue;
    for(std::size_t e = cell_element_begin_[c]; e < elements_.size() && elements_[e].cell == c; ++e)
      for(const Support* s = supports(e).first; s != supports(e).second; ++s)
        result.insert(s->piece);
  }
  return std::vector<std::size_t>(result.begin(), result.end());
}

inline void T_mesh::invalidate_cache_around(const std::vector<std::size_t>& split_old_cells)
{
  // Knot vectors change only where a ray meets a new edge; new edges lie in split cells, so the
  // pieces that overlap a split cell or a cell next to it (old mesh) are cast again.
  std::set<std::size_t> old_cells;
  for(std::size_t c : cells_next_to(split_old_cells))
    old_cells.insert(old_ancestor(c));
  old_cells.insert(split_old_cells.begin(), split_old_cells.end());
  for(std::size_t p : pieces_on_old_cells(old_cells))
    knot_cache_.erase(key_of(pieces_[p]));
}

// Blending function refinement (Sederberg et al. 2004): the old piece is refined by every knot
// that the current mesh shows along the rays of its anchor, recursively, until each child is a
// blending function of the mesh (same anchor, same knots). Where a child has a knot the mesh
// lacks, or its anchor is no vertex, returns the split that adds it.
inline bool T_mesh::nesting_fix(const Piece& old_piece, Split& split, std::vector<std::size_t>& cells_read) const
{
  cells_read.clear();
  auto read = [&](const Walker::Step& st) { st.add_cells_to(cells_read); };
  const Walker w = walker();
  typedef std::array<std::array<Length, 5>, 2> Knots;
  std::vector<Knots> work{old_piece.knots};
  std::size_t guard = 0;
  while(!work.empty() && ++guard < 4096)
  {
    const Knots k = work.back();
    work.pop_back();
    const Lattice_point anchor{k[0][2], k[1][2]};
    // The chart where the anchor lies.
    const Sheet* sheet = nullptr;
    for(std::size_t s = old_piece.first_sheet; s < old_piece.first_sheet + old_piece.sheet_count && !sheet; ++s)
    {
      const Lattice_point q = sheets_[s].map(anchor);
      const Box& b = sheets_[s].box;
      if(b.x0 <= q[0] && q[0] <= b.x1 && b.y0 <= q[1] && q[1] <= b.y1)
        sheet = &sheets_[s];
    }
    if(!sheet)
      continue;
    const std::size_t r = sheet->rectangle;
    const Lattice_point q = sheet->map(anchor);
    bool refined = false;
    for(int a = 0; a < 2 && !refined; ++a)
    {
      const std::array<Length, 5>& ka = k[std::size_t(a)];
      const Length x = ka[2];
      // Knots ahead of the anchor, as distances, for each direction the function extends to.
      std::vector<std::pair<int, std::vector<Length>>> sides;
      if(ka[0] == x && ka[1] == x)
        sides.push_back({1, ka[3] == x ? std::vector<Length>{ka[4] - x} : std::vector<Length>{ka[3] - x, ka[4] - x}});
      else if(ka[4] == x && ka[3] == x)
        sides.push_back({-1, ka[1] == x ? std::vector<Length>{x - ka[0]} : std::vector<Length>{x - ka[1], x - ka[0]}});
      else
      {
        sides.push_back({1, {ka[3] - x, ka[4] - x}});
        sides.push_back({-1, {x - ka[1], x - ka[0]}});
      }
      for(const auto& side : sides)
      {
        Direction e{0, 0};
        e[std::size_t(a)] = side.first;
        const Direction d = sheet->map.rotate(e);
        const Walker::March_result m = w.march(r, q, d, 2, std::numeric_limits<Length>::max() / 4, read);
        for(std::size_t i = 0; i < side.second.size(); ++i)
        {
          const Length want = side.second[i], have = m.hits[i];
          if(have == want)
            continue;
          // A ray that stops at the end point of a crease (it runs along the side that the
          // crease ends on) meets the knot line of multiplicity three there: the child gets
          // that knot inserted, as often as the mesh's ray repeats it.
          const bool stop_at_crease_end = m.clamped && have == m.length && is_crease_end(m.end_rectangle, m.end_point);
          if(have < want && (stop_at_crease_end || !(m.clamped && std::size_t(m.count) <= i + 1 && have == m.length)))
          {
            // The mesh has a knot the child lacks: insert it (two children).
            std::array<Length, 6> ext;
            const Length t = x + side.first * have;
            std::size_t n = 0;
            for(Length v : ka)
              ext[n++] = v;
            ext[5] = t;
            std::sort(ext.begin(), ext.end());
            for(std::size_t c = 0; c < 2; ++c)
            {
              Knots child = k;
              for(std::size_t j = 0; j < 5; ++j)
                child[std::size_t(a)][j] = ext[c + j];
              work.push_back(child);
            }
            refined = true;
            break;
          }
          // The mesh lacks the child's knot: add an edge across the ray there.
          bool found = false;
          w.march(r, q, d, 1 << 30, want, [&](const Walker::Step& st) {
            const Walker::Probe& pr = st.a.ok ? st.a : st.b;
            const Lattice_point end = internal::advance(pr.p, pr.d, st.length);
            if(st.length > 0 && !found)
            {
              found = true;
              split = Split(pr.cell, pr.d[0] != 0 ? 0 : 1, end[pr.d[0] != 0 ? 0 : 1]);
            }
            else if(st.length > 0)
              split = Split(pr.cell, pr.d[0] != 0 ? 0 : 1, end[pr.d[0] != 0 ? 0 : 1]);
          });
          // No edge can give the child's knot when the mesh has that line already, once, and the
          // child has it twice: a double knot of the lines beyond the end of a crease (the
          // kink that fades out there), whose children in that zone are no blending functions
          // of any finer mesh. That old function is then not reproduced exactly (the surface
          // moves a little there); the closure does not loop on it.
          if(found)
          {
            const Box& cb = cells_[std::get<0>(split)].box;
            const int ax = std::get<1>(split);
            found = cb.lo(ax) < std::get<2>(split) && std::get<2>(split) < cb.hi(ax);
          }
          return found;
        }
        if(refined)
          break;
      }
    }
    if(refined)
      continue;
    // Same knots: the anchor must be a vertex.
    if(vertex_index_.count(w.canonical(r, q)))
      continue;
    const std::size_t c = locate_cell(r, q, Direction{1, 1});
    const Box& b = cells_[c].box;
    if(b.x0 < q[0] && q[0] < b.x1)
      split = Split(c, 0, q[0]);
    else
      split = Split(c, 1, q[1]);
    return true;
  }
  return false;
}

// Rule 2: T-junctions on opposite sides of cell c at the same coordinate are joined.
inline bool T_mesh::rule_2_fix(std::size_t c, Split& split, std::vector<std::size_t>& cells_read) const
{
  const Walker w = walker();
  const Box& b = cells_[c].box;
  const std::size_t r = cells_[c].rectangle;
  cells_read.clear();
  auto positions = [&](const Lattice_point& start, const Direction& d, Length len) {
    std::set<Length> result;
    Length pos = 0;
    const int axis = d[0] != 0 ? 0 : 1;
    w.walk(r, start, d, len, [&](const Walker::Step& st) {
      st.add_cells_to(cells_read);
      pos += st.length;
      if(pos < len)
        result.insert(start[std::size_t(axis)] + d[std::size_t(axis)] * pos);
    });
    return result;
  };
  for(int axis = 0; axis < 2; ++axis)
  {
    const std::set<Length> low = axis == 0 ? positions({b.x0, b.y0}, {1, 0}, b.x1 - b.x0)
                                           : positions({b.x0, b.y0}, {0, 1}, b.y1 - b.y0);
    const std::set<Length> high = axis == 0 ? positions({b.x0, b.y1}, {1, 0}, b.x1 - b.x0)
                                            : positions({b.x1, b.y0}, {0, 1}, b.y1 - b.y0);
    for(Length v : low)
      if(high.count(v))
      {
        split = Split(c, axis, v);
        return true;
      }
  }
  return false;
}

inline T_mesh::Refinement_report T_mesh::refine(const std::vector<std::size_t>& cells)
{
  Refinement_report report;
  const T_mesh saved = *this;
  const std::size_t old_count = cells_.size();
  const std::vector<std::size_t> alive_before = alive_cells_;
  // The closure is local in practice (at most a few dozen rounds, each extending lines by one
  // bay); a seam glued with a shift that is incommensurate with the knot lines can make it run
  // around the surface. Beyond these limits the refinement is undone and refused.
  const std::size_t closure_limit = 32 * cells.size() + 4 * alive_before.size() + 1024, pass_limit = 1024;
  for(std::size_t c : cells)
  {
    if(c >= cells_.size() || !cells_[c].alive || c >= old_count)
      continue;
    if(split_in_four(c))
      ++report.requested;
    else
      ++report.refused;
  }
  const Walker w = walker();
  // The closure repeats its checks every pass, but a check's result holds while none of the cells
  // it read is split: T-junctions and extensions per vertex (refresh_t_junctions), the cells
  // around a cell, rule 2 per cell, nesting per old piece.
  Junction_map junctions;
  Junction_readers readers;
  std::vector<std::size_t> just_split;
  std::size_t cells_seen = 0;
  std::unordered_map<std::size_t, std::vector<std::size_t>> around, rule_2_holds, nested;
  // The cells a check read, once each: a march reads a cell for every step beside it, and
  // nesting_fix marches again for every child, so the raw list repeats cells many times over.
  auto read_once = [](std::vector<std::size_t>&& read) {
    std::sort(read.begin(), read.end());
    read.erase(std::unique(read.begin(), read.end()), read.end());
    read.shrink_to_fit();
    return std::move(read);
  };
  auto unsplit = [&](const std::vector<std::size_t>& read) {
    return std::all_of(read.begin(), read.end(), [&](std::size_t c) { return cells_[c].alive; });
  };
  auto cells_around = [&](const std::vector<std::size_t>& cells) {
    std::set<std::size_t> result;
    for(std::size_t c : cells)
    {
      auto it = around.find(c);
      if(it == around.end() || !unsplit(it->second))
      {
        const std::set<std::size_t> next = cells_next_to({c});
        it = around.insert_or_assign(c, std::vector<std::size_t>(next.begin(), next.end())).first;
      }
      result.insert(it->second.begin(), it->second.end());
    }
    return result;
  };
  auto split_old_cells = [&]() {
    std::vector<std::size_t> v;
    for(std::size_t c : alive_before)
      if(!cells_[c].alive)
        v.push_back(c);
    return v;
  };
  for(;;)
  {
    if(report.closure_splits > closure_limit || report.closure_passes > pass_limit)
    {
      const std::string counts = " (" + std::to_string(report.closure_passes) + " passes, " +
                                 std::to_string(report.closure_splits) + " splits)";
      *this = saved;
      report = Refinement_report();
      report.ok = false;
      report.message = "the refinement closure does not stay local (a seam glued with a shift that is incommensurate "
                       "with the knot lines carries it around the surface); the mesh is unchanged: refine fewer cells "
                       "at a time, away from such seams" + counts;
      return report;
    }
    refresh_t_junctions(w, junctions, readers, just_split, cells_seen);
    just_split.clear();
    std::vector<Split> splits;
    // Analysis-suitability: extend one T-junction of every crossing pair by one bay.
    std::set<std::size_t> chosen;
    for(const auto& c : extension_conflicts())
    {
      const Extension_segment& a = extensions_[c.first];
      const Extension_segment& b = extensions_[c.second];
      std::size_t pick = a.face || !b.face ? a.t_junction : b.t_junction;
      if(t_junctions_[pick].crease_end)
        pick = pick == a.t_junction ? b.t_junction : a.t_junction;
      if(!t_junctions_[pick].crease_end)
        chosen.insert(pick);
    }
    for(std::size_t t : chosen)
    {
      const T_junction& tj = t_junctions_[t];
      const Direction n = internal::left_normal(tj.missing);
      const Walker::Probe pr = w.probe_cell(tj.rectangle, tj.point, internal::add(tj.missing, n), tj.missing);
      if(pr.ok)
      {
        const int axis = pr.d[0] != 0 ? 1 : 0; // the new edge runs along d: cut across the other axis
        splits.emplace_back(pr.cell, axis, pr.p[std::size_t(axis)]);
      }
    }
    if(splits.empty())
    {
      // Rule 2, on the new cells and their neighbours.
      std::vector<std::size_t> fresh;
      for(std::size_t c = old_count; c < cells_.size(); ++c)
        if(cells_[c].alive)
          fresh.push_back(c);
      for(std::size_t c : cells_around(fresh))
      {
        auto known = rule_2_holds.find(c);
        if(!cells_[c].alive || (known != rule_2_holds.end() && unsplit(known->second)))
          continue;
        Split s;
        std::vector<std::size_t> cells_read;
        if(rule_2_fix(c, s, cells_read))
          splits.push_back(s);
        else
          rule_2_holds[c] = read_once(std::move(cells_read));
      }
    }
    if(splits.empty())
    {
      // Nesting: every old blending function near the refined cells is a sum of new ones.
      std::set<std::size_t> old_cells;
      const std::vector<std::size_t> split_old = split_old_cells();
      for(std::size_t c : cells_around(split_old))
        old_cells.insert(old_ancestor(c));
      old_cells.insert(split_old.begin(), split_old.end());
      for(std::size_t p : pieces_on_old_cells(old_cells))
      {
        // A piece that was nested stays so while the cells along its rays are not split.
        auto known = nested.find(p);
        if(known != nested.end() && unsplit(known->second))
          continue;
        Split s;
        std::vector<std::size_t> cells_read;
        if(nesting_fix(pieces_[p], s, cells_read))
          splits.push_back(s);
        else
          nested[p] = read_once(std::move(cells_read));
      }
    }
    if(splits.empty())
      break;
    ++report.closure_passes;
    std::sort(splits.begin(), splits.end());
    splits.erase(std::unique(splits.begin(), splits.end(),
                             [](const Split& a, const Split& b) { return std::get<0>(a) == std::get<0>(b); }),
                 splits.end());
    for(const Split& s : splits)
      if(split_cell_raw(std::get<0>(s), std::get<1>(s), std::get<2>(s)))
      {
        ++report.closure_splits;
        just_split.push_back(std::get<0>(s));
      }
  }
  invalidate_cache_around(split_old_cells());
  update();
  if(!status_)
  {
    report.ok = false;
    report.message = status_.message;
  }
  return report;
}

} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_T_MESH_H
