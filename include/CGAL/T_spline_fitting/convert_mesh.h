// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The whole conversion (DESIGN section 1): topology check, thinning of large inputs for the
// parameterization, conformal net, adaptive fit on the full input, honest measurement, and the
// report. Every stage is a public function of its own; this file only chains them and decides
// what the user should not have to (which layout, whether to thin).

#ifndef CGAL_T_SPLINE_FITTING_CONVERT_MESH_H
#define CGAL_T_SPLINE_FITTING_CONVERT_MESH_H

#include <CGAL/T_spline_fitting/Fitting_report.h>
#include <CGAL/T_spline_fitting/Fitting_visitor.h>
#include <CGAL/T_spline_fitting/conformal_net.h>
#include <CGAL/T_spline_fitting/fit_T_spline.h>
#include <CGAL/T_spline_fitting/mesh_checks.h>
#include <CGAL/T_spline_fitting/named_parameters.h>
#include <CGAL/T_spline_fitting/thin_mesh.h>
#include <CGAL/T_spline_fitting/internal/fit_on_refined_copy.h>
#include <CGAL/T_spline_fitting/internal/fit_per_component.h>
#include <CGAL/T_spline_fitting/internal/split_short_boundary.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {

/// The "layout" section of the report for a conformal net.
template <typename TriangleMesh>
Layout_summary summarize_layout(const Conformal_net<TriangleMesh>& net)
{
  Layout_summary s;
  s.method = net.method;
  s.patches = net.figures.rectangles;
  s.zero_points = net.figures.zeros;
  s.zero_multiplicity_sum = net.figures.zero_multiplicity_sum;
  s.extraordinary_points = net.figures.extraordinary_points;
  s.valid = net.is_valid();
  internal::Json d = internal::Json::object();
  d["t_junctions"] = net.figures.t_junctions;
  d["aspect_ratio_min"] = net.figures.aspect_min;
  d["aspect_ratio_median"] = net.figures.aspect_median;
  d["aspect_ratio_max"] = net.figures.aspect_max;
  d["thin_cylinders_collapsed"] = net.figures.thin_cylinders_collapsed;
  d["cost"] = net.figures.cost;
  internal::Json alternatives = internal::Json::array();
  for(const Conformal_net<TriangleMesh>& a : net.alternatives)
  {
    internal::Json aj = internal::Json::object();
    aj["method"] = a.method;
    aj["patches"] = a.figures.rectangles;
    aj["cost"] = a.figures.cost;
    aj["aspect_ratio_max"] = a.figures.aspect_max;
    aj["valid"] = a.is_valid();
    alternatives.push_back(aj);
  }
  if(!net.alternatives.empty())
    d["alternatives"] = alternatives;
  if(net.method == "genus-1 lattice")
    d["twist"] = net.twist;
  const Layout_validation& v = net.validation;
  internal::Json checks = internal::Json::object();
  checks["euler_characteristic"] = v.euler_characteristic;
  checks["expected_euler_characteristic"] = v.expected_euler_characteristic;
  checks["rectangles_without_four_corners"] = v.rectangles_without_four_corners;
  checks["max_opposite_side_mismatch"] = v.max_opposite_side_mismatch;
  checks["area_mismatch"] = v.area_mismatch;
  checks["vertices_outside_their_rectangle"] = v.vertices_outside_their_rectangle;
  checks["flipped_chart_triangles"] = v.flipped_chart_triangles;
  checks["zero_valence_mismatches"] = v.zero_valence_mismatches;
  checks["max_prong_steps"] = v.max_prong_steps;
  checks["complex_finalized"] = net.complex.is_finalized();
  if(!v.problems.empty())
    checks["problems"] = v.problems;
  d["checks"] = checks;
  s.details = d;
  return s;
}

/// Why a connected component is not converted yet, or the empty string if it is (closed of
/// genus >= 1, disk, annulus).
inline std::string unsupported_component(const Component_facts& c)
{
  if(c.is_closed() && c.genus == 0)
    return "closed surfaces of genus 0 (sphere-like) are not yet supported: they need the sphere map of a later version";
  if(!c.is_closed() && !(c.genus == 0 && c.boundary_loops <= 2))
    return "surfaces with boundary are supported as disks (genus 0, one boundary loop) and annuli (genus 0, two "
           "loops); this one has genus " + std::to_string(c.genus) + " and " + std::to_string(c.boundary_loops) +
           " boundary loops, which is not yet supported";
  return std::string();
}

