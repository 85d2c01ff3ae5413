// tspline_fit: converts a triangle mesh into a T-spline surface (command-line front end of the
// CGAL T_spline_fitting package). Three modes: the conversion (default), --layout-only (stop after
// the conformal net, with a picture) and --info (describe the input). Options and exit codes are
// in tspline_fit_options.h.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/T_spline_fitting.h>
#include <CGAL/T_spline_fitting/IO/internal/write_file_atomically.h>

#include "tspline_fit_options.h"
#include "tspline_fit_progress.h"

#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace TSF = CGAL::T_spline_fitting;
namespace TIO = CGAL::T_spline_fitting::IO;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
using namespace tspline_fit;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Reads and checks the input; false (after printing why) if it is unreadable or refused.
bool read_input(const Options& opt, Mesh& mesh, TSF::Mesh_check_result& checked, double& seconds)
{
  const auto start = std::chrono::steady_clock::now();
  checked = TSF::read_and_check_mesh(opt.input, mesh, TSF::parameters::flatten_spikes(opt.flatten_spikes));
  seconds = seconds_since(start);
  if(checked.is_valid())
    return true;
  const char* kind = checked.problem.kind == TSF::Input_problem::UNREADABLE ? "cannot read the input" : "input refused";
  std::cerr << "tspline_fit: " << kind << ": " << checked.problem.message() << "\n";
  return false;
}

// Refuses to run when an output file exists and --force is not given: nothing is computed, nothing is written.
bool outputs_are_free(const Options& opt, const std::vector<std::string>& paths)
{
  if(opt.force)
    return true;
  std::vector<std::string> existing;
  for(const std::string& p : paths)
    if(std::filesystem::exists(p))
      existing.push_back(p);
  if(existing.empty())
    return true;
  std::cerr << "tspline_fit: error: output file";
  for(const std::string& p : existing)
    std::cerr << " '" << p << "'";
  std::cerr << (existing.size() > 1 ? " exist" : " exists")
            << "; nothing was written. Choose another --output BASE or add --force to replace them.\n";
  return false;
}

bool write_report(const std::string& path, const TSF::Fitting_report& report, bool force)
{
  std::string message;
  if(TIO::internal::write_file_atomically(
         path, force, [&](std::ostream& os) { os << to_json(report).dump(2) << "\n"; }, message))
    return true;
  std::cerr << "tspline_fit: error: cannot write '" << path << "': " << message << "\n";
  return false;
}

int run_info(const Options& opt)
{
  Mesh mesh;
  TSF::Mesh_check_result checked;
  double seconds = 0;
  if(!read_input(opt, mesh, checked, seconds))
    return EXIT_BAD_INPUT;
  if(opt.json)
    std::cout << to_json(checked.facts).dump(2) << "\n";
  else
    std::cout << to_table(checked.facts);
  return EXIT_OK;
}

int refuse_unsupported(const std::string& why)
{
  std::cerr << "tspline_fit: input not supported: " << why << ".\n";
  return EXIT_BAD_INPUT;
}

