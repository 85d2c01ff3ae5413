// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The data a fit matches, read once from the mesh and its chart points into flat arrays:
// - position samples: every vertex at its chart point, weighted by its area (a third of the areas
//   of its faces), so that the sum approximates the L2 distance over the surface; a border vertex
//   weighs at least half a vertex of mean area;
// - tangent samples: every face at its flat centroid, with the 3D centroid, the face's area, the
//   unit normal of the mesh's normal field there (vertex_normals.h) and the Jacobian of the chart
//   triangle (3D edges against flat edges: the derivative targets X_u, X_v; translations between
//   charts do not change it), turned into the tangent plane of that normal. A face gets no
//   tangent sample when its chart triangle cannot be framed in one chart (see
//   face_chart_frames.h), is degenerate, or is flipped against the face's orientation. Where
//   the chart triangle is a sliver of a face that is not one, the Jacobian loses its stretch
//   (see largest_chart_distortion);
// - on faces much longer than the mesh's typical edge (a flat region closed by a few long
//   triangles, like the bottom of a jug), position samples inside the face too, because the
//   vertices alone leave its interior to the regularisation (see large_face_subdivisions()).

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_FITTING_SAMPLES_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_FITTING_SAMPLES_H

#include <CGAL/T_spline_fitting/Chart_point.h>
#include <CGAL/T_spline_fitting/Rectangle_complex.h>
#include <CGAL/T_spline_fitting/internal/face_chart_frames.h>
#include <CGAL/T_spline_fitting/internal/vertex_normals.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

struct Position_sample
{
  std::size_t patch = 0;
  double u = 0, v = 0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double weight = 0;
  bool on_border = false; ///< on the mesh's boundary (a vertex or an edge midpoint): the surface ends near it
  bool vertex = true;     ///< a mesh vertex (the sample spacing of the regularisation counts only these)
};

struct Tangent_sample
{
  std::size_t patch = 0;
  double u = 0, v = 0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero(); ///< the 3D centroid
  Eigen::Vector3d du = Eigen::Vector3d::Zero(), dv = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero(); ///< unit mesh normal at the centroid
  double weight = 0;                               ///< face area
  /// The squared conformal scale (|X_u|^2 + |X_v|^2) / 2: 3D length per flat length, squared.
  double scale2() const { return 0.5 * (du.squaredNorm() + dv.squaredNorm()); }
};

struct Fitting_samples
{
  std::vector<Position_sample> positions;
  std::vector<Tangent_sample> tangents;
  std::vector<Chart_point> folds; ///< centres of folded patches (fold_corrections.h)
  double bbox_diagonal = 0, area = 0;
  std::size_t faces = 0;
  std::size_t unframed_faces = 0;   ///< not expressible in one chart
  std::size_t flipped_faces = 0;    ///< chart triangle of negative orientation
  std::size_t degenerate_faces = 0; ///< zero area in 3D or in the chart
  std::size_t stretched_faces = 0;  ///< Jacobian unstretched (chart_distortion above largest_chart_distortion)
  double flipped_area = 0;          ///< 3D area of the flipped faces

  /// The mesh's area per vertex sample: the squared sample spacing, and the weight of a vertex of mean area.
  double mean_vertex_area() const
  {
    std::size_t vertices = 0;
    for(const Position_sample& p : positions)
      vertices += p.vertex ? 1 : 0;
    return area / double(std::max<std::size_t>(1, vertices));
  }
};

/// A conformal chart maps every face to a similar triangle: the Jacobian of a chart triangle
/// stretches both directions alike. At a zero of the form, where the flat chart closes around a
/// cone, a few chart triangles are slivers of faces that are not (fertility: 10 of 9000 faces
/// stretch by more than 4, the worst by 144; eight's worst by 233; kitten's none by more than 2).
/// The sliver's narrow direction gives a derivative target up to 160 times the typical one. A
/// fit that follows it lands far off the mesh, one that does not stays on it, and which of the
/// two a round of the fit ends on changed with the round-off of the BLAS (fertility at 0.2%:
/// 0 or 511 folded patches). Above this ratio the Jacobian keeps its rotation and its smaller
/// singular value, the one along the sliver (the design notes give the figures).
constexpr double largest_chart_distortion = 8;

