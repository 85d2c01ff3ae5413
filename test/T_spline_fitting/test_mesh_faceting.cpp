// mesh_faceting(): zero on a plane; the normal scatter grows with the roughness of a plane and
// halves with the edge length on a torus of revolution (the facets of a sampled smooth surface
// deviate from its normals in proportion to their size), the edge sagitta quarters with it
// (k l^2 / 8).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/T_spline_fitting/mesh_faceting.h>

#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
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