int run_layout_only(const Options& opt)
{
  const std::string report_path = opt.output + ".report.json", svg_path = opt.output + ".layout.svg";
  if(!outputs_are_free(opt, {report_path, svg_path}))
    return EXIT_USAGE;
  Progress_printer progress(opt.quiet);
  Mesh mesh;
  TSF::Mesh_check_result checked;
  TSF::Fitting_report report;
  report.position_tolerance = opt.position_tolerance;
  report.normal_tolerance = opt.normal_tolerance;
  double seconds = 0;
  progress.stage_started("read");
  if(!read_input(opt, mesh, checked, seconds))
    return EXIT_BAD_INPUT;
  progress.stage_finished("read", seconds);
  report.input = checked.facts;
  report.add_timing("read", seconds);
  const std::string unsupported = TSF::unsupported_topology(report.input);
  if(!unsupported.empty())
    return refuse_unsupported(unsupported);
  if(report.input.components.size() > 1)
    return refuse_unsupported("--layout-only shows the layout of one connected component and this mesh has " +
                              std::to_string(report.input.components.size()) + " connected components (the conversion "
                              "takes them all); split it, e.g. with CGAL::Polygon_mesh_processing::split_connected_components");

  TSF::Conformal_net<Mesh> net = TSF::internal::timed_conformal_net(mesh, progress, report);
  // As in the conversion: a coarse mesh whose own triangles give no layout is laid out refined
  // within its faces, and the picture shows that refinement.
  Mesh refined;
  const Mesh* laid_out = &mesh;
  std::string not_refined;
  if(!net.is_valid() && TSF::internal::remeshing_may_help(net.status, report.input.components.front().genus))
  {
    {
      TSF::internal::Stage_scope<TSF::Default_fitting_visitor> stage(progress, "refinement");
      TSF::internal::refine_coarse_mesh(mesh, TSF::default_thinning_target, refined, not_refined);
      report.add_timing("refinement", stage.finish());
    }
    TSF::Conformal_net<Mesh> retry;
    if(not_refined.empty())
      retry = TSF::internal::timed_conformal_net(refined, progress, report);
    if(retry.is_valid())
    {
      report.notes.push_back(TSF::internal::own_layout_failure(net.failure_reason()) +
                             "; this is the layout of a copy refined within its faces (the same surface, " +
                             std::to_string(refined.number_of_vertices()) + " vertices)");
      net = std::move(retry);
      laid_out = &refined;
    }
  }
  report.layout = TSF::summarize_layout(net);
  const bool refused = !net.is_valid() && TSF::internal::layout_failure_is_the_inputs(net.status);
  report.status = net.is_valid() ? TSF::Fitting_report::LAYOUT_ONLY
                                 : refused ? TSF::Fitting_report::UNSUPPORTED_INPUT : TSF::Fitting_report::FAILED;
  if(!net.is_valid())
    report.message =
        net.failure_reason() + (not_refined.empty() ? std::string() : "; it is not refined within its faces: " + not_refined);
  std::string message;
  const bool picture = net.complex.is_finalized() &&
                       TIO::write_layout_SVG(svg_path, net.complex, *laid_out, net.chart, message,
                                             TSF::parameters::overwrite(opt.force));
  if(!write_report(report_path, report, opt.force))
    return EXIT_INTERNAL;
  if(refused)
    return refuse_unsupported(TSF::internal::layout_refusal(report.message));
  if(!net.is_valid())
  {
    std::cerr << "tspline_fit: internal error: the layout failed: " << report.message
              << ". The report is in " << report_path << "; please report this input to the developers.\n";
    return EXIT_INTERNAL;
  }
  if(!picture)
    std::cerr << "tspline_fit: warning: no layout picture: " << message << "\n";
  std::cout << "layout: " << net.method << ", " << net.figures.rectangles << " rectangles, "
            << net.figures.extraordinary_points << " extraordinary points, " << net.figures.zeros << " zeros\n"
            << "wrote " << report_path << (picture ? " and " + svg_path : std::string()) << "\n";
  return EXIT_OK;
}

