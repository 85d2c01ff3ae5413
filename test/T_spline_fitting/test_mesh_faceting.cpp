// mesh_faceting(): zero on a plane; the normal scatter grows with the roughness of a plane and
// halves with the edge length on a torus of revolution (the facets of a sampled smooth surface
// deviate from its normals in proportion to their size), the edge sagitta quarters with it
// (k l^2 / 8). A vertex lifted steeply out of a plane is found as a spike, with its height; a
// lower one, a lifted border vertex, a cube's corners and a torus have none. flatten_spikes()
// puts a spike back onto the plane of its neighbours, and the repair stage does so when asked.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/T_spline_fitting/flatten_spikes.h>
#include <CGAL/T_spline_fitting/mesh_checks.h>
#include <CGAL/T_spline_fitting/mesh_faceting.h>

#include "test_support.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <vector>

namespace TSF = CGAL::T_spline_fitting;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

namespace {

// An n x n grid on the unit square, every vertex lifted by amplitude * a fixed pseudo-random value.
Mesh rough_plane(int n, double amplitude)
{
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i)
    {
      const double r = std::sin(12.9898 * i + 78.233 * j) * 43758.5453;
      v.push_back(m.add_vertex(K::Point_3(double(i) / n, double(j) / n, amplitude * (r - std::floor(r) - 0.5))));
    }
  auto at = [&](int i, int j) { return v[std::size_t(j * (n + 1) + i)]; };
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i)
    {
      m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return m;
}

Mesh torus(int nu, int nv)
{
  Mesh m;
  std::istringstream in(tsf_test::torus_off(nu, nv));
  EXPECT_TRUE(CGAL::IO::read_OFF(in, m));
  return m;
}

// The surface of [0, n]^3 with n x n unit squares on each side, each split along one diagonal.
Mesh cube(int n)
{
  Mesh m;
  std::map<std::array<int, 3>, Mesh::Vertex_index> index;
  auto vertex = [&](const std::array<int, 3>& p) {
    auto it = index.find(p);
    if(it == index.end())
      it = index.emplace(p, m.add_vertex(K::Point_3(p[0], p[1], p[2]))).first;
    return it->second;
  };
  for(int axis = 0; axis < 3; ++axis)
    for(int side = 0; side <= n; side += n)
      for(int i = 0; i < n; ++i)
        for(int j = 0; j < n; ++j)
        {
          // (a, b) span the side; the quad turns outwards (counterclockwise seen from outside).
          const int a = (axis + 1) % 3, b = (axis + 2) % 3;
          auto at = [&](int di, int dj) {
            std::array<int, 3> p{};
            p[std::size_t(axis)] = side;
            p[std::size_t(a)] = i + di;
            p[std::size_t(b)] = j + dj;
            return vertex(p);
          };
          if(side == n)
          {
            m.add_face(at(0, 0), at(1, 0), at(1, 1));
            m.add_face(at(0, 0), at(1, 1), at(0, 1));
          }
          else
          {
            m.add_face(at(0, 0), at(1, 1), at(1, 0));
            m.add_face(at(0, 0), at(0, 1), at(1, 1));
          }
        }
  return m;
}

} // namespace

TEST(MeshFaceting, IsZeroOnAPlane)
{
  const TSF::Mesh_faceting n = TSF::mesh_faceting(rough_plane(10, 0));
  EXPECT_EQ(n.faces, 200u);
  EXPECT_LE(n.normal_max, 1e-15);
  EXPECT_LE(n.sagitta_max, 1e-15);
}

TEST(MeshFaceting, GrowsWithTheRoughness)
{
  const TSF::Mesh_faceting a = TSF::mesh_faceting(rough_plane(20, 0.002));
  const TSF::Mesh_faceting b = TSF::mesh_faceting(rough_plane(20, 0.01));
  EXPECT_GT(a.normal_mean, 0);
  EXPECT_LT(a.normal_mean, b.normal_mean);
  EXPECT_LE(a.normal_mean, a.normal_percentile_90);
  EXPECT_LE(a.normal_percentile_90, a.normal_max);
  EXPECT_LE(a.sagitta_percentile_99, a.sagitta_max);
  // Small slopes: normal deviations and sagittas (normal change along a fixed edge) are linear in the amplitude.
  EXPECT_NEAR(b.normal_mean / a.normal_mean, 5.0, 0.25);
  EXPECT_NEAR(b.sagitta_max / a.sagitta_max, 5.0, 0.25);
}

TEST(MeshFaceting, ScalesWithTheEdgeLengthOnASmoothSurface)
{
  const TSF::Mesh_faceting coarse = TSF::mesh_faceting(torus(32, 16));
  const TSF::Mesh_faceting fine = TSF::mesh_faceting(torus(64, 32));
  EXPECT_EQ(fine.faces, 4096u);
  EXPECT_GT(fine.normal_mean, 0);
  EXPECT_NEAR(fine.normal_mean / coarse.normal_mean, 0.5, 0.1);
  EXPECT_NEAR(fine.sagitta_max / coarse.sagitta_max, 0.25, 0.03);
}

