// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The T-mesh: blending functions by ray casting against independent tensor-product B-splines,
// partition of unity on every test complex, control points shared in EP rings, Rule 1 and
// Rule 2, the analysis-suitability checker (crossing extensions; a pinwheel partition, whose
// functions miss a partition of unity; a linearly dependent AS mesh on a thin torus), rebuilding
// from cells, the locality of the knot-vector cache, and refused inputs.

#include "t_spline_test_support.h"

#include <Eigen/Dense>

#include <iostream>
#include <map>
#include <set>

using namespace tsf_test;
typedef TSF::T_mesh Mesh;

namespace {

// The index of the open-knot-vector B-spline that a piece is, along one axis of a clamped
// tensor grid with lines `lines` (0 = lines.front(), W = lines.back()).
std::size_t open_index(const Mesh::Piece& p, int axis, const std::vector<Length>& lines)
{
  const Length x = p.anchor[std::size_t(axis)];
  const std::size_t n = lines.size() - 1;
  if(x == lines.front())
    return p.variant[std::size_t(axis)] == Mesh::REAL ? 0 : 1;
  if(x == lines.back())
    return p.variant[std::size_t(axis)] == Mesh::REAL ? n + 2 : n + 1;
  return std::size_t(std::lower_bound(lines.begin(), lines.end(), x) - lines.begin()) + 1;
}

std::vector<double> open_knot_vector(const std::vector<Length>& lines)
{
  std::vector<double> t;
  for(int i = 0; i < 3; ++i)
    t.push_back(double(lines.front()) * test_unit);
  for(Length l : lines)
    t.push_back(double(l) * test_unit);
  for(int i = 0; i < 3; ++i)
    t.push_back(double(lines.back()) * test_unit);
  return t;
}

// The knot vector along `axis` of the anchor p, by casting rays over the cell boxes of a clamped
// rectangle [0, length] (a knot wherever a cell side across the ray touches it).
std::array<Length, 5> naive_knot_vector(const std::vector<std::pair<std::size_t, Mesh::Box>>& cells,
                                        const std::array<Length, 2>& p, int axis, Length length)
{
  auto is_knot = [&](Length at) {
    for(const auto& c : cells)
      if((c.second.lo(axis) == at || c.second.hi(axis) == at) && c.second.lo(1 - axis) <= p[std::size_t(1 - axis)] &&
         p[std::size_t(1 - axis)] <= c.second.hi(1 - axis))
        return true;
    return false;
  };
  std::array<Length, 5> k;
  k[2] = p[std::size_t(axis)];
  for(int i = 3; i < 5; ++i)
  {
    Length x = k[std::size_t(i - 1)];
    while(x < length && (x == k[std::size_t(i - 1)] || !is_knot(x)))
      ++x;
    k[std::size_t(i)] = x;
  }
  for(int i = 1; i >= 0; --i)
  {
    Length x = k[std::size_t(i + 1)];
    while(x > 0 && (x == k[std::size_t(i + 1)] || !is_knot(x)))
      --x;
    k[std::size_t(i)] = x;
  }
  return k;
}

// lambda_min / lambda_max of the mass matrix (Gram matrix of the blending functions with 4 x 4
// points per element): zero when the functions are linearly dependent.
double mass_matrix_ratio(const Surface& s)
{
  const Mesh& m = s.mesh();
  const Eigen::Index n = Eigen::Index(s.number_of_control_points());
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(n, n);
  std::vector<Surface::Basis_value> b;
  for(const Mesh::Element& e : m.elements())
    for(int i = 0; i < 4; ++i)
      for(int j = 0; j < 4; ++j)
      {
        const double u = (double(e.box.x0) + double(e.box.x1 - e.box.x0) * (i + 0.5) / 4) * s.unit();
        const double v = (double(e.box.y0) + double(e.box.y1 - e.box.y0) * (j + 0.5) / 4) * s.unit();
        const double w = double(e.box.x1 - e.box.x0) * double(e.box.y1 - e.box.y0);
        s.basis(e.rectangle, u, v, b);
        for(const Surface::Basis_value& x : b)
          for(const Surface::Basis_value& y : b)
            g(Eigen::Index(x.control_point), Eigen::Index(y.control_point)) += w * x.value * y.value;
      }
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(g, Eigen::EigenvaluesOnly).eigenvalues();
  return ev(0) / ev(n - 1);
}

} // namespace

