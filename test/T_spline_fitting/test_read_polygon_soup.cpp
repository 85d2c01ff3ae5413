// Reading OFF, OBJ, PLY (ASCII, binary little/big-endian, face and tristrips) and STL (ASCII and
// binary, welding bit-identical corners) into a soup with source lines.
#include <CGAL/T_spline_fitting/IO/read_polygon_soup.h>

#include "test_support.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace TSF = CGAL::T_spline_fitting;
using tsf_test::scratch_dir;
using tsf_test::write_file;

namespace {

TSF::Polygon_soup read_ok(const std::string& path)
{
  TSF::Polygon_soup soup;
  TSF::Input_problem problem;
  EXPECT_TRUE(TSF::IO::read_polygon_soup(path, soup, problem)) << problem.message();
  return soup;
}

TSF::Input_problem read_fails(const std::string& path)
{
  TSF::Polygon_soup soup;
  TSF::Input_problem problem;
  EXPECT_FALSE(TSF::IO::read_polygon_soup(path, soup, problem));
  EXPECT_EQ(problem.kind, TSF::Input_problem::UNREADABLE);
  return problem;
}

template <typename T>
void put(std::string& s, T v, bool big_endian = false)
{
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if(big_endian)
    for(std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  s.append(b, sizeof(T));
}

// A unit square as a triangle strip 0 1 2 3 (two triangles), plus a -1 and a lone strip of 3.
std::string strip_ply(bool binary, bool big_endian)
{
  std::string s = "ply\nformat ";
  s += binary ? (big_endian ? "binary_big_endian" : "binary_little_endian") : "ascii";
  s += " 1.0\ncomment made by the test\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
       "property uchar red\nelement tristrips 1\nproperty list int int vertex_indices\nend_header\n";
  const float xyz[5][3] = {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}, {2, 1, 0}};
  const int strip[] = {0, 1, 2, 3, -1, 2, 4, 3};
  if(!binary)
  {
    for(const auto& p : xyz) s += std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + " 255\n";
    s += "8";
    for(int i : strip) s += " " + std::to_string(i);
    return s + "\n";
  }
  for(const auto& p : xyz)
  {
    for(float c : p) put(s, c, big_endian);
    put(s, std::uint8_t(255), big_endian);
  }
  put(s, std::int32_t(8), big_endian);
  for(int i : strip) put(s, std::int32_t(i), big_endian);
  return s;
}

} // namespace

TEST(ReadPolygonSoup, OffWithCommentsColoursAndCountsOnTheHeaderLine)
{
  const std::string dir = scratch_dir();
  const auto soup = read_ok(write_file(dir, "m.off",
    "COFF 4 2 0 # header with counts\n# a comment line\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n\n0 1 0 1 1 1 1\n1 1 0 0 0 0 1\n"
    "3 0 1 2 200 10 10\n3 2 1 3\n"));
  ASSERT_EQ(soup.points.size(), 4u);
  ASSERT_EQ(soup.polygons.size(), 2u);
  EXPECT_EQ(soup.polygons[1], (std::vector<std::size_t>{2, 1, 3}));
  EXPECT_EQ(soup.point_lines[2], 6u) << "blank and comment lines still count";
  EXPECT_EQ(soup.polygon_lines[0], 8u);
  EXPECT_EQ(soup.points[3][1], 1.0);
}

