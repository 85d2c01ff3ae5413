// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Local refinement: 4-splits with the closure that keeps the T-mesh analysis-suitable, Rule 2
// and the spline space nested, then knot insertion by dual functionals. Over 300 random
// refinements (50 on each of the six test complexes, among them the clamped rectangle, the
// twisted torus and the disk around an EP of valence 8) the surface does not change (to
// round-off) and the mesh stays analysis-suitable; global uniform refinement likewise. The
// refined surface is always evaluated from its new control points alone (every Bezier element
// extracted again, and by the blending functions), never from Bezier points kept from before.

#include <CGAL/T_spline_fitting/internal/predicted_T_mesh.h>

#include "t_spline_test_support.h"

#include <iostream>

using namespace tsf_test;

namespace {

// The refined surface with every Bezier element extracted again from its control points:
// refine() keeps the Bezier points of elements that did not change, which must not hide a wrong
// control point.
Surface reextracted(const Surface& s)
{
  Surface fresh = s;
  fresh.set_control_points(s.control_point_coordinates());
  return fresh;
}

// The largest change of point and first derivatives at random parameters and at the element
// centres of the old surface, relative to the size of the control net: the new surface is
// evaluated from its control points (extraction again, and by the blending functions).
double largest_change(const Surface& before, const Surface& refined, std::mt19937& rng)
{
  const Surface after = reextracted(refined);
  const double scale = control_scale(before);
  double worst = 0;
  auto compare = [&](std::size_t r, double u, double v, bool direct) {
    const Surface::Derivatives a = before.derivatives(r, u, v);
    const Surface::Derivatives b = direct ? after.derivatives_by_blending_functions(r, u, v) : after.derivatives(r, u, v);
    worst = std::max(worst, distance(a.point, b.point) / scale);
    worst = std::max(worst, length(a.du - b.du) / (scale + length(a.du)));
    worst = std::max(worst, length(a.dv - b.dv) / (scale + length(a.dv)));
  };
  for(int i = 0; i < 100; ++i)
  {
    const Sample p = random_sample(before, rng);
    compare(p.patch, p.u, p.v, i % 4 == 0);
  }
  for(std::size_t e = 0; e < before.number_of_bezier_elements(); e += 5)
  {
    const Surface::Bezier_element b = before.bezier_element(e);
    compare(b.patch, 0.5 * (b.u0 + b.u1), 0.5 * (b.v0 + b.v1), false);
  }
  return worst;
}

} // namespace

TEST(Refinement, RandomRefinementsAreNestedAndAnalysisSuitable)
{
  std::mt19937 rng(41);
  int total = 0;
  double worst_overall = 0, drift_overall = 0;
  for(const Named_surface& start : test_surfaces(0))
  {
    double worst = 0, drift = 0;
    int non_as = 0, bad_rules = 0, bad_spans = 0, bad_status = 0;
    // 5 runs of 10 refinements from the coarse mesh: 50 per complex, meshes kept small.
    for(int run = 0; run < 5; ++run)
    {
      Surface s = start.surface;
      random_control_points(s, rng);
      const Surface first = s;
      for(int step = 0; step < 10; ++step)
      {
        const Surface before = s;
        std::vector<std::size_t> cells;
        for(int k = 0, n = 1 + int(rng() % 2); k < n; ++k)
          cells.push_back(s.mesh().cells()[rng() % s.mesh().number_of_cells()]);
        const TSF::T_mesh::Refinement_report r = s.refine(cells);
        ASSERT_TRUE(r.ok) << start.name << ": " << r.message;
        ASSERT_GT(s.mesh().number_of_cells(), before.mesh().number_of_cells()) << start.name;
        ++total;
        worst = std::max(worst, largest_change(before, s, rng));
        std::string why;
        non_as += s.mesh().is_analysis_suitable(&why) ? 0 : 1;
        EXPECT_TRUE(why.empty()) << start.name << ": " << why;
        bad_rules += s.mesh().check_rules().ok ? 0 : 1;
        bad_spans += s.mesh().check_element_spans().ok ? 0 : 1;
        bad_status += s.mesh().status().ok ? 0 : 1;
      }
      // Ten refinements in a row: still the first surface.
      drift = std::max(drift, largest_change(first, s, rng));
    }
    EXPECT_LE(worst, 1e-12) << start.name;
    EXPECT_LE(drift, 1e-12) << start.name;
    EXPECT_EQ(non_as, 0) << start.name;
    EXPECT_EQ(bad_rules, 0) << start.name;
    EXPECT_EQ(bad_spans, 0) << start.name;
    EXPECT_EQ(bad_status, 0) << start.name;
    worst_overall = std::max(worst_overall, worst);
    drift_overall = std::max(drift_overall, drift);
  }
  EXPECT_GE(total, 200);
  std::cout << "[ nested   ] " << total << " random refinements: largest change per refinement " << worst_overall
            << ", after 10 refinements " << drift_overall << " (relative)\n";
}

