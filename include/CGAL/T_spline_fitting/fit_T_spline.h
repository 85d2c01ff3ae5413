// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The fitting stage (DESIGN section 7, paper sections 5-6): a T-spline on a given layout that
// meets the position and normal tolerances against a mesh whose vertices have chart points.
// Initial T-mesh sized on the surface, then rounds of global least squares (IRLS on the paper's
// derivative weights, thin-plate regularised) and local 4-way refinement of the worst elements,
// until the honest two-sided measurement (measure_fitting_error) accepts the surface.

#ifndef CGAL_T_SPLINE_FITTING_FIT_T_SPLINE_H
#define CGAL_T_SPLINE_FITTING_FIT_T_SPLINE_H

#include <CGAL/T_spline_fitting/Chart_point.h>
#include <CGAL/T_spline_fitting/Fitting_result.h>
#include <CGAL/T_spline_fitting/Fitting_visitor.h>
#include <CGAL/T_spline_fitting/Rectangle_complex.h>
#include <CGAL/T_spline_fitting/T_spline_surface.h>
#include <CGAL/T_spline_fitting/bezier_patch_complex_from_T_spline.h>
#include <CGAL/T_spline_fitting/internal/Fitting_problem.h>
#include <CGAL/T_spline_fitting/internal/Fitting_samples.h>
#include <CGAL/T_spline_fitting/internal/estimate_element_errors.h>
#include <CGAL/T_spline_fitting/internal/directional_refinement.h>
#include <CGAL/T_spline_fitting/internal/distance_corrections.h>
#include <CGAL/T_spline_fitting/internal/ease_chart_at_zeros.h>
#include <CGAL/T_spline_fitting/internal/fit_control_points.h>
#include <CGAL/T_spline_fitting/internal/fold_corrections.h>
#include <CGAL/T_spline_fitting/internal/initial_T_mesh.h>
#include <CGAL/T_spline_fitting/internal/predicted_T_mesh.h>
#include <CGAL/T_spline_fitting/internal/refinement_marking.h>
#include <CGAL/T_spline_fitting/measure_fitting_error.h>
#include <CGAL/T_spline_fitting/named_parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <iomanip>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {

