// The whole conversion through the library call fit_T_spline(): the topologies it refuses (with
// the reason), the stages a visitor sees, thinning for the parameterization with the fit and the
// measurement on the full input, a kinked disk rim, and how a missed tolerance is explained.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/T_spline_fitting.h>

#include "t_spline_test_support.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace TSF = CGAL::T_spline_fitting;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

namespace {

struct Stage_recorder : TSF::Default_fitting_visitor
{
  std::vector<std::string> started, finished;
  void stage_started(const std::string& s) override { started.push_back(s); }
  void stage_finished(const std::string& s, double) override { finished.push_back(s); }
};

} // namespace

TEST(ConvertMesh, RefusesTopologiesItDoesNotConvertYetAndSaysWhy)
{
  Mesh tetrahedron;
  std::istringstream off("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  ASSERT_TRUE(CGAL::IO::read_OFF(off, tetrahedron));
  TSF::T_spline_surface<K> surface;
  const TSF::Fitting_report r = TSF::fit_T_spline(tetrahedron, surface);
  EXPECT_EQ(r.status, TSF::Fitting_report::UNSUPPORTED_INPUT);
  EXPECT_NE(r.message.find("genus 0"), std::string::npos) << r.message;
  EXPECT_FALSE(r.result.has_value());
  EXPECT_EQ(surface.number_of_control_points(), 0u);
}

TEST(ConvertMesh, ATriangleIsRefusedUnsplitAndConvertedOnceItsChecksSplitAnEdge)
{
  // A disk whose boundary has 3 vertices has no rectangle map (one corner per boundary vertex):
  // the library call says what to do, and the checks do it.
  std::istringstream off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  Mesh triangle;
  ASSERT_TRUE(CGAL::IO::read_OFF(off, triangle));
  TSF::T_spline_surface<K> surface;
  const TSF::Fitting_report refused = TSF::fit_T_spline(triangle, surface);
  EXPECT_EQ(refused.status, TSF::Fitting_report::UNSUPPORTED_INPUT);
  EXPECT_NE(refused.message.find("only 3 vertices"), std::string::npos) << refused.message;
  EXPECT_NE(refused.message.find("check_and_repair_mesh()"), std::string::npos) << refused.message;

  Mesh split;
  const TSF::Mesh_check_result checked = TSF::check_and_repair_mesh(triangle, split);
  ASSERT_TRUE(checked.is_valid()) << checked.problem.message();
  ASSERT_EQ(checked.facts.repairs.split_boundary_edges, 1u);
  const TSF::Fitting_report r = TSF::fit_T_spline(split, surface);
  EXPECT_EQ(r.status, TSF::Fitting_report::CONVERGED) << r.message;
  EXPECT_LE(std::max(r.error.relative_max_distance_mesh_to_surface, r.error.relative_max_distance_surface_to_mesh),
            0.002);
  EXPECT_LT(r.error.max_cell_normal_error, 1e-9) << "the surface is the triangle's plane";
}

TEST(ConvertMesh, ThinnedParameterizationFitsTheFullInput)
{
  // 4608 vertices, thinned to 1500 for the conformal structure and the net.
  std::istringstream off(tsf_test::torus_off(96, 48));
  Mesh torus;
  ASSERT_TRUE(CGAL::IO::read_OFF(off, torus));
  TSF::T_spline_surface<K> surface;
  Stage_recorder stages;
  const TSF::Fitting_report r = TSF::fit_T_spline(
      torus, surface,
      TSF::parameters::position_tolerance(0.002).normal_tolerance(0.1).thinning_threshold(3000).thinning_target(1500)
          .visitor(std::ref(stages)));
  ASSERT_EQ(r.status, TSF::Fitting_report::CONVERGED) << r.message;
  EXPECT_EQ(stages.started, (std::vector<std::string>{"topology", "thinning", "layout", "fitting"}));
  EXPECT_EQ(stages.finished, stages.started);
  ASSERT_TRUE(r.layout.has_value());
  EXPECT_TRUE(r.layout->valid);
  EXPECT_EQ(r.layout->method, "genus-1 lattice");
  // The honest measurement is against the full input: every vertex, edge and face was sampled.
  EXPECT_EQ(r.error.number_of_mesh_samples, torus.number_of_vertices() + torus.number_of_edges() + torus.number_of_faces());
  EXPECT_LE(r.result->max_distance_mesh_to_surface, 0.002);
  EXPECT_LE(r.result->max_distance_surface_to_mesh, 0.002);
  EXPECT_LE(r.result->max_cell_normal_error, 0.1);
  EXPECT_EQ(r.result->control_points, surface.number_of_control_points());
  bool noted = false;
  for(const std::string& n : r.notes)
    noted = noted || n.find("thinned") != std::string::npos;
  EXPECT_TRUE(noted);
}

// Two tori, the second half as large and far away: each component is fitted on its own and the
// surfaces are joined into one. The tolerance is held in model units of the whole input, so the
// smaller torus gets the larger relative tolerance, and an independent measurement of the joined
// surface against the whole mesh agrees.
TEST(ConvertMesh, ComponentsAreFittedOneByOneIntoOneSurface)
{
  std::istringstream big_off(tsf_test::torus_off(64, 32)), small_off(tsf_test::torus_off(64, 32));
  Mesh mesh, small;
  ASSERT_TRUE(CGAL::IO::read_OFF(big_off, mesh));
  ASSERT_TRUE(CGAL::IO::read_OFF(small_off, small));
  for(Mesh::Vertex_index v : small.vertices())
    small.point(v) = K::Point_3(10 + small.point(v).x() / 2, small.point(v).y() / 2, small.point(v).z() / 2);
  CGAL::copy_face_graph(small, mesh);
  TSF::T_spline_surface<K> surface;
  const TSF::Fitting_report r =
      TSF::fit_T_spline(mesh, surface, TSF::parameters::position_tolerance(0.002).normal_tolerance(0.1));
  ASSERT_EQ(r.status, TSF::Fitting_report::CONVERGED) << r.message;
  ASSERT_EQ(r.input.components.size(), 2u);
  ASSERT_EQ(r.components.size(), 2u);
  std::size_t control_points = 0;
  for(std::size_t k = 0; k < 2; ++k)
  {
    const TSF::Fitting_report& part = r.components[k];
    EXPECT_EQ(part.status, TSF::Fitting_report::CONVERGED) << part.message;
    EXPECT_NEAR(part.position_tolerance, 0.002 * r.input.bbox_diagonal / r.input.components[k].bbox_diagonal, 1e-12);
    EXPECT_EQ(part.layout->method, "genus-1 lattice");
    control_points += part.result->control_points;
  }
  EXPECT_GT(r.components[1].position_tolerance, r.components[0].position_tolerance);
  EXPECT_EQ(surface.number_of_control_points(), control_points);
  EXPECT_EQ(r.result->control_points, control_points);
  EXPECT_LE(std::max(r.result->max_distance_mesh_to_surface, r.result->max_distance_surface_to_mesh), 0.002);
  EXPECT_LE(r.result->max_cell_normal_error, 0.1);
  ASSERT_EQ(r.error.vertex_distances.size(), mesh.number_of_vertices());
  EXPECT_LE(*std::max_element(r.error.vertex_distances.begin(), r.error.vertex_distances.end()),
            0.002 * r.input.bbox_diagonal);
  EXPECT_GT(r.error.vertex_distances.back(), 0.) << "the small torus's vertices are measured too";

  const TSF::Fitting_error again = TSF::measure_fitting_error(mesh, TSF::make_bezier_patch_complex(surface));
  EXPECT_LE(std::max(again.relative_max_distance_mesh_to_surface, again.relative_max_distance_surface_to_mesh), 0.002);
  EXPECT_NEAR(again.relative_max_distance_mesh_to_surface, r.result->max_distance_mesh_to_surface,
              0.05 * r.result->max_distance_mesh_to_surface);
  EXPECT_LE(again.max_cell_normal_error, 0.1);

  // The native file holds both components and reads back to the same text.
  std::ostringstream text;
  TSF::IO::write_tspline(text, surface);
  TSF::T_spline_surface<K> back;
  TSF::Input_problem problem;
  ASSERT_TRUE(TSF::IO::read_tspline_text(text.str(), "two_tori.tspline", back, problem)) << problem.message();
  EXPECT_EQ(back.number_of_control_points(), surface.number_of_control_points());
  std::ostringstream rewritten;
  TSF::IO::write_tspline(rewritten, back);
  EXPECT_EQ(rewritten.str(), text.str());
}

// The parameterization runs on a copy whose vertices copy_face_graph numbers in its own order; the
// chart must come back to the input's numbering. A torus whose file lists its vertices shuffled
// converts exactly like the ordered one.
TEST(ConvertMesh, VertexOrderOfTheFileDoesNotMatter)
{
  auto fit = [](const std::string& off, std::size_t& control_points) {
    std::istringstream in(off);
    Mesh m;
    EXPECT_TRUE(CGAL::IO::read_OFF(in, m));
    TSF::T_spline_surface<K> surface;
    const TSF::Fitting_report r = TSF::fit_T_spline(m, surface);
    control_points = surface.number_of_control_points();
    return r;
  };
  const std::string ordered = tsf_test::torus_off(64, 32);
  // Shuffle the vertex records and renumber the faces.
  std::istringstream in(ordered);
  std::string magic;
  std::size_t nv = 0, nf = 0, ne = 0;
  in >> magic >> nv >> nf >> ne;
  std::vector<std::string> points(nv);
  in >> std::ws;
  for(std::string& p : points)
    std::getline(in, p);
  std::vector<std::size_t> new_index(nv);
  for(std::size_t i = 0; i < nv; ++i)
    new_index[i] = (i * 977) % nv; // 977 is prime to 2048: a permutation
  std::vector<std::string> shuffled_points(nv);
  for(std::size_t i = 0; i < nv; ++i)
    shuffled_points[new_index[i]] = points[i];
  std::ostringstream out;
  out << "OFF\n" << nv << " " << nf << " 0\n";
  for(const std::string& p : shuffled_points)
    out << p << "\n";
  for(std::size_t f = 0; f < nf; ++f)
  {
    std::size_t k = 0, a = 0, b = 0, c = 0;
    in >> k >> a >> b >> c;
    out << "3 " << new_index[a] << " " << new_index[b] << " " << new_index[c] << "\n";
  }
  std::size_t ordered_points = 0, shuffled_control_points = 0;
  const TSF::Fitting_report a = fit(ordered, ordered_points);
  const TSF::Fitting_report b = fit(out.str(), shuffled_control_points);
  ASSERT_EQ(a.status, TSF::Fitting_report::CONVERGED) << a.message;
  ASSERT_EQ(b.status, TSF::Fitting_report::CONVERGED) << b.message;
  EXPECT_NEAR(double(shuffled_control_points), double(ordered_points), 0.1 * double(ordered_points));
  EXPECT_LE(b.result->max_distance_mesh_to_surface, 0.002);
}

namespace {

/// Fits the shared mesh `file` at 0.2% / 0.1; skips the test when the mesh is not there (the
/// caller returns when the test is skipped or has failed).
void fit_shared_mesh(const std::string& file, TSF::T_spline_surface<K>& surface, TSF::Fitting_report& r)
{
  const std::string path = tsf_test::find_mesh(file);
  if(path.empty())
    GTEST_SKIP() << file << " (shared development meshes) not found";
  Mesh m;
  ASSERT_TRUE(TSF::read_and_check_mesh(path, m).is_valid());
  r = TSF::fit_T_spline(m, surface, TSF::parameters::position_tolerance(0.002));
}

bool skipped_or_failed() { return testing::Test::IsSkipped() || testing::Test::HasFatalFailure(); }

/// A closed mesh of genus >= 2 from the shared meshes gets a measured surface at 0.2% / 0.1, and
/// the report says that its T-mesh is not analysis-suitable when, and only when, it is not.
void expect_measured_surface(const std::string& file, std::size_t rectangles)
{
  TSF::T_spline_surface<K> surface;
  TSF::Fitting_report r;
  fit_shared_mesh(file, surface, r);
  if(skipped_or_failed())
    return;
  ASSERT_TRUE(r.status == TSF::Fitting_report::CONVERGED || r.status == TSF::Fitting_report::NOT_CONVERGED) << r.message;
  ASSERT_TRUE(r.result.has_value());
  EXPECT_GT(surface.number_of_bezier_elements(), rectangles); // more than one element per rectangle
  EXPECT_LT(r.error.relative_Hausdorff_distance, 0.02) << r.message;
  // No patch folded (mean normal error above 1): fertility had 28 at a zero of the form before
  // the fold corrections (internal/fold_corrections.h), the worst upside down.
  const std::size_t folded = std::size_t(std::count_if(r.error.patches.begin(), r.error.patches.end(), [](const auto& p) {
    return p.mean_normal_error > TSF::internal::folded_patch_normal_error;
  }));
  EXPECT_EQ(folded, 0u) << file << ": worst cell " << r.error.max_cell_normal_error;
  const bool noted = std::any_of(r.notes.begin(), r.notes.end(), [](const std::string& n) {
    return n.find("not analysis-suitable") != std::string::npos;
  });
  const bool suitable = surface.mesh().is_analysis_suitable();
  EXPECT_EQ(noted, !suitable);
  // The fitted T-spline is a partition of unity (no overlapping fading zones of crease ends left).
  std::mt19937 rng(7);
  const double unity = tsf_test::partition_of_unity_error(surface, 2000, rng);
  EXPECT_LT(unity, 1e-12) << file;
  std::cout << file << " at 0.2% / 0.1: " << surface.number_of_control_points() << " control points, distance "
            << r.error.relative_Hausdorff_distance << ", cell normal " << r.error.max_cell_normal_error
            << (suitable ? "" : ", T-mesh not analysis-suitable") << ", |sum - 1| " << unity << "; " << r.message << "\n";
}

} // namespace

// On the 3-holed torus the square initial cells meet at T-junctions all along the seams of the
// motorcycle-graph layout, and their closure runs through the seams' shifts around the surface;
// the fit starts from one cell per rectangle instead and gives a measured surface (before: no
// surface, "the initial T-mesh cannot be made analysis-suitable").
// A stray vertex (one vertex of a torus of 288 moved 10^3 diameters away) gives needle faces.
// The mesh's own triangles have no layout, and the copy refined within the faces, which used to
// take 18 s and 0.5 GB here (and all the memory 10 times farther away), is not made: the input is
// refused at once, and the message names the edge.
TEST(ConvertMesh, AStrayVertexIsNamedInsteadOfRefined)
{
  Mesh torus;
  const int nu = 24, nv = 12;
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j)
    {
      const double a = 2 * CGAL_PI * i / nu, b = 2 * CGAL_PI * j / nv;
      torus.add_vertex(K::Point_3((1 + 0.4 * std::cos(b)) * std::cos(a), (1 + 0.4 * std::cos(b)) * std::sin(a),
                                  0.4 * std::sin(b)));
    }
  auto at = [&](int i, int j) { return Mesh::Vertex_index(Mesh::size_type((i % nu) * nv + j % nv)); };
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j)
    {
      torus.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      torus.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  torus.point(at(0, 5)) = K::Point_3(1000, 0, 0);
  TSF::T_spline_surface<K> surface;
  const TSF::Fitting_report r = TSF::fit_T_spline(torus, surface);
  EXPECT_EQ(r.status, TSF::Fitting_report::UNSUPPORTED_INPUT) << r.message;
  EXPECT_NE(r.message.find("not refined within its faces: its longest edge"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("(1e+03 0 0)"), std::string::npos) << r.message;
}

TEST(ConvertMesh, GenusThreeGetsAMeasuredSurface) { expect_measured_surface("3holes.off", 24); }

// fertility's initial T-mesh keeps crossing extensions of crease ends; the fit's refinements remove them.
TEST(ConvertMesh, GenusFourGetsAMeasuredSurface)
{
  expect_measured_surface("fertility.off", 36);
}

// face_scan's rim turns back at 48 kinks. Its boundary vertices hold the surface's edge only at
// them, and between them the edge looped out beyond the mesh (2.1% surface to mesh at 0.2% from
// a coarser first T-mesh); grid points there are corrected towards the border too. The kinks
// themselves kept the mesh side at 0.51%, then 0.47% while the chart's sides still ran back and
// forth at the ear tips (internal/monotone_side.h); now 0.32% on both sides, the surface side at
// a place inside the face that the loop leaves at the resolution guard (design notes).
TEST(ConvertMesh, AKinkedRimKeepsTheSurfaceCloseToTheMesh)
{
  TSF::T_spline_surface<K> surface;
  TSF::Fitting_report r;
  fit_shared_mesh("face_scan.off", surface, r);
  if(skipped_or_failed())
    return;
  ASSERT_TRUE(r.result.has_value()) << r.message;
  std::cout << "face_scan at 0.2%: " << surface.number_of_control_points() << " control points, "
            << r.error.relative_max_distance_mesh_to_surface << " mesh to surface, "
            << r.error.relative_max_distance_surface_to_mesh << " surface to mesh\n";
  EXPECT_LT(r.error.relative_max_distance_surface_to_mesh, 0.004);
  EXPECT_LT(r.error.relative_max_distance_mesh_to_surface, 0.004);
}

// A missed normal tolerance is explained by the worst cell: where it is, its size on the surface
// and how many mesh samples are nearest to it; a cell nearest to none is said to be unheld.
TEST(ConvertMesh, PlacesAreNamedToATenthOfAPercentOfTheDiagonalWhereverTheMeshLies)
{
  EXPECT_EQ(TSF::internal::point_text(-0.459, -0.318, -0.383, 2.66), "(-0.459, -0.318, -0.383)");
  // The same kitten moved a few million units away: three digits would say only (1e+06, -2e+06, 3e+06).
  EXPECT_EQ(TSF::internal::point_text(1000000.459, -2000000.318, 3000000.383, 2.66),
            "(1000000.459, -2000000.318, 3000000.383)");
  EXPECT_EQ(TSF::internal::point_text(-4.59e7, 3.18e7, 1e5, 2.66e8), "(-4.59e+07, 3.18e+07, 1e+05)");
}

TEST(ConvertMesh, MissedNormalToleranceNamesTheWorstCellAndItsSamples)
{
  TSF::T_spline_surface<K> plane = tsf_test::uniform_surface(tsf_test::rectangle_complex(), 512);
  ASSERT_TRUE(TSF::interpolate_at_greville_points(plane, [](std::size_t, double u, double v) { return K::Point_3(u, v, 0); }).ok);
  TSF::Fitting_report report;
  report.position_tolerance = 0.002;
  report.normal_tolerance = 0.1;
  report.error.max_cell_normal_error = 0.5;
  report.error.worst_normal_cell = 3;
  report.error.patches.resize(plane.number_of_bezier_elements());
  const TSF::T_mesh::Element& cell = plane.mesh().elements()[3];
  std::ostringstream size;
  size.precision(3);
  size << double(cell.box.x1 - cell.box.x0) * plane.unit() << " x " << double(cell.box.y1 - cell.box.y0) * plane.unit() << " on the surface";

  std::string why = TSF::internal::tolerance_miss_explanation(report, plane);
  EXPECT_NE(why.find("mean normal error 0.5"), std::string::npos) << why;
  EXPECT_NE(why.find(size.str()), std::string::npos) << why << " (expected " << size.str() << ")";
  EXPECT_NE(why.find("nearest to 0 mesh samples"), std::string::npos) << why;
  EXPECT_NE(why.find("the data do not hold the surface there"), std::string::npos) << why;

  report.error.patches[3].mesh_samples = 7;
  why = TSF::internal::tolerance_miss_explanation(report, plane);
  EXPECT_NE(why.find("nearest to 7 mesh samples"), std::string::npos) << why;
  EXPECT_EQ(why.find("do not hold"), std::string::npos) << why;

  // A missed position tolerance: where the largest distance is (here surface to mesh), on which cell.
  report.error.relative_Hausdorff_distance = 0.005;
  report.error.relative_max_distance_surface_to_mesh = 0.005;
  report.error.relative_max_distance_mesh_to_surface = 0.001;
  report.error.worst_surface_sample.point = {{1.5, -2, 0.25}};
  report.error.worst_surface_sample.patch = 3;
  why = TSF::internal::tolerance_miss_explanation(report, plane);
  EXPECT_NE(why.find("the largest distance (0.5% of the diagonal, surface to mesh) is at (1.5, -2, 0.25), on a cell "
                     "nearest to 7 mesh samples"),
            std::string::npos)
      << why;

  // A coarse mesh is named, with its own conclusion.
  report.faceting = TSF::Mesh_faceting();
  report.faceting->sagitta_max = 0.01;
  why = TSF::internal::tolerance_miss_explanation(report, plane);
  const std::size_t coarse = why.find("the mesh is coarse for this tolerance"), worst = why.find("the worst cell");
  ASSERT_NE(coarse, std::string::npos) << why;
  EXPECT_LT(coarse, why.find("larger tolerances, are needed")) << why;
  EXPECT_LT(why.find("larger tolerances, are needed"), worst) << why;
  // Not when the surface is already closer than the floor the bow gives.
  report.error.relative_Hausdorff_distance = 0.003;
  why = TSF::internal::tolerance_miss_explanation(report, plane);
  EXPECT_EQ(why.find("the mesh is coarse"), std::string::npos) << why;

  report.error.relative_Hausdorff_distance = 0.001;
  report.error.max_cell_normal_error = 0.05;
  EXPECT_EQ(TSF::internal::tolerance_miss_explanation(report, plane), "");
}

// A missed position tolerance with spikes in the mesh higher than it: the explanation counts
// them, gives the highest, and says when the largest distance is at one of them.
TEST(ConvertMesh, MissedPositionToleranceNamesTheSpikes)
{
  TSF::Mesh_faceting faceting;
  faceting.spikes = 3;
  TSF::Mesh_faceting::Spike high, low;
  high.point = {{1, 2, 3}};
  high.height = 0.005;
  low.point = {{4, 5, 6}};
  low.height = 0.001;
  faceting.highest_spikes = {high, low};
  TSF::Fitting_error e;
  e.bbox_diagonal = 2;
  e.relative_max_distance_mesh_to_surface = 0.004;
  e.worst_mesh_sample.point = {{1.001, 2, 3}};

  std::string why = TSF::internal::spike_explanation(faceting, e, 0.002);
  EXPECT_NE(why.find("the mesh has 3 spikes"), std::string::npos) << why;
  EXPECT_NE(why.find("1 of them higher than the tolerance, the highest 0.5% of the diagonal at (1, 2, 3)"),
            std::string::npos) << why;
  EXPECT_NE(why.find("the largest distance is at the spike at (1, 2, 3)"), std::string::npos) << why;
  EXPECT_NE(why.find("smooth or remove the spikes"), std::string::npos) << why;

  e.worst_mesh_sample.point = {{1.02, 2, 3}}; // farther from the tip than its height (0.01)
  why = TSF::internal::spike_explanation(faceting, e, 0.002);
  EXPECT_NE(why.find("the mesh has 3 spikes"), std::string::npos) << why;
  EXPECT_EQ(why.find("the largest distance is at"), std::string::npos) << why;

  EXPECT_EQ(TSF::internal::spike_explanation(faceting, e, 0.006), "");
}

// A missed position tolerance at a kink of the boundary (a ragged scan rim): the explanation says
// so when the farthest mesh sample lies within the kink's longer border edge of it.
TEST(ConvertMesh, MissedPositionToleranceNamesABoundaryKink)
{
  TSF::Mesh_faceting faceting;
  faceting.boundary_kinks = 48;
  TSF::Mesh_faceting::Boundary_kink kink;
  kink.point = {{205, 63.7, 217}};
  kink.turn = 2.0;
  kink.length = 0.003;
  faceting.sharpest_boundary_kinks = {kink};
  TSF::Fitting_error e;
  e.bbox_diagonal = 240;
  e.relative_max_distance_mesh_to_surface = e.relative_Hausdorff_distance = 0.0068;
  e.max_distance_mesh_to_surface = e.Hausdorff_distance = 0.0068 * 240;
  e.worst_mesh_sample.point = {{205.5, 63.7, 217}};

  std::string why = TSF::internal::boundary_kink_explanation(faceting, e);
  EXPECT_NE(why.find("there the mesh's boundary turns back at a kink at (205, 63.7, 217), by 115 degrees"),
            std::string::npos) << why;
  EXPECT_NE(why.find("48 such kinks"), std::string::npos) << why;
  EXPECT_NE(why.find("smooth the boundary"), std::string::npos) << why;

  e.worst_mesh_sample.point = {{206, 63.7, 217}}; // farther than the kink's edge (0.72)
  EXPECT_EQ(TSF::internal::boundary_kink_explanation(faceting, e), "");
}

// On genus >= 2 the worst normal cells can sit at the zeros of the form (eight): the explanation
// names the extraordinary point when it lies within twice the worst cell's size on the surface.
TEST(ConvertMesh, MissedNormalToleranceNamesANearbyExtraordinaryPoint)
{
  TSF::T_spline_surface<K> cone = tsf_test::uniform_surface(tsf_test::cone8_complex(), 512);
  ASSERT_TRUE(TSF::interpolate_at_greville_points(cone, [](std::size_t, double u, double v) { return K::Point_3(u, v, 0); }).ok);
  std::optional<TSF::Rectangle_complex::Incidence> ep;
  for(const TSF::Rectangle_complex::Layout_vertex& v : cone.complex().layout_vertices())
    if(v.is_extraordinary && !v.on_boundary)
      ep = v.incidences.front();
  ASSERT_TRUE(ep.has_value());

  TSF::Fitting_report report;
  report.normal_tolerance = 0.1;
  report.error.max_cell_normal_error = 0.5;
  report.error.patches.resize(cone.number_of_bezier_elements());
  std::size_t near = 0, far = 0;
  for(std::size_t e = 0; e < cone.number_of_bezier_elements(); ++e)
  {
    // In the EP's own rectangle the surface is its chart: distances in ticks, cells 512 x 512.
    const TSF::T_mesh::Element& el = cone.mesh().elements()[e];
    if(el.rectangle != ep->rectangle)
      continue;
    const double dx = 0.5 * double(el.box.x0 + el.box.x1) - double(ep->point[0]);
    const double dy = 0.5 * double(el.box.y0 + el.box.y1) - double(ep->point[1]);
    report.error.worst_normal_cell = e;
    const std::string why = TSF::internal::tolerance_miss_explanation(report, cone);
    if(std::hypot(dx, dy) <= 2 * 512)
    {
      ++near;
      EXPECT_NE(why.find("next to an extraordinary point of valence 8"), std::string::npos) << why;
      EXPECT_EQ(why.find("sliver"), std::string::npos) << why;
    }
    else
    {
      ++far;
      EXPECT_EQ(why.find("extraordinary"), std::string::npos) << why;
      EXPECT_NE(why.find("sliver"), std::string::npos) << why; // no samples there in this report
    }
  }
  EXPECT_GT(near, 0u);
  EXPECT_GT(far, 0u);
}
