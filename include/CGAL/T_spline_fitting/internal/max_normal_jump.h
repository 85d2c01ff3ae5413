// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The largest angle between the unit normals of the two faces along their shared edges, sampled
// along every inner edge of a Bezier_patch_complex. Away from extraordinary points the surface is
// C2 and this is round-off; at the clamped rings around extraordinary points it is how far the
// surface is from G1 (DESIGN section 6).

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_MAX_NORMAL_JUMP_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_MAX_NORMAL_JUMP_H

#include <CGAL/T_spline_fitting/IO/Bezier_patch_complex.h>
#include <CGAL/T_spline_fitting/internal/Bezier_patch_jet.h>
#include <CGAL/T_spline_fitting/internal/Patch_adjacency.h>
#include <CGAL/T_spline_fitting/internal/for_each_index.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

struct Normal_jump
{
  double angle = 0.; ///< radians
  std::size_t edge = 0;
  double edge_parameter = 0.; ///< 0 at the edge's source
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

/// Samples every edge used by two faces at `samples` (>= 2) evenly spaced parameters, ends
/// included; samples where either normal is degenerate are skipped.
template <typename ConcurrencyTag>
Normal_jump max_normal_jump(const IO::Bezier_patch_complex& c, const Patch_adjacency& adjacency, std::size_t samples)
{
  std::vector<Normal_jump> per_edge(adjacency.number_of_edges());
  for_each_index<ConcurrencyTag>(per_edge.size(), [&](std::size_t e) {
    const std::vector<Patch_incidence>& uses = adjacency.edge_uses(e);
    per_edge[e].edge = e;
    if(uses.size() != 2)
      return;
    for(std::size_t i = 0; i < samples; ++i)
    {
      const double tau = i + 1 == samples ? 1. : double(i) / double(samples - 1);
      Eigen::Vector3d n[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
      bool regular = true;
      Bezier_patch_jet jet;
      for(int k = 0; k < 2; ++k)
      {
        const Patch_parameter q = adjacency.at_edge_parameter(uses[k], tau);
        jet = evaluate_Bezier_patch(c.faces[q.patch].control_points, q.u, q.v);
        regular = Bezier_unit_normal(jet, n[k]) && regular;
      }
      if(!regular)
        continue;
      const double angle = std::atan2(n[0].cross(n[1]).norm(), n[0].dot(n[1]));
      if(angle > per_edge[e].angle)
      {
        per_edge[e].angle = angle;
        per_edge[e].edge_parameter = tau;
        per_edge[e].point = jet.point;
      }
    }
  });
  Normal_jump worst;
  for(const Normal_jump& j : per_edge)
    if(j.angle > worst.angle)
      worst = j;
  return worst;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_MAX_NORMAL_JUMP_H
