// Thinning for the parameterization: the topology is kept, every input vertex is located on the
// thinned mesh close to where it was, and the correspondence points at live vertices.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/T_spline_fitting/mesh_checks.h>
#include <CGAL/T_spline_fitting/thin_mesh.h>

#include "test_support.h"

#include <gtest/gtest.h>

namespace TSF = CGAL::T_spline_fitting;
namespace PMP = CGAL::Polygon_mesh_processing;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

TEST(ThinMesh, KeepsTopologyAndLocatesEveryInputVertex)
{
  for(const char* name : {"kitten.off", "eight.off", "face_scan.off"})
  {
    SCOPED_TRACE(name);
    Mesh input, thinned;
    const auto checked = TSF::read_and_check_mesh(tsf_test::find_mesh(name), input);
    ASSERT_TRUE(checked.is_valid());
    const std::size_t target = input.number_of_vertices() / 4;
    const auto corr = TSF::thin_mesh(input, target, thinned);

    EXPECT_LE(thinned.number_of_vertices(), target + target / 10);
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(thinned));
    TSF::Topology_facts facts;
    TSF::compute_topology_facts(thinned, facts);
    ASSERT_EQ(facts.components.size(), 1u);
    EXPECT_EQ(facts.components[0].genus, checked.facts.components[0].genus);
    EXPECT_EQ(facts.components[0].boundary_loops, checked.facts.components[0].boundary_loops);

    ASSERT_EQ(corr.location.size(), input.number_of_vertices());
    const double diag = checked.facts.bbox_diagonal;
    EXPECT_LT(corr.max_distance, 0.01 * diag);
    for(Mesh::Vertex_index v : vertices(input))
    {
      const auto s = corr.surviving_vertex[std::size_t(v)];
      ASSERT_TRUE(thinned.is_valid(s) && !thinned.is_removed(s));
      const auto& loc = corr.location[std::size_t(v)];
      ASSERT_TRUE(PMP::is_in_face(loc, thinned));
      const K::Point_3 q = PMP::construct_point(loc, thinned);
      EXPECT_LE(std::sqrt(CGAL::squared_distance(q, input.point(v))), corr.max_distance * (1 + 1e-12) + 1e-15);
    }
  }
}

TEST(ThinMesh, SmallMeshIsCopiedUnchanged)
{
  Mesh input, thinned;
  CGAL::make_icosahedron(input, K::Point_3(0, 0, 0), 1.0);
  const auto corr = TSF::thin_mesh(input, 100, thinned);
  EXPECT_EQ(thinned.number_of_vertices(), 12u);
  EXPECT_EQ(corr.max_distance, 0.0);
  for(Mesh::Vertex_index v : vertices(input))
    EXPECT_EQ(corr.surviving_vertex[std::size_t(v)], v);
}
