// The annulus-to-cylinder map: flux 2 pi / ln(r2/r1) for a planar annulus and 2 pi rho / H for a
// circular cylinder, the reciprocal check shrinking under refinement, the chart on the cut annulus.
#include <CGAL/T_spline_fitting/cylinder_map.h>

#include "analytic_meshes.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace TSF = CGAL::T_spline_fitting;
using tsf_test::Mesh;

namespace {

void expect_consistent_chart(const TSF::Cylinder_map<Mesh>& r)
{
  ASSERT_TRUE(r.status.is_ok()) << r.status.message;
  EXPECT_EQ(r.chart.flipped_faces, 0u);
  for(const auto& t : r.chart.cut_translations)
    EXPECT_NEAR(std::abs(t.real()), r.circumference, 1e-9 * r.circumference);
  double area = 0;
  for(std::size_t f = 0; f < r.chart.z.size(); ++f) area += r.chart.area(f);
  // the cylinder [0, P) x [0, 1] has area P
  EXPECT_NEAR(area, r.circumference, 1e-9 * r.circumference);
  for(double y : r.height_function)
  {
    EXPECT_GE(y, -1e-12);
    EXPECT_LE(y, 1 + 1e-12);
  }
}

} // namespace

TEST(CylinderMap, PlanarAnnulus)
{
  const double r1 = 1, r2 = 3, expected = 2 * M_PI / std::log(r2 / r1);
  double previous_error = 1e300, previous_reciprocal = 1e300;
  for(int n : {16, 32, 64})
  {
    const auto r = TSF::cylinder_map(tsf_test::make_annulus(r1, r2, 2 * n, n / 2));
    expect_consistent_chart(r);
    const double error = std::abs(r.circumference - expected);
    EXPECT_LT(error, previous_error);
    EXPECT_LT(r.reciprocal_error, previous_reciprocal);
    previous_error = error;
    previous_reciprocal = r.reciprocal_error;
    if(n == 64)
    {
      EXPECT_LT(error, 0.01 * expected) << r.circumference << " vs " << expected;
    }
    EXPECT_NEAR(r.modulus(), 1 / r.circumference, 1e-15);
  }
}

TEST(CylinderMap, CircularCylinder)
{
  const double rho = 1, H = 2, expected = 2 * M_PI * rho / H;
  const auto r = TSF::cylinder_map(tsf_test::make_cylinder(rho, H, 64, 20));
  expect_consistent_chart(r);
  EXPECT_NEAR(r.circumference, expected, 0.01 * expected);
  EXPECT_LT(r.reciprocal_error, 0.01);
  // the height function of a straight cylinder is z / H
  const Mesh m = tsf_test::make_cylinder(rho, H, 64, 20);
  const bool bottom_at_zero = m.point(r.bottom).z() < 0.5 * H;
  for(auto v : m.vertices())
    EXPECT_NEAR(r.height_function[std::size_t(v)], bottom_at_zero ? m.point(v).z() / H : 1 - m.point(v).z() / H, 1e-9);
}

TEST(CylinderMap, RefusesOtherTopologies)
{
  EXPECT_EQ(TSF::cylinder_map(tsf_test::make_rectangle(1, 1, 4, 4)).status.code, TSF::Conformal_status::WRONG_TOPOLOGY);
  EXPECT_EQ(TSF::cylinder_map(tsf_test::make_torus(2, 1, 12, 6)).status.code, TSF::Conformal_status::WRONG_TOPOLOGY);
}