TEST(TMesh, TensorGridIsTheTensorProductOfOpenKnotVectors)
{
  // Non-uniform knot lines, no T-junction: the pieces are exactly the tensor-product B-splines.
  const TSF::Rectangle_complex c = rectangle_complex();
  const std::vector<Length> xs{0, 300, 1024, 1100, 2500, 4096}, ys{0, 1000, 1536, 2900, 3072};
  Mesh m;
  ASSERT_TRUE(m.initialize(c, {std::vector<Length>(xs.begin() + 1, xs.end() - 1)},
                           {std::vector<Length>(ys.begin() + 1, ys.end() - 1)})
                .ok);
  ASSERT_EQ(m.number_of_control_points(), (xs.size() + 2) * (ys.size() + 2));
  EXPECT_TRUE(m.t_junctions().empty());
  const Surface s(m);
  const std::vector<double> tx = open_knot_vector(xs), ty = open_knot_vector(ys);
  std::mt19937 rng(3);
  std::vector<Surface::Basis_value> b;
  double worst = 0;
  for(int i = 0; i < 10000; ++i)
  {
    const Sample p = random_sample(s, rng);
    const std::vector<double> nx = de_boor_basis(tx, p.u), ny = de_boor_basis(ty, p.v);
    std::vector<double> mine(s.number_of_control_points(), 0.0);
    s.basis(p.patch, p.u, p.v, b);
    for(const Surface::Basis_value& x : b)
      mine[x.control_point] += x.value;
    for(std::size_t cp = 0; cp < mine.size(); ++cp)
    {
      const Mesh::Piece& piece = m.pieces()[m.control_points()[cp].pieces[0]];
      const double reference = nx[open_index(piece, 0, xs)] * ny[open_index(piece, 1, ys)];
      worst = std::max(worst, std::abs(mine[cp] - reference));
    }
  }
  EXPECT_LT(worst, 1e-14);
}

TEST(TMesh, PeriodicGridIsTheTensorProductOfPeriodicBSplines)
{
  TSF::Rectangle_complex c(test_unit);
  ASSERT_TRUE(TSF::make_twisted_torus_complex(4096, 2048, 0, c).ok);
  Mesh m;
  ASSERT_TRUE(m.initialize_uniform(c, 512).ok);
  ASSERT_EQ(m.number_of_control_points(), 8u * 4u);
  const Surface s(m);
  // Periodic B-splines: de Boor on a long uniform knot vector, folded modulo the period.
  auto periodic = [](double x, int n, double h) {
    std::vector<double> t;
    for(int i = -4; i <= n + 4; ++i)
      t.push_back(i * h);
    const std::vector<double> all = de_boor_basis(t, x);
    std::vector<double> folded(std::size_t(n), 0.0);
    for(std::size_t i = 0; i < all.size(); ++i)
      folded[std::size_t(((int(i) - 4 + 2) % n + n) % n)] += all[i]; // B-spline i is centred at knot i + 2
    return folded;
  };
  std::mt19937 rng(5);
  std::vector<Surface::Basis_value> b;
  double worst = 0;
  for(int i = 0; i < 10000; ++i)
  {
    const Sample p = random_sample(s, rng);
    const std::vector<double> nx = periodic(p.u, 8, 0.5), ny = periodic(p.v, 4, 0.5);
    s.basis(p.patch, p.u, p.v, b);
    std::vector<double> mine(s.number_of_control_points(), 0.0);
    for(const Surface::Basis_value& x : b)
      mine[x.control_point] += x.value;
    for(std::size_t cp = 0; cp < mine.size(); ++cp)
    {
      const Mesh::Piece& piece = m.pieces()[m.control_points()[cp].pieces[0]];
      const double reference = nx[std::size_t(piece.anchor[0] / 512)] * ny[std::size_t(piece.anchor[1] / 512)];
      worst = std::max(worst, std::abs(mine[cp] - reference));
    }
  }
  EXPECT_LT(worst, 1e-14);
}

