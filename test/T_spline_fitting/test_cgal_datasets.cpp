// Every mesh of CGAL's own datasets (Debian libcgal-demo): the checks end with a valid repaired
// mesh or a refusal with a message, never a crash; a few well-known models have known topology.
// elk, a coarse genus-1 mesh whose fit runs away, stops soon after its best surface; ALSTOM's CAD
// parts are fitted on their own triangles or on refined copies; cheese, of
// genus 133, is refused with a message instead of hanging in the choice of its form.
// blobby_3cc, three loose disks, is fitted one disk at a time into one surface.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/T_spline_fitting/IO/internal/Patch_complex_facts.h>
#include <CGAL/T_spline_fitting/bezier_patch_complex_from_T_spline.h>
#include <CGAL/T_spline_fitting/convert_mesh.h>
#include <CGAL/T_spline_fitting/measure_fitting_error.h>
#include <CGAL/T_spline_fitting/mesh_checks.h>

#include "test_support.h"

#include <gtest/gtest.h>

#include <dirent.h>
#include <algorithm>
#include <map>
#include <string>
#include <vector>

namespace TSF = CGAL::T_spline_fitting;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

namespace {
// Extracts `member` (a path inside CGAL's data archive) into a scratch folder; returns its path
// there, or an empty string when tar fails.
std::string extract_from_cgal_data(const std::string& member)
{
  const std::string dir = tsf_test::scratch_dir();
  const std::string command = "tar -xzf '" + std::string(TSF_CGAL_DATA_ARCHIVE) + "' -C '" + dir + "' '" + member + "'";
  return std::system(command.c_str()) == 0 ? dir + "/" + member : std::string();
}
} // namespace

TEST(CgalDatasets, EveryMeshIsRepairedOrRefusedWithAMessage)
{
  if(!tsf_test::file_exists(TSF_CGAL_DATA_ARCHIVE))
    GTEST_SKIP() << "CGAL's data archive is absent (install libcgal-demo)";
  const std::string meshes = extract_from_cgal_data("data/meshes");
  ASSERT_FALSE(meshes.empty());

  std::vector<std::string> names;
  if(DIR* d = opendir(meshes.c_str()))
  {
    while(dirent* e = readdir(d))
      if(e->d_name[0] != '.')
        names.push_back(e->d_name);
    closedir(d);
  }
  ASSERT_GT(names.size(), 100u);

  // Topology of well-known models (genus, boundary loops of the first component).
  const std::map<std::string, std::pair<long, std::size_t> > known = {
    {"eight.off", {2, 0}}, {"double-torus-example.off", {2, 0}}, {"knot1.off", {1, 0}}, {"pinion.off", {1, 0}},
    {"rotor.off", {1, 0}}, {"femur.off", {2, 0}}, {"sphere.off", {0, 0}}, {"mech-holes-shark.off", {0, 4}},
    {"armadillo.off", {0, 0}}, {"bunny00.off", {0, 0}}};
  std::size_t accepted = 0, refused = 0;
  for(const std::string& name : names)
  {
    SCOPED_TRACE(name);
    Mesh m;
    const auto r = TSF::read_and_check_mesh(meshes + "/" + name, m);
    if(!r.is_valid())
    {
      ++refused;
      EXPECT_FALSE(r.problem.what.empty());
      EXPECT_FALSE(r.problem.advice.empty());
      EXPECT_EQ(num_faces(m), 0u);
      continue;
    }
    ++accepted;
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(m));
    EXPECT_TRUE(CGAL::is_triangle_mesh(m));
    EXPECT_EQ(r.facts.faces, num_faces(m));
    long chi = 0;
    for(const auto& c : r.facts.components)
    {
      EXPECT_EQ(c.euler_characteristic, 2 - 2 * c.genus - long(c.boundary_loops));
      EXPECT_GE(c.genus, 0);
      EXPECT_NE(c.orientation, TSF::Orientation_class::INWARD) << "inward components are flipped";
      chi += c.euler_characteristic;
    }
    EXPECT_EQ(chi, r.facts.euler_characteristic());
    auto it = known.find(name);
    if(it != known.end())
    {
      ASSERT_EQ(r.facts.components.size(), 1u);
      EXPECT_EQ(r.facts.components[0].genus, it->second.first);
      EXPECT_EQ(r.facts.components[0].boundary_loops, it->second.second);
    }
  }
  std::cout << "CGAL datasets: " << accepted << " accepted, " << refused << " refused\n";
  EXPECT_GE(accepted, names.size() - 5) << "nearly all of CGAL's meshes are usable surfaces";
}

