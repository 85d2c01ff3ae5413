// Bezier_patch_complex fixtures for the CAD writer tests: a closed pillow-shaped cube, a closed
// torus, an open height-field disk and a T-junction layout, built the way Bezier extraction
// builds them: neighbouring patches share bit-identical boundary control points, and the long
// side of a patch next to a T-vertex is made of the sides of its smaller neighbours.
#ifndef CGAL_T_SPLINE_FITTING_TEST_PATCH_COMPLEX_FIXTURES_H
#define CGAL_T_SPLINE_FITTING_TEST_PATCH_COMPLEX_FIXTURES_H

#include <CGAL/T_spline_fitting/IO/Bezier_patch_complex.h>

#include <array>
#include <cmath>
#include <map>
#include <vector>

namespace tsf_test {

typedef CGAL::T_spline_fitting::IO::Bezier_patch_complex Patch_complex;
typedef Patch_complex::Point Point;
typedef std::array<Point, 4> Cubic;
typedef std::array<Point, 16> Patch; ///< control_points[i + 4 * j]

inline Point lerp(const Point& a, const Point& b, double t)
{
  return {{(1 - t) * a[0] + t * b[0], (1 - t) * a[1] + t * b[1], (1 - t) * a[2] + t * b[2]}};
}

/// The point of a cubic Bezier curve at t (de Casteljau).
inline Point evaluate(const Cubic& c, double t)
{
  const Point a = lerp(c[0], c[1], t), b = lerp(c[1], c[2], t), d = lerp(c[2], c[3], t);
  return lerp(lerp(a, b, t), lerp(b, d, t), t);
}

/// The point of a bicubic Bezier patch at (u, v).
inline Point evaluate(const Patch& p, double u, double v)
{
  Cubic column;
  for(int j = 0; j < 4; ++j)
    column[j] = evaluate(Cubic{{p[4 * j], p[4 * j + 1], p[4 * j + 2], p[4 * j + 3]}}, u);
  return evaluate(column, v);
}

/// The piece of `c` over [t0, t1], by blossoming.
inline Cubic sub_curve(const Cubic& c, double t0, double t1)
{
  auto blossom = [&](double a, double b, double d) {
    const Point p0 = lerp(c[0], c[1], a), p1 = lerp(c[1], c[2], a), p2 = lerp(c[2], c[3], a);
    return lerp(lerp(p0, p1, b), lerp(p1, p2, b), d);
  };
  return {{blossom(t0, t0, t0), blossom(t0, t0, t1), blossom(t0, t1, t1), blossom(t1, t1, t1)}};
}

/// The piece of `p` over [u0, u1] x [v0, v1].
inline Patch sub_patch(const Patch& p, double u0, double u1, double v0, double v1)
{
  Patch rows, q;
  for(int j = 0; j < 4; ++j)
  {
    const Cubic r = sub_curve(Cubic{{p[4 * j], p[4 * j + 1], p[4 * j + 2], p[4 * j + 3]}}, u0, u1);
    for(int i = 0; i < 4; ++i)
      rows[i + 4 * j] = r[i];
  }
  for(int i = 0; i < 4; ++i)
  {
    const Cubic c = sub_curve(Cubic{{rows[i], rows[i + 4], rows[i + 8], rows[i + 12]}}, v0, v1);
    for(int j = 0; j < 4; ++j)
      q[i + 4 * j] = c[j];
  }
  return q;
}

/// Side 0..3 of a patch in loop order: v = 0, u = 1, v = 1, u = 0.
inline Cubic side(const Patch& p, int s)
{
  static const int index[4][4] = {{0, 1, 2, 3}, {3, 7, 11, 15}, {15, 14, 13, 12}, {12, 8, 4, 0}};
  return {{p[index[s][0]], p[index[s][1]], p[index[s][2]], p[index[s][3]]}};
}

inline Cubic reversed(const Cubic& c) { return {{c[3], c[2], c[1], c[0]}}; }

/// Builds a complex from patches and their loops given as curves: vertices and edges are shared
/// wherever the points and curves are equal (in either direction).
class Complex_builder
{
public:
  void add_face(const Patch& patch, const std::vector<Cubic>& loop)
  {
    Patch_complex::Face face;
    face.control_points = patch;
    for(const Cubic& curve : loop)
      face.loop.push_back(edge(curve));
    complex_.faces.push_back(face);
  }

  /// A face whose 4 sides are single edges.
  void add_face(const Patch& patch) { add_face(patch, {side(patch, 0), side(patch, 1), side(patch, 2), side(patch, 3)}); }

