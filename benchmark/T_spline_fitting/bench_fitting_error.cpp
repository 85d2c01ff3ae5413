// The two-sided error measurement on the torus fixture refined to 1k and 10k Bezier patches
// against analytic torus meshes of 10k and 100k vertices, and as the baseline in the same run
// CGAL's PMP::approximate_Hausdorff_distance (both directions, its default sampling) between the
// mesh and a tessellation of the patches by the same k x k grid that seeds our foot points.
// Counters: the distances found (relative to the mesh's bounding-box diagonal) and sample counts.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/T_spline_fitting/measure_fitting_error.h>

#include "../../test/T_spline_fitting/patch_complex_fixtures.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace TSF = CGAL::T_spline_fitting;
namespace PMP = CGAL::Polygon_mesh_processing;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

static const double major_radius = 3., minor_radius = 1.;
static const std::size_t samples_per_patch = 8;

// The fixture torus with about `patches` patches (n x m with n / m = 8 / 5).
static const tsf_test::Patch_complex& torus(int patches)
{
  static std::map<int, tsf_test::Patch_complex> cache;
  auto it = cache.find(patches);
  if(it == cache.end())
  {
    const int m = int(std::lround(std::sqrt(patches * 5. / 8.))), n = patches / m;
    it = cache.emplace(patches, tsf_test::torus_complex(n, m, major_radius, minor_radius)).first;
  }
  return it->second;
}

// A grid mesh of the exact torus with about `vertices` vertices, not aligned with the patches.
static const Mesh& torus_mesh(int vertices)
{
  static std::map<int, Mesh> cache;
  auto it = cache.find(vertices);
  if(it != cache.end())
    return it->second;
  const int nv = int(std::lround(std::sqrt(vertices * 5. / 8.))) - 2, nu = vertices / nv;
  const double pi = std::acos(-1.);
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j)
    {
      const double a = 2 * pi * i / nu, b = 2 * pi * j / nv, rho = major_radius + minor_radius * std::cos(b);
      v.push_back(m.add_vertex(K::Point_3(rho * std::cos(a), rho * std::sin(a), minor_radius * std::sin(b))));
    }
  auto at = [&](int i, int j) { return v[(i % nu) * nv + j % nv]; };
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j)
    {
      m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return cache.emplace(vertices, std::move(m)).first->second;
}

// The k x k grid of every patch as triangles (patches not welded: only distances matter).
static Mesh tessellation(const tsf_test::Patch_complex& c, std::size_t k)
{
  Mesh t;
  for(const auto& face : c.faces)
  {
    std::vector<Mesh::Vertex_index> v;
    for(std::size_t j = 0; j < k; ++j)
      for(std::size_t i = 0; i < k; ++i)
      {
        const TSF::internal::Bezier_patch_jet jet =
            TSF::internal::evaluate_Bezier_patch(face.control_points, double(i) / (k - 1), double(j) / (k - 1));
        v.push_back(t.add_vertex(K::Point_3(jet.point[0], jet.point[1], jet.point[2])));
      }
    for(std::size_t j = 0; j + 1 < k; ++j)
      for(std::size_t i = 0; i + 1 < k; ++i)
      {
        t.add_face(v[j * k + i], v[j * k + i + 1], v[(j + 1) * k + i + 1]);
        t.add_face(v[j * k + i], v[(j + 1) * k + i + 1], v[(j + 1) * k + i]);
      }
  }
  return t;
}

template <typename ConcurrencyTag>
static void BM_measure_fitting_error(benchmark::State& state)
{
  const tsf_test::Patch_complex& surface = torus(int(state.range(0)));
  const Mesh& mesh = torus_mesh(int(state.range(1)));
  TSF::Fitting_error e;
  for(auto _ : state)
  {
    e = TSF::measure_fitting_error<ConcurrencyTag>(mesh, surface, TSF::parameters::samples_per_patch(samples_per_patch));
    benchmark::DoNotOptimize(e.Hausdorff_distance);
  }
  state.counters["patches"] = double(surface.faces.size());
  state.counters["vertices"] = double(num_vertices(mesh));
  state.counters["mesh_to_surface"] = e.relative_max_distance_mesh_to_surface;
  state.counters["surface_to_mesh"] = e.relative_max_distance_surface_to_mesh;
  state.counters["samples"] = double(e.number_of_mesh_samples + e.number_of_surface_samples);
}

static void BM_cgal_approximate_Hausdorff(benchmark::State& state)
{
  const tsf_test::Patch_complex& surface = torus(int(state.range(0)));
  const Mesh& mesh = torus_mesh(int(state.range(1)));
  double to_surface = 0., to_mesh = 0., diagonal = 0.;
  {
    const CGAL::Bbox_3 box = PMP::bbox(mesh);
    diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                         CGAL::square(box.zmax() - box.zmin()));
  }
  for(auto _ : state)
  {
    const Mesh t = tessellation(surface, samples_per_patch);
    to_surface = PMP::approximate_Hausdorff_distance<CGAL::Parallel_if_available_tag>(
        mesh, t, CGAL::parameters::random_seed(1));
    to_mesh = PMP::approximate_Hausdorff_distance<CGAL::Parallel_if_available_tag>(
        t, mesh, CGAL::parameters::random_seed(2));
    benchmark::DoNotOptimize(to_mesh);
  }
  state.counters["patches"] = double(surface.faces.size());
  state.counters["vertices"] = double(num_vertices(mesh));
  state.counters["mesh_to_surface"] = to_surface / diagonal;
  state.counters["surface_to_mesh"] = to_mesh / diagonal;
}

static void sizes(benchmark::internal::Benchmark* b)
{
  for(int patches : {1000, 10000})
    for(int vertices : {10000, 100000})
      b->Args({patches, vertices});
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK_TEMPLATE(BM_measure_fitting_error, CGAL::Parallel_if_available_tag)->Apply(sizes);
BENCHMARK_TEMPLATE(BM_measure_fitting_error, CGAL::Sequential_tag)->Apply(sizes);
BENCHMARK(BM_cgal_approximate_Hausdorff)->Apply(sizes);

BENCHMARK_MAIN();
