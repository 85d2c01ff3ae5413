// Hand-made bad inputs: each one ends with a clear message (what, where, what to do) and, through
// tspline_fit, with its exit code; never with a crash. This program is also built with
// AddressSanitizer and UndefinedBehaviorSanitizer (test_bad_inputs_sanitized).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/T_spline_fitting/mesh_checks.h>

#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

namespace TSF = CGAL::T_spline_fitting;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

namespace {

struct Bad_input
{
  const char* label;
  const char* file_name;
  std::string content;
  TSF::Input_problem::Kind kind; // NONE: accepted
  const char* what;              // a fragment of the message
  const char* where;             // a fragment of the location ("" for none)
};

// A Moebius strip of n quads (2 triangles each): the last quad is glued with a half twist.
std::string moebius_off(int n)
{
  std::string s = "OFF\n" + std::to_string(2 * n) + " " + std::to_string(2 * n) + " 0\n";
  for(int i = 0; i < n; ++i)
  {
    const double t = 2 * M_PI * i / n, w = t / 2;
    for(int side : {-1, 1})
    {
      const double r = 2 + 0.5 * side * std::cos(w);
      s += std::to_string(r * std::cos(t)) + " " + std::to_string(r * std::sin(t)) + " " + std::to_string(0.5 * side * std::sin(w)) + "\n";
    }
  }
  for(int i = 0; i < n; ++i)
  {
    const int a = 2 * i, b = 2 * i + 1;
    int c = 2 * ((i + 1) % n), d = c + 1;
    if(i == n - 1) std::swap(c, d); // the half twist
    s += "3 " + std::to_string(a) + " " + std::to_string(c) + " " + std::to_string(b) + "\n";
    s += "3 " + std::to_string(b) + " " + std::to_string(c) + " " + std::to_string(d) + "\n";
  }
  return s;
}

std::vector<Bad_input> bad_inputs()
{
  const TSF::Input_problem::Kind U = TSF::Input_problem::UNREADABLE, R = TSF::Input_problem::REFUSED, OK = TSF::Input_problem::NONE;
  const std::string tri = "0 0 0\n1 0 0\n0 1 0\n";
  std::string binary_stl(80, 'x');
  const std::uint32_t n = 1000;
  binary_stl.append(reinterpret_cast<const char*>(&n), 4);
  binary_stl += std::string(120, '\0');
  return {
    {"empty file", "empty.off", "", U, "the file is empty", "empty.off"},
    {"blank file", "blank.obj", "  \n\n", U, "the file is empty", "blank.obj"},
    {"truncated OFF", "truncated.off", "OFF\n4 2 0\n" + tri, U, "ends after 3 of the 4 vertices announced on line 2", "line 5"},
    {"truncated OFF faces", "truncated_faces.off", "OFF\n3 2 0\n" + tri + "3 0 1 2\n", U, "ends after 1 of the 2 faces", "line 6"},
    {"truncated binary STL", "truncated.stl", binary_stl, U, "announces 1000 triangles", "truncated.stl"},
    {"NaN coordinate", "nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", R, "non-finite coordinate (nan)", "line 4 (vertex 1)"},
    {"overflowing coordinate", "inf.obj", "v 0 0 0\nv 1e400 0 0\nv 0 1 0\nf 1 2 3\n", R, "non-finite coordinate (inf)", "line 2 (vertex 1)"},
    {"not a number", "garbage.off", "OFF\n3 1 0\n0 0 0\n1 abc 0\n0 1 0\n3 0 1 2\n", U, "'abc', which is not a number", "line 4"},
    {"face index out of range", "range.off", "OFF\n3 1 0\n" + tri + "3 0 1 7\n", U, "vertex index 7, outside the valid range 0..2", "line 6"},
    {"OBJ index out of range", "range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", U, "uses vertex 9 but the file defines only 3", "line 4"},
    {"OBJ relative index before the start", "relative.obj", "v 0 0 0\nf -1 -2 -3\n", U, "points before the first vertex", "line 2"},
    {"edge shared by 3 faces", "fin.off", "OFF\n5 3 0\n" + tri + "0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n", R,
     "non-manifold edge(s); the first, between vertices 0 and 1, is shared by 3 faces", "line 8 (face 0)"},
    {"Moebius strip", "moebius.off", moebius_off(12), R, "not orientable", "face"},
    {"vertices but no faces", "cloud.off", "OFF\n3 0 0\n" + tri, R, "3 vertices but no faces", "cloud.off"},
    {"huge coordinate", "huge.off", "OFF\n3 1 0\n0 0 0\n1e300 0 0\n0 1 0\n3 0 1 2\n", R, "1e+300, beyond the supported range", "line 4 (vertex 1)"},
    {"only degenerate faces", "degenerate.off", "OFF\n3 2 0\n" + tri + "3 0 0 1\n2 1 2\n", R, "every face of the input is degenerate", ""},
    {"unsupported extension", "mesh.xyz", "0 0 0\n", U, "unsupported file extension 'xyz'", "mesh.xyz"},
    {"not an OFF file", "wrong.off", "PLY\n", U, "not OFF", "line 1"},
    {"1-triangle mesh", "one.off", "OFF\n3 1 0\n" + tri + "3 0 1 2\n", OK, "", ""},
  };
}

} // namespace

TEST(BadInputs, LibraryGivesLocatedMessages)
{
  const std::string dir = tsf_test::scratch_dir();
  for(const Bad_input& b : bad_inputs())
  {
    SCOPED_TRACE(b.label);
    Mesh m;
    const auto r = TSF::read_and_check_mesh(tsf_test::write_file(dir, b.file_name, b.content), m);
    EXPECT_EQ(r.problem.kind, b.kind) << r.problem.message();
    if(b.kind == TSF::Input_problem::NONE)
      continue;
    EXPECT_EQ(num_faces(m), 0u) << "a refused input leaves no mesh behind";
    EXPECT_NE(r.problem.what.find(b.what), std::string::npos) << r.problem.message();
    EXPECT_NE(r.problem.where.find(b.where), std::string::npos) << r.problem.message();
    EXPECT_FALSE(r.problem.advice.empty()) << "every message says what the user can do";
  }
}

TEST(BadInputs, OneTriangleIsAValidDisk)
{
  const std::string dir = tsf_test::scratch_dir();
  Mesh m;
  const auto r = TSF::read_and_check_mesh(tsf_test::write_file(dir, "one.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), m);
  ASSERT_TRUE(r.is_valid());
  ASSERT_EQ(r.facts.components.size(), 1u);
  EXPECT_EQ(r.facts.components[0].genus, 0);
  EXPECT_EQ(r.facts.components[0].boundary_loops, 1u);
  EXPECT_EQ(r.facts.components[0].euler_characteristic, 1);
}

#ifndef TSF_SANITIZED_BUILD
// The same inputs through the command-line program: exit code 2 and the message on stderr.
TEST(BadInputs, CommandLineExitCodes)
{
  const std::string dir = tsf_test::scratch_dir();
  for(const Bad_input& b : bad_inputs())
  {
    SCOPED_TRACE(b.label);
    const std::string path = tsf_test::write_file(dir, b.file_name, b.content);
    const auto r = tsf_test::run_command(tsf_test::tspline_fit() + " --info '" + path + "'", dir);
    if(b.kind == TSF::Input_problem::NONE)
    {
      EXPECT_EQ(r.exit_code, 0) << r.err;
      EXPECT_NE(r.out.find("1 component"), std::string::npos) << r.out;
      continue;
    }
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(b.what), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << "nothing on stdout for a refused input: " << r.out;
  }
}
#endif
