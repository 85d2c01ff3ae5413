// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// T-spline evaluation and Bezier extraction against the number of control points (10^3 to
// 10^5), with a tensor-product cubic B-spline evaluated by de Boor's algorithm on the same grid
// as the baseline in the same run. The T-splines are clamped rectangles with a few refined cells
// (so they have T-junctions); points per second are reported with first derivatives. The
// extraction baseline is the Bezier extraction of the tensor-product B-spline: the 1D Bernstein
// rows of every span in u and v, then the 16 Bezier points of every element as the tensor product
// of those rows applied to its 4 x 4 control points.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/T_spline_fitting/T_spline_surface.h>
#include <CGAL/T_spline_fitting/internal/cubic_bspline.h>
#include <CGAL/T_spline_fitting/standard_complexes.h>

#include <benchmark/benchmark.h>

#include <array>
#include <map>
#include <memory>
#include <random>
#include <vector>

namespace TSF = CGAL::T_spline_fitting;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef TSF::T_spline_surface<K> Surface;

namespace {

const double unit = 1.0 / 1024;
const TSF::Rectangle_complex::Length cell = 256;

// n x n cells: (n + 3)^2 control points for the tensor grid.
int cells_for(int control_points) { return int(std::sqrt(double(control_points))) - 3; }

struct Fixture
{
  Surface surface;
  int n = 0;
  std::vector<std::array<double, 3>> tensor_points; // (n + 3) x (n + 3), i fastest
  std::vector<std::array<double, 2>> parameters;
};

const Fixture& fixture(int control_points)
{
  static std::map<int, std::unique_ptr<Fixture>> cache;
  std::unique_ptr<Fixture>& f = cache[control_points];
  if(f)
    return *f;
  f = std::make_unique<Fixture>();
  f->n = cells_for(control_points);
  TSF::Rectangle_complex c(unit);
  TSF::make_rectangle_complex(cell * f->n, cell * f->n, c);
  TSF::T_mesh mesh;
  mesh.initialize_uniform(c, cell);
  f->surface = Surface(mesh);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-1, 1);
  f->tensor_points.resize(std::size_t((f->n + 3) * (f->n + 3)));
  for(std::array<double, 3>& p : f->tensor_points)
    p = {{d(rng), d(rng), d(rng)}};
  for(int k = 0; k < 4; ++k)
    f->surface.refine({f->surface.mesh().cells()[rng() % f->surface.mesh().number_of_cells()]});
  std::vector<std::array<double, 3>> p(f->surface.number_of_control_points());
  for(std::array<double, 3>& x : p)
    x = {{d(rng), d(rng), d(rng)}};
  f->surface.set_control_points(p);
  std::uniform_real_distribution<double> t(0, double(cell * f->n) * unit);
  f->parameters.resize(4096);
  for(std::array<double, 2>& q : f->parameters)
    q = {{t(rng), t(rng)}};
  return *f;
}

