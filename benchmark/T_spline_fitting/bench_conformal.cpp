// The conformal-structure stage: stage times (tree-cotree, factorization, solves, conjugates,
// class selection, zeros) on the genus >= 1 development meshes and a Loop-subdivided rocker arm,
// the two SPD solvers on the largest Laplacian, and the disk rectangle map against CGAL's
// Discrete_conformal_map_parameterizer_3 + Square_border_arc_length_parameterizer_3 in the same run.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Discrete_conformal_map_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Square_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/T_spline_fitting/disk_rectangle_map.h>
#include <CGAL/T_spline_fitting/mesh_checks.h>
#include <CGAL/T_spline_fitting/select_holomorphic_form.h>

#include <benchmark/benchmark.h>

#include <fstream>
#include <map>
#include <string>

namespace TSF = CGAL::T_spline_fitting;
namespace SMP = CGAL::Surface_mesh_parameterization;
namespace PMP = CGAL::Polygon_mesh_processing;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

namespace {

std::string mesh_path(const std::string& name)
{
  for(const std::string dir : {TSF_EXAMPLE_DATA_DIR, TSF_SHARED_MESH_DIR})
    if(std::ifstream(dir + "/" + name))
      return dir + "/" + name;
  return std::string();
}

// Meshes are read once; "rocker_arm.obj@1" is the rocker arm after one Loop subdivision step.
const Mesh* load(const std::string& key)
{
  static std::map<std::string, Mesh> cache;
  auto found = cache.find(key);
  if(found != cache.end())
    return &found->second;
  const std::size_t at = key.find('@');
  const std::string path = mesh_path(key.substr(0, at));
  if(path.empty())
    return nullptr;
  Mesh m;
  if(!TSF::read_and_check_mesh(path, m).is_valid())
    return nullptr;
  if(at != std::string::npos)
    CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(std::stoi(key.substr(at + 1))));
  return &(cache[key] = std::move(m));
}

void conformal_stage(benchmark::State& state, const std::string& key)
{
  const Mesh* m = load(key);
  if(m == nullptr) { state.SkipWithError("mesh not found"); return; }
  std::map<std::string, double> t;
  for(auto _ : state)
  {
    CGAL::Real_timer total;
    total.start();
    const auto b = TSF::compute_holomorphic_basis(*m);
    const auto s = TSF::select_holomorphic_form(b);
    total.stop();
    if(!s.status.is_ok()) { state.SkipWithError(s.status.message.c_str()); return; }
    t["tree_cotree_s"] += b.tree_cotree_seconds;
    t["factorization_s"] += b.factorization_seconds;
    t["solves_s"] += b.solve_seconds;
    t["conjugate_s"] += b.conjugate_seconds;
    t["selection_s"] += s.enumeration_seconds + s.evaluation_seconds;
    t["zeros_s"] += s.zeros_seconds;
    t["candidates"] += double(s.candidates.size());
    t["total_s"] += total.time();
    benchmark::DoNotOptimize(s.form.energy);
  }
  for(const auto& x : t)
    state.counters[x.first] = benchmark::Counter(x.second / double(state.iterations()));
  state.counters["faces"] = double(num_faces(*m));
}

// One factorization of the pinned cotangent Laplacian with each solver.
template <typename Solver>
void factorization(benchmark::State& state, const std::string& key)
{
  const Mesh* m = load(key);
  if(m == nullptr) { state.SkipWithError("mesh not found"); return; }
  double seconds = 0;
  for(auto _ : state)
  {
    const auto b = TSF::compute_holomorphic_basis(*m, TSF::parameters::sparse_linear_solver(Solver()));
    seconds += b.factorization_seconds;
    benchmark::DoNotOptimize(b.conjugate(0, 0));
  }
  state.counters["factorization_s"] = seconds / double(state.iterations());
}

typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::EigenType> > LDLT;
void factorization_simplicial_ldlt(benchmark::State& state, const std::string& key) { factorization<LDLT>(state, key); }
#ifdef CGAL_T_SPLINE_FITTING_USE_CHOLMOD
typedef CGAL::Eigen_solver_traits<Eigen::CholmodSupernodalLLT<CGAL::Eigen_sparse_matrix<double>::EigenType> > Supernodal;
typedef CGAL::Eigen_solver_traits<Eigen::CholmodDecomposition<CGAL::Eigen_sparse_matrix<double>::EigenType> > Decomposition;
void factorization_cholmod_supernodal(benchmark::State& state, const std::string& key) { factorization<Supernodal>(state, key); }
void factorization_cholmod_decomposition(benchmark::State& state, const std::string& key) { factorization<Decomposition>(state, key); }
#endif

// Ours and CGAL's square-border discrete conformal map on the same disk, timed in one loop.
void disk_against_cgal(benchmark::State& state, const std::string& key)
{
  const Mesh* input = load(key);
  if(input == nullptr) { state.SkipWithError("mesh not found"); return; }
  double ours = 0, cgal = 0;
  for(auto _ : state)
  {
    CGAL::Real_timer t;
    t.start();
    const auto r = TSF::disk_rectangle_map(*input);
    t.stop();
    ours += t.time();
    if(!r.status.is_ok()) { state.SkipWithError(r.status.message.c_str()); return; }
    Mesh m = *input; // the parameterizer writes a property map
    auto uv = m.add_property_map<Mesh::Vertex_index, K::Point_2>("v:uv").first;
    typedef SMP::Square_border_arc_length_parameterizer_3<Mesh> Border;
    typedef SMP::Discrete_conformal_map_parameterizer_3<Mesh, Border> Parameterizer;
    t.reset();
    t.start();
    const SMP::Error_code err = SMP::parameterize(m, Parameterizer(), PMP::longest_border(m).first, uv);
    t.stop();
    cgal += t.time();
    if(err != SMP::OK) { state.SkipWithError(SMP::get_error_message(err)); return; }
    benchmark::DoNotOptimize(r.modulus);
  }
  state.counters["ours_ms"] = 1e3 * ours / double(state.iterations());
  state.counters["cgal_dcm_ms"] = 1e3 * cgal / double(state.iterations());
  state.counters["ours_over_cgal"] = ours / cgal;
}

} // namespace

BENCHMARK_CAPTURE(conformal_stage, kitten, std::string("kitten.off"))->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(conformal_stage, rocker_arm, std::string("rocker_arm.obj"))->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(conformal_stage, botijo, std::string("botijo.off"))->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(conformal_stage, casting, std::string("casting.off"))->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(conformal_stage, rocker_arm_loop_x4, std::string("rocker_arm.obj@1"))->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(conformal_stage, rocker_arm_loop_x16, std::string("rocker_arm.obj@2"))->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_CAPTURE(factorization_simplicial_ldlt, botijo, std::string("botijo.off"))->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(factorization_simplicial_ldlt, rocker_arm_loop_x16, std::string("rocker_arm.obj@2"))->Unit(benchmark::kMillisecond)->Iterations(1);
#ifdef CGAL_T_SPLINE_FITTING_USE_CHOLMOD
BENCHMARK_CAPTURE(factorization_cholmod_decomposition, botijo, std::string("botijo.off"))->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(factorization_cholmod_decomposition, rocker_arm_loop_x16, std::string("rocker_arm.obj@2"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(factorization_cholmod_supernodal, botijo, std::string("botijo.off"))->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(factorization_cholmod_supernodal, rocker_arm_loop_x16, std::string("rocker_arm.obj@2"))->Unit(benchmark::kMillisecond)->Iterations(1);
#endif

BENCHMARK_CAPTURE(disk_against_cgal, face_scan, std::string("face_scan.off"))->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK_CAPTURE(disk_against_cgal, camel_head, std::string("camel_head.off"))->Unit(benchmark::kMillisecond)->Iterations(3);

BENCHMARK_MAIN();