TEST(Refinement, UniformRefinementIsNested)
{
  std::mt19937 rng(43);
  for(const Named_surface& n : test_surfaces(3))
  {
    if(n.name == "twisted torus")
    {
      // Refining every cell of a torus whose twist (323 ticks) is incommensurate with the knot
      // lines: the nesting closure would run around the seam forever. It is refused, unchanged.
      Surface t = uniform_surface(twisted_torus_complex(), 512);
      random_control_points(t, rng);
      const Surface before = t;
      const TSF::T_mesh::Refinement_report r = t.refine_uniformly();
      EXPECT_FALSE(r.ok);
      EXPECT_NE(r.message.find("does not stay local"), std::string::npos) << r.message;
      EXPECT_EQ(t.mesh().number_of_cells(), before.mesh().number_of_cells());
      EXPECT_LT(largest_change(before, t, rng), 1e-15);
      continue;
    }
    Surface s = n.surface;
    const std::size_t cells = s.mesh().number_of_cells();
    const TSF::T_mesh::Refinement_report r = s.refine_uniformly();
    ASSERT_TRUE(r.ok) << n.name << ": " << r.message;
    EXPECT_EQ(r.requested, cells);
    EXPECT_GE(s.mesh().number_of_cells(), 4 * cells) << n.name;
    EXPECT_LT(largest_change(n.surface, s, rng), 1e-12) << n.name;
    EXPECT_TRUE(s.mesh().is_analysis_suitable()) << n.name;
  }
}

TEST(Refinement, KeepsTheSecondDerivativesToo)
{
  std::mt19937 rng(47);
  Surface s = uniform_surface(twisted_torus_complex(), 512);
  random_control_points(s, rng);
  const Surface before = s;
  refine_some(s, rng, 10);
  s = reextracted(s);
  double worst = 0;
  const double scale = control_scale(before);
  for(int i = 0; i < 2000; ++i)
  {
    const Sample p = random_sample(s, rng);
    const Surface::Derivatives a = before.derivatives(p.patch, p.u, p.v), b = s.derivatives(p.patch, p.u, p.v);
    worst = std::max(worst, length(a.duu - b.duu) / (scale + length(a.duu)));
    worst = std::max(worst, length(a.duv - b.duv) / (scale + length(a.duv)));
    worst = std::max(worst, length(a.dvv - b.dvv) / (scale + length(a.dvv)));
  }
  EXPECT_LT(worst, 1e-11);
}

TEST(Refinement, ReportsCellsTooSmallToSplit)
{
  TSF::Rectangle_complex c(test_unit);
  ASSERT_TRUE(TSF::make_rectangle_complex(4, 4, c).ok);
  TSF::T_mesh m;
  ASSERT_TRUE(m.initialize_uniform(c, 1).ok);
  const TSF::T_mesh::Refinement_report r = m.refine({m.cells()[0], m.cells()[1]});
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.requested, 0u);
  EXPECT_EQ(r.refused, 2u);
  EXPECT_EQ(m.number_of_cells(), 16u);
}

TEST(Refinement, ClosureStaysLocal)
{
  // One 4-split in a large grid changes only a neighbourhood of the cell.
  TSF::T_mesh m;
  ASSERT_TRUE(m.initialize_uniform(rectangle_complex(), 128).ok);
  const std::size_t before = m.number_of_cells();
  const TSF::T_mesh::Refinement_report r = m.refine({m.locate_cell(0, std::array<Length, 2>{2000, 1500}, TSF::Direction{1, 1})});
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_LT(r.closure_splits, 20u);
  EXPECT_LT(m.number_of_cells(), before + 40);
}

// The predicted first T-mesh (internal/predicted_T_mesh.h) refines the whole complex where every
// target is small, four times the cells a round; it gives up as soon as it passes the
// control-point cap instead of building a T-mesh the fit may not use (a spiked grid of 441
// vertices ran out of memory there).
TEST(Refinement, ThePredictedTMeshStopsAtTheControlPointCap)
{
  TSF::T_mesh coarse;
  ASSERT_TRUE(coarse.initialize_uniform(rectangle_complex(), 512).ok); // 8 x 6 cells
  // 32 ticks: 128 x 96 cells, below the finest base grid that is tried (64 ticks)
  const std::vector<double> targets(coarse.number_of_elements(), 32);
  TSF::T_mesh predicted;
  ASSERT_TRUE(TSF::internal::predicted_T_mesh(coarse, targets, predicted, {}, 100000).ok);
  const std::size_t needed = predicted.number_of_control_points();
  EXPECT_GT(needed, 10000u);
  TSF::T_mesh capped;
  const TSF::Check_result c = TSF::internal::predicted_T_mesh(coarse, targets, capped, {}, 1000);
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.message.find("more than 1000 control points"), std::string::npos) << c.message;
  EXPECT_LT(capped.number_of_control_points(), needed);
}

