// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The conversion of a coarse mesh on its copy refined within the faces, which is the same surface,
// point for point, and replaces it for the whole conversion (refine_within_faces()): when the
// mesh's own triangles give no layout (the slivers and fans of CAD exports fold every candidate
// form), or when the fit on them ends far from the mesh (too few vertices for the surface, or a
// chart folded on long faces).

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_FIT_ON_REFINED_COPY_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_FIT_ON_REFINED_COPY_H

#include <CGAL/T_spline_fitting/Conformal_status.h>
#include <CGAL/T_spline_fitting/Fitting_report.h>
#include <CGAL/T_spline_fitting/Fitting_visitor.h>
#include <CGAL/T_spline_fitting/T_spline_surface.h>
#include <CGAL/T_spline_fitting/bezier_patch_complex_from_T_spline.h>
#include <CGAL/T_spline_fitting/mesh_checks.h>
#include <CGAL/T_spline_fitting/named_parameters.h>
#include <CGAL/T_spline_fitting/remesh_for_parameterization.h>
#include <CGAL/T_spline_fitting/IO/internal/validate_patch_complex.h>
#include <CGAL/T_spline_fitting/internal/layout_refusal.h>

#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cstddef>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

/// Whether the layout of a mesh of genus `genus` failed on its own triangles (every candidate form
/// folds), so that a refined or remeshed copy of the same surface may have one, at a cost that
/// `remeshing_max_genus` bounds. (A face without area stays one in a copy refined within the faces.)
inline bool remeshing_may_help(const Conformal_status& status, long genus)
{
  return status.code == Conformal_status::NO_ADMISSIBLE_FORM && genus <= remeshing_max_genus;
}

/// The larger of the two distances of a report's surface, relative to the diagonal.
inline double largest_distance(const Fitting_report& r)
{
  return r.result ? (std::max)(r.result->max_distance_mesh_to_surface, r.result->max_distance_surface_to_mesh)
                  : std::numeric_limits<double>::infinity();
}

/// The product of the factors by which a report's surface misses the two tolerances, as the
/// best-surface rule of fit_T_spline_on_layout() scores it (infinite without a surface).
inline double miss_score(const Fitting_report& r)
{
  if(!r.result)
    return std::numeric_limits<double>::infinity();
  return (std::max)(1.0, largest_distance(r) / r.position_tolerance) *
         (std::max)(1.0, r.result->max_cell_normal_error / r.normal_tolerance);
}

inline std::string percent_of_diagonal(double distance)
{
  std::ostringstream out;
  out << std::setprecision(3) << 100 * distance << "% of the diagonal";
  return out.str();
}

/// Whether the fit of a one-component input of `vertices` vertices that ended in `r` missed the
/// position tolerance, and its copy refined within the faces would have at least twice its vertices
/// (at most `max_vertices`) and a genus that `remeshing_max_genus` allows. A coarse mesh may hold
/// no better fit (too few vertices for the surface, or a chart folded on its long faces).
inline bool refinement_may_help_fit(const Fitting_report& r, std::size_t vertices, std::size_t max_vertices)
{
  return r.result && largest_distance(r) > r.position_tolerance && 2 * vertices <= max_vertices &&
         r.input.components.size() == 1 && r.input.components.front().genus <= remeshing_max_genus;
}

/// Whether `remeshed`, a copy of a one-component input of topology `input`, kept its topology.
template <typename Mesh>
bool kept_topology(const Mesh& remeshed, const Component_facts& input)
{
  Topology_facts facts;
  compute_topology_facts(remeshed, facts);
  return facts.components.size() == 1 && facts.components.front().genus == input.genus &&
         facts.components.front().boundary_loops == input.boundary_loops;
}

/// Why the conversion of a refined copy of a coarse input is not kept, or "": no surface, a
/// surface the CAD writers refuse, one farther from the mesh than 5 times the tolerance, or one
/// whose miss_score() is not below `to_beat`.
template <typename GeomTraits>
std::string refined_fit_failure(const Fitting_report& r, const T_spline_surface<GeomTraits>& surface, double to_beat)
{
  if(!r.result)
  {
    const std::string why = layout_refusal_reason(r.message);
    return why.empty() ? r.message : "it has no layout either: " + why;
  }
  std::string why;
  if(!IO::internal::validate_patch_complex(make_bezier_patch_complex(surface), why))
    return "its surface cannot be exported: " + why;
  const double distance = largest_distance(r);
  if(distance > 5 * r.position_tolerance)
    return "its best surface is " + percent_of_diagonal(distance) + " from the mesh";
  if(miss_score(r) >= to_beat)
  {
    std::ostringstream out;
    out << "its best surface was no better (" << percent_of_diagonal(distance) << " from the mesh, cell normal error "
        << std::setprecision(3) << r.result->max_cell_normal_error << ")";
    return out.str();
  }
  return std::string();
}

