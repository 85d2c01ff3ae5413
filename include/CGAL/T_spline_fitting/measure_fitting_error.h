// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The honest two-sided measurement of DESIGN section 1: how far the exported surface (the Bezier
// patch complex that goes into the CAD file) is from the input mesh, in both directions, and how
// well its normals agree. It uses nothing of the fitting code, so it can judge it.
// (Named after the function: a `fitting_error.h` next to `Fitting_error.h` would be the same
// file on case-insensitive file systems.)

#ifndef CGAL_T_SPLINE_FITTING_MEASURE_FITTING_ERROR_H
#define CGAL_T_SPLINE_FITTING_MEASURE_FITTING_ERROR_H

#include <CGAL/T_spline_fitting/Fitting_error.h>
#include <CGAL/T_spline_fitting/IO/Bezier_patch_complex.h>
#include <CGAL/T_spline_fitting/internal/Bezier_patch_jet.h>
#include <CGAL/T_spline_fitting/internal/Mesh_error_samples.h>
#include <CGAL/T_spline_fitting/internal/Surface_foot_point_locator.h>
#include <CGAL/T_spline_fitting/internal/for_each_index.h>
#include <CGAL/T_spline_fitting/internal/max_normal_jump.h>
#include <CGAL/T_spline_fitting/named_parameters.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/tags.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {

/// Measures `surface` against `mesh` (DESIGN section 1):
/// - mesh to surface: from every vertex, edge midpoint and face centroid of `mesh` to its foot
///   point on `surface` (Newton on the Bezier patches, seeded from a tessellation, continued
///   across patch sides); the maximum and the root mean square over these samples;
/// - surface to mesh: from a k x k grid on every patch (sides included) to the closest point of
///   `mesh` (AABB tree), then, on every patch whose grid comes within half of the largest grid
///   distance, from its farthest grid point uphill in (u, v) to the local maximum (to 1/64 of the
///   grid spacing); patches within 3/4 of it are first sampled on a 4 times denser grid;
/// - per patch: the largest distance of either direction attributed to it (mesh samples whose
///   foot point lies on it, its own grid) and the mean and largest normal error |n_mesh - n_S|
///   over its normal samples: every mesh sample with its foot point on it (the mesh normal there
///   against the patch normal at the foot point) and its grid points (patch normal against the
///   mesh normal at the closest point). The mesh normal is the paper's normal of the
///   triangulation: angle-weighted vertex normals, interpolated linearly across the faces. See
///   Fitting_error for the sign convention. Also the mean facet deviation |n_mesh - n_face| at
///   the closest points of its grid: a property of the mesh alone, how far its own faces turn
///   from the normal field that the surface is measured against;
/// - the largest angle between the normals of two patches along their shared edges.
///
/// The per-sample work runs with TBB when `ConcurrencyTag` is `CGAL::Parallel_tag` (the default
/// `CGAL::Parallel_if_available_tag` is that when TBB is linked); the result is identical to the
/// `CGAL::Sequential_tag` run, bit for bit. An empty side makes the distances infinite.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or `CGAL::Parallel_if_available_tag`
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
/// \tparam NamedParameters a sequence of named parameters
/// \param mesh the input mesh, outward oriented for meaningful normal errors
/// \param surface a valid patch complex (as the CAD writers accept it)
/// \param np an optional sequence of named parameters among the ones listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `mesh`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///                    as key type and `%Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{an instance of a geometric traits class; its type is the kernel of the AABB
///                           tree of the mesh (CGAL 5.5's `AABB_traits` takes no kernel instance)}
///     \cgalParamType{a model of `AABBGeomTraits`}
///     \cgalParamDefault{a \cgal kernel deduced from the point type}
///   \cgalParamNEnd
///   \cgalParamNBegin{samples_per_patch}
///     \cgalParamDescription{k of the k x k grid on every patch: the surface-to-mesh samples, and the
///                           tessellation whose nearest triangle seeds every foot point}
///     \cgalParamType{`std::size_t`, at least 2}
///     \cgalParamDefault{8}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map, face_index_map}
///     \cgalParamDescription{the numbering of the mesh's vertices and faces in the result (edges are
///                           numbered in the order of `edges(mesh)`)}
///     \cgalParamDefault{the internal index maps of `mesh`, or initialized dynamic ones}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag, typename TriangleMesh,
          typename NamedParameters = parameters::Default_named_parameters>
