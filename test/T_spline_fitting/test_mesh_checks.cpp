// The input checks and the repair policy: each repair on a hand-made soup with a known answer,
// the facts of every manifold development mesh (expected values measured independently, see
// the shared SOURCES.md), and the non-manifold real meshes (repaired with counts, or refused).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/T_spline_fitting/mesh_checks.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace TSF = CGAL::T_spline_fitting;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

namespace {

TSF::Polygon_soup soup_of(std::vector<std::array<double, 3> > pts, std::vector<std::vector<std::size_t> > polys)
{
  TSF::Polygon_soup s;
  s.points = std::move(pts);
  s.polygons = std::move(polys);
  s.file_name = "soup";
  return s;
}

// A closed outward tetrahedron.
TSF::Polygon_soup tetrahedron(double shift = 0)
{
  return soup_of({{{shift, 0, 0}}, {{shift + 1, 0, 0}}, {{shift, 1, 0}}, {{shift, 0, 1}}},
                 {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}});
}

void append(TSF::Polygon_soup& a, const TSF::Polygon_soup& b)
{
  const std::size_t off = a.points.size();
  a.points.insert(a.points.end(), b.points.begin(), b.points.end());
  for(auto poly : b.polygons)
  {
    for(auto& v : poly) v += off;
    a.polygons.push_back(poly);
  }
}

TSF::Mesh_check_result check(const TSF::Polygon_soup& s, Mesh& m)
{
  TSF::Mesh_check_result r = TSF::check_and_repair_polygon_soup(s, m);
  EXPECT_TRUE(r.is_valid()) << r.problem.message();
  if(r.is_valid())
  {
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(m));
    EXPECT_TRUE(CGAL::is_triangle_mesh(m));
  }
  return r;
}

} // namespace

TEST(MeshChecks, CleanTetrahedronNeedsNoRepair)
{
  Mesh m;
  const auto r = check(tetrahedron(), m);
  EXPECT_EQ(r.facts.repairs.total(), 0u);
  ASSERT_EQ(r.facts.components.size(), 1u);
  EXPECT_EQ(r.facts.components[0].euler_characteristic, 2);
  EXPECT_EQ(r.facts.components[0].genus, 0);
  EXPECT_EQ(r.facts.components[0].orientation, TSF::Orientation_class::OUTWARD);
  EXPECT_EQ(r.facts.input_orientation, TSF::Orientation_class::OUTWARD);
  EXPECT_TRUE(r.facts.input_manifold);
  EXPECT_NEAR(r.facts.bbox_diagonal, std::sqrt(3.0), 1e-15);
}

TEST(MeshChecks, InwardClosedComponentIsFlipped)
{
  auto s = tetrahedron();
  for(auto& p : s.polygons) std::reverse(p.begin(), p.end());
  append(s, tetrahedron(5)); // a second, outward, component stays as it is
  Mesh m;
  const auto r = check(s, m);
  EXPECT_EQ(r.facts.input_orientation, TSF::Orientation_class::INWARD);
  EXPECT_EQ(r.facts.repairs.flipped_inward_components, 1u);
  ASSERT_EQ(r.facts.components.size(), 2u);
  for(const auto& c : r.facts.components)
    EXPECT_EQ(c.orientation, TSF::Orientation_class::OUTWARD);
}

TEST(MeshChecks, InconsistentFacesAreReoriented)
{
  auto s = tetrahedron();
  std::reverse(s.polygons[1].begin(), s.polygons[1].end());
  Mesh m;
  const auto r = check(s, m);
  EXPECT_EQ(r.facts.defects.inconsistent_orientation_edges, 3u);
  EXPECT_EQ(r.facts.input_orientation, TSF::Orientation_class::INCONSISTENT);
  EXPECT_EQ(r.facts.repairs.reoriented_faces, 1u) << "the minority face is flipped";
  EXPECT_EQ(r.facts.components[0].orientation, TSF::Orientation_class::OUTWARD);
}