TEST(TMesh, PartitionOfUnityOnEveryComplex)
{
  std::mt19937 rng(7);
  double overall = 0;
  for(const Named_surface& n : test_surfaces(4))
  {
    const TSF::T_mesh& m = n.surface.mesh();
    EXPECT_TRUE(m.status().ok) << n.name << ": " << m.status().message;
    if(n.name == "clamped rectangle")
    {
      EXPECT_GE(m.t_junctions().size(), 3u) << "the clamped rectangle must have T-junctions";
    }
    if(n.name == "EP of valence 8")
    {
      ASSERT_EQ(n.surface.complex().extraordinary_points().size(), 1u);
      EXPECT_EQ(n.surface.complex().layout_vertices()[n.surface.complex().extraordinary_points()[0]].valence, 8);
      EXPECT_GE(n.surface.complex().number_of_rectangles(), 4u);
    }
    double derivative = 0;
    const double e = partition_of_unity_error(n.surface, 10000, rng, &derivative);
    EXPECT_LT(e, 1e-14) << n.name;
    EXPECT_LT(derivative, 1e-12) << n.name << ": the derivatives of the sum must vanish";
    overall = std::max(overall, e);
    std::cout << "[ unity    ] " << n.name << ": " << m.t_junctions().size() << " T-junctions, "
              << n.surface.number_of_control_points() << " control points, max |sum - 1| = " << e
              << " at 10^4 random points, max |d sum| h = " << derivative << "\n";
  }
  std::cout << "[ unity    ] largest partition-of-unity error " << overall << "\n";
}

TEST(TMesh, TwistedTorusHasTJunctionsOnItsSeam)
{
  const Surface torus = uniform_surface(twisted_torus_complex(), 512);
  const Mesh& m = torus.mesh();
  // The top lines arrive shifted by 323 ticks: every line end on the seam is a T-junction.
  EXPECT_EQ(m.t_junctions().size(), 16u);
  for(const Mesh::T_junction& t : m.t_junctions())
    EXPECT_EQ(t.missing[0], 0);
  EXPECT_TRUE(m.is_analysis_suitable());
  EXPECT_TRUE(m.check_element_spans().ok);
  EXPECT_EQ(m.number_of_control_points(), 8u * 4u + 8u) << "the seam vertices of both sides";
}

TEST(TMesh, ExtraordinaryPointIsOneControlPointOfAllItsSectors)
{
  const Surface disk = uniform_surface(cone8_complex(), 512);
  const Mesh& m = disk.mesh();
  // 8 clamped 4 x 4 patches: 7 x 7 pieces each; the 8 spokes share 7 control points each, and
  // the 8 corner pieces at the EP are one control point.
  EXPECT_EQ(m.number_of_control_points(), 8u * 49u - 8u * 7u + 1u);
  std::size_t at_ep = 0;
  for(const Mesh::Control_point& cp : m.control_points())
  {
    std::set<std::size_t> rectangles;
    for(std::size_t p : cp.pieces)
      rectangles.insert(m.pieces()[p].rectangle);
    if(cp.pieces.size() == 8)
    {
      ++at_ep;
      EXPECT_EQ(rectangles.size(), 8u);
      for(std::size_t p : cp.pieces)
        EXPECT_TRUE(m.pieces()[p].variant[0] == Mesh::REAL && m.pieces()[p].variant[1] == Mesh::REAL);
    }
    else
      EXPECT_LE(cp.pieces.size(), 2u);
  }
  EXPECT_EQ(at_ep, 1u);
  // The EP's blending function is 1 at the EP, in every rectangle.
  const Surface& s = disk;
  std::vector<Surface::Basis_value> b;
  for(std::size_t r = 0; r < 8; ++r)
  {
    const int t = int(r % 4);
    const double w = 2048 * test_unit;
    s.basis(r, (t == 1 || t == 2) ? w : 0.0, (t == 2 || t == 3) ? w : 0.0, b);
    double largest = 0;
    for(const Surface::Basis_value& x : b)
      largest = std::max(largest, x.value);
    EXPECT_NEAR(largest, 1.0, 1e-15);
  }
}