/// Why the topology of `facts` is not converted, or empty. Each connected component is converted
/// on its own, so the first unsupported one is named.
inline std::string unsupported_topology(const Topology_facts& facts)
{
  if(facts.components.empty())
    return "the mesh has no faces";
  for(std::size_t k = 0; k < facts.components.size(); ++k)
  {
    const std::string why = unsupported_component(facts.components[k]);
    if(!why.empty())
      return facts.components.size() == 1
                 ? why
                 : internal::component_name(k, facts.components.size(), facts.components[k].vertices) + ": " + why;
  }
  return std::string();
}

namespace internal {

/// The chart point of every vertex of the input, from the net of its thinned or remeshed copy.
template <typename Mesh, typename Point>
std::vector<Chart_point> transfer_chart(const Conformal_net<Mesh>& net, const Mesh_correspondence<Point>& map)
{
  std::vector<std::size_t> face_index(net.faces.size());
  for(std::size_t i = 0; i < net.faces.size(); ++i)
    face_index[std::size_t(net.faces[i])] = i;
  std::vector<Chart_point> chart(map.location.size());
  for(std::size_t v = 0; v < chart.size(); ++v)
  {
    Mesh_point p;
    p.face = face_index[std::size_t(map.location[v].first)];
    for(int k = 0; k < 3; ++k)
      p.barycentric[std::size_t(k)] = map.location[v].second[std::size_t(k)];
    chart[v] = net.locator.locate(p);
  }
  return chart;
}

/// The valence of an interior extraordinary point within `reach` of `p` on the surface, or 0. On
/// genus >= 2 these are the zeros of the form, where the worst normal cells of eight lie (design
/// notes).
template <typename GeomTraits>
int extraordinary_point_valence_near(const T_spline_surface<GeomTraits>& surface, const typename GeomTraits::Point_3& p,
                                     double reach)
{
  const Rectangle_complex& complex = surface.complex();
  for(std::size_t i : complex.extraordinary_points())
  {
    const Rectangle_complex::Layout_vertex& v = complex.layout_vertices()[i];
    if(v.on_boundary || v.incidences.empty())
      continue;
    const Rectangle_complex::Incidence& at = v.incidences.front();
    const auto q = surface.point(at.rectangle, double(at.point[0]) * surface.unit(), double(at.point[1]) * surface.unit());
    if(CGAL::to_double(CGAL::squared_distance(p, q)) <= reach * reach)
      return v.valence;
  }
  return 0;
}

inline double distance_between(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/// compute_conformal_net() of `mesh` at the report's position tolerance, timed as the stage
/// "layout" of `visitor`, its times added to `report`.
template <typename Mesh>
Conformal_net<Mesh> timed_conformal_net(const Mesh& mesh, Default_fitting_visitor& visitor, Fitting_report& report)
{
  Stage_scope<Default_fitting_visitor> stage(visitor, "layout");
  Conformal_net<Mesh> net = compute_conformal_net(mesh, parameters::position_tolerance(report.position_tolerance));
  stage.finish();
  report.add_timing("parameterization", net.structure_seconds);
  report.add_timing("layout", net.figures.seconds);
  return net;
}

/// Whether a failed conformal structure is due to the mesh's geometry rather than to a stage:
/// no candidate form fits a layout, the conformal factor collapses (long protrusions) or a face
/// has no area. Such meshes are refused as not supported (exit 2), not reported as our failure.
inline bool layout_failure_is_the_inputs(const Conformal_status& status)
{
  return status.code == Conformal_status::NO_ADMISSIBLE_FORM || status.code == Conformal_status::COLLAPSED ||
         status.code == Conformal_status::DEGENERATE_FACE;
}

/// "(x, y, z)" with enough significant digits to tell apart points 0.1% of `diagonal` apart,
/// wherever the mesh lies (a part placed a million units from the origin still gets a usable place).
inline std::string point_text(double x, double y, double z, double diagonal)
{
  const double largest = (std::max)({std::abs(x), std::abs(y), std::abs(z)});
  int digits = 3;
  if(diagonal > 0 && largest > diagonal && std::isfinite(largest))
    digits += int(std::ceil(std::log10(largest / diagonal)));
  std::ostringstream out;
  out.precision((std::min)(digits, 17));
  out << "(" << x << ", " << y << ", " << z << ")";
  return out.str();
}

/// When the position tolerance was missed: the spikes of the mesh higher than it (a smooth
/// surface within the tolerance of such a tip bends as steeply as the spike, against the normal
/// tolerance), and whether the largest distance is at one of them. Empty without such spikes.
inline std::string spike_explanation(const Mesh_faceting& faceting, const Fitting_error& e, double position_tolerance)
{
  std::size_t high = 0;
  for(const Mesh_faceting::Spike& s : faceting.highest_spikes)
    high += s.height > position_tolerance ? 1 : 0;
  if(high == 0)
    return std::string();
  const Mesh_faceting::Spike& top = faceting.highest_spikes.front();
  std::ostringstream out;
  out.precision(3);
  out << "; the mesh has " << faceting.spikes << " spike" << (faceting.spikes == 1 ? "" : "s")
      << " (vertices standing steeply out of the plane of their neighbours), " << high
      << (high == faceting.highest_spikes.size() && high < faceting.spikes ? " or more" : "")
      << " of them higher than the tolerance, the highest " << 100 * top.height << "% of the diagonal at "
      << point_text(top.point[0], top.point[1], top.point[2], e.bbox_diagonal);
  // The largest distance at a spike: within the spike's height of its tip.
  for(const Mesh_faceting::Spike& s : faceting.highest_spikes)
  {
    const auto& p = e.worst_mesh_sample.point;
    const double d = distance_between(p, s.point);
    if(e.relative_max_distance_mesh_to_surface > position_tolerance && d <= s.height * e.bbox_diagonal)
    {
      out << "; the largest distance is at the spike at " << point_text(s.point[0], s.point[1], s.point[2], e.bbox_diagonal);
      break;
    }
  }
  out << ": a smooth surface follows a spike only by bending as steeply as it does, against the normal tolerance; "
      << "smooth or remove the spikes (tspline_fit --flatten-spikes, or the named parameter flatten_spikes of "
      << "read_and_check_mesh()), or loosen the position tolerance";
  return out.str();
}

/// When the farthest mesh sample (the largest distance being mesh to surface) lies at a kink of
/// the mesh's border (within the longer of the kink's border edges): that kink and how many there
/// are. Empty otherwise.
inline std::string boundary_kink_explanation(const Mesh_faceting& faceting, const Fitting_error& e)
{
  const auto& p = e.worst_mesh_sample.point;
  for(const Mesh_faceting::Boundary_kink& k : faceting.sharpest_boundary_kinks)
  {
    const double d = distance_between(p, k.point);
    if(e.largest_distance_is_surface_to_mesh() || d > k.length * e.bbox_diagonal)
      continue;
    std::ostringstream out;
    out.precision(3);
    out << "; there the mesh's boundary turns back at a kink at " << point_text(k.point[0], k.point[1], k.point[2], e.bbox_diagonal)
        << ", by " << k.turn_degrees()
        << " degrees over an edge shorter than half the median edge (the mesh has " << faceting.boundary_kinks
        << " such kink" << (faceting.boundary_kinks == 1 ? "" : "s") << "): the surface's edge is a smooth curve "
        << "through the boundary and follows such a hook only with cells smaller than the faces; smooth the boundary "
        << "there, or loosen the position tolerance";
    return out.str();
  }
  return std::string();
}

/// When a tolerance was missed: where the largest distance is, whether the mesh's own facets
/// (Fitting_report::faceting) explain it, and where the worst normal cell is, how large, how many
/// mesh samples are nearest to it and whether an extraordinary point is next to it. Empty when
/// both tolerances were met.
template <typename GeomTraits>
std::string tolerance_miss_explanation(const Fitting_report& report, const T_spline_surface<GeomTraits>& surface)
{
  const Fitting_error& e = report.error;
  std::ostringstream out;
  out.precision(3);
  if(e.relative_Hausdorff_distance > report.position_tolerance)
  {
    // Where the largest distance is, and how many mesh samples hold the cell there.
    const bool surface_side = e.largest_distance_is_surface_to_mesh();
    const Fitting_error::Point& p = e.largest_distance_point();
    const std::size_t cell = surface_side ? e.worst_surface_sample.patch : e.worst_mesh_sample.patch;
    out << "; the largest distance (" << 100 * e.relative_Hausdorff_distance << "% of the diagonal, "
        << (surface_side ? "surface to mesh" : "mesh to surface") << ") is at " << point_text(p[0], p[1], p[2], e.bbox_diagonal);
    if(cell < e.patches.size())
      out << ", on a cell nearest to " << e.patches[cell].mesh_samples << " mesh samples";
  }
  // Only when the surface is not already closer than that floor: the estimate takes the vertex
  // normals for the smooth surface's, which overstates the bow of edges along a sharp edge.
  if(e.relative_Hausdorff_distance > report.position_tolerance && report.faceting &&
     report.faceting->sagitta_max >= 2 * report.position_tolerance &&
     e.relative_Hausdorff_distance >= 0.5 * report.faceting->sagitta_max)
    out << "; the mesh is coarse for this tolerance: its edges bow up to " << 100 * report.faceting->sagitta_max
        << "% of the diagonal from the smooth surface through their ends, so no smooth surface comes closer than "
        << "about " << 50 * report.faceting->sagitta_max << "% to both their ends and their midpoints: a finer or "
        << "smoother input mesh, or larger tolerances, are needed";
  if(e.relative_Hausdorff_distance > report.position_tolerance && report.faceting)
    out << spike_explanation(*report.faceting, e, report.position_tolerance)
        << boundary_kink_explanation(*report.faceting, e);
  if(e.max_cell_normal_error > report.normal_tolerance && e.worst_normal_cell < surface.number_of_bezier_elements())
  {
    const T_mesh::Element& el = surface.mesh().elements()[e.worst_normal_cell];
    const double x0 = double(el.box.x0) * surface.unit(), x1 = double(el.box.x1) * surface.unit();
    const double y0 = double(el.box.y0) * surface.unit(), y1 = double(el.box.y1) * surface.unit();
    const double u = 0.5 * (x0 + x1), v = 0.5 * (y0 + y1);
    const auto c = surface.point(el.rectangle, u, v);
    out << "; the worst cell (mean normal error " << e.max_cell_normal_error << ") is near "
        << point_text(CGAL::to_double(c.x()), CGAL::to_double(c.y()), CGAL::to_double(c.z()), e.bbox_diagonal);
    // Its size on the surface, and how many mesh samples (vertices, edge midpoints, face
    // centroids) have their nearest surface point on it: none means that the data do not hold
    // the surface there (design notes: slivers between nearly coincident knot lines).
    const double width = std::sqrt(CGAL::to_double(
        CGAL::squared_distance(surface.point(el.rectangle, x0, v), surface.point(el.rectangle, x1, v))));
    const double height = std::sqrt(CGAL::to_double(
        CGAL::squared_distance(surface.point(el.rectangle, u, y0), surface.point(el.rectangle, u, y1))));
    const std::size_t samples =
        e.worst_normal_cell < e.patches.size() ? e.patches[e.worst_normal_cell].mesh_samples : std::size_t(0);
    out << ", " << width << " x " << height << " on the surface, nearest to " << samples << " mesh samples";
    const int valence = extraordinary_point_valence_near(surface, c, 2 * std::max(width, height));
    if(valence > 0)
      out << ", next to an extraordinary point of valence " << valence << " (a zero of the holomorphic form: the "
          << "chart squeezes the mesh there, so few samples hold the surface, and the sectors meet there with C0 only)";
    else if(samples == 0)
      out << " (the cell is smaller than the triangles or folded away from the mesh, as in a sliver between nearly "
          << "coincident knot lines: the data do not hold the surface there)";
    const double deviation =
        e.worst_normal_cell < e.patches.size() ? e.patches[e.worst_normal_cell].mean_facet_deviation : 0.;
    if(deviation > report.normal_tolerance)
      out << "; there the mesh's own faces turn by " << deviation << " on average from its vertex normals, against "
          << "which the tolerance is measured: the mesh is crumpled or sharply bent at the scale of its faces, where its "
          << "positions and its normals disagree (repair the mesh there, or loosen the normal tolerance)";
    if(report.result && report.result->cells_over_normal_tolerance > 1)
      out << "; " << report.result->cells_over_normal_tolerance << " cells miss the normal tolerance, "
          << report.result->crumpled_cells_over_normal_tolerance << " of them where the mesh's faces turn by more "
          << "than it from its normals";
  }
  return out.str();
}

/// fit_T_spline() on a mesh of several connected components: `fit_one(part, surface, tolerance)`
/// converts one component at the given relative position tolerance. `report` holds the facts of
/// the whole input and receives the merged outcome, the reports of the components in
/// `report.components`.
template <typename TriangleMesh, typename GeomTraits, typename NamedParameters, typename Fit_one>
Fitting_report fit_T_spline_per_component(const TriangleMesh& mesh, T_spline_surface<GeomTraits>& surface,
                                          const NamedParameters& np, Fitting_report report, Fit_one fit_one)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef CGAL::Surface_mesh<typename GeomTraits::Point_3> Part;
  std::vector<Part> parts;
  std::vector<std::vector<std::size_t> > input_vertex;
  split_connected_components(mesh,
                             choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                              get_const_property_map(CGAL::vertex_point, mesh)),
                             CGAL::get_initialized_vertex_index_map(mesh, np), parts, input_vertex);
  const std::size_t n = parts.size();
  const double diagonal = report.input.bbox_diagonal;
  std::vector<T_spline_surface<GeomTraits> > surfaces(n);
  std::vector<const T_spline_surface<GeomTraits>*> joined;
  std::vector<Result_summary> summaries;
  std::vector<double> diagonals;
  std::vector<std::string> misses;
  Layout_summary layout;
  layout.method = "per component";
  layout.valid = true;
  layout.details = Json::array();
  for(std::size_t k = 0; k < n; ++k)
  {
    const std::string name = component_name(k, n, parts[k].number_of_vertices());
    const double part_diagonal = report.input.components[k].bbox_diagonal;
    const double scale = part_diagonal > 0 ? diagonal / part_diagonal : 1.;
    report.components.push_back(fit_one(parts[k], surfaces[k], report.position_tolerance * scale));
    Fitting_report& part = report.components.back();
    for(const auto& t : part.timings_s)
      report.add_timing(t.first, t.second);
    if(part.status == Fitting_report::UNSUPPORTED_INPUT || part.status == Fitting_report::FAILED || !part.result)
    {
      report.status = part.status == Fitting_report::UNSUPPORTED_INPUT ? part.status : Fitting_report::FAILED;
      report.message = name + ": " + part.message;
      return report;
    }
    if(part.layout)
    {
      layout.patches += part.layout->patches;
      layout.zero_points += part.layout->zero_points;
      layout.zero_multiplicity_sum += part.layout->zero_multiplicity_sum;
      layout.extraordinary_points += part.layout->extraordinary_points;
      layout.valid = layout.valid && part.layout->valid;
      layout.details.push_back(Json(part.layout->method));
    }
    joined.push_back(&surfaces[k]);
    summaries.push_back(*part.result);
    diagonals.push_back(part_diagonal);
    if(part.status != Fitting_report::CONVERGED)
      misses.push_back(name + ": " + part.message);
  }
  const Check_result united = disjoint_union(joined, surface);
  if(!united)
  {
    report.status = Fitting_report::FAILED;
    report.message = "the surfaces of the components could not be joined: " + united.message;
    return report;
  }
  std::vector<const Fitting_error*> errors; // taken now: report.components no longer grows
  for(const Fitting_report& part : report.components)
    errors.push_back(&part.error);
  report.layout = layout;
  report.result = merge_component_summaries(summaries, diagonals, diagonal);
  report.error = merge_component_errors(errors, input_vertex, num_vertices(mesh), diagonal);
  report.notes.push_back("the input has " + std::to_string(n) + " connected components; each was converted on its "
                         "own (its own layout and fit, the position tolerance in model units of the whole input) and "
                         "the surfaces were joined into one, with one shell per component in STEP and IGES");
  std::string message;
  for(const std::string& m : misses)
    message += (message.empty() ? "" : "; ") + m;
  report.status = misses.empty() ? Fitting_report::CONVERGED : Fitting_report::NOT_CONVERGED;
  report.message = message;
  return report;
}