TEST(MeshChecks, DuplicateAndIsolatedVerticesDuplicateAndDegenerateFaces)
{
  // A square of two triangles, where the second triangle uses a bit-identical copy of vertex 2,
  // plus an unused vertex, a repeated triangle (other winding), and two degenerate records.
  auto s = soup_of({{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}, {{1, 1, 0}}, {{0, 1, 0}}, {{7, 7, 7}}},
                   {{0, 1, 2}, {1, 3, 4}, {2, 1, 0}, {0, 0, 1}, {0, 1}});
  Mesh m;
  const auto r = check(s, m);
  EXPECT_EQ(r.facts.defects.duplicate_vertices, 1u);
  EXPECT_EQ(r.facts.defects.isolated_vertices, 1u);
  EXPECT_EQ(r.facts.defects.duplicate_faces, 1u);
  EXPECT_EQ(r.facts.defects.degenerate_faces, 2u);
  EXPECT_EQ(r.facts.repairs.merged_duplicate_vertices, 1u);
  EXPECT_EQ(r.facts.repairs.removed_isolated_vertices, 1u);
  EXPECT_EQ(r.facts.repairs.removed_duplicate_faces, 1u);
  EXPECT_EQ(r.facts.repairs.removed_degenerate_faces, 2u);
  EXPECT_EQ(r.facts.vertices, 4u);
  EXPECT_EQ(r.facts.faces, 2u);
  EXPECT_EQ(r.facts.components[0].boundary_loops, 1u);
  EXPECT_EQ(r.facts.components[0].genus, 0);
}

TEST(MeshChecks, PolygonsAreTriangulated)
{
  // A cube of 6 quads.
  auto s = soup_of({{{0, 0, 0}}, {{1, 0, 0}}, {{1, 1, 0}}, {{0, 1, 0}}, {{0, 0, 1}}, {{1, 0, 1}}, {{1, 1, 1}}, {{0, 1, 1}}},
                   {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}});
  Mesh m;
  const auto r = check(s, m);
  EXPECT_EQ(r.facts.defects.polygons, 6u);
  EXPECT_EQ(r.facts.repairs.triangulated_polygons, 6u);
  EXPECT_EQ(r.facts.faces, 12u);
  EXPECT_EQ(r.facts.edges, 18u);
  EXPECT_EQ(r.facts.components[0].orientation, TSF::Orientation_class::OUTWARD);
}

TEST(MeshChecks, NonManifoldVertexIsSplitIntoItsFans)
{
  // Two tetrahedra touching at one vertex (index 0 of both).
  auto s = tetrahedron();
  TSF::Polygon_soup t = soup_of({{{0, 0, 0}}, {{-1, 0, 0}}, {{0, -1, 0}}, {{0, 0, -1}}}, {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {0, 2, 3}});
  const std::size_t off = s.points.size();
  s.points.insert(s.points.end(), t.points.begin() + 1, t.points.end());
  for(auto poly : t.polygons)
  {
    for(auto& v : poly) v = (v == 0) ? 0 : v + off - 1;
    s.polygons.push_back(poly);
  }
  Mesh m;
  const auto r = check(s, m);
  EXPECT_FALSE(r.facts.input_manifold);
  EXPECT_EQ(r.facts.defects.non_manifold_vertices, 1u);
  EXPECT_EQ(r.facts.repairs.split_non_manifold_vertices, 1u);
  EXPECT_EQ(r.facts.vertices, 8u);
  ASSERT_EQ(r.facts.components.size(), 2u);
  for(const auto& c : r.facts.components)
  {
    EXPECT_EQ(c.genus, 0);
    EXPECT_EQ(c.orientation, TSF::Orientation_class::OUTWARD);
  }
}

TEST(MeshChecks, ZeroAreaTriangleIsCollapsed)
{
  // A triangle fan around vertex 4 in which one triangle has three collinear corners.
  auto s = soup_of({{{0, 0, 0}}, {{2, 0, 0}}, {{2, 2, 0}}, {{0, 2, 0}}, {{1, 1, 0}}, {{1, 0, 0}}},
                   {{0, 5, 4}, {5, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}, {0, 1, 5}});
  // The last face (0,1,5) is collinear and overlaps the bottom edge: it is the only zero-area face.
  Mesh m;
  const auto r = TSF::check_and_repair_polygon_soup(s, m);
  EXPECT_EQ(r.facts.defects.degenerate_faces, 1u);
  if(r.is_valid())
  {
    EXPECT_GE(r.facts.repairs.removed_degenerate_faces, 1u);
    for(auto f : faces(m))
      EXPECT_FALSE(CGAL::Polygon_mesh_processing::is_degenerate_triangle_face(f, m));
  }
  else
    EXPECT_EQ(r.problem.kind, TSF::Input_problem::REFUSED) << r.problem.message();
}

