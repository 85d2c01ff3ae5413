// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The closest point of a Bezier_patch_complex to any point p (notes/algorithms.md 8.5): the
// nearest triangle of a tessellation (AABB tree) gives the patch and a seed (u, v); Newton runs on
// that patch; when it stops on a side, it continues in the patches across that edge or around
// that vertex, and the closest result wins. The answer is never farther than the seed, and it is a
// function of p alone (no hint from earlier queries), so queries can run in any order or thread.
// The tessellation is the caller's: the surface-to-mesh samples are its points.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_SURFACE_FOOT_POINT_LOCATOR_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_SURFACE_FOOT_POINT_LOCATOR_H

#include <CGAL/T_spline_fitting/IO/Bezier_patch_complex.h>
#include <CGAL/T_spline_fitting/internal/Bezier_patch_foot_point.h>
#include <CGAL/T_spline_fitting/internal/Patch_adjacency.h>
#include <CGAL/T_spline_fitting/internal/Patch_tessellation.h>

#include <CGAL/AABB_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <boost/iterator/counting_iterator.hpp>
#include <boost/property_map/property_map.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

/// The closest point found on the surface.
struct Surface_foot_point
{
  Patch_parameter where;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double distance = 0.;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero(); ///< unit du x dv at the foot point
  bool has_normal = false;
};

typedef CGAL::Exact_predicates_inexact_constructions_kernel Tessellation_kernel;

// The seeding triangles: a coarser triangulation of the tessellation's grid points (see
// seeding_grid()). Property maps build a triangle (and its reference point) from its index.
typedef std::vector<std::array<std::size_t, 3>> Seeding_triangles;

struct Tessellation_triangle_map
{
  typedef std::size_t key_type;
  typedef Tessellation_kernel::Triangle_3 value_type;
  typedef value_type reference;
  typedef boost::readable_property_map_tag category;
  const Patch_tessellation* tessellation = nullptr;
  const Seeding_triangles* triangles = nullptr;

  friend value_type get(const Tessellation_triangle_map& m, std::size_t t)
  {
    const std::array<std::size_t, 3>& c = (*m.triangles)[t];
    auto point = [&](std::size_t i) {
      const Eigen::Vector3d& q = m.tessellation->point(c[i]);
      return Tessellation_kernel::Point_3(q[0], q[1], q[2]);
    };
    return value_type(point(0), point(1), point(2));
  }
};

struct Tessellation_corner_map
{
  typedef std::size_t key_type;
  typedef Tessellation_kernel::Point_3 value_type;
  typedef value_type reference;
  typedef boost::readable_property_map_tag category;
  const Patch_tessellation* tessellation = nullptr;
  const Seeding_triangles* triangles = nullptr;

  friend value_type get(const Tessellation_corner_map& m, std::size_t t)
  {
    const Eigen::Vector3d& q = m.tessellation->point((*m.triangles)[t][0]);
    return value_type(q[0], q[1], q[2]);
  }
};

/// The grid lines of a tessellation with k points per side that the seeding triangles use: every
/// other one and the last (0, 2, 4, 7 for k = 8: 9 seeding cells per patch instead of 49).
inline std::vector<std::size_t> seeding_grid(std::size_t k)
{
  std::vector<std::size_t> lines;
  for(std::size_t i = 0; i + 1 < k; i += 2)
    lines.push_back(i);
  if(lines.size() > 1 && lines.back() + 2 > k - 1)
    lines.pop_back();
  lines.push_back(k - 1);
  return lines;
}

class Surface_foot_point_locator
{
  typedef CGAL::AABB_primitive<std::size_t, Tessellation_triangle_map, Tessellation_corner_map, CGAL::Tag_true,
                               CGAL::Tag_false>
      Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<Tessellation_kernel, Primitive>> Tree;

public:
  /// Patches visited by one query at most (the seed's and its continuations).
  static constexpr std::size_t max_visited_patches = 16;

  /// Builds the trees over `tessellation`, a tessellation of `complex`; both must outlive the locator.
  Surface_foot_point_locator(const IO::Bezier_patch_complex& complex, const Patch_tessellation& tessellation)
    : complex_(complex), tessellation_(tessellation), adjacency_(complex)
  {
    // The nearest seeding triangle is only a start for Newton, which then moves to the closest
    // point of the patch and across its sides: triangles over every other grid line are as good a
    // start as the full grid (the same distances on rocker_arm, camel_head and fertility to 1e-12),
    // and a fifth as many to build a tree of (the full grid's took half of a measurement).
    const std::vector<std::size_t> lines = seeding_grid(tessellation_.points_per_side());
    for(std::size_t f = 0; f < tessellation_.number_of_patches(); ++f)
      for(std::size_t j = 0; j + 1 < lines.size(); ++j)
        for(std::size_t i = 0; i + 1 < lines.size(); ++i)
        {
          const std::size_t a = tessellation_.point_index(f, lines[i], lines[j]),
                            b = tessellation_.point_index(f, lines[i + 1], lines[j]),
                            c = tessellation_.point_index(f, lines[i + 1], lines[j + 1]),
                            d = tessellation_.point_index(f, lines[i], lines[j + 1]);
          seeding_.push_back({{a, b, c}});
          seeding_.push_back({{a, c, d}});
        }
    Tessellation_triangle_map triangles;
    triangles.tessellation = &tessellation_;
    triangles.triangles = &seeding_;
    Tessellation_corner_map corners;
    corners.tessellation = &tessellation_;
    corners.triangles = &seeding_;
    const std::size_t n = seeding_.size();
    tree_.insert(boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(n), triangles, corners);
    tree_.build();
    // The kd-tree of distance hints: a corner of every seeding cell.
    std::vector<std::pair<Tessellation_kernel::Point_3, std::size_t>> hints;
    hints.reserve(n / 2);
    for(std::size_t t = 0; t < n; t += 2)
      hints.emplace_back(get(corners, t), t);
    tree_.accelerate_distance_queries(hints.begin(), hints.end());
  }