Fitting_error measure_fitting_error(const TriangleMesh& mesh, const IO::Bezier_patch_complex& surface,
                                    const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type Vertex_point_map;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type Geom_traits;
  typedef CGAL::AABB_face_graph_triangle_primitive<TriangleMesh, Vertex_point_map> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<Geom_traits, Primitive>> Mesh_tree;
  typedef typename Geom_traits::Point_3 Point_3;
  typedef Fitting_error::Point Point;
  const double infinity = std::numeric_limits<double>::infinity();

  const Vertex_point_map vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                                get_const_property_map(CGAL::vertex_point, mesh));
  const auto vim = CGAL::get_initialized_vertex_index_map(mesh, np);
  const auto fim = CGAL::get_initialized_face_index_map(mesh, np);
  const std::size_t k =
      (std::max)(std::size_t(2), std::size_t(choose_parameter(get_parameter(np, internal_np::samples_per_patch), 8)));

  const internal::Mesh_error_samples samples = internal::mesh_error_samples(mesh, vpm, vim, fim);
  Fitting_error result;
  result.bbox_diagonal = samples.bbox_diagonal;
  result.samples_per_patch = k;
  result.patches.resize(surface.faces.size());
  result.number_of_mesh_samples = samples.points.size();
  auto to_point = [](const Eigen::Vector3d& p) { return Point{{p[0], p[1], p[2]}}; };
  auto relative = [&](double d) { return d == 0. ? 0. : d / result.bbox_diagonal; };
  auto evaluate = [&](std::size_t patch, double u, double v) {
    return internal::evaluate_Bezier_patch(surface.faces[patch].control_points, u, v);
  };
  auto normal_error = [](const Eigen::Vector3d& mesh_normal, const Eigen::Vector3d& surface_normal) {
    return (mesh_normal - surface_normal).norm();
  };
  const bool has_surface = !surface.faces.empty(), has_mesh = samples.faces > 0;

  struct Foot
  {
    double distance = std::numeric_limits<double>::infinity();
    internal::Patch_parameter where;
    double normal_error = -1.; ///< negative: no normal sample
  };
  struct Closest
  {
    double distance = std::numeric_limits<double>::infinity();
    std::size_t face = 0;
    double normal_error = -1.;
    double facet_deviation = -1.; ///< negative: no mesh normal or a degenerate face
  };
  internal::Patch_tessellation grid;
  if(has_surface)
    grid.build(surface, k, ConcurrencyTag());
  std::vector<Foot> feet(samples.points.size());
  std::vector<Closest> closest(grid.number_of_points());
  result.number_of_surface_samples = closest.size();
  std::unique_ptr<internal::Surface_foot_point_locator> locator;
  Mesh_tree tree;
  // The tree of the tessellation is built (sequentially, in CGAL 5.5) while the grid points go to
  // the mesh; then the mesh samples go to the surface. Each sample writes its own slot.
  internal::invoke_both<ConcurrencyTag>(
      [&] {
        if(has_surface)
          locator.reset(new internal::Surface_foot_point_locator(surface, grid));
      },
      [&] {
        if(!has_mesh || closest.empty())
          return; // without mesh faces every distance stays infinite
        tree.insert(faces(mesh).first, faces(mesh).second, mesh, vpm);
        tree.build();
        tree.accelerate_distance_queries();
        // A patch's grid points in order, each searched from the closest point of the one before:
        // the search then starts almost as near as it ends and visits few nodes of the tree; the
        // result is the same as without a hint.
        const std::size_t kk = k * k;
        internal::for_each_index<ConcurrencyTag>(grid.number_of_patches(), [&](std::size_t patch) {
          typename Mesh_tree::Point_and_primitive_id hit;
          for(std::size_t s = patch * kk; s < (patch + 1) * kk; ++s)
          {
            const Eigen::Vector3d& q = grid.point(s);
            const Point_3 query(q[0], q[1], q[2]);
            hit = s == patch * kk ? tree.closest_point_and_primitive(query) : tree.closest_point_and_primitive(query, hit);
            const Eigen::Vector3d c(CGAL::to_double(hit.first.x()), CGAL::to_double(hit.first.y()),
                                    CGAL::to_double(hit.first.z()));
            closest[s].distance = (c - q).norm();
            closest[s].face = get(fim, hit.second);
            Eigen::Vector3d n, mesh_n;
            if(!samples.normal_on_face(closest[s].face, c, mesh_n))
              continue;
            if(grid.normal(s, n))
              closest[s].normal_error = normal_error(mesh_n, n);
            if(samples.face_normal(closest[s].face, n))
              closest[s].facet_deviation = normal_error(mesh_n, n);
          }
        });
      });
  if(has_surface)
    internal::for_each_index<ConcurrencyTag>(feet.size(), [&](std::size_t s) {
      const internal::Surface_foot_point fp = locator->foot_point(samples.points[s]);
      feet[s].distance = fp.distance;
      feet[s].where = fp.where;
      Eigen::Vector3d mesh_n;
      if(fp.has_normal && samples.normal(s, mesh_n))
        feet[s].normal_error = normal_error(mesh_n, fp.normal);
    });

  // Deterministic reductions, in sample order (the first of equal maxima wins).
  std::vector<double> normal_sum(surface.faces.size(), 0.), deviation_sum(surface.faces.size(), 0.);
  std::vector<std::size_t> deviation_samples(surface.faces.size(), 0);
  auto add_normal_sample = [&](double e, const internal::Patch_parameter& where) {
    if(e < 0.)
      return;
    Fitting_error::Patch_error& pe = result.patches[where.patch];
    normal_sum[where.patch] += e;
    ++pe.normal_samples;
    ++result.number_of_normal_samples;
    pe.max_normal_error = (std::max)(pe.max_normal_error, e);
    if(e > result.max_normal_error)
    {
      result.max_normal_error = e;
      result.max_normal_error_patch = where.patch;
      result.max_normal_error_u = where.u;
      result.max_normal_error_v = where.v;
    }
  };

  // Mesh sample s with its foot point (when there is a surface).
  auto mesh_sample = [&](std::size_t s, Fitting_error::Mesh_sample& w) {
    w.kind = samples.kind(s);
    w.index = samples.element(s);
    w.point = to_point(samples.points[s]);
    if(!has_surface)
      return;
    w.patch = feet[s].where.patch;
    w.u = feet[s].where.u;
    w.v = feet[s].where.v;
    w.foot_point = to_point(evaluate(w.patch, w.u, w.v).point);
  };
  result.vertex_distances.assign(samples.vertices, has_surface ? 0. : infinity);
  result.vertex_normal_errors.assign(samples.vertices, -1.);
  double sum_of_squares = 0.;
  std::size_t worst_foot = feet.size();
  std::vector<std::size_t> farthest_foot_of_patch(surface.faces.size(), feet.size());
  for(std::size_t s = 0; s < feet.size(); ++s)
  {
    const Foot& foot = feet[s];
    sum_of_squares += foot.distance * foot.distance;
    if(s < samples.vertices)
    {
      result.vertex_distances[s] = foot.distance;
      result.vertex_normal_errors[s] = foot.normal_error;
    }
    if(worst_foot == feet.size() || foot.distance > feet[worst_foot].distance)
      worst_foot = s;
    if(!has_surface)
      continue;
    Fitting_error::Patch_error& pe = result.patches[foot.where.patch];
    ++pe.mesh_samples;
    if(pe.mesh_samples == 1 || foot.distance > pe.max_distance_mesh_to_surface)
    {
      pe.max_distance_mesh_to_surface = foot.distance;
      farthest_foot_of_patch[foot.where.patch] = s;
    }
    add_normal_sample(foot.normal_error, foot.where);
  }
  if(worst_foot < feet.size())
  {
    mesh_sample(worst_foot, result.worst_mesh_sample);
    result.max_distance_mesh_to_surface = feet[worst_foot].distance;
    result.rms_distance_mesh_to_surface = std::sqrt(sum_of_squares / double(feet.size()));
  }

  std::size_t worst_closest = closest.size();
  std::vector<std::size_t> farthest_grid_point_of_patch(surface.faces.size(), closest.size());
  for(std::size_t s = 0; s < closest.size(); ++s)
  {
    const internal::Patch_parameter where = grid.parameter(s);
    Fitting_error::Patch_error& pe = result.patches[where.patch];
    if(farthest_grid_point_of_patch[where.patch] == closest.size() || closest[s].distance > pe.max_distance_surface_to_mesh)
    {
      pe.max_distance_surface_to_mesh = closest[s].distance;
      farthest_grid_point_of_patch[where.patch] = s;
    }
    add_normal_sample(closest[s].normal_error, where);
    if(closest[s].facet_deviation >= 0.)
    {
      deviation_sum[where.patch] += closest[s].facet_deviation;
      ++deviation_samples[where.patch];
    }
    if(worst_closest == closest.size() || closest[s].distance > closest[worst_closest].distance)
      worst_closest = s;
  }
  // The farthest point of a patch lies between its grid points in general (a bump's top at
  // u = 1/3 is 3% higher than the grid of k = 8 says). From the farthest grid point of every patch
  // that comes within half of the largest grid distance, a pattern search in (u, v) climbs the
  // distance to the mesh: steps of half the grid spacing, halved down to 1/64 of it. The distance
  // to a faceted mesh has many local maxima (along a ridge of 3holes the climb from the grid's
  // farthest point stopped 9% below the patch's maximum), so the patches within 3/4 of the
  // largest grid distance, which can hold the overall maximum, are first sampled 4 times more
  // densely, and the climb starts from the farthest of those points.
  struct Farthest
  {
    double u = 0, v = 0, distance = -1; ///< negative: no grid point on the patch
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
  };
  std::vector<Farthest> farthest(surface.faces.size());
  typedef typename Geom_traits::Triangle_3 Triangle_3;
  auto triangle = [&](typename boost::graph_traits<TriangleMesh>::face_descriptor face) {
    const auto h = halfedge(face, mesh);
    return Triangle_3(get(vpm, source(h, mesh)), get(vpm, target(h, mesh)), get(vpm, target(next(h, mesh), mesh)));
  };
  const double largest_on_grid = worst_closest < closest.size() ? closest[worst_closest].distance : infinity;
  const double climb_from = 0.5 * largest_on_grid, densify_from = 0.75 * largest_on_grid;
  internal::for_each_index<ConcurrencyTag>(surface.faces.size(), [&](std::size_t p) {
    const std::size_t s = farthest_grid_point_of_patch[p];
    if(s == closest.size())
      return;
    Farthest& f = farthest[p];
    const internal::Patch_parameter where = grid.parameter(s);
    f.u = where.u;
    f.v = where.v;
    f.distance = closest[s].distance;
    f.point = grid.point(s);
    if(!has_mesh || !(f.distance >= climb_from))
      return;
    // The closest mesh point of the last point searched for: it starts the next search (which
    // is then shorter), and the distance to its face bounds the next distance from above.
    typename Mesh_tree::Point_and_primitive_id hint =
        tree.closest_point_and_primitive(Point_3(f.point[0], f.point[1], f.point[2]));
    Triangle_3 hint_face = triangle(hint.second);
    // Whether (u, v) is farther from the mesh than the farthest point so far (which it becomes).
    auto farther = [&](double u, double v) {
      const Eigen::Vector3d q = evaluate(p, u, v).point;
      const Point_3 query(q[0], q[1], q[2]);
      if(!(std::sqrt(CGAL::to_double(CGAL::squared_distance(query, hint_face))) > f.distance))
        return false; // no farther from the mesh than from that face
      hint = tree.closest_point_and_primitive(query, hint);
      hint_face = triangle(hint.second);
      const double d = std::sqrt(CGAL::to_double(CGAL::squared_distance(query, hint.first)));
      if(!(d > f.distance))
        return false;
      f = Farthest{u, v, d, q};
      return true;
    };
    const std::size_t n = f.distance >= densify_from ? 4 * (k - 1) : k - 1; // grid intervals
    for(std::size_t i = 0; n > k - 1 && i <= n; ++i)
      for(std::size_t j = 0; j <= n; ++j)
        farther(double(i) / double(n), double(j) / double(n));
    for(double step = 0.5 / double(n); step >= 1. / (64. * double(k - 1)); step *= 0.5)
      for(bool moved = true; moved;)
      {
        moved = false;
        const double u0 = f.u, v0 = f.v;
        for(int du = -1; du <= 1; ++du)
          for(int dv = -1; dv <= 1; ++dv)
          {
            const double u = (std::min)(1., (std::max)(0., u0 + du * step));
            const double v = (std::min)(1., (std::max)(0., v0 + dv * step));
            if((u != u0 || v != v0) && farther(u, v))
              moved = true;
          }
      }
  });
  for(std::size_t p = 0; p < surface.faces.size(); ++p)
    if(farthest[p].distance >= 0.)
      result.patches[p].max_distance_surface_to_mesh = farthest[p].distance;

  // The farthest point of a patch and its closest mesh point.
  auto surface_sample = [&](std::size_t p, Fitting_error::Surface_sample& w) {
    const Farthest& f = farthest[p];
    w.patch = p;
    w.u = f.u;
    w.v = f.v;
    w.point = to_point(f.point);
    if(has_mesh)
    {
      const auto hit = tree.closest_point_and_primitive(Point_3(f.point[0], f.point[1], f.point[2]));
      w.face = get(fim, hit.second);
      w.closest_point = Point{{CGAL::to_double(hit.first.x()), CGAL::to_double(hit.first.y()),
                               CGAL::to_double(hit.first.z())}};
    }
  };
  std::size_t worst_patch = surface.faces.size();
  for(std::size_t p = 0; p < surface.faces.size(); ++p)
    if(farthest[p].distance >= 0. && (worst_patch == surface.faces.size() || farthest[p].distance > farthest[worst_patch].distance))
      worst_patch = p;
  if(worst_patch < surface.faces.size())
  {
    surface_sample(worst_patch, result.worst_surface_sample);
    result.max_distance_surface_to_mesh = farthest[worst_patch].distance;
  }
  internal::for_each_index<ConcurrencyTag>(result.patches.size(), [&](std::size_t p) {
    if(farthest[p].distance >= 0.)
      surface_sample(p, result.patches[p].farthest_surface_sample);
    if(farthest_foot_of_patch[p] < feet.size())
      mesh_sample(farthest_foot_of_patch[p], result.patches[p].farthest_mesh_sample);
  });

  for(std::size_t p = 0; p < result.patches.size(); ++p)
  {
    Fitting_error::Patch_error& pe = result.patches[p];
    pe.max_distance = (std::max)(pe.max_distance_mesh_to_surface, pe.max_distance_surface_to_mesh);
    if(deviation_samples[p] > 0)
      pe.mean_facet_deviation = deviation_sum[p] / double(deviation_samples[p]);
    if(pe.normal_samples == 0)
      continue;
    pe.mean_normal_error = normal_sum[p] / double(pe.normal_samples);
    if(pe.mean_normal_error > result.max_cell_normal_error)
    {
      result.max_cell_normal_error = pe.mean_normal_error;
      result.worst_normal_cell = p;
    }
  }

  result.relative_max_distance_mesh_to_surface = relative(result.max_distance_mesh_to_surface);
  result.relative_rms_distance_mesh_to_surface = relative(result.rms_distance_mesh_to_surface);
  result.relative_max_distance_surface_to_mesh = relative(result.max_distance_surface_to_mesh);
  result.Hausdorff_distance = (std::max)(result.max_distance_mesh_to_surface, result.max_distance_surface_to_mesh);
  result.relative_Hausdorff_distance = relative(result.Hausdorff_distance);

  if(has_surface)
  {
    const internal::Normal_jump jump = internal::max_normal_jump<ConcurrencyTag>(surface, locator->adjacency(), k);
    result.max_normal_jump = jump.angle;
    result.max_normal_jump_edge = jump.edge;
    result.max_normal_jump_point = to_point(jump.point);
  }
  return result;
}

} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_MEASURE_FITTING_ERROR_H
