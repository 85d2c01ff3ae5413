// The disk rectangle map: exact on planar rectangles (the cotangent Laplacian reproduces linear
// maps), modulus 1 on a hemisphere with 4 symmetric corners (O(h), with Richardson extrapolation),
// the reciprocal check |M M~ - 1| shrinking under refinement, ears, given corners, the narrow ends
// of a strip, sides that keep their order at ear tips, scans, refusals.
#include <CGAL/T_spline_fitting/disk_rectangle_map.h>
#include <CGAL/T_spline_fitting/internal/monotone_side.h>
#include <CGAL/T_spline_fitting/mesh_checks.h>

#include "analytic_meshes.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

namespace TSF = CGAL::T_spline_fitting;
using tsf_test::Mesh;

namespace {

double distance(const tsf_test::Point_3& a, const tsf_test::Point_3& b) { return std::sqrt(CGAL::squared_distance(a, b)); }

// For a planar rectangle the map is a similarity: M = |side A| / |side B|.
void expect_exact_rectangle(const Mesh& m, const TSF::Disk_rectangle_map<Mesh>& r)
{
  ASSERT_TRUE(r.status.is_ok()) << r.status.message;
  const double A = distance(m.point(r.corners[0]), m.point(r.corners[1]));
  const double B = distance(m.point(r.corners[1]), m.point(r.corners[2]));
  EXPECT_NEAR(r.modulus, A / B, 1e-10 * A / B);
  EXPECT_LT(r.reciprocal_error, 1e-10);
  EXPECT_EQ(r.flipped_faces, 0u);
  // u + i M v is the rectangle itself, scaled by 1/B and rotated: lengths are preserved up to 1/B
  for(auto h : m.halfedges())
  {
    const std::size_t a = std::size_t(m.source(h)), b = std::size_t(m.target(h));
    EXPECT_NEAR(std::abs(r.uv[b] - r.uv[a]), distance(m.point(m.source(h)), m.point(m.target(h))) / B, 1e-10);
  }
}

// Consecutive border vertices a, b, c on one side of the rectangle (one coordinate equal) whose
// other coordinate turns back at b: the side folds onto itself there.
std::size_t side_turnbacks(const Mesh& m, const TSF::Disk_rectangle_map<Mesh>& r)
{
  std::size_t turns = 0;
  for(auto h : m.halfedges())
  {
    if(!m.is_border(h))
      continue;
    const std::complex<double> a = r.uv[std::size_t(m.source(h))], b = r.uv[std::size_t(m.target(h))],
                               c = r.uv[std::size_t(m.target(m.next(h)))];
    if(a.real() == b.real() && b.real() == c.real() && (b.imag() - a.imag()) * (c.imag() - b.imag()) < 0)
      ++turns;
    if(a.imag() == b.imag() && b.imag() == c.imag() && (b.real() - a.real()) * (c.real() - b.real()) < 0)
      ++turns;
  }
  return turns;
}

} // namespace

TEST(DiskRectangleMap, PlanarRectangleIsExact)
{
  for(int jittered = 0; jittered < 2; ++jittered)
  {
    Mesh m = tsf_test::make_rectangle(3.0, 1.0, 30, 10);
    if(jittered)
    {
      // move only interior vertices, inside the plane: the map stays exact
      CGAL::Random rnd(3);
      for(auto v : m.vertices())
        if(!m.is_border(v))
          m.point(v) = m.point(v) + tsf_test::Kernel::Vector_3(rnd.get_double(-0.02, 0.02), rnd.get_double(-0.02, 0.02), 0);
    }
    const auto r = TSF::disk_rectangle_map(m);
    EXPECT_EQ(r.corner_rule, TSF::Corner_rule::GEOMETRIC);
    expect_exact_rectangle(m, r);
    // the modulus is b/a or a/b, whichever pair of sides is A, C
    EXPECT_TRUE(std::abs(r.modulus - 3.0) < 0.005 * 3.0 || std::abs(r.modulus - 1.0 / 3.0) < 0.005 / 3.0) << r.modulus;
  }
}

TEST(DiskRectangleMap, GivenCornersSwapTheSides)
{
  const Mesh m = tsf_test::make_rectangle(2.0, 1.0, 20, 10);
  const auto automatic = TSF::disk_rectangle_map(m);
  ASSERT_TRUE(automatic.status.is_ok());
  std::array<Mesh::Vertex_index, 4> shifted = {{automatic.corners[1], automatic.corners[2], automatic.corners[3], automatic.corners[0]}};
  const auto given = TSF::disk_rectangle_map(m, TSF::parameters::rectangle_corners(shifted));
  ASSERT_TRUE(given.status.is_ok()) << given.status.message;
  EXPECT_EQ(given.corner_rule, TSF::Corner_rule::USER);
  EXPECT_NEAR(given.modulus * automatic.modulus, 1.0, 1e-10);
  std::array<Mesh::Vertex_index, 4> wrong = {{automatic.corners[0], automatic.corners[2], automatic.corners[1], automatic.corners[3]}};
  EXPECT_EQ(TSF::disk_rectangle_map(m, TSF::parameters::rectangle_corners(wrong)).status.code, TSF::Conformal_status::WRONG_TOPOLOGY);
}