// Values and first derivatives of the 4 uniform cubic B-splines that do not vanish at x on the
// clamped knot vector 0,0,0,0,1,...,n-1,n,n,n,n (de Boor's triangular scheme).
void de_boor(const std::vector<double>& knots, int n, double x, int& first, double b[4], double db[4])
{
  int span = std::min(int(x), n - 1) + 3; // knots[span] <= x < knots[span + 1]
  double left[4], right[4], N[4][4];
  N[0][0] = 1;
  for(int j = 1; j <= 3; ++j)
  {
    left[j] = x - knots[std::size_t(span + 1 - j)];
    right[j] = knots[std::size_t(span + j)] - x;
    double saved = 0;
    for(int r = 0; r < j; ++r)
    {
      N[j][r] = right[r + 1] + left[j - r];
      const double temp = N[r][j - 1] / N[j][r];
      N[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    N[j][j] = saved;
  }
  for(int r = 0; r < 4; ++r)
    b[r] = N[r][3];
  // First derivatives from the quadratic B-splines.
  for(int r = 0; r < 4; ++r)
  {
    double d = 0;
    if(r >= 1)
      d += N[r - 1][2] / N[3][r - 1];
    if(r <= 2)
      d -= N[r][2] / N[3][r];
    db[r] = 3 * d;
  }
  first = span - 3;
}

void BM_TSpline_Evaluate(benchmark::State& state)
{
  const Fixture& f = fixture(int(state.range(0)));
  std::size_t i = 0;
  Surface::Coordinates p, du, dv;
  for(auto _ : state)
  {
    const std::array<double, 2>& q = f.parameters[i++ & 4095];
    f.surface.evaluate_first_derivatives(0, q[0], q[1], p, du, dv);
    benchmark::DoNotOptimize(p);
    benchmark::DoNotOptimize(du);
    benchmark::DoNotOptimize(dv);
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()));
  state.counters["control_points"] = double(f.surface.number_of_control_points());
  state.counters["elements"] = double(f.surface.number_of_bezier_elements());
}

void BM_TensorBSpline_DeBoor_Evaluate(benchmark::State& state)
{
  const Fixture& f = fixture(int(state.range(0)));
  const int n = f.n;
  std::vector<double> knots{0, 0, 0};
  for(int i = 0; i <= n; ++i)
    knots.push_back(i);
  knots.insert(knots.end(), {double(n), double(n), double(n)});
  const double scale = 1 / (double(cell) * unit); // parameter to knot units
  std::size_t i = 0;
  for(auto _ : state)
  {
    const std::array<double, 2>& q = f.parameters[i++ & 4095];
    int fu, fv;
    double bu[4], dbu[4], bv[4], dbv[4];
    de_boor(knots, n, q[0] * scale, fu, bu, dbu);
    de_boor(knots, n, q[1] * scale, fv, bv, dbv);
    std::array<double, 3> p{{0, 0, 0}}, du{{0, 0, 0}}, dv{{0, 0, 0}};
    for(int b = 0; b < 4; ++b)
      for(int a = 0; a < 4; ++a)
      {
        const std::array<double, 3>& c = f.tensor_points[std::size_t((fv + b) * (n + 3) + fu + a)];
        for(int k = 0; k < 3; ++k)
        {
          p[std::size_t(k)] += bu[a] * bv[b] * c[std::size_t(k)];
          du[std::size_t(k)] += dbu[a] * bv[b] * c[std::size_t(k)] * scale;
          dv[std::size_t(k)] += bu[a] * dbv[b] * c[std::size_t(k)] * scale;
        }
      }
    benchmark::DoNotOptimize(p);
    benchmark::DoNotOptimize(du);
    benchmark::DoNotOptimize(dv);
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()));
  state.counters["control_points"] = double((n + 3) * (n + 3));
}

// Bezier extraction of every element (the Bezier points of all elements from the control points).
void BM_TSpline_Extraction(benchmark::State& state)
{
  const Fixture& f = fixture(int(state.range(0)));
  Surface s = f.surface;
  const std::vector<std::array<double, 3>> p = s.control_point_coordinates();
  for(auto _ : state)
    s.set_control_points(p);
  state.counters["control_points"] = double(s.number_of_control_points());
  state.counters["elements_per_s"] = benchmark::Counter(double(s.number_of_bezier_elements()), benchmark::Counter::kIsIterationInvariantRate);
}

