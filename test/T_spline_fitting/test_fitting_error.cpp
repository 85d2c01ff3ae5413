// The two-sided error measurement of a Bezier patch complex against a mesh, on cases with known
// answers: parallel planes, a mesh sampled on the torus fixture, foot points against brute force,
// one-sided coverage, tilted and creased patches, TBB against sequential runs.
#include <CGAL/T_spline_fitting/IO/read_polygon_soup.h>
#include <CGAL/T_spline_fitting/IO/write_error_PLY.h>
#include <CGAL/T_spline_fitting/measure_fitting_error.h>

#include "patch_complex_fixtures.h"
#include "test_support.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

namespace {

namespace TSF = CGAL::T_spline_fitting;
namespace PMP = CGAL::Polygon_mesh_processing;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef tsf_test::Patch_complex Patch_complex;
typedef tsf_test::Point Point;
typedef tsf_test::Patch Patch;

const double pi = std::acos(-1.);

/// The bilinear (flat) patch o + u a + v b, u, v in [0, 1].
Patch flat_patch(const Point& o, const Point& a, const Point& b)
{
  Patch p;
  for(int j = 0; j < 4; ++j)
    for(int i = 0; i < 4; ++i)
      for(int c = 0; c < 3; ++c)
        p[i + 4 * j][c] = o[c] + i / 3. * a[c] + j / 3. * b[c];
  return p;
}

Patch_complex single_patch(const Patch& p)
{
  tsf_test::Complex_builder b;
  b.add_face(p);
  return b.complex();
}

/// An (nx + 1) x (ny + 1) vertex grid of the map (s, t) in [0, 1]^2 -> point, two triangles per
/// cell, counter-clockwise in (s, t).
Mesh grid_mesh(int nx, int ny, const std::function<Point(double, double)>& point)
{
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  for(int j = 0; j <= ny; ++j)
    for(int i = 0; i <= nx; ++i)
    {
      const Point p = point(double(i) / nx, double(j) / ny);
      v.push_back(m.add_vertex(Point_3(p[0], p[1], p[2])));
    }
  auto at = [&](int i, int j) { return v[j * (nx + 1) + i]; };
  for(int j = 0; j < ny; ++j)
    for(int i = 0; i < nx; ++i)
    {
      m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return m;
}

/// The plane z = height over [x0, x1] x [0, 1].
Mesh plane_mesh(double x0, double x1, double height, int n)
{
  return grid_mesh(n, n, [=](double s, double t) { return Point{{x0 + s * (x1 - x0), t, height}}; });
}

TEST(Fitting_error, parallel_planes_are_at_their_distance)
{
  const double d = 0.0125;
  const Patch_complex surface = single_patch(flat_patch({{0., 0., 0.}}, {{1., 0., 0.}}, {{0., 1., 0.}}));
  const Mesh mesh = plane_mesh(0., 1., d, 10);
  const TSF::Fitting_error e = TSF::measure_fitting_error(mesh, surface);

  EXPECT_NEAR(e.max_distance_mesh_to_surface, d, 1e-12);
  EXPECT_NEAR(e.rms_distance_mesh_to_surface, d, 1e-12);
  EXPECT_NEAR(e.max_distance_surface_to_mesh, d, 1e-12);
  EXPECT_NEAR(e.Hausdorff_distance, d, 1e-12);
  EXPECT_NEAR(e.bbox_diagonal, std::sqrt(2.), 1e-15);
  EXPECT_NEAR(e.relative_Hausdorff_distance, d / std::sqrt(2.), 1e-12);
  ASSERT_EQ(e.vertex_distances.size(), num_vertices(mesh));
  for(double vd : e.vertex_distances)
    EXPECT_NEAR(vd, d, 1e-12);
  EXPECT_EQ(e.number_of_mesh_samples, num_vertices(mesh) + num_edges(mesh) + num_faces(mesh));
  EXPECT_EQ(e.number_of_surface_samples, 64u);
  ASSERT_EQ(e.patches.size(), 1u);
  EXPECT_EQ(e.patches[0].mesh_samples, e.number_of_mesh_samples);
  EXPECT_NEAR(e.patches[0].max_distance, d, 1e-12);
  EXPECT_EQ(e.patches[0].normal_samples, e.number_of_mesh_samples + 64); // every mesh sample and the grid
  EXPECT_LE(e.max_normal_error, 1e-12);
  EXPECT_LE(e.max_cell_normal_error, 1e-12);
  EXPECT_EQ(e.max_normal_jump, 0.);
}

TEST(Fitting_error, named_parameters_other_kernels_and_face_graphs)
{
  const double d = 0.25;
  const Patch_complex surface = single_patch(flat_patch({{0., 0., 0.}}, {{1., 0., 0.}}, {{0., 1., 0.}}));
  // The points come from a vertex_point_map: the mesh's own points are on the surface.
  Mesh mesh = plane_mesh(0., 1., 0., 5);
  auto lifted = mesh.add_property_map<Mesh::Vertex_index, Point_3>("v:lifted").first;
  for(auto v : vertices(mesh))
    lifted[v] = mesh.point(v) + K::Vector_3(0., 0., d);
  const TSF::Fitting_error e = TSF::measure_fitting_error(
      mesh, surface, TSF::parameters::vertex_point_map(lifted).samples_per_patch(5).geom_traits(K()));
  EXPECT_NEAR(e.Hausdorff_distance, d, 1e-12);
  EXPECT_EQ(e.number_of_surface_samples, 25u);

  typedef CGAL::Simple_cartesian<double> SC;
  CGAL::Surface_mesh<SC::Point_3> sc_mesh;
  CGAL::copy_face_graph(mesh, sc_mesh, CGAL::parameters::vertex_point_map(lifted));
  EXPECT_NEAR(TSF::measure_fitting_error(sc_mesh, surface).Hausdorff_distance, d, 1e-12);

  CGAL::Polyhedron_3<K> polyhedron;
  CGAL::copy_face_graph(mesh, polyhedron, CGAL::parameters::vertex_point_map(lifted));
  const TSF::Fitting_error p = TSF::measure_fitting_error(polyhedron, surface);
  EXPECT_NEAR(p.Hausdorff_distance, d, 1e-12);
  EXPECT_EQ(p.vertex_distances.size(), num_vertices(polyhedron));
  EXPECT_EQ(p.number_of_mesh_samples, e.number_of_mesh_samples);
}

TEST(Fitting_error, an_empty_side_is_infinitely_far)
{
  const Patch_complex square = single_patch(flat_patch({{0., 0., 0.}}, {{1., 0., 0.}}, {{0., 1., 0.}}));
  const TSF::Fitting_error no_surface = TSF::measure_fitting_error(plane_mesh(0., 1., 0., 2), Patch_complex());
  EXPECT_EQ(no_surface.max_distance_mesh_to_surface, HUGE_VAL);
  EXPECT_EQ(no_surface.Hausdorff_distance, HUGE_VAL);
  EXPECT_EQ(no_surface.number_of_surface_samples, 0u);
  const TSF::Fitting_error no_mesh = TSF::measure_fitting_error(Mesh(), square);
  EXPECT_EQ(no_mesh.max_distance_surface_to_mesh, HUGE_VAL);
  EXPECT_EQ(no_mesh.number_of_mesh_samples, 0u);
}

/// A mesh of the torus fixture torus_complex(6, 4, ...) whose vertices lie on its patches: n x n
/// vertices per patch on a periodic grid (so shared sides share vertices), evaluated with the
/// fixture's de Casteljau, two triangles per cell oriented like du x dv. Only the sectors
/// 0..sectors-1 of the major circle are meshed when `sectors` < 6 (an open band).
Mesh torus_fixture_mesh(const Patch_complex& torus, int n, int sectors = 6)
{
  const int nu = 6 * n, nv = 4 * n, last = sectors == 6 ? nu : sectors * n + 1;
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  for(int I = 0; I < last; ++I)
    for(int J = 0; J < nv; ++J)
    {
      const int patch = (I / n % 6) * 4 + J / n;
      const Point p = tsf_test::evaluate(torus.faces[patch].control_points, double(I % n) / n, double(J % n) / n);
      v.push_back(m.add_vertex(Point_3(p[0], p[1], p[2])));
    }
  auto at = [&](int I, int J) { return v[(I % last) * nv + J % nv]; };
  for(int I = 0; I < (sectors == 6 ? nu : last - 1); ++I)
    for(int J = 0; J < nv; ++J)
    {
      m.add_face(at(I, J), at(I + 1, J), at(I + 1, J + 1));
      m.add_face(at(I, J), at(I + 1, J + 1), at(I, J + 1));
    }
  return m;
}

/// Points on a grid of `per_side` x `per_side` on every patch, sides included (fixture evaluation).
std::vector<Point_3> dense_surface_points(const Patch_complex& c, int per_side)
{
  std::vector<Point_3> points;
  for(const auto& face : c.faces)
    for(int j = 0; j < per_side; ++j)
      for(int i = 0; i < per_side; ++i)
      {
        const Point p = tsf_test::evaluate(face.control_points, double(i) / (per_side - 1), double(j) / (per_side - 1));
        points.emplace_back(p[0], p[1], p[2]);
      }
  return points;
}

TEST(Fitting_error, mesh_sampled_on_the_torus_fixture)
{
  const Patch_complex torus = tsf_test::torus_complex(6, 4, 3., 1.);
  const Mesh mesh = torus_fixture_mesh(torus, 8);
  const std::size_t k = 33; // 4 grid points per mesh edge, so the chordal maximum is resolved
  const TSF::Fitting_error e = TSF::measure_fitting_error(mesh, torus, TSF::parameters::samples_per_patch(k));

  // Vertices are on the surface; edge midpoints and centroids are on chords, off by the sagitta.
  double max_vertex = 0.;
  for(double d : e.vertex_distances)
    max_vertex = (std::max)(max_vertex, d);
  EXPECT_LE(max_vertex, 1e-10 * e.bbox_diagonal);
  EXPECT_GT(e.max_distance_mesh_to_surface, 1e-4);
  EXPECT_NE(e.worst_mesh_sample.kind, TSF::Fitting_error::VERTEX);

  // Surface to mesh is the chordal error of the mesh: a denser sampling that shares no interior
  // grid line with ours agrees.
  const double dense =
      PMP::max_distance_to_triangle_mesh<CGAL::Sequential_tag>(dense_surface_points(torus, 150), mesh);
  std::cout << "surface to mesh: measured " << e.max_distance_surface_to_mesh << ", dense 150 x 150 sampling " << dense
            << "; mesh to surface " << e.max_distance_mesh_to_surface << ", vertices " << max_vertex << "\n";
  EXPECT_NEAR(e.max_distance_surface_to_mesh, dense, 1e-3 * dense);
  EXPECT_EQ(e.Hausdorff_distance, (std::max)(e.max_distance_mesh_to_surface, e.max_distance_surface_to_mesh));
  EXPECT_EQ(e.number_of_surface_samples, torus.faces.size() * k * k);

  // The worst surface sample is where it says, and so is its closest mesh point.
  const Point w = tsf_test::evaluate(torus.faces[e.worst_surface_sample.patch].control_points, e.worst_surface_sample.u,
                                     e.worst_surface_sample.v);
  for(int c = 0; c < 3; ++c)
    EXPECT_NEAR(w[c], e.worst_surface_sample.point[c], 1e-12);
  const Point& q = e.worst_surface_sample.closest_point;
  EXPECT_NEAR(std::sqrt(CGAL::squared_distance(Point_3(w[0], w[1], w[2]), Point_3(q[0], q[1], q[2]))),
              e.max_distance_surface_to_mesh, 1e-12);

  // Every patch names its farthest mesh sample (on its foot point there) and its farthest grid
  // point (with the closest mesh point), at the patch's distances; the worst ones are among them.
  auto length = [](const Point& a, const Point& b) {
    return std::sqrt(CGAL::squared_distance(Point_3(a[0], a[1], a[2]), Point_3(b[0], b[1], b[2])));
  };
  bool worst_mesh_sample_found = false;
  for(std::size_t p = 0; p < e.patches.size(); ++p)
  {
    const TSF::Fitting_error::Patch_error& pe = e.patches[p];
    const TSF::Fitting_error::Surface_sample& s = pe.farthest_surface_sample;
    EXPECT_EQ(s.patch, p);
    EXPECT_NEAR(length(s.point, s.closest_point), pe.max_distance_surface_to_mesh, 1e-12);
    const Point g = tsf_test::evaluate(torus.faces[p].control_points, s.u, s.v);
    EXPECT_NEAR(length(g, s.point), 0., 1e-12);
    if(pe.mesh_samples == 0)
      continue;
    const TSF::Fitting_error::Mesh_sample& m = pe.farthest_mesh_sample;
    EXPECT_EQ(m.patch, p);
    EXPECT_NEAR(length(m.point, m.foot_point), pe.max_distance_mesh_to_surface, 1e-9 * e.bbox_diagonal);
    worst_mesh_sample_found |= m.kind == e.worst_mesh_sample.kind && m.index == e.worst_mesh_sample.index;
  }
  EXPECT_TRUE(worst_mesh_sample_found);
  EXPECT_EQ(e.patches[e.worst_surface_sample.patch].max_distance_surface_to_mesh, e.max_distance_surface_to_mesh);

  // The fixture is G1 across its sides, the flat triangles are not: normal errors are small but real.
  EXPECT_LE(e.max_normal_jump, 1e-12);
  EXPECT_GT(e.max_normal_error, 0.);
  EXPECT_LT(e.max_cell_normal_error, 0.1);
  EXPECT_LE(e.max_cell_normal_error, e.max_normal_error);
}

/// For random points near `c`: the foot point is no farther than the nearest point of a dense
/// grid and no nearer than it minus the grid's cell size; on the torus its residual is normal to
/// the surface, and points moved along the normal by t < r are at distance |t|.
void check_foot_points(const Patch_complex& c, bool closed_smooth, unsigned seed)
{
  TSF::internal::Patch_tessellation tessellation;
  tessellation.build(c, 8, CGAL::Sequential_tag());
  const TSF::internal::Surface_foot_point_locator locator(c, tessellation);
  const int per_side = 64;
  const std::vector<Point_3> dense = dense_surface_points(c, per_side);
  double cell = 0.;
  for(std::size_t f = 0; f < c.faces.size(); ++f)
    for(int j = 0; j + 1 < per_side; ++j)
      for(int i = 0; i + 1 < per_side; ++i)
      {
        const std::size_t a = f * per_side * per_side + j * per_side + i;
        cell = (std::max)(cell, std::sqrt(CGAL::squared_distance(dense[a], dense[a + per_side + 1])));
        cell = (std::max)(cell, std::sqrt(CGAL::squared_distance(dense[a + 1], dense[a + per_side])));
      }

  CGAL::Random random(seed);
  std::size_t continued = 0;
  double largest_gap = 0.;
  for(int sample = 0; sample < 1000; ++sample)
  {
    const std::size_t patch = random.get_int(0, int(c.faces.size()));
    const double u0 = random.get_double(0., 1.), v0 = random.get_double(0., 1.), t = random.get_double(-0.4, 0.4);
    const TSF::internal::Bezier_patch_jet jet0 = TSF::internal::evaluate_Bezier_patch(c.faces[patch].control_points, u0, v0);
    Eigen::Vector3d n0;
    ASSERT_TRUE(TSF::internal::Bezier_unit_normal(jet0, n0));
    const Eigen::Vector3d p = jet0.point + t * n0;

    const TSF::internal::Surface_foot_point fp = locator.foot_point(p);
    const Point_3 q(p[0], p[1], p[2]);
    double brute = HUGE_VAL;
    for(const Point_3& d : dense)
      brute = (std::min)(brute, CGAL::squared_distance(q, d));
    brute = std::sqrt(brute);
    EXPECT_LE(fp.distance, brute + 1e-12) << "sample " << sample;
    EXPECT_LE(brute - fp.distance, cell) << "sample " << sample;
    largest_gap = (std::max)(largest_gap, brute - fp.distance);
    EXPECT_NEAR((fp.point - p).norm(), fp.distance, 1e-14);
    continued += fp.where.patch != locator.seed(p).patch;
    if(!closed_smooth)
      continue;

    EXPECT_NEAR(fp.distance, std::abs(t), 1e-12) << "sample " << sample;
    const TSF::internal::Bezier_patch_jet jet =
        TSF::internal::evaluate_Bezier_patch(c.faces[fp.where.patch].control_points, fp.where.u, fp.where.v);
    const Eigen::Vector3d r = p - jet.point;
    if(r.norm() > 1e-9)
    {
      EXPECT_LE(std::abs(r.dot(jet.du)), 1e-9 * r.norm() * jet.du.norm()) << "sample " << sample;
      EXPECT_LE(std::abs(r.dot(jet.dv)), 1e-9 * r.norm() * jet.dv.norm()) << "sample " << sample;
    }
  }
  std::cout << "foot points found on another patch than their seed's: " << continued
            << " of 1000; dense grid minus Newton distance at most " << largest_gap << " (grid cell " << cell << ")\n";
}

TEST(Fitting_error, foot_points_on_the_torus_match_brute_force)
{
  check_foot_points(tsf_test::torus_complex(6, 4, 3., 1.), true, 20260101);
}

TEST(Fitting_error, foot_points_across_a_T_junction_match_brute_force)
{
  check_foot_points(tsf_test::t_junction_complex(), false, 20260102);
}

TEST(Fitting_error, the_two_directions_are_measured_separately)
{
  const Patch_complex square = single_patch(flat_patch({{0., 0., 0.}}, {{1., 0., 0.}}, {{0., 1., 0.}}));
  // The mesh covers half of the surface: the other half is 0.5 away from it.
  const TSF::Fitting_error half = TSF::measure_fitting_error(plane_mesh(0., 0.5, 0., 8), square);
  EXPECT_LE(half.max_distance_mesh_to_surface, 1e-15);
  EXPECT_NEAR(half.max_distance_surface_to_mesh, 0.5, 1e-12);
  EXPECT_NEAR(half.worst_surface_sample.u, 1., 0.);
  // The mesh covers twice the surface: its far end is 1 away from it.
  const TSF::Fitting_error twice = TSF::measure_fitting_error(plane_mesh(0., 2., 0., 8), square);
  EXPECT_NEAR(twice.max_distance_mesh_to_surface, 1., 1e-12);
  EXPECT_NEAR(twice.worst_mesh_sample.point[0], 2., 0.);
  EXPECT_LE(twice.max_distance_surface_to_mesh, 1e-15);

  // The same on the torus: a mesh of half of its sectors.
  const Patch_complex torus = tsf_test::torus_complex(6, 4, 3., 1.);
  const TSF::Fitting_error band = TSF::measure_fitting_error(torus_fixture_mesh(torus, 8, 3), torus);
  EXPECT_LT(band.relative_max_distance_mesh_to_surface, 0.005);
  EXPECT_GT(band.relative_max_distance_surface_to_mesh, 0.4);
  EXPECT_GE(band.worst_surface_sample.patch, 12u);
}

TEST(Fitting_error, the_surface_to_mesh_maximum_between_grid_points_is_found)
{
  // A flat patch with control point (1, 1) raised by h: z = h B1(u) B1(v), B1(t) = 3 t (1 - t)^2,
  // highest at u = v = 1/3 with 16 h / 81. The grid of k = 8 samples t = 2/7 and 3/7 around it
  // and sees 3% less.
  Patch bump = flat_patch({{0., 0., 0.}}, {{1., 0., 0.}}, {{0., 1., 0.}});
  const double h = 0.01;
  bump[1 + 4 * 1][2] = h;
  const Patch_complex surface = single_patch(bump);
  const double b = 3. * (2. / 7.) * (5. / 7.) * (5. / 7.);
  ASSERT_LT(b * b, 0.97 * 16. / 81.);
  const TSF::Fitting_error e =
      TSF::measure_fitting_error(plane_mesh(-1., 2., 0., 6), surface, TSF::parameters::samples_per_patch(8));
  EXPECT_NEAR(e.max_distance_surface_to_mesh, 16. * h / 81., 1e-4 * h);
  EXPECT_NEAR(e.worst_surface_sample.u, 1. / 3., 0.01);
  EXPECT_NEAR(e.worst_surface_sample.v, 1. / 3., 0.01);
  EXPECT_NEAR(e.worst_surface_sample.point[2], e.max_distance_surface_to_mesh, 1e-15);
  EXPECT_EQ(e.patches[0].max_distance_surface_to_mesh, e.max_distance_surface_to_mesh);
}

TEST(Fitting_error, a_tilted_patch_has_the_normal_error_of_its_angle)
{
  const double a = 0.3;
  const Patch_complex tilted = single_patch(flat_patch({{0., 0., 0.}}, {{1., 0., 0.}}, {{0., std::cos(a), std::sin(a)}}));
  const TSF::Fitting_error e = TSF::measure_fitting_error(plane_mesh(0., 1., 0., 6), tilted);
  const double expected = 2 * std::sin(a / 2);
  ASSERT_EQ(e.patches.size(), 1u);
  EXPECT_NEAR(e.patches[0].mean_normal_error, expected, 1e-12);
  EXPECT_NEAR(e.patches[0].max_normal_error, expected, 1e-12);
  EXPECT_NEAR(e.max_cell_normal_error, expected, 1e-12);
  EXPECT_NEAR(e.max_normal_error, expected, 1e-12);
  // Every vertex, edge midpoint and face centroid of the 6 x 6 grid mesh, and the 8 x 8 patch grid.
  EXPECT_EQ(e.patches[0].normal_samples, 7u * 7u + (2u * 6u * 7u + 6u * 6u) + 6u * 6u * 2u + 64u);
  ASSERT_EQ(e.vertex_normal_errors.size(), 7u * 7u);
  for(double v : e.vertex_normal_errors)
    EXPECT_NEAR(v, expected, 1e-12);
}

TEST(Fitting_error, the_normal_error_PLY_shows_every_vertex_normal_error)
{
  const double a = 0.3, expected = 2 * std::sin(a / 2);
  const Patch_complex tilted = single_patch(flat_patch({{0., 0., 0.}}, {{1., 0., 0.}}, {{0., std::cos(a), std::sin(a)}}));
  const Mesh mesh = plane_mesh(0., 1., 0., 6);
  const TSF::Fitting_error e = TSF::measure_fitting_error(mesh, tilted);
  const std::string path = tsf_test::scratch_dir() + "/normal_error.ply";
  std::string message;
  // Green at half the tolerance, magenta above it.
  for(const double tolerance : {2 * expected, 0.5 * expected})
  {
    ASSERT_TRUE(TSF::IO::write_normal_error_PLY(path, mesh, e, message,
                                                TSF::parameters::normal_tolerance(tolerance).overwrite(true)))
        << message;
    std::ifstream in(path, std::ios::binary);
    const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_NE(data.find("comment T_spline_fitting normal error map"), std::string::npos);
    const std::size_t body = data.find("end_header\n") + 11;
    ASSERT_GE(data.size(), body + 31 * num_vertices(mesh));
    const std::array<unsigned char, 3> rgb = TSF::IO::internal::error_colour(expected, tolerance);
    EXPECT_EQ(rgb, (tolerance > expected ? std::array<unsigned char, 3>{{0, 255, 0}} : std::array<unsigned char, 3>{{255, 0, 255}}));
    for(std::size_t i = 0; i < num_vertices(mesh); ++i)
    {
      const char* record = data.data() + body + 31 * i;
      float quality;
      std::memcpy(&quality, record + 27, 4);
      EXPECT_NEAR(quality, expected, 1e-6);
      for(int c = 0; c < 3; ++c)
        EXPECT_EQ(static_cast<unsigned char>(record[24 + c]), rgb[c]);
    }
  }
  EXPECT_FALSE(TSF::IO::write_normal_error_PLY(path, mesh, e, message));
  EXPECT_NE(message.find("exists"), std::string::npos) << message;
  const Mesh other = plane_mesh(0., 1., 0., 2);
  EXPECT_FALSE(TSF::IO::write_normal_error_PLY(path + ".other.ply", other, e, message));
  EXPECT_NE(message.find("vertex normal errors"), std::string::npos) << message;
  EXPECT_FALSE(tsf_test::file_exists(path + ".other.ply"));
}

TEST(Fitting_error, the_facet_deviation_is_how_far_the_faces_turn_from_the_vertex_normals)
{
  // Corrugated: z = +-h on alternate columns, spacing dx, so every face is tilted by atan(2h / dx)
  // while every vertex normal away from the x borders is vertical (its two half fans weigh the
  // same). The mesh reaches past the patch, so that its grid sees only such faces.
  const int nx = 20;
  const double h = 0.01, dx = 2. / nx, tilt = std::atan(2 * h / dx);
  const Mesh corrugated = grid_mesh(nx, 10, [&](double s, double t) {
    const long i = std::lround(s * nx);
    return Point{{-0.5 + 2 * s, t, i % 2 == 0 ? -h : h}};
  });
  const Patch_complex flat = single_patch(flat_patch({{0., 0., 0.}}, {{1., 0., 0.}}, {{0., 1., 0.}}));
  const TSF::Fitting_error e = TSF::measure_fitting_error(corrugated, flat);
  ASSERT_EQ(e.patches.size(), 1u);
  EXPECT_NEAR(e.patches[0].mean_facet_deviation, 2 * std::sin(tilt / 2), 1e-12);
  // The flat surface follows the vertex normals, not the faces.
  EXPECT_LT(e.patches[0].mean_normal_error, 0.5 * e.patches[0].mean_facet_deviation);

  // A property of the mesh alone: zero on a plane, whatever the surface.
  const double a = 0.3;
  const Patch_complex tilted = single_patch(flat_patch({{0., 0., 0.}}, {{1., 0., 0.}}, {{0., std::cos(a), std::sin(a)}}));
  for(const Patch_complex* surface : {&flat, &tilted})
    EXPECT_LE(TSF::measure_fitting_error(plane_mesh(0., 1., 0., 6), *surface).patches[0].mean_facet_deviation, 1e-15);
}

TEST(Fitting_error, a_crease_shows_as_the_normal_jump)
{
  for(double a : {0.05, 0.4, 1.2})
  {
    tsf_test::Complex_builder b;
    b.add_face(flat_patch({{0., 0., 0.}}, {{1., 0., 0.}}, {{0., 1., 0.}}));
    b.add_face(flat_patch({{1., 0., 0.}}, {{std::cos(a), 0., std::sin(a)}}, {{0., 1., 0.}}));
    ASSERT_EQ(b.complex().edges.size(), 7u);
    const TSF::Fitting_error e = TSF::measure_fitting_error(plane_mesh(0., 1., 0., 4), b.complex());
    EXPECT_NEAR(e.max_normal_jump, a, 1e-12);
    EXPECT_NEAR(e.max_normal_jump_point[0], 1., 1e-15);
  }
  // Pieces of one patch meet without a jump, through the T-vertex too.
  const Patch_complex t = tsf_test::t_junction_complex();
  EXPECT_LE(TSF::measure_fitting_error(plane_mesh(0., 4., 0., 4), t).max_normal_jump, 1e-12);
}

TEST(Fitting_error, TBB_and_sequential_runs_agree_bit_for_bit)
{
  const Patch_complex torus = tsf_test::torus_complex(6, 4, 3., 1.);
  Mesh mesh = torus_fixture_mesh(torus, 6);
  CGAL::Random random(7);
  for(auto v : vertices(mesh))
  {
    const Point_3 p = mesh.point(v);
    mesh.point(v) = Point_3(p.x() + random.get_double(-0.02, 0.02), p.y() + random.get_double(-0.02, 0.02), p.z());
  }
  const auto np = TSF::parameters::samples_per_patch(12);
  const TSF::Fitting_error a = TSF::measure_fitting_error<CGAL::Parallel_if_available_tag>(mesh, torus, np);
  const TSF::Fitting_error b = TSF::measure_fitting_error<CGAL::Sequential_tag>(mesh, torus, np);
  EXPECT_GT(a.max_distance_mesh_to_surface, 0.01);
  EXPECT_EQ(a.max_distance_mesh_to_surface, b.max_distance_mesh_to_surface);
  EXPECT_EQ(a.rms_distance_mesh_to_surface, b.rms_distance_mesh_to_surface);
  EXPECT_EQ(a.max_distance_surface_to_mesh, b.max_distance_surface_to_mesh);
  EXPECT_EQ(a.worst_mesh_sample.index, b.worst_mesh_sample.index);
  EXPECT_EQ(a.worst_mesh_sample.u, b.worst_mesh_sample.u);
  EXPECT_EQ(a.worst_surface_sample.patch, b.worst_surface_sample.patch);
  EXPECT_EQ(a.vertex_distances, b.vertex_distances);
  EXPECT_EQ(a.max_cell_normal_error, b.max_cell_normal_error);
  EXPECT_EQ(a.max_normal_error, b.max_normal_error);
  EXPECT_EQ(a.max_normal_jump, b.max_normal_jump);
  ASSERT_EQ(a.patches.size(), b.patches.size());
  for(std::size_t p = 0; p < a.patches.size(); ++p)
  {
    EXPECT_EQ(a.patches[p].max_distance, b.patches[p].max_distance);
    EXPECT_EQ(a.patches[p].mean_normal_error, b.patches[p].mean_normal_error);
    EXPECT_EQ(a.patches[p].mesh_samples, b.patches[p].mesh_samples);
  }
}

TEST(Fitting_error, the_colour_scale_runs_from_blue_to_red_then_magenta)
{
  typedef std::array<unsigned char, 3> RGB;
  EXPECT_EQ(TSF::IO::internal::error_colour(0., 0.002), (RGB{{0, 0, 255}}));
  EXPECT_EQ(TSF::IO::internal::error_colour(0.001, 0.002), (RGB{{0, 255, 0}}));
  EXPECT_EQ(TSF::IO::internal::error_colour(0.002, 0.002), (RGB{{255, 0, 0}}));
  EXPECT_EQ(TSF::IO::internal::error_colour(0.0021, 0.002), (RGB{{255, 0, 255}}));
  EXPECT_EQ(TSF::IO::internal::error_colour(std::nan(""), 0.002), (RGB{{255, 0, 255}}));
}

TEST(Fitting_error, the_error_PLY_reads_back_and_is_not_overwritten)
{
  const Patch_complex torus = tsf_test::torus_complex(6, 4, 3., 1.);
  Mesh mesh = torus_fixture_mesh(torus, 4);
  CGAL::Random random(3);
  for(auto v : vertices(mesh))
    mesh.point(v) = mesh.point(v) + K::Vector_3(0., 0., random.get_double(-0.05, 0.05));
  const TSF::Fitting_error e = TSF::measure_fitting_error(mesh, torus);
  const double tolerance = 0.004;
  const std::string path = tsf_test::scratch_dir() + "/error.ply";
  std::string message;
  ASSERT_TRUE(TSF::IO::write_error_PLY(path, mesh, e, message, TSF::parameters::position_tolerance(tolerance))) << message;

  TSF::Polygon_soup soup;
  TSF::Input_problem problem;
  ASSERT_TRUE(TSF::IO::read_polygon_soup(path, soup, problem));
  ASSERT_EQ(soup.points.size(), num_vertices(mesh));
  EXPECT_EQ(soup.polygons.size(), num_faces(mesh));
  for(auto v : vertices(mesh))
    for(int c = 0; c < 3; ++c)
      EXPECT_EQ(soup.points[std::size_t(v)][c], mesh.point(v)[c]);

  // The colour and quality of every vertex, read from the binary records after the header.
  std::ifstream in(path, std::ios::binary);
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t body = data.find("end_header\n") + 11;
  ASSERT_NE(data.find("property float quality"), std::string::npos);
  std::size_t magenta = 0;
  for(std::size_t i = 0; i < num_vertices(mesh); ++i)
  {
    const char* record = data.data() + body + 31 * i;
    float quality;
    std::memcpy(&quality, record + 27, 4);
    const double relative = e.vertex_distances[i] / e.bbox_diagonal;
    EXPECT_EQ(quality, float(relative));
    const std::array<unsigned char, 3> rgb = TSF::IO::internal::error_colour(relative, tolerance);
    for(int c = 0; c < 3; ++c)
      EXPECT_EQ(static_cast<unsigned char>(record[24 + c]), rgb[c]);
    magenta += relative > tolerance;
  }
  EXPECT_GT(magenta, 0u);
  EXPECT_LT(magenta, num_vertices(mesh));

  EXPECT_FALSE(TSF::IO::write_error_PLY(path, mesh, e, message));
  EXPECT_NE(message.find("exists"), std::string::npos) << message;
  EXPECT_TRUE(TSF::IO::write_error_PLY(path, mesh, e, message, TSF::parameters::overwrite(true))) << message;
  const Mesh other = plane_mesh(0., 1., 0., 2);
  EXPECT_FALSE(TSF::IO::write_error_PLY(path + ".other.ply", other, e, message));
  EXPECT_FALSE(tsf_test::file_exists(path + ".other.ply"));
}

} // namespace