TEST(DiskRectangleMap, AStripsNarrowEndsKeepTheirTwoCorners)
{
  // Each end (width 1) is narrower than the window of the turning sum (1/40 of the boundary, 2.05),
  // so its two corners make one peak of pi; they must stay two corners, not one corner at each end
  // and two in the middle of the long sides (which squeezes the ends to points).
  const Mesh m = tsf_test::make_rectangle(40.0, 1.0, 80, 2);
  const auto r = TSF::disk_rectangle_map(m);
  EXPECT_EQ(r.corner_rule, TSF::Corner_rule::GEOMETRIC);
  expect_exact_rectangle(m, r);
  EXPECT_TRUE(std::abs(r.modulus - 40.0) < 1e-6 || std::abs(r.modulus - 1.0 / 40.0) < 1e-9) << r.modulus;
}

TEST(DiskRectangleMap, EarTrianglesAreSplit)
{
  // one strip of quads: every triangle has its three vertices on the boundary
  const Mesh m = tsf_test::make_rectangle(1.0, 4.0, 1, 4);
  const auto r = TSF::disk_rectangle_map(m);
  EXPECT_EQ(r.ear_triangles, num_faces(m));
  EXPECT_EQ(r.split_edges.size(), 7u); // 4 diagonals and 3 interior rungs
  EXPECT_EQ(r.midpoint_uv.size(), r.split_edges.size());
  expect_exact_rectangle(m, r);
  // each midpoint maps to the midpoint of its edge's image (the map is affine)
  for(std::size_t i = 0; i < r.split_edges.size(); ++i)
  {
    const auto h = m.halfedge(r.split_edges[i]);
    EXPECT_LT(std::abs(0.5 * (r.uv[std::size_t(m.source(h))] + r.uv[std::size_t(m.target(h))]) - r.midpoint_uv[i]), 1e-10);
  }
}

TEST(DiskRectangleMap, ASideIsPutInOrderWhereItTurnsBack)
{
  using TSF::internal::make_side_monotone;
  auto strictly_monotone = [](const std::vector<double>& t) {
    const double sign = t.back() > t.front() ? 1 : -1;
    for(std::size_t i = 1; i < t.size(); ++i)
      if(!(sign * (t[i] - t[i - 1]) > 0))
        return false;
    return true;
  };
  std::vector<double> in_order{0, 0.1, 0.35, 0.9, 1};
  const std::vector<double> copy = in_order;
  EXPECT_EQ(make_side_monotone(in_order), 0u);
  EXPECT_EQ(in_order, copy) << "a side in order is left exactly as it is";

  std::vector<double> overshoot{0, 0.3, 0.2, 0.5, 1}; // 0.3 and 0.2 are pooled at 0.25
  EXPECT_EQ(make_side_monotone(overshoot), 2u);
  EXPECT_TRUE(strictly_monotone(overshoot));
  EXPECT_EQ(overshoot[3], 0.5);
  EXPECT_GT(overshoot[1], 0.125);
  EXPECT_LT(overshoot[2], 0.375);

  std::vector<double> decreasing{1, 0.6, 0.7, 0.2, 0};
  EXPECT_EQ(make_side_monotone(decreasing), 2u);
  EXPECT_TRUE(strictly_monotone(decreasing));

  std::vector<double> on_the_corner{0, 0, 0.5, 1}; // a vertex put back onto the corner's value
  EXPECT_EQ(make_side_monotone(on_the_corner), 1u);
  EXPECT_TRUE(strictly_monotone(on_the_corner));
}

TEST(DiskRectangleMap, AnEarLeaningPastItsChordKeepsTheSideInOrder)
{
  // A 3 x 2 grid of unit squares with an ear below its bottom edge from (1,0) to (2,0). Split at
  // the chord's midpoint, one half of the ear is obtuse there, and the negative weight it gives
  // the border edge across lets the tip overshoot its neighbour along the side when the tip leans
  // past the end of the edge (a turn back and a folded triangle before the sides were put in order).
  for(double tip_x : {0.8, 1.5, 2.3})
  {
    Mesh m;
    std::vector<Mesh::Vertex_index> g;
    for(int j = 0; j < 3; ++j)
      for(int i = 0; i < 4; ++i)
        g.push_back(m.add_vertex(tsf_test::Point_3(i, j, 0)));
    for(int j = 0; j < 2; ++j)
      for(int i = 0; i < 3; ++i)
      {
        const int a = 4 * j + i;
        m.add_face(g[a], g[a + 1], g[a + 5]);
        m.add_face(g[a], g[a + 5], g[a + 4]);
      }
    const Mesh::Vertex_index tip = m.add_vertex(tsf_test::Point_3(tip_x, -0.5, 0));
    ASSERT_NE(m.add_face(g[1], tip, g[2]), Mesh::null_face());
    const auto r = TSF::disk_rectangle_map(m, TSF::parameters::rectangle_corners(std::array<Mesh::Vertex_index, 4>{{g[0], g[3], g[11], g[8]}}));
    ASSERT_TRUE(r.status.is_ok()) << r.status.message;
    EXPECT_EQ(side_turnbacks(m, r), 0u) << "tip at x = " << tip_x;
    EXPECT_EQ(r.flipped_faces, 0u) << "tip at x = " << tip_x;
    EXPECT_EQ(r.reordered_side_vertices > 0, tip_x != 1.5) << "only a side out of order is changed";
    // the tip lies on the bottom side, strictly between its two neighbours
    const double t = r.uv[std::size_t(tip)].imag(), a = r.uv[std::size_t(g[1])].imag(), b = r.uv[std::size_t(g[2])].imag();
    EXPECT_EQ(r.uv[std::size_t(tip)].real(), 0.0);
    EXPECT_GT((t - a) * (b - t), 0.0) << "tip at x = " << tip_x << ": " << a << " " << t << " " << b;
  }
}