/// Fits `surface` on the layout `complex` to `mesh`, whose vertex of index i (by the vertex index
/// map) lies at `chart[i]`. On return `surface` is the converged surface, or the best one found
/// when the fit stops early (within the position tolerance if any measured surface was, then the
/// smallest product of the factors by which the tolerances are missed);
/// the result says which, with the honest measurement of the returned surface.
///
/// Data of the fit: every vertex at its chart point (position, weighted by its area), the midpoint
/// of every boundary edge at the midpoint of its ends' chart points, and every face at its flat
/// centroid (derivative targets X_u, X_v from the Jacobian of its chart triangle, and a position
/// weighted by `centroid_weight` times its area when that is positive).
/// A face whose corners lie in several rectangles is expressed in one rectangle's chart through
/// the gluing maps; faces that cannot be (more than two sides apart), whose chart triangle is
/// degenerate, or flipped against the face, give no derivative target (counted in the result).
///
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
/// \tparam GeomTraits the kernel of the surface
/// \tparam NamedParameters a sequence of named parameters
/// \param mesh the mesh to fit, outward oriented
/// \param complex a finalized layout; the surface is built on it
/// \param chart one chart point per vertex, in the orientation of the mesh's faces
/// \param surface receives the fitted T-spline
/// \param np an optional sequence of named parameters among the ones listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{position_tolerance}
///     \cgalParamDescription{the largest two-sided distance between mesh and surface, relative to the
///                           diagonal of the mesh's bounding box}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.002}
///   \cgalParamNEnd
///   \cgalParamNBegin{normal_tolerance}
///     \cgalParamDescription{the largest per-element mean of |n_mesh - n_S| (unit normals)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.1}
///   \cgalParamNEnd
///   \cgalParamNBegin{max_control_points}
///     \cgalParamDescription{the fit never refines beyond this many control points; when the tolerances
///                           are not met within it, `converged` is false and the best surface is kept}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{200000}
///   \cgalParamNEnd
///   \cgalParamNBegin{visitor}
///     \cgalParamDescription{told when the stage "fitting" starts and ends and how far it is;
///                           `progress()` returning false stops the fit after the current round}
///     \cgalParamType{a class derived from `Default_fitting_visitor` (pass `std::ref(v)` to keep your object)}
///     \cgalParamDefault{`Default_fitting_visitor()`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `mesh`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///                    as key type and `%Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{the traits of the honest measurement (see measure_fitting_error())}
///     \cgalParamDefault{a \cgal kernel deduced from the point type}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the numbering of the vertices that `chart` follows}
///     \cgalParamDefault{the internal vertex index map of `mesh`, or an initialized dynamic one}
///   \cgalParamNEnd
///   \cgalParamNBegin{derivative_weight}
///     \cgalParamDescription{expert: L0 of the paper's derivative weight lambda = L0 exp(-E^2 / h^2)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.1}
///   \cgalParamNEnd
///   \cgalParamNBegin{smoothing_weight}
///     \cgalParamDescription{expert: the smoothing length of the thin-plate term in local vertex spacings
///                           (mu = (c d)^4, see internal/fit_control_points.h); 0 switches it off}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.3}
///   \cgalParamNEnd
///   \cgalParamNBegin{centroid_weight}
///     \cgalParamDescription{expert: the weight of a face centroid's position sample, per unit of face area
///                           (a vertex's is its area, a third of its faces'); 0 fits the vertices only.
///                           0.25 brings coarse meshes closer (camel_head, rocker_arm, knot) but
///                           worsens the normals on a chart carried over from a thinned mesh}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0}
///   \cgalParamNEnd
///   \cgalParamNBegin{ease_chart_at_zeros}
///     \cgalParamDescription{expert: whether the chart points near every interior EP of valence > 4 (the
///                           zeros of the form), and near every boundary vertex sharper than the chart's
///                           angle there, are moved radially so that the surface has bounded
///                           derivatives there and the samples are not squeezed
///                           (internal/ease_chart_at_zeros.h); the layout and the spline space do not change}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{true}
///   \cgalParamNEnd
///   \cgalParamNBegin{reweighting_iterations}
///     \cgalParamDescription{expert: the most IRLS solves of one global step}
///     \cgalParamType{`int`}
///     \cgalParamDefault{3}
///   \cgalParamNEnd
///   \cgalParamNBegin{distance_correction_weight}
///     \cgalParamDescription{expert: after every honest measurement that misses the position tolerance, the
///                           farthest mesh sample and the farthest surface point of every patch beyond it become
///                           position samples of the next fits (internal/distance_corrections.h), each
///                           weighted this many mean vertex areas; 0 switches them off}
///     \cgalParamType{`double`}
///     \cgalParamDefault{1}
///   \cgalParamNEnd
///   \cgalParamNBegin{fold_stiffness}
///     \cgalParamDescription{expert: after every honest measurement, the element of every patch whose mean normal error
///                           is above 1 (folded, or standing across the mesh) where the mesh is not crumpled itself
///                           gets its thin-plate weight multiplied by this factor in the next fits, unless more than
///                           1% of the patches are folded (internal/fold_corrections.h); 1 switches it off}
///     \cgalParamType{`double`}
///     \cgalParamDefault{1e6}
///   \cgalParamNEnd
///   \cgalParamNBegin{refinement_fraction}
///     \cgalParamDescription{expert: the share of the elements above the target refined per round (worst first)}
///     \cgalParamType{`double` in (0, 1]}
///     \cgalParamDefault{0.5}
///   \cgalParamNEnd
///   \cgalParamNBegin{tolerance_margin}
///     \cgalParamDescription{expert: elements are marked against this fraction of the tolerances}
///     \cgalParamType{`double` in (0, 1]}
///     \cgalParamDefault{0.9}
///   \cgalParamNEnd
///   \cgalParamNBegin{estimate_between_measurements}
///     \cgalParamDescription{expert: mark from a cheap estimate on the samples and measure honestly only when
///                           it finds nothing left to refine (else measure honestly every round)}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{true}
///   \cgalParamNEnd
///   \cgalParamNBegin{initial_size_factor}
///     \cgalParamDescription{expert: larger values make the initial T-mesh coarser (a cell is split while
///                           theta^3 s exceeds this factor times the tolerance, see internal/initial_T_mesh.h)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{1}
///   \cgalParamNEnd
///   \cgalParamNBegin{samples_per_patch}
///     \cgalParamDescription{the grid of the honest measurement (see measure_fitting_error())}
///     \cgalParamDefault{8}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename TriangleMesh, typename GeomTraits, typename NamedParameters = parameters::Default_named_parameters>
Fitting_result fit_T_spline_on_layout(const TriangleMesh& mesh, const Rectangle_complex& complex,
                                      const std::vector<Chart_point>& chart, T_spline_surface<GeomTraits>& surface,
                                      const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using parameters::get_parameter_reference;
  typedef T_spline_surface<GeomTraits> Surface;
  typedef typename CGAL::internal_np::Lookup_named_param_def<CGAL::internal_np::visitor_t, NamedParameters,
                                                             Default_fitting_visitor>::reference Visitor;
  const auto start = std::chrono::steady_clock::now();
  auto seconds_since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };

  const double position_tolerance = choose_parameter(get_parameter(np, internal_np::position_tolerance),
                                                     parameters::default_position_tolerance);
  const double normal_tolerance =
      choose_parameter(get_parameter(np, internal_np::normal_tolerance), parameters::default_normal_tolerance);
  const std::size_t max_control_points =
      choose_parameter(get_parameter(np, internal_np::max_control_points), parameters::default_max_control_points);
  const double fraction = choose_parameter(get_parameter(np, internal_np::refinement_fraction), 0.5);
  const double margin = choose_parameter(get_parameter(np, internal_np::tolerance_margin), 0.9);
  bool estimating = choose_parameter(get_parameter(np, internal_np::estimate_between_measurements), true);
  const int max_stagnant_rounds = 8;
  const bool predict = choose_parameter(get_parameter(np, internal_np::predict_initial_mesh), true);
  const bool directional = choose_parameter(get_parameter(np, internal_np::directional_refinement), true);
  internal::Global_fit_options global;
  global.derivative_weight = choose_parameter(get_parameter(np, internal_np::derivative_weight), 0.1);
  global.smoothing = choose_parameter(get_parameter(np, internal_np::smoothing_weight), global.smoothing);
  global.iterations = choose_parameter(get_parameter(np, internal_np::reweighting_iterations), 3);
  Default_fitting_visitor default_visitor;
  Visitor visitor = choose_parameter(get_parameter_reference(np, CGAL::internal_np::visitor), default_visitor);
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, mesh));
  const auto vim = CGAL::get_initialized_vertex_index_map(mesh, np);

  Fitting_result result;
  internal::Stage_scope<Default_fitting_visitor> stage(visitor, "fitting");
  auto fail = [&](const std::string& why) {
    result.message = why;
    result.seconds = seconds_since(start);
    return result;
  };
  if(!complex.is_finalized())
    return fail("the rectangle complex is not finalized");
  if(chart.size() != num_vertices(mesh))
    return fail("the chart has " + std::to_string(chart.size()) + " points for " + std::to_string(num_vertices(mesh)) +
                " vertices");
  if(!(position_tolerance > 0) || !(normal_tolerance > 0) || !(fraction > 0) || !(margin > 0))
    return fail("the tolerances, the refinement fraction and the tolerance margin must be positive");

  // A twisted torus whose shift is incommensurate with any knot grid is fitted on a sheared chart
  // (internal/initial_T_mesh.h); the surface then lives on the adjusted complex.
  const internal::Commensurate_layout adjusted = internal::commensurate_layout(complex, chart);
  const Rectangle_complex& layout = adjusted.changed ? adjusted.complex : complex;
  const std::vector<Chart_point>& adjusted_chart = adjusted.changed ? adjusted.chart : chart;
  result.chart_shear = adjusted.shear;
  const bool ease = choose_parameter(get_parameter(np, internal_np::ease_chart_at_zeros), true);
  std::vector<Chart_point> layout_chart = adjusted_chart;
  if(ease)
    layout_chart = internal::ease_chart_at_zeros(layout, adjusted_chart, &result.eased_zeros,
                                                 internal::boundary_vertex_angles(mesh, vpm, vim),
                                                 &result.eased_boundary_vertices);
  const double centroid_weight = choose_parameter(get_parameter(np, internal_np::centroid_weight), 0.0);
  internal::Fitting_samples samples =
      internal::make_fitting_samples(mesh, vpm, vim, layout, layout_chart, centroid_weight);
  result.faces_without_derivative_target = samples.faces - samples.tangents.size();
  // A distance correction weighs as much as a vertex of mean area, times the named parameter.
  const double correction_weight =
      choose_parameter(get_parameter(np, internal_np::distance_correction_weight), 1.0) * samples.mean_vertex_area();
  const internal::Mesh_border_flags border =
      internal::mesh_border_flags(mesh, vim, CGAL::get_initialized_face_index_map(mesh, np));
  if(samples.positions.empty() || !(samples.bbox_diagonal > 0))
    return fail("the mesh has no vertex with a chart point, or all its vertices coincide");
  if(samples.flipped_area > 0.5 * samples.area)
    return fail("most chart triangles are flipped against their faces: the chart reverses the orientation of the mesh");
  const double tolerance = position_tolerance * samples.bbox_diagonal;

  internal::Initial_mesh_options initial;
  initial.tolerance = tolerance;
  initial.max_control_points = max_control_points;
  initial.factor = choose_parameter(get_parameter(np, internal_np::initial_size_factor), predict ? 16.0 : 1.0);
  initial.column_multiple = adjusted.column_multiple;
  T_mesh tmesh;
  const Check_result c = internal::initial_T_mesh(layout, samples, initial, tmesh);
  if(!c)
    return fail(c.message);
  surface = Surface(tmesh);
  internal::Fitting_problem problem;
  problem.fold_stiffness = choose_parameter(get_parameter(np, internal_np::fold_stiffness), 1e6);
  internal::Cell_statistics statistics;
  if(predict)
  {
    // One fit on the coarse mesh tells how large the cells may be (internal/predicted_T_mesh.h).
    // Where a seam's shift is incommensurate with the base grid (genus >= 2 layouts), that grid
    // cannot be closed to analysis-suitability and the fit starts from the initial T-mesh:
    // refining the coarse mesh to the targets instead cost 50% to 75% more control points (design
    // notes, "The predicted first T-mesh").
    problem.set_mesh(surface, samples, statistics);
    const internal::Global_fit_report g = internal::fit_control_points(surface, problem, global);
    if(g.ok)
    {
      const std::vector<double> targets = internal::target_cell_sizes(
          surface.mesh(), internal::estimate_element_errors(surface, problem), margin * tolerance);
      T_mesh predicted;
      if(internal::predicted_T_mesh(surface.mesh(), targets, predicted, adjusted.column_multiple, max_control_points))
        surface = Surface(predicted);
    }
  }
  result.initial_control_points = surface.number_of_control_points();

  // The best honestly measured surface (see `score` below).
  std::optional<Surface> best;
  double best_score = 0;
  bool best_meets_position = false;
  auto measure = [&](Fitting_round& round) {
    const auto t = std::chrono::steady_clock::now();
    Fitting_error e = measure_fitting_error(mesh, make_bezier_patch_complex(surface), np);
    round.measured = true;
    round.position_error = e.relative_Hausdorff_distance;
    round.normal_error = e.max_cell_normal_error;
    round.error_seconds += seconds_since(t);
    // A surface within the position tolerance beats one that is not: the distance is what the
    // user asked for first, and the normal error is often held by defects of the mesh (rocker_arm
    // at 0.2% kept 0.318% / normal 0.60 over 0.176% / 1.09). Then the product of the factors by
    // which each tolerance is missed: when one of them is stuck, the other still decides. Scores
    // within 1% of each other are held by the same places; then the smaller distance in the
    // other direction decides (face_scan at 0.2%: its rim holds 0.70% mesh to surface while
    // the surface side falls from 0.37% to 0.17%).
    const bool meets_position = e.relative_Hausdorff_distance <= position_tolerance;
    const double score = std::max(1.0, e.relative_Hausdorff_distance / position_tolerance) *
                         std::max(1.0, e.max_cell_normal_error / normal_tolerance);
    auto other = [](const Fitting_error& x) {
      return std::min(x.relative_max_distance_mesh_to_surface, x.relative_max_distance_surface_to_mesh);
    };
    const bool better =
        score < 0.99 * best_score || (score <= 1.01 * best_score && other(e) < other(result.error));
    if(!best || (meets_position && !best_meets_position) || (meets_position == best_meets_position && better))
    {
      best = surface;
      best_score = score;
      best_meets_position = meets_position;
      result.error = e;
    }
    return e;
  };

  internal::Marking_options marking;
  marking.distance_target = margin * tolerance;
  marking.normal_target = margin * normal_tolerance;
  marking.fraction = fraction;
  double first_score = 0, best_position_score = 0, best_normal_score = 0, shown_progress = 0;
  int stagnant_rounds = 0;
  // A loop whose control points grow this many times over in measured rounds without lowering
  // either missed error has run away (folds and distance corrections feeding each other): it
  // stops early. Rounds judged by the estimate are left out: their best is on another scale than
  // the measurement's, and the knot's control points grow 3.5 times (813 to 2839) from a best
  // that the estimate set on the coarse T-mesh, on the way to its best surface.
  const double max_growth_without_progress = 3;
  std::size_t control_points_at_progress = 0;
  // A loop whose measured distance stays more than twice its best for three measured rounds has
  // run away too (elk: 1.3% at its best, then 3.0%, 5.1% and 3.9% while the control points
  // tripled). Over the nine meshes of the list at 0.2% and 0.1%, no measured round is more than
  // 1.9 times the best before it.
  const double runaway_distance_factor = 2;
  const int max_runaway_rounds = 3;
  double best_measured_distance = HUGE_VAL;
  int runaway_rounds = 0;
  std::optional<Surface> previous; // the surface before a refinement that did not transfer it
  bool last_fit_failed = false;
  std::optional<Surface> last_fitted; // the surface after the last successful global step
  for(std::size_t round_index = 0;; ++round_index)
  {
    Fitting_round round;
    round.control_points = surface.number_of_control_points();
    round.bezier_elements = surface.number_of_bezier_elements();
    auto t = std::chrono::steady_clock::now();
    problem.set_mesh(surface, samples, statistics);
    const internal::Global_fit_report g =
        internal::fit_control_points(surface, problem, global, previous ? &*previous : nullptr);
    previous.reset();
    round.reweightings = g.steps.size();
    round.fit_seconds = seconds_since(t);
    if(!g.ok)
    {
      // The surface was not fitted: the last fitted one is measured and kept instead (if any).
      result.rounds.push_back(round);
      result.message = g.message;
      if(last_fitted)
        surface = *last_fitted; // the last fitted surface, measured below
      else
        last_fit_failed = true;
      break;
    }
    last_fitted = surface;
    std::vector<double> resolution(surface.number_of_bezier_elements());
    for(std::size_t e = 0; e < resolution.size(); ++e)
      resolution[e] = problem.resolution(e);

    // Errors per element: the estimate while it still finds work, the honest measurement otherwise.
    std::vector<std::size_t> marked;
    t = std::chrono::steady_clock::now();
    const std::vector<internal::Element_error> estimated = internal::estimate_element_errors(surface, problem);
    round.error_seconds = seconds_since(t);
    if(estimating)
    {
      for(const internal::Element_error& e : estimated)
      {
        round.position_error = std::max(round.position_error, e.distance / samples.bbox_diagonal);
        round.normal_error = std::max(round.normal_error, e.normal);
      }
      marked = internal::elements_to_refine(surface.mesh(), estimated, resolution, marking);
    }
    std::size_t corrections = 0;
    if(!estimating || marked.empty())
    {
      const Fitting_error e = measure(round);
      if(e.relative_Hausdorff_distance <= position_tolerance && e.max_cell_normal_error <= normal_tolerance)
      {
        result.rounds.push_back(round);
        result.converged = true;
        break;
      }
      marked = internal::elements_to_refine(surface.mesh(), internal::element_errors(e, estimated), resolution, marking);
      if(correction_weight > 0)
        corrections =
            internal::add_distance_corrections(surface, e, marking.distance_target, correction_weight, border, samples);
      round.distance_corrections = corrections;
      if(problem.fold_stiffness != 1.0)
        round.fold_corrections = internal::add_fold_corrections(surface, e, problem.stiffness, samples.folds);
      corrections += round.fold_corrections;
    }
    const double position_score = round.position_error / position_tolerance;
    const double normal_score = round.normal_error / normal_tolerance;
    const double score = std::max(position_score, normal_score);
    if(round_index == 0)
    {
      first_score = score;
      best_position_score = position_score;
      best_normal_score = normal_score;
    }
    // Rounds that lower neither missed error: refining noise or a feature the data cannot resolve.
    // The two are watched apart: a normal error stuck on a defect of the mesh must not stop the
    // position error from going down.
    const bool progress = (position_score > 1 && position_score < 0.98 * best_position_score) ||
                          (normal_score > 1 && normal_score < 0.98 * best_normal_score);
    stagnant_rounds = progress ? 0 : stagnant_rounds + 1;
    if(progress || round_index == 0)
      control_points_at_progress = round.control_points;
    best_position_score = std::min(best_position_score, position_score);
    best_normal_score = std::min(best_normal_score, normal_score);
    // Progress: how far the score has come down on a log scale from the first round, or, for a fit
    // whose score is stuck (a mesh defect, a feature the data cannot resolve), how near the
    // stagnation stop is; never shown going back.
    const double done = first_score > 1 && score > 1 ? std::log(first_score / score) / std::log(first_score) : 1.0;
    shown_progress = std::max({shown_progress, done, double(stagnant_rounds) / max_stagnant_rounds});
    if(!visitor.progress(std::min(0.99, std::max(0.0, shown_progress))))
    {
      result.rounds.push_back(round);
      result.message = "cancelled by the visitor";
      break;
    }
    if(marked.empty() && corrections == 0)
    {
      result.rounds.push_back(round);
      result.message = "the elements above the tolerances are already at the resolution of the mesh";
      break;
    }
    if(stagnant_rounds >= max_stagnant_rounds && estimating && correction_weight > 0)
    {
      // The estimate sees only the fit's own samples; before giving up, every round is measured
      // honestly, so that the distance corrections can act where the estimate is blind. Progress
      // is then judged among measured rounds: the estimate's best is on another scale (casting's
      // was 0.75% where the measurement started at 1.76%, so no measured round counted).
      estimating = false;
      stagnant_rounds = 0;
      best_position_score = best_normal_score = HUGE_VAL;
      control_points_at_progress = round.control_points;
    }
    if(stagnant_rounds >= max_stagnant_rounds)
    {
      result.rounds.push_back(round);
      result.message = "neither missed error has decreased in " + std::to_string(max_stagnant_rounds) + " rounds";
      break;
    }
    if(round.measured)
    {
      runaway_rounds = round.position_error > runaway_distance_factor * best_measured_distance ? runaway_rounds + 1 : 0;
      best_measured_distance = std::min(best_measured_distance, round.position_error);
    }
    if(runaway_rounds >= max_runaway_rounds)
    {
      result.rounds.push_back(round);
      std::ostringstream message;
      message << std::setprecision(3) << "the measured distance stayed above " << runaway_distance_factor
              << " times its best ("
              << 100 * best_measured_distance << "% of the diagonal) for " << max_runaway_rounds
              << " measured rounds while the control points grew to " << round.control_points;
      result.message = message.str();
      break;
    }
    if(!estimating && stagnant_rounds > 0 &&
       double(round.control_points) > max_growth_without_progress * double(control_points_at_progress))
    {
      result.rounds.push_back(round);
      result.message = "the control points grew from " + std::to_string(control_points_at_progress) + " to " +
                       std::to_string(round.control_points) + " in " + std::to_string(stagnant_rounds) +
                       " rounds without lowering either missed error";
      break;
    }
    if(marked.empty())
    {
      // Nothing to refine, but new distance or fold corrections: fit again on the same T-mesh.
      result.rounds.push_back(round);
      continue;
    }

    // Refine; a refinement beyond the cap is undone.
    t = std::chrono::steady_clock::now();
    Surface before = surface;
    T_mesh::Refinement_report r;
    if(directional)
    {
      // One-way splits where the curvature asks for them (internal/directional_refinement.h); the
      // next fit starts its weights from the surface before.
      std::map<std::size_t, int> axes;
      for(std::size_t e : marked)
        axes[surface.mesh().elements()[e].cell] |= internal::split_axes(surface, e);
      T_mesh refined = surface.mesh();
      internal::Directional_refinement_report d = internal::refine_directionally(refined, axes);
      for(int retry = 0; retry < 2 && !d.status.ok && axes.size() > 1; ++retry)
      {
        // Retry (twice at most: a refinement costs seconds) with the worst half of the cells.
        std::vector<std::size_t> worst(marked.begin(), marked.begin() + std::ptrdiff_t((marked.size() + 1) / 2));
        marked.swap(worst);
        axes.clear();
        for(std::size_t e : marked)
          axes[surface.mesh().elements()[e].cell] |= internal::split_axes(surface, e);
        refined = surface.mesh();
        d = internal::refine_directionally(refined, axes);
      }
      r.ok = d.status.ok;
      r.message = d.status.message;
      r.requested = d.splits;
      if(r.ok)
      {
        previous = surface;
        surface = Surface(refined);
      }
    }
    else
    {
      // A closure that runs away (it can around glued seams) is undone by T_mesh::refine: retry
      // with the worst half of the marked elements, twice at most.
      std::vector<std::size_t> worst = marked;
      for(int attempt = 0;; ++attempt)
      {
        r = surface.refine(internal::cells_of(surface.mesh(), worst));
        if(r.ok || worst.size() <= 1 || attempt == 2)
          break;
        worst.resize((worst.size() + 1) / 2);
      }
    }
    round.refined_cells = r.requested;
    round.refine_seconds = seconds_since(t);
    result.rounds.push_back(round);
    if(!r.ok)
    {
      surface = before;
      previous.reset();
      result.message = "refinement failed: " + r.message;
      break;
    }
    if(r.requested == 0)
    {
      surface = before;
      previous.reset();
      result.message = "the elements above the tolerances are one tick wide and cannot be split";
      break;
    }
    if(surface.number_of_control_points() > max_control_points)
    {
      surface = before;
      previous.reset();
      result.message = "the tolerances are not met within " + std::to_string(max_control_points) + " control points";
      break;
    }
  }
  if(!result.converged)
  {
    // The last fitted surface may not have been measured honestly yet.
    if(!result.rounds.empty() && !result.rounds.back().measured && !last_fit_failed)
      measure(result.rounds.back());
    if(best)
      surface = *best;
  }
  result.control_points = surface.number_of_control_points();
  result.bezier_elements = surface.number_of_bezier_elements();
  result.seconds = seconds_since(start);
  return result;
}

} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_FIT_T_SPLINE_H
