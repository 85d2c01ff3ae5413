// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What a conversion did and measured, as written to BASE.report.json (DESIGN section 1). Distances
// are relative to the bounding-box diagonal of the input. Stages that did not run leave their
// section absent rather than filled with zeros.

#ifndef CGAL_T_SPLINE_FITTING_FITTING_REPORT_H
#define CGAL_T_SPLINE_FITTING_FITTING_REPORT_H

#include <CGAL/T_spline_fitting/Fitting_error.h>
#include <CGAL/T_spline_fitting/Topology_facts.h>
#include <CGAL/T_spline_fitting/mesh_faceting.h>
#include <CGAL/T_spline_fitting/internal/Json.h>

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {

struct Layout_summary
{
  std::string method;                 ///< e.g. "level sets", "motorcycle graph", "disk rectangle"
  std::size_t patches = 0;            ///< rectangles of the conformal net
  std::size_t zero_points = 0;        ///< zeros of the holomorphic form
  long zero_multiplicity_sum = 0;     ///< must be 2g - 2
  std::size_t extraordinary_points = 0;
  bool valid = false;                 ///< every layout check passed
  internal::Json details;             ///< method-specific figures (moduli, aspect ratios, checks)
};

struct Result_summary
{
  std::size_t control_points = 0;
  std::size_t bezier_patches = 0;
  double max_distance_mesh_to_surface = 0; ///< relative to the bounding-box diagonal
  double max_distance_surface_to_mesh = 0;
  /// Where the larger of the two is: the surface sample, or the mesh sample, farthest from the other.
  std::array<double, 3> largest_distance_point{{0., 0., 0.}};
  double max_cell_normal_error = 0;        ///< max over cells of the mean |n_mesh - n_S|
  double max_normal_error = 0;
  std::size_t cells_over_normal_tolerance = 0;
  /// Of those, the cells where the mesh's own faces turn from its normals by more than the normal
  /// tolerance (Fitting_error::Patch_error::mean_facet_deviation).
  std::size_t crumpled_cells_over_normal_tolerance = 0;
  bool converged = false;
};

/// One round of the adaptive loop: a global fit on a fixed T-mesh, an error evaluation, and
/// (unless it is the last round) a refinement.
struct Fitting_round
{
  std::size_t control_points = 0;
  std::size_t bezier_elements = 0;
  bool measured = false;           ///< honest measurement (else the cheap estimate on the samples)
  double position_error = 0;       ///< relative to the bbox diagonal (largest element error)
  double normal_error = 0;         ///< largest per-element mean |n_mesh - n_S|
  std::size_t reweightings = 0;    ///< IRLS solves of the global step
  std::size_t refined_cells = 0;   ///< cells marked for refinement after this round
  std::size_t distance_corrections = 0; ///< position samples added from the honest measurement (internal/distance_corrections.h)
  std::size_t fold_corrections = 0;     ///< folded patches made stiff after the honest measurement (internal/fold_corrections.h)
  double fit_seconds = 0, error_seconds = 0, refine_seconds = 0;
};

struct Fitting_report
{
  enum Status
  {
    CONVERGED,         ///< both tolerances hold on the surface
    NOT_CONVERGED,     ///< the best surface found is kept; `message` says why the fit stopped
    UNSUPPORTED_INPUT, ///< a topology, or a geometry defeating the layout, this version does not convert; `message` says which
    FAILED,            ///< a stage failed; `message` says which and why
    LAYOUT_ONLY        ///< only the layout was asked for (and found)
  };
  Status status = FAILED;
  std::string message;
  Topology_facts input;
  std::optional<Mesh_faceting> faceting; ///< of the input: the floors under the errors of any smooth fit
  double position_tolerance = 0, normal_tolerance = 0;
  std::optional<Layout_summary> layout;
  std::optional<Result_summary> result;
  std::vector<std::pair<std::string, double> > timings_s; ///< stage name, seconds, in order
  std::vector<std::string> notes;                           ///< what was decided automatically and why
  std::vector<Fitting_round> rounds;                        ///< the adaptive loop's history
  Fitting_error error; ///< the honest measurement of the surface (per-sample detail; not in the JSON)
  /// For an input of several connected components: the report of each, in the order of
  /// `input.components` (distances relative to the component's own diagonal). The members
  /// above then describe the whole input; `error.patches` lists the cells component by component.
  std::vector<Fitting_report> components;

  void add_timing(const std::string& stage, double seconds)
  {
    for(auto& t : timings_s)
      if(t.first == stage) { t.second += seconds; return; }
    timings_s.emplace_back(stage, seconds);
  }
};

inline internal::Json to_json(const Fitting_report& r)
{
  using internal::Json;
  Json j = Json::object();
  static const char* const status[] = {"converged", "not converged", "unsupported input", "failed",
                                             "layout only"};
  j["status"] = status[r.status];
  if(!r.message.empty())
    j["message"] = r.message;
  Json in = Json::object();
  in["file"] = r.input.file_name;
  in["vertices"] = r.input.vertices;
  in["faces"] = r.input.faces;
  in["components"] = r.input.components.size();
  in["genus"] = Json::array_of(r.input.genera());
  in["boundary_loops"] = Json::array_of(r.input.boundary_loops());
  in["bbox_diagonal"] = r.input.bbox_diagonal;
  if(r.faceting)
  {
    Json f = Json::object();
    f["normal_mean"] = r.faceting->normal_mean;
    f["normal_percentile_90"] = r.faceting->normal_percentile_90;
    f["normal_max"] = r.faceting->normal_max;
    f["sagitta_percentile_99"] = r.faceting->sagitta_percentile_99;
    f["sagitta_max"] = r.faceting->sagitta_max;
    f["spikes"] = r.faceting->spikes;
    Json highest = Json::array();
    for(const Mesh_faceting::Spike& spike : r.faceting->highest_spikes)
    {
      Json one = Json::object();
      one["point"] = Json::array_of(spike.point);
      one["height"] = spike.height;
      one["slope"] = spike.slope;
      highest.push_back(one);
    }
    f["highest_spikes"] = highest;
    f["boundary_kinks"] = r.faceting->boundary_kinks;
    Json sharpest = Json::array();
    for(const Mesh_faceting::Boundary_kink& kink : r.faceting->sharpest_boundary_kinks)
    {
      Json one = Json::object();
      one["point"] = Json::array_of(kink.point);
      one["turn_degrees"] = kink.turn_degrees();
      one["length"] = kink.length;
      sharpest.push_back(one);
    }
    f["sharpest_boundary_kinks"] = sharpest;
    in["faceting"] = f;
  }
  in["checks"] = to_json(r.input);
  j["input"] = in;

  Json tol = Json::object();
  tol["position"] = r.position_tolerance;
  tol["normal"] = r.normal_tolerance;
  j["tolerances"] = tol;

  if(r.layout)
  {
    const Layout_summary& l = *r.layout;
    Json lj = Json::object();
    lj["method"] = l.method;
    lj["patches"] = l.patches;
    lj["zero_points"] = l.zero_points;
    lj["zero_multiplicity_sum"] = l.zero_multiplicity_sum;
    lj["extraordinary_points"] = l.extraordinary_points;
    lj["valid"] = l.valid;
    if(!l.details.is_null())
      lj["details"] = l.details;
    j["layout"] = lj;
  }
  if(r.result)
  {
    const Result_summary& s = *r.result;
    Json rj = Json::object();
    rj["control_points"] = s.control_points;
    rj["bezier_patches"] = s.bezier_patches;
    rj["max_distance_mesh_to_surface"] = s.max_distance_mesh_to_surface;
    rj["max_distance_surface_to_mesh"] = s.max_distance_surface_to_mesh;
    rj["largest_distance_point"] = Json::array_of(s.largest_distance_point);
    rj["max_cell_normal_error"] = s.max_cell_normal_error;
    rj["max_normal_error"] = s.max_normal_error;
    rj["cells_over_normal_tolerance"] = s.cells_over_normal_tolerance;
    rj["crumpled_cells_over_normal_tolerance"] = s.crumpled_cells_over_normal_tolerance;
    rj["converged"] = s.converged;
    j["result"] = rj;
  }
  Json t = Json::object();
  double total = 0;
  for(const auto& st : r.timings_s)
  {
    t[st.first] = st.second;
    total += st.second;
  }
  t["total"] = total;
  j["timings_s"] = t;
  j["notes"] = Json::array_of(r.notes);
  // One entry per round, so that a slow or stuck fit shows where its time and errors went.
  Json rounds = Json::array();
  for(const Fitting_round& x : r.rounds)
  {
    Json one = Json::object();
    one["control_points"] = x.control_points;
    one["bezier_patches"] = x.bezier_elements;
    one["measured"] = x.measured;
    one["max_distance"] = x.position_error;
    one["max_cell_normal_error"] = x.normal_error;
    one["refined_cells"] = x.refined_cells;
    one["distance_corrections"] = x.distance_corrections;
    one["fold_corrections"] = x.fold_corrections;
    one["fit_s"] = x.fit_seconds;
    one["error_s"] = x.error_seconds;
    one["refine_s"] = x.refine_seconds;
    rounds.push_back(one);
  }
  j["rounds"] = rounds;
  if(!r.components.empty())
  {
    Json parts = Json::array();
    for(const Fitting_report& c : r.components)
      parts.push_back(to_json(c));
    j["components"] = parts;
  }
  return j;
}

} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_FITTING_REPORT_H
