// The fitting stage (fit_T_spline_on_layout): a surface of the spline space is recovered, the
// torus of revolution converges and the honest measurement agrees with the analytic distance,
// a control-point cap gives converged = false with the best surface kept, the adaptive fit
// against the uniform tensor-product baseline on a bump, a flat band spanned by long triangles,
// a coarse torus held by the distance corrections (at the mesh's boundary on the surface side
// only), the weight floor of border vertices, a folded patch made stiff, which elements the
// normal and position errors refine, a chart sliver's Jacobian unstretched, and a real mesh
// through the conformal net.
#include <CGAL/T_spline_fitting/conformal_net.h>
#include <CGAL/T_spline_fitting/fit_T_spline.h>
#include <CGAL/T_spline_fitting/mesh_checks.h>

#include "analytic_meshes.h"
#include "parameterized_meshes.h"
#include "test_support.h"
#include "uniform_fit_baseline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <string>

namespace TSF = CGAL::T_spline_fitting;
namespace I = CGAL::T_spline_fitting::internal;
using tsf_test::Fit_kernel;
using tsf_test::Fit_mesh;
using tsf_test::Parameterized_mesh;
typedef TSF::T_spline_surface<Fit_kernel> Surface;

namespace {

// The vertices only: the meshes here sample a spline at their vertices, and their face centroids
// lie off it by the chord error.
I::Fitting_samples samples_of(const Parameterized_mesh& p)
{
  return I::make_fitting_samples(p.mesh, get(CGAL::vertex_point, p.mesh), get(CGAL::vertex_index, p.mesh), p.complex,
                                 p.chart, 0.0);
}

// The global step alone on the T-mesh of `surface`.
bool global_fit(Surface& surface, const Parameterized_mesh& p, const I::Global_fit_options& options)
{
  const I::Fitting_samples samples = samples_of(p);
  I::Fitting_problem problem;
  I::Cell_statistics statistics;
  problem.set_mesh(surface, samples, statistics);
  return I::fit_control_points(surface, problem, options).ok;
}

double distance(const Fit_kernel::Point_3& a, const Fit_kernel::Point_3& b) { return std::sqrt(CGAL::squared_distance(a, b)); }

void print(const std::string& what, const TSF::Fitting_result& r)
{
  std::cout << what << ": converged " << r.converged << ", " << r.control_points << " control points, "
            << r.bezier_elements << " Bezier patches, position " << r.error.relative_Hausdorff_distance << " (m->s "
            << r.error.relative_max_distance_mesh_to_surface << ", s->m " << r.error.relative_max_distance_surface_to_mesh
            << "), cell normal " << r.error.max_cell_normal_error << ", " << r.rounds.size() << " rounds, " << r.seconds
            << " s" << (r.message.empty() ? "" : ", message: " + r.message) << "\n";
}

// A smooth T-spline with T-junctions on the torus complex of a torus of revolution: the global
// step on a uniform grid, then a few cells refined (exact knot insertion: the surface is unchanged).
Surface torus_like_T_spline()
{
  const Parameterized_mesh torus = tsf_test::torus_of_revolution(2, 0.8, 64, 32);
  TSF::T_mesh mesh;
  const TSF::Rectangle_complex::Length longest = std::max(torus.complex.width(0), torus.complex.height(0));
  EXPECT_TRUE(mesh.initialize_uniform(torus.complex, longest / 10).ok);
  Surface s(mesh);
  EXPECT_TRUE(global_fit(s, torus, I::Global_fit_options()));
  std::mt19937 rng(7);
  for(int i = 0; i < 4; ++i)
  {
    const TSF::T_mesh::Refinement_report r = s.refine({s.mesh().cells()[rng() % s.mesh().number_of_cells()]});
    EXPECT_TRUE(r.ok) << r.message;
  }
  return s;
}

} // namespace