int run_conversion(const Options& opt)
{
  const std::string step = opt.output + ".step", iges = opt.output + ".iges", native = opt.output + ".tspline",
                    report_path = opt.output + ".report.json", ply = opt.output + ".error.ply",
                    normal_ply = opt.output + ".normal_error.ply";
  if(!outputs_are_free(opt, {step, iges, native, report_path, ply, normal_ply}))
    return EXIT_USAGE;
  const auto start = std::chrono::steady_clock::now();
  Progress_printer progress(opt.quiet);
  Mesh mesh;
  TSF::Mesh_check_result checked;
  double read_seconds = 0;
  progress.stage_started("read");
  if(!read_input(opt, mesh, checked, read_seconds))
    return EXIT_BAD_INPUT;
  progress.stage_finished("read", read_seconds);

  TSF::T_spline_surface<Kernel> surface;
  TSF::Fitting_report report = TSF::fit_T_spline(mesh, surface,
                                                 TSF::parameters::position_tolerance(opt.position_tolerance)
                                                     .normal_tolerance(opt.normal_tolerance)
                                                     .max_control_points(opt.max_control_points)
                                                     .visitor(std::ref(progress)));
  report.input = checked.facts; // with the defects and repairs of the reading
  report.timings_s.insert(report.timings_s.begin(), {"read", read_seconds});
  if(report.status == TSF::Fitting_report::UNSUPPORTED_INPUT)
    return refuse_unsupported(report.message);
  if(report.status == TSF::Fitting_report::FAILED)
  {
    write_report(report_path, report, opt.force);
    std::cerr << "tspline_fit: internal error: " << report.message << ". The report is in " << report_path
              << "; please report this input to the developers.\n";
    return EXIT_INTERNAL;
  }

  bool written = true;
  {
    TSF::internal::Stage_scope<TSF::Default_fitting_visitor> stage(progress, "export");
    const TIO::Bezier_patch_complex patches = TSF::make_bezier_patch_complex(surface);
    const auto overwrite = TSF::parameters::overwrite(opt.force);
    std::string message;
    auto check = [&](bool ok, const std::string& path) {
      if(!ok)
        std::cerr << "tspline_fit: error: cannot write '" << path << "': " << message << "\n";
      written = written && ok;
    };
    check(TIO::write_STEP(step, patches, message, overwrite), step);
    check(TIO::write_IGES(iges, patches, message, overwrite), iges);
    const TSF::Check_result n = TIO::write_tspline(native, surface);
    message = n.message;
    check(bool(n), native);
    check(TIO::write_error_PLY(ply, mesh, report.error, message,
                               TSF::parameters::position_tolerance(opt.position_tolerance).overwrite(opt.force)),
          ply);
    check(TIO::write_normal_error_PLY(normal_ply, mesh, report.error, message,
                                      TSF::parameters::normal_tolerance(opt.normal_tolerance).overwrite(opt.force)),
          normal_ply);
    report.add_timing("export", stage.finish());
  }
  written = write_report(report_path, report, opt.force) && written;
  if(!written)
    return EXIT_INTERNAL;

  const TSF::Result_summary& r = *report.result;
  char line[400];
  std::snprintf(line, sizeof line,
                "%s: %zu control points, %zu Bezier patches; distance %.3g%% mesh->surface, %.3g%% surface->mesh "
                "(tolerance %.3g%%); cell normal error %.3g (tolerance %.3g); %.1f s\n",
                r.converged ? "converged" : "NOT converged", r.control_points, r.bezier_patches,
                100 * r.max_distance_mesh_to_surface, 100 * r.max_distance_surface_to_mesh,
                100 * opt.position_tolerance, r.max_cell_normal_error, opt.normal_tolerance, seconds_since(start));
  std::cout << line << "wrote " << step << ", " << iges << " (open them in FreeCAD or any STEP/IGES viewer), "
            << native << ", " << report_path << ", " << ply << " and " << normal_ply
            << " (the input coloured by distance and by normal error)\n";
  if(!r.converged)
  {
    std::cerr << "tspline_fit: the tolerances were not met: " << report.message
              << ". The best surface found was written; try a larger --max-control-points or looser tolerances.\n";
    return EXIT_NOT_CONVERGED;
  }
  return EXIT_OK;
}

} // namespace

int main(int argc, char** argv)
{
  Options opt;
  const int code = parse_arguments(argc, argv, opt);
  if(code >= 0)
    return code;
  try
  {
    switch(opt.mode)
    {
      case Options::INFO: return run_info(opt);
      case Options::LAYOUT_ONLY: return run_layout_only(opt);
      default: return run_conversion(opt);
    }
  }
  catch(const std::bad_alloc&)
  {
    std::cerr << "tspline_fit: internal error: out of memory. Try a smaller mesh or a machine with more memory.\n";
  }
  catch(const std::exception& e)
  {
    std::cerr << "tspline_fit: internal error: " << e.what() << ". Please report this input to the developers.\n";
  }
  return EXIT_INTERNAL;
}