TEST(DiskRectangleMap, HemisphereWithSymmetricCornersHasModulusOne)
{
  // converges like O(h) (the corners sit on a smooth boundary); Richardson removes the first order
  std::vector<double> modulus, reciprocal;
  for(int n : {14, 28, 56}) // 1568, 6272, 25088 faces
  {
    const Mesh m = tsf_test::make_hemisphere(n);
    const auto r = TSF::disk_rectangle_map(m);
    ASSERT_TRUE(r.status.is_ok()) << r.status.message;
    EXPECT_EQ(r.corner_rule, TSF::Corner_rule::ARC_LENGTH);
    EXPECT_EQ(r.flipped_faces, 0u);
    modulus.push_back(r.modulus);
    reciprocal.push_back(r.reciprocal_error);
  }
  for(std::size_t i = 1; i < modulus.size(); ++i)
  {
    EXPECT_LT(std::abs(modulus[i] - 1), std::abs(modulus[i - 1] - 1));
    EXPECT_LT(reciprocal[i], reciprocal[i - 1]);
  }
  EXPECT_NEAR(modulus.back(), 1.0, 0.01);
  EXPECT_NEAR(2 * modulus[2] - modulus[1], 1.0, 0.002) << "Richardson extrapolation";
  RecordProperty("moduli", std::to_string(modulus[0]) + " " + std::to_string(modulus[1]) + " " + std::to_string(modulus[2]));
}

TEST(DiskRectangleMap, ScannedFaceAndCamelHead)
{
  // conformal_findings.md item 8: face_scan |M M~ - 1| = 0.041 (corners by turning), camel_head 0.092
  // (no corner: equal arc length)
  struct Case { const char* file; double reference; };
  for(const Case c : {Case{"face_scan.off", 0.041}, Case{"camel_head.off", 0.092}})
  {
    const std::string path = tsf_test::find_mesh(c.file);
    if(path.empty())
    {
      std::cout << c.file << " not found, skipped" << std::endl;
      continue;
    }
    Mesh m;
    ASSERT_TRUE(TSF::read_and_check_mesh(path, m).is_valid());
    const auto r = TSF::disk_rectangle_map(m);
    ASSERT_TRUE(r.status.is_ok()) << c.file << ": " << r.status.message;
    EXPECT_GT(r.modulus, 0);
    EXPECT_LT(r.reciprocal_error, 2 * c.reference) << c.file;
    // zigzag scan boundaries fold a few triangles at the tips of their ears (face_scan: 9 of 2246),
    // never away from the boundary, and the sides are in order (face_scan's turned back 22 times at
    // its ear tips before 24 of its border vertices were moved along them)
    EXPECT_EQ(r.flipped_faces_off_boundary, 0u) << c.file;
    EXPECT_EQ(side_turnbacks(m, r), 0u) << c.file;
    EXPECT_LT(r.flipped_faces, 0.015 * double(num_faces(m))) << c.file;
    std::cout << c.file << ": modulus " << r.modulus << ", |M M~ - 1| = " << r.reciprocal_error << " (reference "
              << c.reference << "), " << r.ear_triangles << " ear triangles, " << r.split_edges.size() << " chords split, " << r.flipped_faces << " folded triangles, " << r.reordered_side_vertices << " border vertices reordered, corner rule "
              << int(r.corner_rule) << std::endl;
  }
}

TEST(DiskRectangleMap, RefusesOtherTopologies)
{
  const auto torus = TSF::disk_rectangle_map(tsf_test::make_torus(2, 1, 12, 6));
  EXPECT_EQ(torus.status.code, TSF::Conformal_status::WRONG_TOPOLOGY);
  const auto annulus = TSF::disk_rectangle_map(tsf_test::make_annulus(1, 2, 16, 4));
  EXPECT_EQ(annulus.status.code, TSF::Conformal_status::WRONG_TOPOLOGY);
  EXPECT_FALSE(annulus.status.message.empty());
}