/// The edge length of the copy of a coarse `mesh` refined within its faces: twice its vertices,
/// at least `default_remeshing_vertices` and at most `max_vertices`.
template <typename Point>
double coarse_refinement_edge_length(const CGAL::Surface_mesh<Point>& mesh, std::size_t max_vertices)
{
  const std::size_t vertices =
      (std::min)((std::max)(2 * std::size_t(mesh.number_of_vertices()), default_remeshing_vertices), max_vertices);
  return remeshing_edge_length(mesh, vertices);
}

/// refine_within_faces() of a coarse `mesh` into `refined` at coarse_refinement_edge_length();
/// returns the refined vertex of every vertex of `mesh`, or nothing (and `refined` empty) with
/// the reason in `refusal` when remeshing_refusal() refuses the mesh.
template <typename Point>
std::vector<typename CGAL::Surface_mesh<Point>::Vertex_index>
refine_coarse_mesh(const CGAL::Surface_mesh<Point>& mesh, std::size_t max_vertices, CGAL::Surface_mesh<Point>& refined,
                   std::string& refusal)
{
  const double length = coarse_refinement_edge_length(mesh, max_vertices);
  refusal = remeshing_refusal(mesh, length);
  refined.clear();
  if(!refusal.empty())
    return {};
  return refine_within_faces(mesh, length, refined);
}

/// Converts `work`, the Surface_mesh copy of a one-component input, by `fit_one(refined, surface, np)`
/// on its copy refined within the faces. If that conversion is worth keeping (refined_fit_failure();
/// its miss_score() must be below `to_beat`),
/// `report` becomes its report as the input's: the input's topology facts, faceting and timings
/// (those in `report` and the copy's), the per-vertex errors of the input's own vertices
/// (`work_vertex` takes an input vertex to its vertex of `work`), and a first note that starts
/// with `lead`, why the copy was converted; returns "". Otherwise returns what the copy gave;
/// `surface` is as it was, and so is `report` but for the time spent, added to its timings.
template <typename Work_mesh, typename GeomTraits, typename NamedParameters, typename Visitor, typename Fit_one>
std::string fit_on_refined_copy(const Work_mesh& work, const std::vector<std::size_t>& work_vertex,
                                const std::string& lead, double to_beat, std::size_t max_vertices, Fitting_report& report,
                                T_spline_surface<GeomTraits>& surface, const NamedParameters& np, Visitor& visitor,
                                Fit_one fit_one)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Work_mesh refined;
  std::vector<typename Work_mesh::Vertex_index> refined_vertex;
  std::string refusal;
  {
    Stage_scope<Default_fitting_visitor> stage(visitor, "refinement");
    refined_vertex = refine_coarse_mesh(work, max_vertices, refined, refusal);
    report.add_timing("refinement", stage.finish());
  }
  if(!refusal.empty())
    return "it is not refined within its faces: " + refusal;
  // A loop that runs away on such a copy stops at 1.5 control points per vertex of it (anchor.off
  // reached 34555 on 18459 vertices in 224 s, and then its surface could not be exported; the
  // CAD parts that do converge in position, couplingdown and turbine, need 1.3 and 1.1).
  const std::size_t cap = (std::min)(
      choose_parameter(get_parameter(np, internal_np::max_control_points), parameters::default_max_control_points),
      3 * std::size_t(refined.number_of_vertices()) / 2);
  T_spline_surface<GeomTraits> refined_surface;
  Fitting_report inner = fit_one(refined, refined_surface,
                                 np.vertex_point_map(get(CGAL::vertex_point, refined))
                                     .vertex_index_map(get(CGAL::vertex_index, refined))
                                     .face_index_map(get(CGAL::face_index, refined))
                                     .max_control_points(cap));
  for(const auto& t : inner.timings_s)
    report.add_timing(t.first, t.second);
  const std::string refined_size = std::to_string(refined.number_of_vertices()) + " vertices";
  // Only a surface the writers can deliver, near the mesh, is worth more than what the caller has.
  const std::string failed = refined_fit_failure(inner, refined_surface, to_beat);
  if(!failed.empty())
    return "a copy refined within its faces (" + refined_size + ") was tried: " + failed;
  inner.timings_s = report.timings_s;
  inner.input = report.input;
  inner.faceting = report.faceting;
  inner.notes.insert(inner.notes.begin(), lead + "; every face was subdivided into triangles inside it (the same "
                                                 "surface, " + refined_size +
                                                 "), and the layout, the fit and the measurement used that refinement");
  // The per-vertex errors of the input's own vertices, which the refinement kept.
  auto of_input = [&](std::vector<double>& values) {
    if(values.size() != refined.number_of_vertices())
      return;
    std::vector<double> kept(work_vertex.size());
    for(std::size_t v = 0; v < kept.size(); ++v)
      kept[v] = values[std::size_t(refined_vertex[work_vertex[v]])];
    values.swap(kept);
  };
  of_input(inner.error.vertex_distances);
  of_input(inner.error.vertex_normal_errors);
  report = std::move(inner);
  surface = std::move(refined_surface);
  return std::string();
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_FIT_ON_REFINED_COPY_H