// Bezier extraction of the tensor-product B-spline on the same n x n grid (baseline).
void BM_TensorBSpline_Extraction(benchmark::State& state)
{
  const Fixture& f = fixture(int(state.range(0)));
  const int n = f.n;
  std::vector<double> knots{0, 0, 0};
  for(int i = 0; i <= n; ++i)
    knots.push_back(i);
  knots.insert(knots.end(), {double(n), double(n), double(n)});
  std::vector<std::array<std::array<double, 4>, 4>> rows(static_cast<std::size_t>(n)); // rows[span][a]: B-spline span + a
  std::vector<std::array<std::array<double, 3>, 16>> bezier(static_cast<std::size_t>(n * n));
  for(auto _ : state)
  {
    // The same rows in u and v (square grid); computed once per span, as any extractor would.
    for(int span = 0; span < n; ++span)
      for(int a = 0; a < 4; ++a)
      {
        std::array<double, 5> k;
        for(std::size_t i = 0; i < 5; ++i)
          k[i] = knots[std::size_t(span + a) + i] - double(span);
        rows[std::size_t(span)][std::size_t(a)] = TSF::internal::bernstein_row(k, std::size_t(3 - a), 0.0, 1.0);
      }
    for(int j = 0; j < n; ++j)
      for(int i = 0; i < n; ++i)
      {
        std::array<std::array<double, 3>, 16>& q = bezier[std::size_t(j * n + i)];
        for(auto& c : q)
          c = {{0, 0, 0}};
        for(int b = 0; b < 4; ++b)
          for(int a = 0; a < 4; ++a)
          {
            const std::array<double, 3>& c = f.tensor_points[std::size_t((j + b) * (n + 3) + i + a)];
            const std::array<double, 4>& ru = rows[std::size_t(i)][std::size_t(a)];
            const std::array<double, 4>& rv = rows[std::size_t(j)][std::size_t(b)];
            for(int y = 0; y < 4; ++y)
              for(int x = 0; x < 4; ++x)
              {
                const double w = ru[std::size_t(x)] * rv[std::size_t(y)];
                std::array<double, 3>& o = q[std::size_t(x + 4 * y)];
                o[0] += w * c[0];
                o[1] += w * c[1];
                o[2] += w * c[2];
              }
          }
      }
    benchmark::DoNotOptimize(bezier.data());
    benchmark::ClobberMemory();
  }
  state.counters["control_points"] = double((n + 3) * (n + 3));
  state.counters["elements_per_s"] = benchmark::Counter(double(n) * double(n), benchmark::Counter::kIsIterationInvariantRate);
}

// Rebuilding the derived T-mesh data (vertices, blending functions, extensions, elements)
// without the knot-vector cache.
void BM_TMesh_Update(benchmark::State& state)
{
  const Fixture& f = fixture(int(state.range(0)));
  TSF::T_mesh m = f.surface.mesh();
  for(auto _ : state)
  {
    m.clear_knot_cache();
    m.update();
  }
  state.counters["control_points"] = double(m.number_of_control_points());
}

// One local refinement (a 4-split with its closure and the knot insertion).
void BM_TSpline_Refine_One_Cell(benchmark::State& state)
{
  const Fixture& f = fixture(int(state.range(0)));
  std::mt19937 rng(3);
  for(auto _ : state)
  {
    state.PauseTiming();
    Surface s = f.surface;
    const std::size_t c = s.mesh().cells()[rng() % s.mesh().number_of_cells()];
    state.ResumeTiming();
    s.refine({c});
    benchmark::DoNotOptimize(s);
  }
  state.counters["control_points"] = double(f.surface.number_of_control_points());
}

// Refinements graded toward the centre, as the fit makes them around a feature: six rounds,
// each splitting the cells within a radius that halves every round. The closure of each has many
// passes (the T-junctions of the finer cells are extended bay by bay).
void BM_TMesh_Refine_Graded(benchmark::State& state)
{
  const Fixture& f = fixture(int(state.range(0)));
  const double centre = 0.5 * double(cell) * f.n;
  std::size_t passes = 0, cells = 0;
  for(auto _ : state)
  {
    state.PauseTiming();
    TSF::T_mesh mesh = f.surface.mesh();
    state.ResumeTiming();
    passes = 0;
    for(int round = 0; round < 6; ++round)
    {
      const double radius = centre / double(2 << round);
      std::vector<std::size_t> near;
      for(std::size_t c : mesh.cells())
      {
        const TSF::T_mesh::Box& b = mesh.cell(c).box;
        if(std::hypot(0.5 * double(b.x0 + b.x1) - centre, 0.5 * double(b.y0 + b.y1) - centre) < radius)
          near.push_back(c);
      }
      passes += mesh.refine(near).closure_passes;
    }
    cells = mesh.number_of_cells();
    benchmark::DoNotOptimize(mesh);
  }
  state.counters["closure_passes"] = double(passes);
  state.counters["cells"] = double(cells);
}

} // namespace

BENCHMARK(BM_TSpline_Evaluate)->Arg(1000)->Arg(10000)->Arg(100000);
BENCHMARK(BM_TensorBSpline_DeBoor_Evaluate)->Arg(1000)->Arg(10000)->Arg(100000);
BENCHMARK(BM_TSpline_Extraction)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TensorBSpline_Extraction)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TMesh_Update)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TSpline_Refine_One_Cell)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_TMesh_Refine_Graded)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->Iterations(2);

BENCHMARK_MAIN();
