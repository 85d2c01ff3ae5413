// The fitting stage end to end on real meshes: read and check, conformal structure, conformal
// net, fit_T_spline_on_layout at the given tolerances; one row per mesh and tolerance pair with
// convergence, control points, Bezier patches, the honest errors and the stage times, and (with
// --baseline) the control points of the uniform tensor-product baseline on the same layout.
//
//   bench_fit [--baseline] [--rounds] [MESH[:POS:NORMAL]] ...
//
// Without meshes it runs the development table (9 meshes at 0.2%/0.1 and 0.1%/0.1). It is a plain
// program (one run per row: the fits take seconds, repetitions say nothing more).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/T_spline_fitting/conformal_net.h>
#include <CGAL/T_spline_fitting/fit_T_spline.h>
#include <CGAL/T_spline_fitting/mesh_checks.h>

#include "../../test/T_spline_fitting/uniform_fit_baseline.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace TSF = CGAL::T_spline_fitting;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

namespace {

std::string mesh_path(const std::string& name)
{
  if(std::ifstream(name))
    return name;
  for(const std::string dir : {TSF_EXAMPLE_DATA_DIR, TSF_SHARED_MESH_DIR})
    if(std::ifstream(dir + "/" + name))
      return dir + "/" + name;
  return std::string();
}

struct Layout
{
  std::string problem, method;
  TSF::Rectangle_complex complex;
  std::vector<TSF::Chart_point> chart;
  double seconds = 0;
  std::size_t flipped = 0;
};

// The conformal net of a one-component mesh: genus >= 1 from the selected holomorphic form, a
// disk from the rectangle map, an annulus from the cylinder map.
Layout layout_of(const Mesh& m, const TSF::Topology_facts& facts, double position_tolerance)
{
  Layout l;
  CGAL::Real_timer t;
  t.start();
  if(facts.components.size() != 1)
  {
    l.problem = "several components";
    return l;
  }
  const TSF::Component_facts& c = facts.components[0];
  std::optional<TSF::Conformal_net<Mesh>> net;
  if(c.boundary_loops == 0 && c.genus >= 1)
  {
    const auto b = TSF::compute_holomorphic_basis(m);
    const auto s = TSF::select_holomorphic_form(b);
    if(!s.status.is_ok())
    {
      l.problem = "form: " + s.status.message;
      return l;
    }
    net = TSF::compute_conformal_net(m, b, s, TSF::parameters::position_tolerance(position_tolerance));
  }
  else if(c.boundary_loops == 1 && c.genus == 0)
  {
    const auto map = TSF::disk_rectangle_map(m);
    if(!map.status.is_ok())
    {
      l.problem = "disk map: " + map.status.message;
      return l;
    }
    net = TSF::disk_conformal_net(m, map);
  }
  else if(c.boundary_loops == 2 && c.genus == 0)
  {
    const auto map = TSF::cylinder_map(m);
    if(!map.status.is_ok())
    {
      l.problem = "cylinder map: " + map.status.message;
      return l;
    }
    net = TSF::annulus_conformal_net(m, map);
  }
  else
  {
    l.problem = "no layout for genus " + std::to_string(c.genus) + " with " + std::to_string(c.boundary_loops) + " boundaries";
    return l;
  }
  l.method = net->method;
  l.seconds = t.time();
  if(!net->status.is_ok())
    l.problem = net->status.message;
  else if(!net->validation.complex_finalized)
    l.problem = "complex not finalized: " + net->validation.complex_message;
  if(!l.problem.empty())
    return l;
  l.flipped = net->validation.flipped_chart_triangles;
  l.complex = net->complex;
  l.chart = net->chart;
  return l;
}

struct Job
{
  std::string mesh;
  double position = 0.002, normal = 0.1;
};

} // namespace

