// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Easing the chart at the zeros of the form: the radial profile (C2 onto the identity, ~ s^k at
// the zero), and the move on the disk around an EP of valence 8: radial, inside the disk only,
// sides kept, and the same on both sides of every gluing; the same move at sharp boundary
// vertices (corners and ears), whose angles on the surface are measured from their faces.

#include <CGAL/T_spline_fitting/internal/ease_chart_at_zeros.h>
#include <CGAL/T_spline_fitting/standard_complexes.h>

#include "analytic_meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace TSF = CGAL::T_spline_fitting;
using TSF::internal::Zero_easing_profile;

TEST(EaseChartAtZeros, ProfileJoinsTheIdentitySmoothlyAndGrowsLikeAPowerAtTheZero)
{
  for(double k : {1.25, 1.5, 2.0, 3.0, 5.0})
  {
    const Zero_easing_profile p(k);
    const double h = 1e-5;
    EXPECT_NEAR(p.phi(1), 1, 1e-12) << k;
    EXPECT_NEAR((p.phi(1) - p.phi(1 - h)) / h, 1, 1e-3) << k;
    EXPECT_NEAR((p.phi(1) - 2 * p.phi(1 - h) + p.phi(1 - 2 * h)) / (h * h), 0, 1e-2) << k;
    double last = 0;
    for(int i = 1; i <= 1000; ++i)
    {
      const double s = i / 1000.0, f = p.phi(s);
      ASSERT_GT(f, last) << "phi increases, k = " << k << ", s = " << s;
      last = f;
      EXPECT_NEAR(p.inverse(f), s, 1e-12) << k;
    }
    // phi(s) / s^k tends to a constant: the ratio at s and s / 2 agree to first order.
    const double s = 1e-3;
    EXPECT_NEAR(p.phi(s) / std::pow(s, k), p.phi(s / 2) / std::pow(s / 2, k), 1e-2 * p.phi(s) / std::pow(s, k)) << k;
  }
  // The radial move for a simple zero (k = 2): phi(s) = 3 s^2 - 3 s^3 + s^4.
  const Zero_easing_profile p(2);
  EXPECT_NEAR(p.phi(0.5), 3 * 0.25 - 3 * 0.125 + 0.0625, 1e-14);
}