// fit_T_spline(); with `split` false (a component already split off), one component only, and
// with `refine` false (a refined copy already), no further refinement, so that neither call
// instantiates itself again.
template <bool split, bool refine, typename TriangleMesh, typename GeomTraits, typename NamedParameters>
Fitting_report fit_T_spline_impl(const TriangleMesh& mesh, T_spline_surface<GeomTraits>& surface,
                                 const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using parameters::get_parameter_reference;
  typedef typename CGAL::internal_np::Lookup_named_param_def<CGAL::internal_np::visitor_t, NamedParameters,
                                                             Default_fitting_visitor>::reference Visitor;
  typedef typename GeomTraits::Point_3 Point_3;
  typedef CGAL::Surface_mesh<Point_3> Work_mesh;

  Default_fitting_visitor default_visitor;
  Visitor visitor = choose_parameter(get_parameter_reference(np, CGAL::internal_np::visitor), default_visitor);
  Fitting_report report;
  report.position_tolerance =
      choose_parameter(get_parameter(np, internal_np::position_tolerance), parameters::default_position_tolerance);
  report.normal_tolerance =
      choose_parameter(get_parameter(np, internal_np::normal_tolerance), parameters::default_normal_tolerance);
  const std::size_t threshold = choose_parameter(get_parameter(np, internal_np::thinning_threshold),
                                                 default_thinning_threshold);
  const std::size_t target = choose_parameter(get_parameter(np, internal_np::thinning_target), default_thinning_target);
  auto stop = [&](Fitting_report::Status status, const std::string& why) {
    report.status = status;
    report.message = why;
    return report;
  };

  {
    internal::Stage_scope<Default_fitting_visitor> stage(visitor, "topology");
    compute_topology_facts(mesh, report.input, np);
    report.faceting = mesh_faceting(mesh, np);
    report.add_timing("topology", stage.finish());
  }
  const std::string unsupported = unsupported_topology(report.input);
  if(!unsupported.empty())
    return stop(Fitting_report::UNSUPPORTED_INPUT, unsupported);
  if(report.input.components.size() > 1)
  {
    if constexpr(split)
      return internal::fit_T_spline_per_component(
          mesh, surface, np, report,
          [&](const Work_mesh& part, T_spline_surface<GeomTraits>& part_surface, double tolerance) {
            // The part's own maps replace any the caller gave for `mesh`.
            const Named_function_parameters<double, internal_np::position_tolerance_t, NamedParameters> at(tolerance,
                                                                                                          np);
            return fit_T_spline_impl<false, refine>(part, part_surface,
                                            at.vertex_point_map(get(CGAL::vertex_point, part))
                                                .vertex_index_map(get(CGAL::vertex_index, part))
                                                .face_index_map(get(CGAL::face_index, part)));
          });
    else
      return stop(Fitting_report::FAILED, "a split-off component has several components");
  }
  const std::size_t border = internal::border_halfedge_count(mesh);
  if(report.input.components.front().boundary_loops == 1 && border < internal::rectangle_map_boundary_vertices)
    return stop(Fitting_report::UNSUPPORTED_INPUT,
                "the disk's boundary has only " + std::to_string(border) + " vertices and its rectangle map needs " +
                std::to_string(internal::rectangle_map_boundary_vertices) + ", one per corner: split a boundary edge "
                "at its midpoint (check_and_repair_mesh() does so), which leaves the geometry as it is");

  // The parameterization runs on a Surface_mesh copy; copy_face_graph numbers its vertices in its
  // own order, so `work_vertex` takes a vertex index of `mesh` to the index of its copy.
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  Work_mesh work;
  std::vector<std::size_t> work_vertex(num_vertices(mesh));
  {
    const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                      get_const_property_map(CGAL::vertex_point, mesh));
    const auto vim = CGAL::get_initialized_vertex_index_map(mesh, np);
    std::vector<std::pair<vertex_descriptor, typename Work_mesh::Vertex_index> > copies;
    CGAL::copy_face_graph(mesh, work,
                          CGAL::parameters::vertex_point_map(vpm).vertex_to_vertex_output_iterator(std::back_inserter(copies)));
    for(const auto& c : copies)
      work_vertex[get(vim, c.first)] = std::size_t(c.second);
  }
  const bool thin = work.number_of_vertices() > threshold && target < work.number_of_vertices();
  // The mesh the layout is computed on: `work`, or a thinned or remeshed copy of it; then
  // `copied` holds where the vertices of `work` lie on that copy.
  Work_mesh thinned, remeshed;
  Mesh_correspondence<Point_3> copied;
  const Work_mesh* parameterized = &work;
  if(thin)
  {
    internal::Stage_scope<Default_fitting_visitor> stage(visitor, "thinning");
    copied = thin_mesh(work, target, thinned);
    parameterized = &thinned;
    report.add_timing("thinning", stage.finish());
    report.notes.push_back("the parameterization used a Garland-Heckbert thinned copy of " +
                           std::to_string(thinned.number_of_vertices()) + " vertices (input above " +
                           std::to_string(threshold) + "); the fit and the measurement use the full input");
  }

  Conformal_net<Work_mesh> net = internal::timed_conformal_net(*parameterized, visitor, report);
  // The mesh's own triangles give no layout: convert instead its copy refined within the faces
  // (the same surface); on that copy, or on a thinned input, lay out a remeshed copy instead.
  const bool remesh = !net.is_valid() &&
                      internal::remeshing_may_help(net.status, report.input.components.front().genus) &&
                      choose_parameter(get_parameter(np, internal_np::parameterization_remeshing), true);
  auto fit_on_refined_copy = [&](const std::string& lead, double to_beat) {
    if constexpr(refine)
      return internal::fit_on_refined_copy(
          work, work_vertex, lead, to_beat, target, report, surface, np, visitor,
          [](const Work_mesh& refined, T_spline_surface<GeomTraits>& refined_surface, const auto& refined_np) {
            return fit_T_spline_impl<false, false>(refined, refined_surface, refined_np);
          });
    return std::string("a copy is not refined again");
  };
  if(refine && remesh && !thin)
  {
    report.layout = summarize_layout(net);
    const std::string why = net.failure_reason();
    const std::string failed =
        fit_on_refined_copy(internal::own_layout_failure(why), std::numeric_limits<double>::infinity());
    if(!failed.empty())
      return stop(Fitting_report::UNSUPPORTED_INPUT, internal::layout_refusal(why + "; " + failed));
    return report;
  }
  std::string not_remeshed; // why the input was not remeshed for the layout
  if(remesh)
  {
    const std::size_t vertices =
        (std::min)((std::max)(std::size_t(work.number_of_vertices()), default_remeshing_vertices), target);
    const double length = remeshing_edge_length(work, vertices);
    not_remeshed = remeshing_refusal(work, length);
    Conformal_net<Work_mesh> retry;
    Mesh_correspondence<Point_3> located;
    if(not_remeshed.empty())
    {
      internal::Stage_scope<Default_fitting_visitor> stage(visitor, "remeshing");
      located = remesh_for_parameterization(work, length, remeshed);
      report.add_timing("remeshing", stage.finish());
    }
    if(not_remeshed.empty() && internal::kept_topology(remeshed, report.input.components.front()))
      retry = internal::timed_conformal_net(remeshed, visitor, report);
    if(retry.is_valid())
    {
      report.notes.push_back(internal::own_layout_failure(net.failure_reason()) +
                             "; the parameterization used an isotropically remeshed copy of " +
                             std::to_string(remeshed.number_of_vertices()) +
                             " vertices; the fit and the measurement use the input");
      net = std::move(retry);
      copied = std::move(located);
      parameterized = &remeshed;
    }
  }
  report.layout = summarize_layout(net);
  if(!net.is_valid())
  {
    const std::string why =
        net.failure_reason() + (not_remeshed.empty() ? std::string() : "; it is not remeshed: " + not_remeshed);
    if(internal::layout_failure_is_the_inputs(net.status))
      return stop(Fitting_report::UNSUPPORTED_INPUT, internal::layout_refusal(why));
    return stop(Fitting_report::FAILED, "the conformal net failed: " + why);
  }
  // The preferred layout first; a valid alternative (genus >= 2) when no initial T-mesh could be
  // built on it (its closure may not stay local).
  std::vector<const Conformal_net<Work_mesh>*> layouts{&net};
  for(const Conformal_net<Work_mesh>& a : net.alternatives)
    if(a.is_valid())
      layouts.push_back(&a);
  Fitting_result fit;
  std::string refused;
  for(const Conformal_net<Work_mesh>* layout : layouts)
  {
    const std::vector<Chart_point> work_chart =
        parameterized != &work ? internal::transfer_chart(*layout, copied) : layout->chart;
    std::vector<Chart_point> chart(work_vertex.size());
    for(std::size_t v = 0; v < chart.size(); ++v)
      chart[v] = work_chart[work_vertex[v]];
    fit = fit_T_spline_on_layout(mesh, layout->complex, chart, surface, np);
    if(!fit.rounds.empty())
    {
      if(layout != &net)
      {
        report.layout = summarize_layout(*layout);
        report.notes.push_back(refused + "; the " + layout->method + " layout was used");
      }
      break;
    }
    refused += (refused.empty() ? "" : "; ") + ("the " + layout->method + " layout carries no fit: " + fit.message);
  }
  report.add_timing("fitting", fit.seconds);
  report.rounds = fit.rounds;
  report.result = fit.summary(report.normal_tolerance);
  report.error = fit.error;
  if(fit.rounds.empty())
    return stop(Fitting_report::FAILED, layouts.size() > 1 ? refused : "the fit failed: " + fit.message);
  std::string crossing;
  if(!surface.mesh().is_analysis_suitable(&crossing))
    report.notes.push_back("the T-mesh is not analysis-suitable (" + crossing +
                           "): extensions of crease ends cross there, and the closure never moves a crease end, so the "
                           "blending functions may not sum to one nearby; the surface is still exact (Bezier extraction) "
                           "and measured as it is");
  if(fit.eased_zeros > 0)
    report.notes.push_back("the chart points near the " + std::to_string(fit.eased_zeros) +
                           " zeros of the form were moved radially before the fit, so that the surface has bounded "
                           "derivatives there and the samples are not squeezed (the layout does not change)");
  if(fit.eased_boundary_vertices > 0)
    report.notes.push_back("the chart points near " + std::to_string(fit.eased_boundary_vertices) +
                           " sharp boundary vertices (corners and ears narrower than the chart's angle at them) were "
                           "moved radially before the fit, so that the samples there are not squeezed");
  report.notes.push_back("fit: " + std::to_string(fit.rounds.size()) + " rounds from " +
                         std::to_string(fit.initial_control_points) + " control points" +
                         (fit.message.empty() ? std::string() : "; " + fit.message));
  if(fit.converged)
    return stop(Fitting_report::CONVERGED, fit.message);
  report.status = Fitting_report::NOT_CONVERGED;
  report.message = fit.message + internal::tolerance_miss_explanation(report, surface);
  // The position tolerance missed: the copy refined within the faces is tried, and kept if it is
  // better by the rule that picks the best surface of a fit (face_scan's copy comes closer but
  // folds a cell).
  if(refine && !thin && internal::refinement_may_help_fit(report, work.number_of_vertices(), target) &&
     choose_parameter(get_parameter(np, internal_np::parameterization_remeshing), true))
  {
    const double distance = internal::largest_distance(report);
    const std::string lead =
        "the fit on the input's own triangles ended " + internal::percent_of_diagonal(distance) + " from it";
    const std::string failed = fit_on_refined_copy(lead, 0.99 * internal::miss_score(report));
    if(!failed.empty())
      report.notes.push_back(lead + "; " + failed + "; the fit on the input was kept");
  }
  return report;
}

} // namespace internal