// elk at 0.2% / 0.1 is best in its first measured round (6571 control points, 1.3%); after it,
// the measured distance grows to 3% to 28% while the control points double. The loop stops once
// the distance has stayed above twice its best for three measured rounds (at 20569 control
// points, about 30 s), not after refining to 77680 (about 130 s), and keeps the best surface.
TEST(CgalDatasets, ElksRunawayFitStopsSoonAndKeepsItsBestSurface)
{
  if(!tsf_test::file_exists(TSF_CGAL_DATA_ARCHIVE))
    GTEST_SKIP() << "CGAL's data archive is absent (install libcgal-demo)";
  const std::string file = extract_from_cgal_data("data/meshes/elk.off");
  ASSERT_FALSE(file.empty());
  Mesh m;
  ASSERT_TRUE(TSF::read_and_check_mesh(file, m).is_valid());
  TSF::T_spline_surface<K> surface;
  // On its own triangles (by default the conversion then tries a copy refined within its faces,
  // which comes within the position tolerance; see AlstomsCadPartsAreFittedOnTheirOwnOrOnRefinedCopies).
  const TSF::Fitting_report r =
      TSF::fit_T_spline(m, surface, TSF::parameters::position_tolerance(0.002).parameterization_remeshing(false));
  ASSERT_TRUE(r.result.has_value()) << r.message;
  EXPECT_FALSE(r.result->converged);
  EXPECT_NE(r.message.find("stayed above 2 times its best"), std::string::npos) << r.message;
  std::size_t most = 0;
  double best = HUGE_VAL;
  std::size_t best_control_points = 0;
  for(const TSF::Fitting_round& round : r.rounds)
  {
    most = std::max(most, round.control_points);
    if(round.measured && round.position_error < best)
    {
      best = round.position_error;
      best_control_points = round.control_points;
    }
  }
  EXPECT_LT(most, 30000u) << "the loop refined on after it ran away";
  EXPECT_EQ(r.result->control_points, best_control_points) << "the surface kept is the best measured one";
  EXPECT_NEAR(std::max(r.result->max_distance_mesh_to_surface, r.result->max_distance_surface_to_mesh), best, 1e-12);
}

// cheese.off has genus 133: the choice of the form reduces a lattice of dimension 266, which took
// more than 300 s before the reduction updated its Gram-Schmidt data incrementally (about 4 s now).
// None of its candidate forms is admissible, and the conversion says so.
TEST(CgalDatasets, CheeseOfGenus133IsRefusedWithAMessage)
{
  if(!tsf_test::file_exists(TSF_CGAL_DATA_ARCHIVE))
    GTEST_SKIP() << "CGAL's data archive is absent (install libcgal-demo)";
  const std::string file = extract_from_cgal_data("data/meshes/cheese.off");
  ASSERT_FALSE(file.empty());
  Mesh m;
  const TSF::Mesh_check_result checked = TSF::read_and_check_mesh(file, m);
  ASSERT_TRUE(checked.is_valid());
  EXPECT_EQ(checked.facts.components.front().genus, 133);
  TSF::T_spline_surface<K> surface;
  const TSF::Fitting_report r = TSF::fit_T_spline(m, surface, TSF::parameters::position_tolerance(0.002));
  EXPECT_FALSE(r.result.has_value());
  EXPECT_NE(r.message.find("no conformal layout"), std::string::npos) << r.message;
}

