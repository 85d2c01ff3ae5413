// Reading, checking and repairing a mesh: our located reader + repair policy against the CGAL
// baseline measured in the same run (CGAL::IO::read_polygon_soup, PMP::repair_polygon_soup,
// PMP::orient_polygon_soup, PMP::polygon_soup_to_polygon_mesh).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/T_spline_fitting/mesh_checks.h>

#include <benchmark/benchmark.h>

#include <fstream>
#include <string>

namespace TSF = CGAL::T_spline_fitting;
namespace PMP = CGAL::Polygon_mesh_processing;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

static std::string mesh_path(const std::string& name)
{
  for(const std::string dir : {TSF_EXAMPLE_DATA_DIR, TSF_SHARED_MESH_DIR})
    if(std::ifstream(dir + "/" + name))
      return dir + "/" + name;
  return std::string();
}

static void BM_read_and_check(benchmark::State& state, const std::string& name)
{
  const std::string path = mesh_path(name);
  if(path.empty()) { state.SkipWithError("mesh not found"); return; }
  for(auto _ : state)
  {
    Mesh m;
    auto r = TSF::read_and_check_mesh(path, m);
    benchmark::DoNotOptimize(r.facts.faces);
  }
}

static void BM_cgal_baseline(benchmark::State& state, const std::string& name)
{
  const std::string path = mesh_path(name);
  if(path.empty()) { state.SkipWithError("mesh not found"); return; }
  for(auto _ : state)
  {
    std::vector<K::Point_3> points;
    std::vector<std::vector<std::size_t> > polygons;
    CGAL::IO::read_polygon_soup(path, points, polygons);
    PMP::repair_polygon_soup(points, polygons);
    PMP::orient_polygon_soup(points, polygons);
    Mesh m;
    PMP::polygon_soup_to_polygon_mesh(points, polygons, m);
    benchmark::DoNotOptimize(num_faces(m));
  }
}

BENCHMARK_CAPTURE(BM_read_and_check, kitten, std::string("kitten.off"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_cgal_baseline, kitten, std::string("kitten.off"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_read_and_check, botijo, std::string("botijo.off"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_cgal_baseline, botijo, std::string("botijo.off"))->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