TEST(TMesh, ControlPointCountsOfTensorGrids)
{
  Mesh m;
  ASSERT_TRUE(m.initialize_uniform(rectangle_complex(), 512).ok);
  EXPECT_EQ(m.number_of_control_points(), (8u + 3u) * (6u + 3u));
  EXPECT_EQ(m.number_of_elements(), 48u);
  ASSERT_TRUE(m.initialize_uniform(brick_wall_complex(), 512).ok);
  // Aligned lines: the bricks form a tensor grid of a cylinder 3 bricks around, 6 cells high.
  EXPECT_TRUE(m.t_junctions().empty());
  EXPECT_EQ(m.number_of_control_points(), (3u * 4u) * (6u + 3u));
}

TEST(TMesh, RulesHoldForRefinedMeshesAndRuleTwoViolationsAreFound)
{
  for(const Named_surface& n : test_surfaces(6))
  {
    const TSF::Check_result r = n.surface.mesh().check_rules();
    EXPECT_TRUE(r.ok) << n.name << ": " << r.message;
  }
  // Split the cells above and below a middle cell at the same x: its two T-junctions face each
  // other across it.
  Mesh m;
  ASSERT_TRUE(m.initialize_uniform(rectangle_complex(), 1024).ok);
  const std::size_t above = m.locate_cell(0, std::array<Length, 2>{1536, 2500}, TSF::Direction{1, 1});
  ASSERT_TRUE(m.split_cell(above, 0, 1536).ok);
  const std::size_t below = m.locate_cell(0, std::array<Length, 2>{1536, 500}, TSF::Direction{1, 1});
  ASSERT_TRUE(m.split_cell(below, 0, 1536).ok);
  const TSF::Check_result r = m.check_rules();
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("Rule 2"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("x = 1536"), std::string::npos) << r.message;
}

TEST(TMesh, AnalysisSuitabilityChecker)
{
  for(const Named_surface& n : test_surfaces(6))
  {
    std::string why;
    EXPECT_TRUE(n.surface.mesh().is_analysis_suitable(&why)) << n.name << ": " << why;
    const TSF::Check_result spans = n.surface.mesh().check_element_spans();
    EXPECT_TRUE(spans.ok) << n.name << ": " << spans.message;
  }
  // Analysis-suitable: linearly independent (the mass matrix is well conditioned).
  for(const Named_surface& n : test_surfaces(3))
    EXPECT_GT(mass_matrix_ratio(n.surface), 1e-12) << n.name;
  // A horizontal line ending in a cell next to a vertical one: the extensions cross.
  Mesh m;
  ASSERT_TRUE(m.initialize_uniform(rectangle_complex(), 512).ok);
  ASSERT_TRUE(m.split_cell(m.locate_cell(0, std::array<Length, 2>{1100, 1100}, TSF::Direction{1, 1}), 1, 1280).ok);
  ASSERT_TRUE(m.split_cell(m.locate_cell(0, std::array<Length, 2>{1700, 1700}, TSF::Direction{1, 1}), 0, 1792).ok);
  std::string why;
  EXPECT_FALSE(m.is_analysis_suitable(&why));
  EXPECT_NE(why.find("meets the vertical extension"), std::string::npos) << why;
}

