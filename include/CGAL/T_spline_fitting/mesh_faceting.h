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

#ifndef CGAL_T_SPLINE_FITTING_MESH_FACETING_H
#define CGAL_T_SPLINE_FITTING_MESH_FACETING_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {

/// Normals: the deviation |n_f - m_f| of every face's unit normal n_f from m_f, the normalized mean
/// of the normals of its corners (each the area-weighted mean of the normals of the faces around
/// it): its mean, 90th percentile and maximum over the faces (degenerate faces left out).
/// Positions: the sagitta |(n_b - n_a) . (b - a)| / 8 of every edge, with the corner normals n,
/// relative to the bounding-box diagonal: its 99th percentile and maximum.
struct Mesh_faceting
{
  double normal_mean = 0;
  double normal_percentile_90 = 0;
  double normal_max = 0;
  double sagitta_percentile_99 = 0; ///< relative to the bounding-box diagonal
  double sagitta_max = 0;           ///< relative to the bounding-box diagonal
  std::size_t faces = 0;            ///< faces behind the normal figures
};

namespace internal {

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
  std::vector<double> sagitta;
  for(auto e : edges(mesh))
  {
    const std::size_t a = get(vim, source(halfedge(e, mesh), mesh)), b = get(vim, target(halfedge(e, mesh), mesh));
    if(vertex_normal[a].norm() > 0 && vertex_normal[b].norm() > 0 && diagonal > 0)
      sagitta.push_back(std::abs((vertex_normal[b].normalized() - vertex_normal[a].normalized()).dot(point[b] - point[a])) /
                        (8 * diagonal));
  }
  double p99 = 0;
  result.sagitta_max = internal::largest_and_percentile(sagitta, 0.99, p99);
  result.sagitta_percentile_99 = p99;
  return result;
}

} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_MESH_FACETING_H