TEST(EaseChartAtZeros, MovesPointsRadiallyInsideTheDiskOfAValenceEightPoint)
{
  TSF::Rectangle_complex c(1.0 / 1024);
  ASSERT_TRUE(TSF::make_cone_complex(8, 2048, true, c).ok);
  const std::vector<TSF::internal::Eased_zero> zeros = TSF::internal::zeros_to_ease(c);
  ASSERT_EQ(zeros.size(), 1u);
  EXPECT_EQ(zeros[0].valence, 8);
  // Squares of side 2 around the zero: the disk stops short of the far sides and corners.
  EXPECT_NEAR(zeros[0].radius, 0.9 * 2, 1e-12);
  const double rho = zeros[0].radius;

  // The zero sits at the lower-left, lower-right, upper-right, upper-left corner of rectangles
  // 0, 1, 2, 3 (and again 4 to 7).
  const double corner[4][2] = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(0, 2);
  std::vector<TSF::Chart_point> chart;
  for(int i = 0; i < 2000; ++i)
    chart.push_back(TSF::Chart_point{std::size_t(rng() % 8), uniform(rng), uniform(rng)});
  // Points on the sides through the zero, with their partners across the gluing: side LEFT of
  // rectangle 0 (x = 0) is glued to side RIGHT of rectangle 1 (x = 2) at the same y.
  for(int i = 0; i < 50; ++i)
  {
    const double y = uniform(rng);
    chart.push_back(TSF::Chart_point{0, 0, y});
    chart.push_back(TSF::Chart_point{1, 2, y});
  }
  std::size_t eased_zeros = 0;
  const std::vector<TSF::Chart_point> eased = TSF::internal::ease_chart_at_zeros(c, chart, &eased_zeros);
  EXPECT_EQ(eased_zeros, 1u);
  ASSERT_EQ(eased.size(), chart.size());
  const Zero_easing_profile profile(2);
  for(std::size_t i = 0; i < chart.size(); ++i)
  {
    const double* z = corner[chart[i].patch % 4];
    const double dx = chart[i].u - z[0], dy = chart[i].v - z[1], r = std::hypot(dx, dy);
    const double ex = eased[i].u - z[0], ey = eased[i].v - z[1], er = std::hypot(ex, ey);
    ASSERT_EQ(eased[i].patch, chart[i].patch);
    if(r >= rho)
    {
      EXPECT_EQ(eased[i].u, chart[i].u);
      EXPECT_EQ(eased[i].v, chart[i].v);
      continue;
    }
    // Radial: same direction, |w| = rho phi(|t| / rho), farther from the zero.
    EXPECT_NEAR(dx * ey - dy * ex, 0, 1e-12);
    EXPECT_GT(dx * ex + dy * ey, 0);
    EXPECT_NEAR(rho * profile.phi(er / rho), r, 1e-10);
    EXPECT_GE(er, r);
    // The sides through the zero are kept.
    if(chart[i].u == z[0])
    {
      EXPECT_EQ(eased[i].u, z[0]);
    }
    EXPECT_GE(eased[i].u, 0);
    EXPECT_LE(eased[i].u, 2);
    EXPECT_GE(eased[i].v, 0);
    EXPECT_LE(eased[i].v, 2);
  }
  // Both sides of the gluing agree.
  for(std::size_t i = 2000; i < chart.size(); i += 2)
  {
    EXPECT_EQ(eased[i].u, 0);
    EXPECT_EQ(eased[i + 1].u, 2);
    EXPECT_NEAR(eased[i].v, eased[i + 1].v, 1e-15);
  }
}

TEST(EaseChartAtZeros, LeavesChartsWithoutZerosAlone)
{
  TSF::Rectangle_complex torus(1.0 / 1024);
  ASSERT_TRUE(TSF::make_twisted_torus_complex(4096, 2048, 323, torus).ok);
  TSF::Rectangle_complex cone5(1.0 / 1024);
  ASSERT_TRUE(TSF::make_cone_complex(5, 2048, false, cone5).ok);
  // Every interior EP of valence > 4 is eased (valence 5: a cone point of angle 5 pi / 2);
  // regular points and boundary points are not.
  EXPECT_TRUE(TSF::internal::zeros_to_ease(torus).empty());
  EXPECT_EQ(TSF::internal::zeros_to_ease(cone5).size(), 1u);
  const std::vector<TSF::Chart_point> chart{{0, 0.5, 0.25}, {0, 3.0, 1.5}};
  const std::vector<TSF::Chart_point> eased = TSF::internal::ease_chart_at_zeros(torus, chart);
  for(std::size_t i = 0; i < chart.size(); ++i)
  {
    EXPECT_EQ(eased[i].u, chart[i].u);
    EXPECT_EQ(eased[i].v, chart[i].v);
  }
}

TEST(EaseChartAtBoundary, AnglesOfBoundaryVerticesAreTheirFacesAnglesOnTheSurface)
{
  // A 4 x 4 grid of the unit square: corners span a right angle, sides a straight one.
  const tsf_test::Mesh m = tsf_test::make_rectangle(1, 1, 4, 4);
  const std::vector<double> angle =
      TSF::internal::boundary_vertex_angles(m, get(CGAL::vertex_point, m), get(CGAL::vertex_index, m));
  ASSERT_EQ(angle.size(), num_vertices(m));
  for(auto v : vertices(m))
  {
    const auto& p = m.point(v);
    const bool on_x = p.x() == 0 || p.x() == 1, on_y = p.y() == 0 || p.y() == 1;
    const double expected = on_x && on_y ? 0.5 * M_PI : on_x || on_y ? M_PI : 0;
    EXPECT_NEAR(angle[std::size_t(v)], expected, 1e-12) << p;
  }
}