TEST(TMesh, SupportsThatWrapAroundAThinTorusAreFound)
{
  // One cell around, twisted by half a cell: every support covers the circle twice. The mesh is
  // analysis-suitable, but its functions are linearly dependent; the mesh says so.
  TSF::Rectangle_complex c(1.0 / 16);
  ASSERT_TRUE(TSF::make_twisted_torus_complex(12, 48, 6, c).ok);
  Mesh m;
  ASSERT_TRUE(m.initialize(c, {{}}, {{12, 24, 32, 36}}).ok);
  EXPECT_TRUE(m.is_analysis_suitable());
  EXPECT_GT(m.number_of_self_overlapping_supports(), 0u);
  EXPECT_LT(mass_matrix_ratio(Surface(m)), 1e-14) << "linearly dependent";
  for(const Named_surface& n : test_surfaces(2))
    EXPECT_EQ(n.surface.mesh().number_of_self_overlapping_supports(), 0u) << n.name;
}

TEST(TMesh, RebuildingFromTheCellsGivesTheSameBlendingFunctions)
{
  for(const Named_surface& n : test_surfaces(5))
  {
    const Mesh& m = n.surface.mesh();
    std::vector<std::pair<std::size_t, Mesh::Box>> cells;
    for(std::size_t c : m.cells())
      cells.emplace_back(m.cell(c).rectangle, m.cell(c).box);
    std::reverse(cells.begin(), cells.end());
    Mesh fresh;
    ASSERT_TRUE(fresh.initialize_from_cells(m.complex(), cells).ok) << n.name;
    ASSERT_EQ(fresh.pieces().size(), m.pieces().size()) << n.name;
    for(std::size_t i = 0; i < m.pieces().size(); ++i)
    {
      EXPECT_EQ(fresh.pieces()[i].knots, m.pieces()[i].knots) << n.name;
      EXPECT_EQ(fresh.pieces()[i].control_point, m.pieces()[i].control_point) << n.name;
    }
    EXPECT_EQ(fresh.number_of_elements(), m.number_of_elements()) << n.name;
  }
}

TEST(TMesh, SplittingCellsTogetherEqualsSplittingThemOneAtATime)
{
  // split_cells_at_midpoints updates the derived data once for all its cells.
  for(const Named_surface& n : test_surfaces(5))
  {
    const Mesh& m = n.surface.mesh();
    std::vector<std::pair<std::size_t, int>> asked;
    int axes = 0;
    for(std::size_t k = 0; k < m.cells().size(); k += 3)
      asked.emplace_back(m.cells()[k], axes++ % 3 + 1);
    Mesh together = m;
    const std::size_t split = together.split_cells_at_midpoints(asked);
    Mesh one_at_a_time = m;
    std::size_t count = 0;
    for(const auto& a : asked)
      count += one_at_a_time.split_cells_at_midpoints({a});
    EXPECT_EQ(split, count) << n.name;
    EXPECT_GT(split, 0u) << n.name;
    ASSERT_EQ(together.pieces().size(), one_at_a_time.pieces().size()) << n.name;
    for(std::size_t i = 0; i < together.pieces().size(); ++i)
    {
      EXPECT_EQ(together.pieces()[i].knots, one_at_a_time.pieces()[i].knots) << n.name;
      EXPECT_EQ(together.pieces()[i].control_point, one_at_a_time.pieces()[i].control_point) << n.name;
    }
    EXPECT_EQ(together.number_of_elements(), one_at_a_time.number_of_elements()) << n.name;
    EXPECT_EQ(together.number_of_control_points(), one_at_a_time.number_of_control_points()) << n.name;
  }
}

