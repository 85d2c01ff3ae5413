// facet_normal_noise(): zero on a plane, growing with the roughness of a plane, and halving with
// the edge length on a torus of revolution (the facets of a sampled smooth surface deviate from
// its normals in proportion to their size).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/T_spline_fitting/facet_normal_noise.h>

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

TEST(FacetNormalNoise, IsZeroOnAPlane)
{
  const TSF::Facet_normal_noise n = TSF::facet_normal_noise(rough_plane(10, 0));
  EXPECT_EQ(n.faces, 200u);
  EXPECT_LE(n.max, 1e-15);
}

TEST(FacetNormalNoise, GrowsWithTheRoughness)
{
  const TSF::Facet_normal_noise a = TSF::facet_normal_noise(rough_plane(20, 0.002));
  const TSF::Facet_normal_noise b = TSF::facet_normal_noise(rough_plane(20, 0.01));
  EXPECT_GT(a.mean, 0);
  EXPECT_LT(a.mean, b.mean);
  EXPECT_LE(a.mean, a.percentile_90);
  EXPECT_LE(a.percentile_90, a.max);
  // Small slopes: the deviation is linear in the amplitude.
  EXPECT_NEAR(b.mean / a.mean, 5.0, 0.25);
}

TEST(FacetNormalNoise, HalvesWithTheEdgeLengthOnASmoothSurface)
{
  const TSF::Facet_normal_noise coarse = TSF::facet_normal_noise(torus(32, 16));
  const TSF::Facet_normal_noise fine = TSF::facet_normal_noise(torus(64, 32));
  EXPECT_EQ(fine.faces, 4096u);
  EXPECT_GT(fine.mean, 0);
  EXPECT_NEAR(fine.mean / coarse.mean, 0.5, 0.1);
}