TEST(EaseChartAtBoundary, SharpCornersAndEarsAreEasedInsideTheirRectangleAndBluntOnesAreNot)
{
  TSF::Rectangle_complex c(1.0 / 1024);
  ASSERT_TRUE(TSF::make_rectangle_complex(4096, 2048, c).ok); // 4 x 2
  // Vertex 0: the corner (4, 2), 30 degrees on the surface (w = z^3). Vertex 1: an ear of 45
  // degrees on the bottom side at x = 1 (w = z^4). Vertex 2: a blunt kink of 135 degrees on the
  // top side (power 4/3, left alone). Then points around them, and one interior point far away.
  std::vector<TSF::Chart_point> chart{{0, 4, 2}, {0, 1, 0}, {0, 2, 2}};
  std::vector<double> angle{M_PI / 6, M_PI / 4, 0.75 * M_PI};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uniform(0, 1);
  for(int i = 0; i < 400; ++i)
  {
    chart.push_back(TSF::Chart_point{0, 4 * uniform(rng), 2 * uniform(rng)});
    chart.push_back(TSF::Chart_point{0, 4 * uniform(rng), 0}); // on the bottom side
    angle.push_back(0);
    angle.push_back(0);
  }
  const std::vector<TSF::internal::Easing_disk> disks = TSF::internal::boundary_vertices_to_ease(c, chart, angle, {});
  ASSERT_EQ(disks.size(), 2u);
  EXPECT_NEAR(disks[0].power, 3, 1e-12);
  EXPECT_NEAR(disks[1].power, 4, 1e-12);
  // The corner's quarter disk stops short of the far sides (0.9 x 2), and the two disks share the
  // room between their centres (0.45 x sqrt(13)); the ear's half disk stops short of the left side
  // (0.9 x 1).
  EXPECT_NEAR(disks[0].radius, 0.45 * std::sqrt(13.0), 1e-12);
  EXPECT_NEAR(disks[1].radius, 0.9 * 1, 1e-12);

  std::size_t zeros = 9, sharp = 0;
  const std::vector<TSF::Chart_point> eased = TSF::internal::ease_chart_at_zeros(c, chart, &zeros, angle, &sharp);
  EXPECT_EQ(zeros, 0u);
  EXPECT_EQ(sharp, 2u);
  for(std::size_t i = 0; i < chart.size(); ++i)
  {
    const TSF::Chart_point &p = chart[i], &q = eased[i];
    EXPECT_GE(q.u, 0);
    EXPECT_LE(q.u, 4);
    EXPECT_GE(q.v, 0);
    EXPECT_LE(q.v, 2);
    if(p.v == 0)
    {
      EXPECT_EQ(q.v, 0) << "points on the side stay on it";
    }
    bool inside = false;
    for(std::size_t k = 0; k < disks.size(); ++k)
    {
      const TSF::internal::Easing_disk& d = disks[k];
      const double r = std::hypot(p.u - d.x, p.v - d.y);
      if(r >= d.radius || r == 0)
        continue;
      inside = true;
      const double er = std::hypot(q.u - d.x, q.v - d.y);
      EXPECT_NEAR((p.u - d.x) * (q.v - d.y) - (p.v - d.y) * (q.u - d.x), 0, 1e-12) << "radial";
      EXPECT_NEAR(d.radius * TSF::internal::Zero_easing_profile(d.power).phi(er / d.radius), r, 1e-10);
      EXPECT_GE(er, r);
    }
    if(!inside)
    {
      EXPECT_EQ(q.u, p.u);
      EXPECT_EQ(q.v, p.v);
    }
  }
  // Without the angles nothing on the boundary moves.
  const std::vector<TSF::Chart_point> plain = TSF::internal::ease_chart_at_zeros(c, chart);
  for(std::size_t i = 0; i < chart.size(); ++i)
    EXPECT_EQ(plain[i].u, chart[i].u);
}
