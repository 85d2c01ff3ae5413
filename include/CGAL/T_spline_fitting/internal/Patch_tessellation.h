// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A k x k grid of points on every face of a Bezier_patch_complex (sides included), each knowing
// its (patch, u, v). The grid points are the surface-to-mesh samples of the error measurement,
// and triangles over them seed its foot points (Surface_foot_point_locator.h).

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_PATCH_TESSELLATION_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_PATCH_TESSELLATION_H

#include <CGAL/T_spline_fitting/IO/Bezier_patch_complex.h>
#include <CGAL/T_spline_fitting/internal/Bezier_patch_jet.h>
#include <CGAL/T_spline_fitting/internal/for_each_index.h>

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

/// A point of a face of the complex.
struct Patch_parameter
{
  std::size_t patch = 0;
  double u = 0., v = 0.;
};

class Patch_tessellation
{
public:
  Patch_tessellation() = default;

  /// Evaluates a k x k grid (k >= 2) with u_i = i / (k - 1) on every face of `complex`.
  template <typename ConcurrencyTag>
  void build(const IO::Bezier_patch_complex& complex, std::size_t k, ConcurrencyTag)
  {
    k_ = k;
    points_.resize(complex.faces.size() * k * k);
    normals_.resize(points_.size());
    has_normal_.resize(points_.size());
    for_each_index<ConcurrencyTag>(complex.faces.size(), [&](std::size_t f) {
      for(std::size_t j = 0; j < k; ++j)
        for(std::size_t i = 0; i < k; ++i)
        {
          const std::size_t p = point_index(f, i, j);
          const Bezier_patch_jet jet = evaluate_Bezier_patch(complex.faces[f].control_points, grid(i), grid(j));
          points_[p] = jet.point;
          Eigen::Vector3d n = Eigen::Vector3d::Zero();
          has_normal_[p] = Bezier_unit_normal(jet, n);
          normals_[p] = n;
        }
    });
  }

  std::size_t points_per_side() const { return k_; }
  std::size_t number_of_patches() const { return k_ == 0 ? 0 : points_.size() / (k_ * k_); }
  std::size_t number_of_points() const { return points_.size(); }

  const Eigen::Vector3d& point(std::size_t p) const { return points_[p]; }
  /// The unit normal of the surface at a grid point; false where the patch is degenerate.
  bool normal(std::size_t p, Eigen::Vector3d& n) const
  {
    n = normals_[p];
    return has_normal_[p] != 0;
  }

  Patch_parameter parameter(std::size_t p) const
  {
    const std::size_t kk = k_ * k_, r = p % kk;
    return Patch_parameter{p / kk, grid(r % k_), grid(r / k_)};
  }

  /// The grid point (i, j) of patch f.
  std::size_t point_index(std::size_t f, std::size_t i, std::size_t j) const { return (f * k_ + j) * k_ + i; }

private:
  double grid(std::size_t i) const { return i + 1 == k_ ? 1. : double(i) / double(k_ - 1); }

  std::size_t k_ = 0;
  std::vector<Eigen::Vector3d> points_, normals_;
  std::vector<char> has_normal_;
};

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_PATCH_TESSELLATION_H