// Data sampled from a T-spline of the space: the position least squares on its own T-mesh gives
// back its control points, and the adaptive fit from scratch meets a tight tolerance.
TEST(FitTSpline, SurfaceInTheSplineSpaceIsRecovered)
{
  const Surface original = torus_like_T_spline();
  EXPECT_GT(original.mesh().number_of_control_points(), original.number_of_bezier_elements() / 2);
  const Parameterized_mesh sampled = tsf_test::spline_sampled_torus(original, 96, 48);
  const I::Fitting_samples samples = samples_of(sampled);
  const double diagonal = samples.bbox_diagonal;

  Surface recovered(original.mesh()); // same T-mesh, control points at the origin
  I::Global_fit_options exact;
  exact.derivative_weight = 0; // the chart-triangle Jacobians are only first-order accurate
  exact.smoothing = 0;         // the thin plate biases by design
  exact.iterations = 1;
  ASSERT_TRUE(global_fit(recovered, sampled, exact));
  double worst = 0;
  for(std::size_t i = 0; i < original.number_of_control_points(); ++i)
    for(int k = 0; k < 3; ++k)
      worst = std::max(worst, std::abs(recovered.control_point_coordinates()[i][std::size_t(k)] -
                                       original.control_point_coordinates()[i][std::size_t(k)]));
  EXPECT_LE(worst / diagonal, 1e-9);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> t(0, 1);
  const double w = double(original.complex().width(0)) * original.unit(), h = double(original.complex().height(0)) * original.unit();
  double worst_point = 0;
  for(int i = 0; i < 1000; ++i)
  {
    const double u = t(rng) * w, v = t(rng) * h;
    worst_point = std::max(worst_point, distance(recovered.point(0, u, v), original.point(0, u, v)));
  }
  EXPECT_LE(worst_point / diagonal, 1e-9);

  // With the default weights (derivative terms and thin plate) the global step stays close.
  Surface regularised(original.mesh());
  ASSERT_TRUE(global_fit(regularised, sampled, I::Global_fit_options()));
  double worst_regularised = 0;
  for(int i = 0; i < 200; ++i)
  {
    const double u = t(rng) * w, v = t(rng) * h;
    worst_regularised = std::max(worst_regularised, distance(regularised.point(0, u, v), original.point(0, u, v)));
  }
  EXPECT_LE(worst_regularised / diagonal, 1e-3);
  std::cout << "recovered: control points " << worst / diagonal << ", points " << worst_point / diagonal
            << "; with the default weights " << worst_regularised / diagonal << " (relative)\n";

  // The whole adaptive loop from its own initial T-mesh, on a finer sampling (the honest
  // measurement is against the mesh, whose faceting must stay well below the tolerance).
  const Parameterized_mesh fine = tsf_test::spline_sampled_torus(original, 192, 96);
  Surface fitted;
  const TSF::Fitting_result r = TSF::fit_T_spline_on_layout(fine.mesh, fine.complex, fine.chart, fitted,
                                                            TSF::parameters::position_tolerance(0.001).normal_tolerance(0.1));
  print("spline-sampled torus at 0.1% / 0.1", r);
  EXPECT_TRUE(r.converged) << r.message;
  EXPECT_LE(r.error.relative_Hausdorff_distance, 0.001);
  EXPECT_LE(r.error.max_cell_normal_error, 0.1);
}

// The torus of revolution at 0.1%: converged, and the honest measurement against the mesh agrees
// with the analytic distance from the surface to the torus.
TEST(FitTSpline, TorusOfRevolutionConvergesAndAgreesWithTheAnalyticDistance)
{
  const double R = 2, r = 0.8;
  const Parameterized_mesh torus = tsf_test::torus_of_revolution(R, r, 192, 96);
  Surface s;
  const TSF::Fitting_result f = TSF::fit_T_spline_on_layout(torus.mesh, torus.complex, torus.chart, s,
                                                            TSF::parameters::position_tolerance(0.001).normal_tolerance(0.1));
  print("torus of revolution at 0.1%", f);
  ASSERT_TRUE(f.converged) << f.message;
  EXPECT_TRUE(f.message.empty());
  EXPECT_LE(f.error.relative_Hausdorff_distance, 0.001);
  EXPECT_LE(f.error.max_cell_normal_error, 0.1);
  EXPECT_EQ(f.control_points, s.number_of_control_points());
  EXPECT_EQ(f.bezier_elements, s.number_of_bezier_elements());

  // Surface to torus, analytically, on a dense grid of the parameter domain.
  const double diagonal = f.error.bbox_diagonal;
  const double w = double(s.complex().width(0)) * s.unit(), h = double(s.complex().height(0)) * s.unit();
  double analytic = 0;
  const int n = 600;
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n / 2; ++j)
    {
      const Fit_kernel::Point_3 p = s.point(0, w * (i + 0.5) / n, h * (j + 0.5) / (n / 2));
      analytic = std::max(analytic, tsf_test::distance_to_torus(R, r, p.x(), p.y(), p.z()));
    }
  // The mesh lies within its chordal deviation of the torus (its vertices exactly on it).
  const double pi = std::acos(-1.0);
  const double chord = r * (1 - std::cos(pi / 96)) + (R + r) * (1 - std::cos(pi / 192));
  std::cout << "surface to torus (analytic) " << analytic / diagonal << ", surface to mesh (measured) "
            << f.error.relative_max_distance_surface_to_mesh << ", mesh chordal deviation " << chord / diagonal << "\n";
  EXPECT_LE(analytic / diagonal, 0.001 * (1 + 1e-3) + chord / diagonal);
  EXPECT_NEAR(analytic / diagonal, f.error.relative_max_distance_surface_to_mesh, chord / diagonal + 1e-3 * 0.001);
  // Mesh to surface: the vertices lie on the torus, so their measured distances are analytic ones.
  double vertex_max = 0;
  for(double d : f.error.vertex_distances)
    vertex_max = std::max(vertex_max, d);
  EXPECT_LE(vertex_max / diagonal, 0.001);
}