  const Patch_complex& complex() const { return complex_; }

private:
  std::size_t vertex(const Point& p)
  {
    auto it = vertex_index_.find(p);
    if(it != vertex_index_.end())
      return it->second;
    complex_.vertices.push_back(p);
    return vertex_index_[p] = complex_.vertices.size() - 1;
  }

  Patch_complex::Oriented_edge edge(const Cubic& curve)
  {
    auto it = edge_index_.find(curve);
    if(it != edge_index_.end())
      return {it->second, true};
    it = edge_index_.find(reversed(curve));
    if(it != edge_index_.end())
      return {it->second, false};
    Patch_complex::Edge e;
    e.source = vertex(curve[0]);
    e.target = vertex(curve[3]);
    e.curve = curve;
    complex_.edges.push_back(e);
    edge_index_[curve] = complex_.edges.size() - 1;
    return {complex_.edges.size() - 1, true};
  }

  Patch_complex complex_;
  std::map<Point, std::size_t> vertex_index_;
  std::map<Cubic, std::size_t> edge_index_;
};

/// A closed cube-like surface, [0, 1]^3 bulged outwards, n x n patches on each side, normals
/// pointing out. Control points come from an integer lattice, so shared ones are identical.
inline Patch_complex cube_complex(int n)
{
  const int N = 3 * n;
  auto point = [N](const std::array<int, 3>& lattice) {
    Point q;
    double r2 = 0;
    for(int k = 0; k < 3; ++k)
    {
      q[k] = double(lattice[k]) / N - 0.5;
      r2 += q[k] * q[k];
    }
    const double bulge = 1 + 0.4 * (0.75 - r2);
    return Point{{q[0] * bulge + 0.5, q[1] * bulge + 0.5, q[2] * bulge + 0.5}};
  };
  // (origin, u axis, v axis) of each side with u x v pointing out.
  typedef std::array<int, 3> V;
  const std::array<std::array<V, 3>, 6> sides = {{{{V{{N, 0, 0}}, V{{0, 1, 0}}, V{{0, 0, 1}}}},
                                                  {{V{{0, 0, 0}}, V{{0, 0, 1}}, V{{0, 1, 0}}}},
                                                  {{V{{0, N, 0}}, V{{0, 0, 1}}, V{{1, 0, 0}}}},
                                                  {{V{{0, 0, 0}}, V{{1, 0, 0}}, V{{0, 0, 1}}}},
                                                  {{V{{0, 0, N}}, V{{1, 0, 0}}, V{{0, 1, 0}}}},
                                                  {{V{{0, 0, 0}}, V{{0, 1, 0}}, V{{1, 0, 0}}}}}};
  Complex_builder b;
  for(const auto& s : sides)
    for(int pj = 0; pj < n; ++pj)
      for(int pi = 0; pi < n; ++pi)
      {
        Patch p;
        for(int j = 0; j < 4; ++j)
          for(int i = 0; i < 4; ++i)
          {
            V l;
            for(int k = 0; k < 3; ++k)
              l[k] = s[0][k] + (3 * pi + i) * s[1][k] + (3 * pj + j) * s[2][k];
            p[i + 4 * j] = point(l);
          }
        b.add_face(p);
      }
  return b.complex();
}

/// The cubic Bezier arcs of a circle of radius `radius` around `center` in a plane (x, y), from
/// angle 2 pi k / n to 2 pi (k + 1) / n; consecutive arcs share their end points exactly.
inline std::vector<std::array<std::array<double, 2>, 4>> circle_arcs(int n, double cx, double cy, double radius)
{
  const double pi = std::acos(-1.), step = 2 * pi / n, kappa = 4. / 3. * std::tan(step / 4);
  std::vector<std::array<double, 2>> ends(n + 1), tangents(n + 1);
  for(int k = 0; k < n; ++k)
  {
    ends[k] = {{cx + radius * std::cos(k * step), cy + radius * std::sin(k * step)}};
    tangents[k] = {{-radius * kappa * std::sin(k * step), radius * kappa * std::cos(k * step)}};
  }
  ends[n] = ends[0];
  tangents[n] = tangents[0];
  std::vector<std::array<std::array<double, 2>, 4>> arcs(n);
  for(int k = 0; k < n; ++k)
    arcs[k] = {{ends[k],
                {{ends[k][0] + tangents[k][0], ends[k][1] + tangents[k][1]}},
                {{ends[k + 1][0] - tangents[k + 1][0], ends[k + 1][1] - tangents[k + 1][1]}},
                ends[k + 1]}};
  return arcs;
}

/// A closed torus (major radius R, minor radius r) of n x m bicubic patches: the minor circle's
/// Bezier arcs swept along the major circle's (x(u, v) = A(u) B_rho(v), z = B_z(v) is bilinear in
/// the two arcs, so the tensor-product control points are products of theirs). Normals point out.
inline Patch_complex torus_complex(int n, int m, double R, double r)
{
  const auto major = circle_arcs(n, 0., 0., 1.), minor = circle_arcs(m, R, 0., r);
  Complex_builder b;
  for(int k = 0; k < n; ++k)
    for(int l = 0; l < m; ++l)
    {
      Patch p;
      for(int j = 0; j < 4; ++j)
        for(int i = 0; i < 4; ++i)
          p[i + 4 * j] = {{major[k][i][0] * minor[l][j][0], major[k][i][1] * minor[l][j][0], minor[l][j][1]}};
      b.add_face(p);
    }
  return b.complex();
}

/// An open disk-like surface: n x n patches of the height field z = h(x, y) over [0, 2]^2
/// (control points interpolate nothing; the surface is just smooth and not flat).
inline Patch_complex disk_complex(int n)
{
  const int N = 3 * n;
  auto point = [N](int i, int j) {
    const double x = 2. * i / N, y = 2. * j / N;
    return Point{{x, y, 0.3 * std::sin(2 * x) * std::cos(1.5 * y) + 0.1 * x * y}};
  };
  Complex_builder b;
  for(int pj = 0; pj < n; ++pj)
    for(int pi = 0; pi < n; ++pi)
    {
      Patch p;
      for(int j = 0; j < 4; ++j)
        for(int i = 0; i < 4; ++i)
          p[i + 4 * j] = point(3 * pi + i, 3 * pj + j);
      b.add_face(p);
    }
  return b.complex();
}

/// Face A = [0, 2] x [0, 3] next to faces B = [2, 4] x [0, 1.5] and C = [2, 4] x [1.5, 3]: the
/// three are pieces of one bicubic patch G (interop.md 1b), and A's side u = 1 is two edges that
/// meet at the T-vertex, the left sides of B and C.
inline Patch_complex t_junction_complex()
{
  Patch g;
  for(int j = 0; j < 4; ++j)
    for(int i = 0; i < 4; ++i)
      g[i + 4 * j] = {{4. * i / 3, double(j), 0.2 * ((i * 7 + j * 3) % 5) - 0.4 + 0.1 * i * j}};
  const Patch a = sub_patch(g, 0, 0.5, 0, 1), pb = sub_patch(g, 0.5, 1, 0, 0.5), pc = sub_patch(g, 0.5, 1, 0.5, 1);
  Complex_builder b;
  b.add_face(a, {side(a, 0), reversed(side(pb, 3)), reversed(side(pc, 3)), side(a, 2), side(a, 3)});
  b.add_face(pb);
  b.add_face(pc);
  return b.complex();
}

/// The union of two complexes (several connected components), the second one moved by `offset`.
inline Patch_complex united(const Patch_complex& first, const Patch_complex& second, const Point& offset)
{
  Patch_complex c = first;
  auto moved = [&](Point p) {
    for(int k = 0; k < 3; ++k)
      p[k] += offset[k];
    return p;
  };
  const std::size_t nv = c.vertices.size(), ne = c.edges.size();
  for(const Point& p : second.vertices)
    c.vertices.push_back(moved(p));
  for(Patch_complex::Edge e : second.edges)
  {
    e.source += nv;
    e.target += nv;
    for(Point& p : e.curve)
      p = moved(p);
    c.edges.push_back(e);
  }
  for(Patch_complex::Face f : second.faces)
  {
    for(Point& p : f.control_points)
      p = moved(p);
    for(Patch_complex::Oriented_edge& oe : f.loop)
      oe.edge += ne;
    c.faces.push_back(f);
  }
  return c;
}

/// Number of edges used by one face only.
inline std::size_t boundary_edge_count(const Patch_complex& c)
{
  std::vector<int> uses(c.edges.size(), 0);
  for(const Patch_complex::Face& f : c.faces)
    for(const Patch_complex::Oriented_edge& oe : f.loop)
      ++uses[oe.edge];
  std::size_t n = 0;
  for(int u : uses)
    n += u == 1;
  return n;
}

} // namespace tsf_test

#endif // CGAL_T_SPLINE_FITTING_TEST_PATCH_COMPLEX_FIXTURES_H
