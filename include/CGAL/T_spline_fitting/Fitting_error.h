// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What measure_fitting_error() finds out about a surface against its input mesh: the two one-sided
// distances and the Hausdorff distance (in model units and relative to the mesh's bounding-box
// diagonal), where each maximum is, the distance at every input vertex, per-patch distances and
// normal errors, and the largest normal jump across the surface's shared edges.

#ifndef CGAL_T_SPLINE_FITTING_FITTING_ERROR_H
#define CGAL_T_SPLINE_FITTING_FITTING_ERROR_H

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {

/// The result of measure_fitting_error(). Patches are the faces of the IO::Bezier_patch_complex,
/// by index; vertices and faces of the mesh are numbered by its index maps, edges in the order
/// of edges(mesh) (for a Surface_mesh without removed elements, all three are its indices).
///
/// Normal errors are |n_mesh - n_S| for unit normals with their signs: n_S is du x dv of the
/// patch (the orientation of its loop, counter-clockwise in (u, v)) and n_mesh the mesh's normal
/// field: angle-weighted vertex normals of the faces by their vertex order (outward for an
/// outward-oriented mesh), interpolated linearly across each face. A surface oriented
/// against the mesh therefore shows errors close to 2, not 0.
struct Fitting_error
{
  typedef std::array<double, 3> Point;

  enum Sample_kind
  {
    VERTEX,
    EDGE_MIDPOINT,
    FACE_CENTROID
  };

  /// A mesh sample and its foot point on the surface.
  struct Mesh_sample
  {
    Sample_kind kind = VERTEX;
    std::size_t index = 0; ///< of the vertex, edge or face
    Point point{{0., 0., 0.}};
    std::size_t patch = 0;
    double u = 0., v = 0.;
    Point foot_point{{0., 0., 0.}};
  };

  /// A surface sample and its closest point on the mesh.
  struct Surface_sample
  {
    std::size_t patch = 0;
    double u = 0., v = 0.;
    Point point{{0., 0., 0.}};
    std::size_t face = 0; ///< mesh face of the closest point
    Point closest_point{{0., 0., 0.}};
  };

  /// Everything attributed to one patch: mesh samples whose foot point lies on it and its own grid.
  struct Patch_error
  {
    double max_distance_mesh_to_surface = 0.;
    double max_distance_surface_to_mesh = 0.;
    double max_distance = 0.; ///< the larger of the two
    double mean_normal_error = 0.;
    double max_normal_error = 0.;
    std::size_t mesh_samples = 0;   ///< mesh samples with their foot point on the patch
    std::size_t normal_samples = 0; ///< samples behind mean_normal_error
    /// The mean of |n_mesh - n_face| over the closest mesh points of the patch's grid: how far the
    /// mesh's own faces turn from its normal field there. Above the normal tolerance, the mesh is
    /// crumpled or sharply bent at the scale of its faces: its positions and its normals disagree.
    double mean_facet_deviation = 0.;
    /// The farthest mesh sample with its foot point on the patch, and the farthest point of the
    /// patch's grid with its closest mesh point (meaningful when the distances above are positive):
    /// where the surface should pass closer, at which parameter and through which mesh point.
    Mesh_sample farthest_mesh_sample;
    Surface_sample farthest_surface_sample;
  };

  double bbox_diagonal = 0.; ///< of the mesh; the unit of the relative distances

  /// Mesh to surface, over every vertex, edge midpoint and face centroid.
  double max_distance_mesh_to_surface = 0., relative_max_distance_mesh_to_surface = 0.;
  double rms_distance_mesh_to_surface = 0., relative_rms_distance_mesh_to_surface = 0.;
  Mesh_sample worst_mesh_sample;

  /// Surface to mesh, over a k x k grid on every patch and the local maxima near its farthest points.
  double max_distance_surface_to_mesh = 0., relative_max_distance_surface_to_mesh = 0.;
  Surface_sample worst_surface_sample;

  /// The larger of the two maxima.
  double Hausdorff_distance = 0., relative_Hausdorff_distance = 0.;

  /// Whether the larger maximum is surface to mesh, and the sample point where it is.
  bool largest_distance_is_surface_to_mesh() const
  {
    return relative_max_distance_surface_to_mesh >= relative_max_distance_mesh_to_surface;
  }
  const Point& largest_distance_point() const
  {
    return largest_distance_is_surface_to_mesh() ? worst_surface_sample.point : worst_mesh_sample.point;
  }

  /// Distance from every mesh vertex to the surface (model units), by vertex index.
  std::vector<double> vertex_distances;
  /// |n_mesh - n_S| at every mesh vertex and its foot point on the surface, by vertex index
  /// (negative where there is no normal: a degenerate neighbourhood or no surface). The
  /// tolerance is on the mean per cell; this is where, within the cells, the normals are off.
  std::vector<double> vertex_normal_errors;

  std::vector<Patch_error> patches;

  /// The largest per-patch mean normal error (the contract's measure) and its patch.
  double max_cell_normal_error = 0.;
  std::size_t worst_normal_cell = 0;
  /// The largest normal error of any single sample, and where on the surface it is.
  double max_normal_error = 0.;
  std::size_t max_normal_error_patch = 0;
  double max_normal_error_u = 0., max_normal_error_v = 0.;

  /// The largest angle (radians) between the normals of two patches along a shared edge, the
  /// edge of the complex and the point where it is.
  double max_normal_jump = 0.;
  std::size_t max_normal_jump_edge = 0;
  Point max_normal_jump_point{{0., 0., 0.}};

  std::size_t samples_per_patch = 0;
  std::size_t number_of_mesh_samples = 0, number_of_surface_samples = 0, number_of_normal_samples = 0;
};

} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_FITTING_ERROR_H