TEST(MeshChecks, ADiskOfThreeBoundaryVerticesGetsAFourthAtTheMidpointOfItsLongestEdge)
{
  // One triangle: its longest edge runs from (4, 0, 0) to (0, 3, 0).
  Mesh m;
  const auto r = check(soup_of({{{0, 0, 0}}, {{4, 0, 0}}, {{0, 3, 0}}}, {{0, 1, 2}}), m);
  EXPECT_EQ(r.facts.repairs.split_boundary_edges, 1u);
  EXPECT_EQ(r.facts.repairs.total(), 1u);
  EXPECT_EQ(r.facts.vertices, 4u);
  EXPECT_EQ(r.facts.faces, 2u);
  ASSERT_EQ(r.facts.components.size(), 1u);
  EXPECT_EQ(r.facts.components[0].boundary_loops, 1u);
  EXPECT_EQ(r.facts.components[0].genus, 0);
  bool midpoint = false;
  for(auto v : vertices(m))
    midpoint = midpoint || m.point(v) == K::Point_3(2, 1.5, 0);
  EXPECT_TRUE(midpoint);
  double area = 0;
  for(auto f : faces(m))
    area += CGAL::Polygon_mesh_processing::face_area(f, m);
  EXPECT_DOUBLE_EQ(area, 6.0) << "the split keeps the geometry";
  EXPECT_NE(TSF::to_json(r.facts).dump().find("\"split_boundary_edges\": 1"), std::string::npos);

  // A disk with four or more boundary vertices, and a closed surface, are left as they are.
  Mesh square, tet;
  EXPECT_EQ(check(soup_of({{{0, 0, 0}}, {{1, 0, 0}}, {{1, 1, 0}}, {{0, 1, 0}}}, {{0, 1, 2}, {0, 2, 3}}), square)
              .facts.repairs.split_boundary_edges, 0u);
  EXPECT_EQ(check(tetrahedron(), tet).facts.repairs.total(), 0u);
}

TEST(MeshChecks, InMemoryMeshAndSimpleCartesianKernel)
{
  typedef CGAL::Simple_cartesian<double> SC;
  CGAL::Surface_mesh<SC::Point_3> in, out;
  CGAL::make_icosahedron(in, SC::Point_3(0, 0, 0), 1.0);
  const auto r = TSF::check_and_repair_mesh(in, out);
  ASSERT_TRUE(r.is_valid()) << r.problem.message();
  EXPECT_EQ(r.facts.vertices, 12u);
  EXPECT_EQ(r.facts.faces, 20u);
  EXPECT_EQ(r.facts.components[0].genus, 0);
}

// Expected values: counts, topology and orientation from ../shared/data/meshes/SOURCES.md.
struct Expected
{
  const char* name;
  std::size_t stored_v, used_v, f, e;
  long chi;
  std::size_t loops, components;
  long genus;
  const char* orientation;
};

// Short names in test listings.
void PrintTo(const Expected& x, std::ostream* os) { *os << x.name; }

class SharedMeshFacts : public ::testing::TestWithParam<Expected> {};

TEST_P(SharedMeshFacts, AreReproduced)
{
  const Expected& x = GetParam();
  const std::string path = tsf_test::find_mesh(x.name);
  if(path.empty())
    GTEST_SKIP() << x.name << " is not shipped in the repository and the shared mesh folder is absent";
  Mesh m;
  const auto r = TSF::read_and_check_mesh(path, m);
  ASSERT_TRUE(r.is_valid()) << r.problem.message();
  const TSF::Topology_facts& f = r.facts;
  EXPECT_EQ(f.input_vertices, x.stored_v);
  EXPECT_EQ(f.vertices, x.used_v);
  EXPECT_EQ(f.repairs.removed_isolated_vertices, x.stored_v - x.used_v);
  EXPECT_EQ(f.faces, x.f);
  EXPECT_EQ(f.edges, x.e);
  EXPECT_EQ(f.euler_characteristic(), x.chi);
  ASSERT_EQ(f.components.size(), x.components);
  EXPECT_EQ(f.components[0].boundary_loops, x.loops);
  EXPECT_EQ(f.components[0].genus, x.genus);
  EXPECT_TRUE(f.input_manifold);
  EXPECT_STREQ(TSF::to_string(f.input_orientation), x.orientation);
  EXPECT_EQ(f.components[0].orientation, x.loops ? TSF::Orientation_class::OPEN : TSF::Orientation_class::OUTWARD)
    << "closed components are outward after repair";
  EXPECT_EQ(f.repairs.flipped_inward_components, std::string(x.orientation) == "inward" ? 1u : 0u);
}