TEST(TMesh, MidpointSplitsSnapToANeighboursLine)
{
  // The bottom row is split at x = 2049; the top cell's midpoint is 2048. Splitting it there
  // would leave elements one tick wide between the two lines: it is split at 2049 instead.
  // A line farther than 1/64 of the side (64 ticks here) is not taken.
  typedef Mesh::Box Box;
  for(const Length line : {Length(2049), Length(2048 + 40), Length(2048 + 100)})
  {
    Mesh m;
    ASSERT_TRUE(m.initialize_from_cells(rectangle_complex(), {{0, Box{0, 0, line, 1536}}, {0, Box{line, 0, 4096, 1536}},
                                                              {0, Box{0, 1536, 4096, 3072}}})
                    .ok);
    const std::size_t top = m.locate_cell(0, std::array<Length, 2>{{100, 2000}}, TSF::Direction{{1, 1}});
    ASSERT_EQ(m.split_cells_at_midpoints({{top, 1}}), 1u);
    const Length expected = line - 2048 <= 64 ? line : 2048;
    const std::size_t left = m.locate_cell(0, std::array<Length, 2>{{100, 2000}}, TSF::Direction{{1, 1}});
    EXPECT_EQ(m.cell(left).box.x1, expected) << line;
  }
}

TEST(TMesh, MidpointSplitsSnapToALayoutVertexAcrossGluings)
{
  // Three rectangles stacked by their glued sides; the top side of the third is glued to two
  // rectangles side by side, which puts a layout vertex (a T-junction) at x = 2049 there. The bottom cell's midpoint, 2048,
  // continued through the gluings would end one tick beside that vertex, and the closure would
  // leave a sliver one tick wide up the whole stack: the split is made at 2049 instead.
  typedef TSF::Rectangle_complex Rc;
  Rc c(test_unit);
  for(int i = 0; i < 3; ++i)
    c.add_rectangle(4096, 1024);
  c.add_rectangle(2049, 1024);
  c.add_rectangle(2047, 1024);
  c.glue(Rc::Side_interval{0, Rc::TOP, 0, 4096}, Rc::Side_interval{1, Rc::BOTTOM, 0, 4096});
  c.glue(Rc::Side_interval{1, Rc::TOP, 0, 4096}, Rc::Side_interval{2, Rc::BOTTOM, 0, 4096});
  c.glue(Rc::Side_interval{2, Rc::TOP, 0, 2049}, Rc::Side_interval{3, Rc::BOTTOM, 0, 2049});
  c.glue(Rc::Side_interval{2, Rc::TOP, 2049, 4096}, Rc::Side_interval{4, Rc::BOTTOM, 0, 2047});
  c.glue(Rc::Side_interval{3, Rc::RIGHT, 0, 1024}, Rc::Side_interval{4, Rc::LEFT, 0, 1024});
  const TSF::Check_result finalized = c.finalize();
  ASSERT_TRUE(finalized.ok) << finalized.message;
  Mesh m;
  ASSERT_TRUE(m.initialize(c, std::vector<std::vector<Length>>(5), std::vector<std::vector<Length>>(5)).ok);
  const std::size_t bottom = m.locate_cell(0, std::array<Length, 2>{{100, 100}}, TSF::Direction{{1, 1}});
  ASSERT_EQ(m.split_cells_at_midpoints({{bottom, 1}}), 1u);
  const std::size_t left = m.locate_cell(0, std::array<Length, 2>{{100, 100}}, TSF::Direction{{1, 1}});
  EXPECT_EQ(m.cell(left).box.x1, 2049);
}

