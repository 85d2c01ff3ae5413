// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// How far a mesh's facets are from any smooth surface: the floors under the errors of every
// smooth fit, so that a missed tolerance on a coarse or noisy mesh is told apart from a failure
// of the fit.
// - Normals: how far the facets turn from the normal field of the mesh (its vertex normals,
//   interpolated). The normal tolerance is measured against that field, not against the facets
//   (measure_fitting_error()), so these figures say how faceted the mesh is, not what a fit can
//   reach; a face far from it (normal_max near 2) is folded back against its neighbours.
// - Positions: the measurement includes edge midpoints. An edge (a, b) of a smooth surface
//   sampled at a and b bows away from its chord by the sagitta |(n_b - n_a) . (b - a)| / 8 (the
//   arc of normal curvature k over a chord of length l has sagitta k l^2 / 8, and
//   (n_b - n_a) . (b - a) = k l^2 to first order); a smooth surface can at best split that, so
//   half the largest sagitta is about the smallest two-sided distance any smooth fit reaches.
// - Spikes: a vertex that stands out of the plane of its neighbours, steeply, while the
//   neighbours themselves lie nearly in that plane (a scanning or modelling defect: the tip of a
//   thin pyramid). A smooth surface within the position tolerance of its tip has to bend as
//   steeply as the spike, while the vertex normals around it say that the surface is flat there,
//   so the two tolerances cannot both hold near a spike higher than the position tolerance.
//   Cube corners and creases are not spikes: there the neighbours bend with the vertex.
// - Boundary kinks: a border vertex where the border turns back, by 90 degrees or more, over an
//   edge shorter than half the median edge (the ragged rim of a scan). The surface's edge is a
//   smooth curve through the border; it follows such a hook only with cells smaller than the
//   faces, which the refinement does not make, so the position tolerance can fail there. A
//   square's corners are no kinks: their edges are as long as the others.

#ifndef CGAL_T_SPLINE_FITTING_MESH_FACETING_H
#define CGAL_T_SPLINE_FITTING_MESH_FACETING_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {

/// Normals: the deviation |n_f - m_f| of every face's unit normal n_f from m_f, the normalized mean
/// of the normals of its corners (each the area-weighted mean of the normals of the faces around
/// it): its mean, 90th percentile and maximum over the faces (degenerate faces left out).
/// Positions: the sagitta |(n_b - n_a) . (b - a)| / 8 of every edge, with the corner normals n,
/// relative to the bounding-box diagonal: its 99th percentile and maximum. Spikes: see Spike.
/// Boundary kinks: see Boundary_kink.
struct Mesh_faceting
{
  double normal_mean = 0;
  double normal_percentile_90 = 0;
  double normal_max = 0;
  double sagitta_percentile_99 = 0; ///< relative to the bounding-box diagonal
  double sagitta_max = 0;           ///< relative to the bounding-box diagonal
  std::size_t faces = 0;            ///< faces behind the normal figures

  /// A vertex whose height h over the least-squares plane of its neighbours is at least
  /// `spike_slope` times their mean distance r from their centroid, while they lie within
  /// `spike_ring_flatness` h (root mean square) of that plane. Border vertices and vertices with
  /// fewer than 4 neighbours are left out.
  struct Spike
  {
    std::array<double, 3> point{{0, 0, 0}};
    double height = 0; ///< h relative to the bounding-box diagonal
    double slope = 0;  ///< h / r
  };
  static constexpr double spike_slope = 0.4;
  static constexpr double spike_ring_flatness = 0.2;
  std::size_t spikes = 0;
  std::vector<Spike> highest_spikes; ///< the highest ones (at most 10), highest first

  /// A border vertex where the border turns by at least `kink_turn` radians, with one of its two
  /// border edges shorter than `kink_edge_share` times the median edge length of the mesh.
  struct Boundary_kink
  {
    std::array<double, 3> point{{0, 0, 0}};
    double turn = 0;   ///< radians, pi when the border doubles back
    double length = 0; ///< the longer of its two border edges, relative to the bounding-box diagonal
    double turn_degrees() const { return turn * 180 / 3.14159265358979323846; }
  };
  static constexpr double kink_turn = 1.5707963267948966;
  static constexpr double kink_edge_share = 0.5;
  std::size_t boundary_kinks = 0;
  std::vector<Boundary_kink> sharpest_boundary_kinks; ///< the sharpest ones (at most 10), sharpest first
};