INSTANTIATE_TEST_SUITE_P(
  AllManifold, SharedMeshFacts,
  ::testing::Values(Expected{"eight.off", 766, 766, 1536, 2304, -2, 0, 1, 2, "outward"},
                    Expected{"3holes.off", 3596, 3596, 7200, 10800, -4, 0, 1, 3, "outward"},
                    Expected{"fertility.off", 4494, 4494, 9000, 13500, -6, 0, 1, 4, "outward"},
                    Expected{"rocker_arm.obj", 10044, 10044, 20088, 30132, 0, 0, 1, 1, "outward"},
                    Expected{"kitten.off", 10000, 10000, 20000, 30000, 0, 0, 1, 1, "outward"},
                    Expected{"botijo.off", 39774, 39774, 79564, 119346, -8, 0, 1, 5, "outward"},
                    Expected{"stanford_bunny.obj", 35947, 34834, 69451, 104288, -3, 5, 1, 0, "consistent (open)"},
                    Expected{"max_planck.off", 12556, 12556, 25108, 37662, 2, 0, 1, 0, "outward"},
                    Expected{"david_head.obj", 25732, 25732, 51460, 77190, 2, 0, 1, 0, "outward"},
                    Expected{"elephant.obj", 6034, 6034, 12064, 18096, 2, 0, 1, 0, "outward"},
                    Expected{"fandisk.off", 7229, 7229, 14454, 21681, 2, 0, 1, 0, "outward"},
                    Expected{"camel_head.off", 11381, 11381, 22704, 34084, 1, 1, 1, 0, "consistent (open)"},
                    Expected{"face_scan.off", 1180, 1180, 2000, 3179, 1, 1, 1, 0, "consistent (open)"},
                    Expected{"casting.off", 5096, 5096, 10224, 15336, -16, 0, 1, 9, "inward"},
                    Expected{"nefertiti.obj", 49971, 49971, 99938, 149907, 2, 0, 1, 0, "outward"},
                    Expected{"plane_holes.obj", 8519, 8519, 16747, 25291, -25, 27, 1, 0, "consistent (open)"},
                    Expected{"knot.stl", 800, 800, 1600, 2400, 0, 0, 1, 1, "outward"}),
  [](const ::testing::TestParamInfo<Expected>& info) {
    std::string n = info.param.name;
    for(char& c : n) if(!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return n;
  });

// The non-manifold real meshes end repaired (with counts) or refused with a message, never crash.
TEST(MeshChecks, NonManifoldRealMeshes)
{
  struct Case { const char* name; bool repaired; std::size_t split; std::size_t components; };
  const Case cases[] = {{"hippo.ply", true, 3, 3}, {"many_small_holes.ply", true, 6, 1},
                        {"teapot.obj", true, 1, 4}, {"truck.obj", false, 0, 0}};
  for(const Case& c : cases)
  {
    const std::string path = tsf_test::find_mesh(c.name);
    if(path.empty())
    {
      std::cout << "[ SKIPPED  ] " << c.name << ": shared mesh folder absent\n";
      continue;
    }
    SCOPED_TRACE(c.name);
    Mesh m;
    const auto r = TSF::read_and_check_mesh(path, m);
    EXPECT_FALSE(r.facts.input_manifold || (r.is_valid() && r.facts.repairs.total() == 0));
    if(!c.repaired)
    {
      EXPECT_EQ(r.problem.kind, TSF::Input_problem::REFUSED);
      EXPECT_NE(r.problem.what.find("54 non-manifold edge"), std::string::npos) << r.problem.message();
      continue;
    }
    ASSERT_TRUE(r.is_valid()) << r.problem.message();
    EXPECT_EQ(r.facts.repairs.split_non_manifold_vertices, c.split);
    EXPECT_EQ(r.facts.components.size(), c.components);
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(m));
    for(const auto& comp : r.facts.components)
      EXPECT_EQ(comp.genus, 0);
  }
}