// A coarse mesh of a torus (24 x 12 vertices, on the torus) at a tolerance below its chordal
// deviation: a surface through the vertices is too far from the faces' interiors, which the
// measurement samples (edge midpoints, face centroids) and the fit does not. The distance
// corrections (samples added where the measurement finds the surface too far) bring it within the
// tolerance of both.
TEST(FitTSpline, DistanceCorrectionsPullTheSurfaceToTheFacesOfACoarseMesh)
{
  const double R = 2, r = 0.8, pi = std::acos(-1.0);
  const Parameterized_mesh torus = tsf_test::torus_of_revolution(R, r, 24, 12);
  const double chord = r * (1 - std::cos(pi / 12)) + (R + r) * (1 - std::cos(pi / 24));
  const double diagonal = std::sqrt(2 * 4 * (R + r) * (R + r) + 4 * r * r);
  const double tolerance = 0.75 * chord / diagonal;
  const auto np = TSF::parameters::position_tolerance(tolerance).normal_tolerance(0.3);
  Surface without, with;
  const TSF::Fitting_result a = TSF::fit_T_spline_on_layout(torus.mesh, torus.complex, torus.chart, without,
                                                            np.distance_correction_weight(0.));
  const TSF::Fitting_result b = TSF::fit_T_spline_on_layout(torus.mesh, torus.complex, torus.chart, with, np);
  std::cout << "chordal deviation " << chord / diagonal << ", tolerance " << tolerance << "\n";
  print("coarse torus without corrections", a);
  print("coarse torus with corrections", b);
  EXPECT_FALSE(a.converged);
  EXPECT_GT(a.error.relative_Hausdorff_distance, tolerance);
  ASSERT_TRUE(b.converged) << b.message;
  EXPECT_LE(b.error.relative_Hausdorff_distance, tolerance);
  std::size_t corrections = 0;
  for(const TSF::Fitting_round& round : b.rounds)
    corrections += round.distance_corrections;
  EXPECT_GT(corrections, 0u);
  for(const TSF::Fitting_round& round : a.rounds)
    EXPECT_EQ(round.distance_corrections, 0u);
}