/// Converts `mesh` into `surface`: the T-spline with as few control points as the fit finds that
/// meets both tolerances against `mesh`, as measured by measure_fitting_error(). Returns the
/// report of DESIGN section 1; `report.status` says whether the surface converged, did not
/// (best surface kept), or why there is none (unsupported topology, failed stage).
///
/// An input of several connected components is converted one component at a time, at the same
/// position tolerance in model units, and `surface` is their disjoint union (one shell per component
/// in STEP and IGES); `report.components` holds the report of each, and `max_control_points`
/// applies to each.
///
/// When the mesh's own triangles give no layout (slivers and fans of CAD exports fold every
/// candidate form), a copy refined within its faces (refine_within_faces(): the same surface, at
/// least `default_remeshing_vertices` vertices) replaces it for the layout, the fit and the
/// measurement, and if that copy has no layout either, the layout is computed on an isotropically
/// remeshed copy of it (remesh_for_parameterization()). The report says so in its notes and
/// describes the input; the refined surface is kept only if the CAD writers accept it and it is
/// within 5 times the position tolerance, else the input is refused as before. When the fit on the
/// input's own triangles misses the position tolerance, and the copy would have at least twice
/// its vertices, the copy is converted too and kept if it is
/// better (the product of the factors by which it misses the tolerances). Genus above
/// `remeshing_max_genus` is not remeshed.
///
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles, with outward oriented
///         components (read_and_check_mesh() gives such meshes)
/// \tparam GeomTraits the kernel of the surface
/// \param mesh the input
/// \param surface receives the converged surface, or the best one found
/// \param np named parameters: `position_tolerance`, `normal_tolerance`, `max_control_points`,
///        `visitor`, `thinning_threshold` (default `default_thinning_threshold`: meshes with more
///        vertices are parameterized on a Garland-Heckbert thinned copy, the fit and the measurement
///        always use `mesh`), `thinning_target` (default `default_thinning_target`),
///        `parameterization_remeshing` (default true: the remeshings above), the parameters
///        of compute_conformal_net() and of fit_T_spline_on_layout(), `vertex_point_map`, `geom_traits`
template <typename TriangleMesh, typename GeomTraits, typename NamedParameters = parameters::Default_named_parameters>
Fitting_report fit_T_spline(const TriangleMesh& mesh, T_spline_surface<GeomTraits>& surface,
                            const NamedParameters& np = parameters::default_values())
{
  return internal::fit_T_spline_impl<true, true>(mesh, surface, np);
}

} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_CONVERT_MESH_H
