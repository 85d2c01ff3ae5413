// Meshes of analytic surfaces with known conformal invariants, generated in the tests at any
// resolution: torus of revolution, planar rectangle and annulus, cylinder, hemisphere.
#ifndef CGAL_T_SPLINE_FITTING_TEST_ANALYTIC_MESHES_H
#define CGAL_T_SPLINE_FITTING_TEST_ANALYTIC_MESHES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <functional>
#include <vector>

namespace tsf_test {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;

/// A grid of nu x nv quads on the parameter domain [0,1]^2, each split along alternating
/// diagonals; periodic directions are glued. `point(s, t)` places vertex (i/nu, j/nv).
inline Mesh make_grid_mesh(int nu, int nv, bool periodic_u, bool periodic_v,
                           const std::function<Point_3(double, double)>& point)
{
  Mesh m;
  const int cu = periodic_u ? nu : nu + 1, cv = periodic_v ? nv : nv + 1;
  std::vector<Mesh::Vertex_index> vid(std::size_t(cu) * cv);
  for(int j = 0; j < cv; ++j)
    for(int i = 0; i < cu; ++i)
      vid[std::size_t(j) * cu + i] = m.add_vertex(point(double(i) / nu, double(j) / nv));
  auto at = [&](int i, int j) { return vid[std::size_t(j % cv) * cu + (i % cu)]; };
  for(int j = 0; j < nv; ++j)
    for(int i = 0; i < nu; ++i)
    {
      const auto a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if((i + j) % 2 == 0)
      {
        m.add_face(a, b, c);
        m.add_face(a, c, d);
      }
      else
      {
        m.add_face(a, b, d);
        m.add_face(b, c, d);
      }
    }
  return m;
}

/// Torus of revolution around z, outward oriented; u around the axis, v around the tube.
inline Mesh make_torus(double R, double r, int nu, int nv)
{
  return make_grid_mesh(nu, nv, true, true, [=](double s, double t) {
    const double u = 2 * M_PI * s, v = 2 * M_PI * t;
    return Point_3((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
  });
}

inline Mesh make_rectangle(double a, double b, int nx, int ny)
{
  return make_grid_mesh(nx, ny, false, false, [=](double s, double t) { return Point_3(a * s, b * t, 0); });
}

/// Planar annulus r1 < |p| < r2, with radial spacing graded geometrically (near-square cells).
inline Mesh make_annulus(double r1, double r2, int n_angle, int n_radius)
{
  return make_grid_mesh(n_angle, n_radius, true, false, [=](double s, double t) {
    const double rho = r1 * std::pow(r2 / r1, t), phi = 2 * M_PI * s;
    return Point_3(rho * std::cos(phi), rho * std::sin(phi), 0);
  });
}

/// Open cylinder of radius rho and height H, axis z.
inline Mesh make_cylinder(double rho, double H, int n_angle, int n_height)
{
  return make_grid_mesh(n_angle, n_height, true, false, [=](double s, double t) {
    const double phi = 2 * M_PI * s;
    return Point_3(rho * std::cos(phi), rho * std::sin(phi), H * t);
  });
}

/// Upper unit hemisphere: a grid over the square [-1,1]^2 mapped onto the disk (concentric-square
/// map) and lifted, so that the boundary circle carries 4 n vertices and the triangles stay fat.
inline Mesh make_hemisphere(int n)
{
  return make_grid_mesh(2 * n, 2 * n, false, false, [=](double s, double t) {
    const double x = 2 * s - 1, y = 2 * t - 1;
    // square -> disk (Shirley-Chiu style, equal-ish area), then disk -> hemisphere by z = sqrt(1 - r^2)
    double u = 0, v = 0;
    if(x != 0 || y != 0)
    {
      double r, phi;
      if(std::abs(x) > std::abs(y)) { r = x; phi = (M_PI / 4) * (y / x); }
      else { r = y; phi = M_PI / 2 - (M_PI / 4) * (x / y); }
      u = r * std::cos(phi);
      v = r * std::sin(phi);
    }
    const double rr = std::min(1.0, u * u + v * v);
    // inverse Lambert azimuthal equal-area projection of the disk of radius 1 onto the hemisphere
    const double k = std::sqrt(2.0 - rr);
    return Point_3(u * k, v * k, 1.0 - rr);
  });
}

/// Moves every vertex by a random vector of length `fraction` x (shortest incident edge).
inline void jitter(Mesh& m, double fraction, unsigned int seed)
{
  CGAL::Random rnd(seed);
  std::vector<Point_3> moved;
  for(auto v : m.vertices())
  {
    double shortest = 1e300;
    for(auto h : CGAL::halfedges_around_target(m.halfedge(v), m))
      shortest = std::min(shortest, std::sqrt(CGAL::squared_distance(m.point(m.source(h)), m.point(v))));
    const Kernel::Vector_3 d(rnd.get_double(-1, 1), rnd.get_double(-1, 1), rnd.get_double(-1, 1));
    moved.push_back(m.point(v) + d * (fraction * shortest / std::sqrt(3.0)));
  }
  std::size_t k = 0;
  for(auto v : m.vertices())
    m.point(v) = moved[k++];
}

} // namespace tsf_test

#endif // CGAL_T_SPLINE_FITTING_TEST_ANALYTIC_MESHES_H