// helmet.off (genus 3, 496 vertices) is a CAD export whose slivers fold every candidate form of
// its own triangles. A copy refined within its faces is the same surface and has a layout; the
// conversion fits and measures that copy, and an independent measurement against the input
// itself finds the same distances.
TEST(CgalDatasets, HelmetIsConvertedOnACopyRefinedWithinItsFaces)
{
  if(!tsf_test::file_exists(TSF_CGAL_DATA_ARCHIVE))
    GTEST_SKIP() << "CGAL's data archive is absent (install libcgal-demo)";
  const std::string file = extract_from_cgal_data("data/meshes/helmet.off");
  ASSERT_FALSE(file.empty());
  Mesh m;
  const TSF::Mesh_check_result checked = TSF::read_and_check_mesh(file, m);
  ASSERT_TRUE(checked.is_valid());
  ASSERT_EQ(checked.facts.components.front().genus, 3);
  TSF::T_spline_surface<K> surface;
  const TSF::Fitting_report refused =
      TSF::fit_T_spline(m, surface, TSF::parameters::position_tolerance(0.002).parameterization_remeshing(false));
  EXPECT_EQ(refused.status, TSF::Fitting_report::UNSUPPORTED_INPUT);
  EXPECT_NE(refused.message.find("no conformal layout"), std::string::npos) << refused.message;

  const TSF::Fitting_report r = TSF::fit_T_spline(m, surface, TSF::parameters::position_tolerance(0.002));
  ASSERT_TRUE(r.result.has_value()) << r.message;
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes.front().find("subdivided into triangles inside it"), std::string::npos) << r.notes.front();
  EXPECT_EQ(r.input.vertices, checked.facts.vertices) << "the report describes the input, not the copy";
  EXPECT_EQ(r.error.vertex_distances.size(), m.number_of_vertices());
  EXPECT_LT(std::max(r.result->max_distance_mesh_to_surface, r.result->max_distance_surface_to_mesh), 0.01);
  const TSF::Fitting_error again = TSF::measure_fitting_error(m, TSF::make_bezier_patch_complex(surface));
  // The input's samples are a subset of the copy's surface; both directions are measured on one surface.
  EXPECT_LE(again.relative_max_distance_mesh_to_surface, 1.05 * r.result->max_distance_mesh_to_surface);
  EXPECT_NEAR(again.relative_max_distance_surface_to_mesh, r.result->max_distance_surface_to_mesh,
              0.05 * r.result->max_distance_surface_to_mesh);
}

// ALSTOM_TEST4.off: six small CAD parts (36 to 518 vertices). Part 2 is a strip of 34 triangles
// whose ends are narrower than the window that finds the rectangle's corners; with one corner at
// each end its fit flew 1276 diagonals away, with both corners of each end it converges on its
// own triangles. Part 5 (87 vertices) ends 7% from the mesh on its own triangles, and its copy
// refined within the faces comes within the tolerance.
TEST(CgalDatasets, AlstomsCadPartsAreFittedOnTheirOwnOrOnRefinedCopies)
{
  if(!tsf_test::file_exists(TSF_CGAL_DATA_ARCHIVE))
    GTEST_SKIP() << "CGAL's data archive is absent (install libcgal-demo)";
  const std::string file = extract_from_cgal_data("data/meshes/ALSTOM_TEST4.off");
  ASSERT_FALSE(file.empty());
  Mesh m;
  const TSF::Mesh_check_result checked = TSF::read_and_check_mesh(file, m);
  ASSERT_TRUE(checked.is_valid());
  ASSERT_EQ(checked.facts.components.size(), 6u);
  TSF::T_spline_surface<K> surface;
  const TSF::Fitting_report r = TSF::fit_T_spline(m, surface, TSF::parameters::position_tolerance(0.002));
  ASSERT_TRUE(r.result.has_value()) << r.message;
  ASSERT_EQ(r.components.size(), 6u);
  EXPECT_LT(std::max(r.result->max_distance_mesh_to_surface, r.result->max_distance_surface_to_mesh), 0.01);

  const TSF::Fitting_report& strip = r.components[1];
  ASSERT_EQ(strip.input.vertices, 36u);
  EXPECT_EQ(strip.status, TSF::Fitting_report::CONVERGED) << strip.message;
  ASSERT_TRUE(strip.layout.has_value());
  EXPECT_GT(strip.layout->details.at("aspect_ratio_max").as_number(), 20) << "the strip maps onto a long rectangle";

  const TSF::Fitting_report& part = r.components[4];
  ASSERT_EQ(part.input.vertices, 87u);
  ASSERT_TRUE(part.result.has_value()) << part.message;
  ASSERT_FALSE(part.notes.empty());
  EXPECT_NE(part.notes.front().find("the fit on the input's own triangles ended"), std::string::npos)
      << part.notes.front();
  EXPECT_EQ(part.error.vertex_distances.size(), 87u) << "the per-vertex errors are the input's";
  EXPECT_LE(std::max(part.result->max_distance_mesh_to_surface, part.result->max_distance_surface_to_mesh),
            0.002 * checked.facts.bbox_diagonal / checked.facts.components[4].bbox_diagonal);
}