TEST(TMesh, APinwheelPartitionIsATMesh)
{
  // Cells that no straight cut separates: the T-mesh is built from them as they are.
  const std::vector<std::pair<std::size_t, Mesh::Box>> cells = pinwheel_cells();
  Mesh m;
  const TSF::Check_result r = m.initialize_from_cells(rectangle_complex(), cells);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(m.number_of_cells(), cells.size());
  for(const auto& c : cells)
  {
    const std::array<Length, 2> centre{(c.second.x0 + c.second.x1) / 2, (c.second.y0 + c.second.y1) / 2};
    EXPECT_TRUE(m.cell(m.locate_cell(0, centre, TSF::Direction{1, 1})).box == c.second);
    // A corner, approached from inside the cell.
    const std::array<Length, 2> corner{c.second.x1, c.second.y0};
    EXPECT_TRUE(m.cell(m.locate_cell(0, corner, TSF::Direction{-1, 1})).box == c.second);
  }
  EXPECT_TRUE(m.check_rules().ok) << m.check_rules().message;
  // The knot vectors are those of a naive ray cast over the cell list.
  std::size_t interior = 0;
  for(const Mesh::Piece& p : m.pieces())
    if(p.anchor[0] > 0 && p.anchor[0] < 4096 && p.anchor[1] > 0 && p.anchor[1] < 3072)
    {
      ++interior;
      for(int axis = 0; axis < 2; ++axis)
        EXPECT_EQ(p.knots[std::size_t(axis)], naive_knot_vector(cells, p.anchor, axis, axis == 0 ? 4096 : 3072))
            << "anchor " << p.anchor[0] << ", " << p.anchor[1] << " axis " << axis;
    }
  EXPECT_GT(interior, 30u);
  // The arms end in each other's middle: their extensions cross, and the blending functions do
  // not sum to one (the reason the fit only uses analysis-suitable T-meshes).
  std::string why;
  EXPECT_FALSE(m.is_analysis_suitable(&why));
  EXPECT_NE(why.find("meets the"), std::string::npos) << why;
  Surface s(m);
  std::mt19937 rng(3);
  EXPECT_GT(partition_of_unity_error(s, 10000, rng), 1e-3);
  EXPECT_GT(mass_matrix_ratio(s), 1e-12) << "linearly independent";
  // Refinement closes it into an analysis-suitable T-mesh: a partition of unity again.
  Surface refined = s;
  const Mesh::Refinement_report report = refined.refine(refined.mesh().cells());
  ASSERT_TRUE(report.ok) << report.message;
  EXPECT_TRUE(refined.mesh().is_analysis_suitable(&why)) << why;
  EXPECT_LT(partition_of_unity_error(refined, 10000, rng), 1e-14);
}

TEST(TMesh, RefinementCastsOnlyTheRaysNearTheRefinedCell)
{
  Mesh m;
  ASSERT_TRUE(m.initialize_uniform(rectangle_complex(), 64).ok);
  const std::size_t all = m.pieces().size();
  const Mesh::Refinement_report r = m.refine({m.locate_cell(0, std::array<Length, 2>{2000, 1500}, TSF::Direction{1, 1})});
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.requested, 1u);
  EXPECT_LT(m.number_of_cast_pieces(), all / 20) << "cast " << m.number_of_cast_pieces() << " of " << all;
  // The cached knot vectors are those a fresh cast gives.
  Mesh fresh = m;
  fresh.clear_knot_cache();
  fresh.update();
  for(std::size_t i = 0; i < m.pieces().size(); ++i)
    ASSERT_EQ(fresh.pieces()[i].knots, m.pieces()[i].knots);
}

TEST(TMesh, RefusesBadInput)
{
  TSF::Rectangle_complex unfinished(test_unit);
  unfinished.add_rectangle(16, 16);
  Mesh m;
  TSF::Check_result r = m.initialize_uniform(unfinished, 4);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("not finalized"), std::string::npos) << r.message;
  r = m.initialize(rectangle_complex(), {{5000}}, {{}});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("is not inside (0, 4096)"), std::string::npos) << r.message;
  r = m.initialize_from_cells(rectangle_complex(), {{0, Mesh::Box{0, 0, 4096, 2000}}, {0, Mesh::Box{0, 1000, 4096, 3072}}});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("do not tile"), std::string::npos) << r.message;
  ASSERT_TRUE(m.initialize_uniform(rectangle_complex(), 512).ok);
  r = m.split_cell(m.cells()[0], 0, 100000);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("does not cross"), std::string::npos) << r.message;
}
