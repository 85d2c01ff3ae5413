// tspline_fit end to end as a CAD user meets it: convert a mesh, then let OpenCASCADE
// (through cad_check, which shares no code with the fit or its measurement) read the STEP and
// IGES files back: one valid closed shell without free edges, one face per Bezier patch, and a
// two-sided distance to the input within the tolerance and close to our report.
#include <CGAL/T_spline_fitting/internal/Json.h>

#include "test_support.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>

using CGAL::T_spline_fitting::internal::Json;
using tsf_test::run_command;

namespace {

// The number after `label` in cad_check's output (its first token), or -1.
double figure_after(const std::string& out, const std::string& label)
{
  const std::size_t at = out.find(label);
  if(at == std::string::npos)
    return -1;
  std::istringstream in(out.substr(at + label.size()));
  double x = -1;
  in >> x;
  return x;
}

// The number after "relative" on the line that starts with `label`.
double relative_after(const std::string& out, const std::string& label)
{
  const std::size_t at = out.find(label);
  if(at == std::string::npos)
    return -1;
  return figure_after(out.substr(at), "(relative ");
}

} // namespace

TEST(TsplineFitCad, ConvertedTorusOpensAsOneClosedShellAtTheReportedDistance)
{
  const std::string dir = tsf_test::scratch_dir();
  const std::string mesh = tsf_test::write_file(dir, "torus.off", tsf_test::torus_off(64, 32)), base = dir + "/torus";
  const auto fit = run_command(tsf_test::tspline_fit() + " --quiet '" + mesh + "' --output '" + base + "'", dir);
  ASSERT_EQ(fit.exit_code, 0) << fit.err;
  const Json report = Json::parse(tsf_test::read_file(base + ".report.json"));
  const Json& result = report.at("result");
  const double patches = result.at("bezier_patches").as_number();
  const double ours_to_surface = result.at("max_distance_mesh_to_surface").as_number();
  const double ours_to_mesh = result.at("max_distance_surface_to_mesh").as_number();

  for(const std::string ext : {".step", ".iges"})
  {
    SCOPED_TRACE(ext);
    const auto cad = run_command(std::string(TSF_BIN_DIR) + "/cad_check '" + base + ext + "' --distance-to '" + mesh + "'", dir);
    ASSERT_EQ(cad.exit_code, 0) << cad.out << cad.err;
    EXPECT_NE(cad.out.find("valid         yes"), std::string::npos) << cad.out;
    EXPECT_NE(cad.out.find("shells        1 (1 closed)"), std::string::npos) << cad.out;
    EXPECT_NE(cad.out.find(" 0 free"), std::string::npos) << cad.out;
    EXPECT_EQ(figure_after(cad.out, "faces "), patches) << cad.out;
    // OpenCASCADE's distances (a fine tessellation of its own evaluation) confirm the tolerance.
    const double occt_to_surface = relative_after(cad.out, "mesh->shape"), occt_to_mesh = relative_after(cad.out, "shape->mesh");
    EXPECT_LE(occt_to_surface, 0.002) << cad.out;
    EXPECT_LE(occt_to_mesh, 0.002) << cad.out;
    // Mesh to surface: the same samples, foot points found independently: within 5%.
    EXPECT_NEAR(occt_to_surface, ours_to_surface, 0.05 * ours_to_surface) << cad.out;
    // Surface to mesh: our 8 x 8 grid per patch, climbed to the local maxima between its points,
    // against OpenCASCADE's dense nodes: within 5% too (the grid alone reported up to 17% less).
    EXPECT_NEAR(occt_to_mesh, ours_to_mesh, 0.05 * occt_to_mesh) << cad.out;
  }
}