TEST(ReadPolygonSoup, ObjWithAttributesNegativeAndForwardIndices)
{
  const std::string dir = scratch_dir();
  const auto soup = read_ok(write_file(dir, "m.obj",
    "# obj\nmtllib x.mtl\nv 0 0 0\nv 1 0 0\nvt 0 0\nvn 0 0 1\nv 0 1 0\nf 1/1/1 2//1 3\nf -3 -1 4\nv 1 1 0 1.0\ng group\ns off\n"));
  ASSERT_EQ(soup.points.size(), 4u);
  ASSERT_EQ(soup.polygons.size(), 2u);
  EXPECT_EQ(soup.polygons[0], (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(soup.polygons[1], (std::vector<std::size_t>{0, 2, 3})) << "negative = relative, 4 = defined later";
  EXPECT_EQ(soup.polygon_lines[1], 9u);
}

TEST(ReadPolygonSoup, PlyTriangleStripsInEveryEncoding)
{
  const std::string dir = scratch_dir();
  for(int mode = 0; mode < 3; ++mode)
  {
    SCOPED_TRACE(mode);
    const auto soup = read_ok(write_file(dir, "s" + std::to_string(mode) + ".ply", strip_ply(mode > 0, mode == 2)));
    ASSERT_EQ(soup.points.size(), 5u);
    ASSERT_EQ(soup.polygons.size(), 3u);
    EXPECT_EQ(soup.polygons[0], (std::vector<std::size_t>{0, 1, 2}));
    EXPECT_EQ(soup.polygons[1], (std::vector<std::size_t>{2, 1, 3})) << "odd strip triangles swap their first two corners";
    EXPECT_EQ(soup.polygons[2], (std::vector<std::size_t>{2, 4, 3}));
    EXPECT_EQ(soup.points[4][0], 2.0);
    EXPECT_NE(soup.format.find("tristrips"), std::string::npos);
  }
}

TEST(ReadPolygonSoup, PlyFaceListWithExtraProperties)
{
  const std::string dir = scratch_dir();
  std::string s = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
                  "property float quality\nelement face 1\nproperty uchar flags\nproperty list uchar uint vertex_indices\n"
                  "element edge 0\nproperty int vertex1\nend_header\n";
  const double xyz[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  for(const auto& p : xyz) { for(double c : p) put(s, c); put(s, 0.5f); }
  put(s, std::uint8_t(7));
  put(s, std::uint8_t(3));
  for(std::uint32_t i : {0u, 1u, 2u}) put(s, i);
  const auto soup = read_ok(write_file(dir, "f.ply", s));
  ASSERT_EQ(soup.polygons.size(), 1u);
  EXPECT_EQ(soup.polygons[0], (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(soup.points[2][1], 1.0);
  EXPECT_TRUE(soup.point_lines.empty()) << "binary files have no lines";
}

TEST(ReadPolygonSoup, TruncatedBinaryPlyIsUnreadable)
{
  const std::string dir = scratch_dir();
  std::string s = strip_ply(true, false);
  s.resize(s.size() - 6);
  const auto p = read_fails(write_file(dir, "t.ply", s));
  EXPECT_NE(p.what.find("tristrips"), std::string::npos) << p.message();
}

TEST(ReadPolygonSoup, StlAsciiAndBinaryWeldBitIdenticalCorners)
{
  const std::string dir = scratch_dir();
  const std::string ascii =
    "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
    "facet normal 0 0 1\nouter loop\nvertex 1 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\n"
    "facet normal 0 0 1\nouter loop\nvertex 1 0 0\nvertex 1.0000001 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid s\n";
  const auto a = read_ok(write_file(dir, "a.stl", ascii));
  EXPECT_EQ(a.polygons.size(), 3u);
  EXPECT_EQ(a.points.size(), 5u) << "only bit-identical corners are welded";
  EXPECT_EQ(a.polygons[1], (std::vector<std::size_t>{1, 3, 2}));
  EXPECT_EQ(a.polygon_lines[1], 9u);

  std::string bin(80, ' ');
  bin.replace(0, 5, "solid"); // binary files may start with "solid" too
  put(bin, std::uint32_t(2));
  const float tris[2][3][3] = {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{1, 0, 0}, {1, 1, 0}, {0, 1, 0}}};
  for(const auto& t : tris)
  {
    for(int k = 0; k < 3; ++k) put(bin, 0.0f);
    for(const auto& p : t) for(float c : p) put(bin, c);
    put(bin, std::uint16_t(0));
  }
  const auto b = read_ok(write_file(dir, "b.stl", bin));
  EXPECT_EQ(b.format, "STL (binary)");
  EXPECT_EQ(b.points.size(), 4u);
  EXPECT_EQ(b.polygons[1], (std::vector<std::size_t>{1, 3, 2}));

  bin.resize(bin.size() - 20);
  const auto p = read_fails(write_file(dir, "c.stl", bin));
  EXPECT_NE(p.what.find("announces 2 triangles"), std::string::npos) << p.message();
}

TEST(ReadPolygonSoup, SharedMeshesReadWithTheirStoredCounts)
{
  struct Case { const char* name; std::size_t v, f; const char* format; };
  const Case cases[] = {{"hippo.ply", 23105, 46202, "PLY (binary little-endian, tristrips)"},
                        {"many_small_holes.ply", 2004, 3524, "PLY (binary little-endian)"},
                        {"knot.stl", 800, 1600, "STL (binary)"},
                        {"teapot.obj", 3644, 6320, "OBJ (ASCII)"},
                        {"eight.off", 766, 1536, "OFF (ASCII)"}};
  for(const Case& c : cases)
  {
    const std::string path = tsf_test::find_mesh(c.name);
    if(path.empty())
    {
      std::cout << "[ SKIPPED  ] " << c.name << ": not shipped in the repository and no shared mesh folder\n";
      continue;
    }
    SCOPED_TRACE(c.name);
    const auto soup = read_ok(path);
    EXPECT_EQ(soup.points.size(), c.v);
    EXPECT_EQ(soup.polygons.size(), c.f);
    EXPECT_EQ(soup.format, c.format);
  }
}