TEST(MeshFaceting, FindsASpikeAndItsHeight)
{
  // An interior grid vertex of the 10 x 10 plane has six neighbours, 0.1 (four) and 0.1 sqrt 2
  // (two) from it, their centroid: lifted by 0.05 it stands at a slope of 0.44.
  Mesh m = rough_plane(10, 0);
  const Mesh::Vertex_index tip(5 * 11 + 5);
  m.point(tip) = K::Point_3(0.5, 0.5, 0.05);
  const TSF::Mesh_faceting f = TSF::mesh_faceting(m);
  ASSERT_EQ(f.spikes, 1u);
  ASSERT_EQ(f.highest_spikes.size(), 1u);
  const double diagonal = std::sqrt(2 + 0.05 * 0.05);
  EXPECT_NEAR(f.highest_spikes[0].height, 0.05 / diagonal, 1e-12);
  EXPECT_NEAR(f.highest_spikes[0].slope, 0.05 / ((0.4 + 0.2 * std::sqrt(2.)) / 6), 1e-12);
  EXPECT_NEAR(f.highest_spikes[0].point[0], 0.5, 1e-15);
  EXPECT_NEAR(f.highest_spikes[0].point[2], 0.05, 1e-15);

  // At a slope of 0.26 it is no spike; nor is a lifted border vertex.
  m.point(tip) = K::Point_3(0.5, 0.5, 0.03);
  EXPECT_EQ(TSF::mesh_faceting(m).spikes, 0u);
  m.point(tip) = K::Point_3(0.5, 0.5, 0);
  m.point(Mesh::Vertex_index(5)) = K::Point_3(0.5, 0, 0.1);
  EXPECT_EQ(TSF::mesh_faceting(m).spikes, 0u);
}

TEST(MeshFaceting, FindsTheKinksOfTheBoundary)
{
  // The square's corners turn by 90 degrees over edges as long as the others: no kinks.
  Mesh m = rough_plane(10, 0);
  EXPECT_EQ(TSF::mesh_faceting(m).boundary_kinks, 0u);
  // Border vertex 5, (0.5, 0, 0), moved back to (0.39, -0.02, 0): a hook whose first edge,
  // 0.0224 long, is shorter than half the median edge (0.1). The border turns back at both of
  // its ends, vertex 4 (0.4, 0, 0) and vertex 5; vertex 6 turns little.
  m.point(Mesh::Vertex_index(5)) = K::Point_3(0.39, -0.02, 0);
  const TSF::Mesh_faceting f = TSF::mesh_faceting(m);
  ASSERT_EQ(f.boundary_kinks, 2u);
  ASSERT_EQ(f.sharpest_boundary_kinks.size(), 2u);
  const double in_x = -0.01, in_y = -0.02, out_x = 0.21, out_y = 0.02;
  const double in = std::hypot(in_x, in_y), out = std::hypot(out_x, out_y);
  const double diagonal = std::sqrt(1 + 1.02 * 1.02);
  EXPECT_NEAR(f.sharpest_boundary_kinks[0].turn, std::acos((in_x * out_x + in_y * out_y) / (in * out)), 1e-12);
  EXPECT_NEAR(f.sharpest_boundary_kinks[0].point[0], 0.39, 1e-15);
  EXPECT_NEAR(f.sharpest_boundary_kinks[0].length, out / diagonal, 1e-12);
  EXPECT_NEAR(f.sharpest_boundary_kinks[1].turn, std::acos(in_x * 0.1 / (in * 0.1)), 1e-12);
  EXPECT_NEAR(f.sharpest_boundary_kinks[1].point[0], 0.4, 1e-15);
  // A closed mesh has no border, hence no kinks.
  EXPECT_EQ(TSF::mesh_faceting(torus(32, 16)).boundary_kinks, 0u);
}

TEST(MeshFaceting, CornersAndSmoothSurfacesHaveNoSpikes)
{
  const Mesh c = cube(4);
  ASSERT_EQ(num_faces(c), 192u);
  ASSERT_TRUE(CGAL::is_closed(c));
  EXPECT_EQ(TSF::mesh_faceting(c).spikes, 0u);
  EXPECT_EQ(TSF::mesh_faceting(torus(32, 16)).spikes, 0u);
  EXPECT_EQ(TSF::mesh_faceting(rough_plane(20, 0.01)).spikes, 0u);
}

TEST(MeshFaceting, FlatteningPutsASpikeBackOntoItsNeighboursPlane)
{
  const Mesh plane = rough_plane(10, 0);
  Mesh m = plane;
  const Mesh::Vertex_index tip(5 * 11 + 5);
  m.point(tip) = K::Point_3(0.5, 0.5, 0.05);

  // The repair stage leaves the spike unless asked.
  Mesh kept, flattened;
  TSF::Mesh_check_result r = TSF::check_and_repair_mesh(m, kept);
  ASSERT_TRUE(r.is_valid());
  EXPECT_EQ(r.facts.repairs.flattened_spikes, 0u);
  EXPECT_EQ(TSF::mesh_faceting(kept).spikes, 1u);
  r = TSF::check_and_repair_mesh(m, flattened, CGAL::parameters::default_values(), TSF::parameters::flatten_spikes(true));
  ASSERT_TRUE(r.is_valid());
  EXPECT_EQ(r.facts.repairs.flattened_spikes, 1u);
  EXPECT_NEAR(r.facts.repairs.largest_spike_move, 0.05 / std::sqrt(2 + 0.05 * 0.05), 1e-12);
  EXPECT_EQ(TSF::mesh_faceting(flattened).spikes, 0u);
  EXPECT_NE(TSF::to_json(r.facts).dump().find("\"flattened_spikes\": 1"), std::string::npos) << TSF::to_json(r.facts).dump();

  // The vertex lands on z = 0, the plane of its neighbours; nothing else moves, and a second pass
  // finds nothing.
  const TSF::Spike_flattening once = TSF::flatten_spikes(m, get(CGAL::vertex_point, m));
  EXPECT_EQ(once.flattened, 1u);
  for(Mesh::Vertex_index v : vertices(m))
    EXPECT_LE(std::sqrt(CGAL::squared_distance(m.point(v), plane.point(v))), 1e-15) << v;
  EXPECT_EQ(TSF::flatten_spikes(m, get(CGAL::vertex_point, m)).flattened, 0u);
}