int main(int argc, char** argv)
{
  bool baseline = false, rounds = false, diagnose = false, directional = true, predict = true, estimate = true;
  double fraction = 0.5, smoothing = 0.3, derivative = 0.1;
  int iterations = 3;
  double centroids = 0;
  std::size_t grid = 8; // --samples=K: the k x k grid of the honest measurement
  std::string cells_file; // --bad-cells=FILE: centre, normal error and sample counts of the patches above the normal tolerance
  std::vector<Job> jobs;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "--baseline")
      baseline = true;
    else if(a == "--no-directional")
      directional = false;
    else if(a == "--no-predict")
      predict = false;
    else if(a == "--no-estimate")
      estimate = false;
    else if(a.rfind("--fraction=", 0) == 0)
      fraction = std::stod(a.substr(11));
    else if(a.rfind("--smoothing=", 0) == 0)
      smoothing = std::stod(a.substr(12));
    else if(a.rfind("--centroids=", 0) == 0)
      centroids = std::stod(a.substr(12));
    else if(a.rfind("--samples=", 0) == 0)
      grid = std::stoul(a.substr(10));
    else if(a.rfind("--iterations=", 0) == 0)
      iterations = std::stoi(a.substr(13));
    else if(a.rfind("--derivative=", 0) == 0)
      derivative = std::stod(a.substr(13));
    else if(a == "--diagnose")
      diagnose = true;
    else if(a.rfind("--bad-cells=", 0) == 0)
      cells_file = a.substr(12);
    else if(a == "--rounds")
      rounds = true;
    else
    {
      Job j;
      const std::size_t c1 = a.find(':');
      j.mesh = a.substr(0, c1);
      if(c1 != std::string::npos)
      {
        const std::size_t c2 = a.find(':', c1 + 1);
        j.position = std::stod(a.substr(c1 + 1, c2 - c1 - 1));
        if(c2 != std::string::npos)
          j.normal = std::stod(a.substr(c2 + 1));
      }
      jobs.push_back(j);
    }
  }
  if(jobs.empty())
    for(const char* name : {"kitten.off", "rocker_arm.obj", "knot.stl", "face_scan.off", "camel_head.off", "eight.off",
                            "3holes.off", "fertility.off", "botijo.off", "casting.off"})
      for(double p : {0.002, 0.001})
        jobs.push_back(Job{name, p, 0.1});

  std::printf("%-16s %6s %5s | %-5s %6s %6s %9s %9s %7s %7s | %6s %6s %6s %6s | %s\n", "mesh", "pos", "nrm", "conv",
              "cps", "bez", "m->s", "s->m", "ncell", "nmax", "read", "net", "fit", "total", "baseline / message");
  for(const Job& j : jobs)
  {
    CGAL::Real_timer total;
    total.start();
    const std::string path = mesh_path(j.mesh);
    Mesh m;
    const TSF::Mesh_check_result r = path.empty() ? TSF::Mesh_check_result() : TSF::read_and_check_mesh(path, m);
    const double read_s = total.time();
    if(path.empty() || !r.is_valid())
    {
      std::printf("%-16s unreadable\n", j.mesh.c_str());
      continue;
    }
    const Layout l = layout_of(m, r.facts, j.position);
    if(!l.problem.empty())
    {
      std::printf("%-16s %6.4f %5.2f | layout (%s) failed: %s\n", j.mesh.c_str(), j.position, j.normal, l.method.c_str(),
                  l.problem.substr(0, 160).c_str());
      continue;
    }
    TSF::T_spline_surface<K> surface;
    const TSF::Fitting_result f = TSF::fit_T_spline_on_layout(
        m, l.complex, l.chart, surface, TSF::parameters::position_tolerance(j.position)
                                  .normal_tolerance(j.normal)
                                  .directional_refinement(directional)
                                  .predict_initial_mesh(predict)
                                  .estimate_between_measurements(estimate)
                                  .refinement_fraction(fraction)
                                  .smoothing_weight(smoothing)
                                  .derivative_weight(derivative)
                                  .reweighting_iterations(iterations)
                                  .samples_per_patch(grid)
                                  .centroid_weight(centroids));
    total.stop();
    std::string extra = f.message;
    if(f.chart_shear != 0)
      extra = "shear " + std::to_string(f.chart_shear).substr(0, 6) + (extra.empty() ? "" : "; " + extra);
    if(baseline)
    {
      tsf_test::Parameterized_mesh p;
      p.mesh = m;
      p.complex = l.complex;
      p.chart = l.chart;
      const tsf_test::Uniform_fit u = tsf_test::uniform_fit_baseline(p, j.position, j.normal, 40000);
      const std::string closest = u.converged ? "" : ", closest " + std::to_string(u.best_control_points) + " cps at " +
                                                      std::to_string(100 * u.best_position_error).substr(0, 5) + "%";
      extra = (u.converged ? "uniform " : "uniform NOT converged, last ") + std::to_string(u.control_points) + " cps" +
              closest + " (" + std::to_string(u.seconds).substr(0, 5) + " s)" + (extra.empty() ? "" : "; " + extra);
    }
    std::printf("%-16s %6.4f %5.2f | %-5s %6zu %6zu %9.6f %9.6f %7.4f %7.4f | %6.2f %6.2f %6.2f %6.2f | %s\n",
                j.mesh.c_str(), j.position, j.normal, f.converged ? "yes" : "NO", f.control_points, f.bezier_elements,
                f.error.relative_max_distance_mesh_to_surface, f.error.relative_max_distance_surface_to_mesh,
                f.error.max_cell_normal_error, f.error.max_normal_error, read_s, l.seconds, f.seconds, total.time(),
                extra.c_str());
    if(diagnose && f.control_points > 0 && f.error.patches.size() == surface.number_of_bezier_elements())
    {
      const TSF::Fitting_error& e = f.error;
      auto element = [&](std::size_t i) {
        const TSF::T_mesh::Element& el = surface.mesh().elements()[i];
        const TSF::Fitting_error::Patch_error& pe = e.patches[i];
        std::printf("      element %zu rect %zu box [%lld %lld]x[%lld %lld] (%.4g x %.4g flat) samples %zu/%zu dist %.6f "
                    "normal %.4f\n", i, el.rectangle, (long long)el.box.x0, (long long)el.box.x1, (long long)el.box.y0,
                    (long long)el.box.y1, double(el.box.x1 - el.box.x0) * surface.unit(),
                    double(el.box.y1 - el.box.y0) * surface.unit(), pe.mesh_samples, pe.normal_samples,
                    pe.max_distance / e.bbox_diagonal, pe.mean_normal_error);
      };
      const auto& w = e.worst_mesh_sample;
      std::printf("    flipped chart triangles %zu; worst mesh sample kind %d index %zu at (%.4g %.4g %.4g) patch %zu\n",
                  l.flipped, int(w.kind), w.index, w.point[0], w.point[1], w.point[2], w.patch);
      element(w.patch);
      const auto& ss = e.worst_surface_sample;
      std::printf("    worst surface sample patch %zu at (%.4g %.4g %.4g)\n", ss.patch, ss.point[0], ss.point[1], ss.point[2]);
      element(ss.patch);
      std::printf("    worst normal cell %zu\n", e.worst_normal_cell);
      {
        // The chart around the worst mesh vertex: flat (u, v) of the one ring, 3D edge lengths.
        std::printf("    complex %lld x %lld ticks, unit %g\n", (long long)l.complex.width(0), (long long)l.complex.height(0),
                    l.complex.unit());
        if(w.kind == TSF::Fitting_error::VERTEX)
        {
          const Mesh::Vertex_index v(static_cast<Mesh::size_type>(w.index));
          std::printf("      vertex %zu chart (%zu %.6f %.6f) degree %u\n", w.index, l.chart[w.index].patch, l.chart[w.index].u,
                      l.chart[w.index].v, unsigned(m.degree(v)));
          for(auto h : CGAL::halfedges_around_target(m.halfedge(v), m))
          {
            const std::size_t o = std::size_t(m.source(h));
            std::printf("      neighbour %zu chart (%.6f %.6f) 3D length %.5f\n", o, l.chart[o].u, l.chart[o].v,
                        std::sqrt(CGAL::squared_distance(m.point(v), m.point(m.source(h)))));
          }
        }
      }
      element(e.worst_normal_cell);
      // Where the patches above the tolerances are: near the worst mesh sample or elsewhere, and
      // whether they are smaller than the mesh's faces (no mesh sample has its foot point on them).
      std::size_t bad_n = 0, bad_n_far = 0, bad_n_empty = 0, bad_p = 0, bad_p_far = 0;
      const double radius = 0.05 * e.bbox_diagonal;
      std::ofstream cells;
      if(!cells_file.empty())
        cells.open(cells_file);
      for(std::size_t i = 0; i < e.patches.size(); ++i)
      {
        const auto& pe = e.patches[i];
        const TSF::T_mesh::Element& el = surface.mesh().elements()[i];
        const auto c = surface.point(el.rectangle, 0.5 * double(el.box.x0 + el.box.x1) * surface.unit(),
                                     0.5 * double(el.box.y0 + el.box.y1) * surface.unit());
        const double d = std::sqrt(CGAL::squared_distance(c, K::Point_3(w.point[0], w.point[1], w.point[2])));
        if(pe.mean_normal_error > j.normal)
        {
          if(!cells_file.empty())
            cells << c.x() << ' ' << c.y() << ' ' << c.z() << ' ' << pe.mean_normal_error << ' ' << pe.mesh_samples << ' '
                  << pe.normal_samples << '\n';
          ++bad_n;
          bad_n_far += d > radius ? 1 : 0;
          bad_n_empty += pe.mesh_samples == 0 ? 1 : 0;
        }
        if(pe.max_distance > j.position * e.bbox_diagonal)
        {
          ++bad_p;
          bad_p_far += d > radius ? 1 : 0;
        }
      }
      std::printf("    patches above the normal tolerance %zu (%zu farther than 5%% of the diagonal from the worst "
                  "sample, %zu without mesh samples); above the position tolerance %zu (%zu far)\n",
                  bad_n, bad_n_far, bad_n_empty, bad_p, bad_p_far);
    }
    if(rounds)
      for(const TSF::Fitting_round& x : f.rounds)
        std::printf("    round: cps %6zu bez %6zu %s pos %.6f nrm %.4f irls %zu refined %5zu  fit %.2f err %.2f ref %.2f\n",
                    x.control_points, x.bezier_elements, x.measured ? "M" : "e", x.position_error, x.normal_error,
                    x.reweightings, x.refined_cells, x.fit_seconds, x.error_seconds, x.refine_seconds);
    std::fflush(stdout);
  }
  return 0;
}