  Surface_foot_point_locator(const Surface_foot_point_locator&) = delete;
  Surface_foot_point_locator& operator=(const Surface_foot_point_locator&) = delete;

  const Patch_adjacency& adjacency() const { return adjacency_; }

  /// The seed of p: the (patch, u, v) of its closest point on the tessellation.
  Patch_parameter seed(const Eigen::Vector3d& p) const
  {
    const auto hit = tree_.closest_point_and_primitive(Tessellation_kernel::Point_3(p[0], p[1], p[2]));
    const std::array<std::size_t, 3>& c = seeding_[hit.second];
    const Eigen::Vector3d a = tessellation_.point(c[0]), e0 = tessellation_.point(c[1]) - a,
                          e1 = tessellation_.point(c[2]) - a;
    const Eigen::Vector3d w = Eigen::Vector3d(hit.first.x(), hit.first.y(), hit.first.z()) - a;
    const double d00 = e0.dot(e0), d01 = e0.dot(e1), d11 = e1.dot(e1), d20 = w.dot(e0), d21 = w.dot(e1);
    const double den = d00 * d11 - d01 * d01;
    double beta = 0., gamma = 0.;
    if(den > 0.)
    {
      beta = (std::min)(1., (std::max)(0., (d11 * d20 - d01 * d21) / den));
      gamma = (std::min)(1. - beta, (std::max)(0., (d00 * d21 - d01 * d20) / den));
    }
    const Patch_parameter pa = tessellation_.parameter(c[0]), pb = tessellation_.parameter(c[1]),
                          pc = tessellation_.parameter(c[2]);
    Patch_parameter s;
    s.patch = pa.patch;
    s.u = (1. - beta - gamma) * pa.u + beta * pb.u + gamma * pc.u;
    s.v = (1. - beta - gamma) * pa.v + beta * pb.v + gamma * pc.v;
    return s;
  }

  /// The foot point of p on the surface.
  Surface_foot_point foot_point(const Eigen::Vector3d& p) const
  {
    const Patch_parameter start = seed(p);
    const Bezier_foot_point at_seed = Bezier_patch_candidate(control_points(start.patch), p, start.u, start.v);
    Bezier_foot_point best = Bezier_patch_foot_point(control_points(start.patch), p, start.u, start.v);
    std::size_t best_patch = start.patch;

    if(best.is_on_side())
    {
      // Breadth-first over the patches met on sides, as long as each one gets closer.
      std::vector<std::size_t> visited(1, start.patch);
      std::vector<std::pair<std::size_t, Bezier_foot_point>> queue(1, std::make_pair(start.patch, best));
      std::vector<Patch_parameter> next;
      for(std::size_t q = 0; q < queue.size() && visited.size() < max_visited_patches; ++q)
      {
        adjacency_.continuations(queue[q].first, queue[q].second.u, queue[q].second.v, next);
        for(const Patch_parameter& n : next)
        {
          if(std::find(visited.begin(), visited.end(), n.patch) != visited.end() ||
             visited.size() >= max_visited_patches)
            continue;
          visited.push_back(n.patch);
          const Bezier_foot_point fp = Bezier_patch_foot_point(control_points(n.patch), p, n.u, n.v);
          if(fp.squared_distance < best.squared_distance)
          {
            best = fp;
            best_patch = n.patch;
            if(fp.is_on_side())
              queue.emplace_back(n.patch, fp);
          }
        }
      }
    }
    if(!(best.squared_distance <= at_seed.squared_distance))
    {
      best = at_seed;
      best_patch = start.patch;
    }

    Surface_foot_point r;
    r.where = Patch_parameter{best_patch, best.u, best.v};
    r.point = best.jet.point;
    r.distance = std::sqrt(best.squared_distance);
    r.has_normal = Bezier_unit_normal(best.jet, r.normal);
    return r;
  }

private:
  const Bezier_control_points& control_points(std::size_t patch) const { return complex_.faces[patch].control_points; }

  const IO::Bezier_patch_complex& complex_;
  const Patch_tessellation& tessellation_;
  Patch_adjacency adjacency_;
  Seeding_triangles seeding_;
  Tree tree_;
};

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_SURFACE_FOOT_POINT_LOCATOR_H