// Where the measurement finds the surface far, each patch gets its farthest mesh sample and its
// farthest grid point as corrections. At the mesh's boundary only the grid point is added (its
// target, the closest point of a border face, pulls back an edge that loops out beyond the mesh);
// a border vertex or edge midpoint is a fitting sample already.
TEST(FitTSpline, AtTheMeshBoundaryOnlyTheSurfaceSideIsCorrected)
{
  const Parameterized_mesh bump = tsf_test::bump(4, 4, 0.6, 2.05, 2.05, 0.3, 8, 8);
  TSF::T_mesh mesh;
  ASSERT_TRUE(mesh.initialize_uniform(bump.complex, bump.complex.ticks(1.0)).ok); // 4 x 4 elements
  const Surface surface(mesh);
  const double far = 1.0, threshold = 0.5;
  TSF::Fitting_error e;
  e.patches.resize(surface.number_of_bezier_elements());
  auto make_far = [&](std::size_t patch, std::size_t vertex, std::size_t face) {
    TSF::Fitting_error::Patch_error& pe = e.patches[patch];
    pe.mesh_samples = 3;
    pe.max_distance_mesh_to_surface = pe.max_distance_surface_to_mesh = pe.max_distance = far;
    pe.farthest_mesh_sample.kind = TSF::Fitting_error::VERTEX;
    pe.farthest_mesh_sample.index = vertex;
    pe.farthest_mesh_sample.u = 0.25;
    pe.farthest_mesh_sample.v = 0.5;
    pe.farthest_mesh_sample.point = {{1., 2., 3.}};
    pe.farthest_surface_sample.face = face;
    pe.farthest_surface_sample.u = 0.75;
    pe.farthest_surface_sample.v = 1.0;
    pe.farthest_surface_sample.closest_point = {{4., 5., 6.}};
  };
  make_far(0, 0, 0); // vertex 0 and face 0 on the boundary
  make_far(5, 1, 1); // inside
  I::Mesh_border_flags border;
  border.vertex = {1, 0};
  border.face = {1, 0};
  I::Fitting_samples samples;
  EXPECT_EQ(I::add_distance_corrections(surface, e, threshold, 2.0, border, samples), 3u);
  ASSERT_EQ(samples.positions.size(), 3u);
  // Patch 0: only its grid point, at its parameter, aimed at its closest mesh point.
  const TSF::T_mesh::Box& b = mesh.elements()[0].box;
  const I::Position_sample& s = samples.positions[0];
  EXPECT_DOUBLE_EQ(s.u, (double(b.x0) + 0.75 * double(b.x1 - b.x0)) * surface.unit());
  EXPECT_DOUBLE_EQ(s.v, double(b.y1) * surface.unit());
  EXPECT_EQ(s.point, Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(s.weight, 2.0);
  EXPECT_FALSE(s.vertex);
  // Patch 5: both.
  EXPECT_EQ(samples.positions[1].point, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(samples.positions[2].point, Eigen::Vector3d(4, 5, 6));
  // Nothing where the surface is within the threshold.
  e.patches[0].max_distance_mesh_to_surface = e.patches[0].max_distance_surface_to_mesh = threshold;
  e.patches[5] = e.patches[0];
  EXPECT_EQ(I::add_distance_corrections(surface, e, threshold, 2.0, border, samples), 0u);
}

// A vertex sample weighs a third of its faces' area; a border vertex, with faces on one side only,
// at least half a vertex of mean area, so that a sliver or the tip of an ear on a ragged rim
// still holds the surface's edge. On a grid with alternating diagonals the border vertices with
// one or two triangles are lifted to the floor; those with three or four and the inner ones keep
// their area.
TEST(FitTSpline, BorderVerticesWeighAtLeastHalfAVertexOfMeanArea)
{
  const Parameterized_mesh grid = tsf_test::bump(4, 4, 0.0, 2, 2, 1, 8, 8); // flat: 9 x 9 vertices
  const I::Fitting_samples samples = samples_of(grid);
  const double mean = samples.area / double(num_vertices(grid.mesh));
  EXPECT_NEAR(samples.area, 16, 1e-12);
  std::vector<double> area(num_vertices(grid.mesh), 0);
  for(auto f : faces(grid.mesh))
    for(auto v : CGAL::vertices_around_face(halfedge(f, grid.mesh), grid.mesh))
      area[std::size_t(v)] += 0.125 / 3; // every triangle has area 1/8
  std::size_t v = 0, lifted = 0;
  for(const I::Position_sample& p : samples.positions)
  {
    if(!p.vertex)
      continue;
    const bool border = bool(CGAL::is_border(Fit_mesh::Vertex_index(Fit_mesh::size_type(v)), grid.mesh));
    EXPECT_EQ(p.on_border, border) << v;
    EXPECT_NEAR(p.weight, border ? std::max(area[v], 0.5 * mean) : area[v], 1e-12) << v;
    lifted += border && area[v] < 0.5 * mean ? 1 : 0;
    ++v;
  }
  EXPECT_EQ(v, 81u);
  EXPECT_EQ(lifted, 20u); // 4 corners and 16 border vertices with two triangles
}

// A patch whose mean normal error is above 1 (folded) is recorded once; in the next fits the
// element that holds the record gets the stiffer thin plate and bends less. On a bump, the
// element under the peak keeps less than a hundredth of its bending energy. Folds that follow a
// crumple of the mesh, and folds on more than 1% of the patches, are left alone.
TEST(FitTSpline, AFoldedPatchGetsAStifferThinPlate)
{
  const Parameterized_mesh bump = tsf_test::bump(4, 4, 0.6, 2.05, 2.05, 0.3, 80, 80);
  TSF::T_mesh mesh;
  ASSERT_TRUE(mesh.initialize_uniform(bump.complex, bump.complex.ticks(0.125)).ok); // 32 x 32 elements
  Surface surface(mesh);
  const std::size_t n = surface.number_of_bezier_elements(), peak = surface.locate_element(0, 2.05, 2.05);
  TSF::Fitting_error e;
  e.patches.resize(n);
  e.patches[peak].mean_normal_error = 1.5;
  e.patches[(peak + 1) % n].mean_normal_error = 0.9; // turned, not folded
  e.patches[(peak + 2) % n].mean_normal_error = 1.5;  // folded where the mesh is crumpled
  e.patches[(peak + 2) % n].mean_facet_deviation = 0.8;

  I::Fitting_samples samples = samples_of(bump);
  I::Fitting_problem problem;
  problem.fold_stiffness = 1e6;
  I::Cell_statistics statistics;
  auto bending = [&](std::size_t element) {
    Eigen::MatrixXd points(Eigen::Index(surface.number_of_control_points()), 3);
    for(std::size_t i = 0; i < surface.number_of_control_points(); ++i)
      for(int k = 0; k < 3; ++k)
        points(Eigen::Index(i), k) = surface.control_point_coordinates()[i][std::size_t(k)];
    return I::thin_plate_energy(problem.system.bezier_points(element, points),
                                I::thin_plate_row_weights(problem.element_size[element][0], problem.element_size[element][1]));
  };
  problem.set_mesh(surface, samples, statistics);
  ASSERT_TRUE(I::fit_control_points(surface, problem, I::Global_fit_options()).ok);
  const double soft = bending(peak);

  EXPECT_EQ(I::add_fold_corrections(surface, e, problem.stiffness, samples.folds), 1u);
  ASSERT_EQ(samples.folds.size(), 1u);
  EXPECT_EQ(surface.locate_element(samples.folds[0].patch, samples.folds[0].u, samples.folds[0].v), peak);
  problem.set_mesh(surface, samples, statistics);
  for(std::size_t i = 0; i < n; ++i)
    EXPECT_EQ(problem.stiffness[i], i == peak ? 1e6 : 1.0) << i;
  EXPECT_EQ(I::add_fold_corrections(surface, e, problem.stiffness, samples.folds), 0u); // already stiff
  TSF::Fitting_error everywhere = e; // not isolated folds: left alone
  for(std::size_t i = 0; i < n; i += 16)
    everywhere.patches[i].mean_normal_error = 1.5;
  std::vector<TSF::Chart_point> none;
  EXPECT_EQ(I::add_fold_corrections(surface, everywhere, std::vector<double>(n, 1.0), none), 0u);
  ASSERT_TRUE(I::fit_control_points(surface, problem, I::Global_fit_options()).ok);
  const double stiff = bending(peak);
  std::cout << "bending energy of the element under the peak: " << soft << " soft, " << stiff << " stiff\n";
  EXPECT_GT(soft, 0);
  EXPECT_LT(stiff, 0.01 * soft);
}

// An element is refined for its position error down to half a vertex spacing, for its normal
// error only while it is at least 6 spacings across and that error is systematic (its bias at
// least half of it): below, refining crumples and creases costs control points and does not
// lower the normal error.
TEST(FitTSpline, NormalErrorsRefineOnlyElementsOfSixSpacingsOrMore)
{
  TSF::Rectangle_complex complex;
  complex.add_rectangle(1 << 20, 1 << 20);
  ASSERT_TRUE(complex.finalize().ok);
  TSF::T_mesh mesh;
  ASSERT_TRUE(mesh.initialize_uniform(complex, 1 << 18).ok); // 4 x 4 elements
  ASSERT_EQ(mesh.number_of_elements(), 16u);
  I::Marking_options options;
  options.distance_target = 1;
  options.normal_target = 0.1;
  std::vector<I::Element_error> errors(16);
  std::vector<double> resolution(16, 10.0);
  errors[0] = I::Element_error{0, 0.3, 0.3};  // systematic, 10 spacings: refined
  errors[1] = I::Element_error{0, 0.3, 0.3};  // systematic, 4 spacings: not refined for normals
  resolution[1] = 4;
  errors[2] = I::Element_error{0, 0.3, 0.05}; // scatter, not bias: not refined
  errors[3] = I::Element_error{2, 0, 0};      // position, 1 spacing: refined
  resolution[3] = 1;
  errors[4] = I::Element_error{2, 0, 0};      // position, below half a spacing: not refined
  resolution[4] = 0.4;
  std::vector<std::size_t> marked = I::elements_to_refine(mesh, errors, resolution, options);
  std::sort(marked.begin(), marked.end());
  EXPECT_EQ(marked, (std::vector<std::size_t>{0, 3}));
}

// A cap far too small for the tolerance: not converged, the best measured surface kept, a message.
TEST(FitTSpline, ControlPointCapGivesTheBestSurfaceAndAMessage)
{
  const Parameterized_mesh torus = tsf_test::torus_of_revolution(2, 0.8, 96, 48);
  Surface s;
  const std::size_t cap = 200;
  const TSF::Fitting_result f =
      TSF::fit_T_spline_on_layout(torus.mesh, torus.complex, torus.chart, s,
                                  TSF::parameters::position_tolerance(0.00002).normal_tolerance(0.1).max_control_points(cap));
  print("torus at 0.002% with at most 200 control points", f);
  EXPECT_FALSE(f.converged);
  EXPECT_FALSE(f.message.empty());
  EXPECT_LE(s.number_of_control_points(), cap);
  EXPECT_EQ(f.control_points, s.number_of_control_points());
  EXPECT_GT(f.error.relative_Hausdorff_distance, 0.00002);
  // The result's measurement is the returned surface's, and no measured round was better.
  const TSF::Fitting_error again = TSF::measure_fitting_error(torus.mesh, TSF::make_bezier_patch_complex(s));
  EXPECT_NEAR(again.relative_Hausdorff_distance, f.error.relative_Hausdorff_distance,
              1e-9 + 1e-6 * f.error.relative_Hausdorff_distance);
  for(const TSF::Fitting_round& round : f.rounds)
  {
    if(round.measured)
    {
      EXPECT_GE(std::max(round.position_error / 0.00002, round.normal_error / 0.1) * (1 + 1e-12),
                std::max(f.error.relative_Hausdorff_distance / 0.00002, f.error.max_cell_normal_error / 0.1));
    }
  }
}

// Local refinement pays on a localised feature: the adaptive fit against the smallest uniform
// tensor-product grid meeting the same tolerances.
TEST(FitTSpline, AdaptiveFitNeedsAtMostHalfTheControlPointsOfTheUniformBaseline)
{
  const Parameterized_mesh bump = tsf_test::bump(4, 4, 0.6, 2.3, 1.8, 0.3, 160, 160);
  Surface s;
  const TSF::Fitting_result f = TSF::fit_T_spline_on_layout(bump.mesh, bump.complex, bump.chart, s,
                                                            TSF::parameters::position_tolerance(0.001).normal_tolerance(0.1));
  print("bump at 0.1%", f);
  ASSERT_TRUE(f.converged) << f.message;
  const tsf_test::Uniform_fit u = tsf_test::uniform_fit_baseline(bump, 0.001, 0.1);
  ASSERT_TRUE(u.converged);
  EXPECT_EQ(u.best_control_points, u.control_points); // the converged grid is the closest one
  const double ratio = double(f.control_points) / double(u.control_points);
  std::cout << "bump: adaptive " << f.control_points << " / uniform " << u.control_points << " control points = " << ratio
            << " (uniform search " << u.seconds << " s)\n";
  RecordProperty("adaptive_over_uniform", std::to_string(ratio));
  EXPECT_LE(ratio, 0.5);
}

// A real mesh end to end: kitten (genus 1) through the conformal net.
struct Kitten
{
  Fit_mesh mesh;
  TSF::Rectangle_complex complex;
  std::vector<TSF::Chart_point> chart;
};

void kitten_layout(Kitten& k)
{
  const std::string path = tsf_test::find_mesh("kitten.off");
  ASSERT_FALSE(path.empty());
  ASSERT_TRUE(TSF::read_and_check_mesh(path, k.mesh).is_valid());
  const auto b = TSF::compute_holomorphic_basis(k.mesh);
  const auto sel = TSF::select_holomorphic_form(b);
  ASSERT_TRUE(sel.status.is_ok()) << sel.status.message;
  const auto net = TSF::compute_conformal_net(k.mesh, b, sel);
  ASSERT_TRUE(net.is_valid()) << net.status.message;
  ASSERT_TRUE(net.validation.complex_finalized) << net.validation.complex_message;
  k.complex = net.complex;
  k.chart = net.chart;
}

// The pipeline runs on the real layout (a twisted torus, fitted on its commensurate chart) and
// what it reports is the honest measurement of the surface it returns. Capped to stay fast.
// An annulus is one rectangle glued to itself across the seam of its cylinder map. The border
// edges that cross the seam have their ends at the two far ends of the rectangle, and the
// midpoint of their chart points on the far side of the surface: that sample once pulled a planar
// annulus and a circular tube 40% of their diagonals off (522 control points and a folded cell
// where 49 now do). Every sample's chart point must lie at its own angle around the axis, and
// both shapes converge at once with few control points.
TEST(FitTSpline, AnAnnulusIsFittedAcrossTheSeamOfItsCylinder)
{
  struct Case
  {
    const char* name;
    tsf_test::Mesh mesh;
    std::size_t max_control_points;
  };
  const double pi = std::acos(-1.0);
  const int around = 48;
  for(const Case& c : {Case{"planar annulus 1 < r < 2", tsf_test::make_annulus(1, 2, around, 8), 40},
                       Case{"open cylinder of radius 1 and height 3", tsf_test::make_cylinder(1, 3, around, 30), 60}})
  {
    const auto net = TSF::compute_conformal_net(c.mesh, TSF::parameters::position_tolerance(0.002));
    ASSERT_TRUE(net.is_valid()) << c.name << ": " << net.failure_reason();
    ASSERT_EQ(net.complex.number_of_rectangles(), 1u) << c.name;
    // The chart's u runs around the axis (either way, with the orientation of the faces): its
    // angle differs from the point's by one constant.
    const double width = double(net.complex.width(0)) * net.complex.unit();
    const I::Fitting_samples samples = I::make_fitting_samples(c.mesh, get(CGAL::vertex_point, c.mesh),
                                                               get(CGAL::vertex_index, c.mesh), net.complex, net.chart);
    double worst = std::numeric_limits<double>::infinity();
    for(double sign : {1.0, -1.0})
    {
      auto angle_off = [&](const I::Position_sample& p) {
        const double d = std::atan2(p.point.y(), p.point.x()) - sign * 2 * pi * p.u / width;
        return d - 2 * pi * std::floor(d / (2 * pi));
      };
      const double offset = angle_off(samples.positions.front());
      double largest = 0;
      for(const I::Position_sample& p : samples.positions)
      {
        const double d = std::abs(angle_off(p) - offset);
        largest = std::max(largest, std::min(d, 2 * pi - d));
      }
      worst = std::min(worst, largest);
    }
    EXPECT_LT(worst, 2 * pi / around) << c.name << ": a sample's chart point is not at its angle around the axis";
    std::size_t border_midpoints = 0;
    for(const I::Position_sample& p : samples.positions)
      border_midpoints += p.on_border && !p.vertex ? 1 : 0;
    EXPECT_GE(border_midpoints, std::size_t(2 * around - 2)) << c.name; // both circles, all but the seam's edges

    Surface s;
    const TSF::Fitting_result f = TSF::fit_T_spline_on_layout(c.mesh, net.complex, net.chart, s,
                                                              TSF::parameters::position_tolerance(0.002).normal_tolerance(0.1));
    print(c.name, f);
    EXPECT_TRUE(f.converged) << c.name << ": " << f.message;
    EXPECT_LE(f.control_points, c.max_control_points) << c.name;
    EXPECT_LE(f.error.relative_Hausdorff_distance, 0.002) << c.name;
    EXPECT_LE(f.error.max_cell_normal_error, 0.02) << c.name;
  }
}

TEST(FitTSpline, KittenThroughTheConformalNetRunsEndToEnd)
{
  Kitten k;
  kitten_layout(k);
  if(HasFatalFailure())
    return;
  Surface s;
  const TSF::Fitting_result f = TSF::fit_T_spline_on_layout(
      k.mesh, k.complex, k.chart, s, TSF::parameters::position_tolerance(0.002).normal_tolerance(0.1).max_control_points(2500));
  print("kitten at 0.2% / 0.1, at most 2500 control points", f);
  EXPECT_LE(s.number_of_control_points(), 2500u);
  EXPECT_EQ(f.control_points, s.number_of_control_points());
  EXPECT_NE(f.chart_shear, 0.0); // the kitten's lattice has a twist
  EXPECT_LE(std::abs(f.chart_shear), 0.1);
  EXPECT_LT(f.error.relative_Hausdorff_distance, 0.01);
  if(!f.converged)
  {
    EXPECT_FALSE(f.message.empty());
  }
  const TSF::Fitting_error again = TSF::measure_fitting_error(k.mesh, TSF::make_bezier_patch_complex(s));
  EXPECT_NEAR(again.relative_Hausdorff_distance, f.error.relative_Hausdorff_distance,
              1e-9 + 1e-6 * f.error.relative_Hausdorff_distance);
}

// KNOWN FAILURE (disabled): kitten.off has a crease at vertices 54 / 9943 (the only two edges of
// the mesh with a dihedral angle above 60 degrees); the loop stagnates there at about 0.45-0.6%
// position and a per-patch mean normal error above 1, and tiny patches elsewhere exceed 0.1 on
// facet noise. Run with --gtest_also_run_disabled_tests (about a minute).
TEST(FitTSpline, DISABLED_KittenThroughTheConformalNetConverges)
{
  Kitten k;
  kitten_layout(k);
  if(HasFatalFailure())
    return;
  Surface s;
  const TSF::Fitting_result f = TSF::fit_T_spline_on_layout(k.mesh, k.complex, k.chart, s,
                                                            TSF::parameters::position_tolerance(0.002).normal_tolerance(0.1));
  print("kitten at 0.2% / 0.1", f);
  EXPECT_TRUE(f.converged) << f.message;
  EXPECT_LE(f.error.relative_Hausdorff_distance, 0.002);
  EXPECT_LE(f.error.max_cell_normal_error, 0.1);
}

namespace {

// A trough over [0, 4] x [0, 1]: a flat band 1 wide between two walls of slope 1/2 that start
// with fillets of radius 0.3, the band spanned by triangles ten times longer than the mesh's
// other edges, as on the flat bottom of a jug. Its vertices leave the band's inside to the
// regularisation, and a surface through them alone sags there (it continues the walls' bending;
// botijo's bottom was 4.8% off).
double trough_height(double x)
{
  const double d = std::abs(x - 2) - 0.5, r = 0.3;
  return d <= 0 ? 0. : d <= r ? d * d / (4 * r) : 0.5 * d - r / 4;
}

Parameterized_mesh trough()
{
  Parameterized_mesh p;
  p.complex = TSF::Rectangle_complex(1.0 / 1048576);
  const TSF::Rectangle_complex::Length wt = p.complex.ticks(4), ht = p.complex.ticks(1);
  TSF::make_rectangle_complex(wt, ht, p.complex);
  const double w = double(wt) * p.complex.unit(), h = double(ht) * p.complex.unit();
  // Columns every 0.1 on the walls, none inside the band [1.5, 2.5].
  tsf_test::make_chart_grid(
      p, 31, 10, false, false, 0, [&](int i) { return w / 4 * (i <= 15 ? 0.1 * i : 2.5 + 0.1 * (i - 16)); },
      [&](int j) { return h * j / 10; }, [&](double x, double y) { return Fit_kernel::Point_3(x, y, trough_height(x)); });
  return p;
}

// The distance from (x, z) to the trough's profile, on a dense polyline of it.
double distance_to_trough(double x, double z)
{
  double best = HUGE_VAL;
  for(int i = 0; i <= 8000; ++i)
  {
    const double t = 4.0 * i / 8000;
    best = std::min(best, std::hypot(x - t, z - trough_height(t)));
  }
  return best;
}

} // namespace

TEST(FitTSpline, AFlatBandSpannedByLongTrianglesIsHeldBySamplesInsideThem)
{
  const Parameterized_mesh t = trough();
  // Pieces about two typical edges long, from six typical edges on, at most 12 splits.
  EXPECT_EQ(I::large_face_subdivisions(1.005, 0.1), 5);
  EXPECT_EQ(I::large_face_subdivisions(0.5, 0.1), 1);
  EXPECT_EQ(I::large_face_subdivisions(100, 0.1), 12);
  // The band's 20 faces are 1.005 long, against a median edge a little above 0.1 (the walls' edges
  // are 0.1 long in the plane, longer in space): split 4 times, 16 samples each, on the face and
  // sharing its area.
  const I::Fitting_samples samples = samples_of(t);
  std::size_t inner = 0;
  double inner_weight = 0, off_band = 0;
  for(const I::Position_sample& p : samples.positions)
    if(!p.vertex && !p.on_border)
    {
      ++inner;
      inner_weight += p.weight;
      off_band = std::max({off_band, std::abs(p.point.z()), 1.5 - p.point.x(), p.point.x() - 2.5});
      // At its own chart point: the chart is (x, y) scaled by w / 4.
      EXPECT_NEAR(p.u, p.point.x() * double(t.complex.width(0)) * t.complex.unit() / 4, 1e-12);
    }
  EXPECT_EQ(inner, 20u * 16u);
  EXPECT_NEAR(inner_weight, 1.0, 1e-12);
  EXPECT_LE(off_band, 1e-12);

  Surface s;
  const TSF::Fitting_result f = TSF::fit_T_spline_on_layout(t.mesh, t.complex, t.chart, s,
                                                            TSF::parameters::position_tolerance(0.001).normal_tolerance(1.0));
  print("trough with a band of long triangles at 0.1%", f);
  // Through the vertices alone: 0.187%, with 157 control points, stuck at the resolution of the mesh.
  EXPECT_TRUE(f.converged) << f.message;
  EXPECT_LE(f.error.relative_Hausdorff_distance, 0.001);
  // Surface to trough, analytically, on a grid over the band and its fillets.
  const double w = double(s.complex().width(0)) * s.unit(), h = double(s.complex().height(0)) * s.unit();
  double sag = 0;
  for(int i = 0; i <= 40; ++i)
    for(int j = 0; j <= 10; ++j)
    {
      const Fit_kernel::Point_3 q = s.point(0, w / 4 * (1.2 + 0.04 * i), h * j / 10);
      sag = std::max(sag, distance_to_trough(q.x(), q.z()));
    }
  std::cout << "surface to trough (analytic) " << sag / f.error.bbox_diagonal << "\n";
  EXPECT_LE(sag / f.error.bbox_diagonal, 0.001);
}

// A flat grid whose chart squeezes one row of faces into slivers (its vertices' chart points
// moved to 1% of a row below the next row, their 3D points left): those faces' Jacobians
// stretch by 100 and are unstretched, to the rotation of the chart (the identity) times the
// smaller singular value; the row below stretches by 1.99 and keeps its Jacobian.
TEST(FitTSpline, AChartSliverOfAFaceThatIsNotOneLosesItsStretch)
{
  Eigen::Matrix<double, 3, 2> J;
  J << 3, 0, 0, 0.5, 0, 0;
  EXPECT_NEAR(I::chart_distortion(J), 6, 1e-12);
  const Eigen::Matrix<double, 3, 2> unstretched = I::unstretched_jacobian(J);
  EXPECT_LE((unstretched - 0.5 * Eigen::Matrix<double, 3, 2>::Identity()).norm(), 1e-12);

  const int n = 8;
  Parameterized_mesh p = tsf_test::bump(1, 1, 0, 0.5, 0.5, 1, n, n);
  const double h = double(p.complex.height(0)) * p.complex.unit() / n;
  for(int i = 0; i <= n; ++i)
    p.chart[std::size_t(4 * (n + 1) + i)].v = h * (5 - 0.01);
  const I::Fitting_samples samples = samples_of(p);
  EXPECT_EQ(samples.tangents.size(), std::size_t(2 * n * n));
  EXPECT_EQ(samples.stretched_faces, std::size_t(2 * n));
  std::size_t slivers = 0;
  for(const I::Tangent_sample& t : samples.tangents)
  {
    const double row = t.point.y() * n; // 3D and flat (before the squeeze) agree on the grid
    if(row > 4 && row < 5)
    {
      ++slivers;
      // 3D per flat is 1 along the rows, 100 across them before: 1 in both directions after.
      EXPECT_NEAR(t.du.x(), 1, 1e-9);
      EXPECT_NEAR(t.dv.y(), 1, 1e-9);
      EXPECT_NEAR(t.du.y() * t.du.y() + t.dv.x() * t.dv.x(), 0, 1e-18);
    }
    else if(row > 3 && row < 4)
      EXPECT_NEAR(t.dv.y(), 1 / 1.99, 1e-9); // flat rows 1.99 times as high: kept
  }
  EXPECT_EQ(slivers, std::size_t(2 * n));
}

// Wrong inputs give a message, not a crash.
TEST(FitTSpline, RefusesAChartOfTheWrongSize)
{
  const Parameterized_mesh bump = tsf_test::bump(1, 1, 0.1, 0.5, 0.5, 0.2, 8, 8);
  Surface s;
  std::vector<TSF::Chart_point> chart = bump.chart;
  chart.pop_back();
  const TSF::Fitting_result f = TSF::fit_T_spline_on_layout(bump.mesh, bump.complex, chart, s);
  EXPECT_FALSE(f.converged);
  EXPECT_NE(f.message.find("chart"), std::string::npos) << f.message;
}

// A T-mesh much finer than the data, without thin plate or derivative terms: the normal
// equations are singular along the control points no sample sees. The global step then adds a
// ridge toward the current control points and still interpolates the samples.
TEST(FitTSpline, SingularNormalEquationsAreSolvedWithARidge)
{
  const Parameterized_mesh torus = tsf_test::torus_of_revolution(2, 0.8, 12, 6);
  TSF::T_mesh mesh;
  const TSF::Rectangle_complex::Length longest = std::max(torus.complex.width(0), torus.complex.height(0));
  ASSERT_TRUE(mesh.initialize_uniform(torus.complex, longest / 48).ok);
  Surface s(mesh);
  ASSERT_GT(s.number_of_control_points(), 8 * torus.mesh.number_of_vertices());
  const I::Fitting_samples samples = samples_of(torus);
  I::Fitting_problem problem;
  I::Cell_statistics statistics;
  problem.set_mesh(s, samples, statistics);
  I::Global_fit_options bare;
  bare.derivative_weight = 0;
  bare.smoothing = 0;
  bare.iterations = 1;
  const I::Global_fit_report r = I::fit_control_points(s, problem, bare);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_GT(r.ridge, 0.);
  double worst = 0;
  for(const I::Position_sample& p : samples.positions)
  {
    const Fit_kernel::Point_3 q = s.point(p.patch, p.u, p.v);
    worst = std::max(worst, (Eigen::Vector3d(q.x(), q.y(), q.z()) - p.point).norm());
  }
  std::cout << "ridge " << r.ridge << ", largest residual " << worst / samples.bbox_diagonal << " (relative)\n";
  EXPECT_LE(worst / samples.bbox_diagonal, 1e-4);
}
