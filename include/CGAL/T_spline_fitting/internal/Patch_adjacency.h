// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// How the faces of a Bezier_patch_complex meet, derived from its shared edges and vertices alone:
// which piece [t0, t1] of which side of its patch every loop edge is, the faces at every vertex
// with the vertex's (u, v) in each, and the faces using every edge. With it a foot point search
// that stops on a side of one patch continues in the patches on the other side of that edge or
// around that vertex (T-vertices included), and the normal jump across edges can be sampled.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_PATCH_ADJACENCY_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_PATCH_ADJACENCY_H

#include <CGAL/T_spline_fitting/IO/Bezier_patch_complex.h>
#include <CGAL/T_spline_fitting/IO/internal/Patch_complex_facts.h>
#include <CGAL/T_spline_fitting/IO/internal/validate_patch_complex.h>
#include <CGAL/T_spline_fitting/internal/Patch_tessellation.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

/// One edge of a face's loop: the piece [t0, t1] of side `side` (0: v = 0, 1: u = 1, 2: v = 1,
/// 3: u = 0, each run in loop direction) that the edge covers.
struct Patch_loop_piece
{
  std::size_t edge = 0;
  bool forward = true;
  int side = 0;
  double t0 = 0., t1 = 1.;
  std::size_t start_vertex = 0; ///< the vertex at t0
};

/// A face of the complex through which an edge or a vertex passes, and where.
struct Patch_incidence
{
  std::size_t face = 0, piece = 0;
};

/// The (u, v) of the point at parameter t of a side run in loop direction.
inline void side_parameter(int side, double t, double& u, double& v)
{
  switch(side)
  {
  case 0: u = t, v = 0.; break;
  case 1: u = 1., v = t; break;
  case 2: u = 1. - t, v = 1.; break;
  default: u = 0., v = 1. - t; break;
  }
}

class Patch_adjacency
{
public:
  /// The complex must be valid (IO::internal::validate_patch_complex); a face whose loop does not
  /// follow its sides gets no pieces and so no neighbours.
  explicit Patch_adjacency(const IO::Bezier_patch_complex& c)
    : pieces_(c.faces.size()), edge_uses_(c.edges.size()), vertex_uses_(c.vertices.size())
  {
    const double tolerance = IO::internal::patch_complex_scale(c).tolerance;
    for(std::size_t f = 0; f < c.faces.size(); ++f)
    {
      split_loop(c, f, tolerance);
      for(std::size_t k = 0; k < pieces_[f].size(); ++k)
      {
        edge_uses_[pieces_[f][k].edge].push_back(Patch_incidence{f, k});
        vertex_uses_[pieces_[f][k].start_vertex].push_back(Patch_incidence{f, k});
      }
    }
  }

  const std::vector<Patch_loop_piece>& pieces(std::size_t face) const { return pieces_[face]; }
  /// The faces using edge e (two for an inner edge, one on the boundary), with their pieces.
  const std::vector<Patch_incidence>& edge_uses(std::size_t e) const { return edge_uses_[e]; }
  std::size_t number_of_edges() const { return edge_uses_.size(); }

  /// The (u, v) in piece k of face f at the edge parameter tau (0 at the edge's source).
  Patch_parameter at_edge_parameter(const Patch_incidence& use, double tau) const
  {
    const Patch_loop_piece& piece = pieces_[use.face][use.piece];
    const double s = piece.forward ? tau : 1. - tau;
    Patch_parameter q;
    q.patch = use.face;
    side_parameter(piece.side, piece.t0 + s * (piece.t1 - piece.t0), q.u, q.v);
    return q;
  }

  /// The other faces on which the point (u, v) of a side of `face` lies, with its (u, v) there:
  /// the face across the edge through it, or every face around the vertex at it. Each face once.
  void continuations(std::size_t face, double u, double v, std::vector<Patch_parameter>& out) const
  {
    const double delta = 1e-12;
    out.clear();
    auto add = [&](const Patch_parameter& q) {
      if(q.patch == face)
        return;
      for(const Patch_parameter& o : out)
        if(o.patch == q.patch)
          return;
      out.push_back(q);
    };
    auto add_vertex = [&](std::size_t vertex) {
      for(const Patch_incidence& use : vertex_uses_[vertex])
      {
        const Patch_loop_piece& piece = pieces_[use.face][use.piece];
        Patch_parameter q;
        q.patch = use.face;
        side_parameter(piece.side, piece.t0, q.u, q.v);
        add(q);
      }
    };
    const int sides[4] = {v == 0. ? 0 : -1, u == 1. ? 1 : -1, v == 1. ? 2 : -1, u == 0. ? 3 : -1};
    const double along[4] = {u, v, 1. - u, 1. - v};
    const std::vector<Patch_loop_piece>& loop = pieces_[face];
    for(int s : sides)
      for(std::size_t k = 0; s >= 0 && k < loop.size(); ++k)
      {
        const Patch_loop_piece& piece = loop[k];
        const double t = along[s];
        if(piece.side != s || t < piece.t0 - delta || t > piece.t1 + delta)
          continue;
        const double tau = (t - piece.t0) / (piece.t1 - piece.t0);
        if(tau <= delta)
          add_vertex(piece.start_vertex);
        else if(tau >= 1. - delta)
          add_vertex(loop[(k + 1) % loop.size()].start_vertex);
        else
          for(const Patch_incidence& use : edge_uses_[piece.edge])
            if(use.face != face)
              add(at_edge_parameter(use, piece.forward ? tau : 1. - tau));
      }
  }

private:
  // The pieces of face f's loop from its corner (0, 0), as IO::internal::loop_follows_patch_sides.
  void split_loop(const IO::Bezier_patch_complex& c, std::size_t f, double tolerance)
  {
    namespace IOi = IO::internal;
    const IO::Bezier_patch_complex::Face& face = c.faces[f];
    const std::size_t n = face.loop.size();
    std::size_t start = n;
    for(std::size_t k = 0; k < n && start == n; ++k)
      if(IOi::distance(c.vertices[IOi::start_vertex(c, face.loop[k])], face.control_points[0]) <= tolerance)
        start = k;
    if(start == n)
      return;
    int side = 0;
    double t = 0.;
    for(std::size_t i = 0; i < n && side < 4; ++i)
    {
      const IO::Bezier_patch_complex::Oriented_edge& oe = face.loop[(start + i) % n];
      const IOi::Cubic_Bezier_3 s = IOi::patch_side(face, side);
      const IOi::Cubic_Bezier_3 curve = IOi::oriented_curve(c, oe);
      const double t_end = IOi::distance(curve[3], s[3]) <= tolerance ? 1. : IOi::closest_parameter(s, curve[3], t);
      Patch_loop_piece piece;
      piece.edge = oe.edge;
      piece.forward = oe.forward;
      piece.side = side;
      piece.t0 = t;
      piece.t1 = t_end;
      piece.start_vertex = IOi::start_vertex(c, oe);
      pieces_[f].push_back(piece);
      t = t_end;
      if(t_end == 1.)
      {
        ++side;
        t = 0.;
      }
    }
    if(side != 4 || pieces_[f].size() != n)
      pieces_[f].clear();
  }

  std::vector<std::vector<Patch_loop_piece>> pieces_;
  std::vector<std::vector<Patch_incidence>> edge_uses_, vertex_uses_;
};

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_PATCH_ADJACENCY_H