/// sigma_1 / sigma_2 of a chart triangle's Jacobian J (3D per flat): 1 for a similar triangle.
inline double chart_distortion(const Eigen::Matrix<double, 3, 2>& J)
{
  const Eigen::Matrix2d g = J.transpose() * J; // the face's metric in the chart
  const double half_trace = 0.5 * g.trace(), det = g.determinant();
  const double root = std::sqrt(std::max(0.0, half_trace * half_trace - det));
  const double smallest = half_trace - root;
  return smallest > 0 ? std::sqrt((half_trace + root) / smallest) : HUGE_VAL;
}

/// J without its stretch: the rotation of its polar decomposition J = R S, scaled by the
/// smaller singular value.
inline Eigen::Matrix<double, 3, 2> unstretched_jacobian(const Eigen::Matrix<double, 3, 2>& J)
{
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> metric(J.transpose() * J);
  const double smallest = std::sqrt(std::max(0.0, metric.eigenvalues()[0]));
  return smallest * (J * metric.operatorInverseSqrt());
}

/// How many times to split the edges of a face whose longest edge is `longest` so that its pieces
/// are about as long as two typical edges of the mesh (`median_edge`): 1 (no inner samples)
/// unless the face is more than 6 typical edges long, and at most 12 (144 inner samples).
inline int large_face_subdivisions(double longest, double median_edge)
{
  if(!(median_edge > 0) || !(longest > 6 * median_edge))
    return 1;
  return int(std::min(12.0, std::floor(longest / (2 * median_edge))));
}

/// The boundary edges (as source and target vertex of the border halfedge) that cross a glued side
/// of their rectangle: a rectangle glued to itself, as the cylinder of an annulus, has an edge's
/// ends at its two far ends, and the midpoint of their chart points on the far side of the
/// surface (an annulus was fitted 40% of its diagonal off). Each maps to the edge's midpoint in
/// its face's frame, or to nothing where that lies beyond the rectangle or the face has no frame
/// (the sample is left out, as the pieces of large faces across a glued side are).
template <typename TriangleMesh>
std::map<std::pair<std::size_t, std::size_t>, std::optional<Chart_point>>
border_edges_across_glued_sides(const TriangleMesh& mesh, const Rectangle_complex& complex,
                                const std::vector<Chart_point>& chart,
                                const std::vector<std::array<std::size_t, 3>>& face_vertices,
                                const std::vector<Face_frame>& frames)
{
  std::map<std::pair<std::size_t, std::size_t>, std::optional<Chart_point>> result;
  std::size_t f = 0;
  for(auto fd : faces(mesh))
  {
    const Face_frame& fr = frames[f];
    auto h = halfedge(fd, mesh);
    for(std::size_t k = 0; k < 3; ++k, h = next(h, mesh))
    {
      if(!CGAL::is_border(opposite(h, mesh), mesh))
        continue;
      const std::size_t a = face_vertices[f][k], b = face_vertices[f][(k + 1) % 3];
      if(!fr.valid)
      {
        result[{b, a}] = std::nullopt; // no chart holds the face: nor its edge
        continue;
      }
      const double w = double(complex.width(fr.patch)) * complex.unit(), ht = double(complex.height(fr.patch)) * complex.unit();
      const double slack = 1e-9 * (w + ht);
      auto moved = [&](const Chart_point& c, const std::array<double, 2>& in_frame) {
        return c.patch != fr.patch || std::abs(c.u - in_frame[0]) > slack || std::abs(c.v - in_frame[1]) > slack;
      };
      if(!moved(chart[a], fr.corners[k]) && !moved(chart[b], fr.corners[(k + 1) % 3]))
        continue;
      Chart_point mid;
      mid.patch = fr.patch;
      mid.u = 0.5 * (fr.corners[k][0] + fr.corners[(k + 1) % 3][0]);
      mid.v = 0.5 * (fr.corners[k][1] + fr.corners[(k + 1) % 3][1]);
      const bool inside = mid.u >= 0 && mid.u <= w && mid.v >= 0 && mid.v <= ht;
      // The border halfedge runs against the face's: from corner k + 1 to corner k.
      result[{b, a}] = inside ? std::optional<Chart_point>(mid) : std::nullopt;
    }
    ++f;
  }
  return result;
}