namespace internal {

// Sorts `items` by `key`, largest first, and keeps the first ten (the report's lists).
template <typename Item, typename Key>
void keep_ten_largest(std::vector<Item>& items, const Key& key)
{
  std::sort(items.begin(), items.end(), [&key](const Item& a, const Item& b) { return key(a) > key(b); });
  if(items.size() > 10)
    items.resize(10);
}

// The largest value of `values` (0 if empty), and its `share` percentile in `percentile`.
inline double largest_and_percentile(std::vector<double>& values, double share, double& percentile)
{
  percentile = 0;
  if(values.empty())
    return 0;
  const std::size_t k = std::min(values.size() - 1, std::size_t(share * double(values.size())));
  std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(k), values.end());
  percentile = values[k];
  return *std::max_element(values.begin(), values.end());
}

/// Vertex v as a spike (Mesh_faceting::Spike), if it is one (never on the border); `foot`, if
/// given, receives the point of the neighbours' plane below it.
template <typename TriangleMesh, typename VertexPointMap>
std::optional<Mesh_faceting::Spike> spike_at(typename boost::graph_traits<TriangleMesh>::vertex_descriptor v,
                                             const TriangleMesh& mesh, const VertexPointMap& vpm, double diagonal,
                                             Eigen::Vector3d* foot = nullptr)
{
  auto to_eigen = [&](const auto& q) {
    return Eigen::Vector3d(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
  };
  if(halfedge(v, mesh) == boost::graph_traits<TriangleMesh>::null_halfedge() || CGAL::is_border(v, mesh))
    return std::nullopt;
  std::vector<Eigen::Vector3d> ring;
  for(auto h : halfedges_around_target(halfedge(v, mesh), mesh))
    ring.push_back(to_eigen(get(vpm, source(h, mesh))));
  if(ring.size() < 4) // three neighbours always lie in a plane: a cube's corner would count
    return std::nullopt;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for(const auto& q : ring)
    centroid += q / double(ring.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  double radius = 0;
  for(const auto& q : ring)
  {
    covariance += (q - centroid) * (q - centroid).transpose();
    radius += (q - centroid).norm() / double(ring.size());
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  const Eigen::Vector3d normal = eigen.eigenvectors().col(0); // of the smallest eigenvalue
  const Eigen::Vector3d p = to_eigen(get(vpm, v));
  const double offset = (p - centroid).dot(normal), height = std::abs(offset);
  const double flatness = std::sqrt(std::max(0., eigen.eigenvalues()[0]) / double(ring.size())); // RMS off the plane
  if(!(radius > 0) || height < Mesh_faceting::spike_slope * radius ||
     flatness > Mesh_faceting::spike_ring_flatness * height)
    return std::nullopt;
  if(foot)
    *foot = p - offset * normal;
  Mesh_faceting::Spike spike;
  spike.point = {{p[0], p[1], p[2]}};
  spike.height = height / diagonal;
  spike.slope = height / radius;
  return spike;
}

} // namespace internal

/// Computes the faceting figures of `mesh` (see Mesh_faceting).
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
/// \param np optional `vertex_point_map` and `vertex_index_map`
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Mesh_faceting mesh_faceting(const TriangleMesh& mesh, const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, mesh));
  const auto vim = CGAL::get_initialized_vertex_index_map(mesh, np);
  std::vector<Eigen::Vector3d> vertex_normal(num_vertices(mesh), Eigen::Vector3d::Zero()), point(num_vertices(mesh));
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(HUGE_VAL), hi = -lo;
  std::vector<Eigen::Vector3d> face_normal; // area-weighted (twice the area)
  std::vector<std::array<std::size_t, 3>> corners;
  for(auto f : faces(mesh))
  {
    std::array<std::size_t, 3> c{};
    std::array<Eigen::Vector3d, 3> p;
    int k = 0;
    for(auto v : vertices_around_face(halfedge(f, mesh), mesh))
    {
      if(k == 3)
        break;
      const auto q = get(vpm, v);
      p[std::size_t(k)] = Eigen::Vector3d(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
      c[std::size_t(k)] = get(vim, v);
      point[c[std::size_t(k)]] = p[std::size_t(k)];
      lo = lo.cwiseMin(p[std::size_t(k)]);
      hi = hi.cwiseMax(p[std::size_t(k)]);
      ++k;
    }
    if(k != 3)
      continue;
    const Eigen::Vector3d n = (p[1] - p[0]).cross(p[2] - p[0]);
    face_normal.push_back(n);
    corners.push_back(c);
    for(std::size_t i : c)
      vertex_normal[i] += n;
  }
  std::vector<double> deviation;
  deviation.reserve(face_normal.size());
  for(std::size_t f = 0; f < face_normal.size(); ++f)
  {
    const double length = face_normal[f].norm();
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    for(std::size_t i : corners[f])
      if(vertex_normal[i].norm() > 0)
        m += vertex_normal[i].normalized();
    if(!(length > 0) || !(m.norm() > 0))
      continue;
    deviation.push_back((face_normal[f] / length - m.normalized()).norm());
  }
  Mesh_faceting result;
  result.faces = deviation.size();
  double p90 = 0;
  result.normal_max = internal::largest_and_percentile(deviation, 0.9, p90);
  result.normal_percentile_90 = p90;
  for(double d : deviation)
    result.normal_mean += d / double(deviation.size());

  const double diagonal = (hi - lo).norm();
  std::vector<double> sagitta, lengths;
  for(auto e : edges(mesh))
  {
    const std::size_t a = get(vim, source(halfedge(e, mesh), mesh)), b = get(vim, target(halfedge(e, mesh), mesh));
    lengths.push_back((point[b] - point[a]).norm());
    if(vertex_normal[a].norm() > 0 && vertex_normal[b].norm() > 0 && diagonal > 0)
      sagitta.push_back(std::abs((vertex_normal[b].normalized() - vertex_normal[a].normalized()).dot(point[b] - point[a])) /
                        (8 * diagonal));
  }
  double p99 = 0;
  result.sagitta_max = internal::largest_and_percentile(sagitta, 0.99, p99);
  result.sagitta_percentile_99 = p99;

  double median_length = 0;
  internal::largest_and_percentile(lengths, 0.5, median_length);
  for(auto h : halfedges(mesh))
  {
    if(!is_border(h, mesh) || !(diagonal > 0))
      continue;
    // Along the hole: a -> v on h, v -> b on the next border halfedge.
    const Eigen::Vector3d& a = point[get(vim, source(h, mesh))];
    const Eigen::Vector3d& v = point[get(vim, target(h, mesh))];
    const Eigen::Vector3d& b = point[get(vim, target(next(h, mesh), mesh))];
    const double in = (v - a).norm(), out = (b - v).norm();
    if(!(in > 0) || !(out > 0) || (std::min)(in, out) >= Mesh_faceting::kink_edge_share * median_length)
      continue;
    const double turn = std::acos(std::clamp((v - a).dot(b - v) / (in * out), -1.0, 1.0));
    if(turn < Mesh_faceting::kink_turn)
      continue;
    ++result.boundary_kinks;
    result.sharpest_boundary_kinks.push_back(
        Mesh_faceting::Boundary_kink{{{v[0], v[1], v[2]}}, turn, (std::max)(in, out) / diagonal});
  }
  internal::keep_ten_largest(result.sharpest_boundary_kinks, [](const Mesh_faceting::Boundary_kink& k) { return k.turn; });

  for(auto v : vertices(mesh))
    if(auto spike = diagonal > 0 ? internal::spike_at(v, mesh, vpm, diagonal) : std::nullopt)
    {
      ++result.spikes;
      result.highest_spikes.push_back(*spike);
    }
  internal::keep_ten_largest(result.highest_spikes, [](const Mesh_faceting::Spike& s) { return s.height; });
  return result;
}

} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_MESH_FACETING_H
