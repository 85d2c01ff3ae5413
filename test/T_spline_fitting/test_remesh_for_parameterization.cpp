// The two remeshings of a coarse mesh: refine_within_faces() keeps the surface point for point
// and the input's vertices where they are; remesh_for_parameterization() keeps the topology and
// locates every input vertex close to where it was.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/T_spline_fitting/mesh_checks.h>
#include <CGAL/T_spline_fitting/remesh_for_parameterization.h>

#include "test_support.h"

#include <gtest/gtest.h>

namespace TSF = CGAL::T_spline_fitting;
namespace PMP = CGAL::Polygon_mesh_processing;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Mesh> > > Tree;

namespace {

// A coarse torus of 6 x 4 quads, each split into two triangles: long faces, few vertices.
Mesh coarse_torus()
{
  Mesh m;
  const int nu = 6, nv = 4;
  std::vector<Mesh::Vertex_index> v;
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j)
    {
      const double a = 2 * CGAL_PI * i / nu, b = 2 * CGAL_PI * j / nv;
      v.push_back(m.add_vertex(K::Point_3((3 + std::cos(b)) * std::cos(a), (3 + std::cos(b)) * std::sin(a), std::sin(b))));
    }
  auto at = [&](int i, int j) { return v[std::size_t(((i + nu) % nu) * nv + (j + nv) % nv)]; };
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j)
    {
      m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return m;
}

void expect_same_topology(const Mesh& a, const Mesh& b)
{
  TSF::Topology_facts fa, fb;
  TSF::compute_topology_facts(a, fa);
  TSF::compute_topology_facts(b, fb);
  ASSERT_EQ(fb.components.size(), fa.components.size());
  for(std::size_t k = 0; k < fa.components.size(); ++k)
  {
    EXPECT_EQ(fb.components[k].genus, fa.components[k].genus);
    EXPECT_EQ(fb.components[k].boundary_loops, fa.components[k].boundary_loops);
  }
}

} // namespace

TEST(RefineWithinFaces, KeepsTheSurfacePointForPointAndTheInputVertices)
{
  const Mesh input = coarse_torus();
  const double length = TSF::remeshing_edge_length(input, 3000);
  Mesh refined;
  const auto of_input = TSF::refine_within_faces(input, length, refined);
  ASSERT_TRUE(CGAL::is_valid_polygon_mesh(refined));
  EXPECT_GT(refined.number_of_vertices(), 1500u);
  expect_same_topology(input, refined);
  // The input's vertices are kept where they were.
  ASSERT_EQ(of_input.size(), input.number_of_vertices());
  for(Mesh::Vertex_index v : vertices(input))
    EXPECT_EQ(refined.point(of_input[std::size_t(v)]), input.point(v));
  // Every new vertex lies on a face of the input, and the area is the same: no face leaves it.
  Tree tree(faces(input).first, faces(input).second, input);
  for(Mesh::Vertex_index v : vertices(refined))
    EXPECT_LT(std::sqrt(tree.squared_distance(refined.point(v))), 1e-12);
  EXPECT_NEAR(PMP::area(refined), PMP::area(input), 1e-9 * PMP::area(input));
  // The faces are small: no edge is much longer than asked.
  double longest = 0;
  for(Mesh::Edge_index e : edges(refined))
    longest = std::max(longest, std::sqrt(CGAL::squared_distance(refined.point(source(e, refined)),
                                                                 refined.point(target(e, refined)))));
  EXPECT_LT(longest, 2 * length);
}

TEST(RemeshForParameterization, KeepsTheTopologyAndLocatesEveryInputVertex)
{
  for(const char* name : {"kitten.off", "eight.off"})
  {
    SCOPED_TRACE(name);
    Mesh input, remeshed;
    const auto checked = TSF::read_and_check_mesh(tsf_test::find_mesh(name), input);
    ASSERT_TRUE(checked.is_valid());
    const double length = TSF::remeshing_edge_length(input, input.number_of_vertices() / 3);
    const auto located = TSF::remesh_for_parameterization(input, length, remeshed);
    ASSERT_TRUE(CGAL::is_valid_polygon_mesh(remeshed));
    EXPECT_LT(remeshed.number_of_vertices(), input.number_of_vertices());
    expect_same_topology(input, remeshed);
    ASSERT_EQ(located.location.size(), input.number_of_vertices());
    // A vertex is off the coarser surface by the bow of its new edges at most.
    EXPECT_LT(located.max_distance, 0.5 * length);
    for(Mesh::Vertex_index v : vertices(input))
    {
      const auto& loc = located.location[std::size_t(v)];
      ASSERT_TRUE(PMP::is_in_face(loc, remeshed));
      EXPECT_LE(std::sqrt(CGAL::squared_distance(PMP::construct_point(loc, remeshed), input.point(v))),
                located.max_distance * (1 + 1e-12) + 1e-15);
    }
  }
}

// Refining an edge far longer than the target length cuts the faces beside it into needles,
// whose remeshing takes time and memory without bound: such a mesh is refused, and the message
// gives the edge's ends. A regular coarse mesh is not.
TEST(RemeshingRefusal, NamesAnEdgeFarLongerThanTheTargetLength)
{
  Mesh torus = coarse_torus();
  const double length = TSF::remeshing_edge_length(torus, 3000);
  EXPECT_EQ(TSF::remeshing_refusal(torus, length), "");
  torus.point(*torus.vertices().begin()) = K::Point_3(1000, 0, 0);
  const double stretched = TSF::remeshing_edge_length(torus, 3000);
  const std::string why = TSF::remeshing_refusal(torus, stretched);
  EXPECT_NE(why.find("(1e+03 0 0)"), std::string::npos) << why;
  EXPECT_NE(why.find("times the target edge length"), std::string::npos) << why;
}

