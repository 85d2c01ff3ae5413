// tspline_fit as a user meets it: help, version, usage errors, the facts table and the JSON, the
// opt-in spike flattening.
#include <CGAL/T_spline_fitting/internal/Json.h>

#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

using CGAL::T_spline_fitting::internal::Json;
using tsf_test::run_command;
using tsf_test::tspline_fit;

TEST(TsplineFitCli, HelpDocumentsEveryOption)
{
  const std::string dir = tsf_test::scratch_dir();
  const auto r = run_command(tspline_fit() + " --help", dir);
  EXPECT_EQ(r.exit_code, 0);
  for(const char* opt : {"--info", "--json", "--help", "--version", "--flatten-spikes", "Exit codes"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
  EXPECT_EQ(run_command(tspline_fit() + " --version", dir).exit_code, 0);
}

TEST(TsplineFitCli, UsageErrorsExitWithOne)
{
  const std::string dir = tsf_test::scratch_dir();
  const std::string mesh = tsf_test::find_mesh("eight.off");
  for(const std::string& args : std::vector<std::string>{"", "--bogus " + mesh, "--info a.off b.off", "--json " + mesh})
  {
    SCOPED_TRACE(args);
    const auto r = run_command(tspline_fit() + " " + args, dir);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("error"), std::string::npos);
  }
  const auto r = run_command(tspline_fit() + " --info '" + dir + "/missing.off'", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot be opened"), std::string::npos) << r.err;
}

TEST(TsplineFitCli, InfoTable)
{
  const std::string dir = tsf_test::scratch_dir();
  const auto r = run_command(tspline_fit() + " --info '" + tsf_test::find_mesh("eight.off") + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("766 vertices, 2304 edges, 1536 triangles, 1 component"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Repairs applied: none"), std::string::npos) << r.out;
}

TEST(TsplineFitCli, InfoJsonHasTheDocumentedKeys)
{
  const std::string dir = tsf_test::scratch_dir();
  const std::string mesh = tsf_test::find_mesh("knot.stl");
  ASSERT_FALSE(mesh.empty());
  const auto r = run_command(tspline_fit() + " --info --json '" + mesh + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json j = Json::parse(r.out);
  for(const char* key : {"vertices", "faces", "components", "genus", "boundary_loops", "manifold", "orientation",
                         "bbox_diagonal", "repairs"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j.at("vertices").as_number(), 800);
  EXPECT_EQ(j.at("faces").as_number(), 1600);
  EXPECT_EQ(j.at("components").as_number(), 1);
  ASSERT_EQ(j.at("genus").size(), 1u);
  EXPECT_EQ(j.at("genus")[0].as_number(), 1);
  EXPECT_EQ(j.at("boundary_loops")[0].as_number(), 0);
  EXPECT_TRUE(j.at("manifold").as_bool());
  EXPECT_EQ(j.at("orientation").as_string(), "outward");
  EXPECT_NEAR(j.at("bbox_diagonal").as_number(), 253.0987651024881, 1e-9);
  EXPECT_EQ(j.at("repairs").at("merged_duplicate_vertices").as_number(), 0);
}

// A 4 x 4 grid of the unit square with its centre vertex lifted by 0.2 (a slope of 0.70 over
// its six neighbours): --flatten-spikes moves it back, and the facts count it.
TEST(TsplineFitCli, FlattenSpikesIsAnOptInRepair)
{
  const std::string dir = tsf_test::scratch_dir();
  std::ostringstream off;
  off << "OFF\n25 32 0\n";
  for(int j = 0; j <= 4; ++j)
    for(int i = 0; i <= 4; ++i)
      off << 0.25 * i << " " << 0.25 * j << " " << (i == 2 && j == 2 ? 0.2 : 0.) << "\n";
  for(int j = 0; j < 4; ++j)
    for(int i = 0; i < 4; ++i)
    {
      const int a = 5 * j + i;
      off << "3 " << a << " " << a + 1 << " " << a + 6 << "\n3 " << a << " " << a + 6 << " " << a + 5 << "\n";
    }
  const std::string mesh = dir + "/spike.off";
  std::ofstream(mesh) << off.str();
  for(const bool flatten : {false, true})
  {
    const auto r = run_command(tspline_fit() + " --info --json " + (flatten ? "--flatten-spikes '" : "'") + mesh + "'", dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Json j = Json::parse(r.out);
    EXPECT_EQ(j.at("repairs").at("flattened_spikes").as_number(), flatten ? 1 : 0) << r.out;
  }
}

namespace {

const char* const tetrahedron_off = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
const char* const two_triangles_off = "OFF\n6 2 0\n0 0 0\n1 0 0\n0 1 0\n5 0 0\n6 0 0\n5 1 0\n3 0 1 2\n3 3 4 5\n";
// A triangle (a disk, converted) and a tetrahedron (genus 0, not yet).
const char* const triangle_and_tetrahedron_off = "OFF\n7 5 0\n5 0 0\n6 0 0\n5 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                                                 "3 0 1 2\n3 3 5 4\n3 3 4 6\n3 3 6 5\n3 4 5 6\n";

} // namespace

TEST(TsplineFitCli, UnsupportedTopologiesExitWithTwoAndSaySo)
{
  const std::string dir = tsf_test::scratch_dir();
  for(const auto& [name, text, words, modes] :
      std::vector<std::tuple<std::string, std::string, std::string, std::vector<std::string>>>{
          {"tetrahedron.off", tetrahedron_off, "genus 0", {"", "--layout-only "}},
          {"mixed.off", triangle_and_tetrahedron_off, "component 2 of 2 (4 vertices): closed surfaces of genus 0", {""}},
          {"two.off", two_triangles_off, "2 connected components", {"--layout-only "}}})
  {
    const std::string mesh = tsf_test::write_file(dir, name, text);
    for(const std::string& mode : modes)
    {
      SCOPED_TRACE(mode + name);
      const auto r = run_command(tspline_fit() + " " + mode + "'" + mesh + "' --output '" + dir + "/out'", dir);
      EXPECT_EQ(r.exit_code, 2);
      EXPECT_NE(r.err.find("not"), std::string::npos) << r.err;
      EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
      EXPECT_FALSE(tsf_test::file_exists(dir + "/out.report.json"));
    }
  }
}

TEST(TsplineFitCli, AMeshPressedFlatIsRefusedWithTwoNotReportedAsOurError)
{
  // The shipped kitten squeezed to a billionth of its height: its two sheets lie on each other,
  // and no candidate form gives a layout (caps, folded chart triangles).
  const std::string dir = tsf_test::scratch_dir();
  std::ifstream in(tsf_test::find_mesh("kitten.off"));
  std::string header;
  std::size_t nv = 0, nf = 0, ne = 0;
  in >> header >> nv >> nf >> ne;
  ASSERT_EQ(header, "OFF");
  std::ostringstream flat;
  flat.precision(17);
  flat << "OFF\n" << nv << " " << nf << " 0\n";
  for(std::size_t i = 0; i < nv; ++i)
  {
    double x, y, z;
    in >> x >> y >> z;
    flat << x << " " << y << " " << 1e-9 * z << "\n";
  }
  for(std::size_t f = 0; f < nf; ++f)
  {
    std::size_t n, a, b, c;
    in >> n >> a >> b >> c;
    flat << n << " " << a << " " << b << " " << c << "\n";
  }
  ASSERT_TRUE(in) << "kitten.off could not be read";
  const std::string mesh = tsf_test::write_file(dir, "kitten_flat.off", flat.str());
  for(const std::string mode : {"", "--layout-only "})
  {
    SCOPED_TRACE(mode);
    const auto r = run_command(tspline_fit() + " " + mode + "--quiet --force '" + mesh + "' --output '" + dir + "/flat'", dir);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("input not supported: no conformal layout of this mesh could be built"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("remesh or repair it"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
    EXPECT_FALSE(tsf_test::file_exists(dir + "/flat.step"));
  }
}

TEST(TsplineFitCli, LayoutOnlyWritesTheReportAndThePicture)
{
  const std::string dir = tsf_test::scratch_dir();
  const std::string base = dir + "/eight";
  const auto r = run_command(tspline_fit() + " --layout-only --quiet '" + tsf_test::find_mesh("eight.off") +
                                 "' --output '" + base + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json j = Json::parse(tsf_test::read_file(base + ".report.json"));
  for(const char* key : {"input", "tolerances", "layout", "timings_s"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_FALSE(j.contains("result"));
  const Json& l = j.at("layout");
  for(const char* key : {"method", "patches", "zero_points", "zero_multiplicity_sum", "extraordinary_points", "valid"})
    EXPECT_TRUE(l.contains(key)) << key;
  EXPECT_TRUE(l.at("valid").as_bool());
  EXPECT_EQ(l.at("zero_multiplicity_sum").as_number(), 2); // 2g - 2 for the double torus
  EXPECT_GE(l.at("patches").as_number(), 1);
  EXPECT_EQ(j.at("input").at("genus")[0].as_number(), 2);
  const std::string svg = tsf_test::read_file(base + ".layout.svg");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);

  // A second run refuses to replace the files, --force replaces them.
  const auto again = run_command(tspline_fit() + " --layout-only --quiet '" + tsf_test::find_mesh("eight.off") +
                                     "' --output '" + base + "'", dir);
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_NE(again.err.find("--force"), std::string::npos) << again.err;
  EXPECT_EQ(run_command(tspline_fit() + " --layout-only --quiet --force '" + tsf_test::find_mesh("eight.off") +
                            "' --output '" + base + "'", dir).exit_code, 0);
}

TEST(TsplineFitCli, ConversionWritesEveryOutputAndAnHonestReport)
{
  const std::string dir = tsf_test::scratch_dir();
  const std::string mesh = tsf_test::write_file(dir, "torus.off", tsf_test::torus_off(64, 32));
  const std::string base = dir + "/torus";
  const auto r = run_command(tspline_fit() + " '" + mesh + "' --output '" + base + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for(const char* ext : {".step", ".iges", ".tspline", ".report.json", ".error.ply", ".normal_error.ply"})
    EXPECT_TRUE(tsf_test::file_exists(base + ext)) << ext;
  EXPECT_NE(r.out.find("converged"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("fitting"), std::string::npos) << r.err; // the stages are shown
  const Json j = Json::parse(tsf_test::read_file(base + ".report.json"));
  EXPECT_EQ(j.at("status").as_string(), "converged");
  for(const char* key : {"normal_mean", "normal_percentile_90", "normal_max", "sagitta_percentile_99", "sagitta_max"})
    EXPECT_GT(j.at("input").at("faceting").at(key).as_number(), 0) << key; // a faceted torus
  const Json& res = j.at("result");
  for(const char* key : {"control_points", "bezier_patches", "max_distance_mesh_to_surface", "max_distance_surface_to_mesh",
                         "max_cell_normal_error", "max_normal_error", "converged"})
    EXPECT_TRUE(res.contains(key)) << key;
  EXPECT_TRUE(res.at("converged").as_bool());
  EXPECT_LE(res.at("max_distance_mesh_to_surface").as_number(), 0.002);
  EXPECT_LE(res.at("max_distance_surface_to_mesh").as_number(), 0.002);
  EXPECT_LE(res.at("max_cell_normal_error").as_number(), 0.1);
  EXPECT_EQ(res.at("cells_over_normal_tolerance").as_number(), 0);
  EXPECT_EQ(res.at("crumpled_cells_over_normal_tolerance").as_number(), 0);
  // Where the largest distance is: on the torus (R = 2 around z, r = 1), to its facets' sagitta.
  const Json& at = res.at("largest_distance_point");
  ASSERT_EQ(at.size(), 3u);
  EXPECT_NEAR(std::hypot(std::hypot(at[0].as_number(), at[1].as_number()) - 2, at[2].as_number()), 1, 0.02);
  for(const char* key : {"read", "layout", "fitting", "export", "total"})
    EXPECT_TRUE(j.at("timings_s").contains(key)) << key;
  // The loop's history ends with the round that converged, measured honestly.
  const Json& rounds = j.at("rounds");
  ASSERT_GT(rounds.size(), 0u);
  const Json& last = rounds[rounds.size() - 1];
  EXPECT_TRUE(last.at("measured").as_bool());
  EXPECT_EQ(last.at("control_points").as_number(), res.at("control_points").as_number());
  EXPECT_LE(last.at("max_distance").as_number(), 0.002);
  EXPECT_NE(tsf_test::read_file(base + ".tspline").find("\ntspline 1\n"), std::string::npos);

  // The outputs are the user's now: a second run changes nothing without --force.
  const std::string before = tsf_test::read_file(base + ".step");
  const auto again = run_command(tspline_fit() + " '" + mesh + "' --output '" + base + "'", dir);
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_EQ(tsf_test::read_file(base + ".step"), before);
}

TEST(TsplineFitCli, ASingleTriangleIsConverted)
{
  // Its boundary has 3 vertices, one short of the rectangle map's corners: the checks split its
  // longest edge, and the plane of the triangle is fitted (it used to end with exit 4).
  const std::string dir = tsf_test::scratch_dir();
  const std::string mesh = tsf_test::write_file(dir, "triangle.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  const auto r = run_command(tspline_fit() + " '" + mesh + "' --output '" + dir + "/triangle'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json j = Json::parse(tsf_test::read_file(dir + "/triangle.report.json"));
  EXPECT_EQ(j.at("status").as_string(), "converged");
  EXPECT_EQ(j.at("input").at("checks").at("repairs").at("split_boundary_edges").as_number(), 1);
  EXPECT_LT(j.at("result").at("max_cell_normal_error").as_number(), 1e-9);
}

TEST(TsplineFitCli, ComponentsAreConvertedIntoOneShellEach)
{
  // Two triangles far apart: each is split and fitted on its own; the STEP file holds one open
  // shell per triangle, and the report one entry per component.
  const std::string dir = tsf_test::scratch_dir();
  const std::string mesh = tsf_test::write_file(dir, "two.off", two_triangles_off);
  const auto r = run_command(tspline_fit() + " '" + mesh + "' --output '" + dir + "/two'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json j = Json::parse(tsf_test::read_file(dir + "/two.report.json"));
  EXPECT_EQ(j.at("status").as_string(), "converged");
  ASSERT_EQ(j.at("components").size(), 2u);
  double control_points = 0;
  for(std::size_t k = 0; k < 2; ++k)
  {
    EXPECT_EQ(j.at("components")[k].at("status").as_string(), "converged");
    control_points += j.at("components")[k].at("result").at("control_points").as_number();
  }
  EXPECT_EQ(j.at("result").at("control_points").as_number(), control_points);
  EXPECT_LT(j.at("result").at("max_cell_normal_error").as_number(), 1e-9);
  const std::string step = tsf_test::read_file(dir + "/two.step");
  std::size_t shells = 0;
  for(std::size_t at = step.find("OPEN_SHELL"); at != std::string::npos; at = step.find("OPEN_SHELL", at + 1))
    ++shells;
  EXPECT_EQ(shells, 2u);
}

TEST(TsplineFitCli, TooFewControlPointsExitWithThreeAndKeepTheBestSurface)
{
  const std::string dir = tsf_test::scratch_dir();
  const std::string mesh = tsf_test::write_file(dir, "torus.off", tsf_test::torus_off(64, 32));
  const std::string base = dir + "/torus";
  const auto r = run_command(tspline_fit() + " --quiet --max-control-points 60 '" + mesh + "' --output '" + base + "'", dir);
  ASSERT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("not met"), std::string::npos) << r.err;
  const Json j = Json::parse(tsf_test::read_file(base + ".report.json"));
  EXPECT_FALSE(j.at("result").at("converged").as_bool());
  EXPECT_EQ(j.at("status").as_string(), "not converged");
  EXPECT_TRUE(tsf_test::file_exists(base + ".step"));
}