// `tspline_fit --layout-only` draws the layout of the same refined copy.
TEST(CgalDatasets, HelmetsLayoutIsDrawnOnItsRefinedCopy)
{
  if(!tsf_test::file_exists(TSF_CGAL_DATA_ARCHIVE))
    GTEST_SKIP() << "CGAL's data archive is absent (install libcgal-demo)";
  // The scratch folder is emptied when it is made: make it before extracting into it.
  const std::string dir = tsf_test::scratch_dir(), base = dir + "/helmet";
  const std::string file = extract_from_cgal_data("data/meshes/helmet.off");
  ASSERT_FALSE(file.empty());
  const auto r = tsf_test::run_command(
      tsf_test::tspline_fit() + " --layout-only --quiet --force '" + file + "' --output '" + base + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(tsf_test::file_exists(base + ".layout.svg"));
  const std::string report = tsf_test::read_file(base + ".report.json");
  EXPECT_NE(report.find("this is the layout of a copy refined within its faces"), std::string::npos) << report;
}

// Three loose disks, one (the second) with obtuse angles across boundary edges: its rectangle map
// overshoots the rectangle there until those vertices are put back on their sides. Each disk is
// fitted on its own and the surfaces are joined, one shell per disk.
TEST(CgalDatasets, BlobbysThreeDisksGetOneSurface)
{
  if(!tsf_test::file_exists(TSF_CGAL_DATA_ARCHIVE))
    GTEST_SKIP() << "CGAL's data archive is absent (install libcgal-demo)";
  const std::string file = extract_from_cgal_data("data/meshes/blobby_3cc.off");
  ASSERT_FALSE(file.empty());
  Mesh m;
  const TSF::Mesh_check_result checked = TSF::read_and_check_mesh(file, m);
  ASSERT_TRUE(checked.is_valid());
  ASSERT_EQ(checked.facts.components.size(), 3u);
  TSF::T_spline_surface<K> surface;
  const TSF::Fitting_report r = TSF::fit_T_spline(m, surface, TSF::parameters::position_tolerance(0.002));
  ASSERT_TRUE(r.result.has_value()) << r.message;
  ASSERT_EQ(r.components.size(), 3u);
  // The whole input's distances are the components' largest, in units of the whole diagonal.
  std::size_t control_points = 0;
  double largest = 0;
  for(std::size_t k = 0; k < 3; ++k)
  {
    const TSF::Fitting_report& part = r.components[k];
    ASSERT_TRUE(part.result.has_value()) << part.message;
    control_points += part.result->control_points;
    largest = std::max(largest, part.result->max_distance_mesh_to_surface * checked.facts.components[k].bbox_diagonal /
                                    checked.facts.bbox_diagonal);
  }
  EXPECT_EQ(surface.number_of_control_points(), control_points);
  EXPECT_DOUBLE_EQ(r.result->max_distance_mesh_to_surface, largest);
  const TSF::IO::Bezier_patch_complex patches = TSF::make_bezier_patch_complex(surface);
  EXPECT_EQ(TSF::IO::internal::patch_complex_shells(patches).size(), 3u);
  // An independent measurement of the joined surface against the whole mesh agrees.
  const TSF::Fitting_error again = TSF::measure_fitting_error(m, patches);
  EXPECT_NEAR(again.relative_max_distance_mesh_to_surface, largest, 0.05 * largest);
}
