// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// How far the faces of a mesh scatter around a smooth normal field: the floor under the normal
// error of any smooth surface fitted to it. The normal tolerance is a mean of |n_mesh - n_S| per
// cell (DESIGN section 1), a mean of absolute values, so facet scatter does not average out: a
// cell on faces that deviate by 0.15 from every smooth field cannot meet a tolerance of 0.1,
// however fine the T-mesh. The report gives this figure so that a missed normal tolerance on a
// coarse or noisy mesh is told apart from a failure of the fit.

#ifndef CGAL_T_SPLINE_FITTING_FACET_NORMAL_NOISE_H
#define CGAL_T_SPLINE_FITTING_FACET_NORMAL_NOISE_H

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

/// The deviation |n_f - m_f| of every face's unit normal n_f from m_f, the normalized mean of the
/// normals of its corners (each the area-weighted mean of the normals of the faces around it):
/// its mean, 90th percentile and maximum over the faces. Degenerate faces are left out.
struct Facet_normal_noise
{
  double mean = 0;
  double percentile_90 = 0;
  double max = 0;
  std::size_t faces = 0; ///< faces behind the figures
};

/// Computes the facet normal noise of `mesh` (see Facet_normal_noise).
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
/// \param np optional `vertex_point_map` and `vertex_index_map`
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Facet_normal_noise facet_normal_noise(const TriangleMesh& mesh, const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, mesh));
  const auto vim = CGAL::get_initialized_vertex_index_map(mesh, np);
  std::vector<Eigen::Vector3d> vertex_normal(num_vertices(mesh), Eigen::Vector3d::Zero());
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
      c[std::size_t(k++)] = get(vim, v);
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
  Facet_normal_noise noise;
  noise.faces = deviation.size();
  if(deviation.empty())
    return noise;
  double sum = 0;
  for(double d : deviation)
    sum += d;
  noise.mean = sum / double(deviation.size());
  const std::size_t k90 = std::min(deviation.size() - 1, std::size_t(0.9 * double(deviation.size())));
  std::nth_element(deviation.begin(), deviation.begin() + std::ptrdiff_t(k90), deviation.end());
  noise.percentile_90 = deviation[k90];
  noise.max = *std::max_element(deviation.begin(), deviation.end());
  return noise;
}

} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_FACET_NORMAL_NOISE_H
