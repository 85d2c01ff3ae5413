// tspline_fit as a user meets it: help, version, usage errors, the facts table and the JSON.
#include <CGAL/T_spline_fitting/internal/Json.h>

#include "test_support.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using CGAL::T_spline_fitting::internal::Json;
using tsf_test::run_command;
using tsf_test::tspline_fit;

TEST(TsplineFitCli, HelpDocumentsEveryOption)
{
  const std::string dir = tsf_test::scratch_dir();
  const auto r = run_command(tspline_fit() + " --help", dir);
  EXPECT_EQ(r.exit_code, 0);
  for(const char* opt : {"--info", "--json", "--help", "--version", "Exit codes"})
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
