// The mesh normal field the normal tolerance is measured against (internal/vertex_normals.h):
// angle-weighted vertex normals do not depend on how the faces around a vertex are triangulated,
// they are the exact normals on a regular cylinder, and the interpolation and the barycentric
// coordinates reproduce their inputs.
#include <CGAL/T_spline_fitting/internal/vertex_normals.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace TSFI = CGAL::T_spline_fitting::internal;
typedef std::array<std::size_t, 3> Face;

namespace {

// The unit cube with each square split along one of its diagonals (`flip` chooses which),
// faces outward.
void cube(bool flip, std::vector<Eigen::Vector3d>& points, std::vector<Face>& faces)
{
  points.clear();
  for(int i = 0; i < 8; ++i)
    points.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  // Squares as counter-clockwise loops seen from outside.
  const std::size_t squares[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  faces.clear();
  for(const auto& q : squares)
  {
    if(flip)
    {
      faces.push_back({{q[0], q[1], q[2]}});
      faces.push_back({{q[0], q[2], q[3]}});
    }
    else
    {
      faces.push_back({{q[1], q[2], q[3]}});
      faces.push_back({{q[1], q[3], q[0]}});
    }
  }
}

} // namespace

TEST(Vertex_normals, cube_corners_point_along_the_diagonals_whatever_the_triangulation)
{
  for(bool flip : {false, true})
  {
    std::vector<Eigen::Vector3d> points;
    std::vector<Face> faces;
    cube(flip, points, faces);
    const std::vector<Eigen::Vector3d> n = TSFI::angle_weighted_vertex_normals(points, faces);
    ASSERT_EQ(n.size(), 8u);
    for(std::size_t i = 0; i < 8; ++i)
    {
      const Eigen::Vector3d expected = (points[i] - Eigen::Vector3d::Constant(0.5)).normalized();
      EXPECT_LT((n[i] - expected).norm(), 1e-14) << "corner " << i << (flip ? " (flipped diagonals)" : "");
    }
  }
}

TEST(Vertex_normals, a_regular_cylinder_has_radial_normals_inside)
{
  const std::size_t sectors = 7, rings = 5;
  std::vector<Eigen::Vector3d> points;
  for(std::size_t j = 0; j < rings; ++j)
    for(std::size_t i = 0; i < sectors; ++i)
    {
      const double a = 2 * M_PI * double(i) / double(sectors);
      points.emplace_back(std::cos(a), std::sin(a), 0.4 * double(j));
    }
  std::vector<Face> faces;
  auto id = [&](std::size_t i, std::size_t j) { return j * sectors + i % sectors; };
  for(std::size_t j = 0; j + 1 < rings; ++j)
    for(std::size_t i = 0; i < sectors; ++i)
    {
      faces.push_back({{id(i, j), id(i + 1, j), id(i + 1, j + 1)}});
      faces.push_back({{id(i, j), id(i + 1, j + 1), id(i, j + 1)}});
    }
  const std::vector<Eigen::Vector3d> n = TSFI::angle_weighted_vertex_normals(points, faces);
  for(std::size_t j = 1; j + 1 < rings; ++j)
    for(std::size_t i = 0; i < sectors; ++i)
    {
      const Eigen::Vector3d& p = points[id(i, j)];
      EXPECT_LT((n[id(i, j)] - Eigen::Vector3d(p[0], p[1], 0)).norm(), 1e-12) << "vertex " << i << ", ring " << j;
    }
}

TEST(Vertex_normals, a_vertex_without_area_has_no_normal)
{
  const std::vector<Eigen::Vector3d> points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {5, 5, 5}};
  const std::vector<Eigen::Vector3d> n = TSFI::angle_weighted_vertex_normals(points, {{{0, 1, 2}}});
  for(const Eigen::Vector3d& v : n)
    EXPECT_EQ(v.norm(), 0.);
  Eigen::Vector3d out(7, 7, 7);
  EXPECT_FALSE(TSFI::interpolated_normal(n[0], n[1], n[2], 1. / 3, 1. / 3, 1. / 3, out));
  EXPECT_EQ(out, Eigen::Vector3d(7, 7, 7));
}

TEST(Vertex_normals, interpolation_and_barycentric_coordinates_reproduce_their_inputs)
{
  const Eigen::Vector3d a(0, 0, 0), b(2, 0, 0), c(0, 1, 1);
  const Eigen::Vector3d na = Eigen::Vector3d(0, 0, 1), nb = Eigen::Vector3d(1, 0, 1).normalized(), nc(0, -1, 0);
  Eigen::Vector3d n;
  ASSERT_TRUE(TSFI::interpolated_normal(na, nb, nc, 0, 1, 0, n));
  EXPECT_LT((n - nb).norm(), 1e-15);
  ASSERT_TRUE(TSFI::interpolated_normal(na, nb, nc, 0.5, 0.5, 0, n));
  EXPECT_LT((n - (na + nb).normalized()).norm(), 1e-15);

  const std::array<double, 3> inside = TSFI::barycentric_coordinates(0.2 * a + 0.3 * b + 0.5 * c, a, b, c);
  EXPECT_NEAR(inside[0], 0.2, 1e-14);
  EXPECT_NEAR(inside[1], 0.3, 1e-14);
  EXPECT_NEAR(inside[2], 0.5, 1e-14);
  // Off the plane: the coordinates of the projection.
  const Eigen::Vector3d normal = (b - a).cross(c - a).normalized();
  const std::array<double, 3> above = TSFI::barycentric_coordinates(0.2 * a + 0.3 * b + 0.5 * c + 3 * normal, a, b, c);
  EXPECT_NEAR(above[1], 0.3, 1e-14);
  EXPECT_NEAR(above[2], 0.5, 1e-14);
  // Outside the triangle: clamped onto it, the coordinates still sum to 1.
  const std::array<double, 3> outside = TSFI::barycentric_coordinates(Eigen::Vector3d(5, -1, 0), a, b, c);
  EXPECT_GE(outside[0], 0.);
  EXPECT_GE(outside[1], 0.);
  EXPECT_GE(outside[2], 0.);
  EXPECT_NEAR(outside[0] + outside[1] + outside[2], 1., 1e-15);
}