/// Reads the samples; `chart[i]` is the chart point of the vertex of index i (by `vim`).
template <typename TriangleMesh, typename VertexPointMap, typename VertexIndexMap>
Fitting_samples make_fitting_samples(const TriangleMesh& mesh, const VertexPointMap& vpm, const VertexIndexMap& vim,
                                     const Rectangle_complex& complex, const std::vector<Chart_point>& chart,
                                     double centroid_weight = 0)
{
  Fitting_samples s;
  // The width and height of a rectangle in chart units: chart points are clamped into it.
  auto flat_size = [&complex](std::size_t r) {
    return std::make_pair(double(complex.width(r)) * complex.unit(), double(complex.height(r)) * complex.unit());
  };
  const std::size_t nv = num_vertices(mesh);
  std::vector<Eigen::Vector3d> points(nv);
  std::vector<char> border(nv, 0);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(HUGE_VAL), hi = -lo;
  for(auto v : vertices(mesh))
  {
    const auto& p = get(vpm, v);
    const Eigen::Vector3d q(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    points[get(vim, v)] = q;
    border[get(vim, v)] = CGAL::is_border(v, mesh) ? 1 : 0;
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  if(nv > 0)
    s.bbox_diagonal = (hi - lo).norm();

  std::vector<std::array<std::size_t, 3>> face_vertices;
  for(auto f : faces(mesh))
  {
    const auto h = halfedge(f, mesh);
    face_vertices.push_back({{std::size_t(get(vim, source(h, mesh))), std::size_t(get(vim, target(h, mesh))),
                              std::size_t(get(vim, target(next(h, mesh), mesh)))}});
  }
  s.faces = face_vertices.size();
  std::vector<std::array<Chart_point, 3>> corner_charts(face_vertices.size());
  for(std::size_t f = 0; f < face_vertices.size(); ++f)
    for(int k = 0; k < 3; ++k)
      corner_charts[f][std::size_t(k)] = chart[face_vertices[f][std::size_t(k)]];
  const std::vector<Face_frame> frames = face_chart_frames(complex, corner_charts);
  const std::vector<Eigen::Vector3d> vertex_normals = angle_weighted_vertex_normals(points, face_vertices);

  std::vector<double> longest_edge(face_vertices.size()), edge_lengths;
  for(std::size_t f = 0; f < face_vertices.size(); ++f)
    for(int k = 0; k < 3; ++k)
    {
      const double l = (points[face_vertices[f][std::size_t((k + 1) % 3)]] - points[face_vertices[f][std::size_t(k)]]).norm();
      longest_edge[f] = std::max(longest_edge[f], l);
      edge_lengths.push_back(l);
    }
  double median_edge = 0;
  if(!edge_lengths.empty())
  {
    std::nth_element(edge_lengths.begin(), edge_lengths.begin() + std::ptrdiff_t(edge_lengths.size() / 2), edge_lengths.end());
    median_edge = edge_lengths[edge_lengths.size() / 2];
  }
  std::vector<Position_sample> inner_samples;

  std::vector<double> vertex_area(nv, 0);
  for(std::size_t f = 0; f < face_vertices.size(); ++f)
  {
    const Eigen::Vector3d a = points[face_vertices[f][0]], b = points[face_vertices[f][1]],
                          c = points[face_vertices[f][2]];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double area = 0.5 * n.norm();
    s.area += area;
    for(std::size_t v : face_vertices[f])
      vertex_area[v] += area / 3;
    if(!frames[f].valid)
    {
      ++s.unframed_faces;
      continue;
    }
    const Face_frame& fr = frames[f];
    const Eigen::Vector2d z1(fr.corners[1][0] - fr.corners[0][0], fr.corners[1][1] - fr.corners[0][1]);
    const Eigen::Vector2d z2(fr.corners[2][0] - fr.corners[0][0], fr.corners[2][1] - fr.corners[0][1]);
    const double det = z1[0] * z2[1] - z1[1] * z2[0];
    const double scale = z1.squaredNorm() + z2.squaredNorm();
    if(!(area > 0) || !(std::abs(det) > 1e-12 * scale))
    {
      ++s.degenerate_faces;
      continue;
    }
    if(det < 0)
    {
      ++s.flipped_faces;
      s.flipped_area += area;
      continue;
    }
    // J [z1 z2] = [b - a, c - a]  =>  J = [b - a, c - a] [z1 z2]^-1.
    Eigen::Matrix<double, 3, 2> E;
    E.col(0) = b - a;
    E.col(1) = c - a;
    Eigen::Matrix2d Z;
    Z.col(0) = z1;
    Z.col(1) = z2;
    Eigen::Matrix<double, 3, 2> J = E * Z.inverse();
    if(chart_distortion(J) > largest_chart_distortion)
    {
      J = unstretched_jacobian(J);
      ++s.stretched_faces;
    }
    Tangent_sample t;
    t.patch = fr.patch;
    t.u = (fr.corners[0][0] + fr.corners[1][0] + fr.corners[2][0]) / 3;
    t.v = (fr.corners[0][1] + fr.corners[1][1] + fr.corners[2][1]) / 3;
    t.point = (a + b + c) / 3;
    const auto& fv = face_vertices[f];
    const Eigen::Vector3d face_normal = n.normalized();
    if(!interpolated_normal(vertex_normals[fv[0]], vertex_normals[fv[1]], vertex_normals[fv[2]], 1, 1, 1, t.normal))
      t.normal = face_normal;
    // The derivative targets turned by the least rotation from the face's plane to the tangent
    // plane of the normal field, so that matching them matches the normals that are measured.
    const Eigen::Matrix3d turn = Eigen::Quaterniond::FromTwoVectors(face_normal, t.normal).toRotationMatrix();
    t.du = turn * J.col(0);
    t.dv = turn * J.col(1);
    t.weight = area;
    s.tangents.push_back(t);

    // The centroids of the k^2 triangles of the face split k times along its edges, those in the
    // frame's rectangle (a piece across a glued side is left out), sharing the face's area.
    const int k = large_face_subdivisions(longest_edge[f], median_edge);
    const auto [w, h] = flat_size(fr.patch);
    for(int i = 0; k > 1 && i < k; ++i)
      for(int j = 0; i + j < k; ++j)
        for(int up = 0; up < 2 && i + j + up < k; ++up)
        {
          // Barycentric coordinates (in steps of 1/k) of an upward (up = 0) or downward piece.
          const double bb = (up == 0 ? i + 1. / 3 : i + 2. / 3) / k, bc = (up == 0 ? j + 1. / 3 : j + 2. / 3) / k;
          const double ba = 1 - bb - bc;
          Position_sample p;
          p.patch = fr.patch;
          p.u = ba * fr.corners[0][0] + bb * fr.corners[1][0] + bc * fr.corners[2][0];
          p.v = ba * fr.corners[0][1] + bb * fr.corners[1][1] + bc * fr.corners[2][1];
          if(!(p.u >= 0 && p.u <= w && p.v >= 0 && p.v <= h))
            continue;
          p.point = ba * a + bb * b + bc * c;
          p.weight = area / double(k * k);
          p.vertex = false;
          inner_samples.push_back(p);
        }
  }

  s.positions.reserve(nv);
  // A border vertex has faces on one side only, so a regular one weighs about half a vertex of
  // mean area, and the tip of an ear or sliver on a ragged rim much less: there the thin plate
  // held the surface's edge instead (face_scan at 0.2%: 0.70% from its mesh, worst cell 0.74;
  // with this floor 0.51%, 0.29 and a third fewer control points).
  const double border_weight = 0.5 * s.area / double(std::max<std::size_t>(1, nv));
  for(std::size_t v = 0; v < nv; ++v)
  {
    const Chart_point& c = chart[v];
    if(c.patch >= complex.number_of_rectangles() || !std::isfinite(c.u) || !std::isfinite(c.v))
      continue;
    const auto [w, h] = flat_size(c.patch);
    Position_sample p;
    p.patch = c.patch;
    p.u = std::min(std::max(c.u, 0.0), w);
    p.v = std::min(std::max(c.v, 0.0), h);
    p.point = points[v];
    p.on_border = border[v] != 0;
    p.weight = p.on_border ? std::max(vertex_area[v], border_weight) : vertex_area[v];
    s.positions.push_back(p);
  }

  s.positions.insert(s.positions.end(), inner_samples.begin(), inner_samples.end());

  // The midpoint of every boundary edge whose ends lie in one rectangle, at the midpoint of their
  // chart points: the measurement asks the surface to be near the boundary polygon, not only near
  // its corners, and where the conformal map squeezes the boundary nothing else pulls the
  // surface's edge out to it.
  const std::map<std::pair<std::size_t, std::size_t>, std::optional<Chart_point>> across =
      border_edges_across_glued_sides(mesh, complex, chart, face_vertices, frames);
  for(auto h : halfedges(mesh))
  {
    if(!CGAL::is_border(h, mesh))
      continue;
    const std::size_t a = std::size_t(get(vim, source(h, mesh))), b = std::size_t(get(vim, target(h, mesh)));
    const Chart_point& ca = chart[a];
    const Chart_point& cb = chart[b];
    if(ca.patch != cb.patch || ca.patch >= complex.number_of_rectangles() || !std::isfinite(ca.u + ca.v + cb.u + cb.v))
      continue;
    Chart_point mid;
    mid.patch = ca.patch;
    mid.u = 0.5 * (ca.u + cb.u);
    mid.v = 0.5 * (ca.v + cb.v);
    const auto crossing = across.find({a, b});
    if(crossing != across.end())
    {
      if(!crossing->second)
        continue;
      mid = *crossing->second;
    }
    const auto [w, h2] = flat_size(mid.patch);
    Position_sample p;
    p.patch = mid.patch;
    p.u = std::min(std::max(mid.u, 0.0), w);
    p.v = std::min(std::max(mid.v, 0.0), h2);
    p.point = 0.5 * (points[a] + points[b]);
    p.weight = 0.25 * (vertex_area[a] + vertex_area[b]);
    p.on_border = true;
    p.vertex = false;
    s.positions.push_back(p);
  }

  // Face centroids (when asked): the measurement asks the surface to be near the faces, not only
  // near their corners; on a coarse mesh a fit through the vertices alone bows away from the faces.
  for(std::size_t i = 0; centroid_weight > 0 && i < s.tangents.size(); ++i)
  {
    const Tangent_sample& t = s.tangents[i];
    Position_sample p;
    p.patch = t.patch;
    p.u = t.u;
    p.v = t.v;
    p.point = t.point;
    p.weight = centroid_weight * t.weight;
    p.vertex = false;
    s.positions.push_back(p);
  }
  return s;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_FITTING_SAMPLES_H
